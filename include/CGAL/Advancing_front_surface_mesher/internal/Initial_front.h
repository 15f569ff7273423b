// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_INITIAL_FRONT_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_INITIAL_FRONT_H

// A face's initial front: its loops walked coedge by coedge in loop direction, each coedge
// contributing its edge's nodes (shared with the other face of the edge) at the parameters of
// its own parameter curve. Seams thus appear twice, once per side of the period; a degenerate
// edge (a pole) gets as many parameter-space nodes as a ring of target-size edges around the
// pole needs, all on the pole's vertex.

#include <CGAL/Advancing_front_surface_mesher/internal/Curve_discretizer.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Face_geometry.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Face_mesh.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Union_find.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The B-rep edge segment a front side lies on: segment k joins nodes k and k + 1 of the edge.
struct Segment_source {
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::size_t edge = none, segment = none;
};

/// Where the nodes of the B-rep's vertices and edges are in the global vertex numbering:
/// vertices first, then the interior nodes of every edge in edge order.
struct Boundary_numbering {
  std::vector<Edge_discretization> edges;
  std::vector<std::size_t> edge_offset; // first global id of an edge's interior nodes
  std::size_t number_of_vertices = 0;
  std::size_t total = 0;
  // The mesh vertex of each B-rep vertex: the two ends of a degenerate edge (a pole reached
  // from two vertices) are one point, so one vertex.
  std::vector<std::size_t> vertex;

  std::size_t vertex_id(std::size_t v) const { return v < vertex.size() ? vertex[v] : v; }
  /// The global id of node k of the edge `e` from B-rep vertex `source` to `target`: its ends
  /// are the vertices' mesh vertices, its interior nodes are numbered after them.
  std::size_t node_id(std::size_t e, std::size_t k, std::size_t source, std::size_t target) const {
    return k == 0                       ? vertex_id(source)
           : k + 1 == edges[e].t.size() ? vertex_id(target)
                                        : edge_offset[e] + k - 1;
  }
};

/// The mesh vertex of each B-rep vertex, the ends of every degenerate edge joined (the
/// smallest id represents them).
template <class Traits>
std::vector<std::size_t> pole_vertex_ids(const Traits& tr) {
  Union_find sets(tr.number_of_vertices());
  for (auto e : tr.edges())
    if (tr.is_degenerate(e))
      sets.join(tr.source(e).id(), tr.target(e).id());
  return sets.roots();
}

template <class Traits, class Sizing>
class Initial_front_builder {
public:
  using Geometry = Face_geometry<Traits, Sizing>;
  using Coedge_index = typename Traits::Coedge_index;

  Initial_front_builder(const Geometry& g, const Boundary_numbering& num) : m_g(g), m_num(num) {}

  /// Fills `mesh.nodes` with the boundary nodes and returns the front's sides; `sources`, when
  /// given, receives for each side the edge segment it is (no_segment on a pole).
  std::vector<std::array<std::uint32_t, 2>>
  build(Face_mesh& mesh, std::vector<Segment_source>* sources = nullptr) const {
    const Traits& tr = m_g.traits();
    std::vector<std::array<std::uint32_t, 2>> sides;
    for (std::size_t l = 0; l < tr.number_of_loops(m_g.face()); ++l) {
      const std::uint32_t first = std::uint32_t(mesh.nodes.size());
      for (Coedge_index c : tr.loop(m_g.face(), l))
        add_coedge(c, mesh, sources);
      const std::uint32_t last = std::uint32_t(mesh.nodes.size());
      for (std::uint32_t i = first; i < last; ++i)
        sides.push_back({i, i + 1 < last ? i + 1 : first});
    }
    mesh.boundary_nodes = mesh.nodes.size();
    snap_touching_loops(mesh);
    return sides;
  }

private:
  // Loops that touch at a B-rep vertex reach it through different parameter curves, which end
  // a rounding error apart: one point for all of them, so that their sides meet there instead
  // of crossing next to it. Copies far apart (across a seam or a pole) stay apart.
  void snap_touching_loops(Face_mesh& mesh) const {
    const Parameter_box& b = m_g.box();
    const double tol = 1e-7 * std::hypot(b.u.length(), b.v.length());
    std::unordered_map<std::size_t, std::vector<std::uint32_t>> at;
    for (std::uint32_t i = 0; i < mesh.nodes.size(); ++i)
      if (mesh.nodes[i].vertex < m_num.number_of_vertices)
        at[mesh.nodes[i].vertex].push_back(i);
    for (auto& [vertex, nodes] : at)
      for (std::size_t k = 1; k < nodes.size(); ++k)
        for (std::size_t j = 0; j < k; ++j)
          if ((mesh.nodes[nodes[k]].uv - mesh.nodes[nodes[j]].uv).norm() <= tol) {
            mesh.nodes[nodes[k]].uv = mesh.nodes[nodes[j]].uv;
            break;
          }
  }

