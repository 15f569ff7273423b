// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_ENHANCER_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_ENHANCER_H

// The mesh enhancer of one face (paper section 2): diagonal swaps that raise the worse 3D
// quality of the two triangles, swaps that bring the nodes' valences to what their position
// asks for, then smoothing of the interior nodes — each moved to the mean
// of its neighbours in 3D and projected back on the surface — kept only where every incident
// triangle stays valid in parameter space and no worse in 3D. Boundary nodes (on B-rep edges and
// vertices) never move, and B-rep edges are never swapped: they have one triangle in the face.

#include <CGAL/Advancing_front_surface_mesher/internal/Face_geometry.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Face_mesh.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Triangle_quality.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

template <class Geometry>
class Enhancer {
public:
  /// `anisotropic`: the face's metric is not isotropic somewhere, so shapes are judged in the
  /// metric at each triangle (the mean of its corners' metrics) rather than in plain 3D.
  Enhancer(const Geometry& g, Face_mesh& m, bool anisotropic = false)
      : m_g(g), m_m(m), m_anisotropic(anisotropic) {
    if (m_anisotropic) {
      m_metric.reserve(m.nodes.size());
      for (const Face_node& n : m.nodes)
        m_metric.push_back(m_g.local_metric(n.uv).xyz);
    }
  }

  /// Below this quality a triangle's corners get the worst-first pass, whatever the face's tail.
  static constexpr double poor = 0.5;
  /// The worst-first passes aim at this share of the face's triangles, the worst...
  static constexpr double tail_share = 0.02;
  /// ...but none better than this: around an equilateral star there is nothing to gain.
  static constexpr double tail_cap = 0.97;
  /// The smoothing may lower a star's worst triangle down to this: a valence swap's pair is
  /// reshaped by it.
  static constexpr double smoothing_floor = 0.7;
  /// A swap towards the valences' targets may leave its pair no worse than this, where the
  /// smoothing can move a corner of each new triangle: the smoothing after it reshapes them.
  static constexpr double valence_floor = 0.3;
  /// The second round leaves alone the stars whose worst triangle is at least this good.
  static constexpr double settled = 0.9;

