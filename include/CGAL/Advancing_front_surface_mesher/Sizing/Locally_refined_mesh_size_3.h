// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_LOCALLY_REFINED_MESH_SIZE_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_LOCALLY_REFINED_MESH_SIZE_3_H

#include <CGAL/Advancing_front_surface_mesher/Sizing/Refinement_zone.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Box_hierarchy.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/internal/Sizing_traits.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

namespace internal {

// Zones indexed by their reach boxes, with what bounds their factors per node of the index: the
// smallest factor of the zones reaching a point is found by branch and bound.
class Zone_set {
public:
  const std::vector<Refinement_zone>& zones() const { return m_zones; }
  bool empty() const { return m_zones.empty(); }
  double min_factor() const { return m_min_factor; }

  void add(const std::vector<Refinement_zone>& zones) {
    if (zones.empty())
      return;
    m_zones.insert(m_zones.end(), zones.begin(), zones.end());
    index();
  }

  /// The factor at `p`, where the base size is `h`: the smallest of the zones reaching it, 1
  /// elsewhere. (The zones' floors only raise their factors: the bounds stay bounds.)
  double factor(const std::array<double, 3>& p, double h) const {
    double f = 1;
    if (!m_zones.empty())
      m_index.for_each_below([&](std::uint32_t n) { return lower_bound(n, p); }, [&] { return f; },
                             [&](std::size_t z) { f = std::min(f, m_zones[z].factor_at(p, h)); });
    return f;
  }
  /// The smallest factor of the zones reaching into `b`.
  double min_factor(const CGAL::Bbox_3& b) const {
    double f = 1;
    if (!m_zones.empty())
      m_index.for_each_below(
          [&](std::uint32_t n) {
            return CGAL::do_overlap(m_index.node_box(n), b) ? m_summary[n].factor : 1.0;
          },
          [&] { return f; },
          [&](std::size_t z) {
            if (CGAL::do_overlap(m_zones[z].bbox(), b))
              f = std::min(f, m_zones[z].factor);
          });
    return f;
  }

private:
  // What bounds the factors of a node's zones from below: the smallest factor, the slowest
  // growth beyond the cores, the largest core radius and the box of the cores' segments.
  struct Summary {
    double factor = 1, slope = 0, radius = 0;
    CGAL::Bbox_3 axes;
  };
  static Summary summary(const Refinement_zone& z) {
    return {z.factor, (1 - z.factor) / (z.outer() - z.radius), z.radius, z.bbox(0)};
  }
  static Summary join(const Summary& a, const Summary& b) {
    return {std::min(a.factor, b.factor), std::min(a.slope, b.slope), std::max(a.radius, b.radius),
            a.axes + b.axes};
  }
  // No zone of node n gives less than this at p (1 outside the node's reach box); the margin
  // keeps rounding from pruning a zone that would lower the factor.
  double lower_bound(std::uint32_t n, const std::array<double, 3>& p) const {
    if (!Box_hierarchy::holds(m_index.node_box(n), p))
      return 1;
    const Summary& s = m_summary[n];
    double d2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double g = std::max({s.axes.min(i) - p[i], 0.0, p[i] - s.axes.max(i)});
      d2 += g * g;
    }
    const double beyond = std::sqrt(d2) - s.radius;
    return beyond > 0 ? s.factor + s.slope * beyond - 1e-9 : s.factor;
  }
  void index() {
    m_min_factor = 1;
    std::vector<std::pair<CGAL::Bbox_3, std::size_t>> boxes;
    boxes.reserve(m_zones.size());
    for (std::size_t i = 0; i < m_zones.size(); ++i) {
      m_min_factor = std::min(m_min_factor, m_zones[i].factor);
      boxes.push_back({m_zones[i].bbox(), i});
    }
    m_index.build(std::move(boxes));
    m_summary = m_index.summarize<Summary>([&](std::size_t z) { return summary(m_zones[z]); },
                                           &Zone_set::join);
  }

  std::vector<Refinement_zone> m_zones;
  Box_hierarchy m_index;          // the zones' reach boxes
  std::vector<Summary> m_summary; // per node of m_index
  double m_min_factor = 1;
};

} // namespace internal

