// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_INDEX_RANGE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_INDEX_RANGE_H

#include <cstddef>
#include <iterator>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The indices 0, 1, ..., n - 1 of one entity kind, as a range of typed indices.
template <class Index>
class Index_range {
public:
  class iterator {
  public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Index;
    using difference_type = std::ptrdiff_t;
    using pointer = const Index*;
    using reference = Index;
    explicit iterator(std::size_t i = 0) : m_i(i) {}
    Index operator*() const { return Index(m_i); }
    iterator& operator++() {
      ++m_i;
      return *this;
    }
    iterator operator++(int) {
      iterator t = *this;
      ++m_i;
      return t;
    }
    bool operator==(const iterator& o) const { return m_i == o.m_i; }
    bool operator!=(const iterator& o) const { return m_i != o.m_i; }

  private:
    std::size_t m_i;
  };

  explicit Index_range(std::size_t n) : m_n(n) {}
  iterator begin() const { return iterator(0); }
  iterator end() const { return iterator(m_n); }
  std::size_t size() const { return m_n; }

private:
  std::size_t m_n;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
