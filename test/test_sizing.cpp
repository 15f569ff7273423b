// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Point, line and triangle sources: the FLITE convention, the index against a linear scan,
// changes and the regions they report, bad input, and meshes graded by them.

#include "test_support.h"

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Cartesian_background_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Minimum_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Source_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Tetrahedral_background_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Uniform_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Triangle_hash_3.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;
using Sources = AFSM::Source_mesh_size_3<K>;

namespace {

// FLITE: delta within r1, doubling every r2 - r1 beyond, never above the background.
double flite(double d, double delta, double r1, double r2, double bg) {
  return std::min(bg, delta * std::exp2(std::max(0.0, d - r1) / (r2 - r1)));
}

bool inside(const CGAL::Bbox_3& b, const P& p) {
  return p.x() >= b.xmin() && p.x() <= b.xmax() && p.y() >= b.ymin() && p.y() <= b.ymax() &&
         p.z() >= b.zmin() && p.z() <= b.zmax();
}

} // namespace

TEST_CASE("point, line and triangle sources follow the FLITE convention", "[sizing]") {
  Sources s(1.0);
  s.insert_point_source(P(0, 0, 0), 0.1, 0.5, 1.5);
  CHECK(s.spacing(P(0.3, 0, 0)) == Approx(0.1));
  CHECK(s.spacing(P(0, 1.5, 0)) == Approx(0.2)); // doubled after r2 - r1
  CHECK(s.spacing(P(0, 0, 2.5)) == Approx(0.4));
  CHECK(s.spacing(P(9, 9, 9)) == Approx(1.0)); // the background
  Sources l(1.0);
  l.insert_line_source(P(0, 0, 0), P(10, 0, 0), 0.05, 0.2, 0.7);
  for (double d : {0.1, 0.45, 0.9, 1.6, 3.0}) {
    CHECK(l.spacing(P(4, d, 0)) == Approx(flite(d, 0.05, 0.2, 0.7, 1.0)));  // beside it
    CHECK(l.spacing(P(-d, 0, 0)) == Approx(flite(d, 0.05, 0.2, 0.7, 1.0))); // beyond an end
  }
  Sources t(2.0);
  t.insert_triangle_source(P(0, 0, 0), P(4, 0, 0), P(0, 4, 0), 0.1, 0.3, 0.8);
  for (double d : {0.2, 0.55, 1.3, 2.0}) {
    CHECK(t.spacing(P(1, 1, d)) == Approx(flite(d, 0.1, 0.3, 0.8, 2.0)));  // above the inside
    CHECK(t.spacing(P(1, 1, -d)) == Approx(flite(d, 0.1, 0.3, 0.8, 2.0))); // below
    CHECK(t.spacing(P(-d, 1, 0)) == Approx(flite(d, 0.1, 0.3, 0.8, 2.0))); // beside an edge
  }
  CHECK(t.min_spacing() == Approx(0.1));
}

TEST_CASE("thousands of sources: the index finds what a linear scan finds", "[sizing]") {
  CGAL::Random rnd(7);
  Sources s(1.0);
  struct Raw {
    int kind;
    P a, b, c;
    double delta, r1, r2;
  };
  std::vector<Raw> raw;
  auto rp = [&] { return P(rnd.get_double(0, 10), rnd.get_double(0, 10), rnd.get_double(0, 10)); };
  for (int i = 0; i < 3000; ++i) {
    const P a = rp();
    const P b(a.x() + rnd.get_double(0.1, 1), a.y() + rnd.get_double(-1, 1), a.z());
    const P c(a.x(), a.y() + rnd.get_double(0.1, 1), a.z() + rnd.get_double(-1, 1));
    const double delta = rnd.get_double(0.01, 0.5), r1 = rnd.get_double(0, 0.3),
                 r2 = r1 + rnd.get_double(0.05, 1);
    const int kind = i % 3;
    if (kind == 0)
      s.insert_point_source(a, delta, r1, r2);
    else if (kind == 1)
      s.insert_line_source(a, b, delta, r1, r2);
    else
      s.insert_triangle_source(a, b, c, delta, r1, r2);
    raw.push_back({kind, a, b, c, delta, r1, r2});
  }
  for (int q = 0; q < 2000; ++q) {
    const P p(rnd.get_double(-1, 11), rnd.get_double(-1, 11), rnd.get_double(-1, 11));
    double expect = 1.0;
    for (const Raw& r : raw) {
      const double d2 = r.kind == 0   ? CGAL::squared_distance(p, r.a)
                        : r.kind == 1 ? CGAL::squared_distance(p, K::Segment_3(r.a, r.b))
                                      : CGAL::squared_distance(p, K::Triangle_3(r.a, r.b, r.c));
      expect = std::min(expect, flite(std::sqrt(d2), r.delta, r.r1, r.r2, 1.0));
    }
    REQUIRE(s.spacing(p) == Approx(expect).epsilon(1e-12));
    // A box around the point never claims more than the point's size.
    const CGAL::Bbox_3 box(p.x() - 0.3, p.y() - 0.3, p.z() - 0.3, p.x(), p.y(), p.z());
    REQUIRE(s.min_spacing(box) <= s.spacing(p) * (1 + 1e-12));
  }
}

