// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FACE_MESH_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FACE_MESH_H

// The mesh of one face as the per-face steps build it (initial front, triangulator, hole
// closer, enhancer) and the merge reads it.

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

constexpr std::size_t no_vertex = std::numeric_limits<std::size_t>::max();
constexpr std::uint32_t no_id = std::numeric_limits<std::uint32_t>::max();

/// A node of a face mesh: parameters, 3D point, and the global mesh vertex for boundary nodes
/// (interior nodes get theirs at the merge).
struct Face_node {
  Vec2 uv;
  Vec3 point;
  std::size_t vertex;
  Vec3 normal; // the surface's natural unit normal there, kept for orientation checks
};

using Triangle = std::array<std::uint32_t, 3>;

/// The mesh of one face in local node indices; triangles are counter-clockwise in parameter
/// space. The first `boundary_nodes` nodes are the initial front's.
struct Face_mesh {
  std::vector<Face_node> nodes;
  std::vector<Triangle> triangles;
  std::size_t boundary_nodes = 0;
};

/// Whether two nodes are copies of one mesh vertex (the two sides of a seam, a pole).
inline bool same_vertex(const Face_node& p, const Face_node& q) {
  return p.vertex != no_vertex && p.vertex == q.vertex;
}

/// The key of the undirected edge {a, b}.
inline std::uint64_t edge_key(std::uint64_t a, std::uint64_t b) {
  return a < b ? (a << 32 | b) : (b << 32 | a);
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
