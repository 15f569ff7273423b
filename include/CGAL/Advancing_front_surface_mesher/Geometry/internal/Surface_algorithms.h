// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_SURFACE_ALGORITHMS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_SURFACE_ALGORITHMS_H

// Projection and normals written once for the free-form surfaces. A surface type provides
// bounds(), is_u_periodic(), is_v_periodic(), u_breakpoints(), v_breakpoints() and
// evaluate(uv, order).

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Newton_descent.h>
#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The unit normal Su x Sv. Where it vanishes (a pole, a collapsed edge) the normal of a point
/// moved slightly into the parameter box is taken, which tends to the limit normal.
template <class Surface>
Vec3 natural_normal(const Surface& s, const Vec2& uv) {
  Surface_derivatives e = s.evaluate(uv, 1);
  Vec3 n = e.du.cross(e.dv);
  const double ref = e.du.norm() * e.dv.norm();
  if (n.norm() > 1e-10 * ref && ref > 0)
    return n.normalized();
  const Parameter_box b = s.bounds();
  auto inward = [](const Interval& i, double x) {
    if (!std::isfinite(i.min) || !std::isfinite(i.max))
      return std::make_pair(1.0, 1.0);
    const double mid = 0.5 * (i.min + i.max);
    return std::make_pair(x < mid ? 1.0 : -1.0, i.length());
  };
  const auto [su, lu] = inward(b.u, uv.x());
  const auto [sv, lv] = inward(b.v, uv.y());
  for (double f : {1e-8, 1e-6, 1e-4, 1e-2}) {
    const Vec2 q(uv.x() + su * f * lu, uv.y() + sv * f * lv);
    e = s.evaluate(q, 1);
    n = e.du.cross(e.dv);
    const double r = e.du.norm() * e.dv.norm();
    if (r > 0 && n.norm() > 1e-10 * r)
      return n.normalized();
  }
  return Vec3::Zero();
}

/// Newton's method on the squared distance, kept inside the bounded parameter directions (a
/// coordinate on its bound whose gradient points outwards is held there). Each step is checked
/// to decrease the distance; where the Hessian is not positive definite the Gauss-Newton matrix
/// is used instead, so every step is a descent direction.
template <class Surface>
Surface_projection newton_project_on_surface(const Surface& s, const Vec3& p, Vec2 uv) {
  const Parameter_box b = s.bounds();
  const Interval iu = s.is_u_periodic() ? Interval{} : b.u;
  const Interval iv = s.is_v_periodic() ? Interval{} : b.v;
  auto clamp = [&](Vec2 x) { return Vec2(iu.clamp(x.x()), iv.clamp(x.y())); };
  uv = clamp(uv);
  Surface_derivatives e = s.evaluate(uv, 2);
  double dist2 = (e.point - p).squaredNorm();
  const double scale = 1.0 + p.norm();
  Surface_projection r;
  for (int it = 0; it < 60; ++it) {
    const Vec3 diff = e.point - p;
    const double dn = std::sqrt(dist2);
    const Vec2 g(diff.dot(e.du), diff.dot(e.dv));
    const double nu = e.du.norm(), nv = e.dv.norm();
    // Free coordinates: not on a bound, or on a bound with the descent direction inwards.
    const bool fu = !((uv.x() <= iu.min && g.x() > 0) || (uv.x() >= iu.max && g.x() < 0));
    const bool fv = !((uv.y() <= iv.min && g.y() > 0) || (uv.y() >= iv.max && g.y() < 0));
    const double tol = 1e-12 * dn;
    const bool su = !fu || std::abs(g.x()) <= tol * nu + 1e-300;
    const bool sv = !fv || std::abs(g.y()) <= tol * nv + 1e-300;
    if ((su && sv) || dn <= 1e-14 * scale) {
      r.success = true;
      break;
    }
    Eigen::Matrix2d jtj;
    jtj << e.du.dot(e.du), e.du.dot(e.dv), e.du.dot(e.dv), e.dv.dot(e.dv);
    Eigen::Matrix2d h = jtj;
    h(0, 0) += diff.dot(e.duu);
    h(0, 1) += diff.dot(e.duv);
    h(1, 0) += diff.dot(e.duv);
    h(1, 1) += diff.dot(e.dvv);
    Vec2 step = Vec2::Zero();
    auto solve = [&](const Eigen::Matrix2d& m) -> bool {
      if (fu && fv) {
        Eigen::LLT<Eigen::Matrix2d> llt(m);
        if (llt.info() != Eigen::Success || m.determinant() <= 1e-14 * m.squaredNorm())
          return false;
        step = -llt.solve(g);
      } else if (fu) {
        if (!(m(0, 0) > 0))
          return false;
        step = Vec2(-g.x() / m(0, 0), 0);
      } else {
        if (!(m(1, 1) > 0))
          return false;
        step = Vec2(0, -g.y() / m(1, 1));
      }
      return step.allFinite();
    };
    if (!solve(h)) {
      // Levenberg damping for the Gauss-Newton matrix, which is singular at poles.
      Eigen::Matrix2d m = jtj;
      const double damp = 1e-10 * (jtj.trace() + 1e-300);
      m(0, 0) += damp;
      m(1, 1) += damp;
      if (!solve(m))
        break;
    }
    const Descent d = descend(
        uv, e, dist2, step, 40, p, clamp, [&](const Vec2& x) { return s.evaluate(x, 2); },
        [&](const Vec2&, const Surface_derivatives& en) { return (en.point - e.point).norm(); },
        1e-15 * scale);
    if (d != Descent::improved) {
      r.success = true;
      break;
    }
  }
  r.uv = uv;
  r.point = e.point;
  r.distance = std::sqrt(dist2);
  if (!std::isfinite(r.distance))
    r.success = false;
  return r;
}

