// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_MESH_QUALITY_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_MESH_QUALITY_H

// The figures a user grades a triangle mesh by, computed from an indexed triangle soup so that
// the same code grades any mesher's output: angles, gamma quantiles, edge lengths and their
// conformity to a target size, boundary and non-manifold edges, self-intersecting pairs. The
// definitions are those of the independent meshstat tool (gamma = 16 A^2 / (a b c (a + b + c))).

#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Union_find.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// Quantiles of a sample.
struct Quantiles {
  double min = 0, p1 = 0, p5 = 0, median = 0, mean = 0, max = 0;
};

/// The grades of a triangle mesh.
struct Mesh_quality {
  std::size_t vertices = 0, triangles = 0, edges = 0;
  std::size_t degenerate_triangles = 0;
  std::size_t boundary_edges = 0, nonmanifold_edges = 0;
  double min_angle = 0, max_angle = 0; ///< degrees, over all corners
  Quantiles gamma;
  double gamma_below_0_3 = 0; ///< share of triangles with gamma < 0.3
  Quantiles edge_length;
  /// Share of edges whose length over the local target lies in [1/sqrt 2, sqrt 2] (when a target
  /// was given).
  double size_conformity = -1;
  /// Edges by log2(length / target) in bins of `size_histogram_bin` from -2 to 2, with one bin
  /// more at each end for all shorter and all longer edges (empty without a target).
  std::vector<std::size_t> size_histogram;
  static constexpr double size_histogram_bin = 0.125;
  long self_intersecting_pairs = -1; ///< -1 when not computed
  /// Of those, the pairs inside one edge-connected component: defects of one body, as opposed
  /// to contacts between bodies of an assembly that touch in the CAD itself.
  long self_intersecting_pairs_within_component = -1;
};

namespace internal {

inline Quantiles quantiles_of(std::vector<double> v) {
  Quantiles q;
  if (v.empty())
    return q;
  std::sort(v.begin(), v.end());
  // The nearest of the n sorted values at f (n - 1): the convention of ../shared/tools/meshstat.
  const auto at = [&](double f) { return v[std::size_t(f * double(v.size() - 1) + 0.5)]; };
  q.min = v.front();
  q.max = v.back();
  q.p1 = at(0.01);
  q.p5 = at(0.05);
  q.median = at(0.5);
  double s = 0;
  for (double x : v)
    s += x;
  q.mean = s / double(v.size());
  return q;
}

/// An undirected mesh edge (a < b) and how many triangles run along it each way.
struct Edge_use {
  std::size_t a, b;
  int forward = 0, backward = 0; ///< a to b, b to a
  int total() const { return forward + backward; }
};

/// The edges of triangles given as half-edges (from, to), by one sort: no node per edge.
inline std::vector<Edge_use>
edge_uses(std::vector<std::pair<std::size_t, std::size_t>> half_edges) {
  for (auto& h : half_edges)
    h = h.first < h.second ? std::make_pair(2 * h.first, 2 * h.second)
                           : std::make_pair(2 * h.second + 1, 2 * h.first);
  // Encoded so that both directions sort together: (2 min [+1 when reversed], 2 max).
  std::sort(half_edges.begin(), half_edges.end(), [](const auto& x, const auto& y) {
    return std::make_pair(x.first / 2, x.second) < std::make_pair(y.first / 2, y.second);
  });
  std::vector<Edge_use> edges;
  for (const auto& h : half_edges) {
    const std::size_t a = h.first / 2, b = h.second / 2;
    if (edges.empty() || edges.back().a != a || edges.back().b != b)
      edges.push_back({a, b});
    ++(h.first % 2 ? edges.back().backward : edges.back().forward);
  }
  return edges;
}

inline double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

/// Gamma = 2 r_in / R_circ = 16 A^2 / (a b c (a + b + c)) of a triangle; 0 when degenerate.
inline double triangle_gamma(const std::array<double, 3>& p, const std::array<double, 3>& q,
                             const std::array<double, 3>& r) {
  const double a = distance(q, r), b = distance(r, p), c = distance(p, q);
  const double s = 0.5 * (a + b + c);
  const double area2 = std::max(0.0, s * (s - a) * (s - b) * (s - c)); // Heron: A^2
  return area2 > 0 ? 16 * area2 / (a * b * c * (a + b + c)) : 0;
}

/// The edge-connected component of each triangle (triangles sharing an edge are joined).
inline std::vector<std::size_t>
edge_components(const std::vector<std::array<std::size_t, 3>>& triangles) {
  Union_find sets(triangles.size());
  std::vector<std::array<std::size_t, 3>> edges; // (smaller, larger, triangle)
  edges.reserve(3 * triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = triangles[i][k], b = triangles[i][(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), i});
    }
  std::sort(edges.begin(), edges.end());
  for (std::size_t k = 1; k < edges.size(); ++k)
    if (edges[k][0] == edges[k - 1][0] && edges[k][1] == edges[k - 1][1])
      sets.join(edges[k][2], edges[k - 1][2]);
  return sets.roots();
}

