// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_TETRAHEDRAL_BACKGROUND_MESH_SIZE_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_TETRAHEDRAL_BACKGROUND_MESH_SIZE_3_H

#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Box_grid.h>

#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Change_log.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// \ingroup PkgAdvancingFrontSurfaceMesherSizing
/// A tetrahedral background mesh: at each node a size h and up to three orthogonal stretching
/// directions, along which the target length is h times their ratio (>= 1), interpolated
/// linearly inside each tetrahedron (the size, and the metric tensor). Outside the tetrahedra the
/// constant `outside_size` applies, isotropic.
///
/// Point location tries the tetrahedron found last first (an atomic hint: consecutive queries
/// of a front are close) where the point lies well inside it, then walks from a tetrahedron
/// found in a grid of their boxes: the size at a point does not depend on earlier queries. Node values
/// can be changed at run time; `version()` and `changed_since()` give the region that changed.
/// \cgalModels{MeshSizeSpecification_3}
template <class Kernel>
class Tetrahedral_background_mesh_size_3 {
public:
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  using Vector_3 = typename Kernel::Vector_3;

  /// One node: its point, its size, and up to three stretching directions with their ratios.
  struct Node {
    Point_3 point;
    double size;
    std::vector<std::pair<Vector_3, double>> stretching;
  };

  /// A block of n^3 cubes of side `cell` from `origin`, each cut into six tetrahedra around its
  /// main diagonal (a conforming Kuhn subdivision); `node(p)` gives the node at each grid
  /// point p.
  template <class NodeAt>
  static Tetrahedral_background_mesh_size_3 block(const Point_3& origin, double cell, int n,
                                                  NodeAt node, FT outside_size) {
    if (!(n > 0) || !(cell > 0))
      throw std::invalid_argument("background grid block: n and the cell must be positive");
    const double x0 = CGAL::to_double(origin.x()), y0 = CGAL::to_double(origin.y()),
                 z0 = CGAL::to_double(origin.z());
    std::vector<Node> nodes;
    auto id = [n](int i, int j, int k) { return std::size_t((k * (n + 1) + j) * (n + 1) + i); };
    for (int k = 0; k <= n; ++k)
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
          nodes.push_back(node(Point_3(x0 + i * cell, y0 + j * cell, z0 + k * cell)));
    std::vector<std::array<std::size_t, 4>> tets;
    const int order[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          for (const auto& axes : order) {
            // From the cube's lowest corner to its highest, one axis at a time.
            std::array<int, 3> c{i, j, k};
            std::array<std::size_t, 4> t;
            t[0] = id(c[0], c[1], c[2]);
            for (int s = 0; s < 3; ++s) {
              ++c[axes[s]];
              t[s + 1] = id(c[0], c[1], c[2]);
            }
            tets.push_back(t);
          }
    return Tetrahedral_background_mesh_size_3(std::move(nodes), std::move(tets), outside_size);
  }

  Tetrahedral_background_mesh_size_3(std::vector<Node> nodes,
                                     std::vector<std::array<std::size_t, 4>> tetrahedra,
                                     FT outside_size)
      : m_outside(CGAL::to_double(outside_size)), m_tets(std::move(tetrahedra)) {
    if (!(m_outside > 0) || !std::isfinite(m_outside))
      throw std::invalid_argument("background grid: the outside size must be a positive number");
    for (std::size_t i = 0; i < nodes.size(); ++i)
      m_nodes.push_back(prepared(nodes[i], i));
    double filled = 0;
    for (std::size_t t = 0; t < m_tets.size(); ++t)
      filled += prepare_tetrahedron(t);
    check_no_overlap(filled);
    connect();
    index();
  }

  Tetrahedral_background_mesh_size_3(const Tetrahedral_background_mesh_size_3& o)
      : m_outside(o.m_outside), m_nodes(o.m_nodes), m_tets(o.m_tets), m_frame(o.m_frame),
        m_box(o.m_box), m_neighbour(o.m_neighbour), m_grid(o.m_grid), m_domain(o.m_domain),
        m_cell(o.m_cell), m_cells(o.m_cells), m_start(o.m_start), m_changes(o.m_changes) {}

  /// \name Changes
  /// @{
  void set_node(std::size_t i, const Node& n) {
    if (i >= m_nodes.size())
      throw std::invalid_argument("background grid: no node " + std::to_string(i));
    Stored s = prepared(n, i);
    s.p = m_nodes[i].p; // nodes do not move: the tetrahedra stay valid
    m_nodes[i] = s;
    CGAL::Bbox_3 b = internal::Change_log::empty_box();
    for (std::size_t t = 0; t < m_tets.size(); ++t)
      if (std::find(m_tets[t].begin(), m_tets[t].end(), i) != m_tets[t].end())
        b += m_box[t];
    m_changes.record(b);
  }
  std::size_t version() const { return m_changes.version(); }
  CGAL::Bbox_3 changed_since(std::size_t version) const { return m_changes.changed_since(version); }
  /// @}

  FT spacing(const Point_3& p) const {
    std::array<double, 4> w;
    const std::size_t t = locate(p, w);
    if (t == none)
      return FT(m_outside);
    double h = 0;
    for (int k = 0; k < 4; ++k)
      h += w[k] * m_nodes[m_tets[t][k]].h;
    return FT(h);
  }
  Eigen::Matrix3d metric(const Point_3& p) const {
    std::array<double, 4> w;
    const std::size_t t = locate(p, w);
    if (t == none)
      return Eigen::Matrix3d::Identity() / (m_outside * m_outside);
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 4; ++k)
      m += w[k] * m_nodes[m_tets[t][k]].m;
    return m;
  }
  FT min_spacing() const {
    double h = m_outside;
    for (const Stored& n : m_nodes)
      h = std::min(h, n.h);
    return FT(h);
  }
  /// The smallest node size of the tetrahedra meeting `b`, and the outside size.
  FT min_spacing(const CGAL::Bbox_3& b) const {
    double h = m_outside;
    m_grid.for_each_overlapping(b, [&](std::size_t t) {
      for (std::size_t v : m_tets[t])
        h = std::min(h, m_nodes[v].h);
    });
    return FT(h);
  }
  std::size_t number_of_tetrahedra() const { return m_tets.size(); }

private:
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  struct Stored {
    Eigen::Vector3d p;
    double h;          // the smallest target length at the node
    Eigen::Matrix3d m; // the metric
  };

