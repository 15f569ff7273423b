// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FRONT_TRIANGULATOR_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FRONT_TRIANGULATOR_H

// The advancing-front triangulation of one face in its parameter space (paper section 3):
// take the side of highest priority, compute its ideal point, gather candidate nodes from the
// spatial index, form the first valid triangle, update the front; relax the criteria when no
// candidate fits, and stop the face with a reason when the front cannot move.
//
// Validity is decided in parameter space with exact predicates — the image of a valid
// parameter triangulation under the (injective) surface map is a valid surface mesh — and the
// triangle must also face the right way and be of acceptable shape in 3D, where 2D and 3D
// disagree on distorted parametrizations.

#include <CGAL/Advancing_front_surface_mesher/Front_priority.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_options.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_result.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Ideal_point.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Triangle_hash_3.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Advancing_front.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Face_mesh.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Triangle_quality.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Uv_grid.h>

#include <CGAL/assertions.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

template <class Geometry, class Priority, class Visitor>
class Front_triangulator {
public:
  using Key = typename Priority::Key;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;

  Front_triangulator(const Geometry& g, const Priority& p, Visitor& v, const Mesher_options& o,
                     Face_report& report)
      : m_g(g), m_priority(p), m_visitor(v), m_opt(o), m_report(report),
        m_ideal(g, o.ideal_point, report.ideal_point) {}

  /// Meshes the region bounded by `sides` (pairs of node indices of `mesh.nodes`, the region on
  /// their left) into `mesh.triangles`, adding interior nodes.
  Face_status run(Face_mesh& mesh, const std::vector<std::array<std::uint32_t, 2>>& sides) {
    m_mesh = &mesh;
    if (sides.size() < 3) {
      m_report.reason = "the initial front has " + std::to_string(sides.size()) + " sides";
      m_report.stall.rule = Face_report::Stall::too_few_sides;
      m_report.stall.open_sides = sides.size();
      return Face_status::invalid_front;
    }
    setup_grid(sides);
    m_front.reset_nodes(mesh.nodes.size());
    for (std::uint32_t i = 0; i < mesh.nodes.size(); ++i)
      m_grid.insert_node(i, mesh.nodes[i].uv);
    for (const auto& s : sides)
      add_side(s[0], s[1]);
    // Each step makes a triangle or defers a side, so a face that needs many times the steps
    // its metric asks for is looping: the budget bounds its time.
    m_max_steps = m_opt.max_steps ? m_opt.max_steps
                                  : std::size_t(std::min(20 * expected_triangles(), 1e12)) +
                                        100 * sides.size() + 20000;
    return advance_front();
  }

  /// After run() stalled: the loops of up to forced_hole sides are closed from their own nodes
  /// whatever the shape (a strip thinner than the size leaves no other way), and the front goes
  /// on; a second stall is final. For the holes the constrained Delaunay fallback could not
  /// close: it refines a hole with interior nodes, this does not.
  Face_status force_holes() {
    if (m_hole_limit == forced_hole)
      return Face_status::front_stalled;
    m_hole_limit = forced_hole;
    requeue_deferred();
    return advance_front();
  }

  /// The front sides still open, each with the region to close on its left.
  std::vector<std::array<std::uint32_t, 2>> remaining_sides() const { return m_front.live_sides(); }

private:
  // Steps until the front is closed, the budget is spent or no side advances in a whole pass
  // (a stall: the sides left are deferred).
  Face_status advance_front() {
    // Steps cost more where the front is tangled (candidates by the hundred, 3D tests): the
    // work they do is bounded too, by what forty candidates a step would cost (a front grading
    // out of a thin strip's zone, which the expected count samples too coarsely to see, tests
    // a few hundred a step for a while). Counted, not timed, so that the same input stops at
    // the same place on any machine.
    const std::size_t max_work = 40 * m_max_steps;
    std::size_t progress_mark = m_mesh->triangles.size();
    while (!m_front.empty()) {
      if (m_visitor.stop_requested())
        return Face_status::stopped;
      // A side is queued at most once: when created or re-queued.
      const std::optional<std::uint32_t> next = m_front.pop();
      if (!next) {
        if (!m_front.has_deferred())
          break;
        if (m_mesh->triangles.size() == progress_mark) {
          describe_stall();
          return Face_status::front_stalled;
        }
        progress_mark = m_mesh->triangles.size();
        requeue_deferred();
        continue;
      }
      const std::uint32_t sid = *next;
      if (++m_steps > m_max_steps) {
        m_report.reason = "more than " + std::to_string(m_max_steps) + " steps";
        stopped_by(Face_report::Stall::step_budget);
        return Face_status::step_limit;
      }
      if (m_work > max_work) {
        m_report.reason = "more than " + std::to_string(max_work) + " candidate tests in " +
                          std::to_string(m_steps) + " steps";
        stopped_by(Face_report::Stall::work_budget);
        return Face_status::step_limit;
      }
      // The side's metric and ideal point are the same at every level; the candidates are
      // gathered again as the search widens.
      const Step st = prepare_step(sid);
      bool done = false;
      for (int level = 0; level < 3 && !done; ++level) {
        gather_candidates(st, levels[level].search * st.r);
        done = try_candidates(st, level);
        if (!done && level == 0)
          ++m_report.relaxations;
      }
      if (!done && (done = close_small_hole(sid)))
        ++m_report.relaxations;
      if (!done)
        m_front.defer(sid);
      m_visitor.on_front_size(m_g.face(), m_mesh->triangles.size(), m_front.size());
    }
    CGAL_expensive_assertion(m_front.is_valid());
    return m_front.empty() ? Face_status::meshed : Face_status::front_stalled;
  }

