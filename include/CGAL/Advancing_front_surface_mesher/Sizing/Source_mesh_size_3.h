// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_SOURCE_MESH_SIZE_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_SOURCE_MESH_SIZE_3_H

#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Box_grid.h>

#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Change_log.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>
#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// \ingroup PkgAdvancingFrontSurfaceMesherSizing
/// A background size refined by point, line (segment) and triangle sources in the FLITE
/// convention: a source's size is `delta` within the inner radius `r1` of its geometry and
/// doubles with every further `r2 - r1` of distance; the size at a point is the smallest of the
/// background and of every source's. Sources can be inserted, moved, changed and removed at any
/// time; `version()` and `changed_since()` tell which region changed, for remeshing.
///
/// A source only matters within its reach, r1 + (r2 - r1) log2(background / delta), where its
/// size is below the background: queries look only at the sources whose reach box holds the
/// point, through a grid of those boxes rebuilt on the first query after a change (a query
/// may run concurrently with other queries, not with a change).
/// \cgalModels{MeshSizeSpecification_3}
template <class Kernel>
class Source_mesh_size_3 {
public:
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  using Source_id = std::size_t;
  enum class Source_kind { point, line, triangle };

  explicit Source_mesh_size_3(FT background) : m_bg(CGAL::to_double(background)) {
    if (!positive(m_bg))
      throw std::invalid_argument("sources: the background size must be a positive number");
  }
  Source_mesh_size_3(const Source_mesh_size_3& o)
      : m_bg(o.m_bg), m_sources(o.m_sources), m_changes(o.m_changes) {}

  /// \name Sources
  /// @{
  Source_id insert_point_source(const Point_3& p, FT delta, FT r1, FT r2) {
    return insert(Source_kind::point, {p, p, p}, delta, r1, r2);
  }
  Source_id insert_line_source(const Point_3& a, const Point_3& b, FT delta, FT r1, FT r2) {
    return insert(Source_kind::line, {a, b, b}, delta, r1, r2);
  }
  Source_id insert_triangle_source(const Point_3& a, const Point_3& b, const Point_3& c, FT delta,
                                   FT r1, FT r2) {
    return insert(Source_kind::triangle, {a, b, c}, delta, r1, r2);
  }
  /// Moves a source: its new geometry, of the same kind (a point source takes `a`, a line
  /// source `a` and `b`).
  void move(Source_id id, const Point_3& a, const Point_3& b, const Point_3& c) {
    Source& s = alive(id, "move");
    touched(s);
    s.p = {a, s.kind == Source_kind::point ? a : b,
           s.kind == Source_kind::triangle ? c : (s.kind == Source_kind::line ? b : a)};
    prepare(s);
    touched(s);
  }
  void move(Source_id id, const Point_3& a) { move(id, a, a, a); }
  void move(Source_id id, const Point_3& a, const Point_3& b) { move(id, a, b, b); }
  void change(Source_id id, FT delta, FT r1, FT r2) {
    Source& s = alive(id, "change");
    check(delta, r1, r2);
    touched(s);
    s.delta = CGAL::to_double(delta);
    s.r1 = CGAL::to_double(r1);
    s.r2 = CGAL::to_double(r2);
    prepare(s);
    touched(s);
  }
  void remove(Source_id id) {
    Source& s = alive(id, "remove");
    touched(s);
    s.alive = false;
  }
  /// Changes the background size everywhere (the whole domain changes).
  void set_background(FT background) {
    if (!positive(CGAL::to_double(background)))
      throw std::invalid_argument("sources: the background size must be a positive number");
    m_bg = CGAL::to_double(background);
    for (Source& s : m_sources)
      prepare(s);
    record(everywhere());
  }
  FT background() const { return FT(m_bg); }
  std::size_t number_of_sources() const {
    return std::size_t(
        std::count_if(m_sources.begin(), m_sources.end(), [](const Source& s) { return s.alive; }));
  }
  /// @}

  /// \name Changes
  /// @{
  /// Increases with every change.
  std::size_t version() const { return m_changes.version(); }
  /// The box holding every point whose size changed after `version` (an empty box, with
  /// min > max, when nothing changed).
  CGAL::Bbox_3 changed_since(std::size_t version) const { return m_changes.changed_since(version); }
  /// @}

  FT spacing(const Point_3& p) const {
    const std::array<double, 3> x{CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                  CGAL::to_double(p.z())};
    double h = m_bg;
    index().for_each_containing(x, [&](std::size_t i) {
      const Source& s = m_sources[i];
      h = std::min(h, size_at(s, std::sqrt(squared_distance_to(s, p))));
    });
    return FT(h);
  }
  FT min_spacing() const {
    double h = m_bg;
    for (const Source& s : m_sources)
      if (s.alive)
        h = std::min(h, s.delta);
    return FT(h);
  }
  /// A lower bound of the size in `b`: each source near it at its box's distance.
  FT min_spacing(const CGAL::Bbox_3& b) const {
    double h = m_bg;
    index().for_each_overlapping(b, [&](std::size_t i) {
      const Source& s = m_sources[i];
      h = std::min(h, size_at(s, box_distance(b, s.box)));
    });
    return FT(h);
  }

private:
  struct Source {
    Source_kind kind;
    std::array<Point_3, 3> p;
    double delta, r1, r2;
    double reach;     // beyond it the source's size exceeds the background
    CGAL::Bbox_3 box; // the geometry's box
    bool alive;
  };

