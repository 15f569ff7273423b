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

template <int D>
bool is_finite(const Vec<D>& v) {
  return v.allFinite();
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
