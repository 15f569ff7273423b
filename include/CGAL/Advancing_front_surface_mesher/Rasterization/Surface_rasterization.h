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
          t = {CGAL::to_double(range.first), CGAL::to_double(range.second)};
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

  // The iso-curve `coordinate 1-k == c`, coordinate k running over [a, b], split by the
  // criteria with the normals' turning, on a polyline of `samples` pieces for the arc length.
  std::vector<Arc_piece> split_iso(int k, double c, double a, double b, std::size_t samples) const {
    auto uv = [&](double t) {
      Vec2 x;
      x[k] = t;
      x[1 - k] = c;
      return x;
    };
    std::vector<double> s(samples + 1, 0.0);
    Vec3 prev = point(uv(a));
    for (std::size_t i = 1; i <= samples; ++i) {
      const Vec3 q = point(uv(a + (b - a) * double(i) / double(samples)));
      s[i] = s[i - 1] + (q - prev).norm();
      prev = q;
    }
    const double total = s.back();
    auto parameter_at = [&](double x) {
      const std::size_t i = std::min<std::size_t>(
          samples - 1, std::size_t(std::upper_bound(s.begin(), s.end(), x) - s.begin() - 1));
      const double w = s[i + 1] > s[i] ? (x - s[i]) / (s[i + 1] - s[i]) : 0.0;
      return a + (b - a) * (double(i) + std::clamp(w, 0.0, 1.0)) / double(samples);
    };
    return split_arc(
        total, a, b, parameter_at, [&](double t) { return normal(uv(t)); }, m_p,
        1e-3 * m_p.min_length);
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
      for (const Arc_piece& q : split_iso(k, c, a, b, 64)) {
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
    std::vector<double> length[2];
    std::vector<char> inside[2];
    for (int k = 0; k < 2; ++k) {
      length[k].assign(nu * nv, std::numeric_limits<double>::infinity());
      inside[k].assign(nu * nv, 0);
      const std::vector<double>& along = k == 0 ? r.u : r.v;
      const std::vector<double>& lines = k == 0 ? r.v : r.u;
      for (std::size_t j = 0; j < lines.size(); ++j)
        for (const auto& [a, b] : inside_intervals(r.polygons, 1 - k, lines[j])) {
          const auto first = std::lower_bound(along.begin(), along.end(), a);
          const auto last = std::upper_bound(along.begin(), along.end(), b);
          const std::size_t inner = std::size_t(last - first);
          const std::vector<Arc_piece> pieces =
              split_iso(k, lines[j], a, b, std::min<std::size_t>(1024, 16 + 4 * inner));
          box_pieces(k, lines[j], pieces, r.boxes);
          std::size_t q = 0;
          for (auto it = first; it != last; ++it) {
            while (q + 1 < pieces.size() && pieces[q].t1 < *it)
              ++q;
            const std::size_t i = std::size_t(it - along.begin());
            const std::size_t id = k == 0 ? j * nu + i : i * nu + j;
            inside[k][id] = 1;
            if (q < pieces.size())
              length[k][id] = pieces[q].s1 - pieces[q].s0;
          }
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
        s.point = s.inside ? point(s.uv) : Vec3::Zero();
        if (s.inside && std::isfinite(s.length)) {
          const Vec3 h = Vec3::Constant(0.5 * s.length);
          r.boxes.push_back({segment_box(s.point - h, s.point + h), s.length});
        }
        r.stencil.push_back(s);
      }
  }

  void box_pieces(int k, double c, const std::vector<Arc_piece>& pieces,
                  std::vector<Raster_box>& out) const {
    for (const Arc_piece& q : pieces) {
      Vec2 a, b;
      a[k] = q.t0;
      b[k] = q.t1;
      a[1 - k] = b[1 - k] = c;
      out.push_back({segment_box(point(a), point(b)), q.s1 - q.s0});
    }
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
