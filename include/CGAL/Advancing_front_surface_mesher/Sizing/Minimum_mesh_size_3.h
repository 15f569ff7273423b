// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_MINIMUM_MESH_SIZE_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_MINIMUM_MESH_SIZE_3_H

#include <CGAL/Advancing_front_surface_mesher/Sizing/internal/Sizing_traits.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Surface_metric.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// \ingroup PkgAdvancingFrontSurfaceMesherSizing
/// The finest of several size specifications at every point, so that sources refine a
/// background: the smallest spacing, and, when one of them is anisotropic, the intersection of
/// their metrics (the finest length in every direction; an isotropic one counts as I / h^2).
/// The specifications are held by value; `get<I>()` reaches one to change it.
/// \cgalModels{MeshSizeSpecification_3}
template <class First, class... Rest>
class Minimum_mesh_size_3 {
public:
  using FT = typename First::FT;
  using Point_3 = typename First::Point_3;

  explicit Minimum_mesh_size_3(First first, Rest... rest)
      : m_s(std::move(first), std::move(rest)...) {}

  template <std::size_t I>
  auto& get() {
    return std::get<I>(m_s);
  }
  template <std::size_t I>
  const auto& get() const {
    return std::get<I>(m_s);
  }

  FT spacing(const Point_3& p) const {
    return fold([&](const auto& s) { return CGAL::to_double(s.spacing(p)); });
  }
  FT min_spacing() const {
    return fold([](const auto& s) { return CGAL::to_double(s.min_spacing()); });
  }
  FT min_spacing(const CGAL::Bbox_3& b) const {
    return fold([&](const auto& s) { return CGAL::to_double(internal::min_spacing_in(s, b)); });
  }

  /// Present when one of the specifications has a metric.
  template <class Q = Point_3, std::enable_if_t<(internal::Has_metric<First, Q>::value || ... ||
                                                 internal::Has_metric<Rest, Q>::value),
                                                int> = 0>
  Eigen::Matrix3d metric(const Q& p) const {
    Eigen::Matrix3d m;
    bool first = true;
    std::apply(
        [&](const auto&... s) {
          ((m = first ? metric_of(s, p) : internal::metric_intersection<3>(m, metric_of(s, p)),
            first = false),
           ...);
        },
        m_s);
    return m;
  }

private:
  template <class S>
  static Eigen::Matrix3d metric_of(const S& s, const Point_3& p) {
    if constexpr (internal::Has_metric<S, Point_3>::value) {
      return s.metric(p).template cast<double>();
    } else {
      const double h = CGAL::to_double(s.spacing(p));
      return Eigen::Matrix3d::Identity() / (h * h);
    }
  }
  template <class F>
  FT fold(F f) const {
    return FT(std::apply([&](const auto&... s) { return std::min({f(s)...}); }, m_s));
  }

  std::tuple<First, Rest...> m_s;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
