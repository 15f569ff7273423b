// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_UNIFORM_MESH_SIZE_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_UNIFORM_MESH_SIZE_3_H

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// \ingroup PkgAdvancingFrontSurfaceMesherSizing
/// The same target edge length everywhere.
/// \cgalModels{MeshSizeSpecification_3}
template <class Kernel>
class Uniform_mesh_size_3 {
public:
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  using Metric = Eigen::Matrix3d;

  explicit Uniform_mesh_size_3(FT size) : m_h(size) {
    if (!(size > 0) || !std::isfinite(CGAL::to_double(size)))
      throw std::invalid_argument("uniform mesh size must be a positive number, got " +
                                  std::to_string(CGAL::to_double(size)));
  }

  FT spacing(const Point_3&) const { return m_h; }
  FT min_spacing() const { return m_h; }
  FT min_spacing(const CGAL::Bbox_3&) const { return m_h; }
  /// The isotropic metric I / h^2: a vector of the target length has unit length in it.
  Metric metric(const Point_3&) const {
    const double h = CGAL::to_double(m_h);
    return Metric::Identity() / (h * h);
  }

private:
  FT m_h;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
