// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Curve rasterization (paper section 6.1): the sampling criteria on curves of known curvature.

#include "test_support.h"

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/Rasterization/Curve_rasterization.h>
#include <CGAL/Advancing_front_surface_mesher/Rasterization/Rasterize_brep.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Cartesian_background_mesh_size_3.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
using Traits = AFSM::Native_brep_traits_3<>;
using AFSM::Vec3;

namespace {

// Every segment: within Lmax; at least Lmin but for the last one; its end tangents within
// alpha_max when it is longer than Lmin (but for a last one that took a rest shorter than Lmin);
// the pieces cover the curve.
void check_criteria(const Traits& t, Traits::Edge_index e, const AFSM::Rasterization_parameters& p,
                    const std::vector<AFSM::Raster_segment>& r) {
  REQUIRE(!r.empty());
  const auto range = t.parameter_range(e);
  CHECK(r.front().t0 == Approx(range.first));
  CHECK(r.back().t1 == Approx(range.second));
  double sum = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const AFSM::Raster_segment& s = r[i];
    if (i > 0)
      REQUIRE(s.t0 == r[i - 1].t1);
    REQUIRE(s.length <= p.max_length * (1 + 1e-9));
    if (i + 1 < r.size())
      REQUIRE(s.length >= p.min_length * (1 - 1e-9));
    const bool last_rest = i + 1 == r.size() && s.length < 2 * p.min_length;
    if (s.length > p.min_length * (1 + 1e-9) && !last_rest) {
      const Vec3 a = AFSM::internal::unit_tangent(t, e, s.t0);
      const Vec3 b = AFSM::internal::unit_tangent(t, e, s.t1);
      REQUIRE(AFSM::internal::turning(a, b) <= p.max_angle * (1 + 1e-6));
    }
    // The raster box holds the straight piece.
    for (const Vec3& q : {s.a, s.b})
      REQUIRE((q.x() >= s.box.xmin() && q.x() <= s.box.xmax() && q.y() >= s.box.ymin() &&
               q.y() <= s.box.ymax() && q.z() >= s.box.zmin() && q.z() <= s.box.zmax()));
    sum += s.length;
  }
  CHECK(sum == Approx(t.arc_length(e, range.first, range.second)).epsilon(1e-9));
}

} // namespace

