// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_THIN_STRIPS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_THIN_STRIPS_H

// The thin-strip rule: across a face narrower than its size (a fillet of small radius, a sliver
// between two curves, a thin ring) the size follows the face's width, in the metric, so that
// the front closing in it makes triangles instead of slivers. The width at a point of a face's
// boundary is its distance to the nearest boundary point facing it across the face: not on a
// seam or a pole, not on its own loop within a few widths along the loop (that is a corner).
// The same pass brings the size along a face's boundary down to what the face's own metric asks
// there (a fillet's curvature): a boundary twice as long as the face's triangles across it
// makes slivers on the first row.

#include <CGAL/Advancing_front_surface_mesher/Sizing/Locally_refined_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Box_hierarchy.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Initial_front.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Wedge_corners.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The constants of the thin-strip rule.
struct Thin_strip_rule {
  /// Across a strip of width w the size is at most `across` w: a triangle of that base over the
  /// width has gamma 0.7 at worst (0.56 at three widths, where the development models' worst
  /// percent was up to 0.18 lower, for 6 % fewer triangles).
  double across = 2;
  /// Along a boundary the size is brought down to the face's metric there where that is
  /// shorter than this times the size: a boundary twice as long as the triangles across it
  /// makes slivers on the first row, one a little longer only makes them longer (and the zones
  /// reach the faces around: a tube's wall would be refined whole for its seam).
  double along = 0.5;
  /// Never below this fraction of the size given: strips that would ask for less are the CAD's
  /// slivers, left at the size.
  double min_factor = 1.0 / 64;
  /// How fast the size grows back out of a strip (length per length).
  double gradation = 0.5;
  /// Two points of one loop closer along it than this times their distance are a corner's.
  double corner_ratio = 3;
  /// Widths below this many CAD tolerances (of the face or of either side's edge) are contacts
  /// or spikes thinner than the model is exact, not strips.
  double tolerances = 10;
};

template <class Traits, class Refined>
class Thin_strip_finder {
public:
  using Face_index = typename Traits::Face_index;
  using Point_3 = typename Refined::Point_3;

  /// The two edges of a wedge in `wedges` count as a strip only where it is narrower than
  /// their grading towards the corner assumes (beyond_wedge()).
  Thin_strip_finder(const Traits& t, const Refined& sizing, const Boundary_numbering& num,
                    const Wedge_corners& wedges, const Thin_strip_rule& rule = Thin_strip_rule())
      : m_t(t), m_sizing(sizing), m_num(num), m_wedges(wedges), m_rule(rule) {}

  /// The zones that bring the size across the faces' thin parts down to the rule's, where the
  /// size (with its zones so far) is above it.
  /// The faces that got zones go to `thin`.
  std::vector<Refinement_zone> zones(const std::vector<Face_index>& faces,
                                     std::vector<Face_index>* thin = nullptr) const {
    std::vector<Refinement_zone> out;
    for (Face_index f : faces) {
      const std::size_t before = out.size();
      face_zones(f, out);
      if (thin && out.size() > before)
        thin->push_back(f);
    }
    return out;
  }

  /// Across a strip one row of triangles wide, nodes facing each other make right triangles
  /// (gamma 0.77 at one and a half widths per segment, 0.71 at two) where alternating nodes make
  /// isosceles ones (0.96, 0.83); and concentric circles or offset curves over one parameter
  /// range are divided alike, node facing node. So each interior node of an edge that faces,
  /// across one of the `faces`, a segment of an edge with a smaller id within `one_row` of its
  /// own segments moves to its curve's point nearest that segment's midpoint; an edge that moves
  /// keeps the nodes its smaller edges face. The edges to move, by increasing id, with their new
  /// interior parameters in order along them.
  std::vector<std::pair<std::size_t, std::vector<double>>>
  staggered(const std::vector<Face_index>& faces) const {
    std::vector<std::map<std::size_t, Facing>> wish(m_num.edges.size());
    for (Face_index f : faces)
      facing_segments(f, wish);
    std::vector<std::pair<std::size_t, std::vector<double>>> out;
    std::vector<char> moved(m_num.edges.size(), 0);
    for (std::size_t e = 0; e < wish.size(); ++e) {
      if (wish[e].empty())
        continue;
      std::vector<double> inner;
      if (restaggered(e, wish[e], moved, inner)) {
        moved[e] = 1;
        out.push_back({e, std::move(inner)});
      }
    }
    return out;
  }

private:
  using Geometry = Face_geometry<Traits, Refined>;

