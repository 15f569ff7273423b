// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_SURFACE_METRIC_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_SURFACE_METRIC_H

// The metric of the size specification pulled back to a face's parameter space, limited by the
// surface's curvature, and pushed forward again to 3D for the distances the triangulator
// measures. A metric M says which vectors have the target length: those with v^T M v == 1.

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The largest angle the surface normal may turn through along one element side, across the
/// direction of strongest curvature: as on curves, ten elements around a full cylinder, so that a
/// tube thinner than the size is still a closed prism whose triangles face outwards.
constexpr double max_surface_angle = 2 * 3.14159265358979323846 / 10;
/// The turning within one target length (radians, about 57 degrees) beyond which an isotropic
/// size gives way to the curvature. At 90 degrees the chords of a thin-walled tube, meshed at
/// a size that varies about the trigger, cut through the other wall (a chord turning by 90
/// degrees sinks 0.29 radii below the surface).
constexpr double curvature_trigger = 1.0;
/// How much smaller than the specified size the curvature may make it. At 10 a rod or bore of
/// radius a fifteenth of the size has four sides around: a square prism whose fronts stall and
/// whose triangles cut the walls next to it (a 1012-face assembly at its 20 k size: 53 faces
/// closed by the fallback and 85 s of intersection repair; at 16, six sides, 6 s of repair).
constexpr double max_curvature_stretch = 16;
/// On a face that closes around (a tube, a bore: periodic, its parameter range the whole
/// period), the most a side may turn through whatever max_curvature_stretch allows: six sides
/// around. A bore of a thirtieth of the size had three, a prism of slivers whose front stalled.
constexpr double max_closed_side_angle = 3.14159265358979323846 / 3;
/// How much longer than across the curvature an element may be along it, when the size
/// specification is isotropic and only the curvature asks for a smaller size: at 1.5 a stretched
/// equilateral triangle keeps gamma 0.90 (0.74 at 2, whose strips of bores and holes at a
/// uniform size were the worst percent of the models' triangles); at 10 it is a sliver of gamma
/// 0.12 on every small fillet (4.6 % of a B-spline model's triangles below 0.3).
constexpr double default_curvature_aspect = 1.5;

/// A metric at one point of a face: in parameter space (2 x 2) and in 3D space (3 x 3, exact on
/// the tangent plane, the finest tangent size along the normal).
struct Local_metric {
  Eigen::Matrix2d uv;
  Eigen::Matrix3d xyz;
  bool anisotropic; ///< differs from G / h^2 for a scalar h
};

/// The metric that is at least as fine as both `a` and `b` in every direction and no finer
/// (simultaneous reduction; `a` positive definite, `b` positive semi-definite), in 2D or 3D.
template <int N>
Eigen::Matrix<double, N, N> metric_intersection(const Eigen::Matrix<double, N, N>& a,
                                                const Eigen::Matrix<double, N, N>& b) {
  using M = Eigen::Matrix<double, N, N>;
  const Eigen::GeneralizedSelfAdjointEigenSolver<M> es(b, a);
  if (es.info() != Eigen::Success)
    return a;
  // V^T a V = I and V^T b V = diag(lambda): in the basis V, a is the identity.
  const M vi = es.eigenvectors().inverse();
  const Eigen::Matrix<double, N, 1> l = es.eigenvalues().cwiseMax(1.0);
  return vi.transpose() * l.asDiagonal() * vi;
}

/// The first fundamental form G.
inline Eigen::Matrix2d first_fundamental_form(const Surface_derivatives& e) {
  Eigen::Matrix2d g;
  g << e.du.dot(e.du), e.du.dot(e.dv), e.du.dot(e.dv), e.dv.dot(e.dv);
  return g;
}

/// The second fundamental form, against the unit normal Su x Sv.
inline Eigen::Matrix2d second_fundamental_form(const Surface_derivatives& e) {
  const Vec3 n = e.du.cross(e.dv).normalized();
  Eigen::Matrix2d second;
  second << e.duu.dot(n), e.duv.dot(n), e.duv.dot(n), e.dvv.dot(n);
  return second;
}

