// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_HOLE_CLOSER_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_HOLE_CLOSER_H

// The fallback that closes what the advancing front leaves: the remaining front sides are the
// constraints of a Delaunay triangulation in the face's metric (the parameter plane mapped
// linearly so that the metric at the holes' centre is the identity); the triangles on the left
// of the sides are the hole, refined by inserting the centroids of triangles longer than the
// local target length. A linear map with positive determinant keeps orientations, so the
// triangles are counter-clockwise in the parameter plane as the front's are. The front sides
// must come out as edges (no side split, none crossed), or the holes are left as they were.

#include <CGAL/Advancing_front_surface_mesher/internal/Advancing_front.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Face_mesh.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Triangle_quality.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

template <class Geometry>
class Hole_closer {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<
      K, CGAL::Triangulation_face_base_with_info_2<int, K>>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt =
      CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
  using Vh = typename Cdt::Vertex_handle;
  using Fh = typename Cdt::Face_handle;

public:
  using Sides = std::vector<std::array<std::uint32_t, 2>>;

  Hole_closer(const Geometry& g, Face_mesh& mesh) : m_g(g), m_mesh(mesh) {}

  /// Closes the region on the left of `sides` (closed loops of the front, no two crossing),
  /// adding interior nodes to `mesh.nodes` and triangles to `mesh.triangles`. Returns false,
  /// with the mesh untouched, where the sides do not bound a region the triangulation can keep.
  bool close(const Sides& sides) {
    if (sides.size() < 3)
      return false;
    const std::size_t nodes0 = m_mesh.nodes.size(), triangles0 = m_mesh.triangles.size();
    try {
      if (build(sides) && mark(sides) && refine(sides) && emit())
        return true;
    } catch (const typename Cdt::Intersection_of_constraints_exception&) {
      m_why = "two front sides cross";
    }
    m_mesh.nodes.resize(nodes0);
    m_mesh.triangles.resize(triangles0);
    return false;
  }

  std::size_t added_nodes() const { return m_added; }
  /// Why close() returned false.
  const std::string& failure() const { return m_why; }

private:
  K::Point_2 mapped(const Vec2& uv) const {
    const Vec2 x = m_map * (uv - m_origin);
    return K::Point_2(x.x(), x.y());
  }

  // The map: the Cholesky factor of the metric at the mean of the sides' nodes, so that unit
  // length there is the target length.
  bool build(const Sides& sides) {
    Vec2 c = Vec2::Zero();
    for (const auto& s : sides)
      c += m_mesh.nodes[s[0]].uv;
    c /= double(sides.size());
    m_origin = c;
    const Eigen::Matrix2d m = m_g.local_metric(c).uv;
    const Eigen::LLT<Eigen::Matrix2d> llt(m);
    m_map = llt.matrixU();
    if (llt.info() != Eigen::Success || !m.allFinite() || !(m_map.determinant() > 0))
      return fail("no metric at the holes' centre");
    for (const auto& s : sides)
      m_keys.push_back(directed_key(s[0], s[1]));
    std::sort(m_keys.begin(), m_keys.end());
    m_vertex.assign(m_mesh.nodes.size(), Vh());
    for (const auto& s : sides)
      for (std::uint32_t i : s) {
        if (m_vertex[i] != Vh())
          continue;
        const std::size_t before = m_cdt.number_of_vertices();
        const Vh v = m_cdt.insert(mapped(m_mesh.nodes[i].uv));
        m_vertex[i] = v;
        if (m_cdt.number_of_vertices() > before) { // a vertex's info starts undefined
          v->info() = i + 1;
          continue;
        }
        // Loops touching at a B-rep vertex bring it twice: one point, one mesh vertex.
        const std::size_t other = m_mesh.nodes[v->info() - 1].vertex;
        if (other == no_vertex || other != m_mesh.nodes[i].vertex)
          return fail("two front nodes at one point of the parameter plane");
      }
    const std::size_t vertices = m_cdt.number_of_vertices();
    for (const auto& s : sides)
      if (m_vertex[s[0]] != m_vertex[s[1]])
        m_cdt.insert_constraint(m_vertex[s[0]], m_vertex[s[1]]);
    if (m_cdt.number_of_vertices() != vertices)
      return fail("a front node lies on a front side");
    return true;
  }

  bool fail(const char* why) {
    m_why = why;
    return false;
  }

  // The face on the left of side (a, b), or null when a-b is not an edge.
  Fh left_face(std::uint32_t a, std::uint32_t b) const {
    Fh f;
    int i;
    if (!m_cdt.is_edge(m_vertex[a], m_vertex[b], f, i))
      return Fh();
    return f->vertex(Cdt::ccw(i)) == m_vertex[a] ? f : f->neighbor(i);
  }

