// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The native curves: derivatives, projection, arc length and its inverse.

#include "test_support.h"

#include <CGAL/Advancing_front_surface_mesher/Geometry/Curve.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using namespace afsm_test;
using AFSM::Curve_2;
using AFSM::Curve_3;
using AFSM::Vec2;
using AFSM::Vec3;

namespace {

AFSM::Nurbs_curve<3> cubic_nurbs() {
  // Non-uniform knots with a double interior knot (C1 there) and uneven weights.
  std::vector<double> knots{0, 0, 0, 0, 0.2, 0.5, 0.5, 0.9, 1, 1, 1, 1};
  std::vector<Vec3> pts{{0, 0, 0},  {1, 2, 0}, {2, 2, 1},  {3, 0, 2},
                        {4, -1, 1}, {5, 0, 0}, {6, 2, -1}, {7, 1, 0}};
  std::vector<double> w{1, 0.5, 2, 1, 1.5, 0.8, 1, 1};
  return AFSM::Nurbs_curve<3>(3, knots, pts, w);
}

AFSM::Nurbs_surface wavy_surface() {
  std::vector<Vec3> pts;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      pts.emplace_back(i, j, 0.4 * std::sin(1.3 * i + 0.7 * j));
  return AFSM::Nurbs_surface(2, {0, 0, 0, 0.5, 1, 1, 1}, 2, {0, 0, 0, 0.4, 1, 1, 1}, 4, 4, pts);
}

std::vector<std::pair<std::string, Curve_3>> sample_curves() {
  std::vector<std::pair<std::string, Curve_3>> c;
  c.emplace_back("line", AFSM::Line_segment<3>(Vec3(0, 0, 0), Vec3(1, 2, 3), -1.0, 2.0));
  c.emplace_back("arc",
                 AFSM::Circle_arc<3>(Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(0, 0, 1), 2.0, 0.3, 2.5));
  c.emplace_back("full circle",
                 AFSM::Circle_arc<3>(Vec3(0, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 1.5));
  const double s = std::sqrt(0.5);
  c.emplace_back("rational bezier",
                 AFSM::Bezier_curve<3>({Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}, {1, s, 1}));
  c.emplace_back("bezier quintic",
                 AFSM::Bezier_curve<3>({Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, -1, 1), Vec3(3, 1, 0),
                                        Vec3(4, 0, 2), Vec3(5, 1, 1)}));
  c.emplace_back("nurbs cubic", cubic_nurbs());
  std::vector<AFSM::Simple_curve<3>> pieces;
  pieces.emplace_back(AFSM::Line_segment<3>(Vec3(-1, 0, 0), Vec3(1, 0, 0)));
  pieces.emplace_back(AFSM::Circle_arc<3>(Vec3(1, 1, 0), Vec3(0, -1, 0), Vec3(1, 0, 0), 1.0, 0,
                                          AFSM::internal::pi / 2));
  pieces.emplace_back(AFSM::Bezier_curve<3>({Vec3(2, 1, 0), Vec3(2, 2, 1), Vec3(3, 3, 0)}));
  c.emplace_back("composite", AFSM::Composite_curve<3>(pieces));
  auto surf = std::make_shared<const AFSM::Surface>(wavy_surface());
  c.emplace_back("curve on surface",
                 AFSM::Curve_on_surface(
                     surf, AFSM::Circle_arc<2>(Vec2(0.5, 0.5), Vec2(1, 0), Vec2(0, 1), 0.3)));
  return c;
}

bool near_breakpoint(const std::vector<double>& b, double t, double h) {
  for (double x : b)
    if (std::abs(x - t) < 4 * h)
      return true;
  return false;
}

std::vector<double> breakpoints_of(const Curve_3& c) {
  return std::visit([](const auto& x) { return x.breakpoints(); }, c);
}

} // namespace

TEST_CASE("curve derivatives agree with finite differences", "[curve]") {
  for (const auto& [name, c] : sample_curves()) {
    INFO(name);
    Random rnd;
    const AFSM::Interval dom = AFSM::domain(c);
    const double h = 1e-5 * dom.length();
    const auto b = breakpoints_of(c);
    for (int k = 0; k < 50; ++k) {
      const double t = rnd.uniform(dom.min + 5 * h, dom.max - 5 * h);
      if (near_breakpoint(b, t, h))
        continue;
      const auto e = AFSM::evaluate(c, t, 2);
      const Vec3 d1 = central_difference([&](double x) { return AFSM::point(c, x); }, t, h);
      const Vec3 d2 =
          central_difference([&](double x) { return AFSM::evaluate(c, x, 1).d1; }, t, h);
      CHECK((d1 - e.d1).norm() <= 1e-6 * (1 + e.d1.norm()));
      CHECK((d2 - e.d2).norm() <= 1e-5 * (1 + e.d2.norm()));
    }
  }
}

TEST_CASE("rational Bezier with weight sqrt(1/2) is an exact quarter circle", "[curve]") {
  const double s = std::sqrt(0.5);
  const AFSM::Bezier_curve<3> q({Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}, {1, s, 1});
  for (int i = 0; i <= 20; ++i)
    CHECK(q.point(i / 20.0).norm() == Approx(1.0).epsilon(1e-14));
  CHECK(AFSM::internal::arc_length(q, 0, 1) == Approx(AFSM::internal::pi / 2).epsilon(1e-10));
}

