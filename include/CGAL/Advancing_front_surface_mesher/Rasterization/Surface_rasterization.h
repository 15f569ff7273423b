// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_RASTERIZATION_SURFACE_RASTERIZATION_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_RASTERIZATION_SURFACE_RASTERIZATION_H

// The rasterization of a trimmed face (paper section 6.2). The trimming loops, rasterized as
// curves, become polygons of the parameter plane. Iso-curve probes, split by the curve criteria
// with the angle between end normals, give the stencil values in u and v. A scan line along
// every stencil iso-curve keeps its parts inside the polygons (even-odd rule) and splits them
// again; a stencil point inside gets the length of the pieces through it. Raster boxes: one
// cube per inner stencil point, and one box per straight piece of the scan lines, so that the
// face is covered where stencil points are farther apart than their lengths.

#include <CGAL/Advancing_front_surface_mesher/Rasterization/Curve_rasterization.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A box of space with the sample length it asks for.
struct Raster_box {
  CGAL::Bbox_3 box;
  double length;
};

/// How finely a face is probed.
struct Surface_rasterization_options {
  int probes = 7;                ///< iso-curve probes per direction, equally spaced
  std::size_t max_stencil = 200; ///< stencil values per direction at most
};

/// A stencil point: parameters, position, the sample length of the scan-line pieces through it
/// (the smaller of the two directions) and whether it is inside the trimmed face.
struct Stencil_point {
  Vec2 uv;
  Vec3 point;
  double length;
  bool inside;
};

/// What rasterizing one face gives: its trimming polygons, its stencil (row-major, u fastest)
/// and its raster boxes.
struct Face_rasterization {
  std::vector<std::vector<Vec2>> polygons;
  std::vector<double> u, v;
  std::vector<Stencil_point> stencil;
  std::vector<Raster_box> boxes;
};

namespace internal {

/// The intervals of the line `coordinate k == c` inside the polygons by the even-odd rule
/// (half-open crossings, so that a vertex on the line is counted once).
inline std::vector<std::pair<double, double>>
inside_intervals(const std::vector<std::vector<Vec2>>& polygons, int k, double c) {
  std::vector<double> x;
  for (const std::vector<Vec2>& poly : polygons)
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[(i + 1) % poly.size()];
      if ((a[k] <= c) == (b[k] <= c))
        continue;
      const double w = (c - a[k]) / (b[k] - a[k]);
      x.push_back(a[1 - k] + w * (b[1 - k] - a[1 - k]));
    }
  std::sort(x.begin(), x.end());
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i + 1 < x.size(); i += 2)
    if (x[i + 1] > x[i])
      out.push_back({x[i], x[i + 1]});
  return out;
}

template <class Traits>
class Face_rasterizer {
public:
  using Face_index = typename Traits::Face_index;

  Face_rasterizer(const Traits& tr, Face_index f, const Rasterization_parameters& p,
                  const Surface_rasterization_options& o)
      : m_tr(tr), m_f(f), m_p(p), m_o(o) {
    const auto b = tr.parameter_bounds(f);
    m_lo = Vec2(b.u.min, b.v.min);
    m_hi = Vec2(b.u.max, b.v.max);
  }