TEST_CASE("the front's 3D triangle index finds every box a linear scan finds", "[index]") {
  // Boxes of mixed sizes (some far larger than a cell, as a coarse boundary's triangles are),
  // inserted as a front makes them and queried in between.
  CGAL::Random rnd(7);
  AFSM::internal::Triangle_hash_3 index;
  index.reset(0.1);
  std::vector<std::pair<AFSM::Vec3, AFSM::Vec3>> boxes;
  std::size_t checked = 0;
  for (std::uint32_t id = 0; id < 3000; ++id) {
    const AFSM::Vec3 lo(rnd.get_double(-1, 1), rnd.get_double(-1, 1), rnd.get_double(-1, 1));
    const double e = id % 50 == 0 ? 1.5 : rnd.get_double(0, 0.15);
    const AFSM::Vec3 hi = lo + AFSM::Vec3(e, rnd.get_double(0, e), e / 2);
    boxes.push_back({lo, hi});
    index.insert(id, lo, hi);
    if (id % 100 != 0)
      continue;
    const AFSM::Vec3 q(rnd.get_double(-1, 1), rnd.get_double(-1, 1), rnd.get_double(-1, 1));
    const AFSM::Vec3 qhi = q + AFSM::Vec3::Constant(0.2);
    std::vector<int> seen(boxes.size(), 0);
    index.for_each(q, qhi, [&](std::uint32_t i) { ++seen[i]; });
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const bool meets = (boxes[i].first.array() <= qhi.array()).all() &&
                         (q.array() <= boxes[i].second.array()).all();
      CHECK(seen[i] <= 1); // once, whatever the cells it is in
      if (meets)
        CHECK(seen[i] == 1);
      checked += meets;
    }
  }
  CHECK(checked > 100);
}

TEST_CASE("changes are seen by the next query and reported as changed regions", "[sizing]") {
  Sources s(1.0);
  const std::size_t v0 = s.version();
  CHECK(s.changed_since(v0).xmin() > s.changed_since(v0).xmax()); // nothing yet
  const auto id = s.insert_point_source(P(0, 0, 0), 0.25, 0.5, 1.0);
  // Reach: r1 + (r2 - r1) log2(1 / 0.25) = 1.5.
  const CGAL::Bbox_3 r = s.changed_since(v0);
  CHECK(r.xmin() == Approx(-1.5));
  CHECK(r.xmax() == Approx(1.5));
  CHECK(s.spacing(P(0, 0, 0)) == Approx(0.25));
  const std::size_t v1 = s.version();
  s.move(id, P(5, 0, 0));
  CHECK(s.spacing(P(0, 0, 0)) == Approx(1.0));
  CHECK(s.spacing(P(5, 0, 0.2)) == Approx(0.25));
  const CGAL::Bbox_3 moved = s.changed_since(v1);
  CHECK(inside(moved, P(0, 0, 0))); // where it was
  CHECK(inside(moved, P(5, 0, 0))); // where it is
  CHECK_FALSE(inside(moved, P(2.5, 3, 0)));
  const std::size_t v2 = s.version();
  s.change(id, 0.1, 0.5, 1.0);
  CHECK(s.spacing(P(5, 0, 0)) == Approx(0.1));
  CHECK(inside(s.changed_since(v2), P(5, 0, 1.9)));
  s.remove(id);
  CHECK(s.spacing(P(5, 0, 0)) == Approx(1.0));
  CHECK(s.number_of_sources() == 0);
  CHECK(s.version() > v2);
  s.set_background(0.5);
  CHECK(s.spacing(P(7, 7, 7)) == Approx(0.5));
}

namespace {
// Target lengths along x, y, z.
struct Axis_size {
  using FT = double;
  using Point_3 = P;
  double hx, hy, hz;
  double spacing(const P&) const { return std::min({hx, hy, hz}); }
  double min_spacing() const { return std::min({hx, hy, hz}); }
  Eigen::Matrix3d metric(const P&) const {
    return Eigen::Vector3d(1 / (hx * hx), 1 / (hy * hy), 1 / (hz * hz)).asDiagonal();
  }
};
} // namespace

