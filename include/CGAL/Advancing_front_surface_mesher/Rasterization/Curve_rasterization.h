// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_RASTERIZATION_CURVE_RASTERIZATION_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_RASTERIZATION_CURVE_RASTERIZATION_H

// The rasterization of a CAD curve (paper section 6.1): consecutive segments no shorter than
// Lmin and shorter than Lmax, whose end tangents turn by at most alpha_max when they are longer
// than Lmin; each segment, taken as a straight line, gives a raster box holding its length.

#include <CGAL/Advancing_front_surface_mesher/Types.h>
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

namespace internal {

/// A piece of an arc split by the sampling criteria: arc lengths and parameters of its ends.
struct Arc_piece {
  double s0, s1, t0, t1;
};

/// Splits an arc of length `total` by the criteria of `p`. `parameter_at(t0, s0, s)` gives the
/// parameter at arc length s, knowing that t0 is at s0 <= s (so that the arc is measured from
/// the piece's start), `length(t0, t1)` the arc length between two parameters, `direction(t)`
/// the unit tangent. The end of a piece that turns too much is found by bisection on the
/// parameter, which needs tangents only; arc lengths are computed three times per piece.
template <class Parameter_at, class Length, class Direction>
std::vector<Arc_piece> split_arc(double total, double t_begin, double t_end,
                                 const Parameter_at& parameter_at, const Length& length,
                                 const Direction& direction, const Rasterization_parameters& p) {
  std::vector<Arc_piece> out;
  if (!(total > 0))
    return out;
  double s0 = 0, t0 = t_begin;
  auto at = [&](double s) { return s >= total ? t_end : parameter_at(t0, s0, s); };
  const double resolution = 1e-12 * std::abs(t_end - t_begin);
  while (s0 < total) {
    const Vec3 d0 = direction(t0);
    // The slack absorbs the bisection's resolution, so that a circle of whole segments ends in
    // one piece rather than a sliver.
    auto fits = [&](double t) { return turning(d0, direction(t)) <= p.max_angle * (1 + 1e-7); };
    double s1 = std::min(total, s0 + p.max_length);
    double t1 = at(s1);
    if (!fits(t1)) {
      // The longest piece whose end direction is within alpha_max, but at least Lmin.
      const double s_min = std::min(total, s0 + p.min_length);
      double lo = at(s_min), hi = t1;
      if (fits(lo)) {
        for (int it = 0; it < 80 && std::abs(hi - lo) > resolution; ++it) {
          const double mid = 0.5 * (lo + hi);
          (fits(mid) ? lo : hi) = mid;
        }
        t1 = lo;
        s1 = std::min(total, s0 + length(t0, lo));
      } else {
        t1 = lo;
        s1 = s_min;
      }
    }
    // No piece left shorter than Lmin: the rest is shared with this one, or joins it (as does
    // a rest within what bisection loses over the curve).
    const double rest = total - s1;
    if (rest > 0 && rest < p.min_length) {
      s1 = rest <= 0.01 * (s1 - s0) || (total - s0 <= p.max_length && total - s0 < 2 * p.min_length)
               ? total
               : std::max(s0 + p.min_length, total - p.min_length);
      t1 = at(s1);
    }
    out.push_back({s0, s1, t0, t1});
    s0 = s1;
    t0 = t1;
  }
  return out;
}

inline CGAL::Bbox_3 segment_box(const Vec3& a, const Vec3& b) {
  return CGAL::Bbox_3(std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::min(a.z(), b.z()),
                      std::max(a.x(), b.x()), std::max(a.y(), b.y()), std::max(a.z(), b.z()));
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
  const auto pieces = internal::split_arc(
      total, t_begin, t_end,
      [&](double t0, double s0, double s) {
        return CGAL::to_double(tr.parameter_at_arc_length(e, t0, s - s0));
      },
      [&](double t0, double t1) { return CGAL::to_double(tr.arc_length(e, t0, t1)); },
      [&](double t) { return internal::unit_tangent(tr, e, t); }, p);
  for (const internal::Arc_piece& q : pieces) {
    Raster_segment r;
    r.t0 = q.t0;
    r.t1 = q.t1;
    r.a = internal::to_vec3(tr.point(e, q.t0));
    r.b = internal::to_vec3(tr.point(e, q.t1));
    r.length = q.s1 - q.s0;
    r.box = internal::segment_box(r.a, r.b);
    out.push_back(r);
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
