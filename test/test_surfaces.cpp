// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The native surfaces: derivatives, normals, projection (with and without a hint, near seams
// and poles).

#include "test_support.h"

#include <CGAL/Advancing_front_surface_mesher/Geometry/Surface.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

using namespace afsm_test;
using AFSM::Frame;
using AFSM::Surface;
using AFSM::Vec2;
using AFSM::Vec3;
constexpr double pi = AFSM::internal::pi;

namespace {

const Frame tilted(Vec3(0.5, -1, 2), Vec3(1, 2, 2), Vec3(1, 0, 0));

AFSM::Nurbs_surface bicubic() {
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 6; ++j) {
      pts.emplace_back(i, 0.8 * j, 0.5 * std::sin(1.1 * i) * std::cos(0.9 * j));
      w.push_back(1.0 + 0.3 * ((i + 2 * j) % 3));
    }
  return AFSM::Nurbs_surface(3, {0, 0, 0, 0, 0.3, 1, 1, 1, 1}, 3,
                             {0, 0, 0, 0, 0.5, 0.6, 2, 2, 2, 2}, 5, 6, pts, w);
}

AFSM::Ferguson_patch ferguson() {
  std::array<std::array<AFSM::Ferguson_patch::Corner, 2>, 2> c;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      c[i][j] = {Vec3(2.0 * i, 1.5 * j, 0.3 * i * j), Vec3(2, 0.2 * j, 0.5 - i),
                 Vec3(0.1 * i, 1.5, 0.4 * j), Vec3(0.2, -0.1, 0.3)};
  return AFSM::Ferguson_patch(c);
}

struct Sample {
  std::string name;
  Surface surface;
  AFSM::Parameter_box box; // where to sample
  double max_offset;       // below the smallest radius of curvature
};

std::vector<Sample> samples() {
  std::vector<Sample> s;
  s.push_back({"plane", AFSM::Plane(tilted), {{-2, 2}, {-2, 2}}, 1.0});
  s.push_back({"cylinder", AFSM::Cylinder(tilted, 1.5), {{0, 2 * pi}, {-2, 2}}, 0.5});
  s.push_back({"cone", AFSM::Cone(tilted, 1.0, 0.4), {{0, 2 * pi}, {-1, 2}}, 0.2});
  s.push_back({"sphere", AFSM::Sphere(tilted, 2.0), {{0, 2 * pi}, {-1.4, 1.4}}, 0.5});
  s.push_back({"torus", AFSM::Torus(tilted, 3.0, 1.0), {{0, 2 * pi}, {0, 2 * pi}}, 0.3});
  std::vector<Vec3> bz;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j)
      bz.emplace_back(i, j, 0.3 * ((i * j) % 2));
  s.push_back({"bezier",
               AFSM::Bezier_surface(3, 4, bz, {1, 2, 1, 1, 0.5, 1, 1, 1, 1, 3, 1, 1}),
               {{0, 1}, {0, 1}},
               0.05});
  s.push_back({"nurbs", bicubic(), {{0, 1}, {0, 2}}, 0.05});
  s.push_back({"ferguson", ferguson(), {{0, 1}, {0, 1}}, 0.05});
  return s;
}

Vec2 random_uv(Random& r, const AFSM::Parameter_box& b, double margin = 0.02) {
  const double mu = margin * b.u.length(), mv = margin * b.v.length();
  return Vec2(r.uniform(b.u.min + mu, b.u.max - mu), r.uniform(b.v.min + mv, b.v.max - mv));
}

} // namespace