/// \ingroup PkgAdvancingFrontSurfaceMesherSizing
/// A size specification (`Base`, referenced, not copied) scaled down in balls and capsules
/// (`Refinement_zone`): across faces narrower than their size, and where two faces' meshes cut
/// each other (the mesher meshes the region again finer). Without zones it is the base
/// specification. Its anisotropic metric, when the base has one, is the base's scaled by 1 /
/// factor^2 (the same stretching, shorter lengths). \cgalModels{MeshSizeSpecification_3}
template <class Base>
class Locally_refined_mesh_size_3 {
public:
  using FT = typename Base::FT;
  using Point_3 = typename Base::Point_3;
  using Base_type = Base;

  explicit Locally_refined_mesh_size_3(const Base& base) : m_base(&base) {}

  const Base& base() const { return *m_base; }

  /// How much longer than wide a triangle may be where only the surface's curvature asks for
  /// a smaller size (1.5 by default, for gamma above 0.9 there; 10 gives slivers of gamma 0.12
  /// on every small fillet).
  double curvature_aspect() const { return m_curvature_aspect; }
  void set_curvature_aspect(double a) { m_curvature_aspect = a; }
  const std::vector<Refinement_zone>& zones() const { return m_all.zones(); }

  /// Adds zones; every later query sees them.
  void refine(const std::vector<Refinement_zone>& zones) {
    std::vector<Refinement_zone> all, curvature;
    for (const Refinement_zone& z : zones) {
      if (!(z.radius > 0))
        continue;
      if (z.factor > 0 && z.factor < 1)
        all.push_back(z);
      if (z.curvature_factor > 0 && z.curvature_factor < 1) {
        curvature.push_back(z);
        curvature.back().factor = z.curvature_factor;
      }
    }
    m_all.add(all);
    m_curvature.add(curvature);
  }

  /// The factor at `p`: the smallest of the zones reaching it, 1 elsewhere.
  double factor(const std::array<double, 3>& p) const {
    return m_all.empty() ? 1.0 : m_all.factor(p, base_spacing(p));
  }
  /// The same for the size the curvature's refinement is bounded by.
  double curvature_factor(const std::array<double, 3>& p) const {
    return m_curvature.empty() ? 1.0 : m_curvature.factor(p, base_spacing(p));
  }

  FT spacing(const Point_3& p) const {
    const double h = CGAL::to_double(m_base->spacing(p));
    return m_all.empty() ? FT(h) : FT(h * m_all.factor(as_array(p), h));
  }
  /// The size the curvature's refinement is bounded by: the base's, refined only by the zones
  /// that bound the curvature (were it the refined size, each round of thin-face zones would let
  /// the curvature ask for ten times less again).
  FT curvature_spacing(const Point_3& p) const {
    const double h = CGAL::to_double(m_base->spacing(p));
    return m_curvature.empty() ? FT(h) : FT(h * m_curvature.factor(as_array(p), h));
  }
  /// The smallest size the concave curvature of a free-form face may ask for at `p`, 0 for
  /// none (then only the tenfold bound below `curvature_spacing(p)` holds): the floor of
  /// `set_minimum_curvature_spacing()`, brought down by the zones that bound the curvature. An
  /// automatic size, which follows the curvature down to its Lmin, gives Lmin: below it a groove
  /// narrower than the size next to it can only be followed by slivers.
  FT minimum_curvature_spacing(const Point_3& p) const {
    return FT(m_curvature_floor > 0 ? m_curvature_floor * curvature_factor(as_array(p)) : 0.0);
  }
  void set_minimum_curvature_spacing(double h) { m_curvature_floor = h; }
  FT min_spacing() const { return FT(CGAL::to_double(m_base->min_spacing()) * m_all.min_factor()); }
  FT min_spacing(const CGAL::Bbox_3& b) const {
    return FT(CGAL::to_double(internal::min_spacing_in(*m_base, b)) * m_all.min_factor(b));
  }

  /// Present when the base has a metric.
  template <class Q = Point_3, std::enable_if_t<internal::Has_metric<Base, Q>::value, int> = 0>
  Eigen::Matrix3d metric(const Q& p) const {
    const Eigen::Matrix3d m = m_base->metric(p).template cast<double>();
    if (m_all.empty())
      return m;
    const double f = factor(as_array(p));
    return m / (f * f);
  }

private:
  double base_spacing(const std::array<double, 3>& p) const {
    return CGAL::to_double(m_base->spacing(Point_3(p[0], p[1], p[2])));
  }
  static std::array<double, 3> as_array(const Point_3& p) {
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }

  const Base* m_base;
  internal::Zone_set m_all;       // every zone
  internal::Zone_set m_curvature; // the zones that bound the curvature's refinement
  double m_curvature_aspect = 1.5;
  double m_curvature_floor = 0;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
