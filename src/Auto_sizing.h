// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TOOL_AUTO_SIZING_H
#define CGAL_AFSM_TOOL_AUTO_SIZING_H

// The automatic size of `afsm mesh --auto` and `afsm rasterize`: the rasterization parameters
// (defaults from the bounding box), the groups given on the command line resolved against the
// model (face and edge ids, solid ids, STEP names), and the files the background is written to.

#include <CGAL/Advancing_front_surface_mesher/IO/write_background_vtk.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/read_cad.h>
#include <CGAL/Advancing_front_surface_mesher/Rasterization/Rasterize_brep.h>

#include "Command_line.h"
#include "Run_report.h"
#include "Write_file.h"

#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fnmatch.h>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace afsm_tool {

/// Lmax = diagonal / 40 and Lmin = diagonal / 500 unless given.
inline AFSM::Rasterization_parameters rasterization_parameters(const Auto_options& o,
                                                               double diagonal) {
  AFSM::Rasterization_parameters p{o.lmin.value_or(diagonal / 500), o.lmax.value_or(diagonal / 40),
                                   o.angle_degrees * M_PI / 180};
  if (o.lmin && !o.lmax && p.max_length < p.min_length)
    p.max_length = p.min_length;
  if (o.lmax && !o.lmin && p.min_length > p.max_length)
    p.min_length = p.max_length;
  try {
    p.check();
  } catch (const std::invalid_argument& e) {
    throw Usage_error(std::string("--lmin, --lmax, --angle: ") + e.what());
  }
  if (!(o.slope > 0) || !std::isfinite(o.slope))
    throw Usage_error("--slope must be a positive number (the size's growth per unit length)");
  return p;
}

/// `NAME;faces=0-3,7;edges=4;solids=1;names=Wing*;lmin=0.5;lmax=5;angle=10`: the name first,
/// then any of the selectors and parameters; parameters not given are the defaults.
struct Group_spec {
  std::string name;
  std::vector<std::size_t> faces, edges, solids;
  std::vector<std::string> names;
  std::optional<double> lmin, lmax, angle_degrees;
};

inline Group_spec parse_group(const std::string& text) {
  Group_spec g;
  std::stringstream ss(text);
  std::string item;
  bool first = true;
  while (std::getline(ss, item, ';')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      if (!first)
        throw Usage_error("--group '" + text + "': '" + item + "' is not key=value");
      g.name = item;
      first = false;
      continue;
    }
    first = false;
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    auto number = [&]() {
      if (const std::optional<double> x = positive_number(value))
        return *x;
      throw Usage_error("--group '" + text + "': " + key + " must be a positive number");
    };
    if (key == "faces")
      g.faces = parse_id_list(value, "group faces");
    else if (key == "edges")
      g.edges = parse_id_list(value, "group edges");
    else if (key == "solids")
      g.solids = parse_id_list(value, "group solids");
    else if (key == "names")
      g.names.push_back(value);
    else if (key == "lmin")
      g.lmin = number();
    else if (key == "lmax")
      g.lmax = number();
    else if (key == "angle")
      g.angle_degrees = number();
    else
      throw Usage_error("--group '" + text + "': unknown key '" + key +
                        "' (faces, edges, solids, names, lmin, lmax, angle)");
  }
  if (g.faces.empty() && g.edges.empty() && g.solids.empty() && g.names.empty())
    throw Usage_error("--group '" + text +
                      "' selects nothing (give faces, edges, solids or names)");
  return g;
}

/// The groups as face and edge ids of `brep`, with their parameters.
template <class Traits>
std::vector<AFSM::Rasterization_group> resolve_groups(const std::vector<std::string>& specs,
                                                      const AFSM::Cad_model& m, const Traits& brep,
                                                      const AFSM::Rasterization_parameters& p) {
  std::vector<AFSM::Rasterization_group> out;
  TopTools_IndexedMapOfShape solids, faces;
  TopExp::MapShapes(m.shape, TopAbs_SOLID, solids);
  TopExp::MapShapes(m.shape, TopAbs_FACE, faces);
  auto add_faces_of = [&](const TopoDS_Shape& s, std::vector<std::size_t>& ids) {
    for (TopExp_Explorer x(s, TopAbs_FACE); x.More(); x.Next())
      if (const auto f = brep.face_index(x.Current()))
        ids.push_back(f->id());
  };
  for (const std::string& text : specs) {
    const Group_spec g = parse_group(text);
    AFSM::Rasterization_group r;
    r.name = g.name.empty() ? text : g.name;
    r.parameters = {g.lmin.value_or(p.min_length), g.lmax.value_or(p.max_length),
                    g.angle_degrees ? *g.angle_degrees * M_PI / 180 : p.max_angle};
    if (g.lmin && !g.lmax)
      r.parameters.max_length = std::max(r.parameters.max_length, *g.lmin);
    if (g.lmax && !g.lmin)
      r.parameters.min_length = std::min(r.parameters.min_length, *g.lmax);
    try {
      r.parameters.check();
    } catch (const std::invalid_argument& e) {
      throw Usage_error("--group '" + text + "': " + e.what());
    }
    r.faces = g.faces;
    r.edges = g.edges;
    for (std::size_t s : g.solids) {
      if (s >= std::size_t(solids.Extent()))
        throw Usage_error("--group '" + text + "': no solid " + std::to_string(s) +
                          " (the model has " + std::to_string(solids.Extent()) + ")");
      add_faces_of(solids(int(s) + 1), r.faces);
    }
    for (const std::string& pattern : g.names) {
      std::size_t matched = 0;
      auto match = [&](const std::vector<std::string>& names,
                       const TopTools_IndexedMapOfShape& map) {
        for (std::size_t i = 0; i < names.size() && i < std::size_t(map.Extent()); ++i)
          if (!names[i].empty() && fnmatch(pattern.c_str(), names[i].c_str(), 0) == 0) {
            add_faces_of(map(int(i) + 1), r.faces);
            ++matched;
          }
      };
      match(m.solid_names, solids);
      match(m.face_names, faces);
      if (matched == 0)
        throw Usage_error("--group '" + text + "': no solid or face is named '" + pattern + "' (" +
                          m.path + " names " + std::to_string(m.named_entities()) +
                          " solids and faces)");
    }
    for (std::size_t f : r.faces)
      if (f >= brep.number_of_faces())
        throw Usage_error("--group '" + text + "': no face " + std::to_string(f) +
                          " (the model has " + std::to_string(brep.number_of_faces()) + ")");
    for (std::size_t e : r.edges)
      if (e >= brep.number_of_edges())
        throw Usage_error("--group '" + text + "': no edge " + std::to_string(e) +
                          " (the model has " + std::to_string(brep.number_of_edges()) + ")");
    out.push_back(r);
  }
  return out;
}

