// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TOOL_COMMAND_LINE_H
#define CGAL_AFSM_TOOL_COMMAND_LINE_H

// The options of the `afsm` tool, parsed with Boost.Program_options. A bad option is a
// Usage_error whose message says what is wrong and points to --help.

#include <CGAL/Advancing_front_surface_mesher/IO/write_mesh.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/read_cad.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <cstddef>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace afsm_tool {

namespace AFSM = CGAL::Advancing_front_surface_mesher;
namespace po = boost::program_options;

struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The automatic size (rasterization) options.
struct Auto_options {
  bool enabled = false;
  std::optional<double> lmin, lmax;
  double angle_degrees = 15; ///< 24 elements per full turn
  double slope = 0.3;
  std::vector<std::string> groups;
  std::string boxes_vtk, cells_vtk;
};

struct Mesh_options {
  std::string input, output, report;
  std::string sizing; ///< a size-specification file (background and sources) instead of a size
  std::optional<double> size;      ///< absolute target edge length, in model units
  double relative_size = 1.0 / 50; ///< of the bounding-box diagonal, when no --size is given
  std::vector<std::size_t> faces;  ///< empty: all
  std::string priority = "old-sides-first";
  std::string ideal_point = "improved";
  bool enhance = true;
  bool thin_faces = true; ///< the thin-strip rule (off with --no-thin-refinement)
  bool check_3d = false;  ///< the 3D check on every candidate triangle
  bool allow_partial = false;
  bool self_intersections = true;
  std::size_t repair_rounds = 3; ///< meshing again finer around intersecting triangles
  bool drop_duplicates = false;  ///< drop one face of each pair that lies on one another
  bool quiet = false, verbose = false;
  double max_triangles = 5e7;
  double min_quality = 0; ///< --min-quality: the run fails if a triangle's gamma is below it
  double time_limit = 0;  ///< seconds; 0: none
  AFSM::Cad_read_options read;
  Auto_options automatic;
};

// "3,5,7-9" -> 3 5 7 8 9
/// The whole of `text` as a finite positive number, or nothing.
inline std::optional<double> positive_number(const std::string& text) {
  try {
    std::size_t pos = 0;
    const double x = std::stod(text, &pos);
    if (pos == text.size() && x > 0 && std::isfinite(x))
      return x;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

inline std::vector<std::size_t> parse_id_list(const std::string& text, const char* option) {
  std::vector<std::size_t> ids;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t pos = 0;
      const auto dash = item.find('-');
      if (dash == std::string::npos) {
        ids.push_back(std::stoul(item, &pos));
        if (pos != item.size())
          throw std::invalid_argument(item);
      } else {
        const std::size_t a = std::stoul(item.substr(0, dash)),
                          b = std::stoul(item.substr(dash + 1));
        if (b < a)
          throw std::invalid_argument(item);
        for (std::size_t i = a; i <= b; ++i)
          ids.push_back(i);
      }
    } catch (const std::exception&) {
      throw Usage_error(std::string("--") + option + ": '" + item +
                        "' is not an id or a range like 4-9 (ids start at 0)");
    }
  }
  return ids;
}

