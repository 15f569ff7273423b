// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TOOL_RUN_REPORT_H
#define CGAL_AFSM_TOOL_RUN_REPORT_H

// What one `afsm mesh` run did, as the closing summary a user reads and as the JSON report a
// script reads (nlohmann::ordered_json, written to a temporary file and renamed).

#include "Solid_checks.h"
#include "Write_file.h"

#include <CGAL/Advancing_front_surface_mesher/Mesh_quality.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_result.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/read_cad.h>
#include <CGAL/Advancing_front_surface_mesher/Quality_by_face.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace afsm_tool {

namespace AFSM = CGAL::Advancing_front_surface_mesher;

/// What the automatic size was made of.
struct Auto_report {
  bool used = false;
  double lmin = 0, lmax = 0, angle_degrees = 0, slope = 0;
  /// The smallest Lmin of the model's and its groups' (the floor of the curvature's sizes).
  double smallest_lmin = 0;
  std::size_t groups = 0, curve_boxes = 0, surface_boxes = 0, leaves = 0, corners = 0;
  double seconds_rasterize = 0, seconds_octree = 0;
  /// The side of the leaf holding a raster box's centre over the box's sample length.
  AFSM::Quantiles cell_over_length;
  /// |h(a) - h(b)| / |a - b| over the mesh's edges (the gradation the mesh saw).
  AFSM::Quantiles size_slope;
};

inline nlohmann::ordered_json auto_json(const Auto_report& a);

// A model may need many CAD repairs: the summary and the error stream show the first ones, the
// report all of them.
constexpr std::size_t shown_cad_repairs = 10;

struct Run_report {
  std::string input, output;
  Auto_report automatic;
  AFSM::Cad_model model;
  double size = 0;    ///< the target size, or the background size of a sizing file
  std::string sizing; ///< the sizing file, if one was given
  std::size_t requested_faces = 0;
  AFSM::Mesher_result result;
  AFSM::Mesh_quality quality;
  AFSM::Quality_by_group by_face; ///< gamma per CAD face, counted below 0.3, the worst triangles
  double min_quality = 0;         ///< --min-quality (0: none)
  AFSM::Quality_by_group below_min_quality; ///< per face, counted below --min-quality
  std::vector<Solid_check> solids;
  std::vector<std::pair<std::string, double>> seconds; ///< per stage, in order
  bool written = false, success = false, interrupted = false, self_intersections_checked = true;
  double time_limit = 0;  ///< --time-limit, seconds (0: none)
  bool timed_out = false; ///< the time limit stopped the faces still being meshed
  int exit_code = 0;

  std::size_t meshed_faces() const {
    std::size_t n = 0;
    for (const auto& f : result.faces)
      n += f.status == AFSM::Face_status::meshed;
    return n;
  }
  /// Faces left out by --drop-duplicates: (dropped, the face it lies on).
  std::vector<std::pair<std::size_t, std::size_t>> dropped_faces;
  /// What the B-rep adapter mended while indexing the model (a pole's missing edge).
  std::vector<std::string> cad_repairs;

  /// A failed run that the CAD explains: every face that failed refused for a named fault of
  /// its own (validation, a boundary crossing itself), or, with every requested face meshed,
  /// a failed check with both faces of a defect in the solid that failed.
  bool cad_at_fault() const {
    if (result.failed_faces() > 0)
      return std::all_of(result.faces.begin(), result.faces.end(), [](const auto& f) {
        return f.status == AFSM::Face_status::meshed || f.status == AFSM::Face_status::not_meshed ||
               f.status == AFSM::Face_status::invalid_brep;
      });
    for (const Solid_check& s : solids) {
      if (s.passed())
        continue;
      for (const AFSM::Cad_defect& d : result.cad_defects)
        if (std::count(s.face_ids.begin(), s.face_ids.end(), d.faces[0]) &&
            std::count(s.face_ids.begin(), s.face_ids.end(), d.faces[1]))
          return true;
    }
    return false;
  }
  bool checks_passed() const {
    for (const Solid_check& s : solids)
      if (!s.passed())
        return false;
    return true;
  }
  std::size_t triangles_below_min_quality() const {
    std::size_t n = 0;
    for (const AFSM::Shape_tally& t : below_min_quality.groups)
      n += t.below;
    return n;
  }
};

