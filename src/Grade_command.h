// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

// `afsm grade MESH`: the figures of any mesher's triangle mesh (ours, Gmsh's, Netgen's, CGAL's)
// computed by the package's own code, as one JSON object, so that a comparison grades every
// mesher the same way.

#ifndef CGAL_AFSM_TOOL_GRADE_COMMAND_H
#define CGAL_AFSM_TOOL_GRADE_COMMAND_H

#include <CGAL/Advancing_front_surface_mesher/IO/read_triangle_soup.h>
#include <CGAL/Advancing_front_surface_mesher/Mesh_quality.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/Cad_distance.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/read_cad.h>

#include "Command_line.h"
#include "Isolated_read.h"
#include "Run_report.h"
#include "Write_file.h"

#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace afsm_tool {

struct Grade_options {
  std::vector<std::string> meshes;
  std::string cad, output;
  double size = 0;
  bool merge = true, self_intersections = true;
  std::size_t samples = 0;
};

inline std::string grade_usage() {
  return "Usage: afsm grade MESH... [--cad MODEL] [--size H] [options]\n\n"
         "Grades triangle surface meshes written by any mesher (.msh 2.2/4.1 ASCII, .off, .obj,\n"
         ".ply, .stl) and prints one JSON object per mesh (an array for several): topology, "
         "angles, gamma = 2 r_in / R_circ\n"
         "quantiles, size conformity (share of edges within [0.707, 1.414] H),\n"
         "self-intersecting pairs and, with --cad, the distance of the vertices and triangle\n"
         "centroids to the B-rep faces (max, mean, RMS). The CAD reference is built once for\n"
         "all the meshes given.\n\n"
         "Options:\n"
         "  --cad MODEL                   the CAD model (.step .stp .iges .igs .brep)\n"
         "  --size H                      constant target edge length\n"
         "  --samples N                   at most N vertices and N centroids (default all)\n"
         "  --no-merge                    keep the file's points (default: merge coincident)\n"
         "  --no-self-intersection-check  skip the pairwise test\n"
         "  -o FILE                       write the JSON to FILE instead of standard output\n\n"
         "Exit status: 0 graded (whatever the figures), 1 bad command line, 2 a mesh or the\n"
         "model cannot be read, 4 the output cannot be written.\n";
}

inline double grade_number(const std::string& text, const std::string& option) {
  if (const std::optional<double> x = positive_number(text))
    return *x;
  throw Usage_error("afsm grade: " + option + " wants a positive number, not '" + text + "'");
}

inline std::optional<Grade_options> parse_grade_options(const std::vector<std::string>& args) {
  if (args.empty())
    throw Usage_error("afsm grade: no mesh file given");
  Grade_options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
        throw Usage_error("afsm grade: " + a + " wants a value");
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << grade_usage();
      return std::nullopt;
    } else if (a == "--cad")
      o.cad = value();
    else if (a == "--size")
      o.size = grade_number(value(), a);
    else if (a == "--samples")
      o.samples = std::size_t(grade_number(value(), a));
    else if (a == "-o" || a == "--output")
      o.output = value();
    else if (a == "--no-merge")
      o.merge = false;
    else if (a == "--no-self-intersection-check")
      o.self_intersections = false;
    else if (!a.empty() && a[0] == '-')
      throw Usage_error("afsm grade: unknown option '" + a + "'");
    else
      o.meshes.push_back(a);
  }
  if (o.meshes.empty())
    throw Usage_error("afsm grade: no mesh file given");
  return o;
}

