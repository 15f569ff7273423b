// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_PERIODICITY_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_PERIODICITY_H

#include <CGAL/Advancing_front_surface_mesher/Types.h>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The periodicity part of the surface interface, for surfaces whose periodic directions are
/// angles (period 2 pi). A surface class derives from it.
template <bool U, bool V>
struct Angular_periodicity {
  static constexpr bool is_u_periodic() { return U; }
  static constexpr bool is_v_periodic() { return V; }
  static constexpr double u_period() { return U ? two_pi : 0.0; }
  static constexpr double v_period() { return V ? two_pi : 0.0; }
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
