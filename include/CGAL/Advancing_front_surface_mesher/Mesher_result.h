// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_MESHER_RESULT_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_MESHER_RESULT_H

// What a run of the mesher reports: a status per face with its reason, counts, timings per
// stage, and the statistics of the ideal-point computation (paper figures 7-9).

#include <CGAL/Advancing_front_surface_mesher/Sizing/Refinement_zone.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// How the meshing of one B-rep face ended.
enum class Face_status {
  not_meshed,    ///< not requested, or not reached because the run stopped
  meshed,        ///< the front closed
  front_stalled, ///< no valid triangle could be formed for the remaining front sides
  step_limit,    ///< the number of steps exceeded the limit derived from the face's area
  invalid_front, ///< the boundary discretization gives no closable front (too few sides)
  stopped,       ///< the visitor asked to stop
  invalid_brep   ///< the CAD makes the face unfit to mesh: validation, or its boundary crosses
                 ///< itself (see the reason)
};

inline const char* to_string(Face_status s) {
  switch (s) {
  case Face_status::not_meshed:
    return "not meshed";
  case Face_status::meshed:
    return "meshed";
  case Face_status::front_stalled:
    return "front stalled";
  case Face_status::step_limit:
    return "step limit reached";
  case Face_status::invalid_front:
    return "invalid initial front";
  case Face_status::stopped:
    return "stopped";
  case Face_status::invalid_brep:
    return "invalid B-rep face";
  }
  return "unknown";
}

/// Which ideal-point computation the triangulator uses (paper section 3).
enum class Ideal_point_method {
  standard, ///< bisector in parameter space, then Newton; a diverged Newton's last iterate is used
  improved  ///< 3D midpoint, anisotropy-free normal, relaxed Newton restarts, 3D fallback
};

/// Counters of the ideal-point computation, summed over the faces.
struct Ideal_point_statistics {
  std::size_t calls = 0;             ///< ideal points computed
  std::size_t newton_iterations = 0; ///< Newton steps over all calls
  std::size_t restarts = 0;          ///< Newton restarts with a reduced relaxation factor
  std::size_t fallbacks = 0;         ///< 3D constructions with projection (all restarts failed)
  std::size_t failures = 0;          ///< calls whose result did not converge (best point used)
  /// The convergence history (paper, figure 8): the sum of log10 of the relative residual
  /// before Newton step k of any call, and how many steps k there were.
  std::array<double, 12> log10_residual_sum{};
  std::array<std::size_t, 12> residual_samples{};

  void record_residual(int step, double residual) {
    if (step < 0 || step >= int(residual_samples.size()) || !(residual < 1e300))
      return;
    log10_residual_sum[std::size_t(step)] += std::log10(std::max(residual, 1e-16));
    ++residual_samples[std::size_t(step)];
  }

  Ideal_point_statistics& operator+=(const Ideal_point_statistics& o) {
    for (std::size_t k = 0; k < residual_samples.size(); ++k) {
      log10_residual_sum[k] += o.log10_residual_sum[k];
      residual_samples[k] += o.residual_samples[k];
    }
    calls += o.calls;
    newton_iterations += o.newton_iterations;
    restarts += o.restarts;
    fallbacks += o.fallbacks;
    failures += o.failures;
    return *this;
  }
};