// Degenerate triangles (a repeated corner or no area) are counted by mesh_quality and measured
// by nothing else.
inline std::vector<std::array<std::size_t, 3>>
proper_triangles(const CGAL::Advancing_front_surface_mesher::Triangle_soup& s) {
  std::vector<std::array<std::size_t, 3>> r;
  r.reserve(s.triangles.size());
  for (const auto& t : s.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      continue;
    const auto& a = s.points[t[0]];
    const auto& b = s.points[t[1]];
    const auto& c = s.points[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    if (n[0] != 0 || n[1] != 0 || n[2] != 0)
      r.push_back(t);
  }
  return r;
}

// The CAD model and its reference tessellation, read on first use and kept for every mesh.
struct Grade_reference {
  CGAL::Advancing_front_surface_mesher::Cad_model model;
  std::unique_ptr<CGAL::Advancing_front_surface_mesher::Cad_reference> reference;
};

inline Grade_reference& reference_of(const std::string& cad,
                                     std::unique_ptr<Grade_reference>& cache) {
  namespace AFSM = CGAL::Advancing_front_surface_mesher;
  if (!cache) {
    AFSM::Cad_read_options ro;
    ro.sew = AFSM::Cad_read_options::Sewing::never;
    ro.remove_stray_cavities = false;
    auto r = std::make_unique<Grade_reference>();
    r->model = read_cad_model_isolated(cad, ro, default_read_seconds(cad));
    r->reference = std::make_unique<AFSM::Cad_reference>(
        r->model.shape, AFSM::Cad_distance_options{}.relative_deflection);
    cache = std::move(r);
  }
  return *cache;
}

inline nlohmann::ordered_json grade_json(const Grade_options& o, const std::string& mesh,
                                         std::unique_ptr<Grade_reference>& cad) {
  namespace AFSM = CGAL::Advancing_front_surface_mesher;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const AFSM::Triangle_soup soup = AFSM::read_triangle_soup(mesh, o.merge);
  const std::vector<std::array<std::size_t, 3>> triangles = proper_triangles(soup);
  const double h = o.size;
  const AFSM::Mesh_quality q = AFSM::mesh_quality(
      soup.points, soup.triangles, [h](const std::array<double, 3>&) { return h; },
      o.self_intersections);
  nlohmann::ordered_json j;
  j["mesh"] = mesh;
  j["vertices"] = q.vertices;
  j["triangles"] = q.triangles;
  j["degenerate_triangles"] = q.degenerate_triangles;
  j["split_polygons"] = soup.split_polygons;
  j["edges"] = q.edges;
  j["boundary_edges"] = q.boundary_edges;
  j["nonmanifold_edges"] = q.nonmanifold_edges;
  j["min_angle"] = q.min_angle;
  j["max_angle"] = q.max_angle;
  j["gamma"] = quantiles_json(q.gamma);
  j["gamma_below_0_3"] = q.gamma_below_0_3;
  j["edge_length"] = quantiles_json(q.edge_length);
  j["size"] = h > 0 ? nlohmann::ordered_json(h) : nlohmann::ordered_json();
  j["size_conformity"] =
      h > 0 ? nlohmann::ordered_json(q.size_conformity) : nlohmann::ordered_json();
  if (!q.size_histogram.empty())
    j["size_histogram"] = {{"log2_bin", AFSM::Mesh_quality::size_histogram_bin},
                           {"from", -2.0},
                           {"counts", q.size_histogram}};
  j["self_intersecting_pairs"] = o.self_intersections
                                     ? nlohmann::ordered_json(q.self_intersecting_pairs)
                                     : nlohmann::ordered_json();
  j["self_intersecting_pairs_within_component"] =
      o.self_intersections ? nlohmann::ordered_json(q.self_intersecting_pairs_within_component)
                           : nlohmann::ordered_json();
  if (!o.cad.empty()) {
    Grade_reference& r = reference_of(o.cad, cad);
    AFSM::Cad_distance_options co;
    co.max_samples_each = o.samples;
    const AFSM::Cad_distance d = AFSM::cad_distance(*r.reference, soup.points, triangles, co);
    const AFSM::Cad_model& m = r.model;
    j["distance"] = {{"cad", o.cad},
                     {"diagonal", m.diagonal},
                     {"max", d.max},
                     {"rms", d.rms},
                     {"mean", d.mean},
                     {"vertex_max", d.vertex_max},
                     {"centroid_max", d.centroid_max},
                     {"vertex_samples", d.vertex_samples},
                     {"centroid_samples", d.centroid_samples},
                     {"boundary_samples", d.boundary_samples}};
  }
  j["seconds"] = std::chrono::duration<double>(Clock::now() - t0).count();
  return j;
}

// Several meshes give an array; one that cannot be read has its "error" there and makes the
// exit status 2, the others are still graded.
inline int run_grade(const Grade_options& o) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  std::unique_ptr<Grade_reference> cad;
  int status = 0;
  for (const std::string& mesh : o.meshes) {
    try {
      all.push_back(grade_json(o, mesh, cad));
    } catch (const std::exception& e) {
      std::cerr << "afsm grade: " << e.what() << "\n";
      all.push_back({{"mesh", mesh}, {"error", e.what()}});
      status = 2;
    }
  }
  if (o.meshes.size() == 1 && status != 0)
    return status;
  const nlohmann::ordered_json j = o.meshes.size() == 1 ? all[0] : all;
  if (o.output.empty()) {
    std::cout << j.dump(2) << "\n";
    return status;
  }
  try {
    write_atomically(o.output, "grades", [&](std::ostream& os) { os << j.dump(2) << "\n"; });
  } catch (const std::exception& e) {
    std::cerr << "afsm grade: " << e.what() << "\n";
    return 4;
  }
  return status;
}

} // namespace afsm_tool

#endif // CGAL_AFSM_TOOL_GRADE_COMMAND_H
