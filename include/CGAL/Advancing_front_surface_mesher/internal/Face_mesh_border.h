// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FACE_MESH_BORDER_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FACE_MESH_BORDER_H

// Whether a face's triangles fill the region of its initial front and nothing else: each front
// side is an edge of one triangle (on its left), and each other edge of a triangle is the
// reverse edge of exactly one other. A hole, a gap between the front's triangles and the
// fallback's, or a triangle laid twice breaks it, and the merged mesh would show free edges
// where the model has none.

#include <CGAL/Advancing_front_surface_mesher/internal/Face_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

inline bool fills_front(const std::vector<Face_node>& nodes, const std::vector<Triangle>& triangles,
                        const std::vector<std::array<std::uint32_t, 2>>& front) {
  // Two nodes of one mesh vertex at one point (loops touching at a B-rep vertex) are one node.
  std::vector<std::uint32_t> same(nodes.size()), shared;
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    same[i] = i;
    if (nodes[i].vertex != no_vertex)
      shared.push_back(i);
  }
  auto place = [&](std::uint32_t i) {
    return std::make_tuple(nodes[i].vertex, nodes[i].uv.x(), nodes[i].uv.y(), i);
  };
  std::sort(shared.begin(), shared.end(),
            [&](std::uint32_t a, std::uint32_t b) { return place(a) < place(b); });
  for (std::size_t k = 1; k < shared.size(); ++k) {
    const Face_node &a = nodes[shared[k - 1]], &b = nodes[shared[k]];
    if (a.vertex == b.vertex && a.uv == b.uv)
      same[shared[k]] = same[shared[k - 1]];
  }
  auto key = [&](std::uint32_t a, std::uint32_t b) {
    return std::uint64_t(same[a]) << 32 | same[b];
  };
  std::vector<std::uint64_t> edges, sides;
  edges.reserve(3 * triangles.size());
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k)
      edges.push_back(key(t[k], t[(k + 1) % 3]));
  sides.reserve(front.size());
  for (const auto& s : front)
    sides.push_back(key(s[0], s[1]));
  std::sort(edges.begin(), edges.end());
  std::sort(sides.begin(), sides.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end() ||
      std::adjacent_find(sides.begin(), sides.end()) != sides.end())
    return false;
  auto has = [](const std::vector<std::uint64_t>& v, std::uint64_t k) {
    return std::binary_search(v.begin(), v.end(), k);
  };
  for (std::uint64_t s : sides)
    if (!has(edges, s))
      return false;
  for (std::uint64_t e : edges) {
    if (has(sides, e))
      continue;
    const std::uint64_t back = e << 32 | e >> 32;
    if (!has(edges, back) || has(sides, back))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
