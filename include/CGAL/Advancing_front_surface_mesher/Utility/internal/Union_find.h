// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_UNION_FIND_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_UNION_FIND_H

// Disjoint sets over 0..n-1 with path halving, each set represented by its smallest member so
// that the result does not depend on the order of the joins.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

class Union_find {
public:
  explicit Union_find(std::size_t n) : m_parent(n) {
    for (std::size_t i = 0; i < n; ++i)
      m_parent[i] = i;
  }
  std::size_t root(std::size_t i) {
    while (m_parent[i] != i)
      i = m_parent[i] = m_parent[m_parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = root(a);
    b = root(b);
    m_parent[std::max(a, b)] = std::min(a, b);
  }
  /// The representative (smallest member) of each element's set.
  std::vector<std::size_t> roots() {
    for (std::size_t i = 0; i < m_parent.size(); ++i)
      m_parent[i] = root(i);
    return m_parent;
  }

private:
  std::vector<std::size_t> m_parent;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
