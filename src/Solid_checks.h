// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TOOL_SOLID_CHECKS_H
#define CGAL_AFSM_TOOL_SOLID_CHECKS_H

// What a volume mesher needs of the surface mesh of each closed solid: no boundary edge, no
// non-manifold edge, consistent orientation with positive enclosed volume, and no
// self-intersection. Solids of an assembly may touch; each is checked on its own triangles.

#include <CGAL/Advancing_front_surface_mesher/Mesh_quality.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace afsm_tool {

struct Indexed_triangles {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> face; ///< the CAD face of each triangle
};

struct Solid_check {
  std::size_t solid = 0;
  std::vector<std::size_t> face_ids; ///< the CAD faces it is made of
  std::size_t faces = 0, triangles = 0;
  /// A solid whose faces were all requested and meshed; else a set of open faces (open shells,
  /// partial selections), of which only manifoldness and self-intersections are asked.
  bool closed_expected = true;
  bool shell = false;      ///< a shell outside any solid
  bool reoriented = false; ///< a closed shell whose triangles were turned over to face outward
  std::size_t boundary_edges = 0, nonmanifold_edges = 0, misoriented_edges = 0;
  double volume = 0;
  long self_intersecting_pairs = -1;
  std::vector<std::pair<std::size_t, std::size_t>> intersecting_faces; ///< CAD face pairs

  bool passed() const {
    if (!closed_expected)
      return nonmanifold_edges == 0 && self_intersecting_pairs <= 0;
    return boundary_edges == 0 && nonmanifold_edges == 0 && misoriented_edges == 0 && volume > 0 &&
           self_intersecting_pairs <= 0;
  }
  std::string problems() const {
    std::string s;
    auto add = [&](std::size_t n, const char* what) {
      if (n)
        s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    };
    if (closed_expected)
      add(boundary_edges, "boundary edges");
    add(nonmanifold_edges, "non-manifold edges");
    add(misoriented_edges, "misoriented edges");
    add(self_intersecting_pairs > 0 ? std::size_t(self_intersecting_pairs) : 0,
        "self-intersecting triangle pairs");
    if (!intersecting_faces.empty()) {
      s += " between faces";
      for (std::size_t k = 0; k < intersecting_faces.size() && k < 8; ++k)
        s += (k ? ", " : " ") + std::to_string(intersecting_faces[k].first) + " and " +
             std::to_string(intersecting_faces[k].second);
      if (intersecting_faces.size() > 8)
        s += ", ...";
    }
    if (closed_expected && !(volume > 0))
      s += (s.empty() ? "" : ", ") + std::string("inward orientation (volume ") +
           std::to_string(volume) + ")";
    return s;
  }
};

/// Checks the triangles of the CAD faces `solid_faces` (ids), as one closed surface when
/// `closed_expected`.
inline Solid_check check_solid(const Indexed_triangles& m, std::size_t solid,
                               const std::vector<std::size_t>& solid_faces, bool closed_expected,
                               bool self_intersections) {
  Solid_check c;
  c.solid = solid;
  c.face_ids = solid_faces;
  c.faces = solid_faces.size();
  c.closed_expected = closed_expected;
  std::vector<bool> in(1, false);
  for (std::size_t f : solid_faces) {
    if (f >= in.size())
      in.resize(f + 1, false);
    in[f] = true;
  }
  std::vector<std::array<std::size_t, 3>> tris;
  std::vector<std::size_t> tri_face;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    if (m.face[t] < in.size() && in[m.face[t]]) {
      tris.push_back(m.triangles[t]);
      tri_face.push_back(m.face[t]);
    }
  c.triangles = tris.size();
  // Directed edge counts: a closed, consistently oriented surface uses each edge once each way.
  std::vector<std::pair<std::size_t, std::size_t>> half_edges;
  half_edges.reserve(3 * tris.size());
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k)
      half_edges.push_back({t[k], t[(k + 1) % 3]});
    const auto &p = m.points[t[0]], &q = m.points[t[1]], &r = m.points[t[2]];
    c.volume += (p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
                 p[2] * (q[0] * r[1] - q[1] * r[0])) /
                6;
  }
  for (const auto& e :
       CGAL::Advancing_front_surface_mesher::internal::edge_uses(std::move(half_edges))) {
    c.boundary_edges += e.total() == 1;
    c.nonmanifold_edges += e.total() > 2;
    c.misoriented_edges += e.total() == 2 && e.forward != 1;
  }
  if (self_intersections) {
    const auto pairs =
        CGAL::Advancing_front_surface_mesher::internal::self_intersecting_pairs(m.points, tris);
    c.self_intersecting_pairs = long(pairs.size());
    for (const auto& [x, y] : pairs) {
      const std::size_t f = tri_face[x], g = tri_face[y];
      c.intersecting_faces.push_back({std::min(f, g), std::max(f, g)});
    }
    std::sort(c.intersecting_faces.begin(), c.intersecting_faces.end());
    c.intersecting_faces.erase(
        std::unique(c.intersecting_faces.begin(), c.intersecting_faces.end()),
        c.intersecting_faces.end());
  }
  return c;
}

} // namespace afsm_tool

#endif
