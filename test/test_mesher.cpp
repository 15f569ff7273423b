// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The mesher on every native test shape: watertight, manifold, outward, free of
// self-intersections, nodes on the geometry, sizes and shapes as asked; policies, ideal-point
// methods, determinism, output maps and writers, and refusals of bad input.

#include "test_mesh_quality.h"
#include "test_support.h"
#include "thin_shapes.h"

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Source_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/IO/read_triangle_soup.h>
#include <CGAL/Advancing_front_surface_mesher/Mesh_quality.h>
#include <CGAL/Advancing_front_surface_mesher/IO/write_mesh.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

using namespace afsm_test;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace NP = AFSM::parameters;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Traits = AFSM::Native_brep_traits_3<>;
using AFSM::Vec3;

namespace {

struct Shape {
  std::string name;
  AFSM::Brep_3 brep;
  double size; // a coarse target length; the tests also use half of it
  bool closed;
};

std::vector<Shape> shapes() {
  return {{"box", AFSM::make_box(Vec3(0, 0, 0), Vec3(2, 1, 0.5)), 0.2, true},
          {"cylinder", AFSM::make_cylinder(1, 2), 0.2, true},
          {"sphere", AFSM::make_sphere(1), 0.2, true},
          {"torus", AFSM::make_torus(3, 1), 0.3, true},
          {"trimmed nurbs with hole", AFSM::make_trimmed_nurbs_patch_with_hole(), 0.2, false},
          {"stretched nurbs", AFSM::make_stretched_nurbs_patch(500), 0.2, false},
          {"nurbs body", AFSM::make_nurbs_body(), 0.15, true}};
}

struct Output {
  Mesh mesh;
  AFSM::Mesher_result result;
  Mesh::Property_map<Mesh::Face_index, std::size_t> patch;
  Mesh::Property_map<Mesh::Edge_index, bool> on_edge;
  Mesh::Property_map<Mesh::Vertex_index, AFSM::Brep_entity> entity;
};

template <class NamedParameters>
void mesh_into(const Traits& t, double h, Output& o, const NamedParameters& np) {
  o.patch = o.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  o.on_edge = o.mesh.add_property_map<Mesh::Edge_index, bool>("e:on_edge", false).first;
  o.entity = o.mesh.add_property_map<Mesh::Vertex_index, AFSM::Brep_entity>("v:entity").first;
  o.result = CGAL::advancing_front_surface_mesh(t, h, o.mesh,
                                                NP::vertex_brep_entity_map(o.entity, np)
                                                    .face_patch_map(o.patch)
                                                    .edge_is_constrained_map(o.on_edge));
}
void mesh_into(const Traits& t, double h, Output& o) {
  mesh_into(t, h, o, NP::Default());
}

struct Stats {
  double conformity, median_gamma, small_angle_share;
};

Stats stats(const Mesh& m, double h) {
  std::size_t in = 0, n = 0;
  for (auto e : m.edges()) {
    const double l =
        std::sqrt(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
    in += l >= h / std::sqrt(2.0) && l <= h * std::sqrt(2.0);
    ++n;
  }
  std::vector<double> g;
  std::size_t small = 0;
  for (auto f : m.faces()) {
    std::array<Vec3, 3> p;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      p[k++] = Vec3(m.point(v).x(), m.point(v).y(), m.point(v).z());
    g.push_back(AFSM::internal::gamma_quality(p[0], p[1], p[2]));
    double min_angle = 180;
    for (int i = 0; i < 3; ++i) {
      const Vec3 a = p[(i + 1) % 3] - p[i], b = p[(i + 2) % 3] - p[i];
      min_angle =
          std::min(min_angle, std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) *
                                  180 / AFSM::internal::pi);
    }
    small += min_angle < 20;
  }
  std::sort(g.begin(), g.end());
  return {double(in) / n, g[g.size() / 2], double(small) / g.size()};
}

// Every node on what its entity says: a vertex, an edge at t, a face at (u, v).
double worst_node_distance(const Traits& t, const Output& o) {
  double worst = 0;
  for (auto v : o.mesh.vertices()) {
    const AFSM::Brep_entity e = get(o.entity, v);
    K::Point_3 q;
    if (e.kind == AFSM::Brep_entity::vertex)
      q = t.point(Traits::Vertex_index(e.id));
    else if (e.kind == AFSM::Brep_entity::edge)
      q = t.point(Traits::Edge_index(e.id), e.u);
    else
      q = t.point(Traits::Face_index(e.id), K::Point_2(e.u, e.v));
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(q, o.mesh.point(v))));
  }
  return worst;
}

} // namespace

TEST_CASE("every native shape meshes watertight, valid and to size at two sizes", "[mesher]") {
  for (const Shape& s : shapes())
    for (double h : {s.size, 0.5 * s.size}) {
      INFO(s.name << " at h = " << h);
      const Traits t(s.brep);
      Output o;
      mesh_into(t, h, o);
      for (const auto& f : o.result.faces)
        INFO(f.reason);
      REQUIRE(o.result.is_success());
      CHECK(o.result.triangles == o.mesh.number_of_faces());
      CHECK(CGAL::is_valid_polygon_mesh(o.mesh));
      CHECK(o.result.nonmanifold_edges == 0);
      if (s.closed) {
        CHECK(CGAL::is_closed(o.mesh));
        CHECK(o.result.boundary_edges == 0);
        CHECK(PMP::is_outward_oriented(o.mesh));
      } else {
        CHECK_FALSE(CGAL::is_closed(o.mesh));
      }
      CHECK_FALSE(PMP::does_self_intersect(o.mesh));
      CHECK(worst_node_distance(t, o) <= 1e-9);
      const Stats st = stats(o.mesh, h);
      CHECK(st.conformity >= 0.9);
      CHECK(st.median_gamma >= 0.9);
      CHECK(st.small_angle_share < 0.001);
    }
}

TEST_CASE("output maps tell the B-rep face, edge and entity of the mesh elements", "[mesher]") {
  const AFSM::Brep_3 b = AFSM::make_cylinder(1, 2);
  const Traits t(b);
  Output o;
  mesh_into(t, 0.25, o);
  REQUIRE(o.result.is_success());
  std::map<std::size_t, std::size_t> per_face;
  for (auto f : o.mesh.faces())
    ++per_face[get(o.patch, f)];
  CHECK(per_face.size() == 3);
  std::size_t on_edge = 0, entity_edges = 0;
  for (auto e : o.mesh.edges())
    on_edge += get(o.on_edge, e);
  for (auto v : o.mesh.vertices())
    entity_edges += get(o.entity, v).kind != AFSM::Brep_entity::face;
  // The B-rep edges are closed curves (two circles) and the seam: as many mesh edges on them as
  // nodes not inside a face, plus the seam's one more segment than interior nodes.
  CHECK(on_edge > 0);
  CHECK(on_edge == entity_edges + 1);
  // Edges on a B-rep edge have their two ends on B-rep edges or vertices.
  for (auto e : o.mesh.edges())
    if (get(o.on_edge, e)) {
      CHECK(get(o.entity, o.mesh.vertex(e, 0)).kind != AFSM::Brep_entity::face);
      CHECK(get(o.entity, o.mesh.vertex(e, 1)).kind != AFSM::Brep_entity::face);
    }
}

TEST_CASE("a Polyhedron_3 receives the same mesh", "[mesher]") {
  const AFSM::Brep_3 b = AFSM::make_sphere(1);
  const Traits t(b);
  Mesh sm;
  CGAL::Polyhedron_3<K> poly;
  const auto r1 = CGAL::advancing_front_surface_mesh(t, 0.2, sm);
  const auto r2 = CGAL::advancing_front_surface_mesh(t, 0.2, poly);
  REQUIRE(r2.is_success());
  CHECK(poly.size_of_facets() == sm.number_of_faces());
  CHECK(poly.size_of_vertices() == sm.number_of_vertices());
  CHECK(CGAL::is_closed(poly));
  CHECK(PMP::is_outward_oriented(poly));
}

TEST_CASE("the improved ideal point meshes the 500:1 stretched patch; the standard one fails there",
          "[mesher][ideal point]") {
  const AFSM::Brep_3 b = AFSM::make_stretched_nurbs_patch(500);
  const Traits t(b);
  Output improved, standard;
  mesh_into(t, 0.1, improved, NP::ideal_point_method(AFSM::Ideal_point_method::improved));
  mesh_into(t, 0.1, standard, NP::ideal_point_method(AFSM::Ideal_point_method::standard));
  REQUIRE(improved.result.is_success());
  CHECK(stats(improved.mesh, 0.1).median_gamma >= 0.9);
  CHECK(improved.result.ideal_point.failures * 100 <= improved.result.ideal_point.calls);
  CHECK(improved.result.faces[0].checks_3d > 0); // the distortion is detected
  CHECK_FALSE(PMP::does_self_intersect(improved.mesh));
  // The standard method's Newton diverges for most sides: the counters show it, and the mesh
  // it leaves (only the validity checks keep it valid) is far coarser than the size asks.
  CHECK(standard.result.ideal_point.failures * 2 > standard.result.ideal_point.calls);
  CHECK(standard.result.triangles * 3 < improved.result.triangles);
}