TEST_CASE("the minimum of specifications: finest size, intersected metrics", "[sizing]") {
  Sources s(1.0);
  s.insert_point_source(P(0, 0, 0), 0.1, 0.5, 1.5);
  AFSM::Minimum_mesh_size_3<AFSM::Uniform_mesh_size_3<K>, Sources> both(
      AFSM::Uniform_mesh_size_3<K>(0.5), s);
  CHECK(both.spacing(P(0, 0, 0)) == Approx(0.1)); // the source
  CHECK(both.spacing(P(9, 0, 0)) == Approx(0.5)); // the uniform size beats the background
  CHECK(both.min_spacing() == Approx(0.1));
  CHECK(both.min_spacing(CGAL::Bbox_3(5, 5, 5, 6, 6, 6)) == Approx(0.5));
  // Changing a held specification is seen.
  both.get<1>().insert_point_source(P(9, 0, 0), 0.2, 0.5, 1.5);
  CHECK(both.spacing(P(9, 0, 0)) == Approx(0.2));
  // Metrics: the finest length in every direction.
  AFSM::Minimum_mesh_size_3<Axis_size, Axis_size> m(Axis_size{0.4, 0.1, 1.0},
                                                    Axis_size{0.2, 0.3, 0.5});
  const Eigen::Matrix3d t = m.metric(P(0, 0, 0));
  CHECK(t.isApprox(Eigen::Vector3d(1 / 0.04, 1 / 0.01, 1 / 0.25).asDiagonal().toDenseMatrix()));
  // An isotropic member counts as I / h^2.
  AFSM::Minimum_mesh_size_3<Axis_size, AFSM::Uniform_mesh_size_3<K>> mu(
      Axis_size{0.4, 0.1, 1.0}, AFSM::Uniform_mesh_size_3<K>(0.25));
  CHECK(mu.metric(P(0, 0, 0)).isApprox(Eigen::Vector3d(16, 100, 16).asDiagonal().toDenseMatrix()));
}

