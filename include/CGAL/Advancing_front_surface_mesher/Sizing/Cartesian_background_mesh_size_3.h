// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_CARTESIAN_BACKGROUND_MESH_SIZE_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_CARTESIAN_BACKGROUND_MESH_SIZE_3_H

#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Change_log.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// \ingroup PkgAdvancingFrontSurfaceMesherSizing
/// A Cartesian background mesh (the paper's section 6): an octree over the domain whose leaves
/// carry sizes at their corners, queried by trilinear interpolation in the leaf that holds the
/// point. Built from boxes with sizes: every cell that meets a box is refined until its edge is
/// no longer than the box's size, and the corners of the leaves meeting it take that size; the
/// tree is balanced 2:1 (neighbouring leaves, across faces, edges and corners, differ by one
/// level at most), and the sizes are prolonged through the whole domain with the gradation
/// `slope`: no corner's size exceeds a neighbour's by more than slope times their distance, nor
/// the default size. Outside the domain the default size applies. Boxes can be inserted,
/// changed and removed; `version()` and `changed_since()` give the region that changed.
/// \cgalModels{MeshSizeSpecification_3}
template <class Kernel>
class Cartesian_background_mesh_size_3 {
public:
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;

  struct Sized_box {
    CGAL::Bbox_3 box;
    double size;
  };

  Cartesian_background_mesh_size_3(const CGAL::Bbox_3& domain, FT default_size, double slope,
                                   const std::vector<Sized_box>& boxes)
      : m_default(CGAL::to_double(default_size)), m_slope(slope) {
    if (!(m_default > 0) || !std::isfinite(m_default))
      throw std::invalid_argument("Cartesian background: the default size must be positive");
    if (!(slope > 0) || !std::isfinite(slope))
      throw std::invalid_argument("Cartesian background: the slope must be positive");
    double side = 0;
    for (int k = 0; k < 3; ++k) {
      if (!(domain.max(k) > domain.min(k)) || !std::isfinite(domain.max(k) - domain.min(k)))
        throw std::invalid_argument("Cartesian background: the domain box is empty or infinite");
      side = std::max(side, domain.max(k) - domain.min(k));
    }
    for (std::size_t i = 0; i < boxes.size(); ++i)
      check(boxes[i], i);
    m_origin = {domain.xmin(), domain.ymin(), domain.zmin()};
    m_side = side;
    m_boxes = boxes;
    build();
  }

  /// \name Changes
  /// Each rebuilds the tree; the changed region is the box grown by the distance over which
  /// the slope brings its size back to the default.
  /// @{
  std::size_t insert_box(const Sized_box& b) {
    check(b, m_boxes.size());
    m_boxes.push_back(b);
    build();
    m_changes.record(reach(b));
    return m_boxes.size() - 1;
  }
  void change_box(std::size_t id, const Sized_box& b) {
    existing(id);
    check(b, id);
    const CGAL::Bbox_3 before = reach(m_boxes[id]);
    m_boxes[id] = b;
    build();
    m_changes.record(before + reach(b));
  }
  void remove_box(std::size_t id) {
    existing(id);
    const CGAL::Bbox_3 before = reach(m_boxes[id]);
    m_boxes[id].size = std::numeric_limits<double>::infinity(); // a hole keeps the ids
    build();
    m_changes.record(before);
  }
  std::size_t version() const { return m_changes.version(); }
  CGAL::Bbox_3 changed_since(std::size_t version) const { return m_changes.changed_since(version); }
  /// @}