TEST_CASE("both front priorities give valid meshes; old sides first keeps the front shorter",
          "[mesher][priority]") {
  const AFSM::Brep_3 b = AFSM::make_box(Vec3(0, 0, 0), Vec3(2, 1, 0.5));
  const Traits t(b);
  Output old_first, shortest;
  mesh_into(t, 0.04, old_first, NP::front_priority(AFSM::Old_sides_first()));
  mesh_into(t, 0.04, shortest, NP::front_priority(AFSM::Shortest_side_first()));
  REQUIRE(old_first.result.is_success());
  REQUIRE(shortest.result.is_success());
  CHECK(CGAL::is_closed(shortest.mesh));
  CHECK_FALSE(PMP::does_self_intersect(shortest.mesh));
  // Face 0 is the largest planar face (2 x 1).
  INFO("peak front: old sides first " << old_first.result.faces[0].peak_front_size
                                      << ", shortest side first "
                                      << shortest.result.faces[0].peak_front_size);
  CHECK(old_first.result.faces[0].peak_front_size < shortest.result.faces[0].peak_front_size);
}

namespace {
std::vector<double> flatten(const Mesh& m) {
  std::vector<double> out;
  for (auto v : m.vertices())
    for (int c = 0; c < 3; ++c)
      out.push_back(m.point(v)[c]);
  for (auto f : m.faces())
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      out.push_back(double(v.idx()));
  return out;
}
} // namespace

TEST_CASE("meshes are identical across runs and whatever the face order", "[mesher][determinism]") {
  const AFSM::Brep_3 b = AFSM::make_nurbs_body();
  const Traits t(b);
  Mesh m1, m2, m3;
  CGAL::advancing_front_surface_mesh(t, 0.12, m1);
  CGAL::advancing_front_surface_mesh(t, 0.12, m2);
  std::vector<std::size_t> reversed{5, 4, 3, 2, 1, 0};
  CGAL::advancing_front_surface_mesh(t, 0.12, m3, NP::faces_to_mesh(reversed));
  CHECK(flatten(m1) == flatten(m2));
  CHECK(flatten(m1) == flatten(m3));
}

TEST_CASE("a face's mesh does not depend on the other faces", "[mesher][determinism]") {
  const AFSM::Brep_3 b = AFSM::make_nurbs_body();
  const Traits t(b);
  const AFSM::Uniform_mesh_size_3<K> size(0.12);
  AFSM::Default_mesher_visitor v;
  AFSM::Advancing_front_mesher<Traits, AFSM::Uniform_mesh_size_3<K>> all(
      t, size, AFSM::Old_sides_first(), v, {});
  all.discretize_curves();
  AFSM::internal::Face_mesh alone, among;
  all.mesh_face(Traits::Face_index(3), alone);
  for (std::size_t f : {0, 1, 2})
    all.mesh_face(Traits::Face_index(f), among); // other faces first, then face 3 afresh
  among = AFSM::internal::Face_mesh();
  all.mesh_face(Traits::Face_index(3), among);
  REQUIRE(alone.triangles.size() == among.triangles.size());
  CHECK(alone.triangles == among.triangles);
  for (std::size_t i = 0; i < alone.nodes.size(); ++i)
    CHECK(alone.nodes[i].point == among.nodes[i].point);
}

namespace {
struct Counting_visitor : AFSM::Default_mesher_visitor {
  std::size_t triangles = 0, faces = 0, stop_after = 0;
  template <class F>
  void on_triangle_created(F, std::size_t, std::size_t, std::size_t) {
    ++triangles;
  }
  template <class F>
  void on_face_started(F) {
    ++faces;
  }
  bool stop_requested() const { return stop_after && triangles >= stop_after; }
};
} // namespace

TEST_CASE("the visitor sees every triangle and can stop the mesher", "[mesher][visitor]") {
  const AFSM::Brep_3 b = AFSM::make_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const Traits t(b);
  Counting_visitor v;
  Mesh m;
  const auto r =
      CGAL::advancing_front_surface_mesh(t, 0.2, m, CGAL::parameters::visitor(std::ref(v)));
  CHECK(v.faces == 6);
  CHECK(v.triangles == r.triangles);
  Counting_visitor stopper;
  stopper.stop_after = 10;
  Mesh m2;
  const auto r2 =
      CGAL::advancing_front_surface_mesh(t, 0.2, m2, CGAL::parameters::visitor(std::ref(stopper)));
  CHECK_FALSE(r2.is_success());
  CHECK(r2.faces[0].status == AFSM::Face_status::stopped);
}

TEST_CASE("bad input is refused with a clear error", "[mesher][errors]") {
  Mesh m;
  const AFSM::Brep_3 empty;
  CHECK_THROWS_WITH(CGAL::advancing_front_surface_mesh(Traits(empty), 0.1, m),
                    Catch::Contains("no face"));
  AFSM::Brep_3 broken;
  broken.add_face(AFSM::Plane());
  CHECK_THROWS_AS(CGAL::advancing_front_surface_mesh(Traits(broken), 0.1, m), AFSM::Invalid_brep);
  const AFSM::Brep_3 box = AFSM::make_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const Traits t(box);
  CHECK_THROWS_WITH(CGAL::advancing_front_surface_mesh(t, 0.0, m), Catch::Contains("positive"));
  CHECK_THROWS_WITH(CGAL::advancing_front_surface_mesh(t, -1.0, m), Catch::Contains("positive"));
  CHECK_THROWS_WITH(CGAL::advancing_front_surface_mesh(t, std::nan(""), m),
                    Catch::Contains("positive"));
  CHECK_THROWS_WITH(CGAL::advancing_front_surface_mesh(t, 1e-4, m),
                    Catch::Contains("triangles, more than the limit"));
  CHECK_THROWS_WITH(
      CGAL::advancing_front_surface_mesh(t, 0.1, m, NP::maximum_number_of_triangles(100)),
      Catch::Contains("more than the limit of 100"));
  CHECK_THROWS_WITH(
      CGAL::advancing_front_surface_mesh(t, 0.1, m, NP::faces_to_mesh(std::vector<std::size_t>{9})),
      Catch::Contains("no face 9"));
  CHECK(m.number_of_faces() == 0); // nothing written by a refused run
}

TEST_CASE("writers: every format by extension, atomically", "[mesher][io]") {
  const AFSM::Brep_3 b = AFSM::make_cylinder(1, 1);
  const Traits t(b);
  Output o;
  mesh_into(t, 0.3, o);
  REQUIRE(o.result.is_success());
  const std::string dir = "afsm_test_io_";
  for (const char* ext : {"off", "stl", "ply", "obj", "vtk", "msh"}) {
    const std::string path = dir + "cyl." + ext;
    AFSM::write_mesh(path, o.mesh, o.patch);
    std::ifstream in(path);
    REQUIRE(in.good());
    std::string first;
    std::getline(in, first);
    CHECK_FALSE(first.empty());
    std::ifstream part(path + ".part");
    CHECK_FALSE(part.good());
    if (std::string(ext) == "msh") {
      // Three physical groups, one per B-rep face, and every triangle written once.
      std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      CHECK(all.find("$PhysicalNames\n3\n") != std::string::npos);
      CHECK(all.find("\"face_2\"") != std::string::npos);
      CHECK(all.find("$Elements\n3 " + std::to_string(o.mesh.number_of_faces())) !=
            std::string::npos);
    }
    if (std::string(ext) == "off") {
      Mesh back;
      CHECK(CGAL::IO::read_polygon_mesh(path, back));
      CHECK(back.number_of_faces() == o.mesh.number_of_faces());
    }
    std::remove(path.c_str());
  }
  CHECK_THROWS_WITH(AFSM::write_mesh("x.unknown", o.mesh, o.patch),
                    Catch::Contains("unknown mesh format"));
  CHECK_THROWS_WITH(AFSM::write_mesh("/nonexistent-dir/x.off", o.mesh, o.patch),
                    Catch::Contains("cannot write"));
}

TEST_CASE("any mesher's file reads back as the same triangles", "[mesher][io]") {
  const AFSM::Brep_3 b = AFSM::make_cylinder(1, 1);
  const Traits t(b);
  Output o;
  mesh_into(t, 0.3, o);
  REQUIRE(o.result.is_success());
  const std::size_t nv = o.mesh.number_of_vertices(), nt = o.mesh.number_of_faces();
  // Gmsh 4.1 (ours), and the CGAL formats; STL repeats the points, merged on reading.
  for (const char* ext : {"msh", "off", "stl", "obj", "ply"}) {
    const std::string path = std::string("afsm_test_read.") + ext;
    AFSM::write_mesh(path, o.mesh, o.patch);
    const AFSM::Triangle_soup s = AFSM::read_triangle_soup(path);
    CHECK(s.triangles.size() == nt);
    CHECK(s.points.size() == nv);
    CHECK(AFSM::mesh_quality(
              s.points, s.triangles, [](const auto&) { return 0.0; }, false)
              .boundary_edges == 0);
    std::remove(path.c_str());
  }
  // Gmsh 2.2 with a quadrangle (split in two), a line element (skipped) and Windows line ends.
  {
    std::ofstream f("afsm_test_read22.msh");
    f << "$MeshFormat\r\n2.2 0 8\r\n$EndMeshFormat\r\n$Nodes\r\n5\r\n1 0 0 0\r\n"
         "2 1 0 0\r\n3 1 1 0\r\n7 0 1 0\r\n9 2 0 0\r\n$EndNodes\r\n$Elements\r\n3\r\n"
         "1 1 2 0 1 1 2\r\n2 3 2 0 1 1 2 3 7\r\n3 2 2 0 1 2 9 3\r\n$EndElements\r\n";
  }
  const AFSM::Triangle_soup s22 = AFSM::read_triangle_soup("afsm_test_read22.msh");
  CHECK(s22.points.size() == 5);
  CHECK(s22.triangles.size() == 3);
  CHECK(s22.split_polygons == 1);
  std::remove("afsm_test_read22.msh");
  // Errors name the file, the line and the reason.
  {
    std::ofstream f("afsm_test_bad.msh");
    f << "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n";
  }
  CHECK_THROWS_WITH(AFSM::read_triangle_soup("afsm_test_bad.msh"),
                    Catch::Contains("afsm_test_bad.msh:2: binary .msh is not read"));
  {
    std::ofstream f("afsm_test_bad.msh");
    f << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n"
         "1\n1 2 0 1 2 3\n$EndElements\n";
  }
  CHECK_THROWS_WITH(AFSM::read_triangle_soup("afsm_test_bad.msh"),
                    Catch::Contains("afsm_test_bad.msh:10: element refers to node 2"));
  std::remove("afsm_test_bad.msh");
  CHECK_THROWS_WITH(AFSM::read_triangle_soup("no_such_mesh.off"), Catch::Contains("cannot open"));
}