inline const char* mesh_usage() {
  return R"(Usage: afsm mesh INPUT [-o OUTPUT] [options]

Meshes the faces of a CAD model (STEP .step/.stp, IGES .iges/.igs, OpenCASCADE .brep)
into a conforming triangle surface mesh by the advancing-front method.

OUTPUT defaults to INPUT's name with .msh, in the current folder. Its format follows its
extension:
  .msh (Gmsh 4.1, one physical group per CAD face), .vtk, .vtu (cell data: CAD face),
  .mesh (Medit, reference = CAD face + 1), .off, .stl, .obj, .ply
The mesh is written to OUTPUT.part and renamed: an interrupted run leaves no partial file.
Ctrl-C or SIGTERM stops the run (exit 130, nothing written) within 5 s; a second one at once.

Exit status: 0 every requested face meshed and the mesh passed its checks (each closed solid
watertight, manifold, outward, free of self-intersections; a failed check names the faces);
1 bad command line, or a size asking for more than --max-triangles; 2 the input
cannot be read or holds no usable face; 3 faces failed, checks failed or triangles
below --min-quality remain (nothing written unless --allow-partial); 4 the output cannot be written; 5 the CAD is at fault: faces that
cross each other or lie on one another, a face crossing itself, faces meeting along two
coincident edges, faces refused by validation or for a boundary whose curves cross, named with
their ids (nothing written unless --allow-partial; --drop-duplicates leaves out the second of
two coincident faces);
130 interrupted.

Examples:
  afsm mesh part.step                                 # automatic size -> part.msh
  afsm mesh part.step -o part.vtk --size 2.5 --report part.json   # uniform size
  afsm mesh part.step -o part.msh --relative-size 0.02  # uniform: bounding-box diagonal / 50
  afsm mesh part.step -o part.msh --sizing sizes.yaml   # background size and sources
  afsm mesh part.step --lmin 0.5 --lmax 20 --angle 10   # automatic size, bounds of its own
  afsm mesh wing.igs -o wing.stl --heal --faces 0-3,7
)";
}

// How the model is read: shared by `afsm mesh` and `afsm rasterize`.
inline po::options_description read_option_descriptions(AFSM::Cad_read_options& r,
                                                        std::string& solids, std::string& sew) {
  po::options_description d("Reading");
  d.add_options()("solids", po::value(&solids), "keep only these solid ids, e.g. 0,2")(
      "heal", "repair the model with OpenCASCADE's ShapeFix before meshing")(
      "keep-stray-cavities",
      "keep the cavities that touch their solid's outer shell (removed by default: their "
      "mesh overlaps the outer one)")(
      "sew", po::value(&sew)->default_value("auto"),
      "sew faces into shells: auto (when the model has free edges), yes or no")(
      "sewing-tolerance", po::value(&r.sewing_tolerance),
      "sewing tolerance (default 1e-5 of the diagonal, then 1e-4 if edges stay free)")(
      "scale", po::value(&r.scale)->default_value(1.0), "scale the model's coordinates");
  return d;
}

inline po::options_description auto_option_descriptions(Auto_options& a) {
  po::options_description d("Automatic size (rasterization of the curves and faces)");
  d.add_options()("lmin", po::value<double>(),
                  "smallest sample length: no curve piece shorter, the angle applies above it "
                  "(default diagonal/500)")("lmax", po::value<double>(),
                                            "largest sample length (default diagonal/40)")(
      "angle", po::value(&a.angle_degrees)->default_value(a.angle_degrees),
      "largest turn of a piece's tangents (curves) or normals (faces), degrees")(
      "slope", po::value(&a.slope)->default_value(a.slope, "0.3"),
      "how fast the size may grow with distance (size change per unit length)")(
      "group", po::value(&a.groups)->composing(),
      "faces and edges with their own parameters: 'NAME;faces=0-3;solids=1;names=Wing*;"
      "edges=5;lmin=0.5;lmax=5;angle=10' (repeatable; names are STEP solid or face names)")(
      "raster-boxes", po::value(&a.boxes_vtk), "write the raster boxes as VTK (ParaView)")(
      "raster-cells", po::value(&a.cells_vtk),
      "write the background mesh's cells and sizes as VTK (ParaView)");
  return d;
}