TEST_CASE("curve rasterization obeys Lmin, Lmax and alpha_max on a circle", "[rasterization]") {
  AFSM::Brep_3 b;
  const auto v = b.add_vertex(Vec3(2, 0, 0));
  const auto e =
      b.add_edge(AFSM::Circle_arc<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 2.0), v, v);
  const Traits t(b);
  const double pi = AFSM::internal::pi;
  // The angle decides: 10 degrees of a circle of radius 2 is 0.349 long.
  const AFSM::Rasterization_parameters by_angle{0.01, 5.0, 10 * pi / 180};
  const auto r = AFSM::rasterize_curve(t, e, by_angle);
  check_criteria(t, e, by_angle, r);
  CHECK(r.size() == 36);
  CHECK(r[0].length == Approx(2 * 10 * pi / 180).epsilon(1e-6));
  // Lmax decides.
  const AFSM::Rasterization_parameters by_length{0.01, 0.1, pi};
  const auto r2 = AFSM::rasterize_curve(t, e, by_length);
  check_criteria(t, e, by_length, r2);
  CHECK(r2.size() == std::size_t(std::ceil(4 * pi / 0.1)));
  // Lmin above the angle's length: the angle is not applied, segments are Lmin long.
  const AFSM::Rasterization_parameters by_min{1.0, 5.0, 1 * pi / 180};
  const auto r3 = AFSM::rasterize_curve(t, e, by_min);
  check_criteria(t, e, by_min, r3);
  for (std::size_t i = 0; i + 1 < r3.size(); ++i)
    CHECK(r3[i].length == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("curve rasterization on a helix-like NURBS and a short curve", "[rasterization]") {
  // A cubic B-spline winding around the z axis while rising.
  std::vector<Vec3> cps;
  for (int i = 0; i < 12; ++i)
    cps.push_back(Vec3(std::cos(0.8 * i), std::sin(0.8 * i), 0.3 * i));
  std::vector<double> knots{0, 0, 0, 0};
  for (int i = 1; i <= 8; ++i)
    knots.push_back(i / 9.0);
  for (int i = 0; i < 4; ++i)
    knots.push_back(1);
  AFSM::Brep_3 b;
  const AFSM::Nurbs_curve<3> helix(3, knots, cps);
  const auto v0 = b.add_vertex(helix.evaluate(0.0, 0).point);
  const auto v1 = b.add_vertex(helix.evaluate(1.0, 0).point);
  const auto e = b.add_edge(helix, v0, v1);
  const Traits t(b);
  const AFSM::Rasterization_parameters p{0.05, 0.5, 0.2};
  const auto r = AFSM::rasterize_curve(t, e, p);
  check_criteria(t, e, p, r);
  CHECK(r.size() > 10);
  // A curve shorter than Lmin is one segment: the sample length is the curve's.
  AFSM::Brep_3 c;
  const auto a0 = c.add_vertex(Vec3(0, 0, 0)), a1 = c.add_vertex(Vec3(0.3, 0, 0));
  const auto s = c.add_edge(AFSM::Line_segment<3>(Vec3(0, 0, 0), Vec3(0.3, 0, 0), 0, 0.3), a0, a1);
  const Traits ts(c);
  const auto rs = AFSM::rasterize_curve(ts, s, {1.0, 2.0, 0.1});
  REQUIRE(rs.size() == 1);
  CHECK(rs[0].length == Approx(0.3));
}

TEST_CASE("bad rasterization parameters are refused", "[rasterization][errors]") {
  using P = AFSM::Rasterization_parameters;
  CHECK_THROWS_WITH(P({2.0, 1.0, 0.1}).check(), Catch::Contains("Lmax must be at least Lmin"));
  CHECK_THROWS_WITH(P({0.0, 1.0, 0.1}).check(), Catch::Contains("Lmin must be a positive"));
  CHECK_THROWS_WITH(P({0.1, 1.0, 0.0}).check(), Catch::Contains("alpha_max must be a positive"));
  CHECK_THROWS_WITH(P({0.1, 1.0, -1.0}).check(), Catch::Contains("alpha_max"));
}

TEST_CASE("the raster boxes of a model's curves refine a Cartesian background",
          "[rasterization][sizing]") {
  // A cylinder of radius 0.1 and height 2: its circles ask for 10-degree pieces (0.017 long),
  // its seam for Lmax; the background is fine at the circles and coarse midway up the seam.
  const AFSM::Brep_3 b = AFSM::make_cylinder(0.1, 2);
  const Traits t(b);
  const AFSM::Rasterization_parameters p{0.005, 0.5, 10 * AFSM::internal::pi / 180};
  const std::vector<AFSM::Raster_segment> r = AFSM::rasterize_curves(t, p);
  std::vector<AFSM::Cartesian_background_mesh_size_3<CGAL::Epick>::Sized_box> boxes;
  for (const AFSM::Raster_segment& s : r)
    boxes.push_back({s.box, s.length});
  const AFSM::Cartesian_background_mesh_size_3<CGAL::Epick> c(
      CGAL::Bbox_3(-0.2, -0.2, -0.1, 0.2, 0.2, 2.1), p.max_length, 0.3, boxes);
  const double arc = 0.1 * 10 * AFSM::internal::pi / 180;
  CHECK(c.spacing(CGAL::Epick::Point_3(0.1, 0, 0)) <= arc * (1 + 1e-6));
  CHECK(c.spacing(CGAL::Epick::Point_3(0, 0.1, 2)) <= arc * (1 + 1e-6));
  CHECK(c.spacing(CGAL::Epick::Point_3(0.1, 0, 1)) > 5 * arc);
}

namespace {

bool in_box(const CGAL::Bbox_3& b, const Vec3& p, double eps) {
  return p.x() >= b.xmin() - eps && p.x() <= b.xmax() + eps && p.y() >= b.ymin() - eps &&
         p.y() <= b.ymax() + eps && p.z() >= b.zmin() - eps && p.z() <= b.zmax() + eps;
}

template <class T>
AFSM::Face_rasterization rasterize_one_face(const T& t, const AFSM::Rasterization_parameters& p) {
  std::vector<std::vector<AFSM::Raster_segment>> seg(t.number_of_edges());
  for (auto e : t.edges())
    seg[e.id()] = AFSM::rasterize_curve(t, e, p);
  return AFSM::rasterize_face(
      t, *t.faces().begin(), p,
      [&](typename T::Edge_index e) -> const std::vector<AFSM::Raster_segment>& {
        return seg[e.id()];
      });
}

} // namespace

TEST_CASE("the scan line keeps exactly the inside of a trimmed face with a hole",
          "[rasterization]") {
  // The wavy unit patch with a hole of radius 0.2 around (0.5, 0.45) in its parameter plane.
  const AFSM::Brep_3 b = AFSM::make_trimmed_nurbs_patch_with_hole();
  const Traits t(b);
  const AFSM::Rasterization_parameters p{0.005, 0.05, 10 * AFSM::internal::pi / 180};
  const AFSM::Face_rasterization r = rasterize_one_face(t, p);
  REQUIRE(r.polygons.size() == 2);
  REQUIRE(r.u.size() > 10);
  REQUIRE(r.v.size() > 10);
  REQUIRE(r.stencil.size() == r.u.size() * r.v.size());
  // The hole's polygon is made of chords of the circle: points closer to the circle than the
  // chords' sagitta may go either way; every other point is classified exactly.
  double sagitta = 0;
  for (std::size_t i = 0; i < r.polygons[1].size(); ++i) {
    const AFSM::Vec2 m = 0.5 * (r.polygons[1][i] + r.polygons[1][(i + 1) % r.polygons[1].size()]);
    sagitta = std::max(sagitta, 0.2 - (m - AFSM::Vec2(0.5, 0.45)).norm());
  }
  REQUIRE(sagitta < 0.005);
  std::size_t inside = 0, outside = 0;
  for (const AFSM::Stencil_point& s : r.stencil) {
    const double d = (s.uv - AFSM::Vec2(0.5, 0.45)).norm();
    if (std::abs(d - 0.2) <= sagitta + 1e-12)
      continue;
    REQUIRE(s.inside == (d > 0.2));
    (s.inside ? inside : outside) += 1;
    if (s.inside) {
      REQUIRE(s.length > 0);
      REQUIRE(s.length <= p.max_length * (1 + 1e-9));
    }
  }
  CHECK(inside > 50);
  CHECK(outside > 5);
  // The raster boxes cover the trimmed surface: random points of the face lie in some box.
  CGAL::Random rnd(3);
  const auto f = *t.faces().begin();
  for (int q = 0; q < 300; ++q) {
    const AFSM::Vec2 uv(rnd.get_double(), rnd.get_double());
    if ((uv - AFSM::Vec2(0.5, 0.45)).norm() < 0.2)
      continue;
    const Vec3 x = AFSM::internal::to_vec3(t.point(f, Traits::Point_2(uv.x(), uv.y())));
    bool covered = false;
    for (const AFSM::Raster_box& rb : r.boxes)
      covered = covered || in_box(rb.box, x, 0.5 * rb.length);
    REQUIRE(covered);
  }
}

TEST_CASE("surface rasterization: the normals' turning on a cylinder, Lmax on a plane",
          "[rasterization]") {
  // Radius 0.5: 10-degree pieces around are 0.087 long; along the axis the normal does not
  // turn, so pieces are Lmax there; a stencil point takes the smaller of its two lengths.
  const AFSM::Brep_3 b = AFSM::make_cylinder(0.5, 2);
  const Traits t(b);
  const double alpha = 10 * AFSM::internal::pi / 180;
  const AFSM::Rasterization_parameters p{0.01, 0.4, alpha};
  for (auto f : t.faces()) {
    std::vector<std::vector<AFSM::Raster_segment>> seg(t.number_of_edges());
    for (auto e : t.edges())
      seg[e.id()] = AFSM::rasterize_curve(t, e, p);
    const AFSM::Face_rasterization r = AFSM::rasterize_face(
        t, f, p, [&](Traits::Edge_index e) -> const std::vector<AFSM::Raster_segment>& {
          return seg[e.id()];
        });
    std::size_t inner = 0;
    for (const AFSM::Stencil_point& s : r.stencil)
      if (s.inside) {
        ++inner;
        if (t.surface_type(f) == "cylinder")
          REQUIRE(s.length == Approx(0.5 * alpha).epsilon(0.02));
        else // the caps: planes, whose stencil lengths are bound by Lmax or the disc's chords
          REQUIRE(s.length <= p.max_length * (1 + 1e-9));
      }
    CHECK(inner >= (t.surface_type(f) == "cylinder" ? 35u * 4u : 1u));
  }
}

TEST_CASE("a B-rep's rasterization gives a background fine where it curves", "[rasterization]") {
  // A box with a thin cylinder's sizes: groups give the first face its own, finer lengths.
  const AFSM::Brep_3 b = AFSM::make_box(Vec3(0, 0, 0), Vec3(4, 2, 1));
  const Traits t(b);
  const AFSM::Rasterization_parameters p{0.05, 0.5, 0.3};
  AFSM::Rasterization_group g{"fine", {0}, {}, {0.01, 0.1, 0.3}};
  const AFSM::Brep_rasterization r = AFSM::rasterize_brep(t, p, {g});
  REQUIRE(r.curve_boxes > 0);
  REQUIRE(r.surface_boxes > 0);
  const auto c = AFSM::make_cartesian_background<CGAL::Epick>(r, p.max_length, 0.3);
  // Face 0's points ask for at most 0.1, the opposite face's for at most 0.5 and more than 0.1.
  const auto f0 = *t.faces().begin();
  std::size_t fine = 0, coarse = 0;
  for (auto f : t.faces()) {
    const auto bd = t.parameter_bounds(f);
    const Vec3 m = AFSM::internal::to_vec3(
        t.point(f, Traits::Point_2(0.5 * (bd.u.min + bd.u.max), 0.5 * (bd.v.min + bd.v.max))));
    const double h = c.spacing(CGAL::Epick::Point_3(m.x(), m.y(), m.z()));
    CHECK(h <= p.max_length * (1 + 1e-9));
    if (f == f0) {
      CHECK(h <= 0.1 * (1 + 1e-9));
      ++fine;
    } else if (h > 0.1) {
      ++coarse;
    }
  }
  CHECK(fine == 1);
  CHECK(coarse >= 1);
  CHECK_THROWS_WITH(AFSM::rasterize_brep(t, p, {{"bad", {99}, {}, p}}),
                    Catch::Contains("no face 99"));
  CHECK_THROWS_WITH(AFSM::rasterize_brep(t, p, {{"bad", {0}, {}, {1, 0.5, 0.3}}}),
                    Catch::Contains("Lmax must be at least Lmin"));
}
