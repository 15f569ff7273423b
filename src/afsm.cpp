// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

// afsm: the command-line mesher. `afsm mesh INPUT -o OUTPUT` reads a CAD model through
// OpenCASCADE, meshes every face by the advancing-front method, checks each closed solid and
// writes the mesh only when everything passed (or with --allow-partial). `afsm info INPUT`
// describes the model.

// CGAL first: OpenCASCADE defines a `Handle` macro that breaks CGAL headers included after it.
#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/IO/write_mesh.h>
#include <CGAL/Advancing_front_surface_mesher/Mesh_quality.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Minimum_mesh_size_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Advancing_front_surface_mesher/OCCT/OCCT_brep_traits_3.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/read_cad.h>

#include "Auto_sizing.h"
#include "Command_line.h"
#include "Grade_command.h"
#include "Isolated_read.h"
#include "Progress_visitor.h"
#include "Run_report.h"
#include "Sizing_file.h"
#include "Solid_checks.h"
#include "Watchdog.h"

#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <BRep_Tool.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <chrono>
#include <csignal>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace AFSM = CGAL::Advancing_front_surface_mesher;
namespace AFSM_np = CGAL::Advancing_front_surface_mesher::parameters;
using namespace afsm_tool;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Traits = AFSM::OCCT_brep_traits_3<K>;

enum Exit {
  ok = 0,
  usage = 1,
  bad_input = 2,
  failed = 3,
  write_error = 4,
  cad_defect = 5,
  interrupt = interrupt_exit_code // src/Interrupt.h: the grace timer exits with it too
};

class Stopwatch {
public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - m_last).count();
    m_last = now;
    return s;
  }

private:
  std::chrono::steady_clock::time_point m_last = std::chrono::steady_clock::now();
};

// OpenCASCADE's readers talk on stdout; the tool's own output is the summary.
void silence_opencascade() {
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
}

Indexed_triangles indexed(const Mesh& m,
                          const Mesh::Property_map<Mesh::Face_index, std::size_t>& fp) {
  Indexed_triangles r;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    r.points.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : m.faces()) {
    std::array<std::size_t, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      t[k++ % 3] = std::size_t(v);
    r.triangles.push_back(t);
    r.face.push_back(fp[f]);
  }
  return r;
}

// The checks of each solid, of each shell outside the solids, and of the remaining faces; the
// ids go on after the solids' for the shells and the loose faces.
std::vector<Solid_check> check_solids(const Traits& brep, const TopoDS_Shape& shape,
                                      const Indexed_triangles& m, const AFSM::Mesher_result& result,
                                      bool self_intersections) {
  std::vector<Solid_check> checks;
  std::vector<bool> in_solid(brep.number_of_faces(), false);
  const auto requested = [&](std::size_t f) {
    return result.faces[f].status != AFSM::Face_status::not_meshed;
  };
  // The face ids of a solid or shell; a shell leaves out the faces a solid already has.
  struct Part {
    std::vector<std::size_t> faces;
    bool all_meshed = true, any_requested = false;
  };
  const auto gather = [&](const TopoDS_Shape& part, bool skip_taken) {
    Part p;
    for (TopExp_Explorer f(part, TopAbs_FACE); f.More(); f.Next()) {
      const auto id = brep.face_index(f.Current());
      if (!id || (skip_taken && in_solid[id->id()]))
        continue;
      p.faces.push_back(id->id());
      in_solid[id->id()] = true;
      p.all_meshed = p.all_meshed && result.faces[id->id()].status == AFSM::Face_status::meshed;
      p.any_requested = p.any_requested || requested(id->id());
    }
    return p;
  };
  std::size_t solid = 0;
  for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More(); s.Next(), ++solid) {
    const Part p = gather(s.Current(), false);
    if (p.any_requested)
      checks.push_back(check_solid(m, solid, p.faces, p.all_meshed, self_intersections));
  }
  // A shell outside any solid is checked as closed when it is (a sewn IGES body often is).
  for (TopExp_Explorer sh(shape, TopAbs_SHELL, TopAbs_SOLID); sh.More(); sh.Next(), ++solid) {
    const Part p = gather(sh.Current(), true);
    if (!p.any_requested)
      continue;
    checks.push_back(check_solid(
        m, solid, p.faces, p.all_meshed && BRep_Tool::IsClosed(sh.Current()), self_intersections));
    checks.back().shell = true;
  }
  std::vector<std::size_t> open;
  for (std::size_t f = 0; f < in_solid.size(); ++f)
    if (!in_solid[f] && requested(f))
      open.push_back(f);
  if (!open.empty())
    checks.push_back(check_solid(m, solid, open, false, self_intersections));
  return checks;
}

