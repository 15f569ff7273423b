// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_OCCT_BREP_TRAITS_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_OCCT_BREP_TRAITS_3_H

// The model of BrepMeshingTraits_3 over an OpenCASCADE shape: faces, edges and vertices indexed
// once (TopTools_IndexedMapOfShape), loops read from the FORWARD-oriented face so that the face
// lies on the left of every parameter curve (OpenCASCADE's convention, and ours), the original
// orientation kept as `is_reversed(f)`. Evaluations go to the Geom curves and surfaces;
// projection, arc length and its inverse reuse the package's generic algorithms.

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Brep_topology.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Brep_traits_types.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Curve_algorithms.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Index_range.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Surface_algorithms.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <BRepTools.hxx>
#include <ShapeAnalysis.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Line.hxx>
#include <Geom2dAPI_Interpolate.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <TColStd_HArray1OfReal.hxx>
#include <TColgp_HArray1OfPnt2d.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <GeomProjLib.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pnt.hxx>
#include <gp_Dir2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Vec.hxx>
#include <gp_Vec2d.hxx>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

inline Vec3 to_vec(const gp_Pnt& p) {
  return Vec3(p.X(), p.Y(), p.Z());
}
inline Vec3 to_vec(const gp_Vec& p) {
  return Vec3(p.X(), p.Y(), p.Z());
}

/// A Geom surface seen through the native surface interface, over a face's parameter box.
struct Occt_surface_view {
  Handle(Geom_Surface) s;
  Parameter_box box;
  bool u_periodic = false, v_periodic = false;

  Parameter_box bounds() const { return box; }
  bool is_u_periodic() const { return u_periodic; }
  bool is_v_periodic() const { return v_periodic; }
  static std::vector<double> ticks(const Interval& i) {
    std::vector<double> t;
    for (int k = 0; k <= 8; ++k)
      t.push_back(i.min + i.length() * k / 8);
    return t;
  }
  std::vector<double> u_breakpoints() const { return ticks(box.u); }
  std::vector<double> v_breakpoints() const { return ticks(box.v); }
  Surface_derivatives evaluate(const Vec2& uv, int order) const {
    Surface_derivatives r;
    gp_Pnt p;
    if (order <= 0) {
      s->D0(uv.x(), uv.y(), p);
    } else if (order == 1) {
      gp_Vec du, dv;
      s->D1(uv.x(), uv.y(), p, du, dv);
      r.du = to_vec(du);
      r.dv = to_vec(dv);
    } else {
      gp_Vec du, dv, duu, dvv, duv;
      s->D2(uv.x(), uv.y(), p, du, dv, duu, dvv, duv);
      r.du = to_vec(du);
      r.dv = to_vec(dv);
      r.duu = to_vec(duu);
      r.duv = to_vec(duv);
      r.dvv = to_vec(dvv);
    }
    r.point = to_vec(p);
    return r;
  }
};

/// A Geom curve on the parameter range of an edge.
struct Occt_curve_view {
  Handle(Geom_Curve) c;
  Interval range;
  Interval domain() const { return range; }
  std::vector<double> breakpoints() const { return {range.min, range.max}; }
  Curve_derivatives<3> evaluate(double t, int order) const {
    Curve_derivatives<3> r;
    gp_Pnt p;
    if (order <= 0) {
      c->D0(t, p);
    } else if (order == 1) {
      gp_Vec d1;
      c->D1(t, p, d1);
      r.d1 = to_vec(d1);
    } else {
      gp_Vec d1, d2;
      c->D2(t, p, d1, d2);
      r.d1 = to_vec(d1);
      r.d2 = to_vec(d2);
    }
    r.point = to_vec(p);
    return r;
  }
};

inline const char* occt_surface_type(const Handle(Geom_Surface) & s) {
  switch (GeomAdaptor_Surface(s).GetType()) {
  case GeomAbs_Plane:
    return "plane";
  case GeomAbs_Cylinder:
    return "cylinder";
  case GeomAbs_Cone:
    return "cone";
  case GeomAbs_Sphere:
    return "sphere";
  case GeomAbs_Torus:
    return "torus";
  case GeomAbs_BezierSurface:
    return "bezier";
  case GeomAbs_BSplineSurface:
    return "bspline";
  case GeomAbs_SurfaceOfRevolution:
    return "revolution";
  case GeomAbs_SurfaceOfExtrusion:
    return "extrusion";
  case GeomAbs_OffsetSurface:
    return "offset";
  default:
    return "other";
  }
}

