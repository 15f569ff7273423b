// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgAdvancingFrontSurfaceMesherConcepts
\cgalConcept

The concept `MeshSizeSpecification_3` tells the mesher where the mesh is fine or coarse, and in
which directions it is stretched: the "mesh size specification" of the ST++ paper (section 2,
figure 3), whose source interface is `GetSpacing(xyz)` and `GetMinSpacing()`.

The size exists in space, not only on the surface, so the same object can later drive a volume
mesher. The mesher detects the optional members at compile time and uses them when present.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Uniform_mesh_size_3}
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Point_source_mesh_size_3}
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Source_mesh_size_3}
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Minimum_mesh_size_3}
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Tetrahedral_background_mesh_size_3}
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Cartesian_background_mesh_size_3}
\cgalHasModelsEnd
*/
class MeshSizeSpecification_3 {
public:
  typedef unspecified_type FT;
  typedef unspecified_type Point_3;

  /// The isotropic target edge length at `p` (positive).
  FT spacing(const Point_3& p) const;
  /// A lower bound of `spacing()` over the whole domain.
  FT min_spacing() const;

  /// \name Optional
  /// @{
  /// A lower bound of `spacing()` inside `box` (the mesher falls back to `min_spacing()`).
  FT min_spacing(const CGAL::Bbox_3& box) const;
  /// The anisotropic metric at `p`: a symmetric positive definite 3 x 3 matrix `M` (an
  /// `Eigen::Matrix3d`) in which a vector `v` of the ideal length and direction has
  /// `sqrt(v^T M v) == 1`. Its eigenvectors are the stretching directions, and
  /// `1 / sqrt(eigenvalue)` the target lengths along them. When present, the triangulator
  /// meshes in this metric (pulled back to each face's parameter space); `spacing()` then
  /// serves the curve discretization and the front priority, and should return the smallest
  /// target length at `p`.
  unspecified_type metric(const Point_3& p) const;
  /// @}
};
