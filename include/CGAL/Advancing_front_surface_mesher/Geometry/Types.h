// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_TYPES_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_TYPES_H

// Deprecated: the coordinate and parameter types are the package's, not the native geometry's;
// include <CGAL/Advancing_front_surface_mesher/Types.h>. Kept for one release.
#include <CGAL/Advancing_front_surface_mesher/Types.h>

#endif // CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_TYPES_H
