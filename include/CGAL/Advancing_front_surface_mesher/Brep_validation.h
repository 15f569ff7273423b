// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_BREP_VALIDATION_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_BREP_VALIDATION_H

// Checks that a B-rep, given through any model of BrepMeshingTraits_3, is fit to be meshed:
// closed loops (in the topology and in each face's parameter plane), correctly oriented loops,
// parameter curves on their edges, vertices on their curves, and at most two faces per edge.

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <map>
#include <sstream>
#include <stdexcept>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// What is wrong with a B-rep entity.
enum class Brep_error {
  face_without_loop,                  ///< a face has no boundary loop
  open_loop,                          ///< consecutive coedges of a loop do not share a vertex
  loop_not_closed_in_parameter_space, ///< consecutive parameter curves leave a gap
  inverted_loop, ///< an outer loop runs clockwise or an inner one counter-clockwise
  edge_used_by_more_than_two_faces, ///< a non-manifold edge
  parameter_curve_off_edge,         ///< the surface image of a parameter curve leaves its edge
  vertex_off_curve,                 ///< an edge's curve does not end at its vertices
  inner_loop_outside                ///< an inner loop lies outside the outer loop
};

inline const char* to_string(Brep_error e) {
  switch (e) {
  case Brep_error::face_without_loop:
    return "face without loop";
  case Brep_error::open_loop:
    return "open loop";
  case Brep_error::loop_not_closed_in_parameter_space:
    return "loop not closed in parameter space";
  case Brep_error::inverted_loop:
    return "inverted loop";
  case Brep_error::edge_used_by_more_than_two_faces:
    return "edge used by more than two faces";
  case Brep_error::parameter_curve_off_edge:
    return "parameter curve off its edge";
  case Brep_error::vertex_off_curve:
    return "vertex off its curve";
  case Brep_error::inner_loop_outside:
    return "inner loop outside the outer loop";
  }
  return "unknown";
}

/// One problem found by validate_brep(): the kind, the entity ("face 3", "edge 7") and the
/// details a user needs to find it.
struct Brep_issue {
  Brep_error error;
  std::string entity;
  std::string message;
  std::vector<std::size_t> faces; ///< the ids of the faces it makes unfit to mesh
};

struct Brep_validation_report {
  std::vector<Brep_issue> issues;

  bool is_valid() const { return issues.empty(); }
  bool has(Brep_error e) const {
    for (const Brep_issue& i : issues)
      if (i.error == e)
        return true;
    return false;
  }
  std::string to_string() const {
    std::ostringstream os;
    for (const Brep_issue& i : issues)
      os << i.entity << ": " << Advancing_front_surface_mesher::to_string(i.error) << ": "
         << i.message << "\n";
    return os.str();
  }
};

/// Thrown by check_brep() with the whole report in its message.
class Invalid_brep : public std::runtime_error {
public:
  explicit Invalid_brep(Brep_validation_report r)
      : std::runtime_error("invalid B-rep:\n" + r.to_string()), m_report(std::move(r)) {}
  const Brep_validation_report& report() const { return m_report; }

private:
  Brep_validation_report m_report;
};

namespace internal {

template <class Traits>
class Brep_validator {
public:
  using Face_index = typename Traits::Face_index;
  using Edge_index = typename Traits::Edge_index;
  using Coedge_index = typename Traits::Coedge_index;
  using Point_2 = typename Traits::Point_2;

  /// `acceptance(p)`: the deviation that cannot show in the mesh near point p.
  Brep_validator(const Traits& t, std::function<double(const typename Traits::Point_3&)> acceptance)
      : m_t(t), m_accept_at(std::move(acceptance)) {}

  Brep_validation_report run() {
    for (Edge_index e : m_t.edges())
      check_edge(e);
    for (Face_index f : m_t.faces())
      check_face(f);
    return std::move(m_r);
  }

private:
  static constexpr int samples = 16;
  // Real CAD keeps parameter curves within a few tolerances of their edges, and parameter-space
  // gaps small but not zero; a mesher takes edge nodes on the 3D curves, so these are harmless.
  // A gap across a pole (a period wide) or a curve that leaves its edge is still caught.
  static constexpr double curve_tolerance_factor = 10;
  static constexpr double parameter_gap = 1e-2; // of the face's parameter-box diagonal