  // Floods the hole from the faces on the left of the sides, across unconstrained edges; the
  // flood must stay finite and leave the faces on the sides' right outside.
  bool mark(const Sides& sides) {
    for (Fh f : m_cdt.all_face_handles())
      f->info() = 0;
    std::vector<Fh> stack;
    for (const auto& s : sides) {
      const Fh f = left_face(s[0], s[1]);
      if (f == Fh())
        return fail("a front side is not an edge of the triangulation");
      stack.push_back(f);
    }
    while (!stack.empty()) {
      const Fh f = stack.back();
      stack.pop_back();
      if (f->info() == 1)
        continue;
      if (m_cdt.is_infinite(f))
        return fail("the front does not enclose its holes");
      f->info() = 1;
      for (int i = 0; i < 3; ++i)
        if (!f->is_constrained(i) && f->neighbor(i)->info() == 0)
          stack.push_back(f->neighbor(i));
    }
    // A side whose reverse is a side too (a slit) has the hole on both sides.
    for (const auto& s : sides) {
      const Fh right = left_face(s[1], s[0]);
      if (right != Fh() && right->info() == 1 &&
          !std::binary_search(m_keys.begin(), m_keys.end(), directed_key(s[1], s[0])))
        return fail("the front's sides do not agree on the holes' side");
    }
    return true;
  }

  std::uint32_t node_of(Vh v) const { return v->info() - 1; }

  static double metric_length(const Eigen::Matrix2d& m, const Vec2& d) {
    return std::sqrt(std::max(d.dot(m * d), 0.0));
  }

  // Centroids of hole triangles with an edge longer than 1.5 target lengths, kept at half a
  // length from the triangle's corners, in rounds, up to a bound on the number of nodes.
  bool refine(const Sides& sides) {
    const std::size_t limit = node_budget(sides);
    for (int round = 0; round < 64; ++round) {
      std::vector<Vec2> add;
      for (Fh f : m_cdt.finite_face_handles()) {
        if (f->info() != 1)
          continue;
        const Vec2 &a = uv_of(f->vertex(0)), &b = uv_of(f->vertex(1)), &c = uv_of(f->vertex(2));
        const Vec2 g = (a + b + c) / 3;
        const Eigen::Matrix2d m = m_g.local_metric(g).uv;
        const double longest =
            std::max({metric_length(m, b - a), metric_length(m, c - b), metric_length(m, a - c)});
        if (!(longest > 1.5))
          continue;
        if (metric_length(m, g - a) > 0.5 && metric_length(m, g - b) > 0.5 &&
            metric_length(m, g - c) > 0.5)
          add.push_back(g);
      }
      if (add.empty())
        return true;
      for (const Vec2& uv : add) {
        if (m_added >= limit) // the faces the last insertions made are not marked yet
          return mark(sides);
        const std::size_t before = m_cdt.number_of_vertices();
        const Vh v = m_cdt.insert(mapped(uv));
        if (m_cdt.number_of_vertices() == before)
          continue;
        const std::uint32_t id = std::uint32_t(m_mesh.nodes.size());
        m_mesh.nodes.push_back({uv, m_g.point(uv), no_vertex, m_g.natural_normal(uv)});
        v->info() = id + 1;
        ++m_added;
      }
      if (!mark(sides))
        return false;
    }
    return true;
  }

  // Twice the nodes the holes' area asks for in the metric (the integral of sqrt(det M) over
  // the unit triangle's area), so that a tiny metric cannot make the refinement endless.
  std::size_t node_budget(const Sides& sides) const {
    double area = 0;
    for (Fh f : m_cdt.finite_face_handles()) {
      if (f->info() != 1)
        continue;
      const Vec2 &a = uv_of(f->vertex(0)), &b = uv_of(f->vertex(1)), &c = uv_of(f->vertex(2));
      const Eigen::Matrix2d m = m_g.local_metric((a + b + c) / 3).uv;
      const Vec2 u = b - a, v = c - a;
      area +=
          0.5 * std::abs(u.x() * v.y() - u.y() * v.x()) * std::sqrt(std::max(m.determinant(), 0.0));
    }
    const double triangles = area / 0.4330127018922193;
    return std::size_t(std::min(1e8, triangles + 4.0 * double(sides.size()) + 1000));
  }

  const Vec2& uv_of(Vh v) const { return m_mesh.nodes[node_of(v)].uv; }

  bool emit() {
    for (Fh f : m_cdt.finite_face_handles()) {
      if (f->info() != 1)
        continue;
      const std::uint32_t a = node_of(f->vertex(0)), b = node_of(f->vertex(1)),
                          c = node_of(f->vertex(2));
      if (!left_turn(m_mesh.nodes[a].uv, m_mesh.nodes[b].uv, m_mesh.nodes[c].uv))
        return fail("a closing triangle is flat in the parameter plane");
      m_mesh.triangles.push_back({a, b, c});
    }
    return true;
  }

  const Geometry& m_g;
  Face_mesh& m_mesh;
  Cdt m_cdt;
  std::vector<Vh> m_vertex;
  std::vector<std::uint64_t> m_keys; // the sides, sorted
  Vec2 m_origin = Vec2::Zero();
  Eigen::Matrix2d m_map = Eigen::Matrix2d::Identity();
  std::size_t m_added = 0;
  std::string m_why;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
