// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_FINITE_GEOMETRY_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_FINITE_GEOMETRY_H

// Every number of a shape's geometry finite and within range: a pole of NaN or 1e308 read from
// a damaged file reaches sizes, grids and parameter boxes as NaN or infinity, which no later
// stage can make sense of. The shape is refused at once, the entity named.

#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_BezierCurve.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <Poly_Polygon3D.hxx>
#include <Poly_Triangulation.hxx>
#include <Precision.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Vertex.hxx>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// The largest coordinate a shape may hold (in its own units): a million kilometres in
/// millimetres. Beyond it, squared lengths and areas overflow double precision in places.
constexpr double max_cad_coordinate = 1e12;

namespace internal {

inline bool in_range(double x) {
  return std::isfinite(x) && std::abs(x) <= max_cad_coordinate;
}
inline bool in_range(const gp_XYZ& p) {
  return in_range(p.X()) && in_range(p.Y()) && in_range(p.Z());
}
inline bool in_range(const gp_XY& p) {
  return in_range(p.X()) && in_range(p.Y());
}

inline std::string show(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
inline std::string show(const gp_XYZ& p) {
  return "(" + show(p.X()) + ", " + show(p.Y()) + ", " + show(p.Z()) + ")";
}
inline std::string show(const gp_XY& p) {
  return "(" + show(p.X()) + ", " + show(p.Y()) + ")";
}

// What is out of range in a curve's or surface's numbers, "" when nothing. Poles, weights and
// knots where the geometry has them; a few evaluated points otherwise (an elementary curve or
// surface is a frame and radii, which its points carry).
inline std::string bad_numbers(const Handle(Geom_Curve) & c, double first, double last) {
  if (!in_range(first) && !Precision::IsInfinite(first))
    return "parameter " + show(first);
  if (!in_range(last) && !Precision::IsInfinite(last))
    return "parameter " + show(last);
  if (auto b = Handle(Geom_BSplineCurve)::DownCast(c)) {
    for (int i = 1; i <= b->NbPoles(); ++i) {
      if (!in_range(b->Pole(i).XYZ()))
        return "pole " + std::to_string(i) + " " + show(b->Pole(i).XYZ());
      if (!in_range(b->Weight(i)) || !(b->Weight(i) > 0))
        return "weight " + std::to_string(i) + " " + show(b->Weight(i));
    }
    for (int i = 1; i <= b->NbKnots(); ++i)
      if (!in_range(b->Knot(i)))
        return "knot " + std::to_string(i) + " " + show(b->Knot(i));
    return "";
  }
  if (auto b = Handle(Geom_BezierCurve)::DownCast(c)) {
    for (int i = 1; i <= b->NbPoles(); ++i)
      if (!in_range(b->Pole(i).XYZ()))
        return "pole " + std::to_string(i) + " " + show(b->Pole(i).XYZ());
    return "";
  }
  const double a = Precision::IsInfinite(first) ? 0 : first,
               z = Precision::IsInfinite(last) ? a + 1 : last;
  for (double t : {a, 0.5 * (a + z), z}) {
    const gp_Pnt p = c->Value(t);
    if (!in_range(p.XYZ()))
      return "point " + show(p.XYZ()) + " at parameter " + show(t);
  }
  return "";
}

inline std::string bad_numbers(const Handle(Geom2d_Curve) & c, double first, double last) {
  if (!in_range(first) || !in_range(last))
    return "parameter range [" + show(first) + ", " + show(last) + "]";
  if (auto b = Handle(Geom2d_BSplineCurve)::DownCast(c)) {
    for (int i = 1; i <= b->NbPoles(); ++i)
      if (!in_range(b->Pole(i).XY()) || !in_range(b->Weight(i)) || !(b->Weight(i) > 0))
        return "pole " + std::to_string(i) + " " + show(b->Pole(i).XY());
    for (int i = 1; i <= b->NbKnots(); ++i)
      if (!in_range(b->Knot(i)))
        return "knot " + std::to_string(i) + " " + show(b->Knot(i));
    return "";
  }
  if (auto b = Handle(Geom2d_BezierCurve)::DownCast(c)) {
    for (int i = 1; i <= b->NbPoles(); ++i)
      if (!in_range(b->Pole(i).XY()))
        return "pole " + std::to_string(i) + " " + show(b->Pole(i).XY());
    return "";
  }
  for (double t : {first, 0.5 * (first + last), last}) {
    const gp_Pnt2d p = c->Value(t);
    if (!in_range(p.XY()))
      return "point " + show(p.XY()) + " at parameter " + show(t);
  }
  return "";
}

inline std::string bad_numbers(const Handle(Geom_Surface) & s, const TopoDS_Face& f) {
  if (auto b = Handle(Geom_BSplineSurface)::DownCast(s)) {
    for (int i = 1; i <= b->NbUPoles(); ++i)
      for (int j = 1; j <= b->NbVPoles(); ++j) {
        if (!in_range(b->Pole(i, j).XYZ()))
          return "pole (" + std::to_string(i) + ", " + std::to_string(j) + ") " +
                 show(b->Pole(i, j).XYZ());
        if (!in_range(b->Weight(i, j)) || !(b->Weight(i, j) > 0))
          return "weight (" + std::to_string(i) + ", " + std::to_string(j) + ") " +
                 show(b->Weight(i, j));
      }
    for (int i = 1; i <= b->NbUKnots(); ++i)
      if (!in_range(b->UKnot(i)))
        return "u knot " + std::to_string(i) + " " + show(b->UKnot(i));
    for (int i = 1; i <= b->NbVKnots(); ++i)
      if (!in_range(b->VKnot(i)))
        return "v knot " + std::to_string(i) + " " + show(b->VKnot(i));
    return "";
  }
  if (auto b = Handle(Geom_BezierSurface)::DownCast(s)) {
    for (int i = 1; i <= b->NbUPoles(); ++i)
      for (int j = 1; j <= b->NbVPoles(); ++j)
        if (!in_range(b->Pole(i, j).XYZ()))
          return "pole (" + std::to_string(i) + ", " + std::to_string(j) + ") " +
                 show(b->Pole(i, j).XYZ());
    return "";
  }
  double u0, u1, v0, v1;
  BRepTools::UVBounds(f, u0, u1, v0, v1);
  if (!in_range(u0) || !in_range(u1) || !in_range(v0) || !in_range(v1))
    return "parameter box [" + show(u0) + ", " + show(u1) + "] x [" + show(v0) + ", " + show(v1) +
           "]";
  for (double u : {u0, 0.5 * (u0 + u1), u1})
    for (double v : {v0, 0.5 * (v0 + v1), v1}) {
      const gp_Pnt p = s->Value(u, v);
      if (!in_range(p.XYZ()))
        return "point " + show(p.XYZ()) + " at (u, v) = (" + show(u) + ", " + show(v) + ")";
    }
  return "";
}

// A mesh stored in the file with its face (BREP's Triangulations): the bounding box is taken
// from its nodes where it exists, so a damaged node would make the part's size infinite.
inline std::string bad_numbers(const Handle(Poly_Triangulation) & t) {
  for (int i = 1; !t.IsNull() && i <= t->NbNodes(); ++i)
    if (!in_range(t->Node(i).XYZ()))
      return "stored triangulation node " + std::to_string(i) + " " + show(t->Node(i).XYZ());
  return "";
}

// A triangle of that mesh referring to a node it lacks: whatever reads the mesh would crash.
inline std::string bad_triangle(const Handle(Poly_Triangulation) & t) {
  for (int i = 1; !t.IsNull() && i <= t->NbTriangles(); ++i) {
    int a, b, c;
    t->Triangle(i).Get(a, b, c);
    for (int n : {a, b, c})
      if (n < 1 || n > t->NbNodes())
        return "its stored triangulation's triangle " + std::to_string(i) + " refers to node " +
               std::to_string(n) + " of " + std::to_string(t->NbNodes());
  }
  return "";
}

/// Throws `std::runtime_error` naming the first vertex, edge or face (ids of `s` as given)
/// whose geometry holds a number that is not finite or beyond `max_cad_coordinate`.
inline void check_finite_geometry(const TopoDS_Shape& s, const std::string& path) {
  const auto fail = [&](const std::string& entity, std::size_t id, const std::string& what) {
    throw std::runtime_error(path + ": " + entity + " " + std::to_string(id) +
                             ": its geometry holds a number that is not finite or beyond " +
                             show(max_cad_coordinate) + ": " + what);
  };
  TopTools_IndexedMapOfShape vertices, edges, faces;
  TopExp::MapShapes(s, TopAbs_VERTEX, vertices);
  TopExp::MapShapes(s, TopAbs_EDGE, edges);
  TopExp::MapShapes(s, TopAbs_FACE, faces);
  for (int i = 1; i <= vertices.Extent(); ++i) {
    const TopoDS_Vertex& v = TopoDS::Vertex(vertices(i));
    const gp_Pnt p = BRep_Tool::Pnt(v);
    if (!in_range(p.XYZ()))
      fail("vertex", std::size_t(i - 1), "point " + show(p.XYZ()));
    if (!in_range(BRep_Tool::Tolerance(v)))
      fail("vertex", std::size_t(i - 1), "tolerance " + show(BRep_Tool::Tolerance(v)));
  }
  for (int i = 1; i <= edges.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(edges(i));
    double first = 0, last = 0;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(e, first, last);
    if (!c.IsNull())
      if (const std::string w = bad_numbers(c, first, last); !w.empty())
        fail("edge", std::size_t(i - 1), "curve " + w);
    if (!in_range(BRep_Tool::Tolerance(e)))
      fail("edge", std::size_t(i - 1), "tolerance " + show(BRep_Tool::Tolerance(e)));
    TopLoc_Location where;
    if (const Handle(Poly_Polygon3D) p = BRep_Tool::Polygon3D(e, where); !p.IsNull())
      for (int k = 1; k <= p->NbNodes(); ++k)
        if (!in_range(p->Nodes()(k).XYZ()))
          fail("edge", std::size_t(i - 1), "stored polygon node " + show(p->Nodes()(k).XYZ()));
  }
  for (int i = 1; i <= faces.Extent(); ++i) {
    const TopoDS_Face& f = TopoDS::Face(faces(i));
    TopLoc_Location where;
    const Handle(Poly_Triangulation) stored = BRep_Tool::Triangulation(f, where);
    if (const std::string w = bad_numbers(stored); !w.empty())
      fail("face", std::size_t(i - 1), w);
    if (const std::string w = bad_triangle(stored); !w.empty())
      throw std::runtime_error(path + ": face " + std::to_string(i - 1) + ": " + w);
    const Handle(Geom_Surface) surface = BRep_Tool::Surface(f);
    if (surface.IsNull())
      continue; // validation names a face without a surface
    if (!in_range(BRep_Tool::Tolerance(f)))
      fail("face", std::size_t(i - 1), "tolerance " + show(BRep_Tool::Tolerance(f)));
    TopTools_IndexedMapOfShape face_edges;
    TopExp::MapShapes(f, TopAbs_EDGE, face_edges);
    for (int k = 1; k <= face_edges.Extent(); ++k) {
      double first = 0, last = 0;
      const TopoDS_Edge& e = TopoDS::Edge(face_edges(k));
      const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(e, f, first, last);
      if (!pc.IsNull())
        if (const std::string w = bad_numbers(pc, first, last); !w.empty())
          fail("face", std::size_t(i - 1),
               "parameter curve of edge " + std::to_string(edges.FindIndex(e) - 1) + ": " + w);
    }
    if (const std::string w = bad_numbers(surface, f); !w.empty())
      fail("face", std::size_t(i - 1), "surface " + w);
  }
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
