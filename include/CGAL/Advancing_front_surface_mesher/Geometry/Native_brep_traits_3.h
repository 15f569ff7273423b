// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_NATIVE_BREP_TRAITS_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_NATIVE_BREP_TRAITS_3_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/Brep_3.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Brep_traits_types.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Index_range.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// \ingroup PkgAdvancingFrontSurfaceMesherRef
/// The model of `BRepMeshingTraits_3` over a native `Brep_3`. It refers to the B-rep, which must
/// outlive it, and converts between the native Eigen coordinates and the kernel's points.
/// \cgalModels{BRepMeshingTraits_3}
template <class Kernel = CGAL::Exact_predicates_inexact_constructions_kernel>
class Native_brep_traits_3 : public internal::Brep_traits_types<Kernel> {
  using Base = internal::Brep_traits_types<Kernel>;

public:
  using Base::to_point;
  using Base::to_point2;
  using Base::to_vec;
  using Base::to_vector;
  using typename Base::Coedge_index;
  using typename Base::Coedge_range;
  using typename Base::Curve_evaluation;
  using typename Base::Curve_projection;
  using typename Base::Edge_index;
  using typename Base::Edge_range;
  using typename Base::Face_index;
  using typename Base::Face_range;
  using typename Base::FT;
  using typename Base::Point_2;
  using typename Base::Point_3;
  using typename Base::Surface_evaluation;
  using typename Base::Surface_projection;
  using typename Base::Vector_2;
  using typename Base::Vector_3;
  using typename Base::Vertex_index;
  using typename Base::Vertex_range;

  explicit Native_brep_traits_3(const Brep_3& brep) : m_b(&brep) {}
  /// The traits refer to the B-rep: a temporary one would be gone before the first query.
  explicit Native_brep_traits_3(const Brep_3&&) = delete;
  const Brep_3& brep() const { return *m_b; }

  // Topology
  Vertex_range vertices() const { return Vertex_range(m_b->number_of_vertices()); }
  Edge_range edges() const { return Edge_range(m_b->number_of_edges()); }
  Face_range faces() const { return Face_range(m_b->number_of_faces()); }
  std::size_t number_of_vertices() const { return m_b->number_of_vertices(); }
  std::size_t number_of_edges() const { return m_b->number_of_edges(); }
  std::size_t number_of_faces() const { return m_b->number_of_faces(); }

  std::size_t number_of_loops(Face_index f) const { return m_b->face(f).loops.size(); }
  const Coedge_range& loop(Face_index f, std::size_t i) const { return m_b->face(f).loops.at(i); }
  const Coedge_range& coedges(Edge_index e) const { return m_b->edge(e).coedges; }
  Edge_index edge(Coedge_index c) const { return m_b->coedge(c).edge; }
  Face_index face(Coedge_index c) const { return m_b->coedge(c).face; }
  bool is_reversed(Coedge_index c) const { return m_b->coedge(c).reversed; }
  /// The vertex the loop leaves from along this coedge, and the one it arrives at.
  Vertex_index start_vertex(Coedge_index c) const {
    const auto& ce = m_b->coedge(c);
    return ce.reversed ? m_b->edge(ce.edge).target : m_b->edge(ce.edge).source;
  }
  Vertex_index end_vertex(Coedge_index c) const {
    const auto& ce = m_b->coedge(c);
    return ce.reversed ? m_b->edge(ce.edge).source : m_b->edge(ce.edge).target;
  }
  /// The other use of a seam edge by the same face, if this coedge is on a seam.
  std::optional<Coedge_index> seam_mate(Coedge_index c) const {
    const auto& ce = m_b->coedge(c);
    for (Coedge_index o : m_b->edge(ce.edge).coedges)
      if (o != c && m_b->coedge(o).face == ce.face)
        return o;
    return std::nullopt;
  }
  bool is_seam(Coedge_index c) const { return seam_mate(c).has_value(); }
  bool is_seam(Edge_index e, Face_index f) const {
    int n = 0;
    for (Coedge_index o : m_b->edge(e).coedges)
      n += m_b->coedge(o).face == f;
    return n >= 2;
  }
  bool is_degenerate(Edge_index e) const { return !m_b->edge(e).curve.has_value(); }
  Vertex_index source(Edge_index e) const { return m_b->edge(e).source; }
  Vertex_index target(Edge_index e) const { return m_b->edge(e).target; }
  bool is_reversed(Face_index f) const { return m_b->face(f).reversed; }

  // Vertices
  Point_3 point(Vertex_index v) const { return to_point(m_b->vertex(v).point); }
  FT tolerance(Vertex_index v) const { return m_b->vertex(v).tolerance; }

