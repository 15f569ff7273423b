// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_UV_GRID_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_UV_GRID_H

// The spatial index of the front: a uniform grid over a face's parameter box whose cells are
// about one target length on a side in 3D (the axes are scaled by the face's mean |Su| and
// |Sv|), holding the front's nodes (one cell each) and sides (every cell their box meets).
// A grid was chosen over the paper's alternating digital tree: insertion and removal are O(1),
// a box query touches a handful of cells, and dead entries are dropped lazily during queries.

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

class Uv_grid {
public:
  Uv_grid() = default;
  /// `cell_u`, `cell_v`: cell sizes in parameter units; at most `max_cells` cells.
  Uv_grid(const Parameter_box& box, double cell_u, double cell_v, std::size_t max_cells) {
    m_u0 = box.u.min;
    m_v0 = box.v.min;
    const double lu = std::max(box.u.length(), 1e-300), lv = std::max(box.v.length(), 1e-300);
    double nu = std::ceil(lu / std::max(cell_u, 1e-300)),
           nv = std::ceil(lv / std::max(cell_v, 1e-300));
    nu = std::clamp(nu, 1.0, 4096.0);
    nv = std::clamp(nv, 1.0, 4096.0);
    while (nu * nv > double(max_cells)) {
      nu = std::max(1.0, std::floor(nu * 0.7));
      nv = std::max(1.0, std::floor(nv * 0.7));
    }
    m_nu = int(nu);
    m_nv = int(nv);
    m_cu = lu / m_nu;
    m_cv = lv / m_nv;
    m_nodes.assign(std::size_t(m_nu) * m_nv, {});
    m_sides.assign(std::size_t(m_nu) * m_nv, {});
  }

  void insert_node(std::uint32_t id, const Vec2& p) {
    m_nodes[cell(iu(p.x()), iv(p.y()))].push_back(id);
  }
  void insert_side(std::uint32_t id, const Vec2& lo, const Vec2& hi) {
    for (int i = iu(lo.x()); i <= iu(hi.x()); ++i)
      for (int j = iv(lo.y()); j <= iv(hi.y()); ++j)
        m_sides[cell(i, j)].push_back(id);
  }

  /// Calls f(id) for the live nodes (alive(id) true) in the cells meeting [lo, hi]; dead ones
  /// are removed on the way.
  template <class Alive, class F>
  void for_nodes(const Vec2& lo, const Vec2& hi, const Alive& alive, const F& f) {
    visit(m_nodes, lo, hi, alive, f);
  }
  /// The same for sides; a side spanning several cells may be reported more than once.
  template <class Alive, class F>
  void for_sides(const Vec2& lo, const Vec2& hi, const Alive& alive, const F& f) {
    visit(m_sides, lo, hi, alive, f);
  }

private:
  using Cells = std::vector<std::vector<std::uint32_t>>;

  template <class Alive, class F>
  void visit(Cells& cells, const Vec2& lo, const Vec2& hi, const Alive& alive, const F& f) {
    const int i0 = iu(lo.x()), i1 = iu(hi.x()), j0 = iv(lo.y()), j1 = iv(hi.y());
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) {
        std::vector<std::uint32_t>& c = cells[cell(i, j)];
        std::size_t w = 0;
        for (std::size_t r = 0; r < c.size(); ++r)
          if (alive(c[r]))
            c[w++] = c[r];
        c.resize(w);
        for (std::uint32_t id : c)
          f(id);
      }
  }
  int iu(double u) const {
    const double x = (u - m_u0) / m_cu;
    return !(x > 0) ? 0 : (x >= m_nu - 1 ? m_nu - 1 : int(x));
  }
  int iv(double v) const {
    const double x = (v - m_v0) / m_cv;
    return !(x > 0) ? 0 : (x >= m_nv - 1 ? m_nv - 1 : int(x));
  }
  std::size_t cell(int i, int j) const { return std::size_t(i) * m_nv + j; }

  double m_u0 = 0, m_v0 = 0, m_cu = 1, m_cv = 1;
  int m_nu = 1, m_nv = 1;
  Cells m_nodes, m_sides;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