inline nlohmann::ordered_json tally_json(const AFSM::Shape_tally& t) {
  return {{"triangles", t.triangles},
          {"min", t.triangles ? t.gamma_min : 0.0},
          {"below_0_3", t.share_below()},
          {"histogram", t.histogram}};
}

/// The gamma histogram of the whole mesh, of each surface type, and the worst triangles with
/// their face and place.
inline void shape_json(const Run_report& r, nlohmann::ordered_json& quality) {
  AFSM::Shape_tally all;
  std::map<std::string, AFSM::Shape_tally> by_type;
  for (std::size_t f = 0; f < r.by_face.groups.size(); ++f) {
    const AFSM::Shape_tally& t = r.by_face.groups[f];
    if (t.triangles == 0)
      continue;
    for (AFSM::Shape_tally* s : {&all, &by_type[r.result.faces[f].surface_type]}) {
      s->triangles += t.triangles;
      s->below += t.below;
      s->gamma_min = std::min(s->gamma_min, t.gamma_min);
      for (int b = 0; b < AFSM::Shape_tally::bins; ++b)
        s->histogram[b] += t.histogram[b];
    }
  }
  quality["gamma_histogram"] = all.histogram;
  nlohmann::ordered_json types = nlohmann::ordered_json::object();
  for (const auto& [type, t] : by_type)
    types[type] = tally_json(t);
  quality["by_surface_type"] = types;
  nlohmann::ordered_json worst = nlohmann::ordered_json::array();
  for (const AFSM::Poor_triangle& p : r.by_face.worst)
    worst.push_back({{"face", p.group},
                     {"surface", r.result.faces[p.group].surface_type},
                     {"gamma", p.gamma},
                     {"centroid", p.centroid}});
  quality["worst_triangles"] = worst;
}

/// " 3 7 12 ... and 40 more": the first `shown` of `faces`.
inline std::string face_list(const std::vector<std::size_t>& faces, std::size_t shown) {
  std::ostringstream os;
  for (std::size_t i = 0; i < faces.size() && i < shown; ++i)
    os << " " << faces[i];
  if (faces.size() > shown)
    os << " and " << faces.size() - shown << " more";
  return os.str();
}

/// "face 3 (plane): 12 below 0.3, min 0.041; ...": the faces holding the most triangles below
/// the tally's threshold, at most `shown`.
inline std::string poorest_faces(const Run_report& r, const AFSM::Quality_by_group& q,
                                 double threshold, std::size_t shown) {
  std::vector<std::size_t> faces;
  for (std::size_t f = 0; f < q.groups.size(); ++f)
    if (q.groups[f].below > 0)
      faces.push_back(f);
  std::stable_sort(faces.begin(), faces.end(), [&](std::size_t a, std::size_t b) {
    return q.groups[a].below > q.groups[b].below;
  });
  std::ostringstream os;
  for (std::size_t i = 0; i < faces.size() && i < shown; ++i) {
    const AFSM::Shape_tally& t = q.groups[faces[i]];
    char line[160];
    std::snprintf(line, sizeof line, "%sface %zu (%s): %zu below %.3g, min %.3f", i ? "; " : "",
                  faces[i], r.result.faces[faces[i]].surface_type.c_str(), t.below, threshold,
                  t.gamma_min);
    os << line;
  }
  if (faces.size() > shown)
    os << "; " << faces.size() - shown << " more faces";
  return os.str();
}

inline nlohmann::ordered_json quantiles_json(const AFSM::Quantiles& q) {
  return {{"min", q.min},       {"p1", q.p1},     {"p5", q.p5},
          {"median", q.median}, {"mean", q.mean}, {"max", q.max}};
}

inline nlohmann::ordered_json cavities_json(const AFSM::Cad_model& m) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const AFSM::Stray_cavity& c : m.stray_cavities)
    a.push_back({{"solid", c.solid}, {"shell", c.shell}, {"faces", c.faces}});
  return a;
}