  void run(int swap_passes = 3, int rounds = 2, int valence_passes = 2, int smoothing_passes = 3,
           int worst_passes = 4, int final_smoothing_passes = 1) {
    for (int i = 0; i < swap_passes; ++i)
      if (swap_pass() == 0)
        break;
    // A node with eight neighbours or four keeps poor triangles around it however it is
    // placed: the torus at its automatic size had 25 nodes of eight and 36 of the worst
    // percent's corners were among them. The smoothing moves nodes, which opens swaps
    // towards the valences' targets that were too poor in shape before it: a second round.
    // The second round smooths only around its swaps and the stars still poor: a pass over every
    // node costs as much as the front on a NURBS face (onera_m6 at 500 k: 4 s; this round 1.4 s).
    for (int r = 0; r < rounds; ++r) {
      m_swapped.assign(r > 0 ? m_m.nodes.size() : 0, 0);
      for (int i = 0; i < valence_passes; ++i)
        if (swap_pass(true) == 0)
          break;
      if (r > 0)
        grow_swapped();
      for (int i = 0; i < smoothing_passes; ++i)
        smooth_pass(r > 0, smoothing_floor, settled);
      for (int i = 0; i < swap_passes; ++i)
        if (swap_pass() == 0)
          break;
    }
    // Then the worst triangles' corners, a bounded number of times, each followed by swaps.
    // A fixed bound (`poor`) leaves the tail of a good mesh alone: the 1 % quantile is made of
    // the defects of the node lattice (pairs of valences five and seven), 0.93 on the cone at
    // 500 k where the Laplacian smoothing leaves them, so the bound is the face's own tail.
    const double tail = tail_bound();
    m_version.assign(m_m.nodes.size(), 0);
    m_failed_at.assign(m_m.nodes.size(), 0);
    for (int i = 0; i < worst_passes; ++i) {
      if (worst_first_pass(tail) == 0)
        break;
      swap_pass();
    }
    // Moving nodes for the worst triangle bends the good ones around it (median gamma 0.9909 ->
    // 0.9903 over the development runs): the Laplacian smoothing again, its stars kept above the
    // tail as it now stands. Over every node (0.9906; only around the moved ones, 0.9904); a
    // second pass gives 0.9909 but costs as much as the worst-first passes on NURBS faces.
    const double keep = tail_bound();
    for (int i = 0; i < final_smoothing_passes; ++i)
      smooth_pass(false, keep, 0);
  }

private:
  bool left_turn(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return internal::left_turn(m_m.nodes[a].uv, m_m.nodes[b].uv, m_m.nodes[c].uv);
  }
  // 3D quality, or -1 for a triangle folded against the surface normal.
  double quality(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    const Face_node &na = m_m.nodes[a], &nb = m_m.nodes[b], &nc = m_m.nodes[c];
    const Vec3 nt = (nb.point - na.point).cross(nc.point - na.point);
    const Vec3 ns = na.normal + nb.normal + nc.normal;
    if (!(nt.dot(ns) > 0))
      return -1;
    if (!m_anisotropic)
      return gamma_quality(na.point, nb.point, nc.point);
    return mapped_quality(na.point, nb.point, nc.point,
                          (m_metric[a] + m_metric[b] + m_metric[c]) / 3);
  }
  bool same_vertex(std::uint32_t i, std::uint32_t j) const {
    return internal::same_vertex(m_m.nodes[i], m_m.nodes[j]);
  }
  bool collapsed(const Triangle& t) const {
    return same_vertex(t[0], t[1]) || same_vertex(t[1], t[2]) || same_vertex(t[2], t[0]);
  }
  // The triangle faces the surface's way at each corner: a swap across a thin cylinder can make
  // a triangle good in shape that cuts through the inside.
  // A corner without a normal does not count, nor a triangle collapsed at a pole (by design).
  bool facing(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    const Face_node &na = m_m.nodes[a], &nb = m_m.nodes[b], &nc = m_m.nodes[c];
    const Vec3 nt = (nb.point - na.point).cross(nc.point - na.point);
    return same_vertex(a, b) || same_vertex(b, c) || same_vertex(c, a) ||
           faces_every_corner(nt, na, nb, nc, 0.1);
  }
  // The smallest cosine between the triangle's normal and its corners' surface normals (1 for
  // a degenerate triangle or corners without a normal).
  double normal_agreement(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    const Vec3 &pa = m_m.nodes[a].point, &pb = m_m.nodes[b].point, &pc = m_m.nodes[c].point;
    const Vec3 nt = (pb - pa).cross(pc - pa);
    const double len = nt.norm();
    double worst = 1;
    if (!(len > 0))
      return worst;
    for (std::uint32_t i : {a, b, c}) {
      const Vec3& n = m_m.nodes[i].normal;
      if (has_normal(m_m.nodes[i]))
        worst = std::min(worst, nt.dot(n) / (len * n.norm()));
    }
    return worst;
  }
  // A node's identity in 3D: the two copies of a seam node are one vertex.
  std::uint32_t identity(std::uint32_t i) const {
    const std::size_t v = m_m.nodes[i].vertex;
    return v != no_vertex ? std::uint32_t(0x80000000u | v) : i;
  }
  std::uint64_t vertex_key(std::uint32_t a, std::uint32_t b) const {
    return edge_key(identity(a), identity(b));
  }
  // Whether the mesh joins a and b in 3D: at the start of the pass, or by a swap since.
  bool joined(std::uint32_t a, std::uint32_t b) const {
    const std::uint64_t k = vertex_key(a, b);
    return std::binary_search(m_joined.begin(), m_joined.end(), k) || m_added.count(k) > 0;
  }