// A closed shell outside any solid bounds the volume on the side of positive enclosed volume:
// where its faces happen to point inward, its triangles are turned over.
void orient_closed_shells(std::vector<Solid_check>& checks, Mesh& mesh,
                          const Mesh::Property_map<Mesh::Face_index, std::size_t>& fp) {
  for (Solid_check& c : checks) {
    if (!c.shell || !c.closed_expected || !(c.volume < 0))
      continue;
    const std::set<std::size_t> faces(c.face_ids.begin(), c.face_ids.end());
    std::vector<Mesh::Face_index> flip;
    for (auto f : mesh.faces())
      if (faces.count(fp[f]))
        flip.push_back(f);
    CGAL::Polygon_mesh_processing::reverse_face_orientations(flip, mesh);
    c.volume = -c.volume;
    c.reoriented = true;
  }
}

// How fast the size changes along the mesh's edges: |h(a) - h(b)| / |a - b|.
template <class Size>
AFSM::Quantiles observed_slope(const Indexed_triangles& m, const Size& size) {
  std::vector<double> h(m.points.size());
  for (std::size_t v = 0; v < m.points.size(); ++v)
    h[v] = size(K::Point_3(m.points[v][0], m.points[v][1], m.points[v][2]));
  std::vector<double> slope;
  slope.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) {
      const std::size_t a = t[i], b = t[(i + 1) % 3];
      if (a > b)
        continue; // each inner edge once (from the triangle that runs it upward)
      double d2 = 0;
      for (int k = 0; k < 3; ++k)
        d2 += (m.points[a][k] - m.points[b][k]) * (m.points[a][k] - m.points[b][k]);
      if (d2 > 0)
        slope.push_back(std::abs(h[a] - h[b]) / std::sqrt(d2));
    }
  return AFSM::internal::quantiles_of(slope);
}

// The body of each face as the checks see it: its solid, else its shell, else all loose faces
// together (numbered as check_solids numbers them).
std::vector<std::size_t> face_groups(const Traits& brep, const TopoDS_Shape& shape) {
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> g(brep.number_of_faces(), none);
  std::size_t part = 0;
  const auto gather = [&](const TopoDS_Shape& s) {
    for (TopExp_Explorer f(s, TopAbs_FACE); f.More(); f.Next())
      if (const auto id = brep.face_index(f.Current()); id && g[id->id()] == none)
        g[id->id()] = part;
    ++part;
  };
  for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More(); s.Next())
    gather(s.Current());
  for (TopExp_Explorer sh(shape, TopAbs_SHELL, TopAbs_SOLID); sh.More(); sh.Next())
    gather(sh.Current());
  for (std::size_t& x : g)
    if (x == none)
      x = part;
  return g;
}