/// The nearest point over the whole (bounded) surface: a sample grid on every knot span, then
/// Newton from the best discrete local minima of the grid.
template <class Surface>
Surface_projection global_project_on_surface(const Surface& s, const Vec3& p,
                                             int samples_per_span = 8) {
  auto ticks = [samples_per_span](const std::vector<double>& b) {
    std::vector<double> t;
    for (std::size_t i = 0; i + 1 < b.size(); ++i)
      for (int k = 0; k < samples_per_span; ++k)
        t.push_back(b[i] + (b[i + 1] - b[i]) * k / samples_per_span);
    t.push_back(b.back());
    return t;
  };
  const std::vector<double> tu = ticks(s.u_breakpoints()), tv = ticks(s.v_breakpoints());
  const std::size_t nu = tu.size(), nv = tv.size();
  std::vector<double> d(nu * nv);
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j)
      d[i * nv + j] = (s.evaluate(Vec2(tu[i], tv[j]), 0).point - p).squaredNorm();
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      bool local_min = true;
      for (int di = -1; di <= 1 && local_min; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          const long ii = long(i) + di, jj = long(j) + dj;
          if ((di || dj) && ii >= 0 && jj >= 0 && ii < long(nu) && jj < long(nv) &&
              d[ii * nv + jj] < d[i * nv + j]) {
            local_min = false;
            break;
          }
        }
      if (local_min)
        starts.push_back(i * nv + j);
    }
  std::sort(starts.begin(), starts.end(),
            [&](std::size_t a, std::size_t c) { return d[a] < d[c] || (d[a] == d[c] && a < c); });
  if (starts.size() > 8)
    starts.resize(8);
  Surface_projection best;
  for (std::size_t k : starts) {
    Surface_projection r = newton_project_on_surface(s, p, Vec2(tu[k / nv], tv[k % nv]));
    if ((r.success && (!best.success || r.distance < best.distance)) ||
        (!best.success && r.distance < best.distance))
      best = r;
  }
  return best;
}

/// With a hint: the foot point in the hint's basin; the global search only when Newton fails.
/// Without a hint: the nearest point of the whole surface.
template <class Surface>
Surface_projection project_on_surface(const Surface& s, const Vec3& p, std::optional<Vec2> hint) {
  if (!p.allFinite())
    return {};
  if (hint && hint->allFinite()) {
    Surface_projection r = newton_project_on_surface(s, p, *hint);
    if (r.success)
      return r;
  }
  return global_project_on_surface(s, p);
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