  static Stored prepared(const Node& n, std::size_t i) {
    const std::string at = "background grid node " + std::to_string(i) + ": ";
    const Eigen::Vector3d p(CGAL::to_double(n.point.x()), CGAL::to_double(n.point.y()),
                            CGAL::to_double(n.point.z()));
    if (!p.allFinite())
      throw std::invalid_argument(at + "its point has a coordinate that is not finite");
    if (!(n.size > 0) || !std::isfinite(n.size))
      throw std::invalid_argument(at + "the size must be a positive number, got " +
                                  std::to_string(n.size));
    if (n.stretching.size() > 3)
      throw std::invalid_argument(at + "at most three stretching directions");
    // M = (I + sum_k (1 / r_k^2 - 1) d_k d_k^T) / h^2 for orthonormal d_k.
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    std::vector<Eigen::Vector3d> dirs;
    for (const auto& [v, ratio] : n.stretching) {
      Eigen::Vector3d d(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
      if (!(d.norm() > 0) || !d.allFinite())
        throw std::invalid_argument(at + "a stretching direction is zero or not finite");
      if (!(ratio >= 1) || !std::isfinite(ratio))
        throw std::invalid_argument(at + "a stretching ratio must be at least 1, got " +
                                    std::to_string(ratio));
      d.normalize();
      for (const Eigen::Vector3d& e : dirs)
        if (std::abs(d.dot(e)) > 1e-6)
          throw std::invalid_argument(at + "the stretching directions must be orthogonal");
      dirs.push_back(d);
      m += (1 / (ratio * ratio) - 1) * d * d.transpose();
    }
    return {p, n.size, m / (n.size * n.size)};
  }

  // Its volume.
  double prepare_tetrahedron(std::size_t t) {
    const std::string at = "background grid tetrahedron " + std::to_string(t) + ": ";
    for (std::size_t v : m_tets[t])
      if (v >= m_nodes.size())
        throw std::invalid_argument(at + "no node " + std::to_string(v));
    const Eigen::Vector3d& a = m_nodes[m_tets[t][0]].p;
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k)
      e.col(k) = m_nodes[m_tets[t][k + 1]].p - a;
    const double vol = e.determinant() / 6;
    const double scale = std::max({e.col(0).norm(), e.col(1).norm(), e.col(2).norm()});
    if (!(std::abs(vol) > 1e-12 * scale * scale * scale))
      throw std::invalid_argument(at + "degenerate (its corners are coplanar)");
    m_frame.push_back({e.inverse(), a});
    CGAL::Bbox_3 b(a.x(), a.y(), a.z(), a.x(), a.y(), a.z());
    for (int k = 1; k < 4; ++k) {
      const Eigen::Vector3d& q = m_nodes[m_tets[t][k]].p;
      b += CGAL::Bbox_3(q.x(), q.y(), q.z(), q.x(), q.y(), q.z());
    }
    m_box.push_back(b);
    return std::abs(vol);
  }

