// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_POINT_SOURCE_MESH_SIZE_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_POINT_SOURCE_MESH_SIZE_3_H

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// \ingroup PkgAdvancingFrontSurfaceMesherSizing
/// A background size refined by one point source in the FLITE convention: the size is `delta`
/// within the inner radius `r1` of the source and doubles with every further `r2 - r1` of
/// distance, until it reaches the background size.
/// \cgalModels{MeshSizeSpecification_3}
template <class Kernel>
class Point_source_mesh_size_3 {
public:
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;

  Point_source_mesh_size_3(FT background, const Point_3& source, FT delta, FT r1, FT r2)
      : m_bg(background), m_c(source), m_delta(delta), m_r1(r1), m_r2(r2) {
    auto positive = [](FT x) { return x > 0 && std::isfinite(CGAL::to_double(x)); };
    if (!positive(background))
      throw std::invalid_argument("point source: the background size must be positive");
    if (!positive(delta))
      throw std::invalid_argument("point source: the source size must be positive");
    if (!(r1 >= 0) || !(r2 > r1) || !std::isfinite(CGAL::to_double(r2)))
      throw std::invalid_argument("point source: radii must satisfy 0 <= r1 < r2");
  }

  FT spacing(const Point_3& p) const {
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, m_c)));
    const double r1 = CGAL::to_double(m_r1), r2 = CGAL::to_double(m_r2);
    const double s = CGAL::to_double(m_delta) * std::exp2(std::max(0.0, d - r1) / (r2 - r1));
    return std::min(FT(s), m_bg);
  }
  FT min_spacing() const { return std::min(m_delta, m_bg); }
  /// The size at the point of the box nearest to the source.
  FT min_spacing(const CGAL::Bbox_3& b) const {
    const Point_3 q(std::clamp(CGAL::to_double(m_c.x()), b.xmin(), b.xmax()),
                    std::clamp(CGAL::to_double(m_c.y()), b.ymin(), b.ymax()),
                    std::clamp(CGAL::to_double(m_c.z()), b.zmin(), b.zmax()));
    return spacing(q);
  }

private:
  FT m_bg;
  Point_3 m_c;
  FT m_delta, m_r1, m_r2;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
