// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_CONE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_CONE_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Periodicity.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Frame.h>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// S(u, v) = O + (R + v sin a)(cos u x + sin u y) + v cos a z, with a the semi-angle and R the
/// radius at v = 0 (the convention of STEP and OpenCASCADE). The apex, at v = -R / sin a, is a
/// singular point where Su vanishes; the natural normal points away from the axis.
class Cone : public internal::Angular_periodicity<true, false> {
public:
  static constexpr const char* type_name() { return "cone"; }

  Cone(const Frame& f, double reference_radius, double semi_angle)
      : m_f(f), m_r(reference_radius), m_a(semi_angle), m_sin(std::sin(semi_angle)),
        m_cos(std::cos(semi_angle)) {
    if (!(semi_angle > 0 && semi_angle < internal::pi / 2))
      throw std::invalid_argument("cone semi-angle must lie in (0, pi/2)");
    if (!(reference_radius >= 0))
      throw std::invalid_argument("cone reference radius must not be negative");
  }

  const Frame& frame() const { return m_f; }
  double reference_radius() const { return m_r; }
  double semi_angle() const { return m_a; }
  double apex_v() const { return -m_r / m_sin; }
  Parameter_box bounds() const { return {{0, internal::two_pi}, {}}; }

  Surface_derivatives evaluate(const Vec2& uv, int /*order*/ = 0) const {
    const double c = std::cos(uv.x()), s = std::sin(uv.x());
    const Vec3 radial = c * m_f.x + s * m_f.y, tang = -s * m_f.x + c * m_f.y;
    const double rho = m_r + uv.y() * m_sin;
    Surface_derivatives r;
    r.point = m_f.origin + rho * radial + uv.y() * m_cos * m_f.z;
    r.du = rho * tang;
    r.dv = m_sin * radial + m_cos * m_f.z;
    r.duu = -rho * radial;
    r.duv = m_sin * tang;
    return r;
  }
  Vec3 point(const Vec2& uv) const { return evaluate(uv).point; }
  /// The limit normal of the nappe v > apex_v() holds at the apex too.
  Vec3 normal(const Vec2& uv) const {
    const Vec3 radial = std::cos(uv.x()) * m_f.x + std::sin(uv.x()) * m_f.y;
    const Vec3 n = m_cos * radial - m_sin * m_f.z;
    return uv.y() >= apex_v() ? n : Vec3(-n);
  }

  /// Exact, over both nappes: the nearest of the two generatrices in the half-planes at u and
  /// u + pi. A point on the axis gets the hint's angle.
  Surface_projection project(const Vec3& p, std::optional<Vec2> hint = std::nullopt) const {
    Surface_projection r;
    if (!p.allFinite())
      return r;
    const Vec3 l = m_f.local(p);
    const double rho = std::hypot(l.x(), l.y());
    const double ref = hint ? hint->x() : 0.0;
    const double u0 = rho > 1e-13 * (m_r + l.norm()) ? std::atan2(l.y(), l.x()) : ref;
    // In the half-plane at u0 the point is (rho, z); the generatrix at u0 is (R + v sin a,
    // v cos a) and the one at u0 + pi is (-(R + v sin a), v cos a).
    const double v1 = (rho - m_r) * m_sin + l.z() * m_cos;
    const double v2 = (-rho - m_r) * m_sin + l.z() * m_cos;
    const Vec2 c1(u0, v1), c2(u0 + internal::pi, v2);
    const double d1 = (point(c1) - p).squaredNorm(), d2 = (point(c2) - p).squaredNorm();
    Vec2 uv = d1 <= d2 ? c1 : c2;
    uv.x() = hint ? internal::wrap_near(uv.x(), ref, internal::two_pi)
                  : internal::wrap_into(uv.x(), 0, internal::two_pi);
    r.success = true;
    r.uv = uv;
    r.point = point(uv);
    r.distance = (p - r.point).norm();
    return r;
  }

private:
  Frame m_f;
  double m_r, m_a, m_sin, m_cos;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