  // Tetrahedra of a grid fill their bounding box at most once. Overlapping ones (a damaged
  // file) make every point lie in many of them: locating would take time in their number.
  void check_no_overlap(double filled) const {
    if (m_box.empty())
      return;
    CGAL::Bbox_3 all = m_box[0];
    for (const CGAL::Bbox_3& b : m_box)
      all += b;
    const double box =
        (all.xmax() - all.xmin()) * (all.ymax() - all.ymin()) * (all.zmax() - all.zmin());
    if (filled > box * (1 + 1e-6))
      throw std::invalid_argument("background grid: the tetrahedra overlap (their volumes add "
                                  "up to " +
                                  std::to_string(filled / box) + " times their bounding box's)");
  }

  // The neighbour across each face (opposite each corner), `none` on the boundary.
  void connect() {
    std::vector<std::pair<std::array<std::size_t, 3>, std::size_t>> faces; // (sorted face, 4t+k)
    for (std::size_t t = 0; t < m_tets.size(); ++t)
      for (std::size_t k = 0; k < 4; ++k) {
        std::array<std::size_t, 3> f;
        for (std::size_t j = 0, n = 0; j < 4; ++j)
          if (j != k)
            f[n++] = m_tets[t][j];
        std::sort(f.begin(), f.end());
        faces.push_back({f, 4 * t + k});
      }
    std::sort(faces.begin(), faces.end());
    m_neighbour.assign(4 * m_tets.size(), none);
    for (std::size_t i = 0; i + 1 < faces.size(); ++i)
      if (faces[i].first == faces[i + 1].first) {
        if (i + 2 < faces.size() && faces[i + 2].first == faces[i].first)
          throw std::invalid_argument(
              "background grid tetrahedron " + std::to_string(faces[i + 2].second / 4) +
              ": its face on nodes " + std::to_string(faces[i].first[0]) + ", " +
              std::to_string(faces[i].first[1]) + ", " + std::to_string(faces[i].first[2]) +
              " is already shared by tetrahedra " + std::to_string(faces[i].second / 4) + " and " +
              std::to_string(faces[i + 1].second / 4) + " (they overlap)");
        m_neighbour[faces[i].second] = faces[i + 1].second / 4;
        m_neighbour[faces[i + 1].second] = faces[i].second / 4;
        ++i;
      }
  }

  // From t towards x, across the face opposite the most negative barycentric coordinate.
  std::size_t walk(std::size_t t, const Eigen::Vector3d& x, std::array<double, 4>& w) const {
    for (int step = 0; step < 64; ++step) {
      if (inside(t, x, w))
        return t;
      const std::size_t k = std::size_t(std::min_element(w.begin(), w.end()) - w.begin());
      t = m_neighbour[4 * t + k];
      if (t == none)
        return none;
    }
    return none;
  }