TEST_CASE("a point source grades the mesh and the mesh stays valid", "[mesher][sizing]") {
  const AFSM::Brep_3 b = AFSM::make_box(Vec3(0, 0, 0), Vec3(2, 1, 0.5));
  const Traits t(b);
  const K::Point_3 source(0, 0, 0.5);
  const AFSM::Point_source_mesh_size_3<K> size(0.2, source, 0.02, 0.05, 0.25);
  Mesh m;
  const auto r = CGAL::advancing_front_surface_mesh(t, size, m);
  REQUIRE(r.is_success());
  CHECK(CGAL::is_closed(m));
  CHECK(PMP::is_outward_oriented(m));
  CHECK_FALSE(PMP::does_self_intersect(m));
  // Edge lengths follow the local target: most within [0.707, 1.414] of the size at their midpoint.
  std::size_t in = 0, near_source = 0;
  for (auto e : m.edges()) {
    const K::Point_3 p = m.point(m.vertex(e, 0)), q = m.point(m.vertex(e, 1));
    const double l = std::sqrt(CGAL::squared_distance(p, q));
    const double target = size.spacing(CGAL::midpoint(p, q));
    in += l >= target / std::sqrt(2.0) && l <= target * std::sqrt(2.0);
    near_source +=
        std::sqrt(CGAL::squared_distance(CGAL::midpoint(p, q), source)) < 0.05 && l < 0.04;
  }
  CHECK(double(in) / m.number_of_edges() >= 0.85);
  CHECK(near_source > 10);
  CHECK_THROWS_WITH(AFSM::Point_source_mesh_size_3<K>(0.2, source, 0.02, 0.3, 0.1),
                    Catch::Contains("r1 < r2"));
}

TEST_CASE("intersections between touching bodies are told from defects of one body",
          "[mesher][quality]") {
  namespace AFSM = CGAL::Advancing_front_surface_mesher;
  // Two squares (two triangles each) crossing each other, and a third square folded onto
  // itself: its triangles share an edge and overlap.
  const std::vector<std::array<double, 3>> p{
      {0, 0, 0},     {1, 0, 0},    {1, 1, 0},   {0, 1, 0},    // square in z = 0
      {0.5, -1, -1}, {0.5, 2, -1}, {0.5, 2, 1}, {0.5, -1, 1}, // square in x = 0.5, across it
      {5, 0, 0},     {6, 0, 0},    {5, 1, 0},   {6, 0.5, 0}}; // a fold: 8-9-10 and 9-8-11
  const std::vector<std::array<std::size_t, 3>> t{{0, 1, 2}, {0, 2, 3},  {4, 5, 6},
                                                  {4, 6, 7}, {8, 9, 10}, {9, 8, 11}};
  const AFSM::Mesh_quality q =
      AFSM::mesh_quality(p, t, [](const std::array<double, 3>&) { return 0.0; });
  CHECK(q.self_intersecting_pairs_within_component == 1);
  CHECK(q.self_intersecting_pairs > 1);
  const std::vector<std::size_t> c = AFSM::internal::edge_components(t);
  CHECK(c[0] == c[1]);
  CHECK(c[2] == c[3]);
  CHECK(c[0] != c[2]);
  CHECK(c[4] == c[5]);
}

namespace {

// A plane face (z = 0, parameters = x, y) bounded by one loop of line edges through `corners`
// (counter-clockwise).
AFSM::Brep_3 make_polygon_face(const std::vector<AFSM::Vec2>& corners) {
  AFSM::Brep_3 b;
  std::vector<AFSM::Brep_3::Vertex_index> v;
  for (const AFSM::Vec2& c : corners)
    v.push_back(b.add_vertex(Vec3(c.x(), c.y(), 0)));
  const auto f = b.add_face(AFSM::Plane());
  std::vector<AFSM::Brep_3::Loop_item> loop;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const std::size_t j = (i + 1) % corners.size();
    const auto e = b.add_edge(AFSM::Line_segment<3>(Vec3(corners[i].x(), corners[i].y(), 0),
                                                    Vec3(corners[j].x(), corners[j].y(), 0)),
                              v[i], v[j]);
    loop.push_back({e, false, AFSM::Line_segment<2>(corners[i], corners[j])});
  }
  b.add_loop(f, loop);
  return b;
}

// A comb: a base strip with teeth 0.8 wide and slots 0.2 wide, narrower than the size.
std::vector<AFSM::Vec2> comb(int teeth) {
  std::vector<AFSM::Vec2> c{{0, 0}, {double(teeth), 0}};
  for (int k = teeth; k > 1; --k)
    for (const AFSM::Vec2& p : {AFSM::Vec2(k, 3), AFSM::Vec2(k - 0.8, 3), AFSM::Vec2(k - 0.8, 0.5),
                                AFSM::Vec2(k - 1, 0.5)})
      c.push_back(p);
  c.push_back({1, 3});
  c.push_back({0, 3});
  return c;
}

double polygon_area(const std::vector<AFSM::Vec2>& c) {
  double a = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const AFSM::Vec2 &p = c[i], &q = c[(i + 1) % c.size()];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return a / 2;
}

// The face mesh in the plane covers exactly the region: every boundary side is one triangle's
// edge in its direction, every inner edge two triangles' in opposite directions, the triangles
// are counter-clockwise and their areas add up to the region's.
void check_plane_face_mesh(const AFSM::internal::Face_mesh& m,
                           const std::vector<std::array<std::uint32_t, 2>>& sides,
                           double region_area) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  double area = 0;
  for (const auto& t : m.triangles) {
    const AFSM::Vec2 a = m.nodes[t[0]].uv, b = m.nodes[t[1]].uv, c = m.nodes[t[2]].uv;
    const double a2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    CHECK(a2 > 0);
    area += a2 / 2;
    for (int k = 0; k < 3; ++k)
      ++directed[{t[k], t[(k + 1) % 3]}];
  }
  CHECK(area == Approx(region_area).epsilon(1e-9));
  for (const auto& s : sides) {
    CHECK(directed[{s[0], s[1]}] == 1);
    CHECK(directed.count({s[1], s[0]}) == 0);
    directed.erase({s[0], s[1]});
  }
  for (const auto& [e, n] : directed) {
    CHECK(n == 1);
    CHECK(directed.count({e.second, e.first}) == 1);
  }
}

// A comb face at a uniform size: its curves discretized and its initial front built.
struct Comb_face {
  using Size = AFSM::Uniform_mesh_size_3<K>;
  using Mesher = AFSM::Advancing_front_mesher<Traits, Size>;
  Comb_face(int teeth, double h, const Mesher::Options& o = Mesher::Options())
      : area(polygon_area(comb(teeth))), brep(make_polygon_face(comb(teeth))), traits(brep),
        size(h), mesher(traits, size, AFSM::Old_sides_first(), visitor, o) {
    mesher.discretize_curves();
    front = mesher.initial_front(Traits::Face_index(0), mesh);
  }
  double area;
  AFSM::Brep_3 brep;
  Traits traits;
  Size size;
  AFSM::Default_mesher_visitor visitor;
  Mesher mesher;
  AFSM::internal::Face_mesh mesh;
  Mesher::Front front;
};

} // namespace

TEST_CASE("a front stopped by its step budget is closed by the constrained Delaunay fallback",
          "[mesher][robustness]") {
  Comb_face::Mesher::Options o;
  o.max_steps = 40; // far fewer than the face needs
  Comb_face c(6, 0.35, o);
  const AFSM::Face_report r = c.mesher.triangulate(Traits::Face_index(0), c.mesh, c.front);
  CHECK(r.status == AFSM::Face_status::meshed);
  CHECK(r.fallback_sides > 0);
  CHECK(r.fallback_nodes > 0);
  // Why the front stopped stays on record, as data, after the fallback closed the face.
  CHECK(r.stall.rule == AFSM::Face_report::Stall::step_budget);
  CHECK(r.stall.open_sides > 0);
  check_plane_face_mesh(c.mesh, c.front, c.area);
}