inline nlohmann::ordered_json to_json(const Run_report& r) {
  nlohmann::ordered_json j;
  j["input"] = r.input;
  j["output"] = r.output;
  j["written"] = r.written;
  j["success"] = r.success;
  j["interrupted"] = r.interrupted;
  j["time_limit"] = r.time_limit;
  j["timed_out"] = r.timed_out;
  j["exit_code"] = r.exit_code;
  j["model"] = {{"format", r.model.format},
                {"file_unit", r.model.file_unit},
                {"unit_in_metres", r.model.unit_in_metres},
                {"solids", r.model.solids},
                {"shells", r.model.shells},
                {"faces", r.model.faces},
                {"free_edges_read", r.model.free_edges_read},
                {"free_edges", r.model.free_edges},
                {"healed", r.model.healed},
                {"sewn", r.model.sewn},
                {"sewing_tolerance", r.model.sewing_tolerance},
                {"stray_cavities", cavities_json(r.model)},
                {"cavities_removed", r.model.cavities_removed},
                {"diagonal", r.model.diagonal},
                {"area", r.model.area}};
  j["size"] = r.size;
  j["sizing"] = r.sizing;
  if (r.automatic.used)
    j["automatic_size"] = auto_json(r.automatic);
  j["requested_faces"] = r.requested_faces;
  j["meshed_faces"] = r.meshed_faces();
  j["failed_faces"] = r.result.failed_faces();
  j["fallback_faces"] = r.result.fallback_faces();
  j["boundary_splits"] = r.result.boundary_splits;
  std::size_t checks_3d = 0, rejected_3d = 0;
  for (const auto& f : r.result.faces) {
    checks_3d += f.checks_3d;
    rejected_3d += f.rejected_3d;
  }
  j["check_3d"] = {{"candidates", checks_3d}, {"rejected", rejected_3d}};
  j["intersection_repair"] = {{"pairs_found", r.result.intersecting_pairs_found},
                              {"pairs_left", r.result.intersecting_pairs_left},
                              {"rounds", r.result.repair_rounds},
                              {"refinement_zones", r.result.refinement_zones},
                              {"fold_guarded_faces", r.result.fold_guarded_faces}};
  j["thin_strips"] = {{"faces", r.result.thin_faces},
                      {"zones", r.result.thin_strip_zones},
                      {"staggered_edges", r.result.staggered_edges}};
  nlohmann::ordered_json defects = nlohmann::ordered_json::array();
  for (const AFSM::Cad_defect& d : r.result.cad_defects)
    defects.push_back({{"kind", d.kind_name()},
                       {"faces", {d.faces[0], d.faces[1]}},
                       {"measure", d.measure},
                       {"triangle_pairs", d.triangle_pairs},
                       {"description", d.description()}});
  j["cad_defects"] = defects;
  nlohmann::ordered_json close = nlohmann::ordered_json::array();
  for (const AFSM::Close_sheets& c : r.result.close_sheets)
    close.push_back({{"faces", {c.faces[0], c.faces[1]}},
                     {"clearance", c.clearance},
                     {"sagitta", c.sagitta},
                     {"size", c.size},
                     {"needed_size", c.needed_size},
                     {"triangle_pairs", c.triangle_pairs},
                     {"description", c.description()}});
  j["close_sheets"] = close;
  nlohmann::ordered_json dropped = nlohmann::ordered_json::array();
  for (const auto& [f, g] : r.dropped_faces)
    dropped.push_back({{"face", f}, {"lies_on", g}});
  j["dropped_faces"] = dropped;
  j["cad_repairs"] = r.cad_repairs;
  j["vertices"] = r.result.vertices;
  j["triangles"] = r.result.triangles;
  j["boundary_edges"] = r.quality.boundary_edges;
  j["nonmanifold_edges"] = r.quality.nonmanifold_edges;
  const auto& q = r.quality;
  j["quality"] = {{"min_angle", q.min_angle},
                  {"max_angle", q.max_angle},
                  {"gamma", quantiles_json(q.gamma)},
                  {"gamma_below_0_3", q.gamma_below_0_3},
                  {"edge_length", quantiles_json(q.edge_length)},
                  {"size_conformity", q.size_conformity},
                  {"degenerate_triangles", q.degenerate_triangles}};
  shape_json(r, j["quality"]);
  if (r.min_quality > 0)
    j["quality"]["below_min_quality"] = {{"min_quality", r.min_quality},
                                         {"triangles", r.triangles_below_min_quality()}};
  for (const auto& [stage, t] : r.seconds)
    j["seconds"][stage] = t;
  nlohmann::ordered_json solids = nlohmann::ordered_json::array();
  for (const Solid_check& s : r.solids)
    solids.push_back({{"solid", s.solid},
                      {"closed_expected", s.closed_expected},
                      {"shell", s.shell},
                      {"reoriented", s.reoriented},
                      {"faces", s.faces},
                      {"face_ids", s.face_ids},
                      {"triangles", s.triangles},
                      {"boundary_edges", s.boundary_edges},
                      {"nonmanifold_edges", s.nonmanifold_edges},
                      {"misoriented_edges", s.misoriented_edges},
                      {"volume", s.volume},
                      {"self_intersecting_pairs", s.self_intersecting_pairs},
                      {"intersecting_faces", s.intersecting_faces},
                      {"passed", s.passed()}});
  j["solids"] = solids;
  nlohmann::ordered_json faces = nlohmann::ordered_json::array();
  for (const auto& f : r.result.faces) {
    if (f.status == AFSM::Face_status::not_meshed)
      continue;
    nlohmann::ordered_json jf = {{"face", f.face},
                                 {"surface", f.surface_type},
                                 {"status", AFSM::to_string(f.status)},
                                 {"triangles", f.triangles},
                                 {"peak_front_size", f.peak_front_size}};
    if (!f.reason.empty())
      jf["reason"] = f.reason;
    if (f.stall.rule != AFSM::Face_report::Stall::none) {
      // Where the front stopped short, as data (the reason says it in words).
      nlohmann::ordered_json js = {{"rule", AFSM::to_string(f.stall.rule)},
                                   {"open_sides", f.stall.open_sides}};
      if (f.stall.located) {
        js["uv"] = f.stall.uv;
        js["xyz"] = f.stall.point;
      }
      jf["stall"] = js;
    }
    if (f.fallback_sides > 0)
      jf["fallback"] = {{"sides", f.fallback_sides}, {"nodes", f.fallback_nodes}};
    if (f.checks_3d > 0)
      jf["check_3d"] = {{"candidates", f.checks_3d}, {"rejected", f.rejected_3d}};
    if (f.face < r.by_face.groups.size() && r.by_face.groups[f.face].triangles > 0)
      jf["gamma"] = tally_json(r.by_face.groups[f.face]);
    faces.push_back(jf);
  }
  j["faces"] = faces;
  return j;
}

