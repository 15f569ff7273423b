// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_MESHER_VISITOR_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_MESHER_VISITOR_H

#include <cstddef>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// \ingroup PkgAdvancingFrontSurfaceMesherPolicies
/// The visitor that does nothing: the default of the mesher's `visitor` named parameter. A user
/// visitor may derive from it and override (hide) only the hooks it needs; every hook is a
/// template so that it accepts the index types of any B-rep traits.
/// \cgalModels{AdvancingFrontMesherVisitor}
struct Default_mesher_visitor {
  template <class EdgeIndex>
  void on_edge_discretized(EdgeIndex, std::size_t /*number_of_nodes*/) {}
  template <class FaceIndex>
  void on_face_started(FaceIndex) {}
  template <class FaceIndex>
  void on_triangle_created(FaceIndex, std::size_t, std::size_t, std::size_t) {}
  template <class FaceIndex>
  void on_front_size(FaceIndex, std::size_t /*step*/, std::size_t /*number_of_sides*/) {}
  /// With the face's `Face_report`.
  template <class FaceIndex, class Report>
  void on_face_finished(FaceIndex, const Report&) {}
  void on_stage_finished(const char* /*stage*/, double /*seconds*/) {}
  /// Polled between faces and between front steps: returning true stops the mesher cleanly.
  bool stop_requested() const { return false; }
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
