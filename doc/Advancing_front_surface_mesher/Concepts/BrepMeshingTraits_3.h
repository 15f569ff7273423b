// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgAdvancingFrontSurfaceMesherConcepts
\cgalConcept

The concept `BrepMeshingTraits_3` (named `BRepMeshingTraits_3` before release 0.2) describes what the mesher needs to know of a boundary
representation: its topology (faces, their loops of oriented edges, edges, vertices) and its
geometry (the 3D curve of every edge, the parameter curve of every edge on every face that uses
it, and the surface of every face). It is the "geometry definition" of the ST++ paper (section 2),
whose curve interface — evaluate with tangent, project, arc length — it contains.

A model is an object, not a set of functors: like `MeshDomain_3` in `Mesh_3`, it answers
queries about one B-rep it refers to, so its queries are member functions. The algorithms
never ask which kind of curve or surface they hold.

\section BrepMeshingTraits_3Conventions Conventions

- An edge has a parameter range [t0, t1]; it runs from its source vertex (at t0) to its target
  vertex (at t1). A degenerate edge (a pole, a collapsed side) has no length in 3D: its points
  are its vertex, but on a face it has a parameter curve.
- A coedge is one use of an edge in a loop of a face. Its parameter curve is parametrized by the
  edge's own parameter ("same parameter"): the surface at `parameter_point(c, t)` is the edge's
  `point(e, t)` within the tolerances. `is_reversed(c)` says the loop runs from t1 to t0.
- The first loop of a face is its outer loop. In the parameter plane of the surface (u to the
  right, v up) every loop leaves the face on its left: outer loops run counter-clockwise, inner
  loops clockwise, whatever the face's orientation.
- `is_reversed(f)` says the face's outward normal is -(Su x Sv); `normal(f, uv)` already returns
  the outward normal.
- A seam edge is used twice by one face, once in each direction, with two parameter curves (one
  on each side of the period).
- Projections report failure (`success == false`) instead of returning a wrong point. With a
  hint they return the foot point in the hint's basin (fast: Newton's method); without a hint,
  the nearest point of the whole curve or surface.

\cgalHasModelsBegin
\cgalHasModels{CGAL::Advancing_front_surface_mesher::Native_brep_traits_3}
\cgalHasModels{CGAL::Advancing_front_surface_mesher::OCCT_brep_traits_3}
\cgalHasModelsEnd
*/
class BrepMeshingTraits_3 {
public:
  /// \name Types
  /// @{
  /// A number type convertible to `double`.
  typedef unspecified_type FT;
  /// Points and vectors in space, and points and vectors of a parameter plane.
  typedef unspecified_type Point_3;
  typedef unspecified_type Vector_3;
  typedef unspecified_type Point_2;
  typedef unspecified_type Vector_2;
  /// Entity handles: copyable, totally ordered by `operator<`, with a stable `std::size_t id()`
  /// numbering the entities of a kind from 0. Distinct types for each kind.
  typedef unspecified_type Vertex_index;
  typedef unspecified_type Edge_index;
  typedef unspecified_type Coedge_index;
  typedef unspecified_type Face_index;
  /// Ranges of `Vertex_index`, `Edge_index`, `Face_index` and `Coedge_index`.
  typedef unspecified_type Vertex_range;
  typedef unspecified_type Edge_range;
  typedef unspecified_type Face_range;
  typedef unspecified_type Coedge_range;
  /// `{Point_3 point; Vector_3 d1, d2;}`: a curve point and its first two derivatives.
  typedef unspecified_type Curve_evaluation;
  /// `{Point_3 point; Vector_3 du, dv, duu, duv, dvv;}`.
  typedef unspecified_type Surface_evaluation;
  /// `{bool success; FT parameter; Point_3 point; FT distance;}`.
  typedef unspecified_type Curve_projection;
  /// `{bool success; Point_2 uv; Point_3 point; FT distance;}`.
  typedef unspecified_type Surface_projection;
  /// @}