TEST_CASE("the constrained Delaunay fallback closes a whole face from its boundary",
          "[mesher][robustness]") {
  Comb_face c(4, 0.3);
  const Traits& t = c.traits;
  const Comb_face::Size& size = c.size;
  using Mesher = Comb_face::Mesher;
  const Mesher::Geometry g(t, Traits::Face_index(0), size);
  AFSM::internal::Hole_closer<Mesher::Geometry> closer(g, c.mesh);
  REQUIRE(closer.close(c.front));
  CHECK(closer.added_nodes() > 10); // refined inside, not only the boundary's fan
  check_plane_face_mesh(c.mesh, c.front, c.area);
  // Crossing sides are refused and the mesh is left as it was.
  AFSM::internal::Face_mesh bowtie;
  for (const AFSM::Vec2& p :
       {AFSM::Vec2(0, 0), AFSM::Vec2(1, 1), AFSM::Vec2(1, 0), AFSM::Vec2(0, 1)})
    bowtie.nodes.push_back({p, Vec3(p.x(), p.y(), 0), AFSM::internal::no_vertex, Vec3(0, 0, 1)});
  bowtie.boundary_nodes = 4;
  AFSM::internal::Hole_closer<Mesher::Geometry> refuse(g, bowtie);
  CHECK_FALSE(refuse.close({{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
  CHECK(bowtie.nodes.size() == 4);
  CHECK(bowtie.triangles.empty());
  CHECK_FALSE(refuse.failure().empty());
}

TEST_CASE("a loop of two edges gets a front of four sides", "[mesher][robustness]") {
  // A line and a shallow arc between the same two vertices: each would be one segment.
  AFSM::Brep_3 b;
  const auto a = b.add_vertex(Vec3(0, 0, 0)), c = b.add_vertex(Vec3(1, 0, 0));
  const double r = std::sqrt(0.25 + 4), ta = std::atan2(2.0, -0.5), tc = std::atan2(2.0, 0.5);
  const auto line = b.add_edge(AFSM::Line_segment<3>(Vec3(0, 0, 0), Vec3(1, 0, 0)), a, c);
  const auto arc = b.add_edge(
      AFSM::Circle_arc<3>(Vec3(0.5, -2, 0), Vec3::UnitX(), Vec3::UnitY(), r, tc, ta), c, a);
  const auto f = b.add_face(AFSM::Plane());
  b.add_loop(f, {{line, false, AFSM::Line_segment<2>(AFSM::Vec2(0, 0), AFSM::Vec2(1, 0))},
                 {arc, false,
                  AFSM::Circle_arc<2>(AFSM::Vec2(0.5, -2), AFSM::Vec2(1, 0), AFSM::Vec2(0, 1), r,
                                      tc, ta)}});
  const Traits t(b);
  Output o;
  // A size far larger than the face, kept there: the thin-face rule would refine it.
  mesh_into(t, 5.0, o, NP::refine_thin_faces(false));
  REQUIRE(o.result.failed_faces() == 0);
  CHECK(o.result.triangles >= 2);
  CHECK(o.result.boundary_edges == 4);
  CHECK(o.result.nonmanifold_edges == 0);
}

TEST_CASE("no node is placed where an edge's curve hooks inside its vertex's tolerance",
          "[mesher][robustness]") {
  // A triangle whose first side's curve starts 0.001 from vertex a (tolerance 0.0015) and
  // swings through a hook 0.002 across before it heads for c: at a size of 0.1, the hook's
  // turning alone would put a node there, 0.0013 from a: slivers.
  const double tol = 1.5e-3;
  const std::vector<double> knots{0, 0, 0, 0.1, 0.2, 1, 1, 1};
  const std::vector<AFSM::Vec2> hook{
      {0.001, 0}, {0.0005, 0.0008}, {0.002, 0.0012}, {0.1, 0.001}, {1, 0}};
  std::vector<Vec3> hook3;
  for (const auto& p : hook)
    hook3.emplace_back(p.x(), p.y(), 0);
  AFSM::Brep_3 b;
  const auto a = b.add_vertex(Vec3(0, 0, 0), tol), c = b.add_vertex(Vec3(1, 0, 0)),
             d = b.add_vertex(Vec3(0, 1, 0));
  const auto ac = b.add_edge(AFSM::Nurbs_curve<3>(2, knots, hook3), a, c, std::nullopt, tol);
  const auto cd = b.add_edge(AFSM::Line_segment<3>(Vec3(1, 0, 0), Vec3(0, 1, 0)), c, d);
  const auto da = b.add_edge(AFSM::Line_segment<3>(Vec3(0, 1, 0), Vec3(0, 0, 0)), d, a);
  const auto f = b.add_face(AFSM::Plane());
  b.add_loop(f, {{ac, false, AFSM::Nurbs_curve<2>(2, knots, hook)},
                 {cd, false, AFSM::Line_segment<2>(AFSM::Vec2(1, 0), AFSM::Vec2(0, 1))},
                 {da, false, AFSM::Line_segment<2>(AFSM::Vec2(0, 1), AFSM::Vec2(0, 0))}});
  const Traits t(b);
  const auto nodes = AFSM::internal::discretize_edge(t, ac, AFSM::Uniform_mesh_size_3<K>(0.1));
  REQUIRE(nodes.segments() >= 9);
  for (std::size_t k = 1; k + 1 < nodes.points.size(); ++k)
    CHECK(nodes.points[k].norm() > tol + 0.001);
  Output o;
  mesh_into(t, 0.1, o);
  REQUIRE(o.result.failed_faces() == 0);
  CHECK_FALSE(PMP::does_self_intersect(o.mesh));
}

TEST_CASE("a curve's turns tighter than its tolerance gather no nodes", "[mesher][robustness]") {
  // A hairpin 1e-4 wide on an edge of tolerance 1e-3: its curvature (2e4) would ask for a node
  // every few nanometres at the turn; the CAD does not know its shape at that scale.
  const double tol = 1e-3;
  AFSM::Brep_3 b;
  const auto a = b.add_vertex(Vec3(0, 0, 0)), c = b.add_vertex(Vec3(0, 1e-4, 0));
  const auto e = b.add_edge(
      AFSM::Nurbs_curve<3>(2, {0, 0, 0, 1, 2, 2, 2},
                           {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1e-4, 0), Vec3(0, 1e-4, 0)}),
      a, c, std::nullopt, tol);
  const Traits t(b);
  const auto nodes = AFSM::internal::discretize_edge(t, e, AFSM::Uniform_mesh_size_3<K>(0.1));
  REQUIRE(nodes.segments() >= 19); // the size still rules along the strands
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < nodes.points.size(); ++k)
    closest = std::min(closest, (nodes.points[k] - nodes.points[k - 1]).norm());
  CHECK(closest > 0.1 * tol);
}

namespace {
// A straight edge from (0, 0, 0) to (1, 0, 0) whose second derivative spikes at t = 0.5 (as at a
// writer's knot): a curvature of 1e6 where the tangent does not turn at all.
struct Spiking_edge {
  using FT = double;
  using Point_3 = K::Point_3;
  using Vector_3 = K::Vector_3;
  using Edge_index = int;
  using Vertex_index = int;
  struct Curve_evaluation {
    Point_3 point;
    Vector_3 d1, d2;
  };
  std::pair<double, double> parameter_range(int) const { return {0, 1}; }
  int source(int) const { return 0; }
  int target(int) const { return 1; }
  Point_3 point(int v) const { return Point_3(v, 0, 0); }
  Point_3 point(int, double t) const { return Point_3(t, 0, 0); }
  bool is_degenerate(int) const { return false; }
  double tolerance(int) const { return 1e-7; }
  double arc_length(int, double a, double b) const { return std::abs(b - a); }
  Curve_evaluation evaluate(int, double t, int = 0) const {
    return {Point_3(t, 0, 0), Vector_3(1, 0, 0),
            Vector_3(0, std::abs(t - 0.5) < 1e-9 ? 1e6 : 0, 0)};
  }
};
} // namespace

namespace {
// Two triangles of one plane face crossing each other, no corner inside the face, meshed at 0.5:
// nothing tells the CAD's fold from the mesh's.
struct Crossing_pair {
  using Sizing = AFSM::Locally_refined_mesh_size_3<AFSM::Uniform_mesh_size_3<K>>;
  using Classifier =
      AFSM::internal::Intersection_classifier<Traits, std::vector<Vec3>,
                                              std::vector<std::array<std::uint32_t, 3>>, Sizing>;
  const AFSM::Brep_3 square = make_rectangle(2, 2);
  const Traits t{square};
  const std::vector<Vec3> points{Vec3(0, 0, 0),        Vec3(2, 0, 0),        Vec3(1, 1, 0),
                                 Vec3(0.8, 0.4, -0.5), Vec3(1.2, 0.4, -0.5), Vec3(1, 0.4, 0.5)};
  const std::vector<std::array<std::uint32_t, 3>> triangles{{0, 1, 2}, {3, 4, 5}};
  const std::vector<std::uint32_t> face{0, 0};
  const std::vector<std::size_t> group{0};
  const std::vector<bool> interior = std::vector<bool>(6, false);
  const AFSM::Uniform_mesh_size_3<K> base{0.5};
  Sizing sizing{base};

  AFSM::internal::Intersection_analysis classify(bool guarded) {
    return Classifier(t, points, triangles, face, group, interior, sizing)
        .run(true, [guarded](std::uint32_t) { return guarded; });
  }
  Vec3 centre() const {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : points)
      c += p / 6;
    return c;
  }
};
} // namespace

TEST_CASE("a face whose mesh cuts itself is meshed again guarded before its size is halved",
          "[mesher][repair]") {
  Crossing_pair x;
  const auto first = x.classify(false);
  CHECK(first.pairs == 1);
  CHECK(first.folded_faces == std::vector<std::uint32_t>{0});
  CHECK(first.zones.empty()); // the same size first, without swaps and with the 3D check
  const auto again = x.classify(true);
  CHECK(again.folded_faces.empty());
  CHECK_FALSE(again.zones.empty()); // guarded already: only a finer mesh can mend it
}

TEST_CASE(
    "a repair zone halves the crossing triangles' size and not a narrower zone's at its centre",
    "[mesher][repair]") {
  // A zone of size 0.01 and radius 0.01 at the pair's centre (a slit's): the ball around the
  // pair reaches metres around it.
  Crossing_pair x;
  const Vec3 c = x.centre();
  x.sizing.refine({AFSM::Refinement_zone({c.x(), c.y(), c.z()}, 0.01, 0.02)});
  const auto a = x.classify(true);
  REQUIRE_FALSE(a.zones.empty());
  x.sizing.refine(a.zones);
  const auto spacing = [&](const Vec3& p) {
    return CGAL::to_double(x.sizing.spacing(K::Point_3(p.x(), p.y(), p.z())));
  };
  CHECK(spacing(c) <= 0.01 + 1e-12);                   // the narrow zone stays
  CHECK(spacing(c + Vec3(0.3, 0, 0)) == Approx(0.25)); // half the triangles' size
  CHECK(spacing(c + Vec3(0, 0.5, 0)) == Approx(0.25)); // (was 0.005 all around)
}

TEST_CASE("a spike of a curve's curvature where it does not turn gathers no nodes",
          "[mesher][robustness]") {
  // Sampled at the spike, the curvature would be integrated over a whole sample piece: a cluster
  // of nodes a micrometre apart beside segments of the size (slivers at the boundary).
  const auto nodes =
      AFSM::internal::discretize_edge(Spiking_edge(), 0, AFSM::Uniform_mesh_size_3<K>(0.1));
  CHECK(nodes.segments() == 10);
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < nodes.points.size(); ++k)
    closest = std::min(closest, (nodes.points[k] - nodes.points[k - 1]).norm());
  CHECK(closest > 0.09);
}

