// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The native B-rep, its traits and its validation: every builder's B-rep is valid, and each
// kind of malformed B-rep is reported with the right error.

#include "test_support.h"

#include <CGAL/Advancing_front_surface_mesher/Brep_validation.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Brep_builders.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Native_brep_traits_3.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace afsm_test;
using AFSM::Brep_3;
using AFSM::Brep_error;
using AFSM::Vec2;
using AFSM::Vec3;
using Traits = AFSM::Native_brep_traits_3<>;
using Point_2 = Traits::Point_2;
using Point_3 = Traits::Point_3;

namespace {

struct Named_brep {
  std::string name;
  Brep_3 brep;
  std::size_t faces, edges, vertices;
};

std::vector<Named_brep> builders() {
  return {{"box", AFSM::make_box(Vec3(0, 0, 0), Vec3(2, 1, 0.5)), 6, 12, 8},
          {"cylinder", AFSM::make_cylinder(1.0, 2.0), 3, 3, 2},
          {"sphere", AFSM::make_sphere(1.5), 1, 3, 2},
          {"torus", AFSM::make_torus(3.0, 1.0), 1, 2, 1},
          {"trimmed nurbs with hole", AFSM::make_trimmed_nurbs_patch_with_hole(), 1, 5, 5},
          {"stretched nurbs", AFSM::make_stretched_nurbs_patch(500), 1, 4, 4},
          {"nurbs body", AFSM::make_nurbs_body(), 6, 12, 8}};
}

// A closed body's outward normals integrate to zero and its volume (divergence theorem,
// integrating x n_x over the faces) is positive: a check of face orientation on all builders.
double enclosed_volume(const Traits& t) {
  double vol = 0;
  for (auto f : t.faces()) {
    const AFSM::Parameter_box b = t.parameter_bounds(f);
    const int n = 200;
    const double du = b.u.length() / n, dv = b.v.length() / n;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        // Only the parts inside the loops count; the builders' closed bodies fill their boxes
        // except the disks of the cylinder, handled by a radius test.
        const Point_2 uv(b.u.min + (i + 0.5) * du, b.v.min + (j + 0.5) * dv);
        if (t.surface_type(f) == "plane" && t.number_of_loops(f) == 1 &&
            t.curve_type(t.edge(t.loop(f, 0)[0])) == "circle" && std::hypot(uv.x(), uv.y()) > 1.0)
          continue;
        const auto e = t.evaluate(f, uv, 1);
        const double area = std::sqrt(CGAL::cross_product(e.du, e.dv).squared_length()) * du * dv;
        vol += e.point.x() * t.normal(f, uv).x() * area;
      }
  }
  return vol;
}

} // namespace

TEST_CASE("every builder's B-rep passes validation", "[brep]") {
  for (const auto& b : builders()) {
    INFO(b.name);
    const Traits t(b.brep);
    const auto report = AFSM::validate_brep(t);
    INFO(report.to_string());
    CHECK(report.is_valid());
    CHECK_NOTHROW(AFSM::check_brep(t));
    CHECK(t.number_of_faces() == b.faces);
    CHECK(t.number_of_edges() == b.edges);
    CHECK(t.number_of_vertices() == b.vertices);
  }
}

TEST_CASE("closed builders enclose their volume with outward normals", "[brep]") {
  const Brep_3 box = AFSM::make_box(Vec3(0, 0, 0), Vec3(2, 1, 0.5));
  CHECK(enclosed_volume(Traits(box)) == Approx(1.0).epsilon(1e-6));
  const Brep_3 cyl = AFSM::make_cylinder(1.0, 2.0);
  CHECK(enclosed_volume(Traits(cyl)) == Approx(2 * AFSM::internal::pi).epsilon(2e-2));
  const Brep_3 sph = AFSM::make_sphere(1.5);
  CHECK(enclosed_volume(Traits(sph)) == Approx(4.0 / 3 * AFSM::internal::pi * 3.375).epsilon(1e-3));
  const Brep_3 tor = AFSM::make_torus(3.0, 1.0);
  CHECK(enclosed_volume(Traits(tor)) ==
        Approx(2 * AFSM::internal::pi * AFSM::internal::pi * 3.0).epsilon(1e-3));
  const Brep_3 body = AFSM::make_nurbs_body();
  const double v = enclosed_volume(Traits(body));
  CHECK(v > 1.0); // bulging outwards from the unit cube
  CHECK(v < 2.5);
}

