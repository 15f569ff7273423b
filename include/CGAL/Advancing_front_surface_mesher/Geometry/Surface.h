// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_SURFACE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_SURFACE_H

// Every native surface type behind one value type. A variant rather than a virtual base: the
// dispatch is a jump table the compiler can see through, surfaces are stored by value, and the
// mesher never asks which kind it holds.

#include <CGAL/Advancing_front_surface_mesher/Geometry/Cone.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Cylinder.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Ferguson_patch.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Nurbs_surface.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Plane.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Sphere.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Torus.h>

#include <optional>
#include <variant>

namespace CGAL {
namespace Advancing_front_surface_mesher {

using Surface = std::variant<Plane, Cylinder, Cone, Sphere, Torus, Bezier_surface, Nurbs_surface,
                             Ferguson_patch>;

inline Surface_derivatives evaluate(const Surface& s, const Vec2& uv, int order = 0) {
  return std::visit([&](const auto& x) { return x.evaluate(uv, order); }, s);
}
inline Vec3 point(const Surface& s, const Vec2& uv) {
  return evaluate(s, uv, 0).point;
}
/// The unit natural normal Su x Sv (limit value at singular points).
inline Vec3 normal(const Surface& s, const Vec2& uv) {
  return std::visit([&](const auto& x) { return x.normal(uv); }, s);
}
inline Surface_projection project(const Surface& s, const Vec3& p,
                                  std::optional<Vec2> hint = std::nullopt) {
  return std::visit([&](const auto& x) { return x.project(p, hint); }, s);
}
inline Parameter_box bounds(const Surface& s) {
  return std::visit([](const auto& x) { return x.bounds(); }, s);
}
inline bool is_u_periodic(const Surface& s) {
  return std::visit([](const auto& x) { return x.is_u_periodic(); }, s);
}
inline bool is_v_periodic(const Surface& s) {
  return std::visit([](const auto& x) { return x.is_v_periodic(); }, s);
}
inline double u_period(const Surface& s) {
  return std::visit([](const auto& x) { return x.u_period(); }, s);
}
inline double v_period(const Surface& s) {
  return std::visit([](const auto& x) { return x.v_period(); }, s);
}
inline const char* type_name(const Surface& s) {
  return std::visit([](const auto& x) { return x.type_name(); }, s);
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
