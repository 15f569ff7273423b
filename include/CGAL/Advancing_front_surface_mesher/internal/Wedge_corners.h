// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_WEDGE_CORNERS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_WEDGE_CORNERS_H

// A face's sharp corners (wedges): the triangle at the corner cannot be better than its angle
// allows, but the ones next to it can. Their width grows in proportion to the distance d to
// the corner, so the two edges of a wedge are graded towards it: one segment of the size at
// the corner, then spacing `across` d sin(angle), a few widths per triangle, until the size
// takes over (a number of nodes that depends on the angle alone). A size that follows the
// width through refinement zones instead would grade the corner's own segment too and leave
// slivers at every scale.

#include <CGAL/Advancing_front_surface_mesher/Types.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Curve_discretizer.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The grading of an edge towards one of its ends at a wedge.
struct Wedge_end {
  Vec3 apex;        ///< the corner
  double rate = 0;  ///< spacing per distance to the apex
  double first = 0; ///< the corner's own segment, left whole
  double density(const Vec3& x) const {
    const double d = (x - apex).norm();
    return d >= first ? 1 / (rate * d) : 0.0;
  }
};

/// The wedges of a B-rep's faces: the grading at each edge's ends and the pairs of edges that
/// form one (in a face).
struct Wedge_corners {
  /// Corners sharper than this (in the face) are graded.
  static constexpr double max_angle = 40 * internal::pi / 180;
  /// Sharper ones are graded as this: a tangent corner (a cusp) widens faster than any wedge.
  static constexpr double min_angle = 1 * internal::pi / 180;
  /// Segments at most this many widths long: a triangle of that base over the width has
  /// gamma 0.56 at worst (the thin-strip rule's).
  static constexpr double across = 3;

  std::vector<std::array<std::optional<Wedge_end>, 2>> ends; ///< by edge id: source, target
  std::vector<std::array<std::size_t, 3>> pairs;             ///< face, edge, edge; by face

  bool graded(std::size_t e) const { return e < ends.size() && (ends[e][0] || ends[e][1]); }
  /// Nodes per unit length the wedges at the ends of `e` ask for at x.
  double density(std::size_t e, const Vec3& x) const {
    double d = 0;
    if (e < ends.size())
      for (const auto& w : ends[e])
        if (w)
          d = std::max(d, w->density(x));
    return d;
  }
  /// The distance from x to the nearest corner towards which `e` is graded (infinite: none).
  double apex_distance(std::size_t e, const Vec3& x) const {
    double d = std::numeric_limits<double>::infinity();
    if (e < ends.size())
      for (const auto& w : ends[e])
        if (w)
          d = std::min(d, (x - w->apex).norm());
    return d;
  }
  /// The finest spacing the grading of `e` asks for (0: none).
  double finest(std::size_t e) const {
    double f = 0;
    if (e < ends.size())
      for (const auto& w : ends[e])
        if (w)
          f = f > 0 ? std::min(f, w->rate * w->first) : w->rate * w->first;
    return f;
  }
  /// Whether edges a and b form a wedge of face f.
  bool is_pair(std::size_t f, std::size_t a, std::size_t b) const {
    auto p = std::lower_bound(
        pairs.begin(), pairs.end(), f,
        [](const std::array<std::size_t, 3>& q, std::size_t g) { return q[0] < g; });
    for (; p != pairs.end() && (*p)[0] == f; ++p)
      if (((*p)[1] == a && (*p)[2] == b) || ((*p)[1] == b && (*p)[2] == a))
        return true;
    return false;
  }
};

/// The point of edge `e` at about distance `r` from its end `at_source ? source : target`
/// (its farthest of the other end and the middle where the edge is shorter: a closed edge
/// comes back to its start).
template <class Traits>
Vec3 point_at_distance(const Traits& tr, typename Traits::Edge_index e, bool at_source, double r) {
  const auto range = tr.parameter_range(e);
  const double lo = CGAL::to_double(range.first), hi = CGAL::to_double(range.second);
  const double end = at_source ? lo : hi;
  const Vec3 v = to_vec3(tr.point(e, end));
  auto distance = [&](double t) { return (to_vec3(tr.point(e, t)) - v).norm(); };
  double far_t = at_source ? hi : lo;
  if (const double to_far = distance(far_t); !(to_far > r)) {
    const double mid = 0.5 * (lo + hi);
    if (const double to_mid = distance(mid); !(to_mid > r))
      return to_vec3(tr.point(e, to_mid > to_far ? mid : far_t));
    far_t = mid;
  }
  double near_t = end;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (near_t + far_t);
    (distance(mid) < r ? near_t : far_t) = mid;
  }
  return to_vec3(tr.point(e, 0.5 * (near_t + far_t)));
}

