// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_NATIVE_BREP_TRAITS_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_NATIVE_BREP_TRAITS_3_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/Brep_3.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Brep_topology.h>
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
/// The model of `BrepMeshingTraits_3` over a native `Brep_3`. It refers to the B-rep, which must
/// outlive it, and converts between the native Eigen coordinates and the kernel's points.
/// \cgalModels{BrepMeshingTraits_3}
template <class Kernel = CGAL::Exact_predicates_inexact_constructions_kernel>
class Native_brep_traits_3 : public internal::Brep_traits_types<Kernel>,
                             public internal::Brep_topology {
public:
  CGAL_AFSM_BREP_TRAITS_TYPES(Kernel)

  explicit Native_brep_traits_3(const Brep_3& brep) : m_b(&brep) { read_topology(); }
  /// The traits refer to the B-rep: a temporary one would be gone before the first query.
  explicit Native_brep_traits_3(const Brep_3&&) = delete;
  const Brep_3& brep() const { return *m_b; }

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

  // The B-rep's topology, copied once into the table the queries read: coedges in their order
  // in the B-rep, so that their indices and each edge's list of uses are the B-rep's.
  void read_topology() {
    set_number_of_vertices(m_b->number_of_vertices());
    for (std::size_t i = 0; i < m_b->number_of_edges(); ++i) {
      const Brep_3::Edge& ed = m_b->edge(Edge_index(i));
      add_topology_edge(ed.source, ed.target, !ed.curve.has_value());
    }
    for (std::size_t i = 0; i < m_b->number_of_faces(); ++i)
      add_topology_face(m_b->face(Face_index(i)).reversed);
    for (std::size_t i = 0; i < m_b->number_of_coedges(); ++i) {
      const Brep_3::Coedge& ce = m_b->coedge(Coedge_index(i));
      add_topology_coedge(ce.edge, ce.face, ce.reversed);
    }
    for (std::size_t i = 0; i < m_b->number_of_faces(); ++i)
      for (const auto& loop : m_b->face(Face_index(i)).loops)
        add_topology_loop(Face_index(i), loop);
  }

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