/// The background as a sizing file (`afsm mesh --sizing` reads it back): its default size as
/// the background, its domain, slope and boxes; the octree is rebuilt from them as it was.
template <class Cartesian>
void write_sizing_file(std::ostream& os, const Cartesian& c, const std::string& source) {
  os.precision(17);
  const CGAL::Bbox_3 d = c.domain();
  os << "# The automatic size of " << source << " (afsm rasterize): raster boxes of\n"
     << "# the curves and faces, refined into a Cartesian background.\n"
     << "background: " << c.default_size() << "\ncartesian_background:\n  domain: [[" << d.xmin()
     << ", " << d.ymin() << ", " << d.zmin() << "], [" << d.xmax() << ", " << d.ymax() << ", "
     << d.zmax() << "]]\n  slope: " << c.slope() << "\n  boxes:\n";
  for (const auto& b : c.boxes())
    if (std::isfinite(b.size))
      os << "    - {box: [[" << b.box.xmin() << ", " << b.box.ymin() << ", " << b.box.zmin()
         << "], [" << b.box.xmax() << ", " << b.box.ymax() << ", " << b.box.zmax()
         << "]], size: " << b.size << "}\n";
}

/// The automatic size of `m`: rasterized, built into a background, written to the VTK files
/// asked for; `report` says what it took.
template <class Kernel, class Traits>
AFSM::Cartesian_background_mesh_size_3<Kernel>
automatic_size(const AFSM::Cad_model& m, const Traits& brep, const Auto_options& o,
               Auto_report& report) {
  const AFSM::Rasterization_parameters p = rasterization_parameters(o, m.diagonal);
  const std::vector<AFSM::Rasterization_group> groups = resolve_groups(o.groups, m, brep, p);
  const AFSM::Brep_rasterization r = AFSM::rasterize_brep(brep, p, groups);
  const auto start = std::chrono::steady_clock::now();
  AFSM::Cartesian_background_mesh_size_3<Kernel> c =
      AFSM::make_cartesian_background<Kernel>(r, p.max_length, o.slope);
  report.used = true;
  report.lmin = p.min_length;
  report.smallest_lmin = p.min_length;
  for (const AFSM::Rasterization_group& g : groups)
    report.smallest_lmin = std::min(report.smallest_lmin, g.parameters.min_length);
  report.lmax = p.max_length;
  report.angle_degrees = o.angle_degrees;
  report.slope = o.slope;
  report.groups = groups.size();
  report.curve_boxes = r.curve_boxes;
  report.surface_boxes = r.surface_boxes;
  report.seconds_rasterize = r.seconds;
  report.seconds_octree =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.leaves = c.number_of_leaves();
  report.corners = c.number_of_corners();
  const double side = c.domain().xmax() - c.domain().xmin();
  std::vector<double> ratio;
  ratio.reserve(r.boxes.size());
  for (const AFSM::Raster_box& b : r.boxes) {
    const typename Kernel::Point_3 centre(0.5 * (b.box.xmin() + b.box.xmax()),
                                          0.5 * (b.box.ymin() + b.box.ymax()),
                                          0.5 * (b.box.zmin() + b.box.zmax()));
    ratio.push_back(side / double(std::uint64_t(1) << c.level_at(centre)) / b.length);
  }
  report.cell_over_length = AFSM::internal::quantiles_of(ratio);
  if (!o.boxes_vtk.empty())
    write_atomically(o.boxes_vtk, "raster boxes",
                     [&](std::ostream& os) { AFSM::write_raster_boxes_vtk(os, r.boxes); });
  if (!o.cells_vtk.empty())
    write_atomically(o.cells_vtk, "background cells",
                     [&](std::ostream& os) { AFSM::write_background_cells_vtk(os, c); });
  return c;
}

} // namespace afsm_tool

#endif