  struct Side {
    Vec3 a, b, inward;    // inward: the face's side of the segment, in the tangent plane
    Vec2 ua, ub;          // parameters of a and b
    double arc = 0;       // arc length along the loop at a
    double tolerance = 0; // the CAD's: the larger of the face's and the edge's
    std::size_t loop = 0;
    std::size_t edge = Segment_source::none;
    std::size_t segment = Segment_source::none; // of the edge's discretization
    bool on_edge = false;                       // on a curve of the face's boundary: not a pole
    bool obstacle = false;                      // a real boundary: on an edge that is not a seam
  };
  struct Want {
    double factor = 1, width = 0, size = 0;
    double target = std::numeric_limits<double>::infinity(); // the length asked for
  };

  static std::array<double, 3> arr(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

  std::vector<Side> sides_of(const Geometry& g, std::vector<double>& loop_length) const {
    const Face_index f = g.face();
    Face_mesh m;
    std::vector<Segment_source> src;
    const auto front = Initial_front_builder<Traits, Refined>(g, m_num).build(m, &src);
    std::vector<Side> sides;
    sides.reserve(front.size());
    std::size_t loop = 0, first = front.empty() ? 0 : front[0][0];
    double arc = 0;
    for (std::size_t k = 0; k < front.size(); ++k) {
      const Face_node &na = m.nodes[front[k][0]], &nb = m.nodes[front[k][1]];
      Side s;
      s.a = na.point;
      s.b = nb.point;
      s.ua = na.uv;
      s.ub = nb.uv;
      Vec3 n = na.normal + nb.normal;
      if (!(n.norm() > 0))
        n = na.normal;
      s.inward = n.cross(s.b - s.a);
      const double len = s.inward.norm();
      s.inward = len > 0 ? Vec3(s.inward / len) : Vec3::Zero();
      s.arc = arc;
      s.loop = loop;
      s.edge = src[k].edge;
      s.segment = src[k].segment;
      s.on_edge = src[k].edge != Segment_source::none && len > 0;
      s.obstacle = s.on_edge && !m_t.is_seam(typename Traits::Edge_index(src[k].edge), f);
      s.tolerance = CGAL::to_double(m_t.tolerance(f));
      if (src[k].edge != Segment_source::none)
        s.tolerance = std::max(
            s.tolerance, CGAL::to_double(m_t.tolerance(typename Traits::Edge_index(src[k].edge))));
      sides.push_back(s);
      arc += (s.b - s.a).norm();
      if (front[k][1] == first) { // the loop closes
        loop_length.push_back(arc);
        arc = 0;
        ++loop;
        if (k + 1 < front.size())
          first = front[k + 1][0];
      }
    }
    return sides;
  }

  // What an edge's node faces: the midpoint of a segment of a smaller edge.
  struct Facing {
    Vec3 midpoint;
    std::size_t edge;
    double width; // the strip's, at the node
  };
  // Nodes closer to their new neighbours than this fraction of their segments merge.
  static constexpr double merge_fraction = 0.3;
  // A strip narrower than this times the segments along it is one row of triangles wide.
  static constexpr double one_row = 0.8;
  // A segment between two moved nodes longer than this times the segments before faces two.
  static constexpr double gap_ratio = 1.6;
  // Fewer consecutive nodes along a strip are left where they are.
  static constexpr std::size_t min_run = 6;
  // A strip whose width changes by more than this fraction from node to node is a taper.
  static constexpr double max_taper = 0.25;
  // A foot this close (a fraction of the segment) to a node faces the node.
  static constexpr double node_share = 0.15;

  // The nodes of f's edges facing a smaller edge's segment across f (the first face to find
  // one decides).
  void facing_segments(Face_index f, std::vector<std::map<std::size_t, Facing>>& wish) const {
    std::vector<double> loops;
    const Geometry g(m_t, f, m_sizing);
    const std::vector<Side> sides = sides_of(g, loops);
    const Box_hierarchy index = obstacle_index(sides);
    for (std::size_t k = 0; k < sides.size(); ++k) {
      const Side& s = sides[k];
      if (!s.obstacle)
        continue;
      const Edge_discretization& d = m_num.edges[s.edge];
      const std::size_t seg = s.segment;
      if (seg + 1 >= d.points.size())
        continue;
      const std::size_t i =
          (s.a - d.points[seg]).norm() <= (s.a - d.points[seg + 1]).norm() ? seg : seg + 1;
      if (i == 0 || i + 1 >= d.points.size() || wish[s.edge].count(i))
        continue;
      const double along =
          std::min((d.points[i] - d.points[i - 1]).norm(), (d.points[i + 1] - d.points[i]).norm());
      std::size_t j = 0;
      const std::optional<Vec3> v =
          across(f, sides, loops, index, k, s.a, s.arc, one_row * along, &j);
      if (!v || sides[j].edge >= s.edge)
        continue;
      wish[s.edge][i] = {facing_midpoint(sides, j, s.a + *v, d, i), sides[j].edge, v->norm()};
    }
  }

  // The midpoint of side j, which `foot` lies on, or of its neighbour on the same edge where
  // the foot is at their common node (nodes facing nodes): then the one towards the middle of
  // the edge whose node i it is, so that the nodes of its first half move on, those of its second
  // half back, and the two meet in one node instead of leaving a short segment.
  static Vec3 facing_midpoint(const std::vector<Side>& sides, std::size_t j, const Vec3& foot,
                              const Edge_discretization& d, std::size_t i) {
    const Side& o = sides[j];
    const Vec3 mid = 0.5 * (o.a + o.b);
    const Vec3 ab = o.b - o.a;
    const double t = (foot - o.a).dot(ab) / ab.squaredNorm();
    std::optional<std::size_t> other;
    if (t < node_share && j > 0 && sides[j - 1].edge == o.edge && sides[j - 1].b == o.a)
      other = j - 1;
    else if (t > 1 - node_share && j + 1 < sides.size() && sides[j + 1].edge == o.edge &&
             sides[j + 1].a == o.b)
      other = j + 1;
    if (!other)
      return mid;
    const Vec3 mid2 = 0.5 * (sides[*other].a + sides[*other].b);
    const std::size_t last = d.points.size() - 1;
    const Vec3 inwards =
        2 * i < last ? Vec3(d.points[i + 1] - d.points[i]) : Vec3(d.points[i - 1] - d.points[i]);
    return (mid2 - mid).dot(inwards) > 0 ? mid2 : mid;
  }

  // Whether the strip at node i is about as wide at its neighbours, one of them at least an
  // interior node: in a taper the nodes follow the taper's own grading, segments that alternate
  // do not; and a neck between a hole and a side is no strip.
  static bool parallel(const std::map<std::size_t, Facing>& wish, std::size_t i, std::size_t n) {
    const double w = wish.at(i).width;
    bool along = false;
    for (std::size_t j : {i - 1, i + 1}) {
      if (j == 0 || j + 1 == n)
        continue;
      const auto o = wish.find(j);
      if (o == wish.end() || std::abs(o->second.width - w) > max_taper * w)
        return false;
      along = true;
    }
    return along;
  }

  // The nodes that may move: in runs of at least min_run consecutive nodes along a parallel
  // strip, between segments of about one length, facing edges that keep their nodes. Over a
  // shorter or graded strip (a plate's side a few segments long) the ends, a segment and a half
  // long, would cost the faces beside more than the strip gains.
  static std::vector<char> in_long_runs(const std::map<std::size_t, Facing>& wish,
                                        const std::vector<char>& moved,
                                        const Edge_discretization& d) {
    const std::size_t n = d.points.size();
    std::vector<char> ok(n, 0);
    for (const auto& [i, w] : wish) {
      const double before = (d.points[i] - d.points[i - 1]).norm(),
                   after = (d.points[i + 1] - d.points[i]).norm();
      ok[i] = !moved[w.edge] && parallel(wish, i, n) &&
              std::max(before, after) <= (1 + max_taper) * std::min(before, after);
    }
    for (std::size_t i = 1; i + 1 < n;) {
      std::size_t j = i;
      while (j + 1 < n && ok[j])
        ++j;
      if (j - i < min_run)
        std::fill(ok.begin() + i, ok.begin() + j, 0);
      i = j + 1;
    }
    return ok;
  }

  // The new interior parameters of edge e, its nodes moved as `wish` says where the edges they
  // face did not move; false when none moves.
  bool restaggered(std::size_t e, const std::map<std::size_t, Facing>& wish,
                   const std::vector<char>& moved, std::vector<double>& inner) const {
    const Edge_discretization& d = m_num.edges[e];
    const typename Traits::Edge_index edge(e);
    const std::vector<char> movable = in_long_runs(wish, moved, d);
    bool any = false, last_moved = false;
    inner.clear();
    for (std::size_t i = 1; i + 1 < d.t.size(); ++i) {
      double t = d.t[i];
      bool here = false;
      const auto w = wish.find(i);
      if (movable[i]) {
        const Vec3& m = w->second.midpoint;
        const auto r = m_t.project(edge, Point_3(m.x(), m.y(), m.z()), d.t[i]);
        const double u = CGAL::to_double(r.parameter);
        // Within its two segments: the node moves along, never past a neighbour.
        const double lo = d.t[i - 1] + merge_fraction * (d.t[i] - d.t[i - 1]);
        const double hi = d.t[i + 1] - merge_fraction * (d.t[i + 1] - d.t[i]);
        if (r.success && lo < u && u < hi) {
          t = u;
          here = any = true;
        }
      }
      // Two nodes moved towards each other (an edge finer than the one it faces) merge; two
      // moved apart (an edge coarser than the one it faces) leave a segment that faces two:
      // it is halved. The parameters increase along the edge.
      const double prev = inner.empty() ? d.t.front() : inner.back();
      const double segment = d.t[i] - d.t[i - 1];
      if (t - prev < merge_fraction * segment) {
        any = true;
        continue;
      }
      if (here && last_moved && t - prev > gap_ratio * segment)
        inner.push_back(0.5 * (prev + t));
      inner.push_back(t);
      last_moved = here;
    }
    return any;
  }

  // The base size's length of v at p: in its metric when it has one.
  double base_length(const Vec3& p, const Vec3& v) const {
    const Point_3 q(p.x(), p.y(), p.z());
    if constexpr (Has_metric<typename Refined::Base_type, Point_3>::value) {
      const Eigen::Matrix3d M = m_sizing.base().metric(q).template cast<double>();
      return std::sqrt(std::max(0.0, v.dot(M * v)));
    } else {
      return v.norm() / CGAL::to_double(m_sizing.base().spacing(q));
    }
  }

  // The width at p (arc length `arc` on `loop`) of side k's face, facing `inward`.
  std::optional<Vec3> across(Face_index f, const std::vector<Side>& sides,
                             const std::vector<double>& loops, const Box_hierarchy& index,
                             std::size_t k, const Vec3& p, double arc, double reach,
                             std::size_t* facing = nullptr) const {
    std::optional<Vec3> best;
    double best_d = reach;
    const CGAL::Bbox_3 box(p.x() - reach, p.y() - reach, p.z() - reach, p.x() + reach,
                           p.y() + reach, p.z() + reach);
    index.for_each_overlapping(box, [&](std::size_t j) {
      if (j == k)
        return;
      const Side& s = sides[j];
      const Vec3 d = s.b - s.a;
      const double t = std::clamp((p - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      const Vec3 v = s.a + t * d - p;
      const double dist = v.norm();
      if (!(dist < best_d) || dist <= m_rule.tolerances * std::max(sides[k].tolerance, s.tolerance))
        return;
      // Facing each other across the face, not back to back across a gap outside it.
      if (v.dot(sides[k].inward) < -0.2 * dist || -v.dot(s.inward) < -0.2 * dist)
        return;
      if (s.loop == sides[k].loop) {
        if (m_wedges.is_pair(f.id(), s.edge, sides[k].edge) &&
            !beyond_wedge(sides[k].edge, p, dist))
          return;
        const double L = loops[s.loop];
        double along = std::abs(s.arc + t * d.norm() - arc);
        along = std::min(along, L - along);
        if (along < m_rule.corner_ratio * dist)
          return;
      }
      best_d = dist;
      best = v;
      if (facing)
        *facing = j;
    });
    return best;
  }

  // Whether the strip between a wedge's two edges is narrower at p than the wedge's grading
  // assumes: the grading follows a width in proportion to the distance to the corner, but a band
  // that tapers only at its ends (a thread's run-out) stays narrow along its length. The
  // grading's spacing is compared with its own widths per segment (Wedge_corners::across), not
  // the rule's: where those differ the two gradings fought all along a straight wedge (at two
  // widths for the rule, three slivers in a corner of 2 degrees); and by 5 %, since in a
  // straight wedge the two are equal and rounding decided. Near the corner (within two sizes, of
  // the size before any zone: the second round must not creep closer) the grading is left alone:
  // zones there would grade the corner's own segment and leave slivers at every scale.
  bool beyond_wedge(std::size_t edge, const Vec3& p, double width) const {
    const double density = m_wedges.density(edge, p);
    if (!(density > 0) || !(1 / density > 1.05 * Wedge_corners::across * width))
      return false;
    const double size = CGAL::to_double(m_sizing.base().spacing(Point_3(p.x(), p.y(), p.z())));
    return m_wedges.apex_distance(edge, p) > 2 * size;
  }

  // What side k wants at p (parameters uv): the factor of the base size across the face there
  // (where the side is an obstacle), and along the side as the face's metric asks (on a seam as
  // well: a seam as long as the size fans slivers out of its ends on a thin tube).
  Want want_at(const Geometry& g, const std::vector<Side>& sides, const std::vector<double>& loops,
               const Box_hierarchy& index, std::size_t k, const Vec3& p, const Vec2& uv,
               double arc) const {
    Want w;
    const Point_3 q(p.x(), p.y(), p.z());
    const double now = CGAL::to_double(m_sizing.spacing(q));
    const double current = m_sizing.factor(arr(p));
    std::optional<Vec3> v;
    if (sides[k].obstacle)
      v = across(g.face(), sides, loops, index, k, p, arc, now / m_rule.across);
    if (v) {
      const double unit = base_length(p, *v);
      const double f = m_rule.across * unit;
      // Only where the size so far is coarser than the rule by a margin. A strip narrower than
      // the floor keeps its size: brought down to the floor it would hold as many slivers, only
      // smaller and far more of them, and the fronts beside it would stall in the grading.
      if (f >= m_rule.min_factor && f < 0.9 * current) {
        w.factor = f;
        w.width = v->norm();
        w.size = v->norm() / unit;
        w.target = f * w.size;
      }
    }
    // Along the side's direction in the tangent plane: a chord leaves the surface where it
    // curves, and the metric across it (the finest length) is not the length along it.
    const Vec2 d = sides[k].ub - sides[k].ua;
    const Local_metric lm = g.local_metric(uv, Vec2(-d.y(), d.x()));
    const Surface_derivatives e = g.evaluate(uv, 1);
    const Vec3 jd = e.du * d.x() + e.dv * d.y();
    const double along = jd.norm() / std::sqrt(std::max(d.dot(lm.uv * d), 1e-300));
    const Vec3 t =
        jd.norm() > 0 ? Vec3(jd.normalized()) : Vec3((sides[k].b - sides[k].a).normalized());
    const double base = 1 / base_length(p, t);
    const double f = std::max(m_rule.min_factor, along / base);
    if (f < m_rule.along * current && f < w.factor) {
      w.factor = f;
      w.width = std::max(w.width, along);
      w.size = base;
      w.target = std::min(w.target, f * base);
    }
    return w;
  }

  // The obstacle sides' boxes.
  static Box_hierarchy obstacle_index(const std::vector<Side>& sides) {
    std::vector<std::pair<CGAL::Bbox_3, std::size_t>> boxes;
    for (std::size_t k = 0; k < sides.size(); ++k)
      if (sides[k].obstacle) {
        const Vec3 &a = sides[k].a, &b = sides[k].b;
        boxes.push_back(
            {CGAL::Bbox_3(std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::min(a.z(), b.z()),
                          std::max(a.x(), b.x()), std::max(a.y(), b.y()), std::max(a.z(), b.z())),
             k});
      }
    Box_hierarchy index;
    index.build(std::move(boxes));
    return index;
  }

  void face_zones(Face_index f, std::vector<Refinement_zone>& out) const {
    std::vector<double> loops;
    const Geometry g(m_t, f, m_sizing);
    const std::vector<Side> sides = sides_of(g, loops);
    const Box_hierarchy index = obstacle_index(sides);
    Chain chain;
    for (std::size_t k = 0; k < sides.size(); ++k) {
      const Side& s = sides[k];
      Want w;
      if (s.on_edge) {
        const double len = (s.b - s.a).norm();
        for (double t : {0.0, 0.5, 1.0}) {
          const Want x = want_at(g, sides, loops, index, k, s.a + t * (s.b - s.a),
                                 s.ua + t * (s.ub - s.ua), s.arc + t * len);
          if (x.factor < w.factor)
            w.factor = x.factor;
          w.width = std::max(w.width, x.width);
          w.size = std::max(w.size, x.size);
          w.target = std::min(w.target, x.target);
        }
      }
      if (w.factor < 1 && chain.extends(s, w))
        continue;
      chain.flush(m_rule, out);
      if (w.factor < 1)
        chain.start(s, w);
    }
    chain.flush(m_rule, out);
  }

  // Consecutive sides wanting about the same factor along a nearly straight run: one capsule.
  struct Chain {
    std::vector<Vec3> points;
    Want want;
    std::size_t loop = 0;

    void start(const Side& s, const Want& w) {
      points = {s.a, s.b};
      want = w;
      loop = s.loop;
    }
    bool extends(const Side& s, const Want& w) {
      if (points.empty() || s.loop != loop || (s.a - points.back()).norm() > 0 ||
          points.size() >= 64 ||
          std::max(w.factor, want.factor) > 1.5 * std::min(w.factor, want.factor))
        return false;
      const double r = 0.25 * std::min(want.width, w.width);
      const Vec3 a = points.front(), d = s.b - a;
      for (const Vec3& p : points) {
        const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        if ((a + t * d - p).norm() > r)
          return false;
      }
      points.push_back(s.b);
      want.factor = std::min(want.factor, w.factor);
      want.width = std::max(want.width, w.width);
      want.size = std::max(want.size, w.size);
      want.target = std::min(want.target, w.target);
      return true;
    }
    void flush(const Thin_strip_rule& rule, std::vector<Refinement_zone>& out) {
      if (points.empty())
        return;
      Refinement_zone z;
      z.centre = arr(points.front());
      z.end = arr(points.back());
      z.radius = want.width;
      z.factor = want.factor;
      z.reach = z.radius + (1 - want.factor) * want.size / rule.gradation;
      z.min_size = want.target;
      out.push_back(z);
      points.clear();
    }
  };

  const Traits& m_t;
  const Refined& m_sizing;
  const Boundary_numbering& m_num;
  const Wedge_corners& m_wedges;
  Thin_strip_rule m_rule;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