  Vec2 uv(Coedge_index c, double t) const {
    const auto p = m_g.traits().parameter_point(c, t);
    return Vec2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  }

  // The coedge's nodes in loop order, without its last one (the next coedge's first); each
  // node starts a side, whose segment goes to `sources`.
  void add_coedge(Coedge_index c, Face_mesh& mesh, std::vector<Segment_source>* sources) const {
    const Traits& tr = m_g.traits();
    const auto e = tr.edge(c);
    const bool rev = tr.is_reversed(c);
    if (tr.is_degenerate(e)) {
      const std::size_t before = mesh.nodes.size();
      add_pole(c, mesh);
      if (sources)
        sources->resize(sources->size() + mesh.nodes.size() - before, Segment_source());
      return;
    }
    const Edge_discretization& d = m_num.edges[e.id()];
    const std::size_t n = d.t.size();
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const std::size_t i = rev ? n - 1 - k : k;
      const std::size_t vertex = m_num.node_id(e.id(), i, tr.source(e).id(), tr.target(e).id());
      const Vec2 p = uv(c, d.t[i]);
      mesh.nodes.push_back({p, d.points[i], vertex, m_g.natural_normal(p)});
      if (sources)
        sources->push_back({std::size_t(e.id()), rev ? i - 1 : i});
    }
  }

  void add_pole(Coedge_index c, Face_mesh& mesh) const {
    const Traits& tr = m_g.traits();
    const auto e = tr.edge(c);
    const auto [r0, r1] = tr.parameter_range(e);
    const double t0 = CGAL::to_double(r0), t1 = CGAL::to_double(r1);
    const bool rev = tr.is_reversed(c);
    const Vec3 pole = to_vec3(tr.point(tr.source(e)));
    const std::size_t k = pole_segments(c, t0, t1, pole);
    for (std::size_t j = 0; j < k; ++j) {
      const double s = double(j) / k;
      const double t = rev ? t1 + (t0 - t1) * s : t0 + (t1 - t0) * s;
      const Vec2 p = uv(c, t);
      mesh.nodes.push_back({p, pole, m_num.vertex_id(tr.source(e).id()), m_g.natural_normal(p)});
    }
  }

  // The number of target-size edges on the ring at one target length from the pole: the
  // parameter curve moved into the face until its points are h away from the pole.
  std::size_t pole_segments(Coedge_index c, double t0, double t1, const Vec3& pole) const {
    const double h = m_g.spacing(pole);
    const Vec2 a = uv(c, t0), b = uv(c, t1);
    Vec2 inward(-(b - a).y(), (b - a).x());
    if (m_g.traits().is_reversed(c))
      inward = -inward;
    if (!(inward.norm() > 0))
      return 3;
    inward.normalize();
    const Parameter_box& box = m_g.box();
    const double span =
        std::abs(inward.x()) * box.u.length() + std::abs(inward.y()) * box.v.length();
    const Vec2 m = uv(c, 0.5 * (t0 + t1));
    double lo = 0, hi = span;
    if ((m_g.point(m + hi * inward) - pole).norm() < h)
      return 3; // the whole face is within one target length of the pole
    for (int it = 0; it < 60; ++it) {
      const double x = 0.5 * (lo + hi);
      ((m_g.point(m + x * inward) - pole).norm() < h ? lo : hi) = x;
    }
    double ring = 0;
    const int n = 64;
    Vec3 prev = m_g.point(uv(c, t0) + hi * inward);
    for (int j = 1; j <= n; ++j) {
      const Vec3 q = m_g.point(uv(c, t0 + (t1 - t0) * j / n) + hi * inward);
      ring += (q - prev).norm();
      prev = q;
    }
    return std::max<std::size_t>(3, std::size_t(std::lround(ring / h)));
  }

  const Geometry& m_g;
  const Boundary_numbering& m_num;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