/// The pairs of triangles (indices into `triangles`) that intersect other than along what they
/// share.
inline std::vector<std::pair<std::size_t, std::size_t>>
self_intersecting_pairs(const std::vector<std::array<double, 3>>& points,
                        const std::vector<std::array<std::size_t, 3>>& triangles) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  // Triangles are tested as a soup (each its own vertices) against an index of shared corners:
  // a pair sharing a corner or an edge is a neighbourhood, not an intersection, unless it folds.
  Mesh m;
  std::vector<Mesh::Vertex_index> vi;
  vi.reserve(points.size());
  for (const auto& p : points)
    vi.push_back(m.add_vertex(K::Point_3(p[0], p[1], p[2])));
  // A triangle that would make the mesh non-manifold gets corners of its own; pairs of such
  // triangles that share a vertex index are then contacts, not intersections, and are dropped.
  std::vector<std::size_t> of_face;
  std::vector<bool> detached;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const auto& t = triangles[i];
    Mesh::Face_index f = m.add_face(vi[t[0]], vi[t[1]], vi[t[2]]);
    const bool own_corners = f == Mesh::null_face();
    if (own_corners) {
      std::array<Mesh::Vertex_index, 3> own;
      for (int k = 0; k < 3; ++k) {
        const K::Point_3 p = m.point(vi[t[k]]); // a copy: adding a vertex may move the points
        own[k] = m.add_vertex(p);
      }
      f = m.add_face(own[0], own[1], own[2]);
    }
    if (std::size_t(f) >= of_face.size()) {
      of_face.resize(std::size_t(f) + 1, std::size_t(-1));
      detached.resize(std::size_t(f) + 1, false);
    }
    of_face[std::size_t(f)] = i;
    detached[std::size_t(f)] = own_corners;
  }
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const auto& [f, g] : pairs) {
    const std::size_t i = of_face[std::size_t(f)], j = of_face[std::size_t(g)];
    bool shared = false;
    if (detached[std::size_t(f)] || detached[std::size_t(g)])
      for (std::size_t x : triangles[i])
        shared =
            shared || std::find(triangles[j].begin(), triangles[j].end(), x) != triangles[j].end();
    if (!shared)
      out.push_back({std::min(i, j), std::max(i, j)});
  }
  return out;
}

} // namespace internal

/// Grades the mesh (`points`, `triangles`). `target(p)` gives the wanted edge length at a point
/// (return 0 for none); `self_intersections` runs the exact pairwise test (the costly part).
template <class Target>
Mesh_quality mesh_quality(const std::vector<std::array<double, 3>>& points,
                          const std::vector<std::array<std::size_t, 3>>& triangles,
                          const Target& target, bool self_intersections = true) {
  constexpr double pi = 3.14159265358979323846;
  Mesh_quality q;
  q.vertices = points.size();
  std::vector<double> gammas, lengths;
  gammas.reserve(triangles.size());
  q.min_angle = 180;
  std::vector<std::pair<std::size_t, std::size_t>> half_edges;
  half_edges.reserve(3 * triangles.size());
  for (const auto& t : triangles) {
    const double a = internal::distance(points[t[1]], points[t[2]]);
    const double b = internal::distance(points[t[2]], points[t[0]]);
    const double c = internal::distance(points[t[0]], points[t[1]]);
    const double s = 0.5 * (a + b + c);
    const double area2 = std::max(0.0, s * (s - a) * (s - b) * (s - c)); // Heron: A^2
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !(area2 > 0)) {
      ++q.degenerate_triangles;
      continue;
    }
    gammas.push_back(16 * area2 / (a * b * c * (a + b + c)));
    const std::array<double, 3> l{a, b, c};
    for (int k = 0; k < 3; ++k) {
      const double x = l[k], y = l[(k + 1) % 3], z = l[(k + 2) % 3];
      const double ang = std::acos(std::clamp((y * y + z * z - x * x) / (2 * y * z), -1.0, 1.0));
      q.min_angle = std::min(q.min_angle, ang * 180 / pi);
      q.max_angle = std::max(q.max_angle, ang * 180 / pi);
    }
    for (int k = 0; k < 3; ++k)
      half_edges.push_back({t[k], t[(k + 1) % 3]});
  }
  q.triangles = gammas.size();
  std::size_t within = 0, targeted = 0;
  const std::vector<internal::Edge_use> uses = internal::edge_uses(std::move(half_edges));
  lengths.reserve(uses.size());
  for (const internal::Edge_use& e : uses) {
    q.boundary_edges += e.total() == 1;
    q.nonmanifold_edges += e.total() > 2;
    const double len = internal::distance(points[e.a], points[e.b]);
    lengths.push_back(len);
    std::array<double, 3> mid;
    for (int c = 0; c < 3; ++c)
      mid[c] = 0.5 * (points[e.a][c] + points[e.b][c]);
    const double h = target(mid);
    if (h > 0) {
      ++targeted;
      const double r = len / h;
      within += r >= 1 / std::sqrt(2.0) && r <= std::sqrt(2.0);
      const int bins = int(4 / Mesh_quality::size_histogram_bin);
      if (q.size_histogram.empty())
        q.size_histogram.assign(std::size_t(bins + 2), 0);
      const double x = std::log2(r) / Mesh_quality::size_histogram_bin + bins / 2;
      ++q.size_histogram[std::size_t(x < 0 ? 0 : x >= bins ? bins + 1 : int(x) + 1)];
    }
  }
  q.edges = uses.size();
  std::size_t low = 0;
  for (double g : gammas)
    low += g < 0.3;
  q.gamma_below_0_3 = gammas.empty() ? 0 : double(low) / double(gammas.size());
  q.gamma = internal::quantiles_of(std::move(gammas));
  q.edge_length = internal::quantiles_of(std::move(lengths));
  if (targeted > 0)
    q.size_conformity = double(within) / double(targeted);
  if (self_intersections) {
    const auto pairs = internal::self_intersecting_pairs(points, triangles);
    const std::vector<std::size_t> component = internal::edge_components(triangles);
    q.self_intersecting_pairs = long(pairs.size());
    q.self_intersecting_pairs_within_component = 0;
    for (const auto& [i, j] : pairs)
      q.self_intersecting_pairs_within_component += component[i] == component[j];
  }
  return q;
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