TEST_CASE("bad sources are refused with a clear error", "[sizing][errors]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(Sources(-1.0), Catch::Contains("background size must be a positive"));
  Sources s(1.0);
  CHECK_THROWS_WITH(s.insert_point_source(P(0, 0, 0), -0.1, 0, 1), Catch::Contains("delta"));
  CHECK_THROWS_WITH(s.insert_point_source(P(0, 0, 0), 0.1, 1, 0.5), Catch::Contains("r1 < r2"));
  CHECK_THROWS_WITH(s.insert_point_source(P(0, 0, 0), nan, 0, 1), Catch::Contains("delta"));
  CHECK_THROWS_WITH(s.insert_point_source(P(nan, 0, 0), 0.1, 0, 1), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(s.insert_line_source(P(1, 1, 1), P(1, 1, 1), 0.1, 0, 1),
                    Catch::Contains("ends coincide"));
  CHECK_THROWS_WITH(s.insert_triangle_source(P(0, 0, 0), P(1, 0, 0), P(2, 0, 0), 0.1, 0, 1),
                    Catch::Contains("collinear"));
  const auto id = s.insert_point_source(P(0, 0, 0), 0.1, 0, 1);
  s.remove(id);
  CHECK_THROWS_WITH(s.remove(id), Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(s.move(99, P(0, 0, 0)), Catch::Contains("source 99"));
}

TEST_CASE("line and triangle sources grade a mesh that stays valid", "[sizing][mesher]") {
  using Mesh = CGAL::Surface_mesh<P>;
  const AFSM::Brep_3 b = AFSM::make_box(AFSM::Vec3(0, 0, 0), AFSM::Vec3(2, 1, 0.5));
  const AFSM::Native_brep_traits_3<> t(b);
  Sources s(0.2);
  s.insert_line_source(P(0, 0, 0.5), P(2, 0, 0.5), 0.03, 0.05, 0.2);
  s.insert_triangle_source(P(1.5, 0.5, 0), P(2, 0.5, 0), P(2, 1, 0), 0.04, 0.0, 0.2);
  Mesh m;
  const auto r = CGAL::advancing_front_surface_mesh(t, s, m);
  REQUIRE(r.is_success());
  CHECK(CGAL::is_closed(m));
  CHECK_FALSE(PMP::does_self_intersect(m));
  std::size_t in = 0;
  for (auto e : m.edges()) {
    const P p = m.point(m.vertex(e, 0)), q = m.point(m.vertex(e, 1));
    const double l = std::sqrt(CGAL::squared_distance(p, q));
    const double target = s.spacing(CGAL::midpoint(p, q));
    in += l >= target / std::sqrt(2.0) && l <= target * std::sqrt(2.0);
  }
  CHECK(double(in) / m.number_of_edges() >= 0.85);
}

namespace {
using Grid = AFSM::Tetrahedral_background_mesh_size_3<K>;

// An n x n x n block of cubes of side `cell` from the origin, six tetrahedra each.
template <class F>
Grid block_grid(int n, double cell, F node, double outside) {
  return Grid::block(P(0, 0, 0), cell, n, node, outside);
}
} // namespace

TEST_CASE("a tetrahedral background grid interpolates linear fields exactly", "[sizing]") {
  auto linear = [](const P& p) { return 0.5 + 0.1 * p.x() - 0.05 * p.y() + 0.2 * p.z(); };
  const Grid g = block_grid(
      4, 1.0,
      [&](const P& p) {
        return Grid::Node{p, linear(p), {}};
      },
      7.0);
  CHECK(g.number_of_tetrahedra() == 6 * 64);
  CGAL::Random rnd(3);
  for (int q = 0; q < 2000; ++q) {
    const P p(rnd.get_double(0, 4), rnd.get_double(0, 4), rnd.get_double(0, 4));
    REQUIRE(g.spacing(p) == Approx(linear(p)).epsilon(1e-12));
  }
  // Outside: the constant size, and the docs say so.
  CHECK(g.spacing(P(-1, 2, 2)) == Approx(7.0));
  CHECK(g.spacing(P(2, 2, 4.5)) == Approx(7.0));
  CHECK(g.min_spacing() == Approx(linear(P(0, 4, 0))));
  CHECK(g.min_spacing(CGAL::Bbox_3(3.5, 0, 3.5, 4, 0.5, 4)) <= linear(P(3.7, 0.2, 3.7)));
}

TEST_CASE("a background grid's stretching gives the metric and the triangles it asks for",
          "[sizing][metric][mesher]") {
  // Along x the length is 4 times the size, elsewhere the size.
  const Grid g = block_grid(
      2, 3.0,
      [](const P& p) {
        return Grid::Node{p, 0.1, {{K::Vector_3(1, 0, 0), 4.0}}};
      },
      0.1);
  const Eigen::Matrix3d m = g.metric(P(1, 1, 1));
  CHECK(m(0, 0) == Approx(1 / (0.4 * 0.4)));
  CHECK(m(1, 1) == Approx(1 / (0.1 * 0.1)));
  CHECK(m(0, 1) == Approx(0).margin(1e-9));
  // A flat box inside the grid: the top face's triangles are 4 times longer along x.
  const AFSM::Brep_3 b = AFSM::make_box(AFSM::Vec3(0.5, 0.5, 0.5), AFSM::Vec3(4.5, 2.5, 1.0));
  const AFSM::Native_brep_traits_3<> t(b);
  CGAL::Surface_mesh<P> mesh;
  const auto r = CGAL::advancing_front_surface_mesh(t, g, mesh);
  REQUIRE(r.is_success());
  CHECK(CGAL::is_closed(mesh));
  std::vector<double> ratio, angle;
  for (auto f : mesh.faces()) {
    std::vector<AFSM::Vec3> p;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      p.push_back(AFSM::Vec3(mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()));
    if (std::abs(p[0].z() - 1) > 1e-9 || std::abs(p[1].z() - 1) > 1e-9 ||
        std::abs(p[2].z() - 1) > 1e-9)
      continue;
    const AFSM::Vec3 c = (p[0] + p[1] + p[2]) / 3;
    Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
    for (const AFSM::Vec3& q : p) {
      const Eigen::Vector2d d(q.x() - c.x(), q.y() - c.y());
      s += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(s);
    ratio.push_back(std::sqrt(es.eigenvalues()(1) / es.eigenvalues()(0)));
    angle.push_back(std::acos(std::min(1.0, std::abs(es.eigenvectors()(0, 1)))) * 180 /
                    AFSM::internal::pi);
  }
  REQUIRE(ratio.size() > 100);
  std::sort(ratio.begin(), ratio.end());
  std::sort(angle.begin(), angle.end());
  CHECK(ratio[ratio.size() / 2] == Approx(4).epsilon(0.2));
  CHECK(angle[angle.size() / 2] < 10);
}

TEST_CASE("background grid: changes give their region; bad grids are refused", "[sizing]") {
  Grid g = block_grid(
      2, 1.0,
      [](const P& p) {
        return Grid::Node{p, 0.5, {}};
      },
      1.0);
  const std::size_t v = g.version();
  g.set_node(0, Grid::Node{P(0, 0, 0), 0.1, {}}); // the corner at the origin
  CHECK(g.spacing(P(0, 0, 0)) == Approx(0.1));
  const CGAL::Bbox_3 changed = g.changed_since(v);
  CHECK(changed.xmin() == Approx(0));
  CHECK(changed.xmax() == Approx(1)); // only the cube at the corner
  CHECK(g.spacing(P(1.5, 1.5, 1.5)) == Approx(0.5));
  std::vector<Grid::Node> nodes{
      {P(0, 0, 0), 1, {}}, {P(1, 0, 0), 1, {}}, {P(0, 1, 0), 1, {}}, {P(1, 1, 0), 1, {}}};
  CHECK_THROWS_WITH(Grid(nodes, {{0, 1, 2, 3}}, 1.0), Catch::Contains("tetrahedron 0: degenerate"));
  nodes.push_back({P(0, 0, 1), -2, {}});
  CHECK_THROWS_WITH(Grid(nodes, {{0, 1, 2, 4}}, 1.0), Catch::Contains("node 4: the size must be"));
  nodes.back().size = 1;
  CHECK_THROWS_WITH(Grid(nodes, {{0, 1, 2, 9}}, 1.0), Catch::Contains("no node 9"));
  nodes.back().stretching = {{K::Vector_3(1, 0, 0), 2.0}, {K::Vector_3(1, 1, 0), 2.0}};
  CHECK_THROWS_WITH(Grid(nodes, {{0, 1, 2, 4}}, 1.0), Catch::Contains("orthogonal"));
  nodes.back().stretching = {{K::Vector_3(1, 0, 0), 0.5}};
  CHECK_THROWS_WITH(Grid(nodes, {{0, 1, 2, 4}}, 1.0), Catch::Contains("at least 1"));
  CHECK_THROWS_WITH(Grid({}, {}, -1.0), Catch::Contains("outside size"));
  // Overlapping tetrahedra (a damaged grid file) would make locating a point take time in their
  // number: three on one face, or seven copies of one filling more than their box.
  nodes.back().stretching = {};
  nodes.push_back({P(0, 0, -1), 1, {}});
  nodes.push_back({P(0.2, 0.2, 0.5), 1, {}});
  CHECK_THROWS_WITH(Grid(nodes, {{0, 1, 2, 4}, {0, 1, 2, 5}, {0, 1, 2, 6}}, 1.0),
                    Catch::Contains("face on nodes 0, 1, 2 is already shared by tetrahedra"));
  CHECK_THROWS_WITH(Grid(nodes, std::vector<std::array<std::size_t, 4>>(7, {0, 1, 2, 4}), 1.0),
                    Catch::Contains("the tetrahedra overlap (their volumes add up to 1.16"));
  CHECK_NOTHROW(Grid(nodes, {{0, 1, 2, 4}, {0, 1, 2, 5}}, 1.0));
}

TEST_CASE("a Cartesian background is balanced 2:1, gradation-limited and fine in its boxes",
          "[sizing]") {
  using Cartesian = AFSM::Cartesian_background_mesh_size_3<K>;
  const std::vector<Cartesian::Sized_box> boxes{
      {CGAL::Bbox_3(0.1, 0.1, 0.1, 0.2, 0.15, 0.12), 0.01},
      {CGAL::Bbox_3(0.7, 0.6, 0.5, 0.9, 0.9, 0.55), 0.03}};
  const double slope = 0.3;
  const Cartesian c(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 0.25, slope, boxes);
  REQUIRE(c.number_of_leaves() > 1000);
  std::size_t checked = 0;
  c.for_each_leaf([&](const CGAL::Bbox_3& b, int level, const std::array<double, 8>& s) {
    const double side = b.xmax() - b.xmin();
    // Gradation along the leaf's twelve edges, and never above the default size.
    static constexpr int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                         {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& e : edges)
      REQUIRE(std::abs(s[e[0]] - s[e[1]]) <= slope * side * (1 + 1e-9));
    for (double x : s)
      REQUIRE(x <= 0.25 + 1e-12);
    // 2:1 balance with every neighbour across faces, edges and corners.
    const double eps = 0.25 * side;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto at = [&](int k, int d) {
            return d < 0 ? b.min(k) - eps : (d > 0 ? b.max(k) + eps : 0.5 * (b.min(k) + b.max(k)));
          };
          const int n = c.level_at(P(at(0, dx), at(1, dy), at(2, dz)));
          if (n >= 0)
            REQUIRE(std::abs(n - level) <= 1);
        }
    ++checked;
  });
  CHECK(checked == c.number_of_leaves());
  // Continuous across leaves of different levels (hanging corners take the coarse side's
  // value), so that the size is sqrt(3) slope-Lipschitz everywhere: pairs of close points.
  {
    CGAL::Random pairs(7);
    for (int q = 0; q < 20000; ++q) {
      const P a(pairs.get_double(), pairs.get_double(), pairs.get_double());
      auto near = [&](double x) { return std::clamp(x + pairs.get_double(-0.01, 0.01), 0.0, 1.0); };
      const P b(near(a.x()), near(a.y()), near(a.z())); // inside the domain
      const double d = std::sqrt(CGAL::squared_distance(a, b));
      REQUIRE(std::abs(c.spacing(a) - c.spacing(b)) <=
              std::sqrt(3.0) * slope * d * (1 + 1e-9) + 1e-14);
    }
  }
  // Inside each box: cells no larger than its size, and the size at most the box's.
  CGAL::Random rnd(11);
  for (const auto& sb : boxes)
    for (int q = 0; q < 200; ++q) {
      const P p(rnd.get_double(sb.box.xmin(), sb.box.xmax()),
                rnd.get_double(sb.box.ymin(), sb.box.ymax()),
                rnd.get_double(sb.box.zmin(), sb.box.zmax()));
      REQUIRE(1.0 / double(1 << c.level_at(p)) <= sb.size);
      REQUIRE(c.spacing(p) <= sb.size * (1 + 1e-12));
    }
  // Far from the boxes the size grows with the slope up to the default.
  CHECK(c.spacing(P(0, 1, 1)) == Approx(0.25)); // the far corner
  CHECK(c.spacing(P(2, 2, 2)) == Approx(0.25)); // outside the domain
  CHECK(c.min_spacing() == Approx(0.01));
  CHECK(c.min_spacing(CGAL::Bbox_3(0.12, 0.12, 0.1, 0.13, 0.13, 0.11)) <= 0.01);
  CHECK_THROWS_WITH(
      Cartesian(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 1, 0.3, {{CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 1e-4}}),
      Catch::Contains("more than"));
  CHECK_THROWS_WITH(Cartesian(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), -1, 0.3, {}),
                    Catch::Contains("default size"));
  CHECK_THROWS_WITH(Cartesian(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 1, 0, {}), Catch::Contains("slope"));
  CHECK_THROWS_WITH(Cartesian(CGAL::Bbox_3(0, 0, 0, 0, 1, 1), 1, 0.3, {}),
                    Catch::Contains("domain"));
  CHECK_THROWS_WITH(
      Cartesian(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 1, 0.3, {{CGAL::Bbox_3(0, 0, 0, 1, 1, 1), -2}}),
      Catch::Contains("box 0"));
}

TEST_CASE("a Cartesian background interpolates linear sizes exactly, with their gradient",
          "[sizing]") {
  using Cartesian = AFSM::Cartesian_background_mesh_size_3<K>;
  // Refined around a box, so that leaves of several levels (and hanging corners) are queried.
  Cartesian c(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 0.5, 0.3,
              {{CGAL::Bbox_3(0.3, 0.3, 0.3, 0.35, 0.4, 0.32), 0.02}});
  REQUIRE(c.number_of_leaves() > 100);
  const auto linear = [](double x, double y, double z) {
    return 0.1 + 0.2 * x - 0.05 * y + 0.3 * z;
  };
  c.assign_sizes(linear);
  CGAL::Random rnd(5);
  for (int q = 0; q < 2000; ++q) {
    const P p(rnd.get_double(), rnd.get_double(), rnd.get_double());
    REQUIRE(c.spacing(p) == Approx(linear(p.x(), p.y(), p.z())).epsilon(1e-12));
    const K::Vector_3 g = c.gradient(p);
    REQUIRE(g.x() == Approx(0.2).epsilon(1e-9));
    REQUIRE(g.y() == Approx(-0.05).epsilon(1e-9));
    REQUIRE(g.z() == Approx(0.3).epsilon(1e-9));
  }
  CHECK_THROWS_WITH(c.assign_sizes([](double, double, double) { return -1.0; }),
                    Catch::Contains("not positive"));
}

TEST_CASE("a Cartesian background's boxes change at run time, with their regions", "[sizing]") {
  using Cartesian = AFSM::Cartesian_background_mesh_size_3<K>;
  Cartesian c(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 0.2, 0.5, {});
  CHECK(c.spacing(P(0.5, 0.5, 0.5)) == Approx(0.2));
  const std::size_t v = c.version();
  const auto id = c.insert_box({CGAL::Bbox_3(0.4, 0.4, 0.4, 0.6, 0.6, 0.6), 0.05});
  CHECK(c.spacing(P(0.5, 0.5, 0.5)) <= 0.05);
  // The region reaches as far as the slope takes the size back to the default: 0.3.
  const CGAL::Bbox_3 r = c.changed_since(v);
  CHECK(r.xmin() == Approx(0.1));
  CHECK(r.xmax() == Approx(0.9));
  c.change_box(id, {CGAL::Bbox_3(0.0, 0.0, 0.0, 0.1, 0.1, 0.1), 0.05});
  CHECK(c.spacing(P(0.5, 0.5, 0.5)) > 0.05);
  CHECK(c.spacing(P(0.05, 0.05, 0.05)) <= 0.05);
  const std::size_t v2 = c.version();
  c.remove_box(id);
  CHECK(c.spacing(P(0.05, 0.05, 0.05)) == Approx(0.2));
  CHECK(c.changed_since(v2).xmin() == Approx(-0.3));
  CHECK_THROWS_WITH(c.remove_box(id), Catch::Contains("no box 0"));
}

TEST_CASE("a Cartesian background's size grows with the distance to its box at the slope",
          "[sizing]") {
  // One box of size 0.02: away from it, the size is the box's plus the slope times the
  // distance, up to the default; the graph distance along cell edges is at most sqrt(3) times
  // the straight one, and interpolation blurs by a cell.
  using Cartesian = AFSM::Cartesian_background_mesh_size_3<K>;
  const CGAL::Bbox_3 box(0.45, 0.45, 0.45, 0.55, 0.55, 0.55);
  const double s = 0.02, slope = 0.25, dflt = 0.3;
  const Cartesian c(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), dflt, slope, {{box, s}});
  CGAL::Random rnd(13);
  for (int q = 0; q < 3000; ++q) {
    const P p(rnd.get_double(0, 1), rnd.get_double(0, 1), rnd.get_double(0, 1));
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = k == 0 ? p.x() : (k == 1 ? p.y() : p.z());
      const double g = std::max({0.0, box.min(k) - x, x - box.max(k)});
      d2 += g * g;
    }
    const double d = std::sqrt(d2);
    const double cell = 1.0 / double(1 << c.level_at(p));
    const double h = c.spacing(p);
    REQUIRE(h >= std::min(dflt, s + slope * (d - std::sqrt(3.0) * cell)) - 1e-12);
    REQUIRE(h <= std::min(dflt, s + std::sqrt(3.0) * slope * (d + std::sqrt(3.0) * cell)) + 1e-12);
  }
}