TEST_CASE("a face's triangles fill its front exactly or the face is closed again",
          "[mesher][robustness]") {
  const std::vector<AFSM::internal::Face_node> nodes(
      6, {AFSM::Vec2::Zero(), Vec3::Zero(), AFSM::internal::no_vertex, Vec3::UnitZ()});
  // A square 0-1-2-3 with a centre node 4: four triangles fill it.
  const std::vector<std::array<std::uint32_t, 2>> square{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  std::vector<AFSM::internal::Triangle> fan{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  CHECK(AFSM::internal::fills_front(nodes, fan, square));
  auto without = fan;
  without.pop_back(); // a gap
  CHECK_FALSE(AFSM::internal::fills_front(nodes, without, square));
  auto twice = fan;
  twice.push_back(fan[0]); // a triangle laid twice
  CHECK_FALSE(AFSM::internal::fills_front(nodes, twice, square));
  auto outside = fan;
  outside.push_back({1, 0, 5}); // beyond a side
  outside.push_back({0, 5, 1});
  CHECK_FALSE(AFSM::internal::fills_front(nodes, outside, square));
  // A slit 4-5 across the square (a side and its reverse both on the front): a triangle on
  // each of its sides.
  const std::vector<std::array<std::uint32_t, 2>> slit{{0, 1}, {1, 2}, {2, 3},
                                                       {3, 0}, {4, 5}, {5, 4}};
  std::vector<AFSM::internal::Triangle> around{{0, 1, 5}, {0, 5, 4}, {1, 2, 5},
                                               {0, 4, 3}, {2, 3, 4}, {2, 4, 5}};
  CHECK(AFSM::internal::fills_front(nodes, around, slit));
  around.pop_back();
  CHECK_FALSE(AFSM::internal::fills_front(nodes, around, slit));
}

TEST_CASE("curves closer than their chords' sagitta are refined until the front is valid",
          "[mesher][robustness]") {
  // An annulus 0.001 wide whose circles start at different angles: at the size, the outer
  // circle's chords cut the inner circle's.
  const double w = 1e-3, r = 1, turn = AFSM::internal::pi / 13;
  AFSM::Brep_3 b;
  const Vec3 x_in(std::cos(turn), std::sin(turn), 0), y_in(-std::sin(turn), std::cos(turn), 0);
  const auto vo = b.add_vertex(Vec3(r + w, 0, 0)), vi = b.add_vertex(r * x_in);
  const auto outer =
      b.add_edge(AFSM::Circle_arc<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), r + w), vo, vo);
  const auto inner = b.add_edge(AFSM::Circle_arc<3>(Vec3::Zero(), x_in, y_in, r), vi, vi);
  const auto f = b.add_face(AFSM::Plane());
  b.add_loop(f,
             {{outer, false,
               AFSM::Circle_arc<2>(AFSM::Vec2(0, 0), AFSM::Vec2(1, 0), AFSM::Vec2(0, 1), r + w)}});
  b.add_loop(f, {{inner, true,
                  AFSM::Circle_arc<2>(AFSM::Vec2(0, 0), AFSM::Vec2(x_in.x(), x_in.y()),
                                      AFSM::Vec2(y_in.x(), y_in.y()), r)}});
  const Traits t(b);
  Output o;
  mesh_into(t, 0.5, o);
  REQUIRE(o.result.failed_faces() == 0);
  CHECK(o.result.boundary_splits > 0);
  CHECK(o.result.nonmanifold_edges == 0);
  CHECK_FALSE(PMP::does_self_intersect(o.mesh));
}

TEST_CASE("loops touching at a vertex mesh", "[mesher][robustness]") {
  // A square whose left side passes through V = (-1, 0), and a hole: a circle through V,
  // tangent to that side there.
  AFSM::Brep_3 b = make_polygon_face({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, 0}});
  const AFSM::Brep_3::Vertex_index v4(4);
  const AFSM::Brep_3::Face_index f(0);
  const auto hole = b.add_edge(
      AFSM::Circle_arc<3>(Vec3(-0.5, 0, 0), -Vec3::UnitX(), -Vec3::UnitY(), 0.5), v4, v4);
  b.add_loop(
      f, {{hole, true,
           AFSM::Circle_arc<2>(AFSM::Vec2(-0.5, 0), AFSM::Vec2(-1, 0), AFSM::Vec2(0, -1), 0.5)}});
  const Traits t(b);
  for (double h : {0.4, 0.15}) {
    Output o;
    mesh_into(t, h, o);
    INFO("size " << h);
    REQUIRE(o.result.failed_faces() == 0);
    CHECK(o.result.nonmanifold_edges == 0);
    CHECK_FALSE(PMP::does_self_intersect(o.mesh));
  }
}

TEST_CASE("a boundary whose curves cross is refused at once, naming its edges",
          "[mesher][robustness]") {
  // A loop of positive area whose fourth side crosses the first: no halving parts two curves
  // that cross, and no front closes the region.
  const AFSM::Brep_3 b = make_polygon_face({{0, 0}, {3, 0}, {3, 3}, {1, 3}, {2, -1}});
  const Traits t(b);
  REQUIRE(AFSM::validate_brep(t).is_valid()); // closed, counter-clockwise: only the mesher sees it
  Output o;
  mesh_into(t, 0.2, o);
  REQUIRE(o.result.faces.size() == 1);
  const AFSM::Face_report& f = o.result.faces[0];
  CHECK(f.status == AFSM::Face_status::invalid_brep);
  CHECK_THAT(f.reason, Catch::Contains("crosses itself") && Catch::Contains("edges 0 3"));
  CHECK(f.triangles == 0);
}

TEST_CASE("curves that halving does not part are not halved again by a repair round",
          "[mesher][robustness]") {
  // A spike whose way back runs along its way out: every halved chord there crosses again, so
  // ten halvings gave 2^10 times the nodes, and a repair round, dividing the curves anew,
  // 2^10 times more (a file that never finished).
  const AFSM::Brep_3 b =
      make_polygon_face({{0, 0}, {3, 0}, {3, 3}, {0, 3}, {0, 2}, {2, 2}, {1, 2}});
  const Traits t(b);
  const AFSM::Uniform_mesh_size_3<K> size(0.5);
  AFSM::Default_mesher_visitor v;
  AFSM::Advancing_front_mesher<Traits, AFSM::Uniform_mesh_size_3<K>> m(
      t, size, AFSM::Old_sides_first(), v, {});
  m.discretize_curves();
  const std::size_t first = m.boundary_splits();
  // The overlap's segments nearly doubled six times (ten rounds gave 28 191 splits).
  CHECK(first > 100);
  CHECK(first < 4000);
  AFSM::Refinement_zone far;
  far.centre = {100, 100, 100};
  far.radius = 1;
  far.factor = 0.5;
  m.discretize_curves({far}); // the edges keep their nodes (out of the zone's reach)
  CHECK(m.boundary_splits() == first);
  AFSM::Refinement_zone all;
  all.centre = {1.5, 1.5, 0};
  all.radius = 10;
  all.factor = 0.5;
  m.discretize_curves({all}); // divided anew: the overlap is not halved again
  CHECK(m.boundary_splits() < first);
  AFSM::internal::Face_mesh mesh;
  const AFSM::Face_report f = m.mesh_face(Traits::Face_index(0), mesh);
  CHECK(f.status == AFSM::Face_status::invalid_brep);
  CHECK_THAT(f.reason, Catch::Contains("crosses itself") && Catch::Contains("4 5"));
}