template <class Priority, class Sizing>
AFSM::Mesher_result mesh_with(const Traits& brep, const Sizing& size, Mesh& mesh,
                              const Mesh_options& o, const std::vector<std::size_t>& groups,
                              double curvature_floor, Progress_visitor& progress,
                              Mesh::Property_map<Mesh::Face_index, std::size_t> fp) {
  std::vector<std::size_t> faces = o.faces;
  if (faces.empty())
    for (auto f : brep.faces())
      faces.push_back(f.id());
  const auto method = o.ideal_point == "standard" ? AFSM::Ideal_point_method::standard
                                                  : AFSM::Ideal_point_method::improved;
  // Each named parameter wraps the ones before it.
  const auto np0 = AFSM_np::check_3d_everywhere(o.check_3d);
  const auto np1 = AFSM_np::face_groups(groups, np0);
  const auto np2 = AFSM_np::maximum_repair_rounds(o.repair_rounds, np1);
  const auto np3 = AFSM_np::repair_intersections(o.self_intersections, np2);
  const auto np4 = AFSM_np::maximum_number_of_triangles(o.max_triangles, np3);
  const auto np5 = AFSM_np::enhance(o.enhance, np4);
  const auto np6 = AFSM_np::ideal_point_method(method, np5);
  const auto np7 = AFSM_np::front_priority(Priority(), np6);
  const auto np8 = AFSM_np::faces_to_mesh(faces, np7);
  const auto np9 = AFSM_np::refine_thin_faces(o.thin_faces, np8);
  const auto np10 = AFSM_np::minimum_curvature_size(curvature_floor, np9);
  return AFSM::advancing_front_surface_mesh(
      brep, size, mesh,
      AFSM_np::skip_invalid_faces(true, np10).visitor(std::ref(progress)).face_patch_map(fp));
}

// The later face of each pair that lies on one another in the CAD, left out of the mesh (the
// check then judges what remains); the pairs leave the list of defects.
std::vector<std::pair<std::size_t, std::size_t>>
drop_duplicate_faces(Mesh& mesh, Mesh::Property_map<Mesh::Face_index, std::size_t> fp,
                     AFSM::Mesher_result& result) {
  std::vector<std::pair<std::size_t, std::size_t>> dropped; // (dropped, kept)
  std::set<std::size_t> gone;
  std::vector<AFSM::Cad_defect> left;
  for (const AFSM::Cad_defect& d : result.cad_defects) {
    if (d.kind != AFSM::Cad_defect::coincident_faces) {
      left.push_back(d);
      continue;
    }
    if (!gone.count(d.faces[0]) && gone.insert(d.faces[1]).second)
      dropped.push_back({d.faces[1], d.faces[0]});
  }
  left.erase(std::remove_if(left.begin(), left.end(),
                            [&](const AFSM::Cad_defect& d) {
                              return gone.count(d.faces[0]) || gone.count(d.faces[1]);
                            }),
             left.end());
  result.cad_defects = std::move(left);
  if (dropped.empty())
    return dropped;
  std::vector<Mesh::Face_index> doomed;
  for (Mesh::Face_index f : mesh.faces())
    if (gone.count(fp[f]))
      doomed.push_back(f);
  for (Mesh::Face_index f : doomed)
    CGAL::Euler::remove_face(mesh.halfedge(f), mesh);
  mesh.collect_garbage();
  return dropped;
}

int finish(Run_report& r, const Mesh_options& o, int code) {
  r.exit_code = code;
  if (!o.quiet)
    print_summary(std::cout, r);
  else if (code != ok)
    print_failures(std::cerr, r);
  if (!o.report.empty()) {
    try {
      write_json(o.report, to_json(r));
    } catch (const std::exception& e) {
      std::cerr << "afsm: " << e.what() << "\n";
      return write_error;
    }
  }
  return code;
}

