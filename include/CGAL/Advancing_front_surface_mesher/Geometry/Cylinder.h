// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_CYLINDER_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_CYLINDER_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Periodicity.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Frame.h>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// S(u, v) = O + r (cos u x + sin u y) + v z: u is the angle (period 2 pi), v the height along
/// the axis. The natural normal points away from the axis.
class Cylinder : public internal::Angular_periodicity<true, false> {
public:
  static constexpr const char* type_name() { return "cylinder"; }

  Cylinder(const Frame& f, double radius) : m_f(f), m_r(radius) {
    if (!(radius > 0))
      throw std::invalid_argument("cylinder radius must be positive");
  }

  const Frame& frame() const { return m_f; }
  double radius() const { return m_r; }
  Parameter_box bounds() const { return {{0, internal::two_pi}, {}}; }

  Surface_derivatives evaluate(const Vec2& uv, int /*order*/ = 0) const {
    const double c = std::cos(uv.x()), s = std::sin(uv.x());
    const Vec3 radial = c * m_f.x + s * m_f.y;
    Surface_derivatives r;
    r.point = m_f.origin + m_r * radial + uv.y() * m_f.z;
    r.du = m_r * (-s * m_f.x + c * m_f.y);
    r.dv = m_f.z;
    r.duu = -m_r * radial;
    return r;
  }
  Vec3 point(const Vec2& uv) const { return evaluate(uv).point; }
  Vec3 normal(const Vec2& uv) const { return std::cos(uv.x()) * m_f.x + std::sin(uv.x()) * m_f.y; }

  /// Exact. A point on the axis is equidistant from a whole circle and gets the hint's angle.
  Surface_projection project(const Vec3& p, std::optional<Vec2> hint = std::nullopt) const {
    Surface_projection r;
    if (!p.allFinite())
      return r;
    const Vec3 l = m_f.local(p);
    const double ref = hint ? hint->x() : 0.0;
    double u = std::hypot(l.x(), l.y()) > 1e-13 * m_r ? std::atan2(l.y(), l.x()) : ref;
    u = hint ? internal::wrap_near(u, ref, internal::two_pi)
             : internal::wrap_into(u, 0, internal::two_pi);
    r.success = true;
    r.uv = Vec2(u, l.z());
    r.point = point(r.uv);
    r.distance = (p - r.point).norm();
    return r;
  }

private:
  Frame m_f;
  double m_r;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