  static bool positive(double x) { return x > 0 && std::isfinite(x); }
  static void check(FT delta, FT r1, FT r2) {
    const double d = CGAL::to_double(delta), a = CGAL::to_double(r1), b = CGAL::to_double(r2);
    if (!positive(d))
      throw std::invalid_argument("source: the size delta must be a positive number, got " +
                                  std::to_string(d));
    if (!(a >= 0) || !std::isfinite(a) || !(b > a) || !std::isfinite(b))
      throw std::invalid_argument("source: the radii must satisfy 0 <= r1 < r2, got r1 = " +
                                  std::to_string(a) + ", r2 = " + std::to_string(b));
  }
  static CGAL::Bbox_3 everywhere() {
    const double inf = std::numeric_limits<double>::infinity();
    return CGAL::Bbox_3(-inf, -inf, -inf, inf, inf, inf);
  }
  static CGAL::Bbox_3 grown(const CGAL::Bbox_3& b, double r) {
    return CGAL::Bbox_3(b.xmin() - r, b.ymin() - r, b.zmin() - r, b.xmax() + r, b.ymax() + r,
                        b.zmax() + r);
  }
  static double box_distance(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double g = std::max({0.0, a.min(k) - b.max(k), b.min(k) - a.max(k)});
      d2 += g * g;
    }
    return std::sqrt(d2);
  }

  double size_at(const Source& s, double d) const {
    return d >= s.reach ? m_bg : s.delta * std::exp2(std::max(0.0, d - s.r1) / (s.r2 - s.r1));
  }
  double squared_distance_to(const Source& s, const Point_3& q) const {
    switch (s.kind) {
    case Source_kind::point:
      return CGAL::to_double(CGAL::squared_distance(q, s.p[0]));
    case Source_kind::line:
      return CGAL::to_double(CGAL::squared_distance(q, typename Kernel::Segment_3(s.p[0], s.p[1])));
    default:
      return CGAL::to_double(
          CGAL::squared_distance(q, typename Kernel::Triangle_3(s.p[0], s.p[1], s.p[2])));
    }
  }

  void prepare(Source& s) const {
    s.reach = s.delta < m_bg ? s.r1 + (s.r2 - s.r1) * std::log2(m_bg / s.delta) : 0.0;
    s.box = s.p[0].bbox() + s.p[1].bbox() + s.p[2].bbox();
  }
  Source_id insert(Source_kind kind, const std::array<Point_3, 3>& p, FT delta, FT r1, FT r2) {
    check(delta, r1, r2);
    for (const Point_3& x : p)
      if (!std::isfinite(CGAL::to_double(x.x())) || !std::isfinite(CGAL::to_double(x.y())) ||
          !std::isfinite(CGAL::to_double(x.z())))
        throw std::invalid_argument("source: its geometry has a coordinate that is not finite");
    if (kind == Source_kind::line && p[0] == p[1])
      throw std::invalid_argument("line source: its two ends coincide");
    if (kind == Source_kind::triangle && CGAL::collinear(p[0], p[1], p[2]))
      throw std::invalid_argument("triangle source: its corners are collinear");
    Source s{
        kind,           p,   CGAL::to_double(delta), CGAL::to_double(r1), CGAL::to_double(r2), 0,
        CGAL::Bbox_3(), true};
    prepare(s);
    m_sources.push_back(s);
    touched(s);
    return m_sources.size() - 1;
  }
  Source& alive(Source_id id, const char* what) {
    if (id >= m_sources.size() || !m_sources[id].alive)
      throw std::invalid_argument(std::string("sources: cannot ") + what + " source " +
                                  std::to_string(id) + ", it does not exist");
    return m_sources[id];
  }
  void touched(const Source& s) { record(grown(s.box, s.reach)); }
  void record(const CGAL::Bbox_3& b) {
    m_changes.record(b);
    m_dirty.store(true, std::memory_order_release);
  }

  const internal::Box_grid& index() const {
    if (m_dirty.load(std::memory_order_acquire)) {
      std::lock_guard<std::mutex> lock(m_mutex);
      if (m_dirty.load(std::memory_order_relaxed)) {
        std::vector<std::pair<CGAL::Bbox_3, std::size_t>> boxes;
        for (std::size_t i = 0; i < m_sources.size(); ++i)
          if (m_sources[i].alive && m_sources[i].reach > 0)
            boxes.push_back({grown(m_sources[i].box, m_sources[i].reach), i});
        m_index.build(std::move(boxes));
        m_dirty.store(false, std::memory_order_release);
      }
    }
    return m_index;
  }

  double m_bg;
  std::vector<Source> m_sources;
  internal::Change_log m_changes;
  mutable internal::Box_grid m_index;
  mutable std::atomic<bool> m_dirty{true};
  mutable std::mutex m_mutex;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