TEST_CASE("seams, poles and periodicity are reported by the traits", "[brep]") {
  const Brep_3 cyl = AFSM::make_cylinder(1.0, 2.0);
  const Traits tc(cyl);
  const auto lateral = Traits::Face_index(0);
  CHECK(tc.surface_type(lateral) == "cylinder");
  CHECK(tc.is_u_periodic(lateral));
  CHECK_FALSE(tc.is_v_periodic(lateral));
  int seams = 0;
  for (auto c : tc.loop(lateral, 0))
    seams += tc.is_seam(c);
  CHECK(seams == 2);
  CHECK(tc.is_seam(Traits::Edge_index(2), lateral));
  CHECK_FALSE(tc.is_seam(Traits::Edge_index(0), lateral));
  CHECK(tc.is_reversed(Traits::Face_index(2)));
  CHECK(tc.normal(Traits::Face_index(2), Point_2(0.1, 0.2)).z() == Approx(-1.0));
  CHECK(tc.normal(Traits::Face_index(1), Point_2(0.1, 0.2)).z() == Approx(1.0));

  const Brep_3 sph = AFSM::make_sphere(1.5);
  const Traits ts(sph);
  int degenerate = 0;
  for (auto e : ts.edges())
    degenerate += ts.is_degenerate(e);
  CHECK(degenerate == 2);
  const auto pole = Traits::Edge_index(1);
  CHECK(ts.point(pole, 1.0) == ts.point(ts.source(pole)));
  CHECK(ts.arc_length(pole, 0, 1) == 0);

  const Brep_3 tor = AFSM::make_torus(3.0, 1.0);
  const Traits tt(tor);
  CHECK(tt.is_u_periodic(Traits::Face_index(0)));
  CHECK(tt.is_v_periodic(Traits::Face_index(0)));
  CHECK(tt.u_period(Traits::Face_index(0)) == Approx(2 * AFSM::internal::pi));
  for (auto e : tt.edges())
    CHECK(tt.is_seam(e, Traits::Face_index(0)));
}

TEST_CASE("traits evaluate and project edges and faces", "[brep]") {
  const Brep_3 body = AFSM::make_nurbs_body();
  const Traits t(body);
  Random rnd(9);
  for (auto e : t.edges()) {
    const auto [t0, t1] = t.parameter_range(e);
    const double len = t.arc_length(e, t0, t1);
    CHECK(len > 1.0); // bulging edges are longer than the cube's
    const double tm = t.parameter_at_arc_length(e, t0, 0.5 * len);
    CHECK(t.arc_length(e, t0, tm) == Approx(0.5 * len).epsilon(1e-9));
    const double ts = rnd.uniform(t0, t1);
    const Point_3 p = t.point(e, ts) + Traits::Vector_3(1e-3, -2e-3, 1e-3);
    const auto r = t.project(e, p, ts);
    REQUIRE(r.success);
    CHECK(r.distance <= std::sqrt(6e-6) + 1e-12);
    CHECK(r.parameter >= t0);
    CHECK(r.parameter <= t1);
    // Both faces along an edge reproduce it through their parameter curves.
    for (auto c : t.coedges(e)) {
      const Point_3 q = t.point(t.face(c), t.parameter_point(c, ts));
      CHECK(std::sqrt(CGAL::squared_distance(q, t.point(e, ts))) < 1e-12);
    }
  }
  for (auto f : t.faces()) {
    const Point_2 uv(rnd.uniform(0.1, 0.9), rnd.uniform(0.1, 0.9));
    const Point_3 p = t.point(f, uv) + 0.01 * t.normal(f, uv);
    const auto r = t.project(f, p, Point_2(uv.x() + 0.02, uv.y() - 0.02));
    REQUIRE(r.success);
    CHECK(r.distance == Approx(0.01).epsilon(1e-6));
    CHECK(std::abs(r.uv.x() - uv.x()) < 1e-7);
  }
}