inline const char* occt_curve_type(const Handle(Geom_Curve) & c) {
  switch (GeomAdaptor_Curve(c).GetType()) {
  case GeomAbs_Line:
    return "line";
  case GeomAbs_Circle:
    return "circle";
  case GeomAbs_Ellipse:
    return "ellipse";
  case GeomAbs_BezierCurve:
    return "bezier";
  case GeomAbs_BSplineCurve:
    return "bspline";
  default:
    return "other";
  }
}

} // namespace internal

/// \ingroup PkgAdvancingFrontSurfaceMesherRef
/// The model of `BrepMeshingTraits_3` over a `TopoDS_Shape`.
/// \cgalModels{BrepMeshingTraits_3}
template <class Kernel = CGAL::Exact_predicates_inexact_constructions_kernel>
class OCCT_brep_traits_3 : public internal::Brep_traits_types<Kernel>,
                           public internal::Brep_topology {
public:
  CGAL_AFSM_BREP_TRAITS_TYPES(Kernel)

  /// Indexes the faces, edges and vertices of `shape`. Throws `std::invalid_argument` naming
  /// the face when one has no surface or no parameter curve for one of its edges.
  explicit OCCT_brep_traits_3(const TopoDS_Shape& shape) {
    TopExp::MapShapes(shape, TopAbs_VERTEX, m_vmap);
    TopExp::MapShapes(shape, TopAbs_EDGE, m_emap);
    TopExp::MapShapes(shape, TopAbs_FACE, m_fmap);
    set_number_of_vertices(std::size_t(m_vmap.Extent()));
    for (int i = 1; i <= m_vmap.Extent(); ++i)
      m_vertices.push_back({internal::to_vec(BRep_Tool::Pnt(TopoDS::Vertex(m_vmap(i)))),
                            BRep_Tool::Tolerance(TopoDS::Vertex(m_vmap(i)))});
    for (int i = 1; i <= m_emap.Extent(); ++i)
      add_edge(TopoDS::Edge(m_emap(i).Oriented(TopAbs_FORWARD)), i - 1);
    for (int i = 1; i <= m_fmap.Extent(); ++i)
      add_face(TopoDS::Face(m_fmap(i)), i - 1);
    for (std::size_t i = 0; i < m_edges.size(); ++i) {
      mend_stray_parameter_curve(Edge_index(i));
      rebuild_curve_from_faces(Edge_index(i));
    }
  }

  // Vertices
  Point_3 point(Vertex_index v) const { return to_point(m_vertices[v.id()].point); }
  FT tolerance(Vertex_index v) const { return m_vertices[v.id()].tolerance; }

  // Edge curves
  std::pair<FT, FT> parameter_range(Edge_index e) const {
    return {m_edges[e.id()].view.range.min, m_edges[e.id()].view.range.max};
  }
  FT tolerance(Edge_index e) const { return m_edges[e.id()].tolerance; }
  Curve_evaluation evaluate(Edge_index e, FT t, int order = 0) const {
    const auto& ed = m_edges[e.id()];
    if (is_degenerate(e))
      return {point(source(e)), Vector_3(0, 0, 0), Vector_3(0, 0, 0)};
    const Curve_derivatives<3> d = ed.view.evaluate(t, order);
    return {to_point(d.point), to_vector(d.d1), to_vector(d.d2)};
  }
  Point_3 point(Edge_index e, FT t) const { return evaluate(e, t, 0).point; }
  Curve_projection project(Edge_index e, const Point_3& p,
                           std::optional<FT> hint = std::nullopt) const {
    const auto& ed = m_edges[e.id()];
    if (is_degenerate(e))
      return {true, hint ? ed.view.range.clamp(*hint) : ed.view.range.min, point(source(e)),
              (to_vec(p) - m_vertices[source(e).id()].point).norm()};
    const auto r = internal::project_on_curve<3>(ed.view, to_vec(p), hint);
    return {r.success, r.parameter, to_point(r.point), r.distance};
  }
  FT arc_length(Edge_index e, FT t0, FT t1) const {
    const auto& ed = m_edges[e.id()];
    return is_degenerate(e) ? FT(0) : internal::arc_length(ed.view, t0, t1);
  }
  FT parameter_at_arc_length(Edge_index e, FT t0, FT s) const {
    const auto& ed = m_edges[e.id()];
    return is_degenerate(e) ? t0 : internal::parameter_at_arc_length(ed.view, t0, s);
  }
  std::string curve_type(Edge_index e) const {
    const auto& ed = m_edges[e.id()];
    return is_degenerate(e) ? "degenerate" : internal::occt_curve_type(ed.view.c);
  }

  // Parameter curves
  Point_2 parameter_point(Coedge_index c, FT t) const {
    const gp_Pnt2d p = m_coedges[c.id()].pcurve->Value(t);
    return Point_2(p.X(), p.Y());
  }
  Vector_2 parameter_tangent(Coedge_index c, FT t) const {
    gp_Pnt2d p;
    gp_Vec2d v;
    m_coedges[c.id()].pcurve->D1(t, p, v);
    return Vector_2(v.X(), v.Y());
  }

  // Surfaces
  Parameter_box parameter_bounds(Face_index f) const { return m_faces[f.id()].view.box; }
  bool is_u_periodic(Face_index f) const { return m_faces[f.id()].view.u_periodic; }
  bool is_v_periodic(Face_index f) const { return m_faces[f.id()].view.v_periodic; }
  FT u_period(Face_index f) const { return m_faces[f.id()].u_period; }
  FT v_period(Face_index f) const { return m_faces[f.id()].v_period; }
  FT tolerance(Face_index f) const { return m_faces[f.id()].tolerance; }
  std::string surface_type(Face_index f) const {
    return internal::occt_surface_type(m_faces[f.id()].view.s);
  }
  Surface_evaluation evaluate(Face_index f, const Point_2& uv, int order = 0) const {
    const Surface_derivatives d = m_faces[f.id()].view.evaluate(Vec2(uv.x(), uv.y()), order);
    return {to_point(d.point), to_vector(d.du),  to_vector(d.dv),
            to_vector(d.duu),  to_vector(d.duv), to_vector(d.dvv)};
  }
  Point_3 point(Face_index f, const Point_2& uv) const { return evaluate(f, uv, 0).point; }
  Vector_3 normal(Face_index f, const Point_2& uv) const {
    const Vec3 n = internal::natural_normal(m_faces[f.id()].view, Vec2(uv.x(), uv.y()));
    return to_vector(is_reversed(f) ? Vec3(-n) : n);
  }
  Surface_projection project(Face_index f, const Point_3& p,
                             std::optional<Point_2> hint = std::nullopt) const {
    std::optional<Vec2> h;
    if (hint)
      h = Vec2(hint->x(), hint->y());
    const auto r = internal::project_on_surface(m_faces[f.id()].view, to_vec(p), h);
    return {r.success, Point_2(r.uv.x(), r.uv.y()), to_point(r.point), r.distance};
  }

  /// What was mended while indexing the shape, one line each (entity and repair).
  const std::vector<std::string>& repairs() const { return m_repairs; }

  /// The OpenCASCADE face of a face index (for messages and callers that need the shape).
  const TopoDS_Face& occt_face(Face_index f) const { return m_faces[f.id()].face; }
  /// The face index of an OpenCASCADE face of the shape (in any orientation), if it has one.
  std::optional<Face_index> face_index(const TopoDS_Shape& face) const {
    const int i = m_fmap.FindIndex(face);
    if (i <= 0)
      return std::nullopt;
    return Face_index(std::size_t(i - 1));
  }

private:
  struct Vertex {
    Vec3 point;
    double tolerance;
  };
  // The geometry of each entity, by index; the topology is Brep_topology's. An edge without a
  // curve (`view.c` null) is degenerate: its image is its vertex.
  struct Edge {
    internal::Occt_curve_view view;
    double tolerance;
  };
  struct Coedge {
    Handle(Geom2d_Curve) pcurve;
  };
  struct Face {
    TopoDS_Face face;
    internal::Occt_surface_view view;
    double tolerance, u_period, v_period;
  };

  void add_edge(const TopoDS_Edge& e, std::size_t id) {
    Edge ed;
    double t0 = 0, t1 = 0;
    BRep_Tool::Range(e, t0, t1);
    // An edge without a 3D curve only exists on its faces: degenerate, like a pole's.
    if (!BRep_Tool::Degenerated(e)) {
      double f, l;
      ed.view.c = BRep_Tool::Curve(e, f, l);
    }
    ed.view.range = {t0, t1};
    TopoDS_Vertex v0, v1;
    TopExp::Vertices(e, v0, v1);
    if (v0.IsNull() || v1.IsNull())
      throw std::invalid_argument("edge " + std::to_string(id) + ": no end vertex");
    ed.tolerance = BRep_Tool::Tolerance(e);
    add_topology_edge(Vertex_index(m_vmap.FindIndex(v0) - 1),
                      Vertex_index(m_vmap.FindIndex(v1) - 1), ed.view.c.IsNull());
    m_edges.push_back(std::move(ed));
  }

  void add_face(const TopoDS_Face& original, std::size_t id) {
    Face fc;
    fc.face = original;
    const TopoDS_Face f = TopoDS::Face(original.Oriented(TopAbs_FORWARD));
    fc.view.s = BRep_Tool::Surface(f);
    if (fc.view.s.IsNull())
      throw std::invalid_argument("face " + std::to_string(id) + ": no surface");
    double u0, u1, v0, v1;
    BRepTools::UVBounds(f, u0, u1, v0, v1);
    fc.view.box = {{u0, u1}, {v0, v1}};
    fc.view.u_periodic = fc.view.s->IsUPeriodic();
    fc.view.v_periodic = fc.view.s->IsVPeriodic();
    fc.u_period = fc.view.u_periodic ? fc.view.s->UPeriod() : 0;
    fc.v_period = fc.view.v_periodic ? fc.view.s->VPeriod() : 0;
    fc.tolerance = BRep_Tool::Tolerance(f);
    const Face_index fi = add_topology_face(original.Orientation() == TopAbs_REVERSED);
    CGAL_assertion(fi.id() == m_faces.size());
    // BRepTools picks the wire of the largest box: on a closed surface (a sphere bounded by its
    // seam and poles, with a hole as large as the face) that may be a hole. ShapeAnalysis picks
    // the wire that its orientation makes the outer one.
    TopoDS_Wire outer = ShapeAnalysis::OuterWire(f);
    if (outer.IsNull())
      outer = BRepTools::OuterWire(f);
    std::vector<TopoDS_Wire> wires;
    if (!outer.IsNull())
      wires.push_back(outer);
    for (TopExp_Explorer w(f, TopAbs_WIRE); w.More(); w.Next())
      if (!w.Current().IsSame(outer))
        wires.push_back(TopoDS::Wire(w.Current()));
    for (const TopoDS_Wire& w : wires) {
      std::vector<Coedge_index> loop;
      for (BRepTools_WireExplorer ex(w, f); ex.More(); ex.Next()) {
        // Current() is oriented as the loop runs (Orientation() is not, in OCCT 7.6): on a seam
        // it picks the parameter curve of that side.
        const TopoDS_Edge& e = ex.Current();
        double a, b;
        Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(e, f, a, b);
        const int ei = m_emap.FindIndex(e) - 1;
        if (pc.IsNull() || ei < 0)
          throw std::invalid_argument("face " + std::to_string(id) + ": edge " +
                                      std::to_string(ei) + " has no parameter curve on it");
        if (!BRep_Tool::IsClosed(e, f)) {
          const Handle(Geom2d_Curve) stored = pc;
          pc = better_parameter_curve(m_edges[ei], fc, pc);
          if (pc != stored)
            m_repairs.push_back("face " + std::to_string(id) + " edge " + std::to_string(ei) +
                                ": parameter curve rebuilt from the edge's curve (it lay " +
                                std::to_string(deviation(m_edges[ei], fc, stored)) +
                                " from the edge, now " +
                                std::to_string(deviation(m_edges[ei], fc, pc)) + ")");
        }
        loop.push_back(add_coedge(Edge_index(ei), fi, e.Orientation() == TopAbs_REVERSED, pc));
      }
      if (!loop.empty()) {
        drop_spikes(fi, number_of_loops(fi), loop);
        close_pole_gaps(fc, fi, loop);
        add_topology_loop(fi, std::move(loop));
      }
    }
    m_faces.push_back(std::move(fc));
  }

  Coedge_index add_coedge(Edge_index e, Face_index f, bool reversed, Handle(Geom2d_Curve) pc) {
    const Coedge_index c = add_topology_coedge(e, f, reversed);
    CGAL_assertion(c.id() == m_coedges.size());
    m_coedges.push_back({pc});
    return c;
  }

  // Some writers store an edge's 3D curve that leaves the faces it bounds (a hook at a vertex,
  // within a loose tolerance) while its parameter curves agree with each other: nodes placed on
  // that curve fold the faces' triangles. Such a curve is replaced by the mean of its parameter
  // curves' images, at the same parameters, listed in repairs().
  void rebuild_curve_from_faces(Edge_index e) {
    Edge& ed = m_edges[e.id()];
    const Coedge_range& uses = coedges(e);
    if (is_degenerate(e) || uses.empty())
      return;
    constexpr int n = edge_samples;
    Handle(TColgp_HArray1OfPnt) mean = new TColgp_HArray1OfPnt(1, n + 1);
    Handle(TColStd_HArray1OfReal) ts = new TColStd_HArray1OfReal(1, n + 1);
    std::vector<Vec3> images(uses.size());
    double off = 0, spread = 0, length = 0;
    for (int k = 0; k <= n; ++k) {
      const double t = ed.view.range.min + ed.view.range.length() * k / n;
      Vec3 m = Vec3::Zero();
      for (std::size_t u = 0; u < images.size(); ++u)
        m += images[u] = image(uses[u], t);
      m /= double(images.size());
      for (const Vec3& q : images)
        spread = std::max(spread, (q - m).norm());
      const Vec3 p = internal::to_vec(ed.view.c->Value(t));
      off = std::max(off, (p - m).norm());
      if (k > 0)
        length += (m - internal::to_vec(mean->Value(k))).norm();
      mean->SetValue(k + 1, gp_Pnt(m.x(), m.y(), m.z()));
      ts->SetValue(k + 1, t);
    }
    // The images must agree with each other far better than with the curve, and end at the
    // edge's vertices: then they, not the curve, are what the faces meet along.
    const bool ends = ends_at_vertices(e, mean->Value(1), mean->Value(n + 1));
    if (!(off > 1e-2 * length) || !(off > 4 * spread) || !ends)
      return;
    try {
      GeomAPI_Interpolate ip(mean, ts, false, 1e-12);
      ip.Perform();
      if (!ip.IsDone())
        return;
      ed.view.c = ip.Curve();
    } catch (const Standard_Failure&) {
      return;
    }
    m_repairs.push_back("edge " + std::to_string(e.id()) +
                        ": curve rebuilt from its faces' parameter curves (it lay " +
                        std::to_string(off) + " from them, they agree within " +
                        std::to_string(spread) + ")");
  }

  Vec3 image(Coedge_index c, double t) const {
    const gp_Pnt2d uv = m_coedges[c.id()].pcurve->Value(t);
    return internal::to_vec(m_faces[face(c).id()].view.s->Value(uv.X(), uv.Y()));
  }

  bool ends_at_vertices(Edge_index e, const gp_Pnt& a, const gp_Pnt& b) const {
    const auto near = [&](const gp_Pnt& p, Vertex_index v) {
      const Vertex& vx = m_vertices[v.id()];
      return (internal::to_vec(p) - vx.point).norm() <=
             std::max(vx.tolerance, m_edges[e.id()].tolerance);
    };
    return near(a, source(e)) && near(b, target(e));
  }

  // A stretch of a loop that leaves a vertex and comes back to it without leaving the vertex's
  // tolerance ball (a hair of zero width, left by a writer's trimming) bounds nothing: the front
  // would have to close a region it cannot see. It is dropped, listed in repairs(); a whole
  // loop is never dropped.
  void drop_spikes(Face_index fi, std::size_t loop_number, std::vector<Coedge_index>& loop) {
    const std::size_t n = loop.size();
    std::vector<bool> drop(n, false);
    std::vector<std::string> found;
    for (std::size_t i = 0; i < n; ++i) {
      if (drop[i])
        continue;
      const Vertex_index v = start_vertex(loop[i]);
      for (std::size_t k = 0; k + 1 < n && !drop[(i + k) % n]; ++k) {
        const Coedge_index c = loop[(i + k) % n];
        if (!within(edge(c), m_vertices[v.id()].point, m_vertices[v.id()].tolerance))
          break;
        if (end_vertex(c) != v)
          continue;
        std::string edges;
        for (std::size_t j = 0; j <= k; ++j) {
          drop[(i + j) % n] = true;
          edges += (j ? ", " : "") + std::to_string(edge(loop[(i + j) % n]).id());
        }
        found.push_back("face " + std::to_string(fi.id()) + " loop " + std::to_string(loop_number) +
                        ": edges " + edges + " dropped, a spike that leaves vertex " +
                        std::to_string(v.id()) + " and returns to it within its tolerance (" +
                        std::to_string(m_vertices[v.id()].tolerance) + ")");
        break;
      }
    }
    if (std::find(drop.begin(), drop.end(), false) == drop.end())
      return; // spikes all round: the loop is a small one of its own, kept
    m_repairs.insert(m_repairs.end(), found.begin(), found.end());
    std::vector<Coedge_index> kept;
    for (std::size_t i = 0; i < n; ++i) {
      if (!drop[i]) {
        kept.push_back(loop[i]);
        continue;
      }
      auto& uses = edge_coedges(edge(loop[i]));
      uses.erase(std::remove(uses.begin(), uses.end(), loop[i]), uses.end());
    }
    loop = std::move(kept);
  }

  // Edge e's curve stays within distance r of p (sampled). Not a degenerate edge: its image is
  // a point, but it spans its pole in the parameter plane.
  bool within(Edge_index e, const Vec3& p, double r) const {
    const Edge& ed = m_edges[e.id()];
    if (is_degenerate(e))
      return false;
    for (int k = 0; k <= 8; ++k) {
      const gp_Pnt q = ed.view.c->Value(ed.view.range.min + ed.view.range.length() * k / 8);
      if (!((Vec3(q.X(), q.Y(), q.Z()) - p).norm() <= r))
        return false;
    }
    return true;
  }

  gp_Pnt2d loop_end(Coedge_index c, bool at_start) const {
    const auto& r = m_edges[edge(c).id()].view.range;
    return m_coedges[c.id()].pcurve->Value(is_reversed(c) == at_start ? r.max : r.min);
  }

  // Some CAD writers leave out the degenerate edge where a loop passes through a pole of its
  // surface: the loop then jumps in the parameter plane between two edges that meet in 3D. A
  // jump whose whole image is the vertex (the surface collapses along it) becomes a degenerate
  // edge, as OpenCASCADE's ShapeFix_Wire::FixDegenerated would add it, listed in repairs().
  void close_pole_gaps(const Face& fc, Face_index fi, std::vector<Coedge_index>& loop) {
    const Parameter_box& box = fc.view.box;
    const double diag = std::hypot(box.u.length(), box.v.length());
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Coedge_index c = loop[i], next = loop[(i + 1) % loop.size()];
      const gp_Pnt2d a = loop_end(c, false), b = loop_end(next, true);
      const double gap = a.Distance(b);
      const Vertex_index v = end_vertex(c);
      if (!(gap > 1e-2 * diag) || v != start_vertex(next) || !collapses(fc, a, b, v, c, next))
        continue;
      Edge ed;
      ed.view.range = {0, gap};
      ed.tolerance = m_vertices[v.id()].tolerance;
      const Edge_index ei = add_topology_edge(v, v, true);
      CGAL_assertion(ei.id() == m_edges.size());
      m_edges.push_back(std::move(ed));
      const Coedge_index ci =
          add_coedge(ei, fi, false, new Geom2d_Line(a, gp_Dir2d(b.XY() - a.XY())));
      loop.insert(loop.begin() + std::ptrdiff_t(i) + 1, ci);
      m_repairs.push_back("face " + std::to_string(fi.id()) + " loop " +
                          std::to_string(number_of_loops(fi)) + ": degenerate edge " +
                          std::to_string(ei.id()) + " added at vertex " + std::to_string(v.id()) +
                          ", where the loop passes through a pole of its surface (a jump of " +
                          std::to_string(gap) + " in the parameter plane)");
      ++i;
    }
  }

  // The segment [a, b] of the parameter plane maps to vertex v: within the tolerances at the
  // junction, and shorter in 3D than a thousandth of what the surface's speed at the centre of
  // its box would give it.
  bool collapses(const Face& fc, const gp_Pnt2d& a, const gp_Pnt2d& b, Vertex_index v,
                 Coedge_index c, Coedge_index next) const {
    const double tol =
        std::max({m_vertices[v.id()].tolerance, fc.tolerance, m_edges[edge(c).id()].tolerance,
                  m_edges[edge(next).id()].tolerance});
    const Vec3 pv = m_vertices[v.id()].point;
    const auto at = [&](double s) {
      return fc.view.evaluate(Vec2(a.X() + s * (b.X() - a.X()), a.Y() + s * (b.Y() - a.Y())), 0)
          .point;
    };
    double image = 0;
    Vec3 prev = at(0);
    for (int k = 0; k <= 8; ++k) {
      const Vec3 p = at(k / 8.0);
      if (!((p - pv).norm() <= tol))
        return false;
      image += (p - prev).norm();
      prev = p;
    }
    const Parameter_box& box = fc.view.box;
    const Vec2 mid(0.5 * (box.u.min + box.u.max), 0.5 * (box.v.min + box.v.max));
    const Vec2 dir = Vec2(b.X() - a.X(), b.Y() - a.Y()) / a.Distance(b);
    const double step = 1e-2 * std::hypot(box.u.length(), box.v.length());
    const double speed = (fc.view.evaluate(mid + 0.5 * step * dir, 0).point -
                          fc.view.evaluate(mid - 0.5 * step * dir, 0).point)
                             .norm() /
                         step;
    return image <= 1e-3 * a.Distance(b) * speed;
  }

  // Samples along an edge when its curve and its parameter curves are compared: dense, as a
  // stray near a sphere's pole spans a few hundredths of the edge.
  static constexpr int edge_samples = 64;

  // The largest distance between the surface image of `pc` and the edge's curve, sampled.
  static double deviation(const Edge& ed, const Face& fc, const Handle(Geom2d_Curve) & pc) {
    double worst = 0;
    for (int k = 0; k <= edge_samples; ++k) {
      const double t = ed.view.range.min + ed.view.range.length() * k / edge_samples;
      const gp_Pnt2d uv = pc->Value(t);
      worst = std::max(worst, fc.view.s->Value(uv.X(), uv.Y()).Distance(ed.view.c->Value(t)));
    }
    return worst;
  }

  // Some CAD writers store parameter curves that leave their edge by far more than its
  // tolerance; the projection of the edge's curve onto the surface replaces such a curve when
  // it lies closer.
  static Handle(Geom2d_Curve)
      better_parameter_curve(const Edge& ed, const Face& fc, const Handle(Geom2d_Curve) & pc) {
    if (ed.view.c.IsNull())
      return pc;
    const double tol = 10 * std::max(ed.tolerance, fc.tolerance);
    const double off = deviation(ed, fc, pc);
    return off > tol ? closer_parameter_curve(ed, fc, pc, off, tol) : pc;
  }

  // The projection of the edge's curve, or else its sampled feet, when one lies closer to the
  // curve than `must_beat`; the sampled feet are tried when the projection is not within
  // `enough`. `pc` itself otherwise.
  static Handle(Geom2d_Curve)
      closer_parameter_curve(const Edge& ed, const Face& fc, const Handle(Geom2d_Curve) & pc,
                             double must_beat, double enough) {
    Handle(Geom2d_Curve) best = pc;
    double best_off = must_beat;
    const auto consider = [&](Handle(Geom2d_Curve) c) {
      if (c.IsNull())
        return;
      // A projection may land a period away from the stored curve (which the neighbouring
      // curves of the loop meet), and must still end where the stored curve does.
      shift_into_period(fc, pc, c, ed.view.range.min);
      const double d = deviation(ed, fc, c);
      if (d < best_off && same_ends(ed, fc, pc, c)) {
        best = c;
        best_off = d;
      }
    };
    try {
      double reached = enough;
      const Parameter_box& b = fc.view.box;
      consider(GeomProjLib::Curve2d(ed.view.c, ed.view.range.min, ed.view.range.max, fc.view.s,
                                    b.u.min, b.u.max, b.v.min, b.v.max, reached));
    } catch (const Standard_Failure&) {
    }
    if (best_off > enough)
      consider(sampled_parameter_curve(ed, fc, pc));
    return best;
  }

  // A parameter curve whose image strays from the edge's curve by a hundredth of its length
  // while the edge's other faces follow the curve (a tolerance raised to cover the stray, so
  // that the rule above does not see it, wobbling near a sphere's poles): rebuilt from the
  // curve when that lies four times closer, listed in repairs().
  void mend_stray_parameter_curve(Edge_index e) {
    const Edge& ed = m_edges[e.id()];
    const Coedge_range& uses = coedges(e);
    if (ed.view.c.IsNull() || uses.size() < 2)
      return;
    std::size_t worst = 0;
    double worst_off = -1, others = 0;
    for (std::size_t k = 0; k < uses.size(); ++k) {
      const double d = deviation(ed, m_faces[face(uses[k]).id()], m_coedges[uses[k].id()].pcurve);
      others = std::max(others, std::min(d, worst_off));
      if (d > worst_off) {
        worst = k;
        worst_off = d;
      }
    }
    const Coedge_index c = uses[worst];
    const double length = internal::arc_length(ed.view, ed.view.range.min, ed.view.range.max);
    if (!(worst_off > 1e-2 * length) || !(worst_off > 4 * others) || is_seam(c))
      return;
    Coedge& ce = m_coedges[c.id()];
    const Face& fc = m_faces[face(c).id()];
    const Handle(Geom2d_Curve) pc =
        closer_parameter_curve(ed, fc, ce.pcurve, worst_off / 4, worst_off / 40);
    if (pc == ce.pcurve)
      return;
    m_repairs.push_back("face " + std::to_string(face(c).id()) + " edge " + std::to_string(e.id()) +
                        ": parameter curve rebuilt from the edge's curve (it strayed " +
                        std::to_string(worst_off) + " from it, the edge's other faces " +
                        std::to_string(others) + "; now " + std::to_string(deviation(ed, fc, pc)) +
                        ")");
    ce.pcurve = pc;
  }

  // The feet of the edge's curve on the surface, each found from the stored curve's point
  // (which keeps it in the stored curve's period), interpolated at the curve's parameters.
  static Handle(Geom2d_Curve)
      sampled_parameter_curve(const Edge& ed, const Face& fc, const Handle(Geom2d_Curve) & pc) {
    constexpr int n = 192;
    Handle(TColgp_HArray1OfPnt2d) uv = new TColgp_HArray1OfPnt2d(1, n + 1);
    Handle(TColStd_HArray1OfReal) ts = new TColStd_HArray1OfReal(1, n + 1);
    for (int k = 0; k <= n; ++k) {
      const double t = ed.view.range.min + ed.view.range.length() * k / n;
      const gp_Pnt2d h = pc->Value(t);
      const gp_Pnt q = ed.view.c->Value(t);
      const auto r = internal::newton_project_on_surface(fc.view, Vec3(q.X(), q.Y(), q.Z()),
                                                         Vec2(h.X(), h.Y()));
      if (!r.success || !r.uv.allFinite())
        return nullptr;
      uv->SetValue(k + 1, gp_Pnt2d(r.uv.x(), r.uv.y()));
      ts->SetValue(k + 1, t);
    }
    try {
      Geom2dAPI_Interpolate ip(uv, ts, false, 1e-12);
      ip.Perform();
      if (ip.IsDone())
        return Handle(Geom2d_Curve)(ip.Curve().get());
    } catch (const Standard_Failure&) {
    }
    return nullptr;
  }

  static void shift_into_period(const Face& fc, const Handle(Geom2d_Curve) & stored,
                                const Handle(Geom2d_Curve) & projected, double t) {
    const gp_Pnt2d a = stored->Value(t), b = projected->Value(t);
    const double du = fc.u_period > 0 ? fc.u_period * std::round((a.X() - b.X()) / fc.u_period) : 0;
    const double dv = fc.v_period > 0 ? fc.v_period * std::round((a.Y() - b.Y()) / fc.v_period) : 0;
    if (du != 0 || dv != 0)
      projected->Translate(gp_Vec2d(du, dv));
  }

  // The ends of the two curves within 1 % of the parameter box's diagonal: the loop stays
  // closed in the parameter plane.
  static bool same_ends(const Edge& ed, const Face& fc, const Handle(Geom2d_Curve) & stored,
                        const Handle(Geom2d_Curve) & projected) {
    const Parameter_box& b = fc.view.box;
    const double tol = 1e-2 * std::hypot(b.u.length(), b.v.length());
    for (double t : {ed.view.range.min, ed.view.range.max})
      if (stored->Value(t).Distance(projected->Value(t)) > tol)
        return false;
    return true;
  }

  TopTools_IndexedMapOfShape m_vmap, m_emap, m_fmap;
  std::vector<Vertex> m_vertices;
  std::vector<Edge> m_edges;
  std::vector<Coedge> m_coedges;
  std::vector<Face> m_faces;
  std::vector<std::string> m_repairs;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
