// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

// The "parametric Delaunay" baseline: CGAL's Mesh_2 (constrained Delaunay refinement) in each
// face's parameter plane, lifted to the surface. Built with CGAL's assertions on, so that a
// refinement that breaks one (Mesh_2 on the constraints of some real faces) fails that face.

#include "cgal_peers.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GCPnts_UniformAbscissa.hxx>
#include <Geom2d_Curve.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>

#include <cmath>
#include <iostream>
#include <map>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

namespace afsm_peers {
namespace {

constexpr std::size_t no_id = std::size_t(-1);
// The mesh vertex of a triangulation vertex; Mesh_2's Steiner points start without one.
struct Vertex_id {
  std::size_t id = no_id;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<Vertex_id, K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria_2 = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;

// Each edge divided once into pieces of length about h: the parameters, shared by its faces.
std::vector<double> edge_parameters(const TopoDS_Edge& e, double h) {
  BRepAdaptor_Curve c(e);
  const double length = GCPnts_AbscissaPoint::Length(c);
  const int n = std::max(1, int(std::ceil(length / h - 0.3)));
  GCPnts_UniformAbscissa u(c, n + 1);
  std::vector<double> t;
  if (u.IsDone() && u.NbPoints() == n + 1)
    for (int k = 1; k <= n + 1; ++k)
      t.push_back(u.Parameter(k));
  else
    for (int k = 0; k <= n; ++k)
      t.push_back(c.FirstParameter() + (c.LastParameter() - c.FirstParameter()) * k / n);
  return t;
}

// In-domain faces by nesting: crossing a constraint changes the level; odd levels are inside.
void mark_nesting(Cdt& cdt) {
  for (auto f : cdt.all_face_handles())
    f->set_in_domain(false);
  std::map<Cdt::Face_handle, int> level;
  std::queue<Cdt::Face_handle> next;
  std::vector<Cdt::Face_handle> border{cdt.infinite_face()};
  for (int l = 0; !border.empty(); ++l) {
    std::vector<Cdt::Face_handle> later;
    for (auto start : border)
      if (!level.count(start)) {
        level[start] = l;
        next.push(start);
      }
    while (!next.empty()) {
      const auto f = next.front();
      next.pop();
      f->set_in_domain(l % 2 == 1);
      for (int i = 0; i < 3; ++i) {
        const auto g = f->neighbor(i);
        if (level.count(g))
          continue;
        if (f->is_constrained(i))
          later.push_back(g);
        else {
          level[g] = l;
          next.push(g);
        }
      }
    }
    border = later;
  }
}

// One face: its edge points as constraints, Mesh_2 refinement, the new points lifted.
void mesh_face(int fi, const TopoDS_Face& face, const TopTools_IndexedMapOfShape& edges,
               const std::vector<std::vector<double>>& params,
               const std::vector<std::vector<Mesh::Vertex_index>>& points, double h, Mesh& out) {
  BRepAdaptor_Surface s(face);
  // The parameter plane scaled by the first derivatives at the middle, so that h applies.
  gp_Pnt c;
  gp_Vec du, dv;
  s.D1(0.5 * (s.FirstUParameter() + s.LastUParameter()),
       0.5 * (s.FirstVParameter() + s.LastVParameter()), c, du, dv);
  const double su = std::max(du.Magnitude(), 1e-12), sv = std::max(dv.Magnitude(), 1e-12);
  Cdt cdt;
  for (TopExp_Explorer x(face, TopAbs_EDGE); x.More(); x.Next()) {
    const TopoDS_Edge& e = TopoDS::Edge(x.Current());
    const std::size_t ei = std::size_t(edges.FindIndex(e) - 1);
    double f = 0, l = 0;
    const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(e, face, f, l);
    if (pc.IsNull())
      throw std::runtime_error("face " + std::to_string(fi - 1) + ": edge " + std::to_string(ei) +
                               " has no parameter curve");
    Cdt::Vertex_handle prev;
    for (std::size_t k = 0; k < params[ei].size(); ++k) {
      const gp_Pnt2d uv = pc->Value(params[ei][k]);
      if (!std::isfinite(uv.X()) || !std::isfinite(uv.Y()))
        throw std::runtime_error("face " + std::to_string(fi - 1) + ": edge " + std::to_string(ei) +
                                 " has a non-finite parameter point");
      const Cdt::Vertex_handle v = cdt.insert(K::Point_2(uv.X() * su, uv.Y() * sv));
      v->info().id = std::size_t(points[ei][k]);
      if (k > 0 && prev != v)
        cdt.insert_constraint(prev, v);
      prev = v;
    }
  }
  mark_nesting(cdt);
  CGAL::Delaunay_mesher_2<Cdt, Criteria_2> mesher(cdt, Criteria_2(0.125, h));
  mesher.init(true);
  mesher.refine_mesh();
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  for (auto f : cdt.finite_face_handles()) {
    if (!f->is_in_domain())
      continue;
    std::array<Mesh::Vertex_index, 3> t;
    for (int k = 0; k < 3; ++k) {
      const auto v = f->vertex(k);
      if (v->info().id == no_id) {
        const gp_Pnt x = s.Value(v->point().x() / su, v->point().y() / sv);
        v->info().id = std::size_t(out.add_vertex(Point(x.X(), x.Y(), x.Z())));
      }
      t[std::size_t(k)] = Mesh::Vertex_index(Mesh::size_type(v->info().id));
    }
    if (reversed)
      std::swap(t[1], t[2]);
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
      if (out.add_face(t[0], t[1], t[2]) == Mesh::null_face())
        throw std::runtime_error("face " + std::to_string(fi - 1) +
                                 ": a triangle makes the mesh non-manifold");
  }
}

} // namespace

Mesh parametric_delaunay(const TopoDS_Shape& shape, double h, std::size_t& failed_faces) {
  TopTools_IndexedMapOfShape faces, edges, vertices;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  Mesh out;
  std::vector<Mesh::Vertex_index> vertex_of(std::size_t(vertices.Extent()));
  for (int i = 1; i <= vertices.Extent(); ++i) {
    const gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(vertices(i)));
    vertex_of[std::size_t(i - 1)] = out.add_vertex(Point(p.X(), p.Y(), p.Z()));
  }
  // Edge points: ends are the B-rep vertices, inner points shared by every face of the edge.
  std::vector<std::vector<double>> params(std::size_t(edges.Extent()));
  std::vector<std::vector<Mesh::Vertex_index>> points(params.size());
  for (int i = 1; i <= edges.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(edges(i));
    TopoDS_Vertex v0, v1;
    TopExp::Vertices(e, v0, v1, false);
    const Mesh::Vertex_index a = vertex_of[std::size_t(vertices.FindIndex(v0) - 1)];
    const Mesh::Vertex_index b = vertex_of[std::size_t(vertices.FindIndex(v1) - 1)];
    auto& t = params[std::size_t(i - 1)];
    auto& p = points[std::size_t(i - 1)];
    if (BRep_Tool::Degenerated(e)) {
      double f = 0, l = 0;
      BRep_Tool::Range(e, f, l);
      for (int k = 0; k <= 8; ++k)
        t.push_back(f + (l - f) * k / 8);
      p.assign(t.size(), a);
      continue;
    }
    t = edge_parameters(e, h);
    BRepAdaptor_Curve c(e);
    p.push_back(a);
    for (std::size_t k = 1; k + 1 < t.size(); ++k) {
      const gp_Pnt x = c.Value(t[k]);
      p.push_back(out.add_vertex(Point(x.X(), x.Y(), x.Z())));
    }
    p.push_back(b);
  }
  failed_faces = 0;
  for (int fi = 1; fi <= faces.Extent(); ++fi) {
    // A failed face is counted; what it added before failing stays (its holes show as
    // boundary edges in the grades).
    try {
      mesh_face(fi, TopoDS::Face(faces(fi)), edges, params, points, h, out);
    } catch (const std::exception& e) {
      ++failed_faces;
      std::cerr << "face " << fi - 1 << ": " << e.what() << "\n";
    }
  }
  return out;
}

} // namespace afsm_peers