inline void write_json(const std::string& path, const nlohmann::ordered_json& j) {
  write_atomically(path, "report", [&](std::ostream& os) { os << j.dump(2) << "\n"; });
}

/// One line per cavity that touches its solid's outer shell ("" when there is none).
inline std::string describe_stray_cavities(const AFSM::Cad_model& m) {
  std::ostringstream os;
  for (const AFSM::Stray_cavity& c : m.stray_cavities) {
    os << "  CAD DEFECT solid " << c.solid << ": cavity shell " << c.shell << " (faces";
    for (std::size_t i = 0; i < c.faces.size() && i < 8; ++i)
      os << " " << c.faces[i];
    os << (c.faces.size() > 8 ? " ..." : "") << ") is not strictly inside the outer shell: "
       << (m.cavities_removed ? "removed (--keep-stray-cavities keeps it)"
                              : "kept, its mesh overlaps the outer shell's")
       << "\n";
  }
  return os.str();
}

inline nlohmann::ordered_json auto_json(const Auto_report& a) {
  return {{"lmin", a.lmin},
          {"lmax", a.lmax},
          {"angle_degrees", a.angle_degrees},
          {"slope", a.slope},
          {"groups", a.groups},
          {"curve_boxes", a.curve_boxes},
          {"surface_boxes", a.surface_boxes},
          {"leaves", a.leaves},
          {"corners", a.corners},
          {"seconds_rasterize", a.seconds_rasterize},
          {"seconds_octree", a.seconds_octree},
          {"cell_over_sample_length", quantiles_json(a.cell_over_length)},
          {"size_slope_along_edges", quantiles_json(a.size_slope)}};
}

inline void print_auto_summary(std::ostream& os, const Auto_report& a) {
  char line[512];
  std::snprintf(line, sizeof line,
                "  automatic size: Lmin %.4g, Lmax %.4g, angle %.3g deg, slope %.3g, %zu groups\n"
                "  rasterized: %zu curve and %zu surface boxes in %.2f s; background %zu cells "
                "in %.2f s, cell / sample length median %.2f (p5 %.2f, max %.2f)\n",
                a.lmin, a.lmax, a.angle_degrees, a.slope, a.groups, a.curve_boxes, a.surface_boxes,
                a.seconds_rasterize, a.leaves, a.seconds_octree, a.cell_over_length.median,
                a.cell_over_length.p5, a.cell_over_length.max);
  os << line;
}