  // Each node's valence (its neighbours in the face) and the valence its position asks for:
  // six inside; on the boundary, one more than the triangles its corner angle is best split
  // into (one below 81.5 degrees, where a right angle's one triangle, gamma 0.83 at best,
  // loses to two of 45 degrees, 0.94; two below 145 degrees, and so on).
  void index_valences() {
    const std::size_t n = m_m.nodes.size();
    m_valence.assign(n, 0);
    m_angle.assign(std::min(n, m_m.boundary_nodes), 0.0);
    // Only the boundary's corner angles are needed: the interior's target is six.
    for (const Triangle& t : m_m.triangles)
      for (int k = 0; k < 3; ++k) {
        ++m_valence[t[k]];
        if (on_boundary(t[k]))
          m_angle[t[k]] += corner_angle(m_m.nodes[t[k]].point, m_m.nodes[t[(k + 1) % 3]].point,
                                        m_m.nodes[t[(k + 2) % 3]].point);
      }
    m_target.assign(n, 6);
    for (std::size_t v = 0; v < std::min(n, m_m.boundary_nodes); ++v) {
      ++m_valence[v];
      m_target[v] = std::max(1, int(std::floor(m_angle[v] * 3 / M_PI + 0.64))) + 1;
    }
  }
  bool on_boundary(std::uint32_t v) const { return v < m_m.boundary_nodes; }
  // Whether swapping (a, b) to (c, d) lowers the squared distance of the four valences to
  // their targets. A boundary node's valence only moves towards its target: its corner angle
  // is fixed, so a wrong count there cannot be smoothed away.
  bool valences_improve(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    auto dev = [&](std::uint32_t v) { return m_valence[v] - m_target[v]; };
    for (std::uint32_t v : {a, b})
      if (on_boundary(v) && dev(v) <= 0)
        return false;
    for (std::uint32_t v : {c, d})
      if (on_boundary(v) && dev(v) >= 0)
        return false;
    return (1 - 2 * dev(a)) + (1 - 2 * dev(b)) + (1 + 2 * dev(c)) + (1 + 2 * dev(d)) < 0;
  }
  // Whether a valence swap leaving (c, a, d) and (d, b, c) may be worse than the pair it
  // replaces: only where each has a corner the smoothing moves.
  bool may_reshape(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    const bool cd = !on_boundary(c) || !on_boundary(d);
    return cd || (!on_boundary(a) && !on_boundary(b));
  }

  // One pass of swaps over the interior edges: by the pair's worst quality or, `by_valence`,
  // towards the valences' targets.
  std::size_t swap_pass(bool by_valence = false) {
    std::vector<Triangle>& tris = m_m.triangles;
    if (by_valence)
      index_valences();
    // Interior edges in a fixed order, with the triangles on both sides: (edge, triangle) pairs
    // sorted, so that an interior edge is two consecutive entries.
    m_edges.clear();
    for (std::uint32_t t = 0; t < tris.size(); ++t)
      for (int k = 0; k < 3; ++k)
        m_edges.push_back({edge_key(tris[t][k], tris[t][(k + 1) % 3]), t});
    std::sort(m_edges.begin(), m_edges.end());
    m_joined.clear();
    for (const auto& e : m_edges)
      m_joined.push_back(vertex_key(std::uint32_t(e.first >> 32), std::uint32_t(e.first)));
    std::sort(m_joined.begin(), m_joined.end());
    std::vector<char> touched(tris.size(), 0);
    m_added.clear();
    std::size_t swaps = 0;
    for (std::size_t x = 0; x + 1 < m_edges.size(); ++x) {
      if (m_edges[x].first != m_edges[x + 1].first)
        continue;
      const std::uint64_t k = m_edges[x].first;
      const std::array<std::uint32_t, 2> e{m_edges[x].second, m_edges[x + 1].second};
      ++x;
      if (touched[e[0]] || touched[e[1]])
        continue; // its neighbourhood changed in this pass
      Triangle& t1 = tris[e[0]];
      Triangle& t2 = tris[e[1]];
      if (collapsed(t1) || collapsed(t2))
        continue;
      // Rotate so that t1 = (a, b, c) and t2 = (b, a, d).
      const std::uint32_t ea = std::uint32_t(k >> 32), eb = std::uint32_t(k & 0xffffffffu);
      int i1 = 0;
      while (
          !((t1[i1] == ea && t1[(i1 + 1) % 3] == eb) || (t1[i1] == eb && t1[(i1 + 1) % 3] == ea)))
        ++i1;
      const std::uint32_t a = t1[i1], b = t1[(i1 + 1) % 3], c = t1[(i1 + 2) % 3];
      std::uint32_t d = no_id;
      for (int j = 0; j < 3; ++j)
        if (t2[j] != a && t2[j] != b)
          d = t2[j];
      // On a tube a few triangles around, c and d may be joined already (around the back), or
      // be the two copies of one seam node: the swap would make an edge twice, or none.
      if (d == no_id || c == d || same_vertex(c, d) || joined(c, d))
        continue;
      if (!left_turn(c, a, d) || !left_turn(d, b, c) || !facing(c, a, d) || !facing(d, b, c))
        continue;
      // Nor tilted further from the surface than 60 degrees or than the pair was: on a tube a
      // few triangles around, the swap's new diagonal may be a chord through the tube, its
      // triangles fatter in 3D than the pair they replace.
      if (std::min(normal_agreement(c, a, d), normal_agreement(d, b, c)) <
          std::min({0.5, normal_agreement(a, b, c), normal_agreement(b, a, d)}))
        continue;
      const double before = std::min(quality(a, b, c), quality(b, a, d));
      const double after = std::min(quality(c, a, d), quality(d, b, c));
      const bool take =
          by_valence
              ? valences_improve(a, b, c, d) &&
                    after >= (may_reshape(a, b, c, d) ? std::min(before, valence_floor) : before)
              : after > before + 1e-6;
      if (take) {
        if (by_valence)
          --m_valence[a], --m_valence[b], ++m_valence[c], ++m_valence[d];
        t1 = {c, a, d};
        t2 = {d, b, c};
        touched[e[0]] = touched[e[1]] = 1;
        m_added.insert(vertex_key(c, d));
        if (!m_swapped.empty())
          m_swapped[a] = m_swapped[b] = m_swapped[c] = m_swapped[d] = 1;
        ++swaps;
      }
    }
    return swaps;
  }