TEST_CASE("arc length matches a dense polyline and its inverse recovers the parameter", "[curve]") {
  for (const auto& [name, c] : sample_curves()) {
    INFO(name);
    const AFSM::Interval dom = AFSM::domain(c);
    // Polyline through every span end, so that corners between pieces are not cut.
    const auto b = breakpoints_of(c);
    const int n = 100000;
    double poly = 0;
    for (std::size_t j = 0; j + 1 < b.size(); ++j) {
      Vec3 prev = AFSM::point(c, b[j]);
      for (int i = 1; i <= n; ++i) {
        const Vec3 q = AFSM::point(c, b[j] + (b[j + 1] - b[j]) * i / n);
        poly += (q - prev).norm();
        prev = q;
      }
    }
    const double len = AFSM::arc_length(c, dom.min, dom.max);
    // A polyline is shorter than the curve by O(1/n^2): 1e-8 relative at this n.
    CHECK(len >= poly * (1 - 1e-10));
    CHECK(len == Approx(poly).epsilon(1e-8));
    CHECK(AFSM::arc_length(c, dom.max, dom.min) == Approx(-len));

    const double t0 = dom.min + 0.25 * dom.length();
    for (double frac : {0.1, 0.37, 0.6}) {
      const double s = frac * len;
      const double t = AFSM::parameter_at_arc_length(c, t0, s);
      CHECK(AFSM::arc_length(c, t0, t) == Approx(s).epsilon(1e-9));
      const double tb = AFSM::parameter_at_arc_length(c, t0, -0.1 * len);
      CHECK(AFSM::arc_length(c, tb, t0) == Approx(0.1 * len).epsilon(1e-9));
    }
    CHECK(AFSM::parameter_at_arc_length(c, dom.min, 2 * len) == dom.max);
  }
}

TEST_CASE("curve projection returns the nearest point", "[curve][projection]") {
  for (const auto& [name, c] : sample_curves()) {
    INFO(name);
    Random rnd(7);
    const AFSM::Interval dom = AFSM::domain(c);
    // Dense samples give an upper bound of the true distance.
    std::vector<Vec3> dense;
    for (int i = 0; i <= 20000; ++i)
      dense.push_back(AFSM::point(c, dom.min + dom.length() * i / 20000));
    for (int k = 0; k < 40; ++k) {
      const double ts = rnd.uniform(dom.min, dom.max);
      const Vec3 p = AFSM::point(c, ts) + rnd.uniform(0, 0.3) * rnd.unit_vector();
      double brute = std::numeric_limits<double>::infinity();
      for (const Vec3& q : dense)
        brute = std::min(brute, (q - p).norm());
      const auto r = AFSM::project(c, p);
      REQUIRE(r.success);
      CHECK(r.distance <= brute + 1e-9);
      CHECK((AFSM::point(c, r.parameter) - r.point).norm() <= 1e-12 * (1 + r.point.norm()));
      CHECK(std::abs((p - r.point).norm() - r.distance) <= 1e-12);
      // A hint near the foot point finds the same point, by Newton alone.
      const auto rh = AFSM::project(c, p, r.parameter + 1e-3 * dom.length());
      REQUIRE(rh.success);
      CHECK(rh.distance <= r.distance + 1e-9);
    }
  }
}

TEST_CASE("curve projection reports failure instead of a point", "[curve][projection]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [name, c] : sample_curves()) {
    INFO(name);
    CHECK_FALSE(AFSM::project(c, Vec3(nan, 0, 0)).success);
    CHECK_FALSE(AFSM::project(c, Vec3(nan, 0, 0), 0.5).success);
  }
}

TEST_CASE("closed circle projection follows the hint across the seam", "[curve][projection]") {
  const AFSM::Circle_arc<3> c(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1.0);
  const Vec3 p(std::cos(-0.01), std::sin(-0.01), 0.1);
  CHECK(c.project(p).parameter == Approx(AFSM::internal::two_pi - 0.01));
  CHECK(c.project(p, AFSM::internal::two_pi).parameter == Approx(AFSM::internal::two_pi - 0.01));
  CHECK(c.project(p, 0.0).parameter == Approx(0.0).margin(1e-12)); // clamped to the domain
}

TEST_CASE("parameter curves in 2D share the algorithms", "[curve]") {
  const Curve_2 c = AFSM::Nurbs_curve<2>(2, {0, 0, 0, 1, 2, 2, 2},
                                         {Vec2(0, 0), Vec2(1, 1), Vec2(2, 0), Vec2(3, 1)});
  const auto r = AFSM::project(c, Vec2(1.5, 2.0));
  REQUIRE(r.success);
  CHECK(AFSM::arc_length(c, 0, 2) > 3.0);
  CHECK(std::string(AFSM::type_name(c)) == "bspline");
}

TEST_CASE("malformed curves are rejected with a reason", "[curve]") {
  CHECK_THROWS_WITH(AFSM::Nurbs_curve<3>(3, {0, 0, 1, 1}, {Vec3::Zero(), Vec3::UnitX()}),
                    Catch::Contains("needs 6 knots"));
  CHECK_THROWS_WITH(AFSM::Nurbs_curve<3>(1, {0, 0, 1, 1}, {Vec3::Zero(), Vec3::UnitX()}, {1, -1}),
                    Catch::Contains("positive"));
  CHECK_THROWS_WITH(AFSM::Nurbs_curve<3>(1, {0, 1, 0.5, 1}, {Vec3::Zero(), Vec3::UnitX()}),
                    Catch::Contains("non-decreasing"));
  std::vector<AFSM::Simple_curve<3>> gap;
  gap.emplace_back(AFSM::Line_segment<3>(Vec3(0, 0, 0), Vec3(1, 0, 0)));
  gap.emplace_back(AFSM::Line_segment<3>(Vec3(1, 0.1, 0), Vec3(2, 0, 0)));
  CHECK_THROWS_WITH(AFSM::Composite_curve<3>(gap), Catch::Contains("piece 1"));
}