  FT spacing(const Point_3& p) const {
    double h = 0;
    if (!interpolate(p, [&](std::size_t c, double w) { h += w * m_size[c]; }))
      return FT(m_default);
    return FT(h);
  }
  /// The size's gradient: the least-squares gradients at the leaf's corners, interpolated
  /// (zero outside the domain).
  typename Kernel::Vector_3 gradient(const Point_3& p) const {
    std::array<double, 3> g{0, 0, 0};
    interpolate(p, [&](std::size_t c, double w) {
      for (int k = 0; k < 3; ++k)
        g[k] += w * m_gradient[c][k];
    });
    return typename Kernel::Vector_3(g[0], g[1], g[2]);
  }
  /// Replaces every corner's size by `f(x, y, z)` at the corner (sizes from another estimate
  /// on the same cells); no grading.
  template <class F>
  void assign_sizes(F f) {
    for (std::size_t v = 0; v < m_points.size(); ++v) {
      const double h = f(m_points[v][0], m_points[v][1], m_points[v][2]);
      if (!(h > 0) || !std::isfinite(h))
        throw std::invalid_argument("Cartesian background: an assigned size is not positive");
      m_size[v] = h;
    }
    for (const Hanging& hc : m_hanging)
      m_size[hc.node] = interpolated(hc);
    compute_gradients();
    m_changes.record(domain());
  }
  FT min_spacing() const {
    return FT(std::min(m_default, *std::min_element(m_size.begin(), m_size.end())));
  }
  /// The smallest corner size of the leaves meeting `b` (the default size where `b` leaves
  /// the domain).
  FT min_spacing(const CGAL::Bbox_3& b) const {
    double h = std::numeric_limits<double>::infinity();
    bool outside = false;
    for (int k = 0; k < 3; ++k)
      outside = outside || b.min(k) < m_origin[k] || b.max(k) > m_origin[k] + m_side;
    visit_leaves(0, b, [&](const Cell& l) {
      for (std::size_t v : m_corners[std::size_t(l.leaf)])
        h = std::min(h, m_size[v]);
    });
    return FT(outside || !std::isfinite(h) ? std::min(h, m_default) : h);
  }