TEST_CASE("a locally refined size is scaled in its balls and graded back outside",
          "[sizing][repair]") {
  const AFSM::Uniform_mesh_size_3<K> base(2.0);
  AFSM::Locally_refined_mesh_size_3<AFSM::Uniform_mesh_size_3<K>> s(base);
  CHECK(s.spacing(P(0, 0, 0)) == Approx(2.0)); // no zone: the base
  CHECK(s.min_spacing() == Approx(2.0));
  s.refine({{{0, 0, 0}, 1.0, 0.5}, {{10, 0, 0}, 1.0, 1.5} /* not a refinement: ignored */});
  REQUIRE(s.zones().size() == 1);
  CHECK(s.spacing(P(0.5, 0, 0)) == Approx(1.0)); // inside the radius
  CHECK(s.spacing(P(1.5, 0, 0)) == Approx(1.5)); // half-way back
  CHECK(s.spacing(P(0, 2.5, 0)) == Approx(2.0)); // beyond twice the radius
  CHECK(s.spacing(P(10, 0, 0)) == Approx(2.0));
  CHECK(s.min_spacing() == Approx(1.0));
  CHECK(s.min_spacing(CGAL::Bbox_3(5, 5, 5, 6, 6, 6)) == Approx(2.0)); // no zone reaches it
  CHECK(s.min_spacing(CGAL::Bbox_3(1.5, 0, 0, 3, 1, 1)) == Approx(1.0));
  // A second zone inside the first: the finer wins.
  s.refine({{{0, 0, 0}, 0.5, 0.25}});
  CHECK(s.spacing(P(0.1, 0, 0)) == Approx(0.5));
  CHECK(s.spacing(P(0.9, 0, 0)) == Approx(1.0));
}

