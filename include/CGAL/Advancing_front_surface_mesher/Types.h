// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_TYPES_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_TYPES_H

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// Fixed-size coordinate vectors of the native geometry (parameter points are `Vec2`).
template <int D>
using Vec = Eigen::Matrix<double, D, 1>;
using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

/// A curve point with its first and second derivatives with respect to the curve parameter.
/// Derivatives that were not asked for are zero.
template <int D>
struct Curve_derivatives {
  Vec<D> point = Vec<D>::Zero();
  Vec<D> d1 = Vec<D>::Zero();
  Vec<D> d2 = Vec<D>::Zero();
};

/// A surface point with its partial derivatives; those that were not asked for are zero.
struct Surface_derivatives {
  Vec3 point = Vec3::Zero();
  Vec3 du = Vec3::Zero();
  Vec3 dv = Vec3::Zero();
  Vec3 duu = Vec3::Zero();
  Vec3 duv = Vec3::Zero();
  Vec3 dvv = Vec3::Zero();
};

/// A closed parameter interval; an unbounded side is an infinity.
struct Interval {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  double length() const { return max - min; }
  bool contains(double t) const { return t >= min && t <= max; }
  double clamp(double t) const { return t < min ? min : (t > max ? max : t); }
};

/// The parameter rectangle of a surface or of a face.
struct Parameter_box {
  Interval u, v;
};

/// The result of a projection onto a curve. `success` is false when no stationary point of the
/// distance was found; `parameter` and `point` then hold the best point seen, which callers must
/// not take for a foot point.
template <int D>
struct Curve_projection {
  bool success = false;
  double parameter = 0;
  Vec<D> point = Vec<D>::Zero();
  double distance = std::numeric_limits<double>::infinity();
};

/// The result of a projection onto a surface; see `Curve_projection` for `success`.
struct Surface_projection {
  bool success = false;
  Vec2 uv = Vec2::Zero();
  Vec3 point = Vec3::Zero();
  double distance = std::numeric_limits<double>::infinity();
};

namespace internal {

constexpr double pi = 3.14159265358979323846;
constexpr double two_pi = 2 * pi;

/// The representative of the periodic value `x` that is nearest to `ref`.
inline double wrap_near(double x, double ref, double period) {
  return x + period * std::round((ref - x) / period);
}

/// The representative of the periodic value `x` in [lo, lo + period).
inline double wrap_into(double x, double lo, double period) {
  double r = x - period * std::floor((x - lo) / period);
  return r >= lo + period ? r - period : r;
}

/// The distance between segments [p0, p1] and [q0, q1] in 3D.
inline double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-300 && e <= 1e-300)
    return r.norm();
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      s = den > 1e-300 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - (q0 + t * d2)).norm();
}

template <int D>
bool is_finite(const Vec<D>& v) {
  return v.allFinite();
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
