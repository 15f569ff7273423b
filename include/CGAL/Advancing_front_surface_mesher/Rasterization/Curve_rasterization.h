// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_RASTERIZATION_CURVE_RASTERIZATION_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_RASTERIZATION_CURVE_RASTERIZATION_H

// The rasterization of a CAD curve (paper section 6.1): consecutive segments no shorter than
// Lmin and shorter than Lmax, whose end tangents turn by at most alpha_max when they are longer
// than Lmin; each segment, taken as a straight line, gives a raster box holding its length.

#include <CGAL/Advancing_front_surface_mesher/Geometry/Types.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Curve_discretizer.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// The three sampling parameters of the rasterization.
struct Rasterization_parameters {
  double min_length; ///< Lmin: no segment shorter (but the last of a curve shorter than 2 Lmin)
  double max_length; ///< Lmax: every segment no longer
  double max_angle;  ///< alpha_max, radians, between a segment's end tangents (above Lmin)

  void check() const {
    if (!(min_length > 0) || !std::isfinite(min_length))
      throw std::invalid_argument("rasterization: Lmin must be a positive number");
    if (!(max_length >= min_length) || !std::isfinite(max_length))
      throw std::invalid_argument(
          "rasterization: Lmax must be at least Lmin, got Lmin = " + std::to_string(min_length) +
          ", Lmax = " + std::to_string(max_length));
    if (!(max_angle > 0) || !std::isfinite(max_angle))
      throw std::invalid_argument("rasterization: alpha_max must be a positive angle");
  }
};

/// A straight piece of a rasterized curve: its parameters and ends, its arc length (the sample
/// length), and its raster box.
struct Raster_segment {
  double t0, t1;
  Vec3 a, b;
  double length;
  CGAL::Bbox_3 box;
};

namespace internal {

template <class Traits>
Vec3 unit_tangent(const Traits& tr, typename Traits::Edge_index e, double t) {
  const auto ev = tr.evaluate(e, t, 1);
  const Vec3 d(CGAL::to_double(ev.d1.x()), CGAL::to_double(ev.d1.y()), CGAL::to_double(ev.d1.z()));
  const double n = d.norm();
  return n > 0 ? Vec3(d / n) : d;
}

inline double turning(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

} // namespace internal

/// Splits edge `e` of `tr` by the sampling criteria of `p`.
template <class Traits>
std::vector<Raster_segment> rasterize_curve(const Traits& tr, typename Traits::Edge_index e,
                                            const Rasterization_parameters& p) {
  p.check();
  std::vector<Raster_segment> out;
  if (tr.is_degenerate(e))
    return out;
  const auto range = tr.parameter_range(e);
  const double t_begin = CGAL::to_double(range.first), t_end = CGAL::to_double(range.second);
  const double total = CGAL::to_double(tr.arc_length(e, range.first, range.second));
  auto at = [&](double s) {
    return s >= total ? t_end : CGAL::to_double(tr.parameter_at_arc_length(e, t_begin, s));
  };
  double s0 = 0, t0 = t_begin;
  while (s0 < total) {
    const Vec3 tan0 = internal::unit_tangent(tr, e, t0);
    // The slack absorbs the bisection's resolution, so that a circle of whole segments ends in
    // one piece rather than a sliver.
    auto fits = [&](double s) {
      return s - s0 <= p.min_length ||
             internal::turning(tan0, internal::unit_tangent(tr, e, at(s))) <=
                 p.max_angle * (1 + 1e-7);
    };
    double s1 = std::min(total, s0 + p.max_length);
    if (!fits(s1)) {
      // The longest piece whose end tangent is within alpha_max, by bisection above Lmin.
      double lo = std::min(total, s0 + p.min_length), hi = s1;
      for (int it = 0; it < 50 && hi - lo > 1e-9 * total; ++it) {
        const double mid = 0.5 * (lo + hi);
        (fits(mid) ? lo : hi) = mid;
      }
      s1 = lo;
    }
    // No piece left shorter than Lmin: the rest is shared with this one, or joins it.
    if (total - s1 > 0 && total - s1 < p.min_length)
      s1 = total - s0 <= p.max_length && total - s0 < 2 * p.min_length
               ? total
               : std::max(s0 + p.min_length, total - p.min_length);
    const double t1 = at(s1);
    Raster_segment r;
    r.t0 = t0;
    r.t1 = t1;
    r.a = internal::to_vec3(tr.point(e, t0));
    r.b = internal::to_vec3(tr.point(e, t1));
    r.length = s1 - s0;
    r.box = CGAL::Bbox_3(std::min(r.a.x(), r.b.x()), std::min(r.a.y(), r.b.y()),
                         std::min(r.a.z(), r.b.z()), std::max(r.a.x(), r.b.x()),
                         std::max(r.a.y(), r.b.y()), std::max(r.a.z(), r.b.z()));
    out.push_back(r);
    s0 = s1;
    t0 = t1;
  }
  return out;
}

/// The raster segments of every edge of `tr`, edge by edge in id order.
template <class Traits>
std::vector<Raster_segment> rasterize_curves(const Traits& tr, const Rasterization_parameters& p) {
  std::vector<Raster_segment> out;
  for (auto e : tr.edges()) {
    const std::vector<Raster_segment> r = rasterize_curve(tr, e, p);
    out.insert(out.end(), r.begin(), r.end());
  }
  return out;
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
