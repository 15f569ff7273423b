// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_TRIANGLE_QUALITY_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_TRIANGLE_QUALITY_H

// The predicates and shape measures every per-face step judges triangles by: one definition
// each, so that the triangulator, the hole closer and the enhancer accept the same triangles.

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Surface_metric.h>
#include <CGAL/Advancing_front_surface_mesher/Types.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Face_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>

#include <Eigen/Dense>

#include <cmath>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// Whether a, b, c turn left in the parameter plane (exact).
inline bool left_turn(const Vec2& a, const Vec2& b, const Vec2& c) {
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  return CGAL::orientation(Point(a.x(), a.y()), Point(b.x(), b.y()), Point(c.x(), c.y())) ==
         CGAL::LEFT_TURN;
}

/// 3D shape quality 2 r_in / R_circ = 16 A^2 / (a b c (a + b + c)): 1 equilateral, 0 degenerate.
inline double gamma_quality(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  const double area2 = (b - a).cross(c - a).squaredNorm() / 4;
  const double den = la * lb * lc * (la + lb + lc);
  return den > 0 ? 16 * area2 / den : 0.0;
}

/// The best quality of a triangle with an angle `theta` (radians, at most 60 degrees): that
/// of the isosceles one, sin^2 theta / ((1 + sin theta/2) sin theta/2).
inline double best_quality_with_angle(double theta) {
  const double h = std::sin(theta / 2), s = std::sin(theta);
  return h > 0 ? s * s / ((1 + h) * h) : 0.0;
}

/// The gamma of an isosceles triangle whose height is `rho` times its base.
inline double isosceles_quality(double rho) {
  return best_quality_with_angle(2 * std::atan(0.5 / rho));
}

/// The angle at a of the triangle (a, b, c), in radians.
inline double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

/// The shape quality in the metric `m` (symmetric positive definite): that of the triangle
/// mapped to the space where `m` is the identity.
inline double mapped_quality(const Vec3& a, const Vec3& b, const Vec3& c,
                             const Eigen::Matrix3d& m) {
  const Eigen::Matrix3d u = Eigen::LLT<Eigen::Matrix3d>(m).matrixU();
  return gamma_quality(u * a, u * b, u * c);
}

/// The shape quality measured in a local metric (the plain 3D quality for an isotropic one).
inline double metric_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Local_metric& lm) {
  return lm.anisotropic ? mapped_quality(a, b, c, lm.xyz) : gamma_quality(a, b, c);
}

/// The distance from `x` to the segment [p, q] in 3D (CGAL's).
inline double point_segment_distance(const Vec3& x, const Vec3& p, const Vec3& q) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const K::Point_3 a(p.x(), p.y(), p.z()), b(q.x(), q.y(), q.z());
  return std::sqrt(CGAL::squared_distance(K::Point_3(x.x(), x.y(), x.z()), K::Segment_3(a, b)));
}

/// The distance between the segments [p0, p1] and [q0, q1] in 3D (CGAL's).
inline double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto point = [](const Vec3& v) { return K::Point_3(v.x(), v.y(), v.z()); };
  return std::sqrt(CGAL::squared_distance(K::Segment_3(point(p0), point(p1)),
                                          K::Segment_3(point(q0), point(q1))));
}

/// Whether a node carries a surface normal (a pole's nodes do not).
inline bool has_normal(const Face_node& n) {
  return n.normal.squaredNorm() > 0.25;
}

/// Whether the triangle normal `nt` (not normalized) makes at least `min_cos` with the surface
/// normal at each corner that has one: a triangle across a thin cylinder has corners whose
/// normals cancel out while it cuts through the inside, which the corners' sum does not show.
inline bool faces_every_corner(const Vec3& nt, const Face_node& a, const Face_node& b,
                               const Face_node& c, double min_cos) {
  const double need = min_cos * nt.norm();
  for (const Face_node* n : {&a, &b, &c})
    if (has_normal(*n) && nt.dot(n->normal) < need)
      return false;
  return true;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
