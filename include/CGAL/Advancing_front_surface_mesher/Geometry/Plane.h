// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_PLANE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_PLANE_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Periodicity.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Frame.h>

#include <optional>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// The plane S(u, v) = O + u x + v y of a frame; its natural normal is the frame's z.
class Plane : public internal::Angular_periodicity<false, false> {
public:
  static constexpr const char* type_name() { return "plane"; }

  explicit Plane(const Frame& f = Frame()) : m_f(f) {}

  const Frame& frame() const { return m_f; }
  Parameter_box bounds() const { return {}; }

  Surface_derivatives evaluate(const Vec2& uv, int /*order*/ = 0) const {
    Surface_derivatives r;
    r.point = m_f.origin + uv.x() * m_f.x + uv.y() * m_f.y;
    r.du = m_f.x;
    r.dv = m_f.y;
    return r;
  }
  Vec3 point(const Vec2& uv) const { return evaluate(uv).point; }
  Vec3 normal(const Vec2&) const { return m_f.z; }

  Surface_projection project(const Vec3& p, std::optional<Vec2> = std::nullopt) const {
    Surface_projection r;
    if (!p.allFinite())
      return r;
    const Vec3 l = m_f.local(p);
    r.success = true;
    r.uv = Vec2(l.x(), l.y());
    r.point = point(r.uv);
    r.distance = std::abs(l.z());
    return r;
  }

private:
  Frame m_f;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