/// The report of one B-rep face.
struct Face_report {
  std::size_t face = 0;
  Face_status status = Face_status::not_meshed;
  std::string reason; ///< where and why, when the face failed
  std::string surface_type;
  std::size_t triangles = 0;
  std::size_t interior_nodes = 0;
  std::size_t boundary_nodes = 0;
  std::size_t peak_front_size = 0;     ///< the largest number of front sides during the run
  std::size_t rejected_candidates = 0; ///< candidate triangles found invalid
  std::size_t relaxations = 0;         ///< sides that needed relaxed criteria
  /// Candidates also checked in 3D (where the parametrization is distorted, or everywhere when
  /// asked), and those the 3D check rejected: too close to a front side, or cutting a triangle.
  std::size_t checks_3d = 0;
  std::size_t rejected_3d = 0;
  std::size_t anisotropic_sides = 0; ///< advances tried in a stretched metric (size or curvature)
  /// Front sides left open when the advancing front stopped (stalled or over its step budget)
  /// and closed by the constrained Delaunay fallback, and the nodes it added; 0 when not used.
  std::size_t fallback_sides = 0;
  std::size_t fallback_nodes = 0;
  Ideal_point_statistics ideal_point;
  /// Where and why the advancing front stopped short of closing, as data (`reason` says the
  /// same in words): the rule that stopped it, the sides left open then, and for a stall the
  /// start of the first open side in the parameter plane and in 3D.
  struct Stall {
    enum Rule {
      none,              ///< the front closed, or was not run
      no_valid_triangle, ///< a whole pass over the open sides formed no triangle
      step_budget,       ///< more steps than the face's expected triangle count allows
      work_budget,       ///< more candidate tests than the step budget allows
      too_few_sides      ///< the initial front has fewer than three sides
    } rule = none;
    std::size_t open_sides = 0;
    bool located = false; ///< whether `uv` and `point` are set
    std::array<double, 2> uv{};
    std::array<double, 3> point{};
  } stall;
};

inline const char* to_string(Face_report::Stall::Rule r) {
  switch (r) {
  case Face_report::Stall::none:
    return "none";
  case Face_report::Stall::no_valid_triangle:
    return "no valid triangle";
  case Face_report::Stall::step_budget:
    return "step budget";
  case Face_report::Stall::work_budget:
    return "work budget";
  case Face_report::Stall::too_few_sides:
    return "too few sides";
  }
  return "unknown";
}

/// Two faces at fault in the CAD itself, found where their meshes cut each other and no finer
/// mesh can mend it: their surfaces cross inside both faces, or one lies on the other (a face
/// given twice, a sheet overlapping another).
struct Cad_defect {
  /// A face crossing itself: its surface passes through itself inside the face (a folded
  /// parametrization); `faces` holds the face twice.
  /// Coincident edges: the faces meet along one curve given as two edges (`edges`), not one.
  enum Kind {
    crossing_faces,
    coincident_faces,
    self_crossing_face,
    coincident_edges
  } kind = crossing_faces;
  std::array<std::size_t, 2> faces{};
  std::array<std::size_t, 2> edges{}; ///< coincident edges: the first face's, the second's
  std::size_t faces_on_curve = 0;     ///< coincident edges: the faces those edges bound
  /// Crossing: how far one face (or one sheet of a face) passes through the other's surface;
  /// coincident faces: the area of one that lies on the other (of the triangles that overlap);
  /// coincident edges: the largest distance found between their curves.
  double measure = 0;
  std::size_t triangle_pairs = 0; ///< intersecting triangle pairs between the two faces

  std::string description() const {
    const std::string a = std::to_string(faces[0]), b = std::to_string(faces[1]);
    if (kind == coincident_edges)
      return "faces " + a + " and " + b + " meet along edges " + std::to_string(edges[0]) +
             " and " + std::to_string(edges[1]) + ", which lie on one another (" +
             std::to_string(measure) + " apart) but are not one edge" +
             (faces_on_curve > 2 ? ": " + std::to_string(faces_on_curve) +
                                       " faces meet along that curve, which no manifold mesh joins"
                                 : ": the faces are not sewn there") +
             " (" + std::to_string(triangle_pairs) + " intersecting triangle pairs)";
    if (kind == self_crossing_face)
      return "face " + a + " crosses itself (its surface passes " + std::to_string(measure) +
             " through itself, " + std::to_string(triangle_pairs) + " intersecting triangle pairs)";
    if (kind == coincident_faces)
      return "faces " + a + " and " + b + " lie on one another (overlap of area " +
             std::to_string(measure) + ", " + std::to_string(triangle_pairs) +
             " intersecting triangle pairs)";
    return "faces " + a + " and " + b + " cross each other (one passes " + std::to_string(measure) +
           " through the other's surface, " + std::to_string(triangle_pairs) +
           " intersecting triangle pairs)";
  }
  /// The kind in words, as the report writes it.
  const char* kind_name() const {
    return kind == coincident_faces     ? "coincident faces"
           : kind == self_crossing_face ? "self-crossing face"
           : kind == coincident_edges   ? "coincident edges"
                                        : "crossing faces";
  }
};