inline po::options_description mesh_option_descriptions(Mesh_options& o, std::string& faces) {
  po::options_description d("Options");
  d.add_options()("help,h", "print this help")(
      "output,o", po::value(&o.output),
      "the mesh file to write (format by extension; default INPUT's name with .msh)")(
      "size,s", po::value<double>(),
      "target edge length, in the model's units (millimetres for "
      "STEP and IGES)")("relative-size",
                        po::value(&o.relative_size)->default_value(o.relative_size, "0.02"),
                        "uniform target edge length as a fraction of the bounding-box diagonal")(
      "sizing", po::value(&o.sizing),
      "a size-specification file (YAML: background size and point, line, triangle sources; "
      "see the manual), instead of --size")(
      "auto", "the size from the geometry (the default when no size is given): curves and "
              "faces rasterized by --lmin, --lmax, --angle, graded by --slope")(
      "time-limit", po::value<double>(),
      "stop after this many seconds: the faces not meshed by then fail (exit 3, also when "
      "reading is not done by then); a stage stuck inside OpenCASCADE is ended a tenth later "
      "(at least 5 s)")("faces", po::value(&faces),
                        "mesh only these face ids, e.g. 0,4,7-9 (see `afsm info`)")(
      "priority", po::value(&o.priority)->default_value(o.priority),
      "front priority: old-sides-first or shortest-side-first")(
      "ideal-point", po::value(&o.ideal_point)->default_value(o.ideal_point),
      "ideal-point method: improved or standard")("no-enhance", "skip edge swaps and smoothing")(
      "no-thin-refinement", "keep the size across faces narrower than it (by default it is "
                            "brought down to at most twice their width: fewer slivers, more "
                            "triangles) and the nodes across strips one row wide (by default "
                            "they alternate)")("thin-refinement", "the default (kept for scripts)")(
      "check-3d", "check every new triangle against its face's mesh in 3D (by default only "
                  "where the parametrization is distorted)")(
      "report", po::value(&o.report), "write a JSON report (per face, stages, quality, checks)")(
      "allow-partial", "write the mesh even when faces failed or checks failed")(
      "no-self-intersection-check", "skip the (costly) self-intersection test and its repair")(
      "repair-rounds", po::value(&o.repair_rounds)->default_value(o.repair_rounds),
      "times the faces around intersecting triangles are meshed again, finer (0: none)")(
      "drop-duplicates", "leave out the later face of each pair that lies on one another in "
                         "the CAD (a face given twice) instead of refusing the model")(
      "max-triangles", po::value(&o.max_triangles)->default_value(5e7, "5e7"),
      "refuse sizes that would give more triangles")(
      "min-quality", po::value(&o.min_quality)->value_name("G"),
      "fail (exit 3, nothing written unless --allow-partial) if triangles with gamma = "
      "2 r_in / R_circ below G remain, naming their faces")("quiet,q", "print nothing but errors")(
      "verbose,v", "print OpenCASCADE's messages too");
  return d;
}

// The reading options' checks, after parsing.
inline void finish_read_options(AFSM::Cad_read_options& r, const po::variables_map& vm,
                                const std::string& solids, const std::string& sew) {
  if (sew == "auto")
    r.sew = AFSM::Cad_read_options::Sewing::automatic;
  else if (sew == "yes")
    r.sew = AFSM::Cad_read_options::Sewing::always;
  else if (sew == "no")
    r.sew = AFSM::Cad_read_options::Sewing::never;
  else
    throw Usage_error("--sew must be auto, yes or no, not '" + sew + "'");
  if (!(r.scale > 0) || !std::isfinite(r.scale))
    throw Usage_error("--scale must be a positive number");
  if (!solids.empty())
    r.solids = parse_id_list(solids, "solids");
  r.heal = vm.count("heal") > 0;
  r.remove_stray_cavities = vm.count("keep-stray-cavities") == 0;
}

inline void finish_auto_options(Auto_options& a, const po::variables_map& vm) {
  for (const char* k : {"lmin", "lmax"})
    if (vm.count(k) && !(vm[k].as<double>() > 0 && std::isfinite(vm[k].as<double>())))
      throw Usage_error(std::string("--") + k + " must be a positive number");
  if (vm.count("lmin"))
    a.lmin = vm["lmin"].as<double>();
  if (vm.count("lmax"))
    a.lmax = vm["lmax"].as<double>();
  if (a.lmin && a.lmax && *a.lmin > *a.lmax)
    throw Usage_error("--lmin must not exceed --lmax");
  if (!(a.angle_degrees > 0) || !(a.angle_degrees <= 180))
    throw Usage_error("--angle must be in (0, 180] degrees");
  if (!(a.slope > 0) || !std::isfinite(a.slope))
    throw Usage_error("--slope must be a positive number (the size's growth per unit length)");
}