/// What failed, a line each, for --quiet (whose error stream must still say why).
inline void print_failures(std::ostream& os, const Run_report& r) {
  std::size_t shown = 0, failed = 0;
  for (const auto& f : r.result.faces)
    if (f.status != AFSM::Face_status::meshed && f.status != AFSM::Face_status::not_meshed &&
        failed++ < shown_cad_repairs) {
      os << "afsm: " << r.input << ": face " << f.face << " (" << f.surface_type
         << ") failed: " << AFSM::to_string(f.status) << ": " << f.reason << "\n";
      ++shown;
    }
  if (failed > shown)
    os << "afsm: " << r.input << ": " << failed - shown << " more faces failed\n";
  if (r.timed_out)
    os << "afsm: " << r.input << ": time limit of " << r.time_limit << " s reached\n";
  if (const std::size_t n = r.triangles_below_min_quality(); n > 0)
    os << "afsm: " << r.input << ": " << n << " triangles with gamma below " << r.min_quality
       << " (--min-quality): " << poorest_faces(r, r.below_min_quality, r.min_quality, 10) << "\n";
  for (const Solid_check& s : r.solids)
    if (!s.passed())
      os << "afsm: " << r.input << ": check failed on "
         << (s.closed_expected ? "solid " : "open faces ") << s.solid << ": " << s.problems()
         << "\n";
  for (const AFSM::Close_sheets& c : r.result.close_sheets)
    os << "afsm: " << r.input << ": close sheets: " << c.description() << "\n";
  if (!r.written && !r.interrupted)
    os << "afsm: " << r.input << ": not written (use --allow-partial to write it anyway)\n";
}