TEST_CASE("surface derivatives agree with finite differences", "[surface]") {
  for (const auto& s : samples()) {
    INFO(s.name);
    Random rnd;
    const double h = 1e-5;
    for (int k = 0; k < 40; ++k) {
      const Vec2 uv = random_uv(rnd, s.box);
      if (s.name == "nurbs" && (std::abs(uv.x() - 0.3) < 1e-3 || std::abs(uv.y() - 0.5) < 1e-3 ||
                                std::abs(uv.y() - 0.6) < 1e-3))
        continue; // second derivatives jump at knots
      const auto e = AFSM::evaluate(s.surface, uv, 2);
      auto at = [&](double du, double dv) {
        return AFSM::evaluate(s.surface, uv + Vec2(du, dv), 1);
      };
      const Vec3 du =
          (AFSM::point(s.surface, uv + Vec2(h, 0)) - AFSM::point(s.surface, uv - Vec2(h, 0))) /
          (2 * h);
      const Vec3 dv =
          (AFSM::point(s.surface, uv + Vec2(0, h)) - AFSM::point(s.surface, uv - Vec2(0, h))) /
          (2 * h);
      const Vec3 duu = (at(h, 0).du - at(-h, 0).du) / (2 * h);
      const Vec3 duv = (at(0, h).du - at(0, -h).du) / (2 * h);
      const Vec3 dvu = (at(h, 0).dv - at(-h, 0).dv) / (2 * h);
      const Vec3 dvv = (at(0, h).dv - at(0, -h).dv) / (2 * h);
      const double scale = 1 + e.du.norm() + e.dv.norm();
      CHECK((du - e.du).norm() <= 1e-6 * scale);
      CHECK((dv - e.dv).norm() <= 1e-6 * scale);
      CHECK((duu - e.duu).norm() <= 1e-5 * scale);
      CHECK((duv - e.duv).norm() <= 1e-5 * scale);
      CHECK((dvu - e.duv).norm() <= 1e-5 * scale);
      CHECK((dvv - e.dvv).norm() <= 1e-5 * scale);
    }
  }
}

TEST_CASE("surface normals are unit and follow Su x Sv", "[surface]") {
  for (const auto& s : samples()) {
    INFO(s.name);
    Random rnd(3);
    for (int k = 0; k < 40; ++k) {
      const Vec2 uv = random_uv(rnd, s.box);
      const auto e = AFSM::evaluate(s.surface, uv, 1);
      const Vec3 n = AFSM::normal(s.surface, uv);
      CHECK(n.norm() == Approx(1.0).epsilon(1e-12));
      CHECK(n.dot(e.du.cross(e.dv).normalized()) == Approx(1.0).epsilon(1e-9));
    }
  }
}

TEST_CASE("normals at singular points are the limit normals", "[surface][pole]") {
  const AFSM::Sphere sphere(tilted, 2.0);
  CHECK((sphere.normal(Vec2(1.0, pi / 2)) - tilted.z).norm() < 1e-12);
  CHECK((sphere.normal(Vec2(4.0, -pi / 2)) + tilted.z).norm() < 1e-12);
  const AFSM::Cone cone(tilted, 1.0, 0.4);
  const Vec2 apex(0.7, cone.apex_v());
  CHECK((cone.normal(apex) - cone.normal(Vec2(0.7, cone.apex_v() + 0.5))).norm() < 1e-12);
  // A NURBS patch whose edge v = 0 collapses to one point (a pole of a free-form surface).
  std::vector<Vec3> pts;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      pts.push_back(j == 0 ? Vec3(0, 0, 1)
                           : Vec3(j * std::cos(i * 0.6), j * std::sin(i * 0.6), 1 - 0.2 * j * j));
  const AFSM::Bezier_surface fan(3, 3, pts);
  const Vec3 at_pole = fan.normal(Vec2(0.5, 0.0));
  const Vec3 near_pole = fan.normal(Vec2(0.5, 1e-4));
  CHECK(at_pole.norm() == Approx(1.0));
  CHECK(at_pole.dot(near_pole) > 0.999);
}

TEST_CASE("surface projection recovers points moved along the normal", "[surface][projection]") {
  for (const auto& s : samples()) {
    INFO(s.name);
    Random rnd(11);
    for (int k = 0; k < 60; ++k) {
      const Vec2 uv = random_uv(rnd, s.box, 0.05);
      const double d = rnd.uniform(-s.max_offset, s.max_offset);
      const Vec3 foot = AFSM::point(s.surface, uv);
      const Vec3 p = foot + d * AFSM::normal(s.surface, uv);
      for (bool with_hint : {false, true}) {
        INFO("hint " << with_hint);
        const auto r =
            with_hint
                ? AFSM::project(s.surface, p,
                                Vec2(uv + Vec2(0.01 * s.box.u.length(), -0.01 * s.box.v.length())))
                : AFSM::project(s.surface, p);
        REQUIRE(r.success);
        CHECK(r.distance == Approx(std::abs(d)).margin(1e-9));
        CHECK((r.point - foot).norm() <= 1e-7);
        CHECK((AFSM::point(s.surface, r.uv) - r.point).norm() <= 1e-12 * (1 + r.point.norm()));
      }
    }
  }
}

