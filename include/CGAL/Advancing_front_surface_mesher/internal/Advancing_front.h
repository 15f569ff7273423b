// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_ADVANCING_FRONT_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_ADVANCING_FRONT_H

// The front of one face: its directed sides (the region still to mesh on their left), the
// sides in and out of each node, and the queue that hands out the side to advance next.
// Geometry-free: the caller gives each side its priority key.

#include <CGAL/Advancing_front_surface_mesher/internal/Face_mesh.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The key of the directed front side (a, b).
inline std::uint64_t directed_key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t(a) << 32) | b;
}

template <class Key>
class Advancing_front {
public:
  struct Side {
    std::uint32_t a, b;
    bool alive;
  };

  /// Makes room for nodes [0, n): none is on the front yet.
  void reset_nodes(std::size_t n) {
    m_degree.assign(n, 0);
    m_in.assign(n, no_id);
    m_out.assign(n, no_id);
  }
  /// Makes room for one more node, or gives the last one back.
  void push_node() {
    m_degree.push_back(0);
    m_in.push_back(no_id);
    m_out.push_back(no_id);
  }
  void pop_node() {
    CGAL_precondition(!m_degree.empty() && m_degree.back() == 0);
    m_degree.pop_back();
    m_in.pop_back();
    m_out.pop_back();
  }

  /// Adds side (a, b) and returns its id; it is queued by `queue`.
  std::uint32_t add(std::uint32_t a, std::uint32_t b) {
    CGAL_precondition(a < m_degree.size() && b < m_degree.size() && a != b);
    CGAL_precondition(find(a, b) == no_id);
    const std::uint32_t id = std::uint32_t(m_sides.size());
    m_sides.push_back({a, b, true});
    m_map[directed_key(a, b)] = id;
    ++m_degree[a];
    ++m_degree[b];
    m_out[a] = id;
    m_in[b] = id;
    ++m_alive;
    m_peak = std::max(m_peak, m_alive);
    return id;
  }

  /// Removes side `id` from the front (its queue entry is dropped when popped).
  void kill(std::uint32_t id) {
    Side& s = m_sides[id];
    CGAL_precondition(s.alive);
    s.alive = false;
    m_map.erase(directed_key(s.a, s.b));
    --m_degree[s.a];
    --m_degree[s.b];
    if (m_out[s.a] == id)
      m_out[s.a] = no_id;
    if (m_in[s.b] == id)
      m_in[s.b] = no_id;
    --m_alive;
  }

  /// The id of the live side (a, b), or `no_id`.
  std::uint32_t find(std::uint32_t a, std::uint32_t b) const {
    auto it = m_map.find(directed_key(a, b));
    return it == m_map.end() ? no_id : it->second;
  }

  const Side& side(std::uint32_t id) const { return m_sides[id]; }
  bool alive(std::uint32_t id) const { return m_sides[id].alive; }
  /// Whether node i is on the front (some live side ends there).
  bool on_front(std::uint32_t i) const { return m_degree[i] > 0; }
  /// The last side made into and out of node i, or `no_id`.
  std::uint32_t side_in(std::uint32_t i) const { return m_in[i]; }
  std::uint32_t side_out(std::uint32_t i) const { return m_out[i]; }
  /// The node before side `id` along its loop, and the one after it, or `no_id`.
  std::uint32_t previous_node(std::uint32_t id) const {
    const std::uint32_t s = m_in[m_sides[id].a];
    return s != no_id ? m_sides[s].a : no_id;
  }
  std::uint32_t next_node(std::uint32_t id) const {
    const std::uint32_t s = m_out[m_sides[id].b];
    return s != no_id ? m_sides[s].b : no_id;
  }
  std::size_t size() const { return m_alive; }
  std::size_t peak_size() const { return m_peak; }
  bool empty() const { return m_alive == 0; }

  /// The number of sides of the loop through side `id`, counted up to `limit`.
  std::size_t loop_length(std::uint32_t id, std::size_t limit) const {
    std::size_t n = 1;
    for (std::uint32_t s = m_out[m_sides[id].b]; s != no_id && s != id && n <= limit;
         s = m_out[m_sides[s].b])
      ++n;
    return n;
  }

  /// Calls f(id) on each side after `id` along its loop, up to the side before it.
  template <class F>
  void for_loop_after(std::uint32_t id, F f) const {
    for (std::uint32_t s = m_out[m_sides[id].b]; s != no_id && s != id; s = m_out[m_sides[s].b])
      f(s);
  }

  /// The live sides, in the order they were made.
  std::vector<std::array<std::uint32_t, 2>> live_sides() const {
    std::vector<std::array<std::uint32_t, 2>> r;
    for (const Side& s : m_sides)
      if (s.alive)
        r.push_back({s.a, s.b});
    return r;
  }

  /// Queues side `id` with priority `key` (smallest first, ties by id: the same input pops
  /// in the same order).
  void queue(std::uint32_t id, const Key& key) { m_heap.push({key, id}); }

  /// The live side of highest priority, taken off the queue; none when the queue is empty.
  std::optional<std::uint32_t> pop() {
    // A side killed by a neighbour's triangle stays queued until popped (lazy deletion);
    // dropping those now and then keeps the queue near the front's size, not the mesh's.
    if (m_heap.size() > 4 * m_alive + 1024)
      compact();
    while (!m_heap.empty()) {
      const std::uint32_t id = m_heap.top().second;
      m_heap.pop();
      if (m_sides[id].alive)
        return id;
    }
    return std::nullopt;
  }
  bool queue_empty() const { return m_heap.empty(); }

  /// Sets side `id` aside until `requeue_deferred`: no criterion could advance it this pass.
  void defer(std::uint32_t id) { m_deferred.push_back(id); }
  bool has_deferred() const { return !m_deferred.empty(); }
  const std::vector<std::uint32_t>& deferred() const { return m_deferred; }
  /// Queues again the deferred sides still alive, each with key(id).
  template <class Key_of>
  void requeue_deferred(Key_of key) {
    for (std::uint32_t s : m_deferred)
      if (m_sides[s].alive)
        queue(s, key(s));
    m_deferred.clear();
  }

  /// Whether every node's sides in and out are consistent with the live sides (expensive).
  bool is_valid() const {
    std::vector<int> degree(m_degree.size(), 0);
    std::size_t alive = 0;
    for (std::uint32_t id = 0; id < m_sides.size(); ++id) {
      const Side& s = m_sides[id];
      if (!s.alive)
        continue;
      ++alive;
      ++degree[s.a];
      ++degree[s.b];
      if (find(s.a, s.b) != id)
        return false;
    }
    return alive == m_alive && alive == m_map.size() && degree == m_degree;
  }

private:
  using Entry = std::pair<Key, std::uint32_t>;

  void compact() {
    std::vector<Entry> live;
    live.reserve(m_alive);
    while (!m_heap.empty()) {
      if (m_sides[m_heap.top().second].alive)
        live.push_back(m_heap.top());
      m_heap.pop();
    }
    m_heap = decltype(m_heap)(std::greater<Entry>(), std::move(live));
  }

  std::vector<Side> m_sides;
  std::unordered_map<std::uint64_t, std::uint32_t> m_map;
  std::vector<int> m_degree;
  std::vector<std::uint32_t> m_in, m_out;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> m_heap;
  std::vector<std::uint32_t> m_deferred;
  std::size_t m_alive = 0, m_peak = 0;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
