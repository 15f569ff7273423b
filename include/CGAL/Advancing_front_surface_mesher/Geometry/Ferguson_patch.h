// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_FERGUSON_PATCH_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_FERGUSON_PATCH_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Periodicity.h>
#include <CGAL/Advancing_front_surface_mesher/Types.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Surface_algorithms.h>

#include <array>
#include <optional>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A Ferguson (bicubic Hermite) patch on [0, 1]^2, given at its four corners (i, j) in {0, 1}^2
/// by the point, the tangents Su and Sv and the twist Suv.
class Ferguson_patch : public internal::Angular_periodicity<false, false> {
public:
  static constexpr const char* type_name() { return "ferguson"; }

  struct Corner {
    Vec3 point, du, dv, duv;
  };

  /// corners[i][j] is the corner at (u, v) = (i, j).
  explicit Ferguson_patch(const std::array<std::array<Corner, 2>, 2>& corners) {
    // Geometry matrix of the Hermite form S = H(u)^T G H(v) with H = (H0, H1, H2, H3): the
    // first two rows and columns hold positions, the last two derivatives.
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const Corner& c = corners[i][j];
        m_g[i][j] = c.point;
        m_g[i][j + 2] = c.dv;
        m_g[i + 2][j] = c.du;
        m_g[i + 2][j + 2] = c.duv;
      }
  }

  Parameter_box bounds() const { return {{0, 1}, {0, 1}}; }
  std::vector<double> u_breakpoints() const { return {0, 1}; }
  std::vector<double> v_breakpoints() const { return {0, 1}; }

  Surface_derivatives evaluate(const Vec2& uv, int order = 0) const {
    std::array<std::array<double, 4>, 3> hu = hermite(uv.x()), hv = hermite(uv.y());
    auto combine = [&](int k, int l) {
      Vec3 s = Vec3::Zero();
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          s += hu[k][i] * hv[l][j] * m_g[i][j];
      return s;
    };
    Surface_derivatives r;
    r.point = combine(0, 0);
    if (order >= 1) {
      r.du = combine(1, 0);
      r.dv = combine(0, 1);
    }
    if (order >= 2) {
      r.duu = combine(2, 0);
      r.duv = combine(1, 1);
      r.dvv = combine(0, 2);
    }
    return r;
  }
  Vec3 point(const Vec2& uv) const { return evaluate(uv).point; }
  Vec3 normal(const Vec2& uv) const { return internal::natural_normal(*this, uv); }
  Surface_projection project(const Vec3& p, std::optional<Vec2> hint = std::nullopt) const {
    return internal::project_on_surface(*this, p, hint);
  }

private:
  /// The cubic Hermite basis (p(0), p(1), p'(0), p'(1)) and its first two derivatives at t.
  static std::array<std::array<double, 4>, 3> hermite(double t) {
    const double t2 = t * t, t3 = t2 * t;
    return {{{2 * t3 - 3 * t2 + 1, -2 * t3 + 3 * t2, t3 - 2 * t2 + t, t3 - t2},
             {6 * t2 - 6 * t, -6 * t2 + 6 * t, 3 * t2 - 4 * t + 1, 3 * t2 - 2 * t},
             {12 * t - 6, -12 * t + 6, 6 * t - 4, 6 * t - 2}}};
  }

  Vec3 m_g[4][4];
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