TEST_CASE("the 3D check can be forced on every candidate and keeps the mesh valid",
          "[mesher][robustness][3d check]") {
  const AFSM::Brep_3 b = AFSM::make_nurbs_body();
  const Traits t(b);
  Output plain, forced;
  mesh_into(t, 0.12, plain);
  mesh_into(t, 0.12, forced, NP::check_3d_everywhere(true));
  REQUIRE(forced.result.is_success());
  std::size_t checked = 0, accepted_plain = 0;
  for (const auto& f : forced.result.faces) {
    CHECK(f.checks_3d >= f.triangles); // every triangle made by the front was checked
    checked += f.checks_3d;
  }
  for (const auto& f : plain.result.faces)
    accepted_plain += f.checks_3d;
  CHECK(checked > accepted_plain); // by default only the distorted places are
  CHECK(CGAL::is_closed(forced.mesh));
  CHECK_FALSE(PMP::does_self_intersect(forced.mesh));
}

TEST_CASE("a pole reached through two vertices is one mesh vertex", "[mesher][robustness]") {
  // A lune of the unit sphere, 0 <= u <= pi/2, whose meridians end at two vertices at the north
  // pole, joined there by a degenerate edge (as CAD writers often give it).
  constexpr double hp = AFSM::internal::pi / 2;
  AFSM::Brep_3 b;
  const auto s = b.add_vertex(Vec3(0, 0, -1)), n1 = b.add_vertex(Vec3(0, 0, 1)),
             n2 = b.add_vertex(Vec3(0, 0, 1));
  const auto m0 = b.add_edge(
      AFSM::Circle_arc<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), 1, -hp, hp), s, n1);
  const auto m1 = b.add_edge(
      AFSM::Circle_arc<3>(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ(), 1, -hp, hp), s, n2);
  const auto ps = b.add_degenerate_edge(s, {0, hp});
  const auto pn = b.add_degenerate_edge(n1, n2, {0, hp});
  const auto f = b.add_face(AFSM::Sphere(AFSM::Frame(), 1));
  b.add_loop(f,
             {{ps, false, AFSM::Line_segment<2>(AFSM::Vec2(0, -hp), AFSM::Vec2(hp, -hp), 0, hp)},
              {m1, false, AFSM::Line_segment<2>(AFSM::Vec2(hp, -hp), AFSM::Vec2(hp, hp), -hp, hp)},
              {pn, true, AFSM::Line_segment<2>(AFSM::Vec2(0, hp), AFSM::Vec2(hp, hp), 0, hp)},
              {m0, true, AFSM::Line_segment<2>(AFSM::Vec2(0, -hp), AFSM::Vec2(0, hp), -hp, hp)}});
  const Traits t(b);
  Output o;
  mesh_into(t, 0.2, o);
  REQUIRE(o.result.failed_faces() == 0);
  std::size_t at_pole = 0;
  for (auto v : o.mesh.vertices()) {
    CHECK_FALSE(o.mesh.is_isolated(v));
    at_pole += (o.mesh.point(v) - K::Point_3(0, 0, 1)).squared_length() < 1e-20;
  }
  CHECK(at_pole == 1);
  for (auto fc : o.mesh.faces())
    CHECK_FALSE(PMP::is_degenerate_triangle_face(fc, o.mesh));
  CHECK_FALSE(PMP::does_self_intersect(o.mesh));
}

namespace {

// A sphere face added to `b`, centred at `c`, its seam towards `towards` (a unit vector normal
// to z); `reversed` makes it bound a cavity.
void add_sphere(AFSM::Brep_3& b, const Vec3& c, double radius, bool reversed,
                const Vec3& towards = Vec3::UnitX()) {
  constexpr double tp = AFSM::internal::two_pi, hp = AFSM::internal::pi / 2;
  const auto south = b.add_vertex(c - radius * Vec3::UnitZ()),
             north = b.add_vertex(c + radius * Vec3::UnitZ());
  const auto seam =
      b.add_edge(AFSM::Circle_arc<3>(c, towards, Vec3::UnitZ(), radius, -hp, hp), south, north);
  const auto ps = b.add_degenerate_edge(south, {0, tp});
  const auto pn = b.add_degenerate_edge(north, {0, tp});
  const auto f = b.add_face(AFSM::Sphere(AFSM::Frame(c, Vec3::UnitZ(), towards), radius), reversed);
  b.add_loop(
      f, {{ps, false, AFSM::Line_segment<2>(AFSM::Vec2(0, -hp), AFSM::Vec2(tp, -hp), 0, tp)},
          {seam, false, AFSM::Line_segment<2>(AFSM::Vec2(tp, -hp), AFSM::Vec2(tp, hp), -hp, hp)},
          {pn, true, AFSM::Line_segment<2>(AFSM::Vec2(0, hp), AFSM::Vec2(tp, hp), 0, tp)},
          {seam, true, AFSM::Line_segment<2>(AFSM::Vec2(0, -hp), AFSM::Vec2(0, hp), -hp, hp)}});
}

// Intersecting triangle pairs of a mesh, by the same exact test as the checks.
std::size_t intersecting_pairs(const Mesh& m) {
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(m, std::back_inserter(pairs));
  return pairs.size();
}

} // namespace

TEST_CASE("a thin wall's chords that cut the other side are meshed again finer",
          "[mesher][robustness][repair]") {
  // A hollow ball 0.05 thick: at size 0.8 the outer sphere's chords dip below the inner one.
  AFSM::Brep_3 b;
  add_sphere(b, Vec3::Zero(), 1.0, false);
  add_sphere(b, Vec3::Zero(), 0.95, true);
  const Traits t(b);
  const std::vector<std::size_t> one_body{0, 0};
  Mesh unrepaired;
  const AFSM::Mesher_result r0 = AFSM::advancing_front_surface_mesh(
      t, 0.8, unrepaired, NP::face_groups(one_body, NP::repair_intersections(false)));
  REQUIRE(r0.failed_faces() == 0);
  CHECK(r0.intersecting_pairs_found == -1); // not checked
  REQUIRE(intersecting_pairs(unrepaired) > 0);

  Mesh m;
  const AFSM::Mesher_result r =
      AFSM::advancing_front_surface_mesh(t, 0.8, m, NP::face_groups(one_body));
  CHECK(r.failed_faces() == 0);
  CHECK(r.intersecting_pairs_found > 0);
  CAPTURE(r.repair_rounds, r.refinement_zones, r.intersecting_pairs_found, r.cad_defects.size());
  CHECK(r.intersecting_pairs_left == 0);
  CHECK(r.repair_rounds >= 1);
  CHECK(r.refinement_zones > 0);
  CHECK(r.cad_defects.empty());
  CHECK(intersecting_pairs(m) == 0);
  CHECK(r.boundary_edges == 0);
  CHECK(r.nonmanifold_edges == 0);
  CHECK(num_faces(m) > num_faces(unrepaired)); // finer where it was mended

  // Two separate bodies (the default: faces joined by edges) may touch: nothing is repaired.
  Mesh apart;
  const AFSM::Mesher_result ra = AFSM::advancing_front_surface_mesh(t, 0.8, apart);
  CHECK(ra.intersecting_pairs_found == 0);
  CHECK(num_faces(apart) == num_faces(unrepaired));

  // The same input gives the same mesh.
  Mesh again;
  AFSM::advancing_front_surface_mesh(t, 0.8, again, NP::face_groups(one_body));
  REQUIRE(num_vertices(again) == num_vertices(m));
  bool same = true;
  for (auto v : m.vertices())
    same = same && m.point(v) == again.point(v);
  CHECK(same);
}

TEST_CASE("sheets closer than their chords' sagitta are named with the size that ends it",
          "[mesher][robustness][repair]") {
  // A hollow ball 0.001 thick at size 0.8: the chords sag about 0.06, sixty times the gap; the
  // crossing ends below a size of about 0.07. The inner sphere's seam is turned, so that its
  // vertices are not those of the outer one scaled (such matched meshes never cross).
  AFSM::Brep_3 b;
  add_sphere(b, Vec3::Zero(), 1.0, false);
  add_sphere(b, Vec3::Zero(), 0.999, true, Vec3(0.6, 0.8, 0));
  const Traits t(b);
  const std::vector<std::size_t> one_body{0, 0};
  Mesh checked;
  const AFSM::Mesher_result r = AFSM::advancing_front_surface_mesh(
      t, 0.8, checked, NP::face_groups(one_body, NP::maximum_repair_rounds(0)));
  REQUIRE(r.intersecting_pairs_left > 0);
  REQUIRE(r.close_sheets.size() == 1);
  const AFSM::Close_sheets& c = r.close_sheets[0];
  CHECK(c.faces == std::array<std::size_t, 2>{0, 1});
  CHECK(c.clearance == Approx(0.001).epsilon(0.2));
  CHECK(c.sagitta > 10 * c.clearance);
  CHECK(c.needed_size > 0.03);
  CHECK(c.needed_size < 0.12);
  CHECK(c.triangle_pairs == std::size_t(r.intersecting_pairs_left));
  CHECK(c.description().find("faces 0 and 1 lie 0.001 apart") != std::string::npos);
  CHECK(r.cad_defects.empty());

  // A wall 0.05 thick at the same size is mended by the repair: nothing is left to name.
  AFSM::Brep_3 thick;
  add_sphere(thick, Vec3::Zero(), 1.0, false);
  add_sphere(thick, Vec3::Zero(), 0.95, true);
  Mesh m;
  const AFSM::Mesher_result mended =
      AFSM::advancing_front_surface_mesh(Traits(thick), 0.8, m, NP::face_groups(one_body));
  CHECK(mended.intersecting_pairs_found > 0);
  CHECK(mended.intersecting_pairs_left == 0);
  CHECK(mended.close_sheets.empty());

  // Two spheres that pass through each other are no close sheets.
  AFSM::Brep_3 crossing;
  add_sphere(crossing, Vec3::Zero(), 1.0, false);
  add_sphere(crossing, Vec3(1, 0, 0), 1.0, false);
  Mesh x;
  const AFSM::Mesher_result rx =
      AFSM::advancing_front_surface_mesh(Traits(crossing), 0.2, x, NP::face_groups(one_body));
  CHECK(rx.close_sheets.empty());
}

