// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_COINCIDENT_EDGES_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_COINCIDENT_EDGES_H

// Two faces that meet along one curve given twice in the CAD, as two edges that lie on one
// another but are not one edge: sewing leaves them apart where joining them would put three
// faces on one edge, or where they are further apart than its tolerance. Each face is meshed
// along its own edge, so their triangles touch without sharing vertices; no finer mesh mends
// that.

#include <CGAL/number_utils.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

template <class BrepTraits>
struct Coincident_edge_pair {
  typename BrepTraits::Edge_index a, b; ///< a bounds the first face, b the second
  double distance = 0;                  ///< the largest distance found between the curves
};

template <class BrepTraits>
std::vector<typename BrepTraits::Edge_index> face_edges(const BrepTraits& brep,
                                                        typename BrepTraits::Face_index f) {
  std::vector<typename BrepTraits::Edge_index> out;
  for (std::size_t i = 0; i < brep.number_of_loops(f); ++i)
    for (const auto& c : brep.loop(f, i)) {
      const auto e = brep.edge(c);
      if (!brep.is_degenerate(e) && std::find(out.begin(), out.end(), e) == out.end())
        out.push_back(e);
    }
  return out;
}

/// The largest distance from a few points along edge `a` to edge `b`'s curve (infinite where a
/// point has no foot on it).
template <class BrepTraits>
double curve_deviation(const BrepTraits& brep, typename BrepTraits::Edge_index a,
                       typename BrepTraits::Edge_index b) {
  const auto range = brep.parameter_range(a);
  const double t0 = CGAL::to_double(range.first), t1 = CGAL::to_double(range.second);
  double worst = 0;
  for (int k = 1; k < 8; ++k) {
    const auto r = brep.project(b, brep.point(a, t0 + (t1 - t0) * k / 8));
    if (!r.success)
      return std::numeric_limits<double>::infinity();
    worst = std::max(worst, CGAL::to_double(r.distance));
  }
  return worst;
}

template <class BrepTraits>
bool same_ends(const BrepTraits& brep, typename BrepTraits::Edge_index a,
               typename BrepTraits::Edge_index b, double eps) {
  const auto near = [&](auto v, auto w) {
    return CGAL::to_double(CGAL::squared_distance(brep.point(v), brep.point(w))) <= eps * eps;
  };
  const auto sa = brep.source(a), ta = brep.target(a), sb = brep.source(b), tb = brep.target(b);
  return (near(sa, sb) && near(ta, tb)) || (near(sa, tb) && near(ta, sb));
}

/// An edge of face f and an edge of face g, neither bounding both faces, whose curves lie within
/// `eps` (or twice the larger of their tolerances) of one another end to end; the first such
/// pair.
template <class BrepTraits>
std::optional<Coincident_edge_pair<BrepTraits>>
coincident_edges(const BrepTraits& brep, typename BrepTraits::Face_index f,
                 typename BrepTraits::Face_index g, double eps) {
  const auto ef = face_edges(brep, f), eg = face_edges(brep, g);
  const auto in = [](const auto& edges, auto e) {
    return std::find(edges.begin(), edges.end(), e) != edges.end();
  };
  for (const auto a : ef) {
    if (in(eg, a))
      continue;
    for (const auto b : eg) {
      const double reach =
          std::max(eps, 2 * CGAL::to_double(std::max(brep.tolerance(a), brep.tolerance(b))));
      if (in(ef, b) || !same_ends(brep, a, b, reach))
        continue;
      const double d = std::max(curve_deviation(brep, a, b), curve_deviation(brep, b, a));
      if (d <= reach)
        return Coincident_edge_pair<BrepTraits>{a, b, d};
    }
  }
  return std::nullopt;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
