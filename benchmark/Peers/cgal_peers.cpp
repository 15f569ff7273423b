// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

// CGAL's meshers as peers of the advancing-front mesher, on the same CAD model and size:
//   remesh  Polygon_mesh_processing::isotropic_remeshing of OpenCASCADE's tessellation
//           (BRepMesh_IncrementalMesh), the B-rep edges protected after split_long_edges;
//   mesh3   Mesh_3 on Polyhedral_mesh_domain_with_features_3 of that tessellation, the B-rep
//           edges as features, keeping the boundary facets;
//   mesh2   Mesh_2 (constrained Delaunay refinement) in each face's parameter plane, lifted to
//           the surface: the "parametric Delaunay" baseline. The edges are divided once, so
//           faces share their edge points; Steiner points Mesh_2 puts on an edge are not shared.
//
// Usage: afsm_peer_cgal remesh|mesh3|mesh2 MODEL H OUTPUT.off
// Exit 0 and OUTPUT written (atomically), or exit 3 with the reason on stderr.

#include "cgal_peers.h"

#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <CGAL/Advancing_front_surface_mesher/OCCT/read_cad.h>

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace AFSM = CGAL::Advancing_front_surface_mesher;
namespace PMP = CGAL::Polygon_mesh_processing;
using namespace afsm_peers;

struct Soup {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> triangles;
  std::vector<int> face_of; // the CAD face of each triangle
};

// OpenCASCADE's tessellation as one soup: the nodes BRepMesh put on a B-rep edge are shared by
// the faces of that edge (matched by their position along its polygon), every other node is
// its face's own. Exactly equal coordinates alone do not do: faces of some models carry their
// own location and round the same node differently.
Soup tessellation(const TopoDS_Shape& shape, double deflection) {
  BRepTools::Clean(shape);
  BRepMesh_IncrementalMesh(shape, deflection, false, 0.3, false);
  TopTools_IndexedMapOfShape faces, edges;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  std::vector<std::vector<std::size_t>> edge_nodes(std::size_t(edges.Extent()));
  Soup s;
  // A B-rep vertex is the end of several edges, first met on different faces: its ids join.
  std::vector<std::size_t> parent;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  const auto new_point = [&](const gp_Pnt& x) {
    parent.push_back(s.points.size());
    s.points.emplace_back(x.X(), x.Y(), x.Z());
    return s.points.size() - 1;
  };
  for (int f = 1; f <= faces.Extent(); ++f) {
    const TopoDS_Face& face = TopoDS::Face(faces(f));
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tr = BRep_Tool::Triangulation(face, loc);
    if (tr.IsNull())
      throw std::runtime_error("OpenCASCADE did not tessellate face " + std::to_string(f - 1));
    constexpr std::size_t none = std::size_t(-1);
    std::vector<std::size_t> node(std::size_t(tr->NbNodes()) + 1, none);
    for (TopExp_Explorer x(face, TopAbs_EDGE); x.More(); x.Next()) {
      const TopoDS_Edge& e = TopoDS::Edge(x.Current());
      const Handle(Poly_PolygonOnTriangulation) p = BRep_Tool::PolygonOnTriangulation(e, tr, loc);
      if (p.IsNull())
        continue;
      auto& shared = edge_nodes[std::size_t(edges.FindIndex(e) - 1)];
      const bool first = shared.empty();
      if (!first && shared.size() != std::size_t(p->NbNodes()))
        continue; // divided differently on this face: its nodes stay its own
      for (int k = 1; k <= p->NbNodes(); ++k) {
        std::size_t& n = node[std::size_t(p->Node(k))];
        if (first) {
          if (n == none)
            n = new_point(tr->Node(p->Node(k)).Transformed(loc.Transformation()));
          shared.push_back(n);
        } else if (n == none)
          n = shared[std::size_t(k - 1)];
        else
          parent[root(shared[std::size_t(k - 1)])] = root(n);
      }
    }
    for (int i = 1; i <= tr->NbNodes(); ++i)
      if (node[std::size_t(i)] == none)
        node[std::size_t(i)] = new_point(tr->Node(i).Transformed(loc.Transformation()));
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int t = 1; t <= tr->NbTriangles(); ++t) {
      int a = 0, b = 0, c = 0;
      tr->Triangle(t).Get(a, b, c);
      if (reversed)
        std::swap(b, c);
      s.triangles.push_back({node[std::size_t(a)], node[std::size_t(b)], node[std::size_t(c)]});
      s.face_of.push_back(f - 1);
    }
  }
  Soup merged;
  merged.points = s.points;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const std::size_t i = root(s.triangles[t][0]), j = root(s.triangles[t][1]),
                      k = root(s.triangles[t][2]);
    if (i == j || j == k || i == k)
      continue; // at a pole or a degenerated edge
    merged.triangles.push_back({i, j, k});
    merged.face_of.push_back(s.face_of[t]);
  }
  return merged;
}

Mesh to_mesh(Soup s, std::vector<int>* face_of = nullptr) {
  PMP::orient_polygon_soup(s.points, s.triangles);
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(s.points, s.triangles, m);
  if (face_of) {
    if (m.number_of_faces() != s.triangles.size())
      throw std::runtime_error("the tessellation does not make a polygon mesh");
    *face_of = s.face_of;
  }
  return m;
}