TEST_CASE("faces that cross or coincide in the CAD are named, not refined",
          "[mesher][robustness][repair]") {
  const std::vector<std::size_t> one_body{0, 0};
  SECTION("two spheres that pass through each other") {
    AFSM::Brep_3 b;
    add_sphere(b, Vec3::Zero(), 1.0, false);
    add_sphere(b, Vec3(1, 0, 0), 1.0, false);
    const Traits t(b);
    Mesh m;
    const AFSM::Mesher_result r =
        AFSM::advancing_front_surface_mesh(t, 0.2, m, NP::face_groups(one_body));
    REQUIRE(r.cad_defects.size() == 1);
    const AFSM::Cad_defect& d = r.cad_defects[0];
    CHECK(d.kind == AFSM::Cad_defect::crossing_faces);
    CHECK(d.faces == std::array<std::size_t, 2>{0, 1});
    CHECK(d.measure > 0.01); // well beyond the tolerances
    CHECK(d.description().find("faces 0 and 1 cross") != std::string::npos);
    CHECK(r.intersecting_pairs_left > 0);
    CHECK(r.refinement_zones == 0);
  }
  SECTION("a face given twice") {
    AFSM::Brep_3 b;
    add_sphere(b, Vec3::Zero(), 1.0, false);
    add_sphere(b, Vec3::Zero(), 1.0, false);
    const Traits t(b);
    Mesh m;
    const AFSM::Mesher_result r =
        AFSM::advancing_front_surface_mesh(t, 0.3, m, NP::face_groups(one_body));
    REQUIRE(r.cad_defects.size() == 1);
    CHECK(r.cad_defects[0].kind == AFSM::Cad_defect::coincident_faces);
    CHECK(r.cad_defects[0].measure > 1); // of the sphere's 12.6
    CHECK(r.refinement_zones == 0);
  }
  SECTION("a surface that passes through itself") {
    // A looped cubic profile swept along y: the sheets for v = 0.17 and v = 0.83 cross along
    // a line, as a folded parametrization does. A fold of the mesh alone would be repaired.
    const double x[4] = {0, 3, -1, 2}, z[4] = {0, 2, 2, 0};
    std::vector<Vec3> pts;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 4; ++j)
        pts.emplace_back(x[j], 2.0 * i, z[j]);
    const AFSM::Brep_3 b = AFSM::make_nurbs_patch(
        AFSM::Nurbs_surface(1, {0, 0, 1, 1}, 3, {0, 0, 0, 0, 1, 1, 1, 1}, 2, 4, pts));
    const Traits t(b);
    Mesh m;
    const AFSM::Mesher_result r = AFSM::advancing_front_surface_mesh(t, 0.1, m);
    REQUIRE(r.failed_faces() == 0);
    CHECK(r.intersecting_pairs_found > 0);
    REQUIRE(r.cad_defects.size() == 1);
    const AFSM::Cad_defect& d = r.cad_defects[0];
    CHECK(d.kind == AFSM::Cad_defect::self_crossing_face);
    CHECK(d.faces == std::array<std::size_t, 2>{0, 0});
    CHECK(d.measure > 0.01);
    CHECK(d.description().find("face 0 crosses itself") != std::string::npos);
    CHECK(r.refinement_zones == 0);
  }
}

namespace {

using afsm_test::poor_triangles;
using afsm_test::triangle_points;

// At most `allowed` triangles below gamma 0.3 (a corner sharper than about 12 degrees is one).
void require_no_sliver(const AFSM::Brep_3& shape, double h, bool thin_rule = true,
                       std::size_t allowed = 0) {
  const Traits t(shape);
  REQUIRE(AFSM::validate_brep(t).is_valid());
  Output o;
  mesh_into(t, h, o, NP::refine_thin_faces(thin_rule));
  REQUIRE(o.result.is_success());
  CHECK(CGAL::is_valid_polygon_mesh(o.mesh));
  CHECK(o.result.nonmanifold_edges == 0);
  CHECK_FALSE(PMP::does_self_intersect(o.mesh));
  CHECK(worst_node_distance(t, o) <= 1e-9);
  const auto [poor, worst] = poor_triangles(o.mesh, 0.3);
  INFO(o.mesh.number_of_faces() << " triangles, worst gamma " << worst);
  if (const char* dump = std::getenv("AFSM_TEST_DUMP")) // to look at a failing mesh
    CGAL::IO::write_polygon_mesh(
        std::string(dump) + std::to_string(o.mesh.number_of_faces()) + ".off", o.mesh);
  CHECK(poor <= allowed);
}

} // namespace

TEST_CASE("a plane strip 2, 1 and 0.5 target lengths wide has no sliver", "[mesher][quality]") {
  for (double w : {2.0, 1.5, 1.0, 0.75, 0.5, 0.3}) {
    INFO("strip of width " << w);
    require_no_sliver(make_rectangle(10, w), 1.0);
  }
}

TEST_CASE("a sharp corner has the one triangle its angle allows and no other sliver",
          "[mesher][quality]") {
  // The triangle in a corner of angle a has gamma 0.3 at best for a = 12 degrees; the width
  // next to it grows with the distance, and the triangles there follow it.
  const double degree = 3.14159265358979323846 / 180;
  for (double a : {2.0, 4.0, 8.0, 16.0, 30.0}) {
    INFO("corner of " << a << " degrees");
    const double c = 10 * std::cos(a * degree / 2), s = 10 * std::sin(a * degree / 2);
    require_no_sliver(make_polygon({AFSM::Vec2(0, 0), AFSM::Vec2(c, -s), AFSM::Vec2(c, s)}), 1.0,
                      true, a < 12 ? 1 : 0);
  }
  // A thin diamond: two corners of 5.7 degrees at either end of a strip one size wide.
  require_no_sliver(make_polygon({AFSM::Vec2(0, 0), AFSM::Vec2(10, -0.5), AFSM::Vec2(20, 0),
                                  AFSM::Vec2(10, 0.5)}),
                    1.0, true, 2);
}

TEST_CASE("a thin band that tapers only at its ends is meshed across its width",
          "[mesher][quality]") {
  // A lens 20 long and 0.2 wide at size 1: its two arcs form a wedge of 2.3 degrees at both
  // tips, graded towards them, but in its middle the band stays a fifth of the size wide. Left
  // to the wedges' grading, the segments there had the size: one row of triangles five widths
  // long (gamma 0.45). More than two sizes from the tips (the wedges' own grading) none is
  // below 0.5.
  const double length = 20;
  const AFSM::Brep_3 lens = make_lens(length, 0.2);
  const Traits t(lens);
  Output o;
  mesh_into(t, 1.0, o);
  REQUIRE(o.result.is_success());
  CHECK_FALSE(PMP::does_self_intersect(o.mesh));
  std::size_t poor = 0, middle = 0;
  for (auto f : o.mesh.faces()) {
    const std::array<Vec3, 3> p = triangle_points(o.mesh, f);
    const double x = (p[0].x() + p[1].x() + p[2].x()) / 3;
    if (x < 2 || x > length - 2)
      continue;
    ++middle;
    poor += AFSM::internal::gamma_quality(p[0], p[1], p[2]) < 0.5;
  }
  INFO(o.mesh.number_of_faces() << " triangles, " << middle << " in the middle");
  CHECK(middle > 0);
  CHECK(poor == 0);
}

TEST_CASE("a groove narrower than the curvature's floor is stepped over without slivers",
          "[mesher][quality]") {
  // A groove 0.08 wide next to the border of a sheet meshed at 0.1: its curvature asks for
  // sizes of 0.012. With the floor an automatic size gives (its Lmin, here the size), the
  // triangles keep the size and span the groove, though their corners' normals point up its
  // two walls.
  const double h = 0.1;
  const AFSM::Brep_3 sheet = make_grooved_sheet(0.08, 0.05);
  const Traits t(sheet);
  REQUIRE(AFSM::validate_brep(t).is_valid());
  Output o;
  mesh_into(t, h, o, NP::minimum_curvature_size(h));
  if (const char* dump = std::getenv("AFSM_TEST_DUMP"))
    CGAL::IO::write_polygon_mesh(std::string(dump) + "groove.off", o.mesh);
  REQUIRE(o.result.is_success());
  CHECK(CGAL::is_valid_polygon_mesh(o.mesh));
  CHECK_FALSE(PMP::does_self_intersect(o.mesh));
  const auto [poor, worst] = poor_triangles(o.mesh, 0.3);
  INFO(o.mesh.number_of_faces() << " triangles, worst gamma " << worst);
  CHECK(poor == 0);
  // Inside the face, the floor holds (the curvature alone would ask for edges of 0.012 there);
  // the edges crossing the groove follow their own turning.
  double shortest = std::numeric_limits<double>::infinity();
  for (auto e : o.mesh.edges())
    if (!get(o.on_edge, e))
      shortest = std::min(shortest, PMP::edge_length(e, o.mesh));
  INFO("shortest edge inside the face " << shortest);
  CHECK(shortest > 0.5 * h);
}