  std::size_t number_of_leaves() const { return m_corners.size(); }
  std::size_t number_of_corners() const { return m_size.size(); }
  /// The leaves: box, level (0 the root) and the sizes at its eight corners.
  template <class F>
  void for_each_leaf(F f) const {
    for (const Cell& c : m_cells)
      if (c.child < 0) {
        std::array<double, 8> s;
        for (int v = 0; v < 8; ++v)
          s[v] = m_size[m_corners[std::size_t(c.leaf)][v]];
        f(box_of(c), int(c.level), s);
      }
  }
  /// The leaf holding x: its level, or -1 outside the domain.
  int level_at(const Point_3& p) const {
    const std::int32_t c =
        leaf_at({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    return c < 0 ? -1 : int(m_cells[std::size_t(c)].level);
  }
  double slope() const { return m_slope; }
  double default_size() const { return m_default; }
  /// The cube the octree covers.
  CGAL::Bbox_3 domain() const {
    return CGAL::Bbox_3(m_origin[0], m_origin[1], m_origin[2], m_origin[0] + m_side,
                        m_origin[1] + m_side, m_origin[2] + m_side);
  }
  /// The boxes it was built from (a removed one has an infinite size).
  const std::vector<Sized_box>& boxes() const { return m_boxes; }

private:
  static constexpr int max_level = 20;
  static constexpr std::size_t max_cells = std::size_t(1) << 24; // about 0.5 GB with the corners
  struct Hanging {
    std::size_t node;
    int level; // of the coarse leaf whose face or edge holds it
    std::array<std::size_t, 4> parent;
    std::array<double, 4> weight;
    int n;
  };
  struct Cell {
    std::int32_t child; // the first of eight children, -1 for a leaf
    std::uint8_t level;
    std::uint32_t i, j, k; // integer position at its level
    std::int32_t leaf = -1;
  };

  static std::uint32_t coord(const Cell& c, int k) { return k == 0 ? c.i : (k == 1 ? c.j : c.k); }
  double cell_side(int level) const { return m_side / double(std::uint64_t(1) << level); }
  CGAL::Bbox_3 box_of(const Cell& c) const {
    const double s = cell_side(c.level);
    return CGAL::Bbox_3(m_origin[0] + c.i * s, m_origin[1] + c.j * s, m_origin[2] + c.k * s,
                        m_origin[0] + (c.i + 1) * s, m_origin[1] + (c.j + 1) * s,
                        m_origin[2] + (c.k + 1) * s);
  }

  static void check(const Sized_box& b, std::size_t i) {
    if (!(b.size > 0) || !std::isfinite(b.size))
      throw std::invalid_argument("Cartesian background: box " + std::to_string(i) +
                                  " has a size that is not a positive number");
  }
  void existing(std::size_t id) const {
    if (id >= m_boxes.size() || !std::isfinite(m_boxes[id].size))
      throw std::invalid_argument("Cartesian background: there is no box " + std::to_string(id));
  }
  CGAL::Bbox_3 reach(const Sized_box& b) const {
    const double r = std::max(0.0, (m_default - b.size) / m_slope);
    return CGAL::Bbox_3(b.box.xmin() - r, b.box.ymin() - r, b.box.zmin() - r, b.box.xmax() + r,
                        b.box.ymax() + r, b.box.zmax() + r);
  }
  void build() {
    std::vector<Sized_box> live;
    for (const Sized_box& b : m_boxes)
      if (std::isfinite(b.size))
        live.push_back(b);
    m_cells.assign(1, Cell{-1, 0, 0, 0, 0});
    m_corners.clear();
    m_points.clear();
    m_ipoints.clear();
    refine(live);
    balance();
    number_corners();
    build_adjacency();
    find_hanging();
    set_sizes(live);
    grade();
    compute_gradients();
  }

  void split(std::size_t c) {
    if (m_cells.size() + 8 > max_cells)
      throw std::length_error("Cartesian background: the boxes ask for more than " +
                              std::to_string(max_cells) +
                              " cells (a size far smaller than the domain over a large box)");
    const Cell parent = m_cells[c];
    m_cells[c].child = std::int32_t(m_cells.size());
    for (int v = 0; v < 8; ++v)
      m_cells.push_back({-1, std::uint8_t(parent.level + 1), 2 * parent.i + (v & 1),
                         2 * parent.j + (v >> 1 & 1), 2 * parent.k + (v >> 2 & 1)});
  }

  void refine(const std::vector<Sized_box>& boxes) {
    // Depth first from the root, each cell with the boxes meeting it that ask for a smaller
    // cell: a cell is split while there is one.
    struct Item {
      std::size_t cell;
      std::vector<std::uint32_t> boxes;
    };
    auto asking = [&](std::size_t c, const std::vector<std::uint32_t>& from) {
      std::vector<std::uint32_t> out;
      const CGAL::Bbox_3 b = box_of(m_cells[c]);
      const double side = cell_side(m_cells[c].level);
      for (std::uint32_t i : from)
        if (boxes[i].size < side && CGAL::do_overlap(boxes[i].box, b))
          out.push_back(i);
      return out;
    };
    std::vector<std::uint32_t> all(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i)
      all[i] = std::uint32_t(i);
    std::vector<Item> todo;
    todo.push_back({0, asking(0, all)});
    while (!todo.empty()) {
      Item it = std::move(todo.back());
      todo.pop_back();
      if (it.boxes.empty() || m_cells[it.cell].level >= max_level)
        continue;
      split(it.cell);
      for (int v = 0; v < 8; ++v) {
        const std::size_t ch = std::size_t(m_cells[it.cell].child) + v;
        todo.push_back({ch, asking(ch, it.boxes)});
      }
    }
  }

  // Calls f(corner, weight) for the trilinear weights of the leaf holding p; false outside.
  template <class F>
  bool interpolate(const Point_3& p, F f) const {
    const std::array<double, 3> x{CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                  CGAL::to_double(p.z())};
    const std::int32_t c = leaf_at(x);
    if (c < 0)
      return false;
    const Cell& l = m_cells[std::size_t(c)];
    const double size = cell_side(l.level);
    std::array<double, 3> t;
    for (int k = 0; k < 3; ++k)
      t[k] = std::clamp((x[k] - m_origin[k]) / size - double(coord(l, k)), 0.0, 1.0);
    const auto& corner = m_corners[std::size_t(l.leaf)];
    for (int v = 0; v < 8; ++v) {
      double w = 1;
      for (int k = 0; k < 3; ++k)
        w *= (v >> k & 1) ? t[k] : 1 - t[k];
      f(corner[v], w);
    }
    return true;
  }

  // The leaf holding x, or -1 outside the domain.
  std::int32_t leaf_at(const std::array<double, 3>& x) const {
    for (int k = 0; k < 3; ++k)
      if (!(x[k] >= m_origin[k] && x[k] <= m_origin[k] + m_side))
        return -1;
    std::size_t c = 0;
    while (m_cells[c].child >= 0) {
      const Cell& p = m_cells[c];
      const double half = cell_side(p.level + 1);
      int v = 0;
      for (int k = 0; k < 3; ++k)
        if (x[k] - m_origin[k] >= (2 * double(coord(p, k)) + 1) * half)
          v |= 1 << k;
      c = std::size_t(p.child) + v;
    }
    return std::int32_t(c);
  }

  // 2:1 balance by ripples: from the finest leaves up, the leaves holding the points just
  // outside a leaf's faces, edges and corners are split until they are at most one level
  // coarser.
  void balance() {
    // The leaves by level; the splits below only add leaves coarser than the level at hand.
    std::vector<std::vector<std::size_t>> by_level(max_level + 1);
    for (std::size_t c = 0; c < m_cells.size(); ++c)
      if (m_cells[c].child < 0)
        by_level[m_cells[c].level].push_back(c);
    for (int level = max_level; level >= 2; --level) {
      for (std::size_t c : by_level[level]) {
        if (m_cells[c].child >= 0)
          continue;
        const CGAL::Bbox_3 b = box_of(m_cells[c]);
        const double eps = 0.25 * cell_side(level);
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              if (dx == 0 && dy == 0 && dz == 0)
                continue;
              const std::array<double, 3> x{probe(b, 0, dx, eps), probe(b, 1, dy, eps),
                                            probe(b, 2, dz, eps)};
              for (;;) {
                const std::int32_t n = leaf_at(x);
                if (n < 0 || m_cells[std::size_t(n)].level >= level - 1)
                  break;
                split(std::size_t(n));
                const std::size_t first = std::size_t(m_cells[std::size_t(n)].child);
                for (std::size_t ch = first; ch < first + 8; ++ch)
                  by_level[m_cells[ch].level].push_back(ch);
              }
            }
      }
    }
  }
  static double probe(const CGAL::Bbox_3& b, int k, int d, double eps) {
    return d < 0 ? b.min(k) - eps : (d > 0 ? b.max(k) + eps : 0.5 * (b.min(k) + b.max(k)));
  }

  // Corners shared by index: keyed by their integer position at the finest level.
  void number_corners() {
    std::unordered_map<std::uint64_t, std::size_t> id;
    for (Cell& c : m_cells) {
      if (c.child >= 0)
        continue;
      c.leaf = std::int32_t(m_corners.size());
      std::array<std::size_t, 8> corner;
      const std::uint64_t scale = std::uint64_t(1) << (max_level - c.level);
      for (int v = 0; v < 8; ++v) {
        const std::uint64_t i = (c.i + (v & 1)) * scale, j = (c.j + (v >> 1 & 1)) * scale,
                            k = (c.k + (v >> 2 & 1)) * scale;
        const std::uint64_t key = (i << 42) | (j << 21) | k;
        const auto [it, fresh] = id.emplace(key, m_points.size());
        if (fresh) {
          m_ipoints.push_back({std::uint32_t(i), std::uint32_t(j), std::uint32_t(k)});
          const double unit = cell_side(max_level);
          m_points.push_back({m_origin[0] + double(i) * unit, m_origin[1] + double(j) * unit,
                              m_origin[2] + double(k) * unit});
        }
        corner[v] = it->second;
      }
      m_corners.push_back(corner);
    }
  }

  void set_sizes(const std::vector<Sized_box>& boxes) {
    m_size.assign(m_points.size(), m_default);
    for (const Sized_box& s : boxes)
      visit_leaves(0, s.box, [&](const Cell& l) {
        for (std::size_t v : m_corners[std::size_t(l.leaf)])
          m_size[v] = std::min(m_size[v], s.size);
      });
    // A hanging corner takes its coarse leaf's value: that leaf's corners ask for no more.
    for (auto h = m_hanging.rbegin(); h != m_hanging.rend(); ++h)
      for (int q = 0; q < h->n; ++q)
        m_size[h->parent[q]] = std::min(m_size[h->parent[q]], m_size[h->node]);
  }

  // A corner inside a face or an edge of a coarser leaf (a hanging corner) must take that
  // leaf's interpolated value, or the size jumps across the face. Found by probing the eight
  // octants around each corner; sorted coarse first, so that a parent that hangs itself is
  // settled before its children.
  void find_hanging() {
    m_hanging.clear();
    const double unit = cell_side(max_level);
    for (std::size_t v = 0; v < m_ipoints.size(); ++v) {
      Hanging best;
      best.level = max_level + 1;
      for (int o = 0; o < 8; ++o) {
        std::array<double, 3> x;
        for (int k = 0; k < 3; ++k)
          x[k] = m_origin[k] + (double(m_ipoints[v][k]) + ((o >> k & 1) ? 0.5 : -0.5)) * unit;
        const std::int32_t c = leaf_at(x);
        if (c < 0)
          continue;
        const Cell& l = m_cells[std::size_t(c)];
        if (l.level >= best.level)
          continue;
        const std::uint64_t scale = std::uint64_t(1) << (max_level - l.level);
        std::array<double, 3> t;
        bool corner = true;
        for (int k = 0; k < 3; ++k) {
          const std::uint64_t lo = std::uint64_t(coord(l, k)) * scale;
          t[k] = double(m_ipoints[v][k] - lo) / double(scale);
          corner = corner && (t[k] == 0 || t[k] == 1);
        }
        if (corner)
          continue;
        Hanging h;
        h.node = v;
        h.level = l.level;
        h.n = 0;
        for (int q = 0; q < 8; ++q) {
          double w = 1;
          for (int k = 0; k < 3; ++k)
            w *= (q >> k & 1) ? t[k] : 1 - t[k];
          if (w > 0 && h.n < 4) {
            h.parent[h.n] = m_corners[std::size_t(l.leaf)][q];
            h.weight[h.n++] = w;
          }
        }
        best = h;
      }
      if (best.level <= max_level)
        m_hanging.push_back(best);
    }
    std::stable_sort(m_hanging.begin(), m_hanging.end(),
                     [](const Hanging& a, const Hanging& b) { return a.level < b.level; });
  }
  double interpolated(const Hanging& h) const {
    double a = 0;
    for (int q = 0; q < h.n; ++q)
      a += h.weight[q] * m_size[h.parent[q]];
    return a;
  }

  template <class F>
  void visit_leaves(std::size_t c, const CGAL::Bbox_3& b, F f) const {
    std::vector<std::size_t> todo{c};
    while (!todo.empty()) {
      const std::size_t x = todo.back();
      todo.pop_back();
      if (!CGAL::do_overlap(box_of(m_cells[x]), b))
        continue;
      if (m_cells[x].child < 0) {
        f(m_cells[x]);
        continue;
      }
      for (int v = 0; v < 8; ++v)
        todo.push_back(std::size_t(m_cells[x].child) + v);
    }
  }

  // The corners joined by a leaf edge, each pair once, as adjacency lists (CSR).
  void build_adjacency() {
    static constexpr int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                         {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    pairs.reserve(24 * m_corners.size());
    for (const auto& c : m_corners)
      for (const auto& e : edges) {
        pairs.push_back({std::uint32_t(c[e[0]]), std::uint32_t(c[e[1]])});
        pairs.push_back({std::uint32_t(c[e[1]]), std::uint32_t(c[e[0]])});
      }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    m_adjacency_start.assign(m_points.size() + 1, 0);
    for (const auto& pr : pairs)
      ++m_adjacency_start[pr.first + 1];
    for (std::size_t v = 0; v < m_points.size(); ++v)
      m_adjacency_start[v + 1] += m_adjacency_start[v];
    m_adjacency.resize(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i)
      m_adjacency[i] = pairs[i].second;
  }
  template <class F>
  void for_each_neighbour(std::size_t v, F f) const {
    for (std::size_t i = m_adjacency_start[v]; i < m_adjacency_start[v + 1]; ++i)
      f(std::size_t(m_adjacency[i]));
  }
  double distance(std::size_t v, std::size_t w) const {
    double d2 = 0;
    for (int k = 0; k < 3; ++k)
      d2 += (m_points[v][k] - m_points[w][k]) * (m_points[v][k] - m_points[w][k]);
    return std::sqrt(d2);
  }

  // Prolongation with the slope: Dijkstra from the smallest sizes along the leaves' edges,
  // alternated with continuity at the hanging corners (a hanging corner below its coarse
  // leaf's value lowers that leaf's corners to it, one above is lowered to the value) until
  // neither changes anything: then the size is continuous and, along every leaf edge, changes
  // by at most the slope times the edge's length.
  void grade() {
    std::vector<std::size_t> seeds;
    for (std::size_t v = 0; v < m_size.size(); ++v)
      if (m_size[v] < m_default)
        seeds.push_back(v);
    for (int round = 0; round < 64 && !seeds.empty(); ++round) {
      relax(seeds);
      seeds.clear();
      for (const Hanging& h : m_hanging) {
        const double a = interpolated(h), hm = m_size[h.node];
        if (hm < a * (1 - 1e-12)) {
          for (int q = 0; q < h.n; ++q)
            if (m_size[h.parent[q]] > hm) {
              m_size[h.parent[q]] = hm;
              seeds.push_back(h.parent[q]);
            }
        } else if (hm > a * (1 + 1e-12)) {
          m_size[h.node] = a;
          seeds.push_back(h.node);
        }
      }
    }
    for (const Hanging& h : m_hanging) // what rounding left
      m_size[h.node] = interpolated(h);
  }

  void relax(const std::vector<std::size_t>& seeds) {
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    for (std::size_t v : seeds)
      q.push({m_size[v], v});
    while (!q.empty()) {
      // Plain copies, not structured bindings: C++17 does not let a lambda capture those.
      const double h = q.top().first;
      const std::size_t v = q.top().second;
      q.pop();
      if (h > m_size[v])
        continue;
      for_each_neighbour(v, [&](std::size_t w) {
        const double hw = h + m_slope * distance(v, w);
        if (hw < m_size[w]) {
          m_size[w] = hw;
          q.push({hw, w});
        }
      });
    }
  }

  // The gradient at every corner by least squares over its neighbours along leaf edges:
  // exact where the sizes are linear.
  void compute_gradients() {
    m_gradient.assign(m_points.size(), {0, 0, 0});
    for (std::size_t v = 0; v < m_points.size(); ++v) {
      double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, r[3] = {0, 0, 0};
      for_each_neighbour(v, [&](std::size_t w) {
        double d[3];
        for (int k = 0; k < 3; ++k)
          d[k] = m_points[w][k] - m_points[v][k];
        for (int i = 0; i < 3; ++i) {
          r[i] += d[i] * (m_size[w] - m_size[v]);
          for (int j = 0; j < 3; ++j)
            a[i][j] += d[i] * d[j];
        }
      });
      // Leaf edges are axis-aligned, so the normal matrix is diagonal.
      for (int k = 0; k < 3; ++k)
        m_gradient[v][k] = a[k][k] > 0 ? r[k] / a[k][k] : 0.0;
    }
  }

  double m_default, m_slope;
  std::vector<Sized_box> m_boxes; // removed ones have an infinite size
  internal::Change_log m_changes;
  std::array<double, 3> m_origin{0, 0, 0};
  double m_side = 1;
  std::vector<Cell> m_cells;
  std::vector<std::array<std::size_t, 8>> m_corners;   // per leaf
  std::vector<std::array<double, 3>> m_points;         // per corner
  std::vector<std::array<std::uint32_t, 3>> m_ipoints; // per corner, in finest-level units
  std::vector<Hanging> m_hanging;
  std::vector<double> m_size;                    // per corner
  std::vector<std::array<double, 3>> m_gradient; // per corner
  std::vector<std::size_t> m_adjacency_start;    // per corner, into m_adjacency
  std::vector<std::uint32_t> m_adjacency;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
