// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_REFINEMENT_ZONE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_REFINEMENT_ZONE_H

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A ball, or a capsule around a segment, in which a size specification is scaled down: by
/// `factor` within `radius` of `centre` (of the segment from `centre` to `end`), growing
/// linearly back to the base size at `reach` (twice the radius when 0): a graded transition,
/// not a jump of the size.
struct Refinement_zone {
  std::array<double, 3> centre{};
  double radius = 0;
  double factor = 1; ///< in (0, 1]
  double reach = 0;  ///< > radius; 0: 2 radius
  std::optional<std::array<double, 3>> end;
  /// The factor on the size the curvature's refinement is bounded by, in (0, 1]: where two
  /// meshes cut each other their chords must come closer to the surfaces (the mesher sets it);
  /// across a thin face only the triangles' length across matters (1, the default).
  double curvature_factor = 1;
  /// The smallest size the zone asks for, in the model's units (0: none). A factor measured where
  /// the base size is large would otherwise bring it down as far where the base is small already
  /// (an automatic size dips at a thin face's samples): the zone asks for a length, not a ratio.
  double min_size = 0;

  Refinement_zone() = default;
  Refinement_zone(const std::array<double, 3>& c, double r, double f, double out = 0)
      : centre(c), radius(r), factor(f), reach(out) {}

  double outer() const { return reach > radius ? reach : 2 * radius; }
  /// The distance from p to the zone's ball centre or segment.
  double distance(const std::array<double, 3>& p) const {
    std::array<double, 3> q = centre;
    if (end) {
      double d[3], t = 0, dd = 0;
      for (int i = 0; i < 3; ++i) {
        d[i] = (*end)[i] - centre[i];
        t += (p[i] - centre[i]) * d[i];
        dd += d[i] * d[i];
      }
      t = dd > 0 ? std::clamp(t / dd, 0.0, 1.0) : 0.0;
      for (int i = 0; i < 3; ++i)
        q[i] += t * d[i];
    }
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                     (p[2] - q[2]) * (p[2] - q[2]));
  }
  /// The factor the zone gives at p (1 beyond its reach), where the base size is h.
  double factor_at(const std::array<double, 3>& p,
                   double h = std::numeric_limits<double>::infinity()) const {
    const double d = distance(p), r = outer();
    if (d >= r)
      return 1;
    const double f = d <= radius ? factor : factor + (1 - factor) * (d - radius) / (r - radius);
    return min_size > 0 ? std::clamp(min_size / h, f, 1.0) : f;
  }
  /// The box of the points it reaches.
  CGAL::Bbox_3 bbox() const { return bbox(outer()); }
  /// The box of the points within r of its centre or segment.
  CGAL::Bbox_3 bbox(double r) const {
    const std::array<double, 3>& e = end ? *end : centre;
    return CGAL::Bbox_3(std::min(centre[0], e[0]) - r, std::min(centre[1], e[1]) - r,
                        std::min(centre[2], e[2]) - r, std::max(centre[0], e[0]) + r,
                        std::max(centre[1], e[1]) + r, std::max(centre[2], e[2]) + r);
  }
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_REFINEMENT_ZONE_H