  void add(Brep_error e, std::string entity, std::string msg, std::vector<std::size_t> faces) {
    m_r.issues.push_back({e, std::move(entity), std::move(msg), std::move(faces)});
  }
  std::vector<std::size_t> faces_of(Edge_index e) const {
    std::vector<std::size_t> fs;
    for (Coedge_index c : m_t.coedges(e))
      fs.push_back(m_t.face(c).id());
    std::sort(fs.begin(), fs.end());
    fs.erase(std::unique(fs.begin(), fs.end()), fs.end());
    return fs;
  }
  static std::string num(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
  }
  static std::string name(const char* kind, std::size_t id) {
    return std::string(kind) + " " + std::to_string(id);
  }
  static double dist(const typename Traits::Point_3& a, const typename Traits::Point_3& b) {
    const double x = CGAL::to_double(a.x() - b.x()), y = CGAL::to_double(a.y() - b.y()),
                 z = CGAL::to_double(a.z() - b.z());
    return std::sqrt(x * x + y * y + z * z);
  }
  static double dist2d(const Point_2& a, const Point_2& b) {
    return std::hypot(CGAL::to_double(a.x() - b.x()), CGAL::to_double(a.y() - b.y()));
  }

  void check_edge(Edge_index e) {
    const std::size_t uses = m_t.coedges(e).size();
    if (uses > 2)
      add(Brep_error::edge_used_by_more_than_two_faces, name("edge", e.id()),
          "used " + std::to_string(uses) + " times", faces_of(e));
    if (m_t.is_degenerate(e))
      return;
    const auto [t0, t1] = m_t.parameter_range(e);
    const double tol = CGAL::to_double(m_t.tolerance(e));
    const double d0 = dist(m_t.point(e, t0), m_t.point(m_t.source(e)));
    const double d1 = dist(m_t.point(e, t1), m_t.point(m_t.target(e)));
    const double tv0 = std::max({tol, CGAL::to_double(m_t.tolerance(m_t.source(e))),
                                 m_accept_at(m_t.point(m_t.source(e)))});
    const double tv1 = std::max({tol, CGAL::to_double(m_t.tolerance(m_t.target(e))),
                                 m_accept_at(m_t.point(m_t.target(e)))});
    if (d0 > tv0)
      add(Brep_error::vertex_off_curve, name("edge", e.id()),
          "starts " + num(d0) + " from its source vertex " + std::to_string(m_t.source(e).id()) +
              " (tolerance " + num(tv0) + ")",
          faces_of(e));
    if (d1 > tv1)
      add(Brep_error::vertex_off_curve, name("edge", e.id()),
          "ends " + num(d1) + " from its target vertex " + std::to_string(m_t.target(e).id()) +
              " (tolerance " + num(tv1) + ")",
          faces_of(e));
  }

  void check_face(Face_index f) {
    const std::size_t nl = m_t.number_of_loops(f);
    if (nl == 0) {
      add(Brep_error::face_without_loop, name("face", f.id()), "no boundary loop", {f.id()});
      return;
    }
    for (std::size_t l = 0; l < nl; ++l)
      check_loop(f, l);
    // On a periodic surface, loops need not nest in the parameter plane (a cylinder's two rims).
    if (m_t.is_u_periodic(f) || m_t.is_v_periodic(f))
      return;
    double sagitta = 0;
    const std::vector<Uv> outer = loop_polygon(f, 0, sagitta);
    if (outer.size() < 3)
      return;
    for (std::size_t l = 1; l < nl; ++l) {
      if (m_t.loop(f, l).empty())
        continue;
      // A point inside the loop's first edge: a vertex may touch the outer loop. Outside the
      // sampled polygon by more than its chords' sagitta: outside the loop.
      const Coedge_index c = m_t.loop(f, l).front();
      const auto [t0, t1] = m_t.parameter_range(m_t.edge(c));
      const Uv p = uv(m_t.parameter_point(c, 0.5 * (t0 + t1)));
      if (CGAL::bounded_side_2(outer.begin(), outer.end(), p, Epick()) != CGAL::ON_UNBOUNDED_SIDE)
        continue;
      const double d = distance(outer, p);
      if (d > 2 * sagitta + 1e-9 * uv_diag(f))
        add(Brep_error::inner_loop_outside, name("face", f.id()) + " loop " + std::to_string(l),
            "its point (" + num(p.x()) + ", " + num(p.y()) +
                ") is outside the outer loop in the parameter plane, " + num(d) + " from it",
            {f.id()});
    }
  }

  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Uv = Epick::Point_2;
  static Uv uv(const Point_2& q) { return Uv(CGAL::to_double(q.x()), CGAL::to_double(q.y())); }

  double uv_diag(Face_index f) const {
    const auto box = m_t.parameter_bounds(f);
    return std::hypot(box.u.length(), box.v.length());
  }

