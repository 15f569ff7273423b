// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_H

/// \file Advancing_front_surface_mesher.h
/// The package's entry header: the concepts' models (native B-rep geometry and its traits, the
/// size specifications, the front priorities, the default visitor) and B-rep validation.

#include <CGAL/Advancing_front_surface_mesher/Brep_validation.h>
#include <CGAL/Advancing_front_surface_mesher/Front_priority.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Brep_3.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Brep_builders.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Native_brep_traits_3.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_visitor.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Uniform_mesh_size_3.h>

#endif