  // The triangles around every node, in compressed rows (no allocation per node).
  void index_stars() {
    const std::size_t n = m_m.nodes.size();
    m_start.assign(n + 1, 0);
    for (const Triangle& t : m_m.triangles)
      for (std::uint32_t v : t)
        ++m_start[v + 1];
    for (std::size_t i = 0; i < n; ++i)
      m_start[i + 1] += m_start[i];
    m_around.resize(m_start[n]);
    m_fill.assign(m_start.begin(), m_start.end() - 1);
    for (std::uint32_t t = 0; t < m_m.triangles.size(); ++t)
      for (std::uint32_t v : m_m.triangles[t])
        m_around[m_fill[v]++] = t;
  }
  const std::uint32_t* star_begin(std::uint32_t v) const { return m_around.data() + m_start[v]; }
  const std::uint32_t* star_end(std::uint32_t v) const { return m_around.data() + m_start[v + 1]; }

  struct Star {
    double worst = 1, sum = 0, tilt = 1;
    bool valid = true;
  };
  // The shapes of the triangles around v and, given `min_tilt` (a cosine), whether each is
  // valid: turns left in the parameter plane, faces the surface's way, and is tilted from it no
  // more than min_tilt allows. The star as it stands needs no validity: it is not tested.
  Star star(std::uint32_t v, std::optional<double> min_tilt = std::nullopt) const {
    Star s;
    for (const std::uint32_t* t = star_begin(v); t != star_end(v); ++t) {
      const Triangle& tr = m_m.triangles[*t];
      const double q = quality(tr[0], tr[1], tr[2]), tilt = normal_agreement(tr[0], tr[1], tr[2]);
      s.worst = std::min(s.worst, q);
      s.sum += q;
      s.tilt = std::min(s.tilt, tilt);
      s.valid = s.valid && (!min_tilt || (tilt >= *min_tilt && left_turn(tr[0], tr[1], tr[2]) &&
                                          facing(tr[0], tr[1], tr[2])));
    }
    return s;
  }

  struct Saved_node {
    Face_node node;
    Eigen::Matrix3d metric;
  };
  Saved_node save(std::uint32_t v) const {
    return {m_m.nodes[v], m_anisotropic ? m_metric[v] : Eigen::Matrix3d::Zero()};
  }
  void restore(std::uint32_t v, const Saved_node& s) {
    m_m.nodes[v] = s.node;
    if (m_anisotropic)
      m_metric[v] = s.metric;
  }
  // Moves node v to the surface point nearest `target`, sought from its parameters; false
  // where the projection fails (the node stays).
  bool move(std::uint32_t v, const Vec3& target) {
    const auto uv = m_g.project(target, m_m.nodes[v].uv);
    if (!uv)
      return false;
    m_m.nodes[v].uv = *uv;
    m_m.nodes[v].point = m_g.point(*uv);
    m_m.nodes[v].normal = m_g.natural_normal(*uv);
    if (m_anisotropic)
      m_metric[v] = m_g.local_metric(*uv).xyz;
    return true;
  }