int run_mesh(const Mesh_options& o) {
  if (!o.verbose)
    silence_opencascade();
  Run_report r;
  r.input = o.input;
  r.output = o.output;
  r.self_intersections_checked = o.self_intersections;
  r.time_limit = o.time_limit;
  const auto started = std::chrono::steady_clock::now();
  std::optional<Watchdog> watchdog;
  if (o.time_limit > 0)
    watchdog.emplace(started, o.time_limit, o.input, o.output + ".part", failed);
  Stopwatch clock;
  std::optional<Traits> brep;
  try {
    r.model = read_cad_model_isolated(
        o.input, o.read, o.time_limit > 0 ? o.time_limit : default_read_seconds(o.input));
    r.seconds.emplace_back("read", clock.lap());
    brep.emplace(r.model.shape);
    r.cad_repairs = brep->repairs();
  } catch (const Read_timeout& e) {
    // The run's own limit: its faces failed, as when meshing runs past it.
    if (o.time_limit > 0) {
      std::cerr << "afsm: " << o.input << ": time limit of " << o.time_limit
                << " s reached while reading: nothing meshed\n";
      return failed;
    }
    std::cerr << "afsm: " << e.what() << "\n";
    return bad_input;
  } catch (const std::exception& e) {
    std::cerr << "afsm: " << e.what() << "\n";
    return bad_input;
  }
  // A sizing file's sources, or their minimum with its background grid.
  using File_sizes = Sizing_file_reader<K>;
  std::optional<File_sizes::Sizes> sizes;
  // With a background, the three together (the ones not given are their empty versions, the
  // background size everywhere): one more instantiation of the mesher, not four.
  std::optional<
      AFSM::Minimum_mesh_size_3<File_sizes::Sizes, File_sizes::Grid, File_sizes::Cartesian>>
      with_grid;
  if (!o.sizing.empty()) {
    try {
      File_sizes::Result f = File_sizes(o.sizing).read_all();
      sizes.emplace(f.sources);
      const double bg = CGAL::to_double(f.sources.background());
      if (f.grid || f.cartesian)
        with_grid.emplace(f.sources, f.grid ? *f.grid : File_sizes::Grid({}, {}, bg),
                          f.cartesian
                              ? *f.cartesian
                              : File_sizes::Cartesian(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), bg, 1.0, {}));
    } catch (const std::exception& e) {
      std::cerr << "afsm: " << e.what() << "\n";
      return bad_input;
    }
  }
  if (o.automatic.enabled) {
    try {
      using Cartesian = File_sizes::Cartesian;
      Cartesian c = automatic_size<K>(r.model, *brep, o.automatic, r.automatic);
      const double lmax = c.default_size();
      sizes.emplace(lmax);
      with_grid.emplace(*sizes, File_sizes::Grid({}, {}, lmax), std::move(c));
      r.seconds.emplace_back("rasterize",
                             r.automatic.seconds_rasterize + r.automatic.seconds_octree);
      clock.lap();
    } catch (const Usage_error&) {
      throw;
    } catch (const std::length_error& e) {
      std::cerr << "afsm: " << o.input << ": " << e.what() << " (raise --lmin)\n";
      return usage;
    } catch (const std::exception& e) {
      std::cerr << "afsm: " << o.input << ": " << e.what() << "\n";
      return bad_input;
    }
  }
  auto target = [&](const K::Point_3& p) {
    return with_grid ? CGAL::to_double(with_grid->spacing(p)) : CGAL::to_double(sizes->spacing(p));
  };
  r.sizing = o.sizing;
  r.size = sizes    ? CGAL::to_double(sizes->background())
           : o.size ? *o.size
                    : o.relative_size * r.model.diagonal;
  r.requested_faces = o.faces.empty() ? brep->number_of_faces() : o.faces.size();
  Progress_visitor progress(r.requested_faces, o.quiet);
  if (o.time_limit > 0)
    progress.set_deadline(started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(o.time_limit)));
  install_interrupt_handlers();
  Mesh mesh;
  auto fp = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:brep_face", 0).first;
  clock.lap();
  try {
    const std::vector<std::size_t> groups = face_groups(*brep, r.model.shape);
    // An automatic size follows the curvature down to its Lmin already: no finer there.
    const double floor = r.automatic.used ? r.automatic.smallest_lmin : 0.0;
    auto run = [&](const auto& size) {
      return o.priority == "shortest-side-first"
                 ? mesh_with<AFSM::Shortest_side_first>(*brep, size, mesh, o, groups, floor,
                                                        progress, fp)
                 : mesh_with<AFSM::Old_sides_first>(*brep, size, mesh, o, groups, floor, progress,
                                                    fp);
    };
    r.result = with_grid ? run(*with_grid) : sizes ? run(*sizes) : run(r.size);
  } catch (const std::length_error& e) {
    std::cerr << "afsm: " << o.input << ": " << e.what() << "\n";
    return usage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "afsm: " << o.input << ": " << e.what() << "\n";
    return usage;
  }
  const auto& res = r.result;
  const double staged = res.seconds_discretize + res.seconds_triangulate + res.seconds_enhance +
                        res.seconds_merge + res.seconds_repair;
  r.seconds.emplace_back("validate", std::max(0.0, clock.lap() - staged));
  r.seconds.emplace_back("discretize", r.result.seconds_discretize);
  r.seconds.emplace_back("triangulate", r.result.seconds_triangulate);
  r.seconds.emplace_back("enhance", r.result.seconds_enhance);
  r.seconds.emplace_back("merge", r.result.seconds_merge);
  if (r.result.intersecting_pairs_found >= 0)
    r.seconds.emplace_back("repair", r.result.seconds_repair);
  r.interrupted = interrupted != 0;
  r.timed_out = progress.timed_out();
  if (r.interrupted)
    return finish(r, o, interrupt);

  if (o.drop_duplicates)
    r.dropped_faces = drop_duplicate_faces(mesh, fp, r.result);
  const Indexed_triangles m = indexed(mesh, fp);
  const double h = r.size;
  // Judged against the size the mesh was made for: across thin faces and where meshes crossed
  // it is finer than the size given, on purpose.
  AFSM::internal::Zone_set made_for;
  made_for.add(r.result.size_zones);
  r.quality = AFSM::mesh_quality(
      m.points, m.triangles,
      [&](const std::array<double, 3>& x) {
        const double given = sizes ? target(K::Point_3(x[0], x[1], x[2])) : h;
        return given * made_for.factor(x, given);
      },
      false);
  constexpr std::size_t worst_triangles = 20;
  r.by_face = AFSM::quality_by_group(m.points, m.triangles, m.face, brep->number_of_faces(), 0.3,
                                     worst_triangles);
  r.min_quality = o.min_quality;
  if (o.min_quality > 0)
    r.below_min_quality = AFSM::quality_by_group(m.points, m.triangles, m.face,
                                                 brep->number_of_faces(), o.min_quality, 0);
  if (r.automatic.used)
    r.automatic.size_slope = observed_slope(m, target);
  r.solids = check_solids(*brep, r.model.shape, m, r.result, o.self_intersections);
  orient_closed_shells(r.solids, mesh, fp);
  r.seconds.emplace_back("check", clock.lap());
  r.success =
      r.result.failed_faces() == 0 && r.checks_passed() && r.triangles_below_min_quality() == 0;
  if (r.success || o.allow_partial) {
    try {
      // The writer's temporaries (see write_mesh), removed if the process is ended while in it.
      const Partial_file part(o.output + ".part"),
          part_ext(o.output + ".part." + AFSM::internal::extension_of(o.output));
      AFSM::write_mesh(o.output, mesh, fp);
      r.written = true;
    } catch (const std::exception& e) {
      std::cerr << "afsm: " << e.what() << "\n";
      r.seconds.emplace_back("write", clock.lap());
      return finish(r, o, write_error);
    }
    r.seconds.emplace_back("write", clock.lap());
  }
  // What the CAD is blamed for, or was mended of, on the error stream too (with --quiet).
  for (std::size_t i = 0; i < r.cad_repairs.size() && i < shown_cad_repairs; ++i)
    std::cerr << "afsm: " << o.input << ": CAD repair: " << r.cad_repairs[i] << "\n";
  if (r.cad_repairs.size() > shown_cad_repairs)
    std::cerr << "afsm: " << o.input << ": " << r.cad_repairs.size() - shown_cad_repairs
              << " more CAD repairs (see the report)\n";
  for (const auto& [f, g] : r.dropped_faces)
    std::cerr << "afsm: " << o.input << ": CAD repair: face " << f << " left out, it lies on face "
              << g << "\n";
  for (const AFSM::Cad_defect& d : r.result.cad_defects)
    std::cerr << "afsm: " << o.input << ": CAD defect: " << d.description() << "\n";
  return finish(r, o, r.success ? ok : r.cad_at_fault() ? cad_defect : failed);
}

