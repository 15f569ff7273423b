// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_CURVE_DISCRETIZER_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_CURVE_DISCRETIZER_H

// Places the nodes of every B-rep edge once: the spacing follows the size specification along
// the arc length, so that the number of segments is the integral of ds / h(s), rounded, and
// the nodes divide that integral evenly (smooth spacing, no tiny last segment).

#include <CGAL/Advancing_front_surface_mesher/Types.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/internal/Sizing_traits.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Triangle_quality.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The nodes of one edge, from its source (t0) to its target (t1), ends included.
struct Edge_discretization {
  std::vector<double> t;
  std::vector<Vec3> points;
  std::size_t splits = 0; ///< segments halved to part a face's crossing initial front or to
                          ///< follow its parameter curve
  std::size_t segments() const { return t.empty() ? 0 : t.size() - 1; }
};

template <class P>
Vec3 to_vec3(const P& p) {
  return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

/// The fewest segments each edge needs so that every loop bounds a region: a loop of two
/// edges between the same two vertices gets two segments on each (a front of four sides, not
/// two). Indexed by edge id.
template <class Traits>
std::vector<std::size_t> minimum_segments(const Traits& tr) {
  std::vector<std::size_t> m(tr.number_of_edges(), 1);
  for (auto f : tr.faces())
    for (std::size_t l = 0; l < tr.number_of_loops(f); ++l) {
      std::size_t n = 0;
      for (const auto& c : tr.loop(f, l))
        n += !tr.is_degenerate(tr.edge(c));
      if (n == 2)
        for (const auto& c : tr.loop(f, l))
          m[tr.edge(c).id()] = 2;
    }
  return m;
}

/// How far a segment's chord in a face's parameter space may map from the edge, in segment
/// lengths, before the segment is halved.
constexpr double max_parameter_chord_stray = 0.1;

/// Whether segment k of edge `d`, as a chord in the parameter space of coedge c's face, maps
/// farther than `max_parameter_chord_stray` of its length from both the chord and the curve
/// that the parameter curve maps to: the face's parameter polygon then takes in or leaves out a
/// piece of the face that its neighbour across the edge does not (a circle passing close by a
/// sphere's pole is a short arc in space but half a period in parameter space, and its chord
/// there cuts across a cap). Either reference is enough: the chord on a plane, the curve where
/// the parameter curve is straight. Both are the parameter curve's images, not the edge's
/// curve (the two may be a tolerance apart, which halving does not shrink), and distances to
/// the chord and to the curve's two halves, not to their midpoints (across a knot where the
/// surface's speed jumps the chord's midpoint maps to a point of the curve near one end).
template <class Traits>
bool parameter_chord_strays(const Traits& tr, typename Traits::Coedge_index c,
                            const Edge_discretization& d, std::size_t k) {
  const auto f = tr.face(c);
  const auto a = tr.parameter_point(c, d.t[k]), b = tr.parameter_point(c, d.t[k + 1]);
  const typename Traits::Point_2 mid((a.x() + b.x()) / 2, (a.y() + b.y()) / 2);
  const Vec3 pa = to_vec3(tr.point(f, a)), pb = to_vec3(tr.point(f, b));
  const Vec3 image = to_vec3(tr.point(f, mid));
  const Vec3 curve = to_vec3(tr.point(f, tr.parameter_point(c, 0.5 * (d.t[k] + d.t[k + 1]))));
  // Closer than the edge's tolerance is as close as the CAD says the curves are.
  const double limit = std::max(max_parameter_chord_stray * (pb - pa).norm(),
                                CGAL::to_double(tr.tolerance(tr.edge(c))));
  return point_segment_distance(image, pa, pb) > limit &&
         std::min(point_segment_distance(image, pa, curve),
                  point_segment_distance(image, curve, pb)) > limit;
}

/// The largest angle a boundary segment may turn through: ten segments on a full circle.
constexpr double max_segment_angle = 2 * 3.14159265358979323846 / 10;

/// Whether the curve turns through more than `max_segment_angle` against the chord from
/// `from` to `to` somewhere between parameters ta and tb (sampled): a hook, not an arc.
template <class Traits>
bool hooks(const Traits& tr, typename Traits::Edge_index e, double ta, double tb, const Vec3& from,
           const Vec3& to) {
  const Vec3 chord = (to - from).normalized();
  if (!chord.allFinite())
    return false;
  constexpr int n = 16;
  for (int k = 0; k <= n; ++k) {
    const Vec3 d1 = to_vec3(tr.evaluate(e, ta + (tb - ta) * k / n, 1).d1);
    if (!(d1.norm() > 0))
      continue;
    if (std::abs(d1.normalized().dot(chord)) < std::cos(max_segment_angle))
      return true;
  }
  return false;
}

/// Within the tolerance of an end vertex (of the vertex, or of the point where the curve itself
/// ends when the tolerance was raised to span a gap) the CAD does not know where the curve runs.
/// Where it hooks there (a writer's zig-zag or overshoot), the turning alone puts nodes in the
/// ball that make slivers folding against the neighbouring faces: the run of interior nodes in
/// the ball next to that end is dropped, unless the edge would keep fewer than `fewest`
/// segments. An arc through the ball keeps its nodes, whatever the tolerance.
template <class Traits>
void drop_nodes_at_vertices(const Traits& tr, typename Traits::Edge_index e, std::size_t fewest,
                            Edge_discretization& d) {
  const std::size_t n = d.points.size();
  std::vector<bool> drop(n, false);
  std::size_t dropped = 0;
  for (const bool at_source : {true, false}) {
    const std::size_t end = at_source ? 0 : n - 1;
    const auto node = [&](std::size_t i) { return at_source ? i : n - 1 - i; };
    const Vec3 v = d.points[end], c = to_vec3(tr.point(e, d.t[end]));
    const double r =
        CGAL::to_double(tr.tolerance(at_source ? tr.source(e) : tr.target(e))) + (c - v).norm();
    std::size_t run = 0;
    while (run + 2 < n && !drop[node(run + 1)] && (d.points[node(run + 1)] - v).norm() <= r)
      ++run;
    if (run == 0 || !hooks(tr, e, d.t[end], d.t[node(run)], v, d.points[node(run + 1)]))
      continue;
    for (std::size_t i = 1; i <= run; ++i)
      drop[node(i)] = true;
    dropped += run;
  }
  if (dropped == 0 || d.segments() - dropped < fewest)
    return;
  std::size_t w = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (!drop[k]) {
      d.points[w] = d.points[k];
      d.t[w++] = d.t[k];
    }
  d.points.resize(w);
  d.t.resize(w);
}

/// Whether an edge bounds a face: edges of none (construction lines, a drawing's wires, often
/// unbounded) are wireframe beside the model, neither meshed nor sized.
template <class Traits>
bool bounds_a_face(const Traits& tr, typename Traits::Edge_index e) {
  return tr.coedges(e).begin() != tr.coedges(e).end();
}

/// No nodes per unit length beyond the size specification's and the curve's own.
struct No_face_density {
  double operator()(double, const Vec3&) const { return 0; }
};

/// Depends only on the edge, the size specification, `min_segments` (from the B-rep's
/// topology) and `face_density(t, unit_tangent)` (nodes per unit length its faces ask for at
/// t; `finest`, when positive, the shortest length over which it varies much): the same nodes
/// whichever face or process asks.
template <class Traits, class Sizing, class FaceDensity = No_face_density>
Edge_discretization discretize_edge(const Traits& tr, typename Traits::Edge_index e,
                                    const Sizing& sizing, std::size_t min_segments = 1,
                                    const FaceDensity& face_density = FaceDensity(),
                                    double finest = 0) {
  using Point_3 = typename Traits::Point_3;
  Edge_discretization d;
  const auto range = tr.parameter_range(e);
  const double t0 = CGAL::to_double(range.first), t1 = CGAL::to_double(range.second);
  const Vec3 ps = to_vec3(tr.point(tr.source(e))), pt = to_vec3(tr.point(tr.target(e)));
  if (tr.is_degenerate(e)) {
    d.t = {t0, t1};
    d.points = {ps, pt};
    return d;
  }
  auto spacing = [&](const Vec3& x) {
    return CGAL::to_double(sizing.spacing(Point_3(x.x(), x.y(), x.z())));
  };
  // The size specification's nodes per unit length along the unit tangent: from its metric
  // where it has one (a stretched size gives long segments along its long direction).
  auto size_density = [&](const Vec3& x, const Vec3& tangent) {
    if constexpr (Has_metric<Sizing, Point_3>::value) {
      if (tangent.allFinite()) {
        const Eigen::Matrix3d m =
            sizing.metric(Point_3(x.x(), x.y(), x.z())).template cast<double>();
        return std::sqrt(std::max(tangent.dot(m * tangent), 0.0));
      }
    }
    return 1.0 / spacing(x);
  };
  // Nodes per unit length at t that the size specification and the faces ask for, the unit
  // tangent and the curvature there.
  struct Sample {
    double density;
    Vec3 tangent;
    double curvature;
  };
  auto sample = [&](double t) {
    const auto ev = tr.evaluate(e, t, 2);
    const Vec3 d1 = to_vec3(ev.d1), d2 = to_vec3(ev.d2);
    const double speed = d1.norm();
    const Vec3 tangent = d1 / speed;
    const double face = tangent.allFinite() ? face_density(t, tangent) : 0.0;
    return Sample{std::max(size_density(to_vec3(ev.point), tangent), face), tangent,
                  speed > 0 ? d1.cross(d2).norm() / (speed * speed * speed) : 0.0};
  };
  // Besides, at least one node per max_segment_angle the curve turns through, so that a hole or
  // fillet much smaller than the size is still a polygon that keeps its shape (and its distance
  // to the loops around it). A piece turns through the angle between its end tangents, at most
  // as fast as its curvature at the samples says: a spike of the curvature at a sample where
  // the curve barely turns (a knot's zig-zag) is no turning, and a kink between samples is a
  // corner, not an arc to follow. Turning on a radius below the edge's tolerance is not the
  // CAD's shape (a writer's cusp): it is not followed either.
  const double max_curvature = 1 / CGAL::to_double(tr.tolerance(e));
  auto turning_nodes = [&](const Sample& a, const Sample& m, const Sample& b, double len) {
    if (!a.tangent.allFinite() || !b.tangent.allFinite())
      return 0.0;
    const double turn = std::atan2(a.tangent.cross(b.tangent).norm(), a.tangent.dot(b.tangent));
    const double curvature =
        std::min({std::max({a.curvature, m.curvature, b.curvature}), max_curvature});
    return std::min(turn, len * curvature) / max_segment_angle;
  };
  // Samples dense enough that h varies little between them: a first coarse estimate of the
  // segment count sets the final sampling.
  auto integrate = [&](int n, std::vector<double>& ts, std::vector<double>& cum) {
    ts.resize(n + 1);
    cum.assign(n + 1, 0.0);
    for (int i = 0; i <= n; ++i)
      ts[i] = t0 + (t1 - t0) * i / n;
    // Each sample once: with the faces' metrics it is the costly part.
    Sample left = sample(ts[0]);
    for (int i = 0; i < n; ++i) {
      const double len = CGAL::to_double(tr.arc_length(e, ts[i], ts[i + 1]));
      const Sample mid = sample(0.5 * (ts[i] + ts[i + 1])), right = sample(ts[i + 1]);
      // Simpson's rule for the density over the piece.
      const double w = (left.density + 4 * mid.density + right.density) / 6;
      cum[i + 1] = cum[i] + std::max(len * w, turning_nodes(left, mid, right, len));
      left = right;
    }
  };
  const double length = CGAL::to_double(tr.arc_length(e, t0, t1));
  std::vector<double> ts, cum;
  integrate(16, ts, cum);
  double n = std::max(16.0, 8 * std::ceil(cum.back()));
  if (finest > 0)
    n = std::max(n, std::min(2e5, std::ceil(4 * length / finest)));
  if (n > 16)
    integrate(static_cast<int>(std::min(1e6, n)), ts, cum);
  const double total = cum.back();
  const bool closed = tr.source(e) == tr.target(e);
  // A closed edge needs three segments to bound anything; a strongly curved one two, so that
  // two edges between the same vertices never collapse onto one chord.
  const double chord = (ps - pt).norm();
  std::size_t fewest = min_segments;
  if (closed)
    fewest = std::max<std::size_t>(fewest, 3);
  else if (chord < 0.9 * length)
    fewest = std::max<std::size_t>(fewest, 2);
  const std::size_t segs =
      std::max(static_cast<std::size_t>(std::max(1.0, std::round(total))), fewest);
  d.t.push_back(t0);
  std::size_t j = 0;
  for (std::size_t k = 1; k < segs; ++k) {
    const double target = total * k / segs;
    while (j + 1 < cum.size() && cum[j + 1] < target)
      ++j;
    const double a = cum[j], b = cum[j + 1];
    const double s = b > a ? (target - a) / (b - a) : 0.0;
    d.t.push_back(ts[j] + s * (ts[j + 1] - ts[j]));
  }
  d.t.push_back(t1);
  d.points.reserve(d.t.size());
  d.points.push_back(ps);
  for (std::size_t k = 1; k + 1 < d.t.size(); ++k)
    d.points.push_back(to_vec3(tr.point(e, d.t[k])));
  d.points.push_back(pt);
  drop_nodes_at_vertices(tr, e, fewest, d);
  return d;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
