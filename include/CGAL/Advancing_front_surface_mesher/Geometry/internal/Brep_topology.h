// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_BREP_TOPOLOGY_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_BREP_TOPOLOGY_H

// The topology of a B-rep as every model of BrepMeshingTraits_3 in this package answers it:
// the entity counts, the faces' loops of coedges, each coedge's edge, face and direction, each
// edge's ends and uses. A traits class derives from it, fills it once from its CAD source and
// supplies the geometry; the queries (loops, start vertex, seam mate, seam) are written once.

#include <CGAL/Advancing_front_surface_mesher/Brep_index.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Index_range.h>

#include <CGAL/assertions.h>

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

class Brep_topology {
public:
  using Vertex_index = Brep_vertex_index;
  using Edge_index = Brep_edge_index;
  using Coedge_index = Brep_coedge_index;
  using Face_index = Brep_face_index;
  using Vertex_range = Index_range<Vertex_index>;
  using Edge_range = Index_range<Edge_index>;
  using Face_range = Index_range<Face_index>;
  using Coedge_range = std::vector<Coedge_index>;

  Vertex_range vertices() const { return Vertex_range(m_vertices); }
  Edge_range edges() const { return Edge_range(m_edges.size()); }
  Face_range faces() const { return Face_range(m_faces.size()); }
  std::size_t number_of_vertices() const { return m_vertices; }
  std::size_t number_of_edges() const { return m_edges.size(); }
  std::size_t number_of_faces() const { return m_faces.size(); }

  std::size_t number_of_loops(Face_index f) const { return m_faces[f.id()].loops.size(); }
  /// The `i`-th loop of face `f` (the first is the outer one), the face on its left.
  const Coedge_range& loop(Face_index f, std::size_t i) const {
    return m_faces[f.id()].loops.at(i);
  }
  const Coedge_range& coedges(Edge_index e) const { return m_edges[e.id()].coedges; }
  Edge_index edge(Coedge_index c) const { return m_coedges[c.id()].edge; }
  Face_index face(Coedge_index c) const { return m_coedges[c.id()].face; }
  bool is_reversed(Coedge_index c) const { return m_coedges[c.id()].reversed; }
  /// The vertex the loop leaves from along this coedge, and the one it arrives at.
  Vertex_index start_vertex(Coedge_index c) const {
    const Coedge& ce = m_coedges[c.id()];
    return ce.reversed ? m_edges[ce.edge.id()].target : m_edges[ce.edge.id()].source;
  }
  Vertex_index end_vertex(Coedge_index c) const {
    const Coedge& ce = m_coedges[c.id()];
    return ce.reversed ? m_edges[ce.edge.id()].source : m_edges[ce.edge.id()].target;
  }
  /// The other use of a seam edge by the same face, if this coedge is on a seam.
  std::optional<Coedge_index> seam_mate(Coedge_index c) const {
    const Coedge& ce = m_coedges[c.id()];
    for (Coedge_index o : m_edges[ce.edge.id()].coedges)
      if (o != c && m_coedges[o.id()].face == ce.face)
        return o;
    return std::nullopt;
  }
  bool is_seam(Coedge_index c) const { return seam_mate(c).has_value(); }
  bool is_seam(Edge_index e, Face_index f) const {
    int n = 0;
    for (Coedge_index o : m_edges[e.id()].coedges)
      n += m_coedges[o.id()].face == f;
    return n >= 2;
  }
  bool is_degenerate(Edge_index e) const { return m_edges[e.id()].degenerate; }
  Vertex_index source(Edge_index e) const { return m_edges[e.id()].source; }
  Vertex_index target(Edge_index e) const { return m_edges[e.id()].target; }
  bool is_reversed(Face_index f) const { return m_faces[f.id()].reversed; }

protected:
  // Building, by the deriving traits class.
  void set_number_of_vertices(std::size_t n) { m_vertices = n; }
  Edge_index add_topology_edge(Vertex_index source, Vertex_index target, bool degenerate) {
    CGAL_precondition(source.id() < m_vertices && target.id() < m_vertices);
    m_edges.push_back({source, target, degenerate, {}});
    return Edge_index(m_edges.size() - 1);
  }
  Face_index add_topology_face(bool reversed) {
    m_faces.push_back({reversed, {}});
    return Face_index(m_faces.size() - 1);
  }
  /// A use of edge `e` by face `f` (not yet in a loop), recorded among the edge's coedges.
  Coedge_index add_topology_coedge(Edge_index e, Face_index f, bool reversed) {
    CGAL_precondition(e.id() < m_edges.size() && f.id() < m_faces.size());
    const Coedge_index c(m_coedges.size());
    m_coedges.push_back({e, f, reversed});
    m_edges[e.id()].coedges.push_back(c);
    return c;
  }
  /// The uses of edge `e`, to edit while reading (a stretch of a loop dropped as a spike).
  Coedge_range& edge_coedges(Edge_index e) { return m_edges[e.id()].coedges; }
  void add_topology_loop(Face_index f, Coedge_range loop) {
    CGAL_precondition(f.id() < m_faces.size());
    m_faces[f.id()].loops.push_back(std::move(loop));
  }

private:
  struct Edge {
    Vertex_index source, target;
    bool degenerate;
    Coedge_range coedges;
  };
  struct Coedge {
    Edge_index edge;
    Face_index face;
    bool reversed;
  };
  struct Face {
    bool reversed;
    std::vector<Coedge_range> loops;
  };
  std::size_t m_vertices = 0;
  std::vector<Edge> m_edges;
  std::vector<Coedge> m_coedges;
  std::vector<Face> m_faces;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