int run_rasterize(const Rasterize_options& o) {
  if (!o.verbose)
    silence_opencascade();
  Stopwatch clock;
  try {
    const AFSM::Cad_model m =
        read_cad_model_isolated(o.input, o.read, default_read_seconds(o.input));
    const double read = clock.lap();
    const Traits brep(m.shape);
    Auto_report a;
    const auto c = automatic_size<K>(m, brep, o.automatic, a);
    write_atomically(o.output, "sizing file",
                     [&](std::ostream& os) { write_sizing_file(os, c, o.input); });
    if (!o.quiet) {
      std::cout << "afsm: " << o.input << " (" << m.format << "): " << m.faces << " faces, "
                << brep.number_of_edges() << " edges, read in " << read << " s\n";
      print_auto_summary(std::cout, a);
      std::cout << "  wrote " << o.output << "\n";
    }
    return ok;
  } catch (const Usage_error&) {
    throw;
  } catch (const std::length_error& e) {
    std::cerr << "afsm: " << o.input << ": " << e.what() << " (raise --lmin)\n";
    return usage;
  } catch (const std::exception& e) {
    std::cerr << "afsm: " << e.what() << "\n";
    return bad_input;
  }
}

// The STEP names of solids and faces (what `--group names=...` matches), the first 20 of each.
std::string describe_names(const AFSM::Cad_model& m) {
  std::ostringstream os;
  for (const auto& [kind, names] :
       {std::pair<const char*, const std::vector<std::string>*>{"solid", &m.solid_names},
        {"face", &m.face_names}}) {
    std::size_t shown = 0, named = 0;
    for (std::size_t i = 0; i < names->size(); ++i) {
      if ((*names)[i].empty())
        continue;
      if (named++ == 0)
        os << "  " << kind << " names:";
      if (shown < 20) {
        os << " " << i << " '" << (*names)[i] << "'";
        ++shown;
      }
    }
    if (named > shown)
      os << " ... (" << named << " named)";
    if (named > 0)
      os << "\n";
  }
  return os.str();
}

