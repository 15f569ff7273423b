// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_BREP_INDEX_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_BREP_INDEX_H

#include <cstddef>
#include <limits>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A typed index into one kind of B-rep entity: distinct types keep a face id from being
/// passed where an edge id is expected, and let `point(v)`, `point(e, t)` and `point(f, uv)`
/// be overloads.
template <class Tag>
class Brep_index {
public:
  constexpr Brep_index() = default;
  constexpr explicit Brep_index(std::size_t i) : m_i(i) {}
  constexpr std::size_t id() const { return m_i; }
  constexpr bool is_valid() const { return m_i != std::numeric_limits<std::size_t>::max(); }
  friend constexpr bool operator==(Brep_index a, Brep_index b) { return a.m_i == b.m_i; }
  friend constexpr bool operator!=(Brep_index a, Brep_index b) { return a.m_i != b.m_i; }
  friend constexpr bool operator<(Brep_index a, Brep_index b) { return a.m_i < b.m_i; }

private:
  std::size_t m_i = std::numeric_limits<std::size_t>::max();
};

namespace internal {
struct Vertex_tag {};
struct Edge_tag {};
struct Coedge_tag {};
struct Face_tag {};
} // namespace internal

/// The indices every model of `BrepMeshingTraits_3` in this package uses.
using Brep_vertex_index = Brep_index<internal::Vertex_tag>;
using Brep_edge_index = Brep_index<internal::Edge_tag>;
using Brep_coedge_index = Brep_index<internal::Coedge_tag>;
using Brep_face_index = Brep_index<internal::Face_tag>;

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_SURFACE_MESHER_BREP_INDEX_H
