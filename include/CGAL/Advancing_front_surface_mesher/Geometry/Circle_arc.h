// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_CIRCLE_ARC_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_CIRCLE_ARC_H

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// The arc c + r (cos t x + sin t y), t in [t_min, t_max], of a circle with orthonormal axes x, y.
/// The parameter is the angle, so the speed is the radius. A full circle has t_max - t_min = 2 pi.
template <int D>
class Circle_arc {
public:
  static constexpr const char* type_name() { return "circle"; }

  Circle_arc(const Vec<D>& center, const Vec<D>& x_axis, const Vec<D>& y_axis, double radius,
             double t_min = 0, double t_max = internal::two_pi)
      : m_c(center), m_x(x_axis.normalized()), m_y(y_axis.normalized()),
        m_r(radius), m_dom{t_min, t_max} {
    if (!(radius > 0))
      throw std::invalid_argument("circle radius must be positive");
    if (!(t_max > t_min) || t_max - t_min > internal::two_pi * (1 + 1e-12))
      throw std::invalid_argument("circle arc needs 0 < t_max - t_min <= 2 pi");
    if (std::abs(m_x.dot(m_y)) > 1e-9)
      throw std::invalid_argument("circle axes must be orthogonal");
  }

  Interval domain() const { return m_dom; }
  std::vector<double> breakpoints() const { return {m_dom.min, m_dom.max}; }
  const Vec<D>& center() const { return m_c; }
  double radius() const { return m_r; }
  bool is_closed() const { return m_dom.length() >= internal::two_pi * (1 - 1e-12); }

  Curve_derivatives<D> evaluate(double t, int /*order*/ = 0) const {
    const double c = std::cos(t), s = std::sin(t);
    Curve_derivatives<D> r;
    r.point = m_c + m_r * (c * m_x + s * m_y);
    r.d1 = m_r * (-s * m_x + c * m_y);
    r.d2 = -m_r * (c * m_x + s * m_y);
    return r;
  }
  Vec<D> point(double t) const { return evaluate(t).point; }

  /// Exact nearest point. On a closed circle the hint chooses which period the angle is given
  /// in; a point on the axis is equidistant from every point and gets the hint's (or t_min's).
  Curve_projection<D> project(const Vec<D>& p, std::optional<double> hint = std::nullopt) const {
    Curve_projection<D> r;
    if (!p.allFinite())
      return r;
    const Vec<D> q = p - m_c;
    const double qx = q.dot(m_x), qy = q.dot(m_y);
    const double ref = hint ? *hint : m_dom.min;
    double t;
    if (std::hypot(qx, qy) <= 1e-13 * m_r)
      t = m_dom.clamp(ref);
    else {
      t = std::atan2(qy, qx);
      if (is_closed()) {
        t = hint ? internal::wrap_near(t, ref, internal::two_pi)
                 : internal::wrap_into(t, m_dom.min, internal::two_pi);
        t = m_dom.clamp(t);
      } else {
        t = internal::wrap_into(t, m_dom.min, internal::two_pi);
        if (t > m_dom.max) { // outside the arc: the nearer end
          const double d0 = (point(m_dom.min) - p).squaredNorm();
          const double d1 = (point(m_dom.max) - p).squaredNorm();
          t = d0 <= d1 ? m_dom.min : m_dom.max;
        }
      }
    }
    r.success = true;
    r.parameter = t;
    r.point = point(t);
    r.distance = (p - r.point).norm();
    return r;
  }

private:
  Vec<D> m_c, m_x, m_y;
  double m_r;
  Interval m_dom;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