inline void print_summary(std::ostream& os, const Run_report& r) {
  char line[512];
  const auto& q = r.quality;
  os << "afsm: " << r.input << " (" << r.model.format;
  if (!r.model.file_unit.empty())
    os << ", file unit " << r.model.file_unit;
  os << "): " << r.model.solids << " solids, " << r.model.faces << " faces"
     << (r.model.healed ? ", healed" : "") << (r.model.sewn ? ", sewn" : "") << "\n"
     << describe_stray_cavities(r.model);
  if (r.automatic.used)
    print_auto_summary(os, r.automatic);
  std::snprintf(line, sizeof line,
                "  faces: %zu meshed, %zu failed of %zu requested; target size %.4g\n"
                "  mesh: %zu vertices, %zu triangles, %zu boundary edges, %zu non-manifold edges\n"
                "  quality: min angle %.1f deg, gamma min %.3f p1 %.3f median %.4f, "
                "%.2f %% below 0.3, size conformity %.1f %%\n",
                r.meshed_faces(), r.result.failed_faces(), r.requested_faces, r.size,
                r.result.vertices, r.result.triangles, q.boundary_edges, q.nonmanifold_edges,
                q.min_angle, q.gamma.min, q.gamma.p1, q.gamma.median, 100 * q.gamma_below_0_3,
                100 * q.size_conformity);
  os << line;
  if (q.gamma_below_0_3 > 0)
    os << "  poorest faces: " << poorest_faces(r, r.by_face, 0.3, 3) << "\n";
  if (const std::size_t n = r.triangles_below_min_quality(); n > 0)
    os << "  QUALITY FAILED: " << n << " triangles with gamma below " << r.min_quality
       << " (--min-quality): " << poorest_faces(r, r.below_min_quality, r.min_quality, 10) << "\n";
  std::vector<std::size_t> stopped;
  for (const auto& f : r.result.faces) {
    if (f.status == AFSM::Face_status::stopped)
      stopped.push_back(f.face);
    else if (f.status != AFSM::Face_status::meshed && f.status != AFSM::Face_status::not_meshed)
      os << "  FAILED face " << f.face << " (" << f.surface_type
         << "): " << AFSM::to_string(f.status) << ": " << f.reason << "\n";
  }
  // What a stopped face has to say is the same for each: one line, not one per face.
  if (!stopped.empty())
    os << "  STOPPED: " << stopped.size() << " faces not meshed, the run was "
       << (r.timed_out ? "at its time limit" : "interrupted") << " before they were done: faces"
       << face_list(stopped, 20) << "\n";
  if (r.timed_out)
    os << "  TIME LIMIT of " << r.time_limit << " s reached: the faces not meshed by then failed\n";
  std::size_t fallback_sides = 0;
  for (const auto& f : r.result.faces)
    fallback_sides += f.fallback_sides;
  if (r.result.thin_faces > 0)
    os << "  thin faces: " << r.result.thin_faces << " faces narrower than the size, refined "
       << "across in " << r.result.thin_strip_zones << " places\n";
  if (r.result.staggered_edges > 0)
    os << "  thin strips: nodes of " << r.result.staggered_edges
       << " edges moved to alternate with those facing them one row across\n";
  if (r.result.boundary_splits > 0)
    os << "  boundary: " << r.result.boundary_splits << " edge segments halved where a face's "
       << "boundary polygon crossed itself or strayed from its edges\n";
  if (fallback_sides > 0)
    os << "  fallback: " << r.result.fallback_faces()
       << " faces closed by constrained Delaunay where the front "
       << "stopped (" << fallback_sides << " open sides)\n";
  if (r.result.repair_rounds > 0) {
    os << "  repair: " << r.result.intersecting_pairs_found
       << " intersecting triangle pairs after the merge; ";
    if (!r.result.fold_guarded_faces.empty()) {
      const bool one = r.result.fold_guarded_faces.size() == 1;
      os << (one ? "face" : "faces");
      for (std::size_t f : r.result.fold_guarded_faces)
        os << " " << f;
      os << (one ? " (cutting itself)" : " (cutting themselves)")
         << " meshed again with the 3D check and no swaps or smoothing, ";
    }
    if (r.result.refinement_zones > 0)
      os << "the faces around them meshed again with the size halved in "
         << r.result.refinement_zones << " places, ";
    os << r.result.repair_rounds << (r.result.repair_rounds == 1 ? " round: " : " rounds: ")
       << r.result.intersecting_pairs_left << " left\n";
  }
  for (std::size_t i = 0; i < r.cad_repairs.size() && i < shown_cad_repairs; ++i)
    os << "  CAD REPAIR: " << r.cad_repairs[i] << "\n";
  if (r.cad_repairs.size() > shown_cad_repairs)
    os << "  CAD REPAIR: " << r.cad_repairs.size() - shown_cad_repairs
       << " more (see the report)\n";
  for (const auto& [f, g] : r.dropped_faces)
    os << "  CAD REPAIR: face " << f << " left out: it lies on face " << g
       << " (--drop-duplicates)\n";
  for (const AFSM::Cad_defect& d : r.result.cad_defects)
    os << "  CAD DEFECT: " << d.description() << "\n";
  for (std::size_t i = 0; i < r.result.close_sheets.size() && i < shown_cad_repairs; ++i)
    os << "  CLOSE SHEETS: " << r.result.close_sheets[i].description() << "\n";
  if (r.result.close_sheets.size() > shown_cad_repairs)
    os << "  CLOSE SHEETS: " << r.result.close_sheets.size() - shown_cad_repairs
       << " more face pairs (see the report)\n";
  std::size_t closed = 0;
  for (const Solid_check& s : r.solids) {
    closed += s.closed_expected && s.passed();
    if (!s.passed())
      os << "  CHECK FAILED " << (s.closed_expected ? "solid " : "open faces ") << s.solid << ": "
         << s.problems() << "\n";
  }
  os << "  checks: " << closed << " closed solids watertight, manifold, outward"
     << (r.self_intersections_checked ? ", free of self-intersections" : "") << "\n";
  os << "  time:";
  double total = 0;
  for (const auto& [stage, s] : r.seconds) {
    std::snprintf(line, sizeof line, " %s %.2f s,", stage.c_str(), s);
    os << line;
    total += s;
  }
  std::snprintf(line, sizeof line, " total %.2f s\n", total);
  os << line;
  if (r.interrupted)
    os << "  interrupted: nothing written\n";
  else if (r.written)
    os << "  written: " << r.output << (r.success ? "" : " (partial: --allow-partial)") << "\n";
  else
    os << "  not written: faces, checks or --min-quality failed (use --allow-partial to write it "
          "anyway)\n";
}

} // namespace afsm_tool

#endif