// Without -o: the input's name with another ending, in the current folder.
inline std::string default_output(const std::string& input, const std::string& ending) {
  std::string name =
      input.substr(input.find_last_of('/') == std::string::npos ? 0 : input.find_last_of('/') + 1);
  const auto dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0)
    name.resize(dot);
  return name + ending;
}

// `args` by `d`, the one positional argument going to `input`.
inline po::variables_map parse_command(const std::vector<std::string>& args,
                                       const po::options_description& d, std::string& input) {
  po::options_description hidden;
  hidden.add_options()("input", po::value(&input));
  po::options_description all;
  all.add(d).add(hidden);
  po::positional_options_description pos;
  pos.add("input", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw Usage_error(e.what());
  }
  return vm;
}

/// The options of `afsm mesh`, or nothing when --help was asked (and printed).
inline std::optional<Mesh_options> parse_mesh_options(const std::vector<std::string>& args) {
  Mesh_options o;
  std::string faces, solids, sew;
  po::options_description d = mesh_option_descriptions(o, faces);
  d.add(read_option_descriptions(o.read, solids, sew)).add(auto_option_descriptions(o.automatic));
  const po::variables_map vm = parse_command(args, d, o.input);
  if (vm.count("help")) {
    std::cout << mesh_usage() << "\n" << d << "\n";
    return std::nullopt;
  }
  if (o.input.empty())
    throw Usage_error("no INPUT file given");
  if (o.output.empty())
    o.output = default_output(o.input, ".msh");
  if (!AFSM::is_supported_mesh_format(o.output))
    throw Usage_error(o.output + ": unknown mesh format (use .msh, .vtk, .vtu, .mesh, .off, .stl, "
                                 ".obj or .ply)");
  if (vm.count("size") && vm.count("sizing"))
    throw Usage_error("give --size or --sizing, not both");
  if (vm.count("size")) {
    o.size = vm["size"].as<double>();
    if (!(*o.size > 0) || !std::isfinite(*o.size))
      throw Usage_error("--size must be a positive number");
  }
  if (!(o.relative_size > 0) || !(o.relative_size < 10))
    throw Usage_error("--relative-size must be a positive fraction of the diagonal");
  if (o.priority != "old-sides-first" && o.priority != "shortest-side-first")
    throw Usage_error("--priority must be old-sides-first or shortest-side-first, not '" +
                      o.priority + "'");
  if (o.ideal_point != "improved" && o.ideal_point != "standard")
    throw Usage_error("--ideal-point must be improved or standard, not '" + o.ideal_point + "'");
  finish_read_options(o.read, vm, solids, sew);
  finish_auto_options(o.automatic, vm);
  // The automatic size unless a size is given: a new user's first run should follow the
  // geometry's curvature and small features, not a fraction of the diagonal.
  const bool size_given =
      vm.count("size") || vm.count("sizing") || !vm["relative-size"].defaulted();
  if (vm.count("auto") && size_given)
    throw Usage_error("give one of --size, --relative-size, --sizing and --auto");
  o.automatic.enabled = !size_given;
  const bool auto_options = vm.count("lmin") || vm.count("lmax") || !vm["angle"].defaulted() ||
                            !vm["slope"].defaulted() || vm.count("group") ||
                            vm.count("raster-boxes") || vm.count("raster-cells");
  if (auto_options && !o.automatic.enabled)
    throw Usage_error("--lmin, --lmax, --angle, --slope, --group, --raster-boxes and "
                      "--raster-cells go with the automatic size, not with --size, "
                      "--relative-size or --sizing");
  if (vm.count("time-limit")) {
    o.time_limit = vm["time-limit"].as<double>();
    if (!(o.time_limit > 0) || !std::isfinite(o.time_limit))
      throw Usage_error("--time-limit must be a positive number of seconds");
  }
  if (!(o.max_triangles > 0))
    throw Usage_error("--max-triangles must be positive");
  if (!(o.min_quality >= 0 && o.min_quality <= 1))
    throw Usage_error("--min-quality must be a gamma between 0 and 1");
  if (!faces.empty())
    o.faces = parse_id_list(faces, "faces");
  o.enhance = vm.count("no-enhance") == 0;
  o.thin_faces = vm.count("no-thin-refinement") == 0;
  o.check_3d = vm.count("check-3d") > 0;
  o.allow_partial = vm.count("allow-partial") > 0;
  o.self_intersections = vm.count("no-self-intersection-check") == 0;
  o.drop_duplicates = vm.count("drop-duplicates") > 0;
  if (o.repair_rounds > 10)
    throw Usage_error("--repair-rounds must be at most 10 (each halves the size again)");
  o.quiet = vm.count("quiet") > 0;
  o.verbose = vm.count("verbose") > 0;
  return o;
}