  // Edge curves
  std::pair<FT, FT> parameter_range(Edge_index e) const {
    const Interval r = m_b->edge(e).range;
    return {r.min, r.max};
  }
  FT tolerance(Edge_index e) const { return m_b->edge(e).tolerance; }
  /// Derivatives up to `order` (at most 2); a degenerate edge is its vertex, with zero derivatives.
  Curve_evaluation evaluate(Edge_index e, FT t, int order = 0) const {
    const auto& ed = m_b->edge(e);
    if (!ed.curve)
      return {point(ed.source), Vector_3(0, 0, 0), Vector_3(0, 0, 0)};
    const Curve_derivatives<3> d = Advancing_front_surface_mesher::evaluate(*ed.curve, t, order);
    return {to_point(d.point), to_vector(d.d1), to_vector(d.d2)};
  }
  Point_3 point(Edge_index e, FT t) const { return evaluate(e, t, 0).point; }
  /// With a hint, the foot point in the hint's basin; without, the nearest point of the edge.
  Curve_projection project(Edge_index e, const Point_3& p,
                           std::optional<FT> hint = std::nullopt) const {
    const auto& ed = m_b->edge(e);
    if (!ed.curve) {
      const Point_3 v = point(ed.source);
      return {true, hint ? ed.range.clamp(*hint) : ed.range.min, v,
              std::sqrt(CGAL::to_double(CGAL::squared_distance(v, p)))};
    }
    Advancing_front_surface_mesher::Curve_projection<3> r =
        Advancing_front_surface_mesher::project(*ed.curve, to_vec(p), hint);
    if (r.success && !ed.range.contains(r.parameter)) {
      // The foot point lies on the curve beyond the edge: the nearest point is an end, or a
      // point on the edge's part of the curve found by the global search restricted to it.
      r = restricted_projection(ed, to_vec(p));
    }
    return {r.success, r.parameter, to_point(r.point), r.distance};
  }
  FT arc_length(Edge_index e, FT t0, FT t1) const {
    const auto& ed = m_b->edge(e);
    return ed.curve ? Advancing_front_surface_mesher::arc_length(*ed.curve, t0, t1) : FT(0);
  }
  FT parameter_at_arc_length(Edge_index e, FT t0, FT s) const {
    const auto& ed = m_b->edge(e);
    if (!ed.curve)
      return t0;
    const double t = Advancing_front_surface_mesher::parameter_at_arc_length(*ed.curve, t0, s);
    return ed.range.clamp(t);
  }
  std::string curve_type(Edge_index e) const {
    const auto& ed = m_b->edge(e);
    return ed.curve ? Advancing_front_surface_mesher::type_name(*ed.curve) : "degenerate";
  }

  // Parameter curves
  Point_2 parameter_point(Coedge_index c, FT t) const {
    return to_point2(Advancing_front_surface_mesher::point(m_b->coedge(c).parameter_curve, t));
  }
  Vector_2 parameter_tangent(Coedge_index c, FT t) const {
    const Vec2 d =
        Advancing_front_surface_mesher::evaluate(m_b->coedge(c).parameter_curve, t, 1).d1;
    return Vector_2(d.x(), d.y());
  }

  // Surfaces
  Parameter_box parameter_bounds(Face_index f) const { return m_b->face(f).parameter_box; }
  bool is_u_periodic(Face_index f) const {
    return Advancing_front_surface_mesher::is_u_periodic(surface(f));
  }
  bool is_v_periodic(Face_index f) const {
    return Advancing_front_surface_mesher::is_v_periodic(surface(f));
  }
  FT u_period(Face_index f) const { return Advancing_front_surface_mesher::u_period(surface(f)); }
  FT v_period(Face_index f) const { return Advancing_front_surface_mesher::v_period(surface(f)); }
  FT tolerance(Face_index f) const { return m_b->face(f).tolerance; }
  std::string surface_type(Face_index f) const {
    return Advancing_front_surface_mesher::type_name(surface(f));
  }

  Surface_evaluation evaluate(Face_index f, const Point_2& uv, int order = 0) const {
    const Surface_derivatives d =
        Advancing_front_surface_mesher::evaluate(surface(f), to_vec(uv), order);
    return {to_point(d.point), to_vector(d.du),  to_vector(d.dv),
            to_vector(d.duu),  to_vector(d.duv), to_vector(d.dvv)};
  }
  Point_3 point(Face_index f, const Point_2& uv) const { return evaluate(f, uv, 0).point; }
  /// The unit outward normal of the face: the surface's natural normal, flipped on a reversed face.
  Vector_3 normal(Face_index f, const Point_2& uv) const {
    const Vec3 n = Advancing_front_surface_mesher::normal(surface(f), to_vec(uv));
    return to_vector(m_b->face(f).reversed ? Vec3(-n) : n);
  }
  Surface_projection project(Face_index f, const Point_3& p,
                             std::optional<Point_2> hint = std::nullopt) const {
    std::optional<Vec2> h;
    if (hint)
      h = to_vec(*hint);
    const AFSM_projection r = Advancing_front_surface_mesher::project(surface(f), to_vec(p), h);
    return {r.success, to_point2(r.uv), to_point(r.point), r.distance};
  }

private:
  using AFSM_projection = Advancing_front_surface_mesher::Surface_projection;

  const Surface& surface(Face_index f) const { return *m_b->face(f).surface; }

  static Advancing_front_surface_mesher::Curve_projection<3>
  restricted_projection(const Brep_3::Edge& ed, const Vec3& p) {
    // Sample the edge's range and polish the best sample with Newton, clamped to the range.
    const int n = 64;
    double bt = ed.range.min, bd = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= n; ++k) {
      const double t = ed.range.min + ed.range.length() * k / n;
      const double d = (Advancing_front_surface_mesher::point(*ed.curve, t) - p).squaredNorm();
      if (d < bd) {
        bd = d;
        bt = t;
      }
    }
    return internal::newton_project_on_curve<3>(Trimmed_curve{&*ed.curve, ed.range}, p, bt);
  }

  // The edge's part of its curve, for the generic algorithms.
  struct Trimmed_curve {
    const Curve_3* c;
    Interval range;
    Interval domain() const { return range; }
    Curve_derivatives<3> evaluate(double t, int order) const {
      return Advancing_front_surface_mesher::evaluate(*c, t, order);
    }
  };

  const Brep_3* m_b;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
