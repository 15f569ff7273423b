// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_IDEAL_POINT_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_IDEAL_POINT_H

// The ideal point of a front side (paper section 3): the point that forms with the side the
// triangle of the target size and shape, found in parameter space but measured in 3D.

#include <CGAL/Advancing_front_surface_mesher/Mesher_result.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Face_geometry.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

struct Ideal_point {
  Vec2 uv;
  Vec3 point;
  bool converged;
};

/// One side: its ends in parameter space and in 3D, the 3D metric at the side, and the target
/// distance `r` of the apex from both ends, measured in that metric.
struct Side_geometry {
  Vec2 uv_a, uv_b;
  Vec3 a, b;
  double r;          ///< the apex's target distance from both ends (metric units)
  Eigen::Matrix3d t; ///< the 3D metric: the target length has unit length

  double length(const Vec3& v) const { return std::sqrt(std::max(v.dot(t * v), 0.0)); }
};

template <class Geometry>
class Ideal_point_solver {
public:
  Ideal_point_solver(const Geometry& g, Ideal_point_method m, Ideal_point_statistics& st)
      : m_g(g), m_method(m), m_st(st) {}

  Ideal_point operator()(const Side_geometry& s, const Eigen::Matrix2d& metric) {
    ++m_st.calls;
    return m_method == Ideal_point_method::standard ? standard(s) : improved(s, metric);
  }

  /// The parameter-space normal T R T^-1 d of the side vector d: rotated by 90 degrees in the
  /// space where the metric is the identity (T^-1 = L^T with M = L L^T), so that it is the 3D
  /// normal of the side within the surface, then scaled to unit metric length.
  static Vec2 metric_normal(const Vec2& d, const Eigen::Matrix2d& m) {
    Eigen::LLT<Eigen::Matrix2d> llt(m);
    const Eigen::Matrix2d l = llt.matrixL();
    const Vec2 dn = l.transpose() * d;
    const Vec2 rn(-dn.y(), dn.x());
    const Vec2 n = l.transpose().triangularView<Eigen::Upper>().solve(rn);
    return n / std::sqrt(n.dot(m * n));
  }

private:
  // The classic method: the initial guess on the parameter-space bisector at the side's
  // parameter length, then Newton; a diverged Newton's last iterate is what it returns.
  Ideal_point standard(const Side_geometry& s) {
    const Vec2 d = s.uv_b - s.uv_a;
    const Vec2 mid = 0.5 * (s.uv_a + s.uv_b);
    const Vec2 x0 = mid + Vec2(-d.y(), d.x());
    Ideal_point best{x0, m_g.point(x0), false};
    double res = std::numeric_limits<double>::infinity();
    const bool ok = newton(s, x0, best, res, 12);
    if (!ok)
      ++m_st.failures;
    best.converged = ok;
    return best;
  }

  Ideal_point improved(const Side_geometry& s, const Eigen::Matrix2d& metric) {
    // Stage 1: the parameters of the 3D midpoint, projected on the surface.
    Vec2 mid = 0.5 * (s.uv_a + s.uv_b);
    if (const auto q = m_g.project(0.5 * (s.a + s.b), mid);
        q && (*q - mid).norm() < (s.uv_b - s.uv_a).norm())
      mid = *q;
    const Vec2 n = metric_normal(s.uv_b - s.uv_a, metric);
    const double half = 0.5 * s.length(s.b - s.a);
    const double height = std::sqrt(std::max(s.r * s.r - half * half, 0.25 * s.r * s.r));
    // Stage 2: Newton from mid + alpha * height * n, alpha reduced on each restart; the best
    // point seen is kept.
    Ideal_point best{mid, m_g.point(mid), false};
    double best_res = std::numeric_limits<double>::infinity();
    double alpha = 1.0;
    const double target_h = height; // n has unit metric length: one target length
    for (int k = 0; k < 5; ++k) {
      if (k > 0)
        ++m_st.restarts;
      const Vec2 x0 = mid + alpha * target_h * n;
      Ideal_point p{x0, Vec3::Zero(), false};
      double res = std::numeric_limits<double>::infinity();
      if (newton(s, x0, p, res, 10) && on_left(s, p.uv)) {
        p.converged = true;
        return p;
      }
      if (res < best_res && on_left(s, p.uv)) {
        best_res = res;
        best = p;
      }
      alpha *= 0.5;
    }
    // Stage 3: in 3D on the bisector, normal to the side and to the surface, projected back.
    ++m_st.fallbacks;
    const Vec3 nn = m_g.natural_normal(mid);
    const Vec3 dir = nn.cross(s.b - s.a).normalized();
    const Vec3 p3 = 0.5 * (s.a + s.b) + height / s.length(dir) * dir;
    if (const auto q = m_g.project(p3, mid + target_h * n); q && on_left(s, *q)) {
      const Vec3 x = m_g.point(*q);
      const double res = residual(s, x);
      if (res < best_res || !std::isfinite(best_res))
        return {*q, x, res < 1e-2};
    }
    ++m_st.failures;
    return best;
  }

