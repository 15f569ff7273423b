// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgAdvancingFrontSurfaceMesherConcepts
\cgalConcept

The concept `AdvancingFrontMesherVisitor` is told what the mesher does, step by step, and may
stop it. It is passed with the `visitor` named parameter; the default,
`Default_mesher_visitor`, does nothing, so the calls compile away. A visitor is how a benchmark
records the front size over the triangulation (paper figure 5), or a GUI shows progress.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Default_mesher_visitor}
\cgalHasModelsEnd
*/
class AdvancingFrontMesherVisitor {
public:
  /// After edge `e` was discretized into `number_of_nodes` nodes (ends included).
  void on_edge_discretized(Edge_index e, std::size_t number_of_nodes);
  void on_face_started(Face_index f);
  /// A triangle of face `f` on mesh nodes `a`, `b`, `c` of that face.
  void on_triangle_created(Face_index f, std::size_t a, std::size_t b, std::size_t c);
  /// The number of sides in the front of `f` when it has made `step` triangles (called once
  /// per front step).
  void on_front_size(Face_index f, std::size_t step, std::size_t number_of_sides);
  /// With the face's report (`CGAL::Advancing_front_surface_mesher::Face_report`: its status,
  /// and for a failure the reason in words and the stall's rule and place as fields).
  void on_face_finished(Face_index f, const Face_report& report);
  /// After a stage of the whole run ("discretize curves", "triangulate", "enhance", "merge").
  void on_stage_finished(const char* stage, double seconds);
  /// Polled between faces and front steps: `true` stops the mesher cleanly.
  bool stop_requested() const;
};