  void index() {
    std::vector<std::pair<CGAL::Bbox_3, std::size_t>> boxes;
    for (std::size_t t = 0; t < m_box.size(); ++t)
      boxes.push_back({m_box[t], t});
    m_grid.build(std::move(boxes));
    if (m_box.empty())
      return;
    // Start cells: about four per tetrahedron, each holding the tetrahedron at its centre.
    m_domain = m_box[0];
    for (const CGAL::Bbox_3& b : m_box)
      m_domain += b;
    const double volume = (m_domain.xmax() - m_domain.xmin()) *
                          (m_domain.ymax() - m_domain.ymin()) * (m_domain.zmax() - m_domain.zmin());
    m_cell = std::cbrt(std::max(volume, 1e-300) / double(4 * m_box.size()));
    std::size_t total = 1;
    for (int k = 0; k < 3; ++k) {
      m_cells[k] = std::max<std::size_t>(
          1, std::size_t(std::ceil((m_domain.max(k) - m_domain.min(k)) / m_cell)));
      total *= m_cells[k];
    }
    m_start.assign(total, none);
    std::array<double, 4> w;
    for (std::size_t c = 0; c < total; ++c) {
      const std::size_t i = c % m_cells[0], j = (c / m_cells[0]) % m_cells[1],
                        k = c / (m_cells[0] * m_cells[1]);
      const Eigen::Vector3d x(m_domain.xmin() + (double(i) + 0.5) * m_cell,
                              m_domain.ymin() + (double(j) + 0.5) * m_cell,
                              m_domain.zmin() + (double(k) + 0.5) * m_cell);
      std::size_t near = none, any = none;
      m_grid.for_each_containing({x.x(), x.y(), x.z()}, [&](std::size_t t) {
        if (any == none)
          any = t;
        if (near == none && inside(t, x, w))
          near = t;
      });
      m_start[c] = near != none ? near : any;
    }
  }

  std::size_t start_tetrahedron(const Eigen::Vector3d& x) const {
    if (m_start.empty())
      return none;
    std::size_t c[3];
    for (int k = 0; k < 3; ++k) {
      if (!(x[k] >= m_domain.min(k) && x[k] <= m_domain.max(k)))
        return none;
      c[k] = std::min(m_cells[k] - 1, std::size_t((x[k] - m_domain.min(k)) / m_cell));
    }
    return m_start[(c[2] * m_cells[1] + c[1]) * m_cells[0] + c[0]];
  }

  // Barycentric coordinates of x in t; true when all are at least `eps` (by default a point a
  // rounding error outside counts as inside).
  bool inside(std::size_t t, const Eigen::Vector3d& x, std::array<double, 4>& w,
              double eps = -1e-12) const {
    const Frame& f = m_frame[t];
    const Eigen::Vector3d l = f.inverse * (x - f.origin);
    w = {1 - l.x() - l.y() - l.z(), l.x(), l.y(), l.z()};
    return w[0] >= eps && w[1] >= eps && w[2] >= eps && w[3] >= eps;
  }

  std::size_t locate(const Point_3& p, std::array<double, 4>& w) const {
    const Eigen::Vector3d x(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    // The hint is taken only where x lies inside it by a margin: on or near a facet both sides
    // hold x and their interpolations differ in the last bits, so there the tetrahedron is the
    // walk's from x's start cell, a function of x alone. A face's mesh then does not depend on
    // the queries made before it (the faces meshed before, on this thread or process).
    const std::size_t hint = m_hint.load(std::memory_order_relaxed);
    if (hint < m_tets.size() && inside(hint, x, w, hint_margin))
      return hint;
    // A walk from the tetrahedron at the centre of x's start cell (a few steps), then every
    // tetrahedron whose box holds x (the walk can leave a non-convex grid).
    const std::size_t start = start_tetrahedron(x);
    std::size_t found = start == none ? none : walk(start, x, w);
    if (found == none)
      m_grid.for_each_containing({x.x(), x.y(), x.z()}, [&](std::size_t t) {
        if (found == none && inside(t, x, w))
          found = t;
      });
    if (found != none)
      m_hint.store(found, std::memory_order_relaxed);
    return found;
  }

  double m_outside;
  std::vector<Stored> m_nodes;
  std::vector<std::array<std::size_t, 4>> m_tets;
  // What the barycentric test needs, in one place (a walk step touches one cache line pair).
  struct Frame {
    Eigen::Matrix3d inverse; // of the edge matrix
    Eigen::Vector3d origin;  // the first corner
  };
  std::vector<Frame> m_frame;
  std::vector<CGAL::Bbox_3> m_box;
  std::vector<std::size_t> m_neighbour; // 4 per tetrahedron
  internal::Box_grid m_grid;
  CGAL::Bbox_3 m_domain;
  double m_cell = 1;
  std::array<std::size_t, 3> m_cells{0, 0, 0};
  std::vector<std::size_t> m_start; // a tetrahedron near each start cell's centre
  mutable std::atomic<std::size_t> m_hint{0};
  // Far above the barycentric rounding of neighbours whose sizes differ by up to 1000 times.
  static constexpr double hint_margin = 1e-9;
  internal::Change_log m_changes;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
