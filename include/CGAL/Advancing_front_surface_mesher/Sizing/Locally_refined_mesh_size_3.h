// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_LOCALLY_REFINED_MESH_SIZE_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_LOCALLY_REFINED_MESH_SIZE_3_H

#include <CGAL/Advancing_front_surface_mesher/internal/Sizing_traits.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A ball in which a size specification is scaled down: by `factor` within `radius` of
/// `centre`, growing linearly back to the base size at twice the radius (a graded transition,
/// not a jump of the size).
struct Refinement_zone {
  std::array<double, 3> centre{};
  double radius = 0;
  double factor = 1; ///< in (0, 1]
};

/// \ingroup PkgAdvancingFrontSurfaceMesherSizing
/// A size specification (`Base`, referenced, not copied) scaled down in balls
/// (`Refinement_zone`): where two faces' meshes cut each other, the mesher meshes the region
/// again finer. Without zones it is the base specification. Its anisotropic metric, when the
/// base has one, is the base's scaled by 1 / factor^2 (the same stretching, shorter lengths).
/// \cgalModels{MeshSizeSpecification_3}
template <class Base>
class Locally_refined_mesh_size_3 {
public:
  using FT = typename Base::FT;
  using Point_3 = typename Base::Point_3;

  explicit Locally_refined_mesh_size_3(const Base& base) : m_base(&base) {}

  const Base& base() const { return *m_base; }
  const std::vector<Refinement_zone>& zones() const { return m_zones; }

  /// Adds zones; every later query sees them.
  void refine(const std::vector<Refinement_zone>& zones) {
    for (const Refinement_zone& z : zones)
      if (z.radius > 0 && z.factor > 0 && z.factor < 1)
        m_zones.push_back(z);
    index();
  }

  /// The factor at `p`: the smallest of the zones reaching it, 1 elsewhere.
  double factor(const std::array<double, 3>& p) const {
    if (m_zones.empty())
      return 1;
    double f = 1;
    const Key k = key_of(p);
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int l = -1; l <= 1; ++l) {
          const auto it = m_cells.find(pack({k[0] + i, k[1] + j, k[2] + l}));
          if (it == m_cells.end())
            continue;
          for (std::uint32_t z : it->second)
            f = std::min(f, zone_factor(m_zones[z], p));
        }
    return f;
  }

  FT spacing(const Point_3& p) const {
    const double h = CGAL::to_double(m_base->spacing(p));
    return m_zones.empty() ? FT(h) : FT(h * factor(as_array(p)));
  }
  FT min_spacing() const { return FT(CGAL::to_double(m_base->min_spacing()) * m_min_factor); }
  FT min_spacing(const CGAL::Bbox_3& b) const {
    double f = 1;
    for (const Refinement_zone& z : m_zones) {
      const double r = 2 * z.radius;
      if (z.centre[0] + r >= b.xmin() && z.centre[0] - r <= b.xmax() &&
          z.centre[1] + r >= b.ymin() && z.centre[1] - r <= b.ymax() &&
          z.centre[2] + r >= b.zmin() && z.centre[2] - r <= b.zmax())
        f = std::min(f, z.factor);
    }
    return FT(CGAL::to_double(internal::min_spacing_in(*m_base, b)) * f);
  }

  /// Present when the base has a metric.
  template <class Q = Point_3, std::enable_if_t<internal::Has_metric<Base, Q>::value, int> = 0>
  Eigen::Matrix3d metric(const Q& p) const {
    const Eigen::Matrix3d m = m_base->metric(p).template cast<double>();
    if (m_zones.empty())
      return m;
    const double f = factor(as_array(p));
    return m / (f * f);
  }

private:
  using Key = std::array<std::int64_t, 3>;

  static std::array<double, 3> as_array(const Point_3& p) {
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  static double zone_factor(const Refinement_zone& z, const std::array<double, 3>& p) {
    const double dx = p[0] - z.centre[0], dy = p[1] - z.centre[1], dz = p[2] - z.centre[2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (d <= z.radius)
      return z.factor;
    if (d >= 2 * z.radius)
      return 1;
    return z.factor + (1 - z.factor) * (d - z.radius) / z.radius;
  }
  Key key_of(const std::array<double, 3>& p) const {
    return {std::int64_t(std::floor(p[0] / m_cell)), std::int64_t(std::floor(p[1] / m_cell)),
            std::int64_t(std::floor(p[2] / m_cell))};
  }
  static std::uint64_t pack(const Key& k) {
    // 21 bits per axis: cells are at least a zone's reach wide, so the keys stay small.
    const auto b = [](std::int64_t x) { return std::uint64_t(x) & ((std::uint64_t(1) << 21) - 1); };
    return b(k[0]) << 42 | b(k[1]) << 21 | b(k[2]);
  }
  // Cells as wide as the largest zone's reach: a query looks at its cell and the 26 around it.
  void index() {
    m_cells.clear();
    m_min_factor = 1;
    m_cell = 0;
    for (const Refinement_zone& z : m_zones) {
      m_cell = std::max(m_cell, 2 * z.radius);
      m_min_factor = std::min(m_min_factor, z.factor);
    }
    for (std::uint32_t i = 0; i < m_zones.size(); ++i)
      m_cells[pack(key_of(m_zones[i].centre))].push_back(i);
  }

  const Base* m_base;
  std::vector<Refinement_zone> m_zones;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> m_cells;
  double m_cell = 0, m_min_factor = 1;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