  /// `edge_segments(e)` gives the raster segments of edge e (rasterized once per model).
  template <class Edge_segments>
  Face_rasterization run(const Edge_segments& edge_segments) const {
    Face_rasterization r;
    r.polygons = trim_polygons(edge_segments);
    r.u = stencil_values(0);
    r.v = stencil_values(1);
    scan(r);
    return r;
  }

private:
  Vec2 uv_of(typename Traits::Coedge_index c, double t) const {
    const auto q = m_tr.parameter_point(c, t);
    return Vec2(CGAL::to_double(q.x()), CGAL::to_double(q.y()));
  }
  Vec3 point(const Vec2& uv) const {
    return to_vec3(m_tr.point(m_f, typename Traits::Point_2(uv.x(), uv.y())));
  }
  Vec3 normal(const Vec2& uv) const {
    const auto n = m_tr.normal(m_f, typename Traits::Point_2(uv.x(), uv.y()));
    return Vec3(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()));
  }

  // Each loop's rasterized coedges mapped to the parameter plane, with three more points per
  // segment so that the polygon follows a parameter curve that bends in the plane.
  template <class Edge_segments>
  std::vector<std::vector<Vec2>> trim_polygons(const Edge_segments& edge_segments) const {
    std::vector<std::vector<Vec2>> polys;
    for (std::size_t l = 0; l < m_tr.number_of_loops(m_f); ++l) {
      std::vector<Vec2> poly;
      for (auto c : m_tr.loop(m_f, l)) {
        const auto e = m_tr.edge(c);
        std::vector<double> t;
        if (m_tr.is_degenerate(e)) {
          const auto range = m_tr.parameter_range(e);
          t.push_back(CGAL::to_double(range.first)); // (assigning a list trips GCC 12's -Wnonnull)
          t.push_back(CGAL::to_double(range.second));
        } else {
          for (const Raster_segment& s : edge_segments(e))
            for (int k = 0; k < 4; ++k)
              t.push_back(s.t0 + (s.t1 - s.t0) * k / 4);
          if (!t.empty())
            t.push_back(edge_segments(e).back().t1);
        }
        if (m_tr.is_reversed(c))
          std::reverse(t.begin(), t.end());
        // The last point is the next coedge's first.
        for (std::size_t i = 0; i + 1 < t.size(); ++i)
          poly.push_back(uv_of(c, t[i]));
      }
      if (poly.size() >= 3)
        polys.push_back(std::move(poly));
    }
    return polys;
  }

  struct Sample {
    double t;
    Vec3 point, normal;
  };

  // Point and unit normal (up to orientation, which the angles between normals ignore) in one
  // evaluation; the limit normal where the parametrization is singular.
  Sample sample(int k, double c, double t) const {
    Vec2 uv;
    uv[k] = t;
    uv[1 - k] = c;
    const auto ev = m_tr.evaluate(m_f, typename Traits::Point_2(uv.x(), uv.y()), 1);
    const Vec3 du = to_vec3(ev.du), dv = to_vec3(ev.dv);
    Vec3 n = du.cross(dv);
    const double len = n.norm();
    n = len > 1e-12 * du.norm() * dv.norm() && len > 0 ? Vec3(n / len) : normal(uv);
    return {t, to_vec3(ev.point), n};
  }

  // Splits the iso-curve `coordinate 1-k == c` through the samples `x` (in increasing t): the
  // pieces grow sample by sample while they fit the criteria (normals' turning above Lmin);
  // the end of a piece is found by bisection between the last sample that fits and the first
  // that does not. Lengths are those of the polyline through the samples.
  std::vector<Arc_piece> walk_iso(int k, double c, const std::vector<Sample>& x) const {
    std::vector<Arc_piece> out;
    if (x.size() < 2)
      return out;
    Sample start = x[0], last = x[0];
    double s_start = 0, s_last = 0; // arc length at the piece's start and at `last`
    auto fits = [&](const Sample& q, double len) {
      return len <= m_p.max_length &&
             (len <= m_p.min_length || turning(start.normal, q.normal) <= m_p.max_angle);
    };
    for (std::size_t i = 1; i < x.size();) {
      const double len = s_last - s_start + (x[i].point - last.point).norm();
      if (fits(x[i], len)) {
        s_last = s_start + len;
        last = x[i++];
        continue;
      }
      Sample lo = last, hi = x[i];
      double lo_len = s_last - s_start;
      for (int it = 0; it < 8; ++it) {
        const Sample mid = sample(k, c, 0.5 * (lo.t + hi.t));
        const double mid_len = s_last - s_start + (mid.point - last.point).norm();
        if (fits(mid, mid_len)) {
          lo = mid;
          lo_len = mid_len;
        } else {
          hi = mid;
        }
      }
      if (!(lo.t > start.t)) { // not even a sliver fits: take the first bisection point
        lo = hi;
        lo_len = s_last - s_start + (hi.point - last.point).norm();
      }
      out.push_back({s_start, s_start + lo_len, start.t, lo.t});
      s_start = s_last = s_start + lo_len;
      start = last = lo;
    }
    const double rest = s_last - s_start;
    if (rest > 0)
      out.push_back({s_start, s_last, start.t, last.t});
    join_short_rest(out);
    return out;
  }

  // A last piece shorter than Lmin joins the one before, or the two share their length.
  void join_short_rest(std::vector<Arc_piece>& out) const {
    if (out.size() < 2)
      return;
    Arc_piece& b = out.back();
    Arc_piece& a = out[out.size() - 2];
    if (b.s1 - b.s0 >= m_p.min_length)
      return;
    if (b.s1 - a.s0 <= m_p.max_length || b.s1 - b.s0 <= 0.01 * (a.s1 - a.s0)) {
      a.s1 = b.s1;
      a.t1 = b.t1;
      out.pop_back();
      return;
    }
    a.s1 = b.s0 = 0.5 * (a.s0 + b.s1);
    a.t1 = b.t0 = 0.5 * (a.t0 + b.t1); // the parameter halfway stands for half the length
  }

  // The samples of an iso-curve from a to b: the given values, and `between` more in each
  // interval.
  template <class At>
  std::vector<Sample> samples(int k, double c, double a, double b, const std::vector<double>& at,
                              int between, const At& cached) const {
    std::vector<Sample> x;
    x.reserve((at.size() + 1) * std::size_t(between + 1) + 1);
    double prev = a;
    x.push_back(sample(k, c, a));
    auto fill = [&](double to) {
      for (int q = 1; q <= between; ++q)
        x.push_back(sample(k, c, prev + (to - prev) * q / (between + 1)));
    };
    for (std::size_t i = 0; i < at.size(); ++i) {
      fill(at[i]);
      x.push_back(cached(i));
      prev = at[i];
    }
    fill(b);
    x.push_back(sample(k, c, b));
    return x;
  }

  // Probe breakpoints merged: a value is kept when it is at least half the local parameter
  // step from the last one kept; the bounds themselves are left to the trimming curves.
  std::vector<double> stencil_values(int k) const {
    const double a = m_lo[k], b = m_hi[k];
    if (!(b > a))
      return {};
    std::vector<std::pair<double, double>> cand; // value, its piece's parameter step
    for (int j = 0; j < m_o.probes; ++j) {
      const double c = m_lo[1 - k] + (m_hi[1 - k] - m_lo[1 - k]) * (j + 0.5) / m_o.probes;
      const std::vector<Sample> x =
          samples(k, c, a, b, {}, 63, [&](std::size_t) { return Sample{}; });
      for (const Arc_piece& q : walk_iso(k, c, x)) {
        cand.push_back({q.t0, q.t1 - q.t0});
        cand.push_back({q.t1, q.t1 - q.t0});
      }
    }
    std::sort(cand.begin(), cand.end());
    const double eps = 1e-9 * (b - a);
    for (double factor = 0.5;; factor *= 2) {
      std::vector<double> out;
      double last = a, last_step = 0;
      for (const auto& [x, step] : cand) {
        if (x <= a + eps || x >= b - eps)
          continue;
        if (out.empty() || x - last >= factor * std::min(step, last_step)) {
          out.push_back(x);
          last = x;
          last_step = step;
        }
      }
      if (out.size() <= m_o.max_stencil)
        return out;
    }
  }

  // The scan lines in both directions: each line's inner parts split, their pieces boxed, and
  // the stencil points on them given the length of the piece through them.
  void scan(Face_rasterization& r) const {
    const std::size_t nu = r.u.size(), nv = r.v.size();
    // Each stencil point is evaluated once, by the first scan line through it.
    std::vector<Sample> grid(nu * nv);
    std::vector<char> evaluated(nu * nv, 0);
    auto at_grid = [&](std::size_t id, int k, double c, double t) {
      if (!evaluated[id]) {
        grid[id] = sample(k, c, t);
        evaluated[id] = 1;
      }
      Sample q = grid[id];
      q.t = t;
      return q;
    };
    std::vector<double> length[2];
    std::vector<char> inside[2];
    struct Line_part { // the pieces of one inner part of a scan line, and its stencil points
      int k;
      double c;
      std::vector<Arc_piece> pieces;
      std::vector<std::pair<double, std::size_t>> stencil; // parameter, stencil id
    };
    std::vector<Line_part> parts;
    for (int k = 0; k < 2; ++k) {
      length[k].assign(nu * nv, std::numeric_limits<double>::infinity());
      inside[k].assign(nu * nv, 0);
      const std::vector<double>& along = k == 0 ? r.u : r.v;
      const std::vector<double>& lines = k == 0 ? r.v : r.u;
      for (std::size_t j = 0; j < lines.size(); ++j)
        for (const auto& [a, b] : inside_intervals(r.polygons, 1 - k, lines[j])) {
          const std::size_t first =
              std::size_t(std::upper_bound(along.begin(), along.end(), a) - along.begin());
          const std::size_t last =
              std::size_t(std::lower_bound(along.begin(), along.end(), b) - along.begin());
          const std::vector<double> inner(along.begin() + first, along.begin() + last);
          auto id_of = [&](std::size_t i) { return k == 0 ? j * nu + i : i * nu + j; };
          Line_part part{k, lines[j], {}, {}};
          part.pieces =
              walk_iso(k, lines[j], samples(k, lines[j], a, b, inner, 1, [&](std::size_t q) {
                         return at_grid(id_of(first + q), k, lines[j], inner[q]);
                       }));
          std::size_t q = 0;
          for (std::size_t i = first; i < last; ++i) {
            while (q + 1 < part.pieces.size() && part.pieces[q].t1 < along[i])
              ++q;
            inside[k][id_of(i)] = 1;
            if (q < part.pieces.size())
              length[k][id_of(i)] = part.pieces[q].s1 - part.pieces[q].s0;
            part.stencil.push_back({along[i], id_of(i)});
          }
          parts.push_back(std::move(part));
        }
    }
    // A piece's box asks for its own length, and for no more than the lengths across it at the
    // stencil points it spans or lies between: where neighbouring stencil points are farther
    // apart than their sample lengths (along a cylinder, whose probes are Lmax apart), the
    // boxes between them hold those lengths.
    for (const Line_part& part : parts) {
      const std::vector<double>& across = length[1 - part.k];
      std::size_t lo = 0;
      for (const Arc_piece& q : part.pieces) {
        double h = q.s1 - q.s0;
        while (lo + 1 < part.stencil.size() && part.stencil[lo + 1].first <= q.t0)
          ++lo;
        for (std::size_t i = lo; i < part.stencil.size(); ++i) {
          h = std::min(h, across[part.stencil[i].second]);
          if (part.stencil[i].first >= q.t1)
            break;
        }
        box_piece(part.k, part.c, q, h, r.boxes);
      }
    }
    r.stencil.reserve(nu * nv);
    for (std::size_t j = 0; j < nv; ++j)
      for (std::size_t i = 0; i < nu; ++i) {
        const std::size_t id = j * nu + i;
        Stencil_point s;
        s.uv = Vec2(r.u[i], r.v[j]);
        s.inside = inside[0][id] && inside[1][id];
        s.length = std::min(length[0][id], length[1][id]);
        s.point = s.inside ? at_grid(id, 0, r.v[j], r.u[i]).point : Vec3::Zero();
        if (s.inside && std::isfinite(s.length)) {
          const Vec3 h = Vec3::Constant(0.5 * s.length);
          r.boxes.push_back({segment_box(s.point - h, s.point + h), s.length});
        }
        r.stencil.push_back(s);
      }
  }

  void box_piece(int k, double c, const Arc_piece& q, double length,
                 std::vector<Raster_box>& out) const {
    Vec2 a, b;
    a[k] = q.t0;
    b[k] = q.t1;
    a[1 - k] = b[1 - k] = c;
    out.push_back({segment_box(point(a), point(b)), length});
  }

  const Traits& m_tr;
  Face_index m_f;
  Rasterization_parameters m_p;
  Surface_rasterization_options m_o;
  Vec2 m_lo, m_hi;
};

} // namespace internal

/// Rasterizes face `f` of `tr`; `edge_segments(e)` gives the raster segments of edge e (as
/// `rasterize_curve` makes them).
template <class Traits, class Edge_segments>
Face_rasterization
rasterize_face(const Traits& tr, typename Traits::Face_index f, const Rasterization_parameters& p,
               const Edge_segments& edge_segments, const Surface_rasterization_options& o = {}) {
  p.check();
  return internal::Face_rasterizer<Traits>(tr, f, p, o).run(edge_segments);
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