  // Loop l of face f sampled in the parameter plane, in loop order, and the largest distance
  // of a chord's midpoint from the curve.
  std::vector<Uv> loop_polygon(Face_index f, std::size_t l, double& sagitta) const {
    std::vector<Uv> out;
    const int n = 4 * samples;
    for (const Coedge_index c : m_t.loop(f, l)) {
      const auto [t0, t1] = m_t.parameter_range(m_t.edge(c));
      const double a = m_t.is_reversed(c) ? t1 : t0, b = m_t.is_reversed(c) ? t0 : t1;
      Uv from = uv(m_t.parameter_point(c, a));
      for (int k = 0; k < n; ++k) {
        const double s = a + (b - a) * k / n, e = a + (b - a) * (k + 1) / n;
        const Uv to = uv(m_t.parameter_point(c, e)),
                 mid = uv(m_t.parameter_point(c, 0.5 * (s + e)));
        sagitta =
            std::max(sagitta, std::sqrt(CGAL::squared_distance(mid, CGAL::midpoint(from, to))));
        out.push_back(from);
        from = to;
      }
    }
    return out;
  }

  static double distance(const std::vector<Uv>& polygon, const Uv& p) {
    double d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
      d2 = std::min(d2, CGAL::squared_distance(p, Epick::Segment_2(polygon[j], polygon[i])));
    return std::sqrt(d2);
  }

  // uv of a coedge where the loop enters it and where it leaves it.
  Point_2 uv_start(Coedge_index c) const {
    const auto [t0, t1] = m_t.parameter_range(m_t.edge(c));
    return m_t.parameter_point(c, m_t.is_reversed(c) ? t1 : t0);
  }
  Point_2 uv_end(Coedge_index c) const {
    const auto [t0, t1] = m_t.parameter_range(m_t.edge(c));
    return m_t.parameter_point(c, m_t.is_reversed(c) ? t0 : t1);
  }

  // A parameter gap that is a plain small gap in 3D, not a jump across a pole (where the
  // surface collapses along the gap) or a period (where the gap's image goes round the
  // surface): its image is as short as the 3D gap and the surface does not collapse along it.
  bool plain_gap(Face_index f, const Point_2& a, const Point_2& b, double tol,
                 double uv_diag) const {
    const int n = 8;
    double image = 0, du = CGAL::to_double(b.x() - a.x()), dv = CGAL::to_double(b.y() - a.y());
    auto at = [&](double s) {
      return m_t.point(f,
                       Point_2(CGAL::to_double(a.x()) + s * du, CGAL::to_double(a.y()) + s * dv));
    };
    for (int k = 0; k < n; ++k)
      image += dist(at(double(k) / n), at(double(k + 1) / n));
    if (image > 2 * tol)
      return false;
    // The surface's speed along the gap's direction at the middle of the box, for reference.
    const auto box = m_t.parameter_bounds(f);
    const double len = std::hypot(du, dv), step = 1e-2 * uv_diag;
    const double cu = 0.5 * (box.u.min + box.u.max), cv = 0.5 * (box.v.min + box.v.max);
    const double speed =
        dist(m_t.point(f, Point_2(cu - 0.5 * step * du / len, cv - 0.5 * step * dv / len)),
             m_t.point(f, Point_2(cu + 0.5 * step * du / len, cv + 0.5 * step * dv / len))) /
        step;
    return image > 1e-3 * len * speed;
  }

  void check_loop(Face_index f, std::size_t l) {
    const auto& loop = m_t.loop(f, l);
    const std::string where = name("face", f.id()) + " loop " + std::to_string(l);
    const double ftol = CGAL::to_double(m_t.tolerance(f));
    const double uv_diag = this->uv_diag(f);
    double area = 0;
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Coedge_index c = loop[i], next = loop[(i + 1) % n];
      const Edge_index e = m_t.edge(c);
      check_parameter_curve(f, c, where, ftol);
      if (m_t.end_vertex(c) != m_t.start_vertex(next))
        add(Brep_error::open_loop, where,
            "coedge " + std::to_string(i) + " (edge " + std::to_string(e.id()) +
                ") ends at vertex " + std::to_string(m_t.end_vertex(c).id()) + " but coedge " +
                std::to_string((i + 1) % n) + " (edge " + std::to_string(m_t.edge(next).id()) +
                ") starts at vertex " + std::to_string(m_t.start_vertex(next).id()),
            {f.id()});
      // The gap must be small in 3D (tolerance) and in the parameter plane (a jump across a
      // pole costs nothing in 3D but leaves the parameter polygon open).
      const Point_2 a = uv_end(c), b = uv_start(next);
      // The junction is a vertex: its tolerance (which CAD systems enlarge to cover such gaps)
      // counts as well as the face's and both edges'.
      const double tol3 = std::max({ftol, CGAL::to_double(m_t.tolerance(e)),
                                    CGAL::to_double(m_t.tolerance(m_t.edge(next))),
                                    CGAL::to_double(m_t.tolerance(m_t.end_vertex(c))),
                                    m_accept_at(m_t.point(m_t.end_vertex(c)))});
      const double g3 = dist(m_t.point(f, a), m_t.point(f, b));
      const double g2 = dist2d(a, b);
      // Each end within the vertex's tolerance: the ends may be twice that apart.
      const double vtol = CGAL::to_double(m_t.tolerance(m_t.end_vertex(c)));
      const double gap_tol = std::max(tol3, 2 * vtol);
      if (g3 > gap_tol || (g2 > parameter_gap * uv_diag && !plain_gap(f, a, b, gap_tol, uv_diag)))
        add(Brep_error::loop_not_closed_in_parameter_space, where,
            "gap between coedge " + std::to_string(i) + " and coedge " +
                std::to_string((i + 1) % n) + ": " + num(g2) + " in parameter space, " + num(g3) +
                " in 3D (tolerance " + num(tol3) + ")",
            {f.id()});
      area += signed_area(c);
    }
    const bool outer = l == 0;
    const double tiny = 1e-12 * uv_diag * uv_diag;
    if ((outer && !(area > tiny)) || (!outer && !(area < -tiny)))
      add(Brep_error::inverted_loop, where,
          std::string(outer ? "outer" : "inner") + " loop has signed parameter area " + num(area) +
              "; outer loops must run counter-clockwise and inner loops "
              "clockwise in the parameter plane",
          {f.id()});
  }