  // The mean of v's neighbours, each counted once per triangle side.
  Vec3 neighbour_mean(std::uint32_t v) const {
    Vec3 mean = Vec3::Zero();
    for (const std::uint32_t* t = star_begin(v); t != star_end(v); ++t)
      for (std::uint32_t w : m_m.triangles[*t])
        if (w != v)
          mean += m_m.nodes[w].point;
    return mean / double(2 * (star_end(v) - star_begin(v)));
  }

  // The nodes of the swapped pairs and their neighbours.
  void grow_swapped() {
    std::vector<char> grown = m_swapped;
    for (const Triangle& t : m_m.triangles)
      if (m_swapped[t[0]] || m_swapped[t[1]] || m_swapped[t[2]])
        grown[t[0]] = grown[t[1]] = grown[t[2]] = 1;
    m_swapped.swap(grown);
  }

  // The quality bounding the face's worst `tail_share` of triangles, within [poor, tail_cap].
  double tail_bound() const {
    if (m_m.triangles.empty())
      return poor;
    std::vector<double> q;
    q.reserve(m_m.triangles.size());
    for (const Triangle& t : m_m.triangles)
      q.push_back(quality(t[0], t[1], t[2]));
    const auto k = q.begin() + std::ptrdiff_t(tail_share * double(q.size() - 1));
    std::nth_element(q.begin(), k, q.end());
    return std::clamp(*k + 1e-3, poor, tail_cap);
  }

  // Every interior node or, `around_swaps`, those of grow_swapped() and those whose star's worst
  // triangle is below `unmarked_below`. A move may lower the star's worst triangle down to
  // `floor`.
  void smooth_pass(bool around_swaps, double floor, double unmarked_below) {
    index_stars();
    for (std::uint32_t v = std::uint32_t(m_m.boundary_nodes); v < m_m.nodes.size(); ++v) {
      if (star_begin(v) == star_end(v))
        continue;
      const Star old = star(v);
      if (around_swaps && !m_swapped[v] && old.worst >= unmarked_below)
        continue;
      const Saved_node saved = save(v);
      if (!move(v, neighbour_mean(v)))
        continue;
      const Star now = star(v, std::min(0.5, old.tilt));
      // Better on average without making the worst triangle bad: a good star may trade a little
      // of its best shape for its mean.
      if (!now.valid || now.worst < std::min(old.worst, floor) || now.sum <= old.sum)
        restore(v, saved);
    }
  }

  // Where corner v of triangle (v, a, b) would make it equilateral, in the triangle's plane.
  Vec3 apex_over(std::uint32_t a, std::uint32_t b, std::uint32_t v) const {
    const Vec3 &pa = m_m.nodes[a].point, &pb = m_m.nodes[b].point, &pv = m_m.nodes[v].point;
    const Vec3 n = (pb - pa).cross(pv - pa);
    if (!(n.norm() > 0))
      return pv;
    return 0.5 * (pa + pb) + (std::sqrt(3.0) / 2) * n.normalized().cross(pb - pa);
  }
  // The two other corners of the worst triangle around v, in its turning order (no_id: none).
  std::array<std::uint32_t, 2> worst_side(std::uint32_t v) const {
    std::array<std::uint32_t, 2> side{no_id, no_id};
    double worst = 2;
    for (const std::uint32_t* t = star_begin(v); t != star_end(v); ++t) {
      const Triangle& tr = m_m.triangles[*t];
      const double q = quality(tr[0], tr[1], tr[2]);
      if (q < worst) {
        worst = q;
        const int k = tr[0] == v ? 0 : tr[1] == v ? 1 : 2;
        side = {tr[(k + 1) % 3], tr[(k + 2) % 3]};
      }
    }
    return side;
  }