TEST_CASE("an edge projection stays on the edge's part of its curve", "[brep]") {
  Brep_3 b;
  const auto v0 = b.add_vertex(Vec3(1, 0, 0)), v1 = b.add_vertex(Vec3(0, 1, 0));
  const auto e = b.add_edge(AFSM::Circle_arc<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1.0),
                            v0, v1, AFSM::Interval{0, AFSM::internal::pi / 2});
  const Traits t(b);
  const auto r = t.project(e, Point_3(-1, -0.1, 0));
  REQUIRE(r.success);
  CHECK(r.parameter >= 0);
  CHECK(r.parameter <= AFSM::internal::pi / 2 + 1e-12);
  CHECK(std::sqrt(CGAL::squared_distance(r.point, Point_3(0, 1, 0))) < 1e-9);
}

TEST_CASE("the stretched patch is stretched as requested", "[brep]") {
  const Brep_3 b = AFSM::make_stretched_nurbs_patch(500);
  const Traits t(b);
  std::vector<double> ratios;
  for (int i = 1; i < 10; ++i)
    for (int j = 1; j < 10; ++j) {
      const auto box = t.parameter_bounds(Traits::Face_index(0));
      const auto e = t.evaluate(
          Traits::Face_index(0),
          Point_2(box.u.min + box.u.length() * i / 10, box.v.min + box.v.length() * j / 10), 1);
      ratios.push_back(std::sqrt(e.dv.squared_length() / e.du.squared_length()));
    }
  std::sort(ratios.begin(), ratios.end());
  const double median = ratios[ratios.size() / 2];
  CHECK(median > 250);
  CHECK(median < 1000);
}

namespace {

// A unit square face in the plane z = 0 with the given corner order and pcurve offsets.
Brep_3 square(bool clockwise, double uv_shift = 0, double pcurve_lift = 0) {
  Brep_3 b;
  const Vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  Brep_3::Vertex_index v[4];
  for (int i = 0; i < 4; ++i)
    v[i] = b.add_vertex(p[i]);
  const auto f = b.add_face(AFSM::Plane());
  std::vector<Brep_3::Loop_item> loop;
  for (int k = 0; k < 4; ++k) {
    const int i = clockwise ? (4 - k) % 4 : k, j = clockwise ? (3 - k + 4) % 4 : (k + 1) % 4;
    const auto e = b.add_edge(AFSM::Line_segment<3>(p[i], p[j]), v[i], v[j]);
    Vec2 a(p[i].x(), p[i].y()), c(p[j].x(), p[j].y());
    if (k == 1)
      a += Vec2(uv_shift, 0), c += Vec2(uv_shift + pcurve_lift, 0);
    loop.push_back({e, false, AFSM::Line_segment<2>(a, c)});
  }
  b.add_loop(f, std::move(loop));
  return b;
}

} // namespace

