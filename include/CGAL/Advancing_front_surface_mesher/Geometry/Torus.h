// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_TORUS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_TORUS_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Periodicity.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Frame.h>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// S(u, v) = O + (R + r cos v)(cos u x + sin u y) + r sin v z, R > r > 0: doubly periodic
/// (period 2 pi in u and in v). The natural normal points out of the tube.
class Torus : public internal::Angular_periodicity<true, true> {
public:
  static constexpr const char* type_name() { return "torus"; }

  Torus(const Frame& f, double major_radius, double minor_radius)
      : m_f(f), m_R(major_radius), m_r(minor_radius) {
    if (!(minor_radius > 0 && major_radius > minor_radius))
      throw std::invalid_argument("torus radii must satisfy major > minor > 0");
  }

  const Frame& frame() const { return m_f; }
  double major_radius() const { return m_R; }
  double minor_radius() const { return m_r; }
  Parameter_box bounds() const { return {{0, internal::two_pi}, {0, internal::two_pi}}; }

  Surface_derivatives evaluate(const Vec2& uv, int /*order*/ = 0) const {
    const double cu = std::cos(uv.x()), su = std::sin(uv.x());
    const double cv = std::cos(uv.y()), sv = std::sin(uv.y());
    const Vec3 radial = cu * m_f.x + su * m_f.y, tang = -su * m_f.x + cu * m_f.y;
    const double rho = m_R + m_r * cv;
    Surface_derivatives r;
    r.point = m_f.origin + rho * radial + m_r * sv * m_f.z;
    r.du = rho * tang;
    r.dv = m_r * (-sv * radial + cv * m_f.z);
    r.duu = -rho * radial;
    r.duv = -m_r * sv * tang;
    r.dvv = -m_r * (cv * radial + sv * m_f.z);
    return r;
  }
  Vec3 point(const Vec2& uv) const { return evaluate(uv).point; }
  Vec3 normal(const Vec2& uv) const {
    const Vec3 radial = std::cos(uv.x()) * m_f.x + std::sin(uv.x()) * m_f.y;
    return std::cos(uv.y()) * radial + std::sin(uv.y()) * m_f.z;
  }

  /// Exact: the angle around the axis, then the angle around the tube's centre circle. Points
  /// on the axis or on the centre circle are equidistant from a circle and get the hint's angle.
  Surface_projection project(const Vec3& p, std::optional<Vec2> hint = std::nullopt) const {
    Surface_projection r;
    if (!p.allFinite())
      return r;
    const Vec3 l = m_f.local(p);
    const double rho = std::hypot(l.x(), l.y());
    const Vec2 ref = hint ? *hint : Vec2(0, 0);
    double u = rho > 1e-13 * m_R ? std::atan2(l.y(), l.x()) : ref.x();
    const double dr = rho - m_R;
    double v = std::hypot(dr, l.z()) > 1e-13 * m_r ? std::atan2(l.z(), dr) : ref.y();
    if (hint) {
      u = internal::wrap_near(u, ref.x(), internal::two_pi);
      v = internal::wrap_near(v, ref.y(), internal::two_pi);
    } else {
      u = internal::wrap_into(u, 0, internal::two_pi);
      v = internal::wrap_into(v, 0, internal::two_pi);
    }
    r.success = true;
    r.uv = Vec2(u, v);
    r.point = point(r.uv);
    r.distance = (p - r.point).norm();
    return r;
  }

private:
  Frame m_f;
  double m_R, m_r;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