  void requeue_deferred() {
    m_front.requeue_deferred([this](std::uint32_t s) { return key(s); });
  }
  // Search radius, minimum quality, minimum cosine with the surface normal (of the corners'
  // sum, and at each corner), and the clearance of a new node from front sides and from front
  // nodes (fractions of the apex distance).
  struct Level {
    double search, quality, cos_normal, corner_cos_normal, clearance, node_clearance;
  };
  static constexpr std::size_t max_candidates = 128;
  // Two rows replace one across a strip when their shape is better by this (gamma).
  static constexpr double two_rows_margin = 0.2;
  // The largest loop closed from its own nodes: always, and in force_holes().
  static constexpr std::size_t small_hole = 6, forced_hole = 256;
  std::size_t m_hole_limit = small_hole;
  static constexpr Level levels[3] = {{1.6, 0.30, 0.30, 0.5, 0.45, 0.72},
                                      {2.5, 0.08, 0.10, 0.4, 0.30, 0.45},
                                      {4.0, 0.005, 0.0, 0.05, 0.12, 0.15}};

  const Face_node& node(std::uint32_t i) const { return m_mesh->nodes[i]; }
  static K::Point_2 kp(const Vec2& p) { return K::Point_2(p.x(), p.y()); }
  static K::Point_3 kp3(const Vec3& p) { return K::Point_3(p.x(), p.y(), p.z()); }