TEST_CASE("a zone with a smallest size asks for a length, not a ratio, of the base",
          "[sizing][repair]") {
  // A factor measured where the base is 1 asks for 0.1 there; where the base is smaller
  // already, the zone's length (its floor) is what it asks for, and no coarsening.
  AFSM::Refinement_zone z({0, 0, 0}, 1.0, 0.1, 3.0);
  z.min_size = 0.1;
  for (double h : {1.0, 0.5, 0.1, 0.05}) {
    INFO("base size " << h);
    const AFSM::Uniform_mesh_size_3<K> base(h);
    AFSM::Locally_refined_mesh_size_3<AFSM::Uniform_mesh_size_3<K>> s(base);
    s.refine({z});
    CHECK(s.spacing(P(0.5, 0, 0)) == Approx(std::min(h, 0.1)));
    CHECK(s.spacing(P(4, 0, 0)) == Approx(h)); // beyond the reach
    // Half-way back: the graded factor, or the floor where the base is small.
    CHECK(s.spacing(P(2, 0, 0)) == Approx(std::min(h, std::max(0.55 * h, 0.1))));
  }
}

TEST_CASE("a locally refined size's pruned search gives the smallest factor of all its zones",
          "[sizing][repair]") {
  // Many overlapping balls and capsules of every scale, as the thin-face rule makes them: the
  // hierarchy's branch and bound must skip only zones that cannot lower the factor.
  CGAL::Random rng(7);
  std::vector<AFSM::Refinement_zone> zones;
  for (int i = 0; i < 3000; ++i) {
    AFSM::Refinement_zone z({rng.get_double(0, 10), rng.get_double(0, 10), rng.get_double(0, 1)},
                            std::pow(10.0, rng.get_double(-3, 0)), rng.get_double(0.01, 0.99));
    if (i % 2)
      z.end = std::array<double, 3>{z.centre[0] + rng.get_double(-2, 2),
                                    z.centre[1] + rng.get_double(-2, 2), z.centre[2]};
    if (i % 3)
      z.reach = z.radius * rng.get_double(1.01, 50);
    zones.push_back(z);
  }
  const AFSM::Uniform_mesh_size_3<K> base(1.0);
  AFSM::Locally_refined_mesh_size_3<AFSM::Uniform_mesh_size_3<K>> s(base);
  s.refine(zones);
  REQUIRE(s.zones().size() == zones.size());
  for (int i = 0; i < 2000; ++i) {
    const std::array<double, 3> p{rng.get_double(-1, 11), rng.get_double(-1, 11),
                                  rng.get_double(-0.5, 1.5)};
    double f = 1;
    for (const AFSM::Refinement_zone& z : zones)
      f = std::min(f, z.factor_at(p));
    REQUIRE(s.factor(p) == f);
    const double e = rng.get_double(0, 2);
    const CGAL::Bbox_3 b(p[0], p[1], p[2], p[0] + e, p[1] + e, p[2] + e);
    double g = 1;
    for (const AFSM::Refinement_zone& z : zones)
      if (CGAL::do_overlap(z.bbox(), b))
        g = std::min(g, z.factor);
    REQUIRE(s.min_spacing(b) == g);
  }
}

