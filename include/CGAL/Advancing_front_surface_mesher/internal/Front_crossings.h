// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FRONT_CROSSINGS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FRONT_CROSSINGS_H

// The sides of a front that cross another side in the parameter plane. Two curves closer than
// the sagitta of their chords (a strip thinner than the size, loops touching tangentially)
// give polygons that cross although the curves do not; no triangulation can follow such a
// front, so the edges are refined there first. Sides that share a node or a mesh vertex (at a
// pole, where loops touch) meet by construction and do not count.

#include <CGAL/Advancing_front_surface_mesher/internal/Face_mesh.h>

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The indices (into `sides`) of the sides that cross or touch another side, sorted.
inline std::vector<std::size_t>
crossing_sides(const std::vector<Face_node>& nodes,
               const std::vector<std::array<std::uint32_t, 2>>& sides) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<Box> boxes;
  boxes.reserve(sides.size());
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const Vec2 &a = nodes[sides[i][0]].uv, &b = nodes[sides[i][1]].uv;
    double lo[2] = {std::min(a.x(), b.x()), std::min(a.y(), b.y())};
    double hi[2] = {std::max(a.x(), b.x()), std::max(a.y(), b.y())};
    boxes.emplace_back(lo, hi, i);
  }
  auto meet = [&](std::uint32_t p, std::uint32_t q) {
    return p == q || (nodes[p].vertex != no_vertex && nodes[p].vertex == nodes[q].vertex);
  };
  auto point = [&](std::uint32_t i) { return K::Point_2(nodes[i].uv.x(), nodes[i].uv.y()); };
  std::vector<std::size_t> out;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    const auto &s = sides[x.info()], &t = sides[y.info()];
    for (std::uint32_t p : s)
      for (std::uint32_t q : t)
        if (meet(p, q))
          return;
    if (CGAL::do_intersect(K::Segment_2(point(s[0]), point(s[1])),
                           K::Segment_2(point(t[0]), point(t[1])))) {
      out.push_back(x.info());
      out.push_back(y.info());
    }
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