TEST_CASE("malformed B-reps fail validation with the right error", "[brep][validation]") {
  SECTION("a well-formed square is valid") {
    const Brep_3 b = square(false);
    CHECK(AFSM::validate_brep(Traits(b)).is_valid());
  }
  SECTION("inverted loop") {
    const Brep_3 b = square(true);
    const auto r = AFSM::validate_brep(Traits(b));
    CHECK(r.has(Brep_error::inverted_loop));
    CHECK_FALSE(r.has(Brep_error::open_loop));
    CHECK_THROWS_WITH(AFSM::check_brep(Traits(b)), Catch::Contains("face 0 loop 0: inverted loop"));
  }
  SECTION("parameter curve shifted: loop not closed in parameter space, pcurve off edge") {
    const Brep_3 b = square(false, 1e-3);
    const auto r = AFSM::validate_brep(Traits(b));
    CHECK(r.has(Brep_error::loop_not_closed_in_parameter_space));
    CHECK(r.has(Brep_error::parameter_curve_off_edge));
    CHECK_FALSE(r.has(Brep_error::open_loop));
  }
  SECTION("open loop") {
    Brep_3 b;
    const auto a = b.add_vertex(Vec3(0, 0, 0)), c = b.add_vertex(Vec3(1, 0, 0)),
               d = b.add_vertex(Vec3(0, 1, 0)), x = b.add_vertex(Vec3(0, 1, 0));
    const auto f = b.add_face(AFSM::Plane());
    const auto e0 = b.add_edge(AFSM::Line_segment<3>(Vec3(0, 0, 0), Vec3(1, 0, 0)), a, c);
    const auto e1 = b.add_edge(AFSM::Line_segment<3>(Vec3(1, 0, 0), Vec3(0, 1, 0)), c, d);
    const auto e2 = b.add_edge(AFSM::Line_segment<3>(Vec3(0, 1, 0), Vec3(0, 0, 0)), x, a);
    b.add_loop(f, {{e0, false, AFSM::Line_segment<2>(Vec2(0, 0), Vec2(1, 0))},
                   {e1, false, AFSM::Line_segment<2>(Vec2(1, 0), Vec2(0, 1))},
                   {e2, false, AFSM::Line_segment<2>(Vec2(0, 1), Vec2(0, 0))}});
    const auto r = AFSM::validate_brep(Traits(b));
    CHECK(r.has(Brep_error::open_loop));
    CHECK_THAT(r.to_string(),
               Catch::Contains("ends at vertex 2 but coedge 2 (edge 2) starts at vertex 3"));
  }
  SECTION("inner loop outside the outer loop") {
    // The unit square with a clockwise circle as its hole, once inside, once beside it.
    for (const double cx : {0.5, 2.0}) {
      Brep_3 b = square(false);
      const auto v = b.add_vertex(Vec3(cx + 0.2, 0.5, 0));
      const auto hole = b.add_edge(
          AFSM::Circle_arc<3>(Vec3(cx, 0.5, 0), Vec3::UnitX(), -Vec3::UnitY(), 0.2), v, v);
      b.add_loop(AFSM::Brep_3::Face_index(0),
                 {{hole, false, AFSM::Circle_arc<2>(Vec2(cx, 0.5), Vec2(1, 0), Vec2(0, -1), 0.2)}});
      const auto r = AFSM::validate_brep(Traits(b));
      INFO("hole centre x " << cx);
      CHECK(r.has(Brep_error::inner_loop_outside) == (cx > 1));
      CHECK(r.is_valid() == (cx < 1));
    }
  }
  SECTION("edge used by more than two faces") {
    Brep_3 b = AFSM::make_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
    // A fin: a third face on the box's edge from (0,0,0) to (1,0,0).
    Brep_3::Edge_index e0;
    for (std::size_t i = 0; i < b.number_of_edges(); ++i)
      if (b.edge(Brep_3::Edge_index(i)).source.id() == 0 &&
          b.edge(Brep_3::Edge_index(i)).target.id() == 1)
        e0 = Brep_3::Edge_index(i);
    REQUIRE(e0.is_valid());
    const auto& ed = b.edge(e0);
    const auto fin =
        b.add_face(AFSM::Plane(AFSM::Frame(Vec3::Zero(), Vec3(0, 1, -1), Vec3::UnitX())));
    const auto top = b.add_vertex(Vec3(0.5, -0.5, -0.5));
    const auto s1 =
        b.add_edge(AFSM::Line_segment<3>(Vec3(1, 0, 0), Vec3(0.5, -0.5, -0.5)), ed.target, top);
    const auto s2 =
        b.add_edge(AFSM::Line_segment<3>(Vec3(0.5, -0.5, -0.5), Vec3(0, 0, 0)), top, ed.source);
    const double h = std::sqrt(0.5);
    b.add_loop(fin, {{e0, false, AFSM::Line_segment<2>(Vec2(0, 0), Vec2(1, 0))},
                     {s1, false, AFSM::Line_segment<2>(Vec2(1, 0), Vec2(0.5, h))},
                     {s2, false, AFSM::Line_segment<2>(Vec2(0.5, h), Vec2(0, 0))}});
    const auto r = AFSM::validate_brep(Traits(b));
    INFO(r.to_string());
    CHECK(r.has(Brep_error::edge_used_by_more_than_two_faces));
    CHECK_THAT(r.to_string(), Catch::Contains("edge " + std::to_string(e0.id()) +
                                              ": edge used by more than two faces: used 3 times"));
    CHECK(r.issues.size() == 1);
  }
  SECTION("vertex off its curve") {
    Brep_3 b = square(false);
    const auto a = b.add_vertex(Vec3(5, 5, 5));
    b.add_edge(AFSM::Line_segment<3>(Vec3(0, 0, 0), Vec3(1, 0, 0)), a, Brep_3::Vertex_index(1));
    CHECK(AFSM::validate_brep(Traits(b)).has(Brep_error::vertex_off_curve));
  }
  SECTION("a sphere without its pole edge has a gap across the pole") {
    Brep_3 b;
    constexpr double tp = AFSM::internal::two_pi, hp = AFSM::internal::pi / 2;
    const auto s = b.add_vertex(Vec3(0, 0, -1)), n = b.add_vertex(Vec3(0, 0, 1));
    const auto seam = b.add_edge(
        AFSM::Circle_arc<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), 1.0, -hp, hp), s, n);
    const auto ps = b.add_degenerate_edge(s, {0, tp});
    const auto f = b.add_face(AFSM::Sphere(AFSM::Frame(), 1.0));
    b.add_loop(f, {{ps, false, AFSM::Line_segment<2>(Vec2(0, -hp), Vec2(tp, -hp), 0, tp)},
                   {seam, false, AFSM::Line_segment<2>(Vec2(tp, -hp), Vec2(tp, hp), -hp, hp)},
                   {seam, true, AFSM::Line_segment<2>(Vec2(0, -hp), Vec2(0, hp), -hp, hp)}});
    const auto r = AFSM::validate_brep(Traits(b));
    CHECK(r.has(Brep_error::loop_not_closed_in_parameter_space));
    CHECK_FALSE(r.has(Brep_error::open_loop)); // both ends are the north pole vertex
  }
  SECTION("a face without loops") {
    Brep_3 b;
    b.add_face(AFSM::Plane());
    CHECK(AFSM::validate_brep(Traits(b)).has(Brep_error::face_without_loop));
  }
}

TEST_CASE("construction errors name the entity", "[brep]") {
  Brep_3 b;
  CHECK_THROWS_WITH(b.add_vertex(Vec3(0, std::nan(""), 0)), Catch::Contains("vertex 0"));
  const auto v = b.add_vertex(Vec3::Zero());
  CHECK_THROWS_WITH(
      b.add_edge(AFSM::Line_segment<3>(Vec3::Zero(), Vec3::UnitX()), v, Brep_3::Vertex_index(7)),
      Catch::Contains("edge target: no entity with index 7"));
  CHECK_THROWS_WITH(b.add_edge(AFSM::Line_segment<3>(Vec3::Zero(), Vec3::UnitX()), v, v,
                               AFSM::Interval{0.5, 2.0}),
                    Catch::Contains("outside its curve's domain"));
  CHECK_THROWS_WITH(b.add_loop(Brep_3::Face_index(0), {}), Catch::Contains("loop face"));
}
