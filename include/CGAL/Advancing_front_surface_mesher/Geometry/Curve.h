// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_CURVE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_CURVE_H

// Every native curve type behind one value type per dimension: `Curve_2` for parameter curves,
// `Curve_3` for the 3D curves of edges. See Surface.h for why a variant.

#include <CGAL/Advancing_front_surface_mesher/Geometry/Composite_curve.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Surface.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Curve_algorithms.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

using Curve_2 = std::variant<Line_segment<2>, Circle_arc<2>, Bezier_curve<2>, Nurbs_curve<2>,
                             Composite_curve<2>>;

/// The image S(c(t)) of a parameter curve c on a surface S (IGES entity 142): how a trimming
/// curve that has no exact 3D form of its own, such as a circle in the parameter plane of a
/// free-form patch, is given.
class Curve_on_surface {
public:
  static constexpr const char* type_name() { return "curve_on_surface"; }

  Curve_on_surface(std::shared_ptr<const Surface> surface, Curve_2 parameter_curve)
      : m_s(std::move(surface)), m_c(std::move(parameter_curve)) {
    if (!m_s)
      throw std::invalid_argument("curve on surface needs a surface");
  }

  const Surface& surface() const { return *m_s; }
  const Curve_2& parameter_curve() const { return m_c; }
  Interval domain() const {
    return std::visit([](const auto& c) { return c.domain(); }, m_c);
  }
  std::vector<double> breakpoints() const {
    return std::visit([](const auto& c) { return c.breakpoints(); }, m_c);
  }

  /// The chain rule: C' = Su u' + Sv v', C'' = Suu u'^2 + 2 Suv u' v' + Svv v'^2 + Su u'' + Sv v''.
  Curve_derivatives<3> evaluate(double t, int order = 0) const {
    const Curve_derivatives<2> c =
        std::visit([&](const auto& x) { return x.evaluate(t, order); }, m_c);
    const Surface_derivatives s = Advancing_front_surface_mesher::evaluate(*m_s, c.point, order);
    Curve_derivatives<3> r;
    r.point = s.point;
    if (order >= 1)
      r.d1 = s.du * c.d1.x() + s.dv * c.d1.y();
    if (order >= 2)
      r.d2 = s.duu * (c.d1.x() * c.d1.x()) + 2 * s.duv * (c.d1.x() * c.d1.y()) +
             s.dvv * (c.d1.y() * c.d1.y()) + s.du * c.d2.x() + s.dv * c.d2.y();
    return r;
  }
  Vec3 point(double t) const { return evaluate(t).point; }
  Curve_projection<3> project(const Vec3& p, std::optional<double> hint = std::nullopt) const {
    return internal::project_on_curve<3>(*this, p, hint);
  }

private:
  std::shared_ptr<const Surface> m_s;
  Curve_2 m_c;
};

using Curve_3 = std::variant<Line_segment<3>, Circle_arc<3>, Bezier_curve<3>, Nurbs_curve<3>,
                             Composite_curve<3>, Curve_on_surface>;

namespace internal {
template <class C>
struct Curve_dimension;
template <>
struct Curve_dimension<Curve_2> : std::integral_constant<int, 2> {};
template <>
struct Curve_dimension<Curve_3> : std::integral_constant<int, 3> {};
template <class C>
using Enable_if_curve = std::enable_if_t<(Curve_dimension<C>::value > 0), int>;
} // namespace internal

template <class C, internal::Enable_if_curve<C> = 0>
Interval domain(const C& c) {
  return std::visit([](const auto& x) { return x.domain(); }, c);
}
template <class C, internal::Enable_if_curve<C> = 0>
auto evaluate(const C& c, double t, int order = 0) {
  return std::visit([&](const auto& x) { return x.evaluate(t, order); }, c);
}
template <class C, internal::Enable_if_curve<C> = 0>
auto point(const C& c, double t) {
  return evaluate(c, t, 0).point;
}
/// With a hint, the foot point in the hint's basin; without, the nearest point of the curve.
template <class C, internal::Enable_if_curve<C> = 0>
auto project(const C& c, const Vec<internal::Curve_dimension<C>::value>& p,
             std::optional<double> hint = std::nullopt) {
  return std::visit([&](const auto& x) { return x.project(p, hint); }, c);
}
/// Signed length between the parameters t0 and t1.
template <class C, internal::Enable_if_curve<C> = 0>
double arc_length(const C& c, double t0, double t1) {
  return std::visit([&](const auto& x) { return internal::arc_length(x, t0, t1); }, c);
}
/// The parameter at signed arc length s from t0, clamped to the domain.
template <class C, internal::Enable_if_curve<C> = 0>
double parameter_at_arc_length(const C& c, double t0, double s) {
  return std::visit([&](const auto& x) { return internal::parameter_at_arc_length(x, t0, s); }, c);
}
template <class C, internal::Enable_if_curve<C> = 0>
const char* type_name(const C& c) {
  return std::visit([](const auto& x) { return x.type_name(); }, c);
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