// One face as the mesher sees it: surface, parameter box, and each loop's coedges.
void print_face(const Traits& brep, std::size_t id) {
  if (id >= brep.number_of_faces())
    throw Usage_error("--face: no face " + std::to_string(id) + " (the model has " +
                      std::to_string(brep.number_of_faces()) + ")");
  const Traits::Face_index f(id);
  const auto b = brep.parameter_bounds(f);
  std::cout << "  face " << id << ": " << brep.surface_type(f)
            << (brep.is_reversed(f) ? ", reversed" : "") << ", parameters u [" << b.u.min << ", "
            << b.u.max << "] v [" << b.v.min << ", " << b.v.max << "]"
            << (brep.is_u_periodic(f) ? ", u-periodic" : "")
            << (brep.is_v_periodic(f) ? ", v-periodic" : "") << ", tolerance " << brep.tolerance(f)
            << "\n";
  for (std::size_t l = 0; l < brep.number_of_loops(f); ++l) {
    std::cout << "    loop " << l << (l == 0 ? " (outer)" : "") << ":\n";
    for (auto c : brep.loop(f, l)) {
      const auto e = brep.edge(c);
      const auto [t0, t1] = brep.parameter_range(e);
      std::cout << "      edge " << e.id() << " " << brep.curve_type(e) << ", length "
                << brep.arc_length(e, t0, t1) << ", vertices " << brep.start_vertex(c).id()
                << " -> " << brep.end_vertex(c).id() << (brep.is_seam(c) ? ", seam" : "")
                << (brep.is_degenerate(e) ? ", degenerate (pole)" : "") << ", tolerance "
                << brep.tolerance(e) << "\n";
    }
  }
}

