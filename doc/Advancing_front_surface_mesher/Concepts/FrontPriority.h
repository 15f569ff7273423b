// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgAdvancingFrontSurfaceMesherConcepts
\cgalConcept

The concept `FrontPriority` decides which side of the advancing front is taken next (ST++ paper,
section 3): the side with the smallest key. The mesher takes it as a template parameter with a
default (`Old_sides_first`), as `Advancing_front_surface_reconstruction` takes its priority
functor, so that a research code can plug in its own strategy at no run-time cost.

Keys must be a strict total order over the sides of one front: put `id` last, so that the order
— and therefore the mesh — never depends on memory addresses or insertion order.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Shortest_side_first}
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Old_sides_first}
\cgalHasModelsEnd
*/
class FrontPriority {
public:
  /// A copyable type with `operator<`.
  typedef unspecified_type Key;
  /// The key of a side from its 3D length, its target length, its age (the step at which it
  /// entered the front) and its id.
  Key operator()(const CGAL::Advancing_front_surface_mesher::Front_side_info& side) const;
};
