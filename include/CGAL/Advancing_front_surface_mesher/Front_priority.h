// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_FRONT_PRIORITY_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_FRONT_PRIORITY_H

// The models of the FrontPriority concept: which side of the advancing front is taken next.

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// What a front priority sees of a side of the front.
struct Front_side_info {
  double length;        ///< the side's length in 3D
  double target_length; ///< the size specification's spacing at the side
  std::size_t age;      ///< the triangulation step at which the side entered the front
  std::size_t id;       ///< a stable id, unique in the front: the final tie-break
};

/// \ingroup PkgAdvancingFrontSurfaceMesherPolicies
/// The classic strategy: the shortest side first, ties broken by id. In the vicinity of large
/// and small sides the small ones go first, which keeps large triangles from crossing the front.
/// \cgalModels{FrontPriority}
class Shortest_side_first {
public:
  using Key = std::pair<double, std::size_t>;
  Key operator()(const Front_side_info& s) const { return {s.length, s.id}; }
};

/// \ingroup PkgAdvancingFrontSurfaceMesherPolicies
/// The paper's improved strategy: side lengths are discretized into classes, and inside a class
/// the oldest side goes first, so that the front closes homogeneously and stays short. Class k
/// holds the sides with length / target length in [r^(k-1/2), r^(k+1/2)), r = `class_ratio`:
/// sides close to their target share class 0 whichever side of it they fall, and measuring
/// against the local target makes the classes mean the same in coarse and fine regions.
/// \cgalModels{FrontPriority}
class Old_sides_first {
public:
  using Key = std::tuple<long, std::size_t, std::size_t>;

  explicit Old_sides_first(double class_ratio = 1.25) : m_log_ratio(std::log(class_ratio)) {
    if (!(class_ratio > 1) || !std::isfinite(class_ratio))
      throw std::invalid_argument("Old_sides_first: the class ratio must be a number above 1");
  }

  Key operator()(const Front_side_info& s) const { return {length_class(s), s.age, s.id}; }

  long length_class(const Front_side_info& s) const {
    const double rel = s.length / s.target_length;
    if (!(rel > 0) || !std::isfinite(rel))
      return rel > 0 ? std::numeric_limits<long>::max() : std::numeric_limits<long>::min();
    return static_cast<long>(std::floor(std::log(rel) / m_log_ratio + 0.5));
  }

private:
  double m_log_ratio;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
