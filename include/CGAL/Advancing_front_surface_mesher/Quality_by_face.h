// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_QUALITY_BY_FACE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_QUALITY_BY_FACE_H

// Where the poor triangles of a mesh are: the gamma histogram of each group of triangles (a CAD
// face, a surface type) and the worst triangles with their place, so that a tail of slivers can
// be traced to the faces that make it.

#include <CGAL/Advancing_front_surface_mesher/Mesh_quality.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// The gamma figures of a set of triangles: a histogram in bins of 0.1, the minimum and the
/// count below a threshold.
struct Shape_tally {
  static constexpr int bins = 10;
  std::size_t triangles = 0;
  std::size_t below = 0; ///< triangles with gamma below the threshold they were counted with
  double gamma_min = 1;
  std::array<std::size_t, bins> histogram{}; ///< [0, 0.1), [0.1, 0.2), ... [0.9, 1]

  void add(double gamma, double threshold) {
    ++triangles;
    below += gamma < threshold;
    gamma_min = std::min(gamma_min, gamma);
    ++histogram[std::size_t(std::clamp(int(gamma * bins), 0, bins - 1))];
  }
  double share_below() const { return triangles ? double(below) / double(triangles) : 0; }
};

/// A triangle of the mesh, its group, its gamma and its centroid.
struct Poor_triangle {
  std::size_t triangle = 0, group = 0;
  double gamma = 0;
  std::array<double, 3> centroid{};
};

struct Quality_by_group {
  std::vector<Shape_tally> groups;  ///< indexed by group
  std::vector<Poor_triangle> worst; ///< the poorest triangles, poorest first
};

/// Tallies the triangles (`points`, `triangles`) by `group[t]` (< `groups`), counting those with
/// gamma below `threshold`, and keeps the `worst` poorest (ties by triangle index, so that the
/// list is the same on every run).
inline Quality_by_group quality_by_group(const std::vector<std::array<double, 3>>& points,
                                         const std::vector<std::array<std::size_t, 3>>& triangles,
                                         const std::vector<std::size_t>& group, std::size_t groups,
                                         double threshold, std::size_t worst) {
  Quality_by_group r;
  r.groups.resize(groups);
  std::vector<Poor_triangle> all;
  all.reserve(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& p = points[triangles[t][0]];
    const auto& q = points[triangles[t][1]];
    const auto& s = points[triangles[t][2]];
    const double g = internal::triangle_gamma(p, q, s);
    r.groups[group[t]].add(g, threshold);
    all.push_back({t,
                   group[t],
                   g,
                   {(p[0] + q[0] + s[0]) / 3, (p[1] + q[1] + s[1]) / 3, (p[2] + q[2] + s[2]) / 3}});
  }
  const auto poorer = [](const Poor_triangle& a, const Poor_triangle& b) {
    return a.gamma < b.gamma || (a.gamma == b.gamma && a.triangle < b.triangle);
  };
  const std::size_t n = std::min(worst, all.size());
  std::partial_sort(all.begin(), all.begin() + std::ptrdiff_t(n), all.end(), poorer);
  all.resize(n);
  r.worst = std::move(all);
  return r;
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
