// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_BOX_GRID_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_BOX_GRID_H

// Boxes with ids registered in the cells of a uniform grid (compressed rows), so that the boxes
// holding a point are found with one cell lookup: a size query costs about one cache miss
// whatever the number of boxes. The grid's cell is the median box extent; the few boxes that
// would cover many cells go to a hierarchy instead.

#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Box_hierarchy.h>

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

class Box_grid {
public:
  void build(std::vector<std::pair<CGAL::Bbox_3, std::size_t>> boxes) {
    m_boxes = std::move(boxes);
    m_start.clear();
    m_ids.clear();
    m_n = {0, 0, 0};
    std::vector<std::pair<CGAL::Bbox_3, std::size_t>> large;
    if (m_boxes.empty()) {
      m_large.build({});
      return;
    }
    m_domain = m_boxes[0].first;
    std::vector<double> extent;
    for (const auto& [b, id] : m_boxes) {
      m_domain += b;
      extent.push_back(std::max({b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()}));
    }
    // Boxes of unbounded or overflowing extent fit no grid: the hierarchy takes them all.
    if (!std::isfinite(m_domain.x_span() + m_domain.y_span() + m_domain.z_span())) {
      m_large.build(std::move(m_boxes));
      m_boxes.clear();
      return;
    }
    std::nth_element(extent.begin(), extent.begin() + extent.size() / 2, extent.end());
    double cell = std::max(extent[extent.size() / 2], 1e-300);
    // At most about 4 million cells.
    for (;;) {
      std::size_t total = 1;
      for (int k = 0; k < 3; ++k) {
        m_n[k] = std::max<std::size_t>(
            1, std::size_t(std::ceil((m_domain.max(k) - m_domain.min(k)) / cell)));
        total *= m_n[k];
      }
      if (total <= (std::size_t(1) << 22))
        break;
      cell *= 1.26;
    }
    m_cell = cell;
    // Two passes: count per cell, then fill.
    const std::size_t cells = m_n[0] * m_n[1] * m_n[2];
    m_start.assign(cells + 1, 0);
    std::vector<std::uint8_t> in_grid(m_boxes.size(), 0);
    for (std::size_t i = 0; i < m_boxes.size(); ++i) {
      const auto r = range(m_boxes[i].first);
      const std::size_t covered = (r[3] - r[0] + 1) * (r[4] - r[1] + 1) * (r[5] - r[2] + 1);
      if (covered > max_cells_per_box) {
        large.push_back(m_boxes[i]);
        continue;
      }
      in_grid[i] = 1;
      for_cells(r, [&](std::size_t c) { ++m_start[c + 1]; });
    }
    for (std::size_t c = 0; c < cells; ++c)
      m_start[c + 1] += m_start[c];
    m_ids.resize(m_start[cells]);
    std::vector<std::uint32_t> fill(m_start.begin(), m_start.end() - 1);
    for (std::size_t i = 0; i < m_boxes.size(); ++i)
      if (in_grid[i])
        for_cells(range(m_boxes[i].first),
                  [&](std::size_t c) { m_ids[fill[c]++] = std::uint32_t(i); });
    m_large.build(std::move(large));
  }

  /// Calls f(id) for every box that holds x.
  template <class F>
  void for_each_containing(const std::array<double, 3>& x, F f) const {
    m_large.for_each_containing(x, f);
    if (m_start.empty())
      return;
    std::array<std::size_t, 3> c;
    for (int k = 0; k < 3; ++k) {
      if (!(x[k] >= m_domain.min(k) && x[k] <= m_domain.max(k)))
        return;
      c[k] = std::min(m_n[k] - 1, std::size_t((x[k] - m_domain.min(k)) / m_cell));
    }
    const std::size_t cell = (c[2] * m_n[1] + c[1]) * m_n[0] + c[0];
    for (std::uint32_t j = m_start[cell]; j < m_start[cell + 1]; ++j) {
      const auto& [b, id] = m_boxes[m_ids[j]];
      if (x[0] >= b.xmin() && x[0] <= b.xmax() && x[1] >= b.ymin() && x[1] <= b.ymax() &&
          x[2] >= b.zmin() && x[2] <= b.zmax())
        f(id);
    }
  }
  /// Calls f(id) for every box that meets q, possibly more than once.
  template <class F>
  void for_each_overlapping(const CGAL::Bbox_3& q, F f) const {
    m_large.for_each_overlapping(q, f);
    if (m_start.empty() || !CGAL::do_overlap(q, m_domain))
      return;
    for_cells(range(q), [&](std::size_t c) {
      for (std::uint32_t j = m_start[c]; j < m_start[c + 1]; ++j)
        if (CGAL::do_overlap(m_boxes[m_ids[j]].first, q))
          f(m_boxes[m_ids[j]].second);
    });
  }

private:
  static constexpr std::size_t max_cells_per_box = 64;

  // The cells a box covers, clamped to the grid: {i0, j0, k0, i1, j1, k1}.
  std::array<std::size_t, 6> range(const CGAL::Bbox_3& b) const {
    std::array<std::size_t, 6> r;
    for (int k = 0; k < 3; ++k) {
      auto at = [&](double x) {
        const double t = std::floor((x - m_domain.min(k)) / m_cell);
        return std::size_t(std::clamp(t, 0.0, double(m_n[k] - 1)));
      };
      r[k] = at(b.min(k));
      r[k + 3] = at(b.max(k));
    }
    return r;
  }
  template <class F>
  void for_cells(const std::array<std::size_t, 6>& r, F f) const {
    for (std::size_t k = r[2]; k <= r[5]; ++k)
      for (std::size_t j = r[1]; j <= r[4]; ++j)
        for (std::size_t i = r[0]; i <= r[3]; ++i)
          f((k * m_n[1] + j) * m_n[0] + i);
  }

  std::vector<std::pair<CGAL::Bbox_3, std::size_t>> m_boxes;
  CGAL::Bbox_3 m_domain;
  double m_cell = 1;
  std::array<std::size_t, 3> m_n{0, 0, 0};
  std::vector<std::uint32_t> m_start, m_ids;
  Box_hierarchy m_large;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