TEST_CASE("free-form projection is the nearest point, also off the patch",
          "[surface][projection]") {
  for (const auto& s : samples()) {
    if (s.name != "bezier" && s.name != "nurbs" && s.name != "ferguson")
      continue;
    INFO(s.name);
    const AFSM::Parameter_box b = AFSM::bounds(s.surface);
    std::vector<Vec3> grid;
    const int n = 400;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        grid.push_back(AFSM::point(
            s.surface, Vec2(b.u.min + b.u.length() * i / n, b.v.min + b.v.length() * j / n)));
    Random rnd(5);
    for (int k = 0; k < 30; ++k) {
      // Points anywhere around the patch, many with their nearest point on its boundary.
      const Vec3 p =
          AFSM::point(s.surface, random_uv(rnd, b, 0.0)) + rnd.uniform(0, 1.5) * rnd.unit_vector();
      double brute = std::numeric_limits<double>::infinity();
      for (const Vec3& q : grid)
        brute = std::min(brute, (q - p).norm());
      const auto r = AFSM::project(s.surface, p);
      REQUIRE(r.success);
      CHECK(r.distance <= brute + 1e-9);
      CHECK(b.u.contains(r.uv.x()));
      CHECK(b.v.contains(r.uv.y()));
    }
  }
}

TEST_CASE("projection near seams follows the hint's period", "[surface][projection][seam]") {
  const AFSM::Cylinder cyl(tilted, 1.0);
  const Vec3 p = cyl.point(Vec2(-1e-3, 0.5)) * 1.0;
  CHECK(cyl.project(p).uv.x() == Approx(2 * pi - 1e-3));
  CHECK(cyl.project(p, Vec2(0.0, 0.5)).uv.x() == Approx(-1e-3));
  CHECK(cyl.project(p, Vec2(2 * pi, 0.5)).uv.x() == Approx(2 * pi - 1e-3));
  const AFSM::Torus torus(tilted, 3.0, 1.0);
  const Vec3 q = torus.point(Vec2(1e-4, 2 * pi - 1e-4));
  const auto r = torus.project(q, Vec2(2 * pi, 0.0));
  CHECK(r.uv.x() == Approx(2 * pi + 1e-4));
  CHECK(r.uv.y() == Approx(-1e-4));
}

TEST_CASE("projection near poles keeps the hint's longitude", "[surface][projection][pole]") {
  const AFSM::Sphere sphere(tilted, 2.0);
  const Vec3 pole = sphere.point(Vec2(0, pi / 2));
  const auto r = sphere.project(pole + 0.1 * tilted.z, Vec2(2.5, 1.5));
  REQUIRE(r.success);
  CHECK(r.uv.x() == Approx(2.5));
  CHECK(r.uv.y() == Approx(pi / 2));
  CHECK(r.distance == Approx(0.1));
  const Vec3 near = sphere.point(Vec2(1.0, pi / 2 - 1e-6)) * 1.0;
  const auto rn = sphere.project(near, Vec2(1.0, 1.5));
  CHECK(rn.uv.x() == Approx(1.0).margin(1e-6));
  CHECK(rn.distance == Approx(0).margin(1e-12));
}

TEST_CASE("surface projection reports failure instead of a point", "[surface][projection]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& s : samples()) {
    INFO(s.name);
    CHECK_FALSE(AFSM::project(s.surface, Vec3(0, nan, 0)).success);
    CHECK_FALSE(AFSM::project(s.surface, Vec3(0, nan, 0), Vec2(0.5, 0.5)).success);
  }
}

TEST_CASE("malformed surfaces are rejected with a reason", "[surface]") {
  CHECK_THROWS_WITH(AFSM::Cylinder(tilted, -1), Catch::Contains("radius"));
  CHECK_THROWS_WITH(AFSM::Torus(tilted, 1, 2), Catch::Contains("major > minor"));
  CHECK_THROWS_WITH(AFSM::Cone(tilted, 1, 2), Catch::Contains("semi-angle"));
  CHECK_THROWS_WITH(Frame(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitX()), Catch::Contains("parallel"));
  CHECK_THROWS_WITH(AFSM::Nurbs_surface(1, {0, 0, 1, 1}, 1, {0, 0, 1, 1}, 2, 2, {Vec3::Zero()}),
                    Catch::Contains("control points for a 2 x 2 grid"));
}
