// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_FRAME_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_FRAME_H

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <Eigen/Geometry>

#include <stdexcept>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A right-handed orthonormal frame: the placement of an analytic surface. `z` is the normal of a
/// plane or the axis of a surface of revolution; `x` is where the angle u = 0 lies.
struct Frame {
  Vec3 origin = Vec3::Zero();
  Vec3 x = Vec3::UnitX();
  Vec3 y = Vec3::UnitY();
  Vec3 z = Vec3::UnitZ();

  Frame() = default;
  /// `x_direction` is made orthogonal to `z_axis`; both must be non-zero and not parallel.
  Frame(const Vec3& o, const Vec3& z_axis, const Vec3& x_direction) : origin(o) {
    const double zn = z_axis.norm();
    if (!(zn > 0))
      throw std::invalid_argument("frame axis must be non-zero");
    z = z_axis / zn;
    const Vec3 xo = x_direction - x_direction.dot(z) * z;
    if (!(xo.norm() > 1e-12 * x_direction.norm()))
      throw std::invalid_argument("frame x direction must not be parallel to its axis");
    x = xo.normalized();
    y = z.cross(x);
  }

  /// Coordinates of p in the frame.
  Vec3 local(const Vec3& p) const {
    const Vec3 q = p - origin;
    return Vec3(q.dot(x), q.dot(y), q.dot(z));
  }
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
