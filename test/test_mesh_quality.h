// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the tests: the shape of a meshed face graph's triangles.

#ifndef CGAL_AFSM_TEST_MESH_QUALITY_H
#define CGAL_AFSM_TEST_MESH_QUALITY_H

#include <CGAL/Advancing_front_surface_mesher/Types.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Triangle_quality.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

namespace afsm_test {

/// The corners of face f of mesh m.
template <class Mesh>
std::array<CGAL::Advancing_front_surface_mesher::Vec3, 3>
triangle_points(const Mesh& m, typename Mesh::Face_index f) {
  std::array<CGAL::Advancing_front_surface_mesher::Vec3, 3> p;
  int k = 0;
  for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
    p[k++] =
        CGAL::Advancing_front_surface_mesher::Vec3(m.point(v).x(), m.point(v).y(), m.point(v).z());
  return p;
}

/// The triangles of a mesh with gamma below `g`, and the smallest gamma.
template <class Mesh>
std::pair<std::size_t, double> poor_triangles(const Mesh& m, double g) {
  std::size_t n = 0;
  double worst = 1;
  for (auto f : m.faces()) {
    const auto p = triangle_points(m, f);
    const double q =
        CGAL::Advancing_front_surface_mesher::internal::gamma_quality(p[0], p[1], p[2]);
    n += q < g;
    worst = std::min(worst, q);
  }
  return {n, worst};
}

} // namespace afsm_test

#endif