/// Two faces whose triangles cut each other because their surfaces lie closer than the
/// sagitta of their chords (a slit between coaxial cylinders, a thin curved wall): each mesh lies
/// on its own surface at its vertices only, so independently placed vertices cross until the
/// chords sag less than the gap. Not a CAD fault; the size that would end it is given.
struct Close_sheets {
  std::array<std::size_t, 2> faces{};
  double clearance = 0;   ///< the distance between the surfaces where the triangles cut
  double sagitta = 0;     ///< how far the chords there lie off their surfaces
  double size = 0;        ///< the longest side of those triangles
  double needed_size = 0; ///< the size at which both sheets' chords sag less than the clearance
  std::size_t triangle_pairs = 0;

  std::string description() const {
    std::ostringstream os;
    os << std::setprecision(3) << "faces " << faces[0] << " and " << faces[1] << " lie "
       << clearance << " apart, less than their chords' sagitta (" << sagitta << " at size " << size
       << "): their meshes cross (" << triangle_pairs
       << " triangle pairs) unless the size there is below about " << needed_size;
    return os.str();
  }
};

/// The report of a whole run.
struct Mesher_result {
  std::vector<Face_report> faces;
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  std::size_t boundary_edges = 0;               ///< mesh edges with one triangle
  std::size_t nonmanifold_edges = 0;            ///< mesh edges with more than two triangles
  std::size_t degenerate_triangles_removed = 0; ///< collapsed at poles, by design
  /// Boundary segments halved where a face's initial front crossed itself in the parameter
  /// plane (curves closer than the sagitta of their chords) or where a chord there strayed
  /// from its edge on the face.
  std::size_t boundary_splits = 0;
  /// Intersecting triangle pairs after the merge (-1: not checked), before and after the
  /// faces around them were meshed again finer, and how many rounds that took.
  long intersecting_pairs_found = -1, intersecting_pairs_left = -1;
  std::size_t repair_rounds = 0;
  std::size_t refinement_zones = 0; ///< balls in which the size was halved
  /// Faces whose mesh cut itself, meshed again with the 3D check on every candidate and
  /// without swaps or smoothing (see `Advancing_front_mesher::guard_folds`).
  std::vector<std::size_t> fold_guarded_faces;
  /// Capsules along the boundaries of faces narrower than the size, where it was brought down
  /// to follow their width (the thin-strip rule), and the faces they lie on.
  std::size_t thin_strip_zones = 0, thin_faces = 0;
  /// Edges whose nodes were moved to alternate with those of an edge facing them across a strip
  /// one row of triangles wide.
  std::size_t staggered_edges = 0;
  /// Every zone the size was brought down in (thin faces, crossings): refining the size given
  /// by them (`Locally_refined_mesh_size_3::refine`) gives the size the mesh was made for.
  std::vector<Refinement_zone> size_zones;
  std::vector<Cad_defect> cad_defects;
  std::vector<Close_sheets> close_sheets; ///< pairs left where the surfaces lie too close
  double seconds_discretize = 0, seconds_triangulate = 0, seconds_enhance = 0, seconds_merge = 0;
  double seconds_repair = 0; ///< finding intersections and meshing again around them
  Ideal_point_statistics ideal_point;

  std::size_t failed_faces() const {
    std::size_t n = 0;
    for (const Face_report& f : faces)
      n += f.status != Face_status::meshed && f.status != Face_status::not_meshed;
    return n;
  }
  /// Faces closed by the constrained Delaunay fallback.
  std::size_t fallback_faces() const {
    std::size_t n = 0;
    for (const Face_report& f : faces)
      n += f.fallback_sides > 0;
    return n;
  }
  /// Every requested face meshed and the merged mesh free of non-manifold edges.
  bool is_success() const { return failed_faces() == 0 && nonmanifold_edges == 0; }
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