  bool on_left(const Side_geometry& s, const Vec2& p) const {
    const Vec2 d = s.uv_b - s.uv_a, q = p - s.uv_a;
    return d.x() * q.y() - d.y() * q.x() > 0;
  }

  double residual(const Side_geometry& s, const Vec3& x) const {
    const double r2 = s.r * s.r;
    const Vec3 xa = x - s.a, xb = x - s.b;
    return std::max(std::abs(xa.dot(s.t * xa) - r2), std::abs(xb.dot(s.t * xb) - r2)) / r2;
  }

  // Newton on F(x) = (|S(x) - A|^2 - r^2, |S(x) - B|^2 - r^2); for a side whose ends coincide in
  // 3D (at a pole) the two equations are one, solved along the starting direction.
  bool newton(const Side_geometry& s, Vec2 x, Ideal_point& out, double& res, int iterations) {
    const double r2 = s.r * s.r;
    const bool collapsed = s.length(s.b - s.a) < 1e-9 * s.r;
    const Vec2 dir = (x - 0.5 * (s.uv_a + s.uv_b)).normalized();
    const double span = std::max(m_g.box().u.length(), m_g.box().v.length());
    for (int it = 0; it < iterations; ++it) {
      ++m_st.newton_iterations;
      const Surface_derivatives e = m_g.evaluate(x, 1);
      const Vec3 ra = e.point - s.a, rb = e.point - s.b;
      const Vec3 ta = s.t * ra, tb = s.t * rb;
      const Vec2 f(ra.dot(ta) - r2, rb.dot(tb) - r2);
      res = std::max(std::abs(f.x()), std::abs(f.y())) / r2;
      m_st.record_residual(it, res);
      out.uv = x;
      out.point = e.point;
      if (!std::isfinite(res))
        return false;
      if (res < 1e-6)
        return true;
      Vec2 step;
      if (collapsed) {
        const double df = 2 * ta.dot(e.du * dir.x() + e.dv * dir.y());
        if (!(std::abs(df) > 0))
          return false;
        step = -f.x() / df * dir;
      } else {
        Eigen::Matrix2d j;
        j << 2 * ta.dot(e.du), 2 * ta.dot(e.dv), 2 * tb.dot(e.du), 2 * tb.dot(e.dv);
        const double det = j.determinant();
        if (!(std::abs(det) > 1e-14 * j.squaredNorm()))
          return false;
        step = -j.inverse() * f;
      }
      if (!step.allFinite() || step.norm() > span)
        return false; // diverged
      x += step;
    }
    const Surface_derivatives e = m_g.evaluate(x, 0);
    out.uv = x;
    out.point = e.point;
    res = residual(s, e.point);
    return res < 1e-6;
  }

  const Geometry& m_g;
  Ideal_point_method m_method;
  Ideal_point_statistics& m_st;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
