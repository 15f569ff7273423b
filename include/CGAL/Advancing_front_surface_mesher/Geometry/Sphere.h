// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_SPHERE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_SPHERE_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Periodicity.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Frame.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// S(u, v) = O + r (cos v (cos u x + sin u y) + sin v z): u the longitude (period 2 pi), v the
/// latitude in [-pi/2, pi/2]; the poles v = -pi/2 and v = pi/2 are singular (Su = 0). The
/// natural normal points outwards.
class Sphere : public internal::Angular_periodicity<true, false> {
public:
  static constexpr const char* type_name() { return "sphere"; }

  Sphere(const Frame& f, double radius) : m_f(f), m_r(radius) {
    if (!(radius > 0))
      throw std::invalid_argument("sphere radius must be positive");
  }

  const Frame& frame() const { return m_f; }
  double radius() const { return m_r; }
  Parameter_box bounds() const {
    return {{0, internal::two_pi}, {-internal::pi / 2, internal::pi / 2}};
  }

  Surface_derivatives evaluate(const Vec2& uv, int /*order*/ = 0) const {
    const double cu = std::cos(uv.x()), su = std::sin(uv.x());
    const double cv = std::cos(uv.y()), sv = std::sin(uv.y());
    const Vec3 radial = cu * m_f.x + su * m_f.y, tang = -su * m_f.x + cu * m_f.y;
    Surface_derivatives r;
    r.point = m_f.origin + m_r * (cv * radial + sv * m_f.z);
    r.du = m_r * cv * tang;
    r.dv = m_r * (-sv * radial + cv * m_f.z);
    r.duu = -m_r * cv * radial;
    r.duv = -m_r * sv * tang;
    r.dvv = -m_r * (cv * radial + sv * m_f.z);
    return r;
  }
  Vec3 point(const Vec2& uv) const { return evaluate(uv).point; }
  Vec3 normal(const Vec2& uv) const { return (point(uv) - m_f.origin) / m_r; }

  /// Exact. At a pole, and at the centre, the longitude is the hint's.
  Surface_projection project(const Vec3& p, std::optional<Vec2> hint = std::nullopt) const {
    Surface_projection r;
    if (!p.allFinite())
      return r;
    const Vec3 l = m_f.local(p);
    const double rho = std::hypot(l.x(), l.y()), n = l.norm();
    const double ref = hint ? hint->x() : 0.0;
    double u = rho > 1e-13 * n ? std::atan2(l.y(), l.x()) : ref;
    u = hint ? internal::wrap_near(u, ref, internal::two_pi)
             : internal::wrap_into(u, 0, internal::two_pi);
    const double v = n > 0 ? std::atan2(l.z(), rho) : (hint ? hint->y() : 0.0);
    r.success = true;
    r.uv = Vec2(u, std::clamp(v, -internal::pi / 2, internal::pi / 2));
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