/// The curvature metric in parameter space: along each principal direction, one target length
/// per `angle` of turning (zero where the surface is flat). Curvatures are clamped to
/// `max_curvature` (a cone's grows without bound towards its apex), those turning towards the
/// normal Su x Sv to `max_toward_normal`, but never below the fractions `kept` and
/// `kept_toward_normal` of themselves; the largest one followed is returned in `curvature`.
inline Eigen::Matrix2d curvature_metric(const Surface_derivatives& e, const Eigen::Matrix2d& g,
                                        double angle, double max_curvature, double& curvature,
                                        double max_toward_normal, double kept = 0,
                                        double kept_toward_normal = 0) {
  const Eigen::Matrix2d second = second_fundamental_form(e);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(second, g);
  curvature = 0;
  if (es.info() != Eigen::Success || !second.allFinite())
    return Eigen::Matrix2d::Zero();
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 2; ++i) {
    // x^T G x = 1: the covector of a unit principal direction is G x.
    const Eigen::Vector2d w = g * es.eigenvectors().col(i);
    const double signed_k = es.eigenvalues()(i);
    // Followed up to the limit, and at least the fraction `kept` of it beyond.
    const double k =
        std::max(std::min(std::abs(signed_k), signed_k > 0 ? max_toward_normal : max_curvature),
                 std::abs(signed_k) * (signed_k > 0 ? kept_toward_normal : kept));
    curvature = std::max(curvature, k);
    m += (k / angle) * (k / angle) * w * w.transpose();
  }
  return m;
}

/// An upper bound of the principal curvatures' magnitude, without solving for them:
/// k1^2 + k2^2 = trace(S^2) for the shape operator S = G^-1 II.
inline double curvature_bound(const Surface_derivatives& e, const Eigen::Matrix2d& g) {
  const Eigen::Matrix2d second = second_fundamental_form(e);
  const Eigen::Matrix2d s = g.inverse() * second;
  return std::sqrt(std::max((s * s).trace(), 0.0));
}

/// Raises the smaller eigenvalue of `m` (relative to `g`) so that lengths differ by at most
/// `stretch` between the principal directions.
inline Eigen::Matrix2d limit_stretch(const Eigen::Matrix2d& m, const Eigen::Matrix2d& g,
                                     double stretch) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(m, g);
  if (es.info() != Eigen::Success)
    return m;
  Eigen::Vector2d l = es.eigenvalues();
  l(0) = std::max(l(0), l(1) / (stretch * stretch));
  // m = G Y diag(l) Y^T G with Y^T G Y = I.
  const Eigen::Matrix2d gy = g * es.eigenvectors();
  return gy * l.asDiagonal() * gy.transpose();
}

/// The 3D metric of a parameter-space metric `m`: on the tangent plane, the length of J w is
/// that of w; along the normal, the finest tangent length.
inline Eigen::Matrix3d lift_metric(const Eigen::Matrix2d& m, const Eigen::Matrix2d& g,
                                   const Vec3& du, const Vec3& dv) {
  Eigen::Matrix<double, 3, 2> j;
  j.col(0) = du;
  j.col(1) = dv;
  const Eigen::Matrix2d gi = g.inverse();
  const Eigen::Matrix<double, 3, 2> p = j * gi; // the pseudo-inverse's transpose
  const Vec3 n = du.cross(dv).normalized();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(m, g);
  const double finest = es.info() == Eigen::Success ? es.eigenvalues()(1) : m.trace() / g.trace();
  return p * m * p.transpose() + finest * n * n.transpose();
}

/// The parameter-space metric of a 3D metric `t` at a point with first derivatives du, dv.
inline Eigen::Matrix2d pull_back(const Eigen::Matrix3d& t, const Vec3& du, const Vec3& dv) {
  Eigen::Matrix<double, 3, 2> j;
  j.col(0) = du;
  j.col(1) = dv;
  return j.transpose() * t * j;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