TEST_CASE("a strip far narrower than the size keeps it and a narrow one is refined",
          "[mesher][quality]") {
  // At a 250th of the size the strip is the CAD's sliver: brought down to the rule's floor
  // (a 64th) it would hold as many slivers, only more of them.
  for (const auto& [w, refined] : {std::pair{0.004, false}, std::pair{0.1, true}}) {
    INFO("strip of width " << w);
    const AFSM::Brep_3 strip = make_rectangle(10, w);
    const Traits t(strip);
    Output o;
    mesh_into(t, 1.0, o, NP::refine_thin_faces(true));
    REQUIRE(o.result.is_success());
    CHECK((o.result.thin_faces == 1) == refined);
    CHECK((o.mesh.number_of_faces() >= 50) == refined); // 20 at the size, 67 at 3 w
  }
}

TEST_CASE("a thin annulus has no sliver", "[mesher][quality]") {
  for (double w : {0.5, 0.2}) {
    INFO("ring of width " << w);
    require_no_sliver(make_annulus(3, 3 + w), 1.0);
  }
  // Without the rule, one row of triangles 1 long over 0.2 across: slivers.
  const AFSM::Brep_3 ring = make_annulus(3, 3.2);
  const Traits t(ring);
  Output o;
  mesh_into(t, 1.0, o, NP::refine_thin_faces(false));
  REQUIRE(o.result.is_success());
  CHECK(poor_triangles(o.mesh, 0.3).first > 0);
}

TEST_CASE("across a ring one row wide the nodes of its two circles alternate",
          "[mesher][quality]") {
  // Two concentric circles divided alike face node to node: one row of right triangles (gamma
  // 0.71 at two widths per segment). The outer circle's nodes move to face the inner one's
  // segments: isosceles triangles (0.83), but where the two counts differ.
  const AFSM::Brep_3 ring = make_annulus(10, 10.3);
  const Traits t(ring);
  Output o;
  mesh_into(t, 1.0, o);
  REQUIRE(o.result.is_success());
  CHECK(CGAL::is_valid_polygon_mesh(o.mesh));
  CHECK(o.result.staggered_edges == 1);
  const std::size_t poor = poor_triangles(o.mesh, 0.75).first;
  INFO(o.mesh.number_of_faces() << " triangles, " << poor << " below 0.75");
  CHECK(poor <= o.mesh.number_of_faces() / 20);
}

TEST_CASE("a strip across which the size grades down has no needle", "[mesher][quality]") {
  // A plane strip 10 long, the size 1 but 0.6 along its top edge, doubling every 1.83 away
  // from it. Taken first, the bottom's sides reach the top's nodes in one row, and the top's
  // finer sides fan to the bottom's nodes, up to three times as tall as wide (gamma 0.52);
  // two rows share the width.
  for (double w : {1.2, 1.35, 1.5, 1.8}) {
    INFO("strip of width " << w);
    const AFSM::Brep_3 strip = make_rectangle(10, w);
    const Traits t(strip);
    AFSM::Source_mesh_size_3<K> size(1.0);
    size.insert_line_source(K::Point_3(0, w, 0), K::Point_3(10, w, 0), 0.6, 0.0, 1.83);
    Mesh m;
    const auto r = CGAL::advancing_front_surface_mesh(t, size, m);
    REQUIRE(r.is_success());
    const auto [poor, worst] = poor_triangles(m, 0.7);
    INFO(m.number_of_faces() << " triangles, worst gamma " << worst);
    CHECK(poor == 0);
  }
}

TEST_CASE("a fillet of radius h / 10 between two planes has no sliver", "[mesher][quality]") {
  // With the default options too: the curvature bounds the triangles' length along the fillet,
  // and its straight edges follow (the size alone would cut them in four).
  for (bool thin_rule : {false, true}) {
    INFO("thin-face rule " << thin_rule);
    require_no_sliver(make_fillet(0.1, 4, 4), 1.0, thin_rule);
  }
}

TEST_CASE("a tube thinner than the size has no sliver along its seam", "[mesher][quality]") {
  // Ten target lengths long, a fifth of one across: the seam is a straight line that the size
  // alone would cut in ten, against triangles a twentieth of a length wide around the tube.
  const AFSM::Brep_3 tube = AFSM::make_cylinder(0.1, 10);
  require_no_sliver(tube, 1.0);
  // Without the thin-face rule too, where the seam follows the tube's curvature: no sliver on
  // the tube itself. (Its caps, ten-sided disks far smaller than the size, then get a fan of
  // slivers.)
  const Traits t(tube);
  Output o;
  mesh_into(t, 1.0, o, NP::refine_thin_faces(false));
  REQUIRE(o.result.is_success());
  std::size_t poor = 0, side = 0;
  for (auto f : o.mesh.faces()) {
    const std::array<Vec3, 3> p = triangle_points(o.mesh, f);
    const double z = (p[0].z() + p[1].z() + p[2].z()) / 3;
    if (z > 1e-9 && z < 10 - 1e-9) {
      ++side;
      poor += AFSM::internal::gamma_quality(p[0], p[1], p[2]) < 0.3;
    }
  }
  CHECK(side > 100);
  CHECK(poor == 0);
}

TEST_CASE("a strip whose parametrization shears along it keeps its triangles' shape",
          "[mesher][quality]") {
  // A plane strip two target lengths wide, u along it: x = L u on one side, L (a u + (1 - a)
  // u^3) on the other, so that the lines u = const lean up to a third of L along the strip.
  // The side's uv metric misjudges distances a length away there: measured in it, a new node's
  // clearance from the front is refused and the front closes with far nodes (worst gamma 0.40
  // to 0.74); measured in 3D, the strip keeps two rows of near-equilateral triangles.
  for (double length : {20.0, 40.0})
    for (double a : {0.1, 0.02}) {
      INFO("strip of length " << length << ", a = " << a);
      const double bottom[4] = {0, length / 3, 2 * length / 3, length};
      const double top[4] = {0, length * a / 3, 2 * length * a / 3, length};
      std::vector<Vec3> pts;
      for (int i = 0; i < 4; ++i)
        for (double y : {0.0, 2.0})
          pts.emplace_back(y == 0 ? bottom[i] : top[i], y, 0.0);
      const AFSM::Brep_3 strip = AFSM::make_nurbs_patch(
          AFSM::Nurbs_surface(3, {0, 0, 0, 0, 1, 1, 1, 1}, 1, {0, 0, 1, 1}, 4, 2, pts));
      const Traits t(strip);
      Output o;
      mesh_into(t, 1.0, o);
      REQUIRE(o.result.is_success());
      CHECK(poor_triangles(o.mesh, 0.75).first == 0);
    }
}

namespace {
// Every triangle's gamma = 2 r_in / R_circ, in increasing order.
std::vector<double> sorted_gammas(const Mesh& m) {
  std::vector<double> g;
  for (auto f : m.faces()) {
    const auto p = triangle_points(m, f);
    g.push_back(AFSM::internal::gamma_quality(p[0], p[1], p[2]));
  }
  std::sort(g.begin(), g.end());
  return g;
}
} // namespace

TEST_CASE("the nodes inside a face have close to six neighbours", "[mesher][quality]") {
  // A node of eight neighbours or four keeps poor triangles around it however it is placed;
  // the enhancer swaps edges towards six inside, and on the boundary towards what the corner
  // angle asks for.
  for (const auto& [name, brep, h] :
       {std::tuple<const char*, AFSM::Brep_3, double>{"torus", AFSM::make_torus(3, 1), 0.3},
        {"sphere", AFSM::make_sphere(1), 0.1},
        {"cylinder", AFSM::make_cylinder(1, 2), 0.15}}) {
    INFO(name);
    const Traits t(brep);
    Output o;
    mesh_into(t, h, o);
    REQUIRE(o.result.is_success());
    std::size_t irregular = 0;
    for (auto v : o.mesh.vertices())
      irregular +=
          !o.mesh.is_border(v) && (CGAL::degree(v, o.mesh) >= 8 || CGAL::degree(v, o.mesh) <= 4);
    const std::vector<double> g = sorted_gammas(o.mesh);
    INFO(o.mesh.number_of_vertices()
         << " vertices, " << irregular << " of 8 neighbours or more or 4 or fewer; gamma 1 % "
         << g[g.size() / 100]);
    CHECK(irregular * 400 <= o.mesh.number_of_vertices());
    CHECK(g[g.size() / 100] > 0.85);
  }
}

TEST_CASE("the worst percent is lifted past the node lattice's defects", "[mesher][quality]") {
  // A good mesh's worst percent is the triangles around its pairs of nodes of five and seven
  // neighbours, which no swap removes; the Laplacian smoothing leaves them at 0.926 on these
  // two. The worst-first passes aim at each face's own worst triangles, whatever their quality.
  for (const auto& [name, brep, h] :
       {std::tuple<const char*, AFSM::Brep_3, double>{"torus", AFSM::make_torus(3, 1), 0.1},
        {"cylinder", AFSM::make_cylinder(1, 2), 0.05}}) {
    INFO(name);
    const Traits t(brep);
    Output o;
    mesh_into(t, h, o);
    REQUIRE(o.result.is_success());
    const std::vector<double> g = sorted_gammas(o.mesh);
    INFO(g.size() << " triangles, gamma 1 % " << g[g.size() / 100] << ", median "
                  << g[g.size() / 2]);
    CHECK(g[g.size() / 100] > 0.932);
    CHECK(g[g.size() / 2] > 0.99);
  }
}
