// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_OCCT_BREP_TRAITS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_OCCT_BREP_TRAITS_H

// Deprecated: the traits are named like their native sibling, `Native_brep_traits_3`; include
// OCCT_brep_traits_3.h. Kept for one release.
#include <CGAL/Advancing_front_surface_mesher/OCCT/OCCT_brep_traits_3.h>

namespace CGAL {
namespace Advancing_front_surface_mesher {

template <class Kernel = CGAL::Exact_predicates_inexact_constructions_kernel>
using OCCT_brep_traits [[deprecated("use OCCT_brep_traits_3")]] = OCCT_brep_traits_3<Kernel>;

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_OCCT_BREP_TRAITS_H