struct Rasterize_options {
  std::string input, output;
  bool quiet = false, verbose = false;
  AFSM::Cad_read_options read;
  Auto_options automatic;
};

inline const char* rasterize_usage() {
  return R"(Usage: afsm rasterize INPUT [-o SIZES.yaml] [options]

Rasterizes the curves and faces of a CAD model (paper section 6): curves split by Lmin, Lmax
and the angle between end tangents, faces probed by iso-curves with the angle between end
normals and scanned inside their trimming loops; the raster boxes refine a Cartesian
background mesh (octree, balanced 2:1, graded by --slope). SIZES.yaml (default: INPUT's name
with _sizes.yaml, in the current folder) is a sizing file:
`afsm mesh INPUT -o OUT --sizing SIZES.yaml` meshes with it, as `--auto` would.

Examples:
  afsm rasterize wing.step -o wing_sizes.yaml --raster-cells wing_cells.vtk
  afsm rasterize plane.step -o sizes.yaml --lmin 4 --lmax 50 --group "ADTs;names=ADT*;lmin=0.5;lmax=5"
)";
}

/// The options of `afsm rasterize`, or nothing when --help was asked (and printed).
inline std::optional<Rasterize_options>
parse_rasterize_options(const std::vector<std::string>& args) {
  Rasterize_options o;
  std::string solids, sew;
  po::options_description d("Options");
  d.add_options()("help,h", "print this help")("output,o", po::value(&o.output),
                                               "the sizing file to write (YAML)")(
      "quiet,q", "print nothing but errors")("verbose,v", "print OpenCASCADE's messages too");
  d.add(read_option_descriptions(o.read, solids, sew)).add(auto_option_descriptions(o.automatic));
  const po::variables_map vm = parse_command(args, d, o.input);
  if (vm.count("help")) {
    std::cout << rasterize_usage() << "\n" << d << "\n";
    return std::nullopt;
  }
  if (o.input.empty())
    throw Usage_error("no INPUT file given");
  if (o.output.empty())
    o.output = default_output(o.input, "_sizes.yaml");
  finish_read_options(o.read, vm, solids, sew);
  finish_auto_options(o.automatic, vm);
  o.automatic.enabled = true;
  o.quiet = vm.count("quiet") > 0;
  o.verbose = vm.count("verbose") > 0;
  return o;
}

inline const char* general_usage() {
  return R"(Usage: afsm COMMAND [options]

Commands:
  mesh INPUT [-o OUTPUT] [options] mesh a CAD model (afsm mesh --help for the options)
  rasterize INPUT [-o SIZES.yaml]  the automatic size of a model as a sizing file
  info INPUT [--heal] [--face IDS]  print the model: format, unit, solids, faces and their
                                   surface types, and what validation finds
  grade MESH [--cad MODEL] [--size H]  the figures of any mesher's triangle mesh as JSON
  --help                           print this help
  --version                        print the version
)";
}

} // namespace afsm_tool

#endif