  /// \name Topology
  /// @{
  Vertex_range vertices() const;
  Edge_range edges() const;
  Face_range faces() const;
  std::size_t number_of_vertices() const;
  std::size_t number_of_edges() const;
  std::size_t number_of_faces() const;
  std::size_t number_of_loops(Face_index f) const;
  /// The coedges of loop `i` of `f` (loop 0 is the outer loop), in loop order.
  const Coedge_range& loop(Face_index f, std::size_t i) const;
  /// Every use of `e` by a face (two for an inner edge of a closed shell, one on a free
  /// boundary, two by the same face for a seam).
  const Coedge_range& coedges(Edge_index e) const;
  Edge_index edge(Coedge_index c) const;
  Face_index face(Coedge_index c) const;
  bool is_reversed(Coedge_index c) const;
  /// The vertex the loop leaves along `c`, and the one it reaches.
  Vertex_index start_vertex(Coedge_index c) const;
  Vertex_index end_vertex(Coedge_index c) const;
  /// Whether `c` is one of the two uses of a seam edge by its face, and the other use.
  bool is_seam(Coedge_index c) const;
  std::optional<Coedge_index> seam_mate(Coedge_index c) const;
  bool is_seam(Edge_index e, Face_index f) const;
  bool is_degenerate(Edge_index e) const;
  Vertex_index source(Edge_index e) const;
  Vertex_index target(Edge_index e) const;
  bool is_reversed(Face_index f) const;
  /// @}

  /// \name Vertices
  /// @{
  Point_3 point(Vertex_index v) const;
  FT tolerance(Vertex_index v) const;
  /// @}

  /// \name Edge curves
  /// @{
  std::pair<FT, FT> parameter_range(Edge_index e) const;
  FT tolerance(Edge_index e) const;
  /// Point and derivatives up to `order` (0, 1 or 2) at `t`.
  Curve_evaluation evaluate(Edge_index e, FT t, int order = 0) const;
  Point_3 point(Edge_index e, FT t) const;
  /// The foot point of `p` on the edge (within its parameter range).
  Curve_projection project(Edge_index e, const Point_3& p, std::optional<FT> t_hint = {}) const;
  /// The signed length of the edge between `t0` and `t1`.
  FT arc_length(Edge_index e, FT t0, FT t1) const;
  /// The parameter at signed arc length `s` from `t0`, clamped to the parameter range.
  FT parameter_at_arc_length(Edge_index e, FT t0, FT s) const;
  /// A name for messages: "line", "circle", "bspline", ...
  std::string curve_type(Edge_index e) const;
  /// @}

  /// \name Parameter curves
  /// @{
  Point_2 parameter_point(Coedge_index c, FT t) const;
  Vector_2 parameter_tangent(Coedge_index c, FT t) const;
  /// @}

  /// \name Surfaces
  /// @{
  /// The parameter box of the face's loops: a `CGAL::Advancing_front_surface_mesher::Parameter_box`
  /// (`Types.h`), whose `u` and `v` are `Interval`s with `min`, `max` and `length()`.
  Parameter_box parameter_bounds(Face_index f) const;
  bool is_u_periodic(Face_index f) const;
  bool is_v_periodic(Face_index f) const;
  FT u_period(Face_index f) const;
  FT v_period(Face_index f) const;
  FT tolerance(Face_index f) const;
  std::string surface_type(Face_index f) const;
  /// Point and partial derivatives up to `order` (0, 1 or 2).
  Surface_evaluation evaluate(Face_index f, const Point_2& uv, int order = 0) const;
  Point_3 point(Face_index f, const Point_2& uv) const;
  /// The unit outward normal; at singular points (poles, apexes) its limit.
  Vector_3 normal(Face_index f, const Point_2& uv) const;
  /// The foot point of `p` on the face's surface; for a periodic direction, the hint chooses
  /// the period of the result.
  Surface_projection project(Face_index f, const Point_3& p,
                             std::optional<Point_2> uv_hint = {}) const;
  /// @}
};
