// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_CURVE_ALGORITHMS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_CURVE_ALGORITHMS_H

// Projection, arc length and arc-length inversion written once for every curve type. A curve
// type provides domain(), breakpoints() (span ends, where derivatives may jump) and
// evaluate(t, order).

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Newton_descent.h>
#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// Newton's method on f(t) = (C(t) - p) . C'(t) from `t`, kept inside the domain, with a
/// backtracking step so that the distance never grows. Success means a stationary point in the
/// interior, or a domain end where the distance grows inwards.
template <int D, class Curve>
Curve_projection<D> newton_project_on_curve(const Curve& c, const Vec<D>& p, double t) {
  const Interval dom = c.domain();
  Curve_projection<D> r;
  t = dom.clamp(t);
  Curve_derivatives<D> e = c.evaluate(t, 2);
  double dist2 = (e.point - p).squaredNorm();
  const double scale = 1.0 + p.norm();
  for (int it = 0; it < 50; ++it) {
    const Vec<D> diff = e.point - p;
    const double speed2 = e.d1.squaredNorm();
    const double f = diff.dot(e.d1);
    const double diffn = std::sqrt(dist2);
    const bool stationary =
        std::abs(f) <= 1e-12 * diffn * std::sqrt(speed2) + 1e-300 || diffn <= 1e-14 * scale;
    const bool at_min_end = t <= dom.min && f >= 0;
    const bool at_max_end = t >= dom.max && f <= 0;
    if (stationary || at_min_end || at_max_end) {
      r.success = true;
      break;
    }
    double fp = speed2 + diff.dot(e.d2);
    if (!(fp > 0.1 * speed2))
      fp = speed2; // Gauss-Newton keeps the step a descent direction
    if (!(fp > 0))
      break;
    const Descent d = descend(
        t, e, dist2, -f / fp, 30, p, [&](double x) { return dom.clamp(x); },
        [&](double x) { return c.evaluate(x, 2); },
        [&](double tn, const Curve_derivatives<D>&) {
          return std::abs(tn - t) * std::sqrt(speed2);
        },
        1e-15 * scale);
    if (d != Descent::improved) {
      r.success = true;
      break;
    }
  }
  r.parameter = t;
  r.point = e.point;
  r.distance = std::sqrt(dist2);
  if (!std::isfinite(r.distance))
    r.success = false;
  return r;
}

/// The nearest point over the whole curve: dense samples per span, then Newton from every
/// discrete local minimum of the samples, the best converged result kept.
template <int D, class Curve>
Curve_projection<D> global_project_on_curve(const Curve& c, const Vec<D>& p,
                                            int samples_per_span = 16) {
  const std::vector<double> b = c.breakpoints();
  std::vector<double> ts;
  std::vector<double> ds;
  for (std::size_t i = 0; i + 1 < b.size(); ++i)
    for (int k = 0; k < samples_per_span; ++k) {
      const double t = b[i] + (b[i + 1] - b[i]) * k / samples_per_span;
      ts.push_back(t);
    }
  ts.push_back(b.back());
  for (double t : ts)
    ds.push_back((c.evaluate(t, 0).point - p).squaredNorm());
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const bool left_ok = i == 0 || ds[i] <= ds[i - 1];
    const bool right_ok = i + 1 == ts.size() || ds[i] <= ds[i + 1];
    if (left_ok && right_ok)
      starts.push_back(i);
  }
  std::sort(starts.begin(), starts.end(), [&](std::size_t a, std::size_t b2) {
    return ds[a] < ds[b2] || (ds[a] == ds[b2] && a < b2);
  });
  if (starts.size() > 6)
    starts.resize(6);
  Curve_projection<D> best;
  for (std::size_t s : starts) {
    Curve_projection<D> r = newton_project_on_curve<D>(c, p, ts[s]);
    if (r.success && (!best.success || r.distance < best.distance))
      best = r;
    else if (!best.success && r.distance < best.distance)
      best = r;
  }
  return best;
}

/// With a hint: the foot point in the hint's basin (Newton from the hint), the global search
/// only when Newton fails. Without a hint: the nearest point of the whole curve.
template <int D, class Curve>
Curve_projection<D> project_on_curve(const Curve& c, const Vec<D>& p, std::optional<double> hint) {
  if (!p.allFinite())
    return {};
  if (hint && std::isfinite(*hint)) {
    Curve_projection<D> r = newton_project_on_curve<D>(c, p, *hint);
    if (r.success)
      return r;
  }
  return global_project_on_curve<D>(c, p);
}

/// Length of the curve between t0 and t1 (signed: negative when t1 < t0), by adaptive
/// Gauss-Kronrod quadrature on each span, so that kinks at knots do not slow convergence.
template <class Curve>
double arc_length(const Curve& c, double t0, double t1) {
  if (t1 < t0)
    return -arc_length(c, t1, t0);
  const std::vector<double> b = c.breakpoints();
  auto speed = [&c](double t) { return c.evaluate(t, 1).d1.norm(); };
  double total = 0;
  double a = t0;
  for (std::size_t i = 1; i <= b.size() && a < t1; ++i) {
    const double end = i < b.size() ? std::min(b[i], t1) : t1;
    if (end > a) {
      // Integrated over [0, 1]: Boost 1.74 compares an unscaled error estimate with a scaled
      // tolerance, which on short intervals refines to the maximum depth for nothing.
      const double w = end - a, a0 = a;
      auto unit = [&](double x) { return w * speed(a0 + w * x); };
      total +=
          boost::math::quadrature::gauss_kronrod<double, 15>::integrate(unit, 0.0, 1.0, 12, 1e-11);
      a = end;
    }
  }
  return total;
}

/// The parameter t with arc_length(c, t0, t) == s (s may be negative), by Newton's method kept
/// inside a bisection bracket; clamped to the domain when |s| exceeds the length available.
template <class Curve>
double parameter_at_arc_length(const Curve& c, double t0, double s) {
  const Interval dom = c.domain();
  if (s == 0)
    return t0;
  double lo = s > 0 ? t0 : dom.min, hi = s > 0 ? dom.max : t0;
  const double total = arc_length(c, lo, hi);
  const double target = s > 0 ? s : total + s; // measured from lo
  if (target >= total)
    return hi;
  if (target <= 0)
    return lo;
  double t = lo + (hi - lo) * target / total;
  double a = lo, la = 0; // bracket start and its length from lo
  double bnd = hi;
  double lt = arc_length(c, lo, t);
  for (int it = 0; it < 60; ++it) {
    const double g = lt - target;
    if (std::abs(g) <= 1e-12 * (1.0 + total))
      break;
    if (g < 0) {
      a = t;
      la = lt;
    } else {
      bnd = t;
    }
    const double speed = c.evaluate(t, 1).d1.norm();
    double tn = speed > 0 ? t - g / speed : 0.5 * (a + bnd);
    if (!(tn > a && tn < bnd))
      tn = 0.5 * (a + bnd);
    lt = la + arc_length(c, a, tn);
    t = tn;
    if (bnd - a <= 1e-15 * (1.0 + std::abs(t)))
      break;
  }
  return t;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
