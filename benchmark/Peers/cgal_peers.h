// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

// The types the CGAL peers share, and the parametric Delaunay baseline, which is compiled on
// its own with CGAL's assertions on (a violated one fails its face instead of crashing).

#ifndef CGAL_AFSM_BENCHMARK_CGAL_PEERS_H
#define CGAL_AFSM_BENCHMARK_CGAL_PEERS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <TopoDS_Shape.hxx>

#include <cstddef>

namespace afsm_peers {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

/// Mesh_2 in each face's parameter plane (scaled by the first derivatives at its middle so
/// that `h` applies), lifted to the surface; the edges are divided once so that faces share
/// their points. A face whose refinement fails is left out and counted in `failed_faces`.
Mesh parametric_delaunay(const TopoDS_Shape& shape, double h, std::size_t& failed_faces);

} // namespace afsm_peers

#endif