void write_off(const Mesh& m, const std::string& path) {
  const std::string tmp = path + ".part";
  {
    std::ofstream os(tmp);
    os.precision(17);
    if (!CGAL::IO::write_OFF(os, m) || !os) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": cannot write the mesh");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot write the mesh");
}

Mesh remesh(const TopoDS_Shape& shape, double h) {
  std::vector<int> face_of;
  Mesh m = to_mesh(tessellation(shape, h / 20), &face_of);
  // The faces as patches only to find the B-rep edges: given to isotropic_remeshing as its
  // face_patch_map (5.5) the remeshing left 2000-unit slivers on the wing.
  std::vector<int> patch(m.number_of_faces());
  for (Mesh::Face_index f : m.faces())
    patch[std::size_t(f)] = face_of[std::size_t(f)];
  auto constrained = m.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
  std::vector<Mesh::Edge_index> edges;
  for (Mesh::Edge_index e : m.edges()) {
    const auto h0 = m.halfedge(e), h1 = m.opposite(h0);
    const bool on_brep_edge = m.is_border(h0) || m.is_border(h1) ||
                              patch[std::size_t(m.face(h0))] != patch[std::size_t(m.face(h1))];
    constrained[e] = on_brep_edge;
    if (on_brep_edge)
      edges.push_back(e);
  }
  PMP::split_long_edges(edges, h, m, CGAL::parameters::edge_is_constrained_map(constrained));
  PMP::isotropic_remeshing(
      faces(m), h, m,
      CGAL::parameters::number_of_iterations(3).protect_constraints(true).edge_is_constrained_map(
          constrained));
  return m;
}

// The B-rep edges as polylines on the tessellation (the nodes BRepMesh put on them), so that
// Mesh_3's features lie exactly on its surface.
std::vector<std::vector<Point>> edge_polylines(const TopoDS_Shape& shape) {
  TopTools_IndexedDataMapOfShapeListOfShape faces_of;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, faces_of);
  std::vector<std::vector<Point>> r;
  for (int i = 1; i <= faces_of.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(faces_of.FindKey(i));
    if (BRep_Tool::Degenerated(e) || faces_of(i).IsEmpty())
      continue;
    const TopoDS_Face& f = TopoDS::Face(faces_of(i).First());
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tr = BRep_Tool::Triangulation(f, loc);
    if (tr.IsNull())
      continue;
    const Handle(Poly_PolygonOnTriangulation) p = BRep_Tool::PolygonOnTriangulation(e, tr, loc);
    if (p.IsNull())
      continue;
    std::vector<Point> line;
    for (int k = 1; k <= p->NbNodes(); ++k) {
      const gp_Pnt x = tr->Node(p->Node(k)).Transformed(loc.Transformation());
      line.emplace_back(x.X(), x.Y(), x.Z());
    }
    if (line.size() >= 2)
      r.push_back(line);
  }
  return r;
}

Mesh mesh3(const TopoDS_Shape& shape, double h) {
  using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K, Mesh>;
  using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
  using C3t3 =
      CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
  using Criteria = CGAL::Mesh_criteria_3<Tr>;
  Mesh surface = to_mesh(tessellation(shape, h / 20));
  if (!CGAL::is_closed(surface))
    throw std::runtime_error("Mesh_3 needs a closed surface: the model's tessellation has "
                             "border edges (an open shell or faces that do not meet)");
  Domain domain(surface);
  const auto lines = edge_polylines(shape);
  domain.add_features(lines.begin(), lines.end());
  // facet_size bounds the surface Delaunay balls' radius: h / sqrt 3 gives edges near h.
  const Criteria criteria(CGAL::parameters::edge_size = h, CGAL::parameters::facet_angle = 25,
                          CGAL::parameters::facet_size = h / std::sqrt(3.0),
                          CGAL::parameters::facet_distance = h / 10,
                          CGAL::parameters::cell_radius_edge_ratio = 3);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, CGAL::parameters::no_perturb(),
                                            CGAL::parameters::no_exude());
  Mesh out;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, out);
  return out;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "Usage: afsm_peer_cgal remesh|mesh3|mesh2 MODEL H OUTPUT.off\n";
    return 1;
  }
  const std::string mode = argv[1], model = argv[2], output = argv[4];
  try {
    const double h = std::stod(argv[3]);
    if (!(h > 0))
      throw std::runtime_error("the size must be positive");
    const AFSM::Cad_model m = AFSM::read_cad_model(model);
    Mesh out;
    if (mode == "remesh")
      out = remesh(m.shape, h);
    else if (mode == "mesh3")
      out = mesh3(m.shape, h);
    else if (mode == "mesh2") {
      std::size_t failed = 0;
      out = parametric_delaunay(m.shape, h, failed);
      // Read by compare.py: a face whose Mesh_2 refinement failed is left as a hole.
      std::cerr << "failed faces: " << failed << "\n";
    } else
      throw std::runtime_error("unknown mode '" + mode + "'");
    if (out.number_of_faces() == 0)
      throw std::runtime_error("no triangle");
    write_off(out, output);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "afsm_peer_cgal " << mode << ": " << model << ": " << e.what() << "\n";
    return 3;
  }
}