/// The angle of a face at the corner v (unit normal n) where edge `ein` ends and `eout`
/// starts, between their chords of length r in the tangent plane. None where an edge leaves the
/// plane within r (the face bends sharply there, or its normal is not the edges'), or is within
/// a millionth of r of the corner (a point, not a side).
template <class Traits>
std::optional<double> corner_angle_at(const Traits& tr, typename Traits::Edge_index ein,
                                      bool in_at_source, typename Traits::Edge_index eout,
                                      bool out_at_source, const Vec3& v, const Vec3& n, double r) {
  const Vec3 ca = point_at_distance(tr, eout, out_at_source, r) - v;
  const Vec3 cb = point_at_distance(tr, ein, in_at_source, r) - v;
  const Vec3 a = ca - ca.dot(n) * n, b = cb - cb.dot(n) * n;
  if (!(a.norm() > 1e-6 * r) || !(b.norm() > 1e-6 * r) || !(a.norm() > 0.5 * ca.norm()) ||
      !(b.norm() > 0.5 * cb.norm()))
    return std::nullopt;
  // The face lies left of its loops about its normal: its angle turns from `out` to `in`.
  double angle = std::atan2(a.cross(b).dot(n), a.dot(b));
  if (!std::isfinite(angle))
    return std::nullopt;
  return angle < 0 ? angle + internal::two_pi : angle;
}

/// The wedges of every face of `tr`, at the sizes of `sizing`.
template <class Traits, class Sizing>
Wedge_corners wedge_corners(const Traits& tr, const Sizing& sizing) {
  using Point_2 = typename Traits::Point_2;
  using Point_3 = typename Traits::Point_3;
  Wedge_corners w;
  w.ends.resize(tr.number_of_edges());
  for (auto f : tr.faces())
    for (std::size_t l = 0; l < tr.number_of_loops(f); ++l) {
      std::vector<typename Traits::Coedge_index> loop;
      for (const auto& c : tr.loop(f, l))
        loop.push_back(c);
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const auto in = loop[k], out = loop[(k + 1) % loop.size()];
        const auto ein = tr.edge(in), eout = tr.edge(out);
        if (ein == eout || tr.is_degenerate(ein) || tr.is_degenerate(eout))
          continue;
        // The corner is where `in` ends and `out` starts.
        const bool in_at_source = tr.is_reversed(in), out_at_source = !tr.is_reversed(out);
        const auto rout = tr.parameter_range(eout);
        const double tv = CGAL::to_double(out_at_source ? rout.first : rout.second);
        const Vec3 v = to_vec3(tr.point(eout, tv));
        const double h = CGAL::to_double(sizing.spacing(Point_3(v.x(), v.y(), v.z())));
        if (!(h > 0))
          continue;
        const auto uv = tr.parameter_point(out, tv);
        Vec3 n = to_vec3(tr.normal(f, Point_2(uv.x(), uv.y())));
        if (tr.is_reversed(f))
          n = -n;
        if (!(n.norm() > 0.5))
          continue;
        n.normalize();
        // Measured at the size and at four times it, the wider: a wedge keeps its angle over
        // the distance it is graded on, a border that wiggles at the size's scale does not.
        std::optional<double> angle;
        for (double r : {h, 4 * h}) {
          const std::optional<double> x =
              corner_angle_at(tr, ein, in_at_source, eout, out_at_source, v, n, r);
          if (!x) {
            angle.reset();
            break;
          }
          angle = angle ? std::max(*angle, *x) : *x;
        }
        if (!angle || *angle >= Wedge_corners::max_angle)
          continue;
        const Wedge_end end{
            v, Wedge_corners::across * std::sin(std::max(*angle, Wedge_corners::min_angle)), h};
        for (const auto& [e, src] :
             {std::pair(eout, out_at_source), std::pair(ein, in_at_source)}) {
          auto& slot = w.ends[e.id()][src ? 0 : 1];
          if (!slot || end.rate < slot->rate)
            slot = end;
        }
        w.pairs.push_back({f.id(), ein.id(), eout.id()});
      }
    }
  return w;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