  // The shoelace sum over the coedge's parameter curve, traversed in loop direction.
  double signed_area(Coedge_index c) const {
    const auto [t0, t1] = m_t.parameter_range(m_t.edge(c));
    const bool rev = m_t.is_reversed(c);
    double a = 0;
    Point_2 prev = uv_start(c);
    for (int k = 1; k <= 4 * samples; ++k) {
      const double s = double(k) / (4 * samples);
      const double t = rev ? t1 + (t0 - t1) * s : t0 + (t1 - t0) * s;
      const Point_2 q = m_t.parameter_point(c, t);
      a += 0.5 * CGAL::to_double(prev.x() * q.y() - q.x() * prev.y());
      prev = q;
    }
    return a;
  }

  void check_parameter_curve(Face_index f, Coedge_index c, const std::string& where, double ftol) {
    const Edge_index e = m_t.edge(c);
    const auto [t0, t1] = m_t.parameter_range(e);
    const double base = curve_tolerance_factor * std::max(ftol, CGAL::to_double(m_t.tolerance(e)));
    double worst = 0, worst_t = t0, tol = base;
    // The deviation that matters is the largest one above what is acceptable where it is.
    for (int k = 0; k <= samples; ++k) {
      const double t = t0 + (t1 - t0) * k / samples;
      const auto q = m_t.point(e, t);
      const double d = dist(m_t.point(f, m_t.parameter_point(c, t)), q);
      const double allowed = std::max(base, m_accept_at(q));
      if (d - allowed > worst - tol) {
        worst = d;
        worst_t = t;
        tol = allowed;
      }
    }
    if (worst > tol)
      add(Brep_error::parameter_curve_off_edge, where,
          "parameter curve of edge " + std::to_string(e.id()) + " lies " + num(worst) +
              " from the edge at t = " + num(worst_t) + " (tolerance " + num(tol) + ")",
          {f.id()});
  }

  const Traits& m_t;
  std::function<double(const typename Traits::Point_3&)> m_accept_at; // invisible in the mesh
  Brep_validation_report m_r;
};

} // namespace internal

/// Every problem of the B-rep, each with the entity and the reason; an empty report when the
/// B-rep is fit to be meshed. Gaps and deviations below `acceptance` (a length, 0 by default)
/// pass whatever the entities' tolerances say: the mesher passes a small fraction of the
/// smallest mesh size, below which a defect of the CAD cannot show in the mesh.
template <class BrepTraits>
Brep_validation_report validate_brep(const BrepTraits& traits, double acceptance = 0) {
  return internal::Brep_validator<BrepTraits>(
             traits, [acceptance](const typename BrepTraits::Point_3&) { return acceptance; })
      .run();
}

/// As above, with an acceptance that depends on where the defect is (a fraction of the local
/// mesh size, for a size that varies).
template <class BrepTraits, class Acceptance>
Brep_validation_report validate_brep_locally(const BrepTraits& traits,
                                             const Acceptance& acceptance) {
  return internal::Brep_validator<BrepTraits>(traits, acceptance).run();
}

/// Throws `Invalid_brep` with the whole report when validate_brep() finds a problem.
template <class BrepTraits>
void check_brep(const BrepTraits& traits) {
  Brep_validation_report r = validate_brep(traits);
  if (!r.is_valid())
    throw Invalid_brep(std::move(r));
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
