// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_TRIANGLE_HASH_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_TRIANGLE_HASH_3_H

// The 3D index of the triangles a front has made, for the paper's 3D check (section 3): a
// sparse uniform grid (open-addressing hash of cells, each a linked list in one array), so that
// the triangles near a new one are found in a few cell lookups while the mesh grows. A
// triangle meets a handful of cells of a target length or two; the few that would meet many
// (a coarse boundary against a fine interior) are kept apart and always visited.

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

class Triangle_hash_3 {
public:
  /// Empties the index; `cell` is the grid's cell size (a length).
  void reset(double cell) {
    m_cell = std::max(cell, 1e-300);
    m_keys.assign(1024, empty);
    m_heads.assign(1024, none);
    m_used = 0;
    m_entries.clear();
    m_large.clear();
    m_stamp.clear();
    m_query = 0;
  }

  /// Registers triangle `id` with the 3D box [lo, hi].
  void insert(std::uint32_t id, const Vec3& lo, const Vec3& hi) {
    if (id >= m_stamp.size())
      m_stamp.resize(std::size_t(id) + 1, 0);
    const auto a = cell_of(lo), b = cell_of(hi);
    const double cells = double(b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1);
    if (cells > max_cells_per_triangle) {
      m_large.push_back(id);
      return;
    }
    for (std::int64_t i = a[0]; i <= b[0]; ++i)
      for (std::int64_t j = a[1]; j <= b[1]; ++j)
        for (std::int64_t k = a[2]; k <= b[2]; ++k) {
          std::uint32_t& head = slot(key(i, j, k));
          m_entries.push_back({id, head});
          head = std::uint32_t(m_entries.size() - 1);
        }
  }

  /// Calls f(id) once for each triangle registered in a cell that meets [lo, hi].
  template <class F>
  void for_each(const Vec3& lo, const Vec3& hi, F&& f) {
    if (++m_query == 0) {
      std::fill(m_stamp.begin(), m_stamp.end(), 0);
      m_query = 1;
    }
    const auto visit = [&](std::uint32_t id) {
      if (m_stamp[id] != m_query) {
        m_stamp[id] = m_query;
        f(id);
      }
    };
    for (std::uint32_t id : m_large)
      visit(id);
    const auto a = cell_of(lo), b = cell_of(hi);
    if (double(b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1) > 4096)
      return; // a query box no triangle check needs (non-finite or huge coordinates)
    for (std::int64_t i = a[0]; i <= b[0]; ++i)
      for (std::int64_t j = a[1]; j <= b[1]; ++j)
        for (std::int64_t k = a[2]; k <= b[2]; ++k)
          for (std::uint32_t e = find(key(i, j, k)); e != none; e = m_entries[e].next)
            visit(m_entries[e].id);
  }

private:
  static constexpr std::uint64_t empty = std::numeric_limits<std::uint64_t>::max();
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  static constexpr double max_cells_per_triangle = 64;
  struct Entry {
    std::uint32_t id, next;
  };

  std::array<std::int64_t, 3> cell_of(const Vec3& p) const {
    std::array<std::int64_t, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::int64_t(std::clamp(std::floor(p[k] / m_cell), -1e6, 1e6));
    return c;
  }
  static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k) {
    const auto part = [](std::int64_t x) { return std::uint64_t(x + (1 << 20)) & 0x1fffff; };
    return (part(i) << 42) | (part(j) << 21) | part(k);
  }
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return std::size_t(k);
  }
  std::size_t position(std::uint64_t k) const {
    const std::size_t mask = m_keys.size() - 1;
    std::size_t p = hash(k) & mask;
    while (m_keys[p] != empty && m_keys[p] != k)
      p = (p + 1) & mask;
    return p;
  }
  std::uint32_t find(std::uint64_t k) const {
    const std::size_t p = position(k);
    return m_keys[p] == k ? m_heads[p] : none;
  }
  // The head of cell k's list, the cell created if new (the table kept at most half full).
  std::uint32_t& slot(std::uint64_t k) {
    if (2 * (m_used + 1) > m_keys.size())
      grow();
    const std::size_t p = position(k);
    if (m_keys[p] == empty) {
      m_keys[p] = k;
      ++m_used;
    }
    return m_heads[p];
  }
  void grow() {
    std::vector<std::uint64_t> keys(2 * m_keys.size(), empty);
    std::vector<std::uint32_t> heads(2 * m_keys.size(), none);
    keys.swap(m_keys);
    heads.swap(m_heads);
    for (std::size_t p = 0; p < keys.size(); ++p)
      if (keys[p] != empty) {
        const std::size_t q = position(keys[p]);
        m_keys[q] = keys[p];
        m_heads[q] = heads[p];
      }
  }

  double m_cell = 1;
  std::vector<std::uint64_t> m_keys;
  std::vector<std::uint32_t> m_heads;
  std::size_t m_used = 0;
  std::vector<Entry> m_entries;
  std::vector<std::uint32_t> m_large;
  std::vector<std::uint32_t> m_stamp;
  std::uint32_t m_query = 0;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