  void setup_grid(const std::vector<std::array<std::uint32_t, 2>>& sides) {
    const Parameter_box& b = m_g.box();
    double su = 0, sv = 0;
    int n = 0;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        const Vec2 uv(b.u.min + b.u.length() * (i + 0.5) / 5,
                      b.v.min + b.v.length() * (j + 0.5) / 5);
        const Surface_derivatives e = m_g.evaluate(uv, 1);
        su += e.du.norm();
        sv += e.dv.norm();
        ++n;
      }
    su = std::max(su / n, 1e-300);
    sv = std::max(sv / n, 1e-300);
    double len = 0;
    for (const auto& s : sides)
      len += (node(s[0]).point - node(s[1]).point).norm();
    const double h = std::max(len / sides.size(), 1e-300);
    m_side_length = h;
    m_grid = Uv_grid(b, h / su, h / sv, 4 * sides.size() * sides.size() + 4096);
  }

  // The triangles the metric asks for over the face's parameter box (trimmed or not): the
  // integral of sqrt(det M) over the box, M the metric in which the target length is 1,
  // divided by the area of a unit equilateral triangle.
  double expected_triangles() const {
    const Parameter_box& b = m_g.box();
    const int k = 8;
    const double du = b.u.length() / k, dv = b.v.length() / k;
    double n = 0;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        const Eigen::Matrix2d m =
            m_g.local_metric(Vec2(b.u.min + (i + 0.5) * du, b.v.min + (j + 0.5) * dv)).uv;
        const double det = m.determinant();
        if (det > 0 && std::isfinite(det))
          n += std::sqrt(det) * du * dv / 0.4330127018922193;
      }
    return n;
  }

  Key key(std::uint32_t sid) const {
    const auto& s = m_front.side(sid);
    const Vec3& pa = node(s.a).point;
    const Vec3& pb = node(s.b).point;
    const double length = (pa - pb).norm();
    const double target = m_g.spacing(0.5 * (pa + pb));
    return m_priority(Front_side_info{length, target, m_steps, sid});
  }

  void add_side(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t id = m_front.add(a, b);
    const Vec2 &pa = node(a).uv, &pb = node(b).uv;
    m_grid.insert_side(id, pa.cwiseMin(pb), pa.cwiseMax(pb));
    m_report.peak_front_size = std::max(m_report.peak_front_size, m_front.peak_size());
    m_front.queue(id, key(id));
  }

  std::uint32_t find_side(std::uint32_t a, std::uint32_t b) const { return m_front.find(a, b); }
  bool on_front(std::uint32_t i) const { return m_front.on_front(i); }
  bool alive(std::uint32_t s) const { return m_front.alive(s); }

  // What advancing a side needs at every level: its ends and neighbours along the front, the
  // metric at its middle, the apex distance and the ideal point.
  struct Step {
    std::uint32_t sid, a, b, prev, next;
    Vec2 mid;
    Local_metric lm;
    double r; // apex distance, in metric units
    Ideal_point ip;
    bool ideal_ok;
    Vec2 centre; // of the candidate search: the ideal point, or the side's middle
  };

  Step prepare_step(std::uint32_t sid) {
    Step st;
    st.sid = sid;
    st.a = m_front.side(sid).a;
    st.b = m_front.side(sid).b;
    // The side's neighbours along the front close corners: always candidates, whatever their
    // distance.
    st.prev = m_front.previous_node(sid);
    st.next = m_front.next_node(sid);
    const Face_node &na = node(st.a), &nb = node(st.b);
    const Vec2 d = nb.uv - na.uv;
    st.mid = 0.5 * (na.uv + nb.uv);
    const double h = m_g.spacing(0.5 * (na.point + nb.point));
    const Vec2 inward(-d.y(), d.x());
    // A side on a pole has no length in 3D: its metric is taken half a target length into the
    // face, where the triangle will be, and its apex is one target length away.
    const bool on_pole = !((nb.point - na.point).norm() > 1e-9 * h);
    st.lm = on_pole ? m_g.local_metric(m_g.at_distance(st.mid, inward, na.point, 0.5 * h), inward)
                    : m_g.local_metric(st.mid, inward);
    m_report.anisotropic_sides += st.lm.anisotropic;
    // Lengths from here on are in the metric: the target length is 1. The apex distance is
    // halfway between the target and the side's own length (an isosceles triangle closer to
    // equilateral than one with legs of the target length), kept within what the side allows.
    const Vec3 side = nb.point - na.point;
    const double chord = std::sqrt(std::max(side.dot(st.lm.xyz * side), 0.0));
    st.r = on_pole ? 1.0 : std::min(std::max(0.5 * (1.0 + chord), 0.55 * chord), 2.0 * chord);
    st.ip = m_ideal({na.uv, nb.uv, na.point, nb.point, st.r, st.lm.xyz}, st.lm.uv);
    st.ideal_ok = st.ip.uv.allFinite();
    st.centre = st.ideal_ok ? st.ip.uv : st.mid;
    return st;
  }

  double metric_distance(const Step& st, const Vec2& p) const {
    const Vec2 x = p - st.centre;
    return std::sqrt(std::max(x.dot(st.lm.uv * x), 0.0));
  }

  // Fills m_cand with the front nodes within `reach` metric units of the search centre (the
  // nearest max_candidates of them) and the side's neighbours, nearest first.
  void gather_candidates(const Step& st, double reach) {
    const Eigen::Matrix2d mi = st.lm.uv.inverse();
    const Vec2 ext(reach * std::sqrt(std::max(mi(0, 0), 0.0)),
                   reach * std::sqrt(std::max(mi(1, 1), 0.0)));
    std::vector<std::pair<double, std::uint32_t>>& cand = m_cand;
    cand.clear();
    m_grid.for_nodes(
        st.centre - ext, st.centre + ext, [&](std::uint32_t i) { return on_front(i); },
        [&](std::uint32_t i) {
          if (i != st.a && i != st.b)
            cand.push_back({metric_distance(st, node(i).uv), i});
        });
    // A front tangled in the parameter plane (a face whose parameter curves overlap) can put
    // thousands of nodes in the search box: the nearest ones are enough, in O(n).
    m_work += cand.size();
    if (cand.size() > max_candidates) {
      std::nth_element(cand.begin(), cand.begin() + max_candidates, cand.end());
      cand.resize(max_candidates);
    }
    for (std::uint32_t i : {st.prev, st.next})
      if (i != no_id && i != st.a && i != st.b)
        cand.push_back({metric_distance(st, node(i).uv), i});
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  }

  // Tries to form a triangle on the step's side with the criteria of `level`: the gathered
  // candidates nearest first, a new node at the ideal point in their ranking.
  bool try_candidates(const Step& st, int level) {
    const Level lv = levels[level];
    const std::uint32_t a = st.a, b = st.b, sid = st.sid, prev = st.prev, next = st.next;
    const Local_metric& lm = st.lm;
    const double r = st.r, reach = lv.search * r;
    // The new point competes as if it were at half the target distance from the ideal point:
    // existing nodes closer than that are preferred to creating a node next to them.
    const double new_rank = 0.5 * r;
    // A loop of three sides is closed by its triangle; split by a new node only when that
    // cannot be, at the last level.
    const bool three_sides = prev != no_id && prev == next;
    if (three_sides && valid(a, b, prev, lv, lm, r, false)) {
      commit(sid, prev);
      return true;
    }
    bool tried_new = !st.ideal_ok || (three_sides && level < 2);
    for (const auto& [dist, i] : m_cand) {
      if (!tried_new && dist > new_rank) {
        tried_new = true;
        if (try_new(sid, st.ip, lm, r, lv))
          return true;
      }
      if (dist > reach && i != prev && i != next)
        continue;
      if (valid(a, b, i, lv, lm, r, false)) {
        if (i != prev && i != next && split_strip(sid, i, lm, lv))
          return true;
        commit(sid, i);
        return true;
      }
      ++m_report.rejected_candidates;
    }
    if (!tried_new && try_new(sid, st.ip, lm, r, lv))
      return true;
    if (level == 2 && st.ideal_ok) {
      // Last resort: lower apexes on the way from the side to the ideal point.
      for (double f : {0.6, 0.35}) {
        Ideal_point q = st.ip;
        q.uv = st.mid + f * (st.ip.uv - st.mid);
        q.point = m_g.point(q.uv);
        if (try_new(sid, q, lm, r, lv))
          return true;
      }
    }
    return false;
  }

  // A node c across a strip, chosen for side sid, makes one row as tall as the strip over this
  // side and over the sides through c: where the size grades down across the strip, the finer
  // sides there are left with fans of needles to this side's ends. Two rows, with a new node
  // between at the height that gives both the same shape, are taken when that shape is better
  // by two_rows_margin. Only towards finer sides: this side's ideal point then lies near c,
  // while a side facing coarser ones has its own new node ranked first, and overriding the
  // choice there puts nodes in the taper of sharp wedges.
  bool split_strip(std::uint32_t sid, std::uint32_t c, const Local_metric& lm, const Level& lv) {
    const Face_node &na = node(m_front.side(sid).a), &nb = node(m_front.side(sid).b);
    const Eigen::Matrix3d u = Eigen::LLT<Eigen::Matrix3d>(lm.xyz).matrixU();
    const Vec3 ab = u * (nb.point - na.point), ac = u * (node(c).point - na.point);
    const double c1 = ab.norm(), c2 = mean_side_length(c, u);
    if (!(c2 > 0) || !(c2 < c1))
      return false;
    const double height = ab.cross(ac).norm() / c1;
    const double one = std::min(isosceles_quality(height / c1), isosceles_quality(height / c2));
    if (isosceles_quality(height / (c1 + c2)) < one + two_rows_margin)
      return false;
    const double h1 = height * c1 / (c1 + c2);
    const double r1 = std::sqrt(0.25 * c1 * c1 + h1 * h1);
    const Ideal_point ip = m_ideal({na.uv, nb.uv, na.point, nb.point, r1, lm.xyz}, lm.uv);
    if (!ip.converged)
      return false;
    // The clearances around the new node are those of the smaller row.
    const double r2 = std::sqrt(0.25 * c2 * c2 + (height - h1) * (height - h1));
    return try_new(sid, ip, lm, std::min(r1, r2), lv);
  }

  // The mean length of the front sides at node c, mapped by u.
  double mean_side_length(std::uint32_t c, const Eigen::Matrix3d& u) const {
    double sum = 0;
    int n = 0;
    for (std::uint32_t s : {m_front.side_in(c), m_front.side_out(c)})
      if (s != no_id) {
        sum += (u * (node(m_front.side(s).b).point - node(m_front.side(s).a).point)).norm();
        ++n;
      }
    return n > 0 ? sum / n : 0.0;
  }

  bool try_new(std::uint32_t sid, const Ideal_point& ip, const Local_metric& lm, double r,
               const Level& lv) {
    if (!ip.uv.allFinite() || !ip.point.allFinite())
      return false;
    const std::uint32_t c = std::uint32_t(m_mesh->nodes.size());
    m_mesh->nodes.push_back({ip.uv, ip.point, no_vertex, m_g.natural_normal(ip.uv)});
    m_front.push_node();
    if (valid(m_front.side(sid).a, m_front.side(sid).b, c, lv, lm, r, true)) {
      m_grid.insert_node(c, ip.uv);
      commit(sid, c);
      return true;
    }
    ++m_report.rejected_candidates;
    m_mesh->nodes.pop_back();
    m_front.pop_node();
    return false;
  }

  // Where the surface wrinkles at a scale below the size (a groove narrower than the size's
  // floor), the corners' normals say little of the triangle over it: the triangle passes when
  // the surface under it faces its way as a whole (the vector area of the patch's border,
  // sampled at the corners and the sides' middles in the parameter plane, against its normal)
  // and it cuts into no material (neither its new sides' middles nor its centroid lie behind
  // the surface by more than a twentieth of its longest side). Over a convex tube thinner than
  // the triangle, it lies behind the surface; over a groove or a bore, in front, in the air.
  bool steps_over_wrinkle(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Vec3& nt,
                          const Level& lv) const {
    // Only over a groove the size does not follow: elsewhere a disagreeing normal is a fold of
    // the surface (one that passes through itself).
    if (!m_g.floors_concave_curvature())
      return false;
    const Vec2 &ua = node(a).uv, &ub = node(b).uv, &uc = node(c).uv;
    if (!m_g.concave_beyond_floor(0.5 * (ua + uc)) && !m_g.concave_beyond_floor(0.5 * (uc + ub)) &&
        !m_g.concave_beyond_floor((ua + ub + uc) / 3))
      return false;
    const std::array<std::uint32_t, 3> t{a, b, c};
    std::array<Vec3, 6> ring;
    double longest = 0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (node(t[(k + 1) % 3]).point - node(t[k]).point).norm());
    auto in_front = [&](const Vec2& uv, const Vec3& p, Vec3& on_surface) {
      on_surface = m_g.point(uv);
      return (p - on_surface).dot(m_g.natural_normal(uv)) >= -0.05 * longest;
    };
    for (int k = 0; k < 3; ++k) {
      const Face_node &p = node(t[k]), &q = node(t[(k + 1) % 3]);
      ring[2 * k] = p.point;
      // Side (a, b) is the front's, already meshed on its other side.
      if (!in_front(0.5 * (p.uv + q.uv), 0.5 * (p.point + q.point), ring[2 * k + 1]) && k > 0)
        return false;
    }
    Vec3 area = Vec3::Zero();
    for (int k = 1; k + 1 < 6; ++k)
      area += (ring[k] - ring[0]).cross(ring[k + 1] - ring[0]);
    if (area.dot(nt) < lv.cos_normal * area.norm() * nt.norm())
      return false;
    Vec3 s;
    return in_front((node(a).uv + node(b).uv + node(c).uv) / 3,
                    (node(a).point + node(b).point + node(c).point) / 3, s);
  }

  bool same_vertex(std::uint32_t i, std::uint32_t j) const {
    return internal::same_vertex(node(i), node(j));
  }

  bool valid(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Level& lv,
             const Local_metric& lm, double r, bool is_new) {
    const Vec2 &A = node(a).uv, &B = node(b).uv, &C = node(c).uv;
    if (!left_turn(A, B, C))
      return false;
    if (same_vertex(a, c) || same_vertex(b, c))
      return false;
    const bool ac_closes = find_side(c, a) != no_id, cb_closes = find_side(b, c) != no_id;
    // 3D: orientation against the surface and shape, except for the triangles on a pole side,
    // which collapse at the merge by design.
    if (!same_vertex(a, b)) {
      const Vec3 &pa = node(a).point, &pb = node(b).point, &pc = node(c).point;
      const Vec3 nt = (pb - pa).cross(pc - pa);
      const double ntn = nt.norm();
      if (!(ntn > 0))
        return false;
      const Vec3 ns = node(a).normal + node(b).normal + node(c).normal;
      // Whether the triangle steps over a wrinkle, decided when a normal disagrees.
      int over = -1;
      auto steps_over = [&] {
        if (over < 0)
          over = steps_over_wrinkle(a, b, c, nt, lv) ? 1 : 0;
        return over == 1;
      };
      if (nt.dot(ns) < lv.cos_normal * ntn * ns.norm() && !steps_over())
        return false;
      // And at each corner (spanning 140 degrees of a tube, 70 at each corner, a triangle is
      // fat in 3D).
      if (!faces_every_corner(nt, node(a), node(b), node(c), lv.corner_cos_normal) && !steps_over())
        return false;
      // A front corner sharper than the bar allows is closed by nothing better than its
      // isosceles triangle: one nearly as good passes (any later triangle there is worse).
      // A loop of three sides is its triangle, whatever its sharpest corner.
      double bar = lv.quality;
      if (!lm.anisotropic) {
        double corner = 3.2;
        if (ac_closes)
          corner = std::min(corner, corner_angle(pa, pb, pc));
        if (cb_closes)
          corner = std::min(corner, corner_angle(pb, pc, pa));
        if (ac_closes && cb_closes)
          corner = std::min(corner, corner_angle(pc, pa, pb));
        if (corner < 1)
          bar = std::min(bar, 0.9 * best_quality_with_angle(corner));
      }
      if (metric_quality(pa, pb, pc, lm) < bar)
        return false;
    }
    const Vec2 lo = A.cwiseMin(B).cwiseMin(C), hi = A.cwiseMax(B).cwiseMax(C);
    if (!topologically_valid(a, b, c, ac_closes, cb_closes))
      return false;
    // Where the parametrization is distorted, 2D and 3D can disagree (paper section 3):
    // clearances are measured in 3D there (on a sheared patch the side's uv metric misjudges
    // lengths a side away, and every closing triangle would reach across).
    const bool in_3d = needs_3d_check(a, b, c, lm);
    if (is_new && !clearance_ok(c, lm, in_3d, r, lv))
      return false;
    // No front node next to a new edge either: passing that close would leave a sliver pocket
    // in the front (rows of nodes on symmetric surfaces are exactly collinear).
    if (!ac_closes && !edge_clear(a, c, lm, in_3d, r, lv, cb_closes))
      return false;
    if (!cb_closes && !edge_clear(c, b, lm, in_3d, r, lv, ac_closes))
      return false;
    // There too the new edges must keep a 3D distance from the nearby front sides, and the
    // triangle must cut none of the face's triangles.
    if (in_3d) {
      if (!clear_in_3d(a, b, c, ac_closes, cb_closes, lo, hi) || !clear_of_triangles(a, b, c)) {
        ++m_report.rejected_3d;
        return false;
      }
    }
    return true;
  }

  // The parametrization is distorted where the metric is stretched, or where a new edge's
  // length through the side's metric in the parameter plane and its chord's length in 3D
  // differ by more than a quarter: over one triangle, straight in (u, v) is then far from
  // straight on the surface.
  bool needs_3d_check(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                      const Local_metric& lm) const {
    if (m_opt.check_3d_everywhere || distorted(lm.uv))
      return true;
    for (const auto& [i, j] : {std::pair{a, c}, std::pair{c, b}}) {
      const Vec2 d = node(j).uv - node(i).uv;
      const Vec3 e = node(j).point - node(i).point;
      const double l2 = d.dot(lm.uv * d), l3 = e.dot(lm.xyz * e);
      if (!(l2 < 1.5625 * l3 && l3 < 1.5625 * l2))
        return true;
    }
    return false;
  }

  // The 3D index of the face's triangles, built when the first check needs it.
  void ensure_triangle_index() {
    if (m_tri_indexed)
      return;
    m_tri_indexed = true;
    m_tri_index.reset(2 * m_side_length);
    for (std::uint32_t t = 0; t < m_mesh->triangles.size(); ++t)
      index_triangle(t);
  }
  void index_triangle(std::uint32_t t) {
    const Triangle& tr = m_mesh->triangles[t];
    const Vec3 &p = node(tr[0]).point, &q = node(tr[1]).point, &r = node(tr[2]).point;
    m_tri_index.insert(t, p.cwiseMin(q).cwiseMin(r), p.cwiseMax(q).cwiseMax(r));
  }

  // Triangle (a, b, c) cuts no triangle of the face (CGAL's exact predicates): the disjoint
  // ones are tested whole, those sharing a corner by the edges opposite it; those sharing an
  // edge are judged by the orientation checks.
  bool clear_of_triangles(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const std::array<std::uint32_t, 3> t{a, b, c};
    const K::Point_3 pa = kp3(node(a).point), pb = kp3(node(b).point), pc = kp3(node(c).point);
    if (CGAL::collinear(pa, pb, pc))
      return true; // a triangle on a pole side, collapsed at the merge by design
    ensure_triangle_index();
    const K::Triangle_3 nt(pa, pb, pc);
    const Vec3 &A = node(a).point, &B = node(b).point, &C = node(c).point;
    const Vec3 pad = Vec3::Constant(std::max(50 * m_g.tolerance(), 1e-12));
    bool ok = true;
    m_tri_index.for_each(A.cwiseMin(B).cwiseMin(C) - pad, A.cwiseMax(B).cwiseMax(C) + pad,
                         [&](std::uint32_t id) {
                           ++m_work;
                           if (ok)
                             ok = !triangles_cut(t, nt, m_mesh->triangles[id]);
                         });
    return ok;
  }

  bool triangles_cut(const std::array<std::uint32_t, 3>& t, const K::Triangle_3& nt,
                     const Triangle& u) const {
    // Corners shared by index or by mesh vertex (a seam, a pole).
    int shared = 0, si = -1, sj = -1;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (t[i] == u[j] || same_vertex(t[i], u[j])) {
          ++shared;
          si = i;
          sj = j;
        }
    if (shared >= 2)
      return false;
    const K::Point_3 q0 = kp3(node(u[0]).point), q1 = kp3(node(u[1]).point),
                     q2 = kp3(node(u[2]).point);
    if (CGAL::collinear(q0, q1, q2))
      return false;
    const K::Triangle_3 ut(q0, q1, q2);
    if (shared == 0)
      return CGAL::do_intersect(nt, ut);
    const K::Segment_3 tn(nt.vertex(si + 1), nt.vertex(si + 2));
    const K::Segment_3 un(ut.vertex(sj + 1), ut.vertex(sj + 2));
    return CGAL::do_intersect(tn, ut) || CGAL::do_intersect(un, nt);
  }

  // No front node inside or on the triangle, and its new edges cross no front side.
  bool topologically_valid(std::uint32_t a, std::uint32_t b, std::uint32_t c, bool ac_closes,
                           bool cb_closes) {
    const Vec2 &A = node(a).uv, &B = node(b).uv, &C = node(c).uv;
    const Vec2 lo = A.cwiseMin(B).cwiseMin(C), hi = A.cwiseMax(B).cwiseMax(C);
    bool clear = true;
    m_grid.for_nodes(
        lo, hi, [&](std::uint32_t i) { return on_front(i); },
        [&](std::uint32_t i) {
          if (!clear || i == a || i == b || i == c)
            return;
          const Vec2& P = node(i).uv;
          if (P.x() < lo.x() || P.y() < lo.y() || P.x() > hi.x() || P.y() > hi.y())
            return;
          if (CGAL::orientation(kp(A), kp(B), kp(P)) != CGAL::RIGHT_TURN &&
              CGAL::orientation(kp(B), kp(C), kp(P)) != CGAL::RIGHT_TURN &&
              CGAL::orientation(kp(C), kp(A), kp(P)) != CGAL::RIGHT_TURN)
            clear = false;
        });
    if (!clear)
      return false;
    m_grid.for_sides(
        lo, hi, [&](std::uint32_t s) { return alive(s); },
        [&](std::uint32_t s) {
          if (!clear)
            return;
          const std::uint32_t p = m_front.side(s).a, q = m_front.side(s).b;
          if ((!ac_closes && crosses(a, c, p, q)) || (!cb_closes && crosses(c, b, p, q)))
            clear = false;
        });
    return clear;
  }

  // A hole of a few sides left when every level failed (the size-relative clearances cannot be
  // met in it) is closed from its own nodes under the topological checks, the best-shaped
  // triangle first among those that face the surface's way at every corner.
  bool close_small_hole(std::uint32_t sid) {
    if (m_front.loop_length(sid, m_hole_limit) > m_hole_limit)
      return false;
    const std::uint32_t a = m_front.side(sid).a, b = m_front.side(sid).b;
    std::uint32_t best = no_id;
    double best_score = -std::numeric_limits<double>::infinity();
    m_front.for_loop_after(sid, [&](std::uint32_t s) {
      const std::uint32_t c = m_front.side(s).b;
      if (c == a || c == b || !left_turn(node(a).uv, node(b).uv, node(c).uv))
        return;
      if (!topologically_valid(a, b, c, find_side(c, a) != no_id, find_side(b, c) != no_id))
        return;
      // Closing triangles are the long ones of a mesh: those that cut nothing in 3D first
      // (refusing the others would only hand the hole to the fallback, which is blind in 3D).
      ++m_report.checks_3d;
      const bool clear = clear_of_triangles(a, b, c);
      m_report.rejected_3d += !clear;
      const double score = corner_score(a, b, c) - (clear ? 0.0 : 2.0);
      if (score > best_score) {
        best_score = score;
        best = c;
      }
    });
    if (best == no_id)
      return false;
    commit(sid, best);
    return true;
  }

  // The triangle's shape, lowered by one when a corner's surface normal points away from it.
  double corner_score(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    const Vec3 &pa = node(a).point, &pb = node(b).point, &pc = node(c).point;
    const Vec3 nt = (pb - pa).cross(pc - pa);
    const bool facing =
        nt.dot(node(a).normal) > 0 && nt.dot(node(b).normal) > 0 && nt.dot(node(c).normal) > 0;
    return gamma_quality(pa, pb, pc) - (facing ? 0.0 : 1.0);
  }

  // A stretch of more than 5:1 between the metric's principal directions.
  static bool distorted(const Eigen::Matrix2d& m) {
    const double tr = m.trace(), det = m.determinant();
    const double disc = std::sqrt(std::max(tr * tr / 4 - det, 0.0));
    const double lmax = tr / 2 + disc, lmin = tr / 2 - disc;
    return !(lmin > 0) || lmax > 25 * lmin;
  }

  bool clear_in_3d(std::uint32_t a, std::uint32_t b, std::uint32_t c, bool ac_closes,
                   bool cb_closes, const Vec2& lo, const Vec2& hi) {
    const double tol = std::max(50 * m_g.tolerance(), 1e-12);
    const Vec2 pad = 0.25 * (hi - lo);
    bool ok = true;
    ++m_report.checks_3d;
    m_grid.for_sides(
        lo - pad, hi + pad, [&](std::uint32_t s) { return alive(s); },
        [&](std::uint32_t s) {
          if (!ok)
            return;
          const std::uint32_t p = m_front.side(s).a, q = m_front.side(s).b;
          auto too_close = [&](std::uint32_t i, std::uint32_t j) {
            // Sides meeting the edge at a node, or at the same mesh vertex (a pole, a seam), touch
            // it by construction.
            auto meets = [&](std::uint32_t x, std::uint32_t y) {
              return x == y || same_vertex(x, y);
            };
            if (meets(i, p) || meets(i, q) || meets(j, p) || meets(j, q) || same_vertex(p, q))
              return false;
            return segment_distance(node(i).point, node(j).point, node(p).point, node(q).point) <
                   tol;
          };
          if ((!ac_closes && too_close(a, c)) || (!cb_closes && too_close(c, b)))
            ok = false;
        });
    (void)b;
    return ok;
  }

  // Where the metric units are 1: the parameter plane mapped by the factor of the side's uv
  // metric, or, where the parametrization is distorted (the side's uv metric is wrong a length
  // away), the 3D chords mapped by its 3D metric.
  struct Clearance_space {
    Eigen::Matrix2d uv;
    Eigen::Matrix3d xyz;
    bool in_3d;
  };
  Clearance_space clearance_space(const Local_metric& lm, bool in_3d) const {
    if (in_3d)
      return {Eigen::Matrix2d::Zero(), Eigen::LLT<Eigen::Matrix3d>(lm.xyz).matrixU(), true};
    return {Eigen::Matrix2d(Eigen::LLT<Eigen::Matrix2d>(lm.uv).matrixL()).transpose(),
            Eigen::Matrix3d::Zero(), false};
  }
  Vec3 mapped(const Clearance_space& sp, std::uint32_t i) const {
    if (sp.in_3d)
      return sp.xyz * node(i).point;
    const Vec2 x = sp.uv * node(i).uv;
    return Vec3(x.x(), x.y(), 0);
  }
  // The parameter box that holds the points within `reach` metric units of the box [lo, hi];
  // doubled where distances are taken in 3D, the uv metric only estimating them there.
  static std::pair<Vec2, Vec2> search_box(const Vec2& lo, const Vec2& hi, const Local_metric& lm,
                                          double reach, bool in_3d) {
    const Eigen::Matrix2d mi = lm.uv.inverse();
    const Vec2 ext = (in_3d ? 2.0 : 1.0) * reach *
                     Vec2(std::sqrt(std::max(mi(0, 0), 0.0)), std::sqrt(std::max(mi(1, 1), 0.0)));
    return {lo - ext, hi + ext};
  }

  // No front node next to the new edge (i, j).
  // An edge that closes a front corner (its triangle's other two sides are on the front) is
  // as long as the corner's sides are: it keeps a distance in proportion to its own length.
  bool edge_clear(std::uint32_t i, std::uint32_t j, const Local_metric& lm, bool in_3d, double r,
                  const Level& lv, bool closes_corner = false) {
    const Clearance_space sp = clearance_space(lm, in_3d);
    const Vec2 &I = node(i).uv, &J = node(j).uv;
    const Vec3 P = mapped(sp, i), Q = mapped(sp, j);
    const double need = 0.5 * lv.clearance * (closes_corner ? std::min(r, (P - Q).norm()) : r);
    const auto [lo, hi] = search_box(I.cwiseMin(J), I.cwiseMax(J), lm, need, in_3d);
    bool ok = true;
    m_grid.for_nodes(
        lo, hi, [&](std::uint32_t k) { return on_front(k); },
        [&](std::uint32_t k) {
          // In 3D the other copies of a seam node are the node itself.
          if (ok && k != i && k != j && !(in_3d && (same_vertex(k, i) || same_vertex(k, j))) &&
              point_segment_distance(mapped(sp, k), P, Q) < need)
            ok = false;
        });
    return ok;
  }

  // Whether segment (i, j) meets side (p, q) other than at a shared node.
  bool crosses(std::uint32_t i, std::uint32_t j, std::uint32_t p, std::uint32_t q) const {
    if (i == p || i == q || j == p || j == q)
      return false;
    const auto I = kp(node(i).uv), J = kp(node(j).uv), P = kp(node(p).uv), Q = kp(node(q).uv);
    return CGAL::do_intersect(K::Segment_2(I, J), K::Segment_2(P, Q));
  }

  // A new node keeps a distance from the front: from its nodes and sides, in the metric.
  bool clearance_ok(std::uint32_t c, const Local_metric& lm, bool in_3d, double r,
                    const Level& lv) {
    const double need = lv.clearance * r; // metric units
    const double need_node = lv.node_clearance * r;
    const Clearance_space sp = clearance_space(lm, in_3d);
    const Vec2& C = node(c).uv;
    const Vec3 Cn = mapped(sp, c);
    const auto [lo, hi] = search_box(C, C, lm, std::max(need, need_node), in_3d);
    bool ok = true;
    m_grid.for_nodes(
        lo, hi, [&](std::uint32_t i) { return on_front(i); },
        [&](std::uint32_t i) {
          if (ok && i != c && (mapped(sp, i) - Cn).norm() < need_node)
            ok = false;
        });
    if (!ok)
      return false;
    m_grid.for_sides(
        lo, hi, [&](std::uint32_t s) { return alive(s); },
        [&](std::uint32_t s) {
          if (ok && point_segment_distance(Cn, mapped(sp, m_front.side(s).a),
                                           mapped(sp, m_front.side(s).b)) < need)
            ok = false;
        });
    return ok;
  }

  void commit(std::uint32_t sid, std::uint32_t c) {
    const std::uint32_t a = m_front.side(sid).a, b = m_front.side(sid).b;
    // Every rule that forms a triangle tests this: the region lies on the side's left.
    CGAL_assertion(c != a && c != b && left_turn(node(a).uv, node(b).uv, node(c).uv));
    m_mesh->triangles.push_back({a, b, c});
    if (m_tri_indexed)
      index_triangle(std::uint32_t(m_mesh->triangles.size() - 1));
    m_front.kill(sid);
    if (const std::uint32_t s = find_side(c, a); s != no_id)
      m_front.kill(s);
    else
      add_side(a, c);
    if (const std::uint32_t s = find_side(b, c); s != no_id)
      m_front.kill(s);
    else
      add_side(c, b);
    // No side of the new triangle faces it any more: each was closed or replaced.
    CGAL_assertion(find_side(a, b) == no_id && find_side(c, a) == no_id &&
                   find_side(b, c) == no_id);
    m_visitor.on_triangle_created(m_g.face(), a, b, c);
  }

  void stopped_by(Face_report::Stall::Rule rule) {
    m_report.stall = {};
    m_report.stall.rule = rule;
    m_report.stall.open_sides = m_front.size();
  }

  void describe_stall() {
    std::size_t open = 0;
    std::uint32_t first = no_id;
    for (std::uint32_t s : m_front.deferred())
      if (alive(s)) {
        ++open;
        if (first == no_id)
          first = s;
      }
    stopped_by(Face_report::Stall::no_valid_triangle);
    m_report.stall.open_sides = open;
    std::ostringstream os;
    os << open << " front sides could not be closed";
    if (first != no_id) {
      const Face_node& n = node(m_front.side(first).a);
      m_report.stall.located = true;
      m_report.stall.uv = {n.uv.x(), n.uv.y()};
      m_report.stall.point = {n.point.x(), n.point.y(), n.point.z()};
      os << ", the first at (u, v) = (" << n.uv.x() << ", " << n.uv.y() << "), xyz = ("
         << n.point.x() << ", " << n.point.y() << ", " << n.point.z() << ")";
    }
    m_report.reason = os.str();
  }

  const Geometry& m_g;
  const Priority& m_priority;
  Visitor& m_visitor;
  Mesher_options m_opt;
  Face_report& m_report;
  Ideal_point_solver<Geometry> m_ideal;
  Face_mesh* m_mesh = nullptr;
  Uv_grid m_grid;
  Advancing_front<Key> m_front;
  std::vector<std::pair<double, std::uint32_t>> m_cand; // reused: no allocation per step
  std::size_t m_steps = 0;
  std::size_t m_max_steps = 0;
  std::size_t m_work = 0;   // candidates gathered and triangles tested in 3D
  double m_side_length = 1; // the initial front's mean side length in 3D
  Triangle_hash_3 m_tri_index;
  bool m_tri_indexed = false;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