  // What identifies v's star for the worst-first pass: its corners and how often each moved
  // (never 0).
  std::uint64_t star_signature(std::uint32_t v) const {
    std::uint64_t h = 1;
    for (const std::uint32_t* t = star_begin(v); t != star_end(v); ++t)
      for (std::uint32_t w : m_m.triangles[*t])
        h += (std::uint64_t(w) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(m_version[w]) << 40);
    return h | 1;
  }

  // The interior corners of the triangles poorer than `poor`, worst first, each moved to
  // whichever of a few positions raises the worst triangle around it most: the mean of the
  // neighbours serves the average, not the worst. Returns how many nodes moved.
  std::size_t worst_first_pass(double poor) {
    index_stars();
    std::vector<std::pair<double, std::uint32_t>> order;
    for (const Triangle& t : m_m.triangles) {
      if (collapsed(t))
        continue;
      const double q = quality(t[0], t[1], t[2]);
      if (q < poor)
        for (std::uint32_t v : t)
          if (v >= m_m.boundary_nodes)
            order.push_back({q, v});
    }
    std::sort(order.begin(), order.end());
    std::vector<char> done(m_m.nodes.size(), 0);
    std::size_t moved = 0;
    for (const auto& [q, v] : order) {
      if (done[v])
        continue;
      done[v] = 1;
      // A node that found no better place keeps none until its star changes: each try
      // weighs eight positions and projects two onto the surface.
      const std::uint64_t signature = star_signature(v);
      if (m_failed_at[v] == signature)
        continue;
      const std::array<std::uint32_t, 2> side = worst_side(v);
      if (side[0] == no_id)
        continue;
      const Star old = star(v);
      const Vec3 here = m_m.nodes[v].point, apex = apex_over(side[0], side[1], v),
                 mean = neighbour_mean(v);
      const Saved_node saved = save(v);
      // Steps of a quarter towards the apex: at the tail of a good mesh the best position is
      // near the node, and a whole step bends the star's other triangles.
      const std::array<Vec3, 8> targets{apex,
                                        mean,
                                        Vec3(0.5 * (here + apex)),
                                        Vec3(0.5 * (here + mean)),
                                        Vec3(0.5 * (apex + mean)),
                                        Vec3(0.75 * here + 0.25 * apex),
                                        Vec3(0.25 * here + 0.75 * apex),
                                        Vec3(0.75 * here + 0.25 * mean)};
      // Ranked off the surface first: a projection costs more than the star, and the best
      // two of eight hold the position taken nearly always.
      std::array<std::pair<double, int>, 8> rank;
      for (int k = 0; k < 8; ++k) {
        m_m.nodes[v].point = targets[k];
        rank[k] = {-star(v).worst, k};
      }
      restore(v, saved);
      std::sort(rank.begin(), rank.end());
      std::optional<Saved_node> best;
      double best_worst = old.worst + 1e-3;
      for (int k = 0; k < 2 && -rank[k].first > best_worst; ++k) {
        if (move(v, targets[rank[k].second])) {
          const Star now = star(v, std::min(0.5, old.tilt));
          if (now.valid && now.worst > best_worst) {
            best_worst = now.worst;
            best = save(v);
          }
        }
        restore(v, saved);
      }
      if (best) {
        restore(v, *best);
        ++m_version[v];
        ++moved;
      } else {
        m_failed_at[v] = signature;
      }
    }
    return moved;
  }

  const Geometry& m_g;
  Face_mesh& m_m;
  bool m_anisotropic;
  std::vector<Eigen::Matrix3d> m_metric; // per node, on anisotropic faces only
  std::vector<std::pair<std::uint64_t, std::uint32_t>> m_edges;
  std::vector<std::uint64_t> m_joined;       // the pass's edges, by vertex_key, sorted
  std::unordered_set<std::uint64_t> m_added; // edges made by this pass's swaps
  std::vector<std::size_t> m_start, m_fill;
  std::vector<std::uint32_t> m_around;
  std::vector<int> m_valence, m_target;   // by node, for the valence swaps
  std::vector<double> m_angle;            // each boundary node's corner angle in the face
  std::vector<char> m_swapped;            // by node: in a pair swapped this round (second round)
  std::vector<std::uint32_t> m_version;   // by node: worst-first moves so far
  std::vector<std::uint64_t> m_failed_at; // by node: star_signature when no move was found
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
