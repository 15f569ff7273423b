// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_LINE_SEGMENT_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_LINE_SEGMENT_H

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A straight segment from `source` (at t_min) to `target` (at t_max), linear in t.
template <int D>
class Line_segment {
public:
  static constexpr const char* type_name() { return "line"; }

  Line_segment(const Vec<D>& source, const Vec<D>& target, double t_min = 0, double t_max = 1)
      : m_p0(source), m_p1(target), m_dom{t_min, t_max} {
    if (!(t_max > t_min))
      throw std::invalid_argument("line segment needs t_min < t_max");
  }

  Interval domain() const { return m_dom; }
  std::vector<double> breakpoints() const { return {m_dom.min, m_dom.max}; }
  const Vec<D>& source() const { return m_p0; }
  const Vec<D>& target() const { return m_p1; }

  Curve_derivatives<D> evaluate(double t, int /*order*/ = 0) const {
    Curve_derivatives<D> r;
    r.d1 = (m_p1 - m_p0) / m_dom.length();
    r.point = m_p0 + (t - m_dom.min) * r.d1;
    return r;
  }
  Vec<D> point(double t) const { return evaluate(t).point; }

  /// Exact nearest point on the segment; the hint is not needed.
  Curve_projection<D> project(const Vec<D>& p, std::optional<double> = std::nullopt) const {
    Curve_projection<D> r;
    if (!p.allFinite())
      return r;
    const Vec<D> d = m_p1 - m_p0;
    const double l2 = d.squaredNorm();
    const double s = l2 > 0 ? std::clamp((p - m_p0).dot(d) / l2, 0.0, 1.0) : 0.0;
    r.success = true;
    r.parameter = m_dom.min + s * m_dom.length();
    r.point = m_p0 + s * d;
    r.distance = (p - r.point).norm();
    return r;
  }

private:
  Vec<D> m_p0, m_p1;
  Interval m_dom;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