int run_info(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << "Usage: afsm info INPUT [--heal] [--keep-stray-cavities] [--face ID ...] "
                 "[--time-limit S]\n"
                 "Prints the model (format, unit, solids, shells, faces, edges, free edges, "
                 "size, surface types)\nand what validation finds; --face describes faces "
                 "loop by loop.\nExit status: 0 valid, 2 unreadable (or past --time-limit), "
                 "3 validation found issues.\n";
    return args.empty() ? usage : ok;
  }
  silence_opencascade();
  AFSM::Cad_read_options ro;
  std::vector<std::size_t> faces;
  double time_limit = 0;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--heal")
      ro.heal = true;
    else if (args[i] == "--keep-stray-cavities")
      ro.remove_stray_cavities = false;
    else if (args[i] == "--face" && i + 1 < args.size())
      for (std::size_t f : parse_id_list(args[++i], "face"))
        faces.push_back(f);
    else if (args[i] == "--time-limit" && i + 1 < args.size()) {
      const std::optional<double> t = positive_number(args[++i]);
      if (!t)
        throw Usage_error("afsm info: --time-limit must be a positive number of seconds");
      time_limit = *t;
    } else
      throw Usage_error("afsm info: unknown option '" + args[i] + "'");
  }
  try {
    const auto started = std::chrono::steady_clock::now();
    std::optional<Watchdog> watchdog;
    if (time_limit > 0)
      watchdog.emplace(started, time_limit, args[0], "", bad_input);
    const AFSM::Cad_model m = read_cad_model_isolated(
        args[0], ro, time_limit > 0 ? time_limit : default_read_seconds(args[0]));
    const Traits brep(m.shape);
    std::map<std::string, int> types;
    for (auto f : brep.faces())
      ++types[brep.surface_type(f)];
    std::cout << args[0] << ": " << m.format
              << (m.file_unit.empty() ? "" : ", file unit " + m.file_unit) << ", coordinates in "
              << m.unit_in_metres << " m\n  " << m.solids << " solids, " << m.shells << " shells, "
              << m.faces << " faces, " << brep.number_of_edges() << " edges, " << m.free_edges
              << " free edges, bounding-box diagonal " << m.diagonal << ", area " << m.area
              << "\n  surfaces:";
    for (const auto& [t, n] : types)
      std::cout << " " << t << " " << n;
    std::cout << "\n" << describe_stray_cavities(m) << describe_names(m);
    const AFSM::Brep_validation_report v = AFSM::validate_brep(brep);
    std::cout << "  validation: " << v.issues.size() << " issues\n";
    for (std::size_t i = 0; i < v.issues.size() && i < 20; ++i)
      std::cout << "    " << v.issues[i].entity << ": " << AFSM::to_string(v.issues[i].error)
                << ": " << v.issues[i].message << "\n";
    for (std::size_t f : faces)
      print_face(brep, f);
    return v.is_valid() ? ok : failed;
  } catch (const Usage_error&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "afsm: " << e.what() << "\n";
    return bad_input;
  }
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << general_usage();
    return args.empty() ? usage : ok;
  }
  if (args[0] == "--version") {
    std::cout << "afsm " << AFSM_VERSION << "\n";
    return ok;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "mesh") {
      const std::optional<Mesh_options> o = parse_mesh_options(args);
      return o ? run_mesh(*o) : ok;
    }
    if (command == "info")
      return run_info(args);
    if (command == "rasterize") {
      const std::optional<Rasterize_options> o = parse_rasterize_options(args);
      return o ? run_rasterize(*o) : ok;
    }
    if (command == "grade") {
      const std::optional<Grade_options> o = parse_grade_options(args);
      // stdout is the JSON: OpenCASCADE's readers (IGES) must not write there.
      silence_opencascade();
      return o ? run_grade(*o) : ok;
    }
    throw Usage_error("unknown command '" + command + "'");
  } catch (const Usage_error& e) {
    std::cerr << "afsm: " << e.what() << " (see afsm "
              << (command == "mesh" || command == "rasterize" || command == "grade" ? command + " "
                                                                                    : "")
              << "--help)\n";
    return usage;
  }
}
