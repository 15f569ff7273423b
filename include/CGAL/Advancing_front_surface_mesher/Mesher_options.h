// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_MESHER_OPTIONS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_MESHER_OPTIONS_H

#include <CGAL/Advancing_front_surface_mesher/Mesher_result.h>
#include <CGAL/Advancing_front_surface_mesher/parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <cstddef>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// \ingroup PkgAdvancingFrontSurfaceMesherRef
/// The options of each face's meshing, in one place: `mesher_options()` reads them from the
/// named parameters of `advancing_front_surface_mesh()`, and `Advancing_front_mesher` hands them
/// to its per-face steps (front, fallback, enhancer).
struct Mesher_options {
  /// `ideal_point_method`: how the apex of each front side's triangle is placed.
  Ideal_point_method ideal_point = Ideal_point_method::improved;
  /// `enhance`: swaps and smoothing after a face's front closed.
  bool enhance = true;
  /// The front steps allowed per face; 0 (default): twenty times the face's expected triangle
  /// count. Not a named parameter: a test's way to make a front stop.
  std::size_t max_steps = 0;
  /// `check_3d_everywhere`: every candidate triangle also checked in 3D, not only where the
  /// parametrization is distorted.
  bool check_3d_everywhere = false;
};

/// The options the named parameters `np` set, the others at their defaults.
template <class NamedParameters>
Mesher_options mesher_options(const NamedParameters& np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Mesher_options o;
  o.ideal_point =
      choose_parameter(get_parameter(np, internal_np::ideal_point_method), o.ideal_point);
  o.enhance = choose_parameter(get_parameter(np, internal_np::enhance), o.enhance);
  o.check_3d_everywhere =
      choose_parameter(get_parameter(np, internal_np::check_3d_everywhere), o.check_3d_everywhere);
  return o;
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