TEST_CASE("a background grid's size on a shared facet does not depend on the query before it",
          "[sizing][determinism]") {
  // Two tetrahedra on the facet x + y + z = 1. Point location starts from the tetrahedron the
  // last query found: on the facet either side holds the point, and the two interpolations
  // differ in the last bits. A face's mesh must not depend on the faces meshed before it.
  const std::vector<Grid::Node> nodes{{P(0, 0, 0), 0.3, {}},
                                      {P(1, 0, 0), 0.7, {}},
                                      {P(0, 1, 0), 1.1, {}},
                                      {P(0, 0, 1), 0.45, {}},
                                      {P(1, 1, 1), 2.9, {}}};
  const Grid g(nodes, {{0, 1, 2, 3}, {1, 2, 3, 4}}, 5.0);
  const P in_first(0.1, 0.1, 0.1), in_second(0.6, 0.6, 0.6);
  CGAL::Random rnd(11);
  int checked = 0;
  for (int q = 0; q < 500; ++q) {
    const double a = rnd.get_double(0.05, 0.9), b = rnd.get_double(0.05, 0.95 - a);
    const P on_facet(a, b, 1 - a - b);
    (void)g.spacing(in_first);
    const double after_first = CGAL::to_double(g.spacing(on_facet));
    (void)g.spacing(in_second);
    const double after_second = CGAL::to_double(g.spacing(on_facet));
    REQUIRE(after_first == after_second); // bit for bit
    checked += after_first > 0;
  }
  CHECK(checked == 500);
}
