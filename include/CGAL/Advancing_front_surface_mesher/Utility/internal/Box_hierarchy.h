// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_BOX_HIERARCHY_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_BOX_HIERARCHY_H

// A static bounding-box hierarchy over boxes with ids, in contiguous arrays: which boxes hold a
// point, which meet a box, and a branch-and-bound search for the smallest value the items give
// (with per-node summaries from `summarize`). Built by median splits along the longest axis of
// the box centres.

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

class Box_hierarchy {
public:
  void build(std::vector<std::pair<CGAL::Bbox_3, std::size_t>> boxes) {
    m_items = std::move(boxes);
    m_nodes.clear();
    if (!m_items.empty())
      build(0, m_items.size());
  }

  /// Calls f(id) for every box that holds x.
  template <class F>
  void for_each_containing(const std::array<double, 3>& x, F f) const {
    visit([&](const CGAL::Bbox_3& b) { return holds(b, x); }, f);
  }
  /// Calls f(id) for every box that meets q.
  template <class F>
  void for_each_overlapping(const CGAL::Bbox_3& q, F f) const {
    visit([&](const CGAL::Bbox_3& b) { return CGAL::do_overlap(b, q); }, f);
  }

  static bool holds(const CGAL::Bbox_3& b, const std::array<double, 3>& x) {
    return x[0] >= b.xmin() && x[0] <= b.xmax() && x[1] >= b.ymin() && x[1] <= b.ymax() &&
           x[2] >= b.zmin() && x[2] <= b.zmax();
  }

  const CGAL::Bbox_3& node_box(std::uint32_t n) const { return m_nodes[n].box; }

  /// A summary per node: `leaf(id)` of its items folded by `join(a, b)`, indexed as the nodes.
  template <class S, class Leaf, class Join>
  std::vector<S> summarize(Leaf leaf, Join join) const {
    std::vector<S> s(m_nodes.size());
    // A node's children come after it: fold from the last node to the first.
    for (std::size_t k = m_nodes.size(); k-- > 0;) {
      const Node& n = m_nodes[k];
      if (n.right == 0) {
        s[k] = leaf(m_items[n.first].second);
        for (std::uint32_t i = n.first + 1; i < n.first + n.count; ++i)
          s[k] = join(s[k], leaf(m_items[i].second));
      } else
        s[k] = join(s[k + 1], s[n.right]);
    }
    return s;
  }

  /// A minimum search: visits the nodes whose `bound(node)`, a lower bound of what their items
  /// give, is below `limit()` (the smallest value found so far), the lower bound first, and calls
  /// f(id) on their items. Which items are skipped depends on the order, the minimum does not.
  template <class Bound, class Limit, class F>
  void for_each_below(Bound bound, Limit limit, F f) const {
    if (m_nodes.empty())
      return;
    std::pair<std::uint32_t, double> stack[64];
    int top = 0;
    stack[top++] = {0, bound(std::uint32_t(0))};
    while (top > 0) {
      const auto [k, b] = stack[--top];
      if (!(b < limit()))
        continue;
      const Node& n = m_nodes[k];
      if (n.right == 0) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
          f(m_items[i].second);
        continue;
      }
      const std::uint32_t l = k + 1, r = n.right;
      const double bl = bound(l), br = bound(r);
      if (bl <= br) {
        stack[top++] = {r, br};
        stack[top++] = {l, bl};
      } else {
        stack[top++] = {l, bl};
        stack[top++] = {r, br};
      }
    }
  }

private:
  static constexpr std::size_t leaf_size = 4;
  struct Node {
    CGAL::Bbox_3 box;
    std::uint32_t first, count; // items of a leaf
    std::uint32_t right;        // a node's second child (its first follows it); 0 for a leaf
  };

  std::uint32_t build(std::size_t first, std::size_t last) {
    const std::uint32_t id = std::uint32_t(m_nodes.size());
    m_nodes.push_back({m_items[first].first, std::uint32_t(first), std::uint32_t(last - first), 0});
    CGAL::Bbox_3 box = m_items[first].first, centres;
    bool have_centre = false;
    for (std::size_t i = first; i < last; ++i) {
      box += m_items[i].first;
      const CGAL::Bbox_3& b = m_items[i].first;
      const CGAL::Bbox_3 c(0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()),
                           0.5 * (b.zmin() + b.zmax()), 0.5 * (b.xmin() + b.xmax()),
                           0.5 * (b.ymin() + b.ymax()), 0.5 * (b.zmin() + b.zmax()));
      centres = have_centre ? centres + c : c;
      have_centre = true;
    }
    m_nodes[id].box = box;
    if (last - first <= leaf_size)
      return id;
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (centres.max(k) - centres.min(k) > centres.max(axis) - centres.min(axis))
        axis = k;
    const std::size_t mid = (first + last) / 2;
    // Ties broken by id: the same input gives the same hierarchy.
    std::nth_element(m_items.begin() + first, m_items.begin() + mid, m_items.begin() + last,
                     [axis](const auto& a, const auto& b) {
                       const double ca = a.first.min(axis) + a.first.max(axis);
                       const double cb = b.first.min(axis) + b.first.max(axis);
                       return ca < cb || (ca == cb && a.second < b.second);
                     });
    m_nodes[id].count = 0;
    build(first, mid);
    const std::uint32_t right = build(mid, last);
    m_nodes[id].right = right;
    return id;
  }

  template <class Test, class F>
  void visit(Test test, F f) const {
    if (m_nodes.empty())
      return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = m_nodes[stack[--top]];
      if (!test(n.box))
        continue;
      if (n.right == 0) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
          if (test(m_items[i].first))
            f(m_items[i].second);
        continue;
      }
      stack[top++] = n.right;
      stack[top++] = std::uint32_t(&n - m_nodes.data()) + 1;
    }
  }

  std::vector<std::pair<CGAL::Bbox_3, std::size_t>> m_items;
  std::vector<Node> m_nodes;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
