// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Anisotropic metrics: their algebra, a size specification with stretching directions, and the
// curvature limit that lets a tube far thinner than the size be meshed closed.

#include "test_support.h"

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Surface_metric.h>

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Traits = AFSM::Native_brep_traits_3<>;
using AFSM::Vec2;
using AFSM::Vec3;

namespace {

// A size with different targets along x, y and z everywhere.
struct Axis_stretched_size {
  using FT = double;
  using Point_3 = K::Point_3;
  double hx, hy, hz;
  double spacing(const Point_3&) const { return std::min({hx, hy, hz}); }
  double min_spacing() const { return std::min({hx, hy, hz}); }
  Eigen::Matrix3d metric(const Point_3&) const {
    return Eigen::Vector3d(1 / (hx * hx), 1 / (hy * hy), 1 / (hz * hz)).asDiagonal();
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

} // namespace

TEST_CASE("metric algebra: intersection, stretch limit, curvature, lift and pull-back",
          "[metric]") {
  using M2 = Eigen::Matrix2d;
  const M2 a = Eigen::Vector2d(1, 4).asDiagonal(), b = Eigen::Vector2d(9, 1).asDiagonal();
  // The finer of both in each direction.
  CHECK(AFSM::internal::metric_intersection(a, b).isApprox(
      Eigen::Vector2d(9, 4).asDiagonal().toDenseMatrix()));
  CHECK(AFSM::internal::metric_intersection(a, M2(M2::Zero())).isApprox(a));
  // Lengths may differ by at most 2 between the directions: the coarse one is refined.
  const M2 g = M2::Identity();
  const M2 l = AFSM::internal::limit_stretch(Eigen::Vector2d(100, 1).asDiagonal(), g, 2);
  CHECK(l(0, 0) == Approx(100));
  CHECK(l(1, 1) == Approx(25));
  // A cylinder of radius 0.5 (u the angle, v the height): curvature 2 around, 0 along.
  AFSM::Surface_derivatives e;
  const double r = 0.5, u = 0.3;
  e.point = Vec3(r * std::cos(u), r * std::sin(u), 0);
  e.du = Vec3(-r * std::sin(u), r * std::cos(u), 0);
  e.dv = Vec3(0, 0, 1);
  e.duu = Vec3(-r * std::cos(u), -r * std::sin(u), 0);
  e.duv = e.dvv = Vec3::Zero();
  M2 gc;
  gc << r * r, 0, 0, 1;
  double k = 0;
  const M2 c = AFSM::internal::curvature_metric(e, gc, 0.5, 1e9, k, 1e9);
  CHECK(k == Approx(2));
  // One target length per 0.5 rad around: 0.25 of arc, i.e. 0.5 of u.
  CHECK(c(0, 0) == Approx(1 / (0.5 * 0.5)));
  CHECK(c(1, 1) == Approx(0).margin(1e-12));
  // Clamped curvature: the cylinder turns away from its normal Su x Sv (outwards), so only the
  // bound of the curvatures turning that way applies.
  AFSM::internal::curvature_metric(e, gc, 0.5, 1.0, k, 1e9);
  CHECK(k == Approx(1));
  AFSM::internal::curvature_metric(e, gc, 0.5, 1e9, k, 1.0);
  CHECK(k == Approx(2));
  // Lifting to 3D and pulling back gives the parameter-space metric again.
  const M2 m = Eigen::Vector2d(3, 7).asDiagonal();
  const Eigen::Matrix3d t = AFSM::internal::lift_metric(m, gc, e.du, e.dv);
  CHECK(AFSM::internal::pull_back(t, e.du, e.dv).isApprox(m));
}

TEST_CASE("a size with stretching directions gives triangles of that ratio and direction",
          "[metric][sizing]") {
  // The top face of a flat box, 0.4 along x and 0.1 along y.
  const AFSM::Brep_3 b = AFSM::make_box(Vec3(0, 0, 0), Vec3(4, 2, 0.5));
  const Traits t(b);
  const Axis_stretched_size size{0.4, 0.1, 0.4};
  Mesh m;
  const auto r = CGAL::advancing_front_surface_mesh(t, size, m);
  REQUIRE(r.is_success());
  CHECK(CGAL::is_closed(m));
  CHECK_FALSE(PMP::does_self_intersect(m));
  std::vector<double> ratio, angle;
  for (auto f : m.faces()) {
    std::vector<Vec3> p;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      p.push_back(Vec3(m.point(v).x(), m.point(v).y(), m.point(v).z()));
    if (std::abs(p[0].z() - 0.5) > 1e-9 || std::abs(p[1].z() - 0.5) > 1e-9 ||
        std::abs(p[2].z() - 0.5) > 1e-9)
      continue; // the top face only
    // The principal axes of the triangle's vertex spread: direction and elongation.
    const Vec3 c = (p[0] + p[1] + p[2]) / 3;
    Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
    for (const Vec3& q : p) {
      const Vec2 d(q.x() - c.x(), q.y() - c.y());
      s += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(s);
    ratio.push_back(std::sqrt(es.eigenvalues()(1) / es.eigenvalues()(0)));
    const Vec2 major = es.eigenvectors().col(1);
    angle.push_back(std::acos(std::min(1.0, std::abs(major.x()))) * 180 / AFSM::internal::pi);
  }
  REQUIRE(ratio.size() > 100);
  // An equilateral triangle in the metric has a spread ratio equal to the stretch, 4.
  CHECK(median(ratio) == Approx(4).epsilon(0.2));
  CHECK(median(angle) < 10);
}

TEST_CASE("a tube far thinner than the size is meshed closed, along its axis", "[metric][mesher]") {
  // Circumference 0.31 at size 0.5: the elements across follow the curvature (36 degrees
  // each), the ones along it stay longer, within a stretch of 1.5.
  const AFSM::Brep_3 b = AFSM::make_cylinder(0.05, 2);
  const Traits t(b);
  Mesh m;
  const auto r = CGAL::advancing_front_surface_mesh(t, 0.5, m);
  REQUIRE(r.is_success());
  CHECK(CGAL::is_closed(m));
  CHECK(PMP::is_outward_oriented(m));
  CHECK_FALSE(PMP::does_self_intersect(m));
  CHECK(r.faces[0].anisotropic_sides > 0);
  // No triangle cuts through the inside: on the wall, none spans more than 120 degrees around
  // the axis (each corner within 60 degrees of its normal, the first level's rule).
  for (auto f : m.faces()) {
    std::vector<double> angle;
    double z = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      angle.push_back(std::atan2(m.point(v).y(), m.point(v).x()));
      z += m.point(v).z() / 3;
    }
    if (!(z > 1e-9 && z < 2 - 1e-9))
      continue;
    std::sort(angle.begin(), angle.end());
    const double two_pi = 2 * 3.14159265358979323846;
    double gap = angle.front() + two_pi - angle.back();
    for (std::size_t i = 1; i < angle.size(); ++i)
      gap = std::max(gap, angle[i] - angle[i - 1]);
    CHECK((two_pi - gap) * 180 / 3.14159265358979323846 <= 120);
  }
  // Ten around, and along the axis about 1.5 times as long (0.047) as across.
  CHECK(m.number_of_faces() < 2 * 10 * (2 / 0.05) + 200);
}
