// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_NURBS_SURFACE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_NURBS_SURFACE_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Periodicity.h>
#include <CGAL/Advancing_front_surface_mesher/Types.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Bspline_basis.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Surface_algorithms.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A tensor-product non-uniform rational B-spline surface of any degrees. Control points and
/// weights are stored row by row: index i * n_v + j for the i-th in u and the j-th in v.
class Nurbs_surface : public internal::Angular_periodicity<false, false> {
public:
  static constexpr const char* type_name() { return "bspline"; }

  Nurbs_surface(int degree_u, std::vector<double> knots_u, int degree_v,
                std::vector<double> knots_v, std::size_t n_u, std::size_t n_v,
                std::vector<Vec3> control_points, std::vector<double> weights = {})
      : m_bu(degree_u, std::move(knots_u), n_u), m_bv(degree_v, std::move(knots_v), n_v),
        m_points(std::move(control_points)), m_weights(std::move(weights)) {
    if (m_points.size() != n_u * n_v)
      throw std::invalid_argument("NURBS surface: " + std::to_string(m_points.size()) +
                                  " control points for a " + std::to_string(n_u) + " x " +
                                  std::to_string(n_v) + " grid");
    if (m_weights.empty())
      m_weights.assign(m_points.size(), 1.0);
    if (m_weights.size() != m_points.size())
      throw std::invalid_argument("NURBS surface: weights and control points differ in number");
    for (double w : m_weights)
      if (!(w > 0) || !std::isfinite(w))
        throw std::invalid_argument("NURBS surface weights must be positive and finite");
  }

  int degree_u() const { return m_bu.degree(); }
  int degree_v() const { return m_bv.degree(); }
  std::size_t n_u() const { return m_bu.size(); }
  std::size_t n_v() const { return m_bv.size(); }
  const std::vector<double>& knots_u() const { return m_bu.knots(); }
  const std::vector<double>& knots_v() const { return m_bv.knots(); }
  const std::vector<Vec3>& control_points() const { return m_points; }
  const std::vector<double>& weights() const { return m_weights; }
  const Vec3& control_point(std::size_t i, std::size_t j) const { return m_points[i * n_v() + j]; }
  double weight(std::size_t i, std::size_t j) const { return m_weights[i * n_v() + j]; }

  Parameter_box bounds() const {
    return {{m_bu.t_min(), m_bu.t_max()}, {m_bv.t_min(), m_bv.t_max()}};
  }
  std::vector<double> u_breakpoints() const { return m_bu.breakpoints(); }
  std::vector<double> v_breakpoints() const { return m_bv.breakpoints(); }

  /// Point and partial derivatives up to `order` (at most 2), from the derivatives of the
  /// homogeneous surface by the quotient rule.
  Surface_derivatives evaluate(const Vec2& uv, int order = 0) const {
    const int p = degree_u(), q = degree_v();
    internal::Basis_buffer nu, nv;
    const std::size_t su = m_bu.evaluate(uv.x(), order, nu);
    const std::size_t sv = m_bv.evaluate(uv.y(), order, nv);
    // a[k][l], w[k][l]: k-th u and l-th v derivative of the homogeneous surface, k + l <= 2.
    Vec3 a[3][3];
    double w[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (auto& row : a)
      for (auto& x : row)
        x.setZero();
    for (int i = 0; i <= p; ++i)
      for (int j = 0; j <= q; ++j) {
        const std::size_t idx = (su - p + i) * n_v() + (sv - q + j);
        const double wt = m_weights[idx];
        const Vec3 pw = wt * m_points[idx];
        for (int k = 0; k <= order; ++k)
          for (int l = 0; k + l <= order; ++l) {
            const double b = nu[k * (p + 1) + i] * nv[l * (q + 1) + j];
            a[k][l] += b * pw;
            w[k][l] += b * wt;
          }
      }
    Surface_derivatives r;
    r.point = a[0][0] / w[0][0];
    if (order >= 1) {
      r.du = (a[1][0] - w[1][0] * r.point) / w[0][0];
      r.dv = (a[0][1] - w[0][1] * r.point) / w[0][0];
    }
    if (order >= 2) {
      r.duu = (a[2][0] - 2 * w[1][0] * r.du - w[2][0] * r.point) / w[0][0];
      r.duv = (a[1][1] - w[1][0] * r.dv - w[0][1] * r.du - w[1][1] * r.point) / w[0][0];
      r.dvv = (a[0][2] - 2 * w[0][1] * r.dv - w[0][2] * r.point) / w[0][0];
    }
    return r;
  }
  Vec3 point(const Vec2& uv) const { return evaluate(uv).point; }
  Vec3 normal(const Vec2& uv) const { return internal::natural_normal(*this, uv); }
  Surface_projection project(const Vec3& p, std::optional<Vec2> hint = std::nullopt) const {
    return internal::project_on_surface(*this, p, hint);
  }

private:
  internal::Bspline_basis m_bu, m_bv;
  std::vector<Vec3> m_points;
  std::vector<double> m_weights;
};

/// A rational tensor-product Bezier patch on [0, 1]^2, degrees n_u - 1 and n_v - 1.
class Bezier_surface : public Nurbs_surface {
public:
  static constexpr const char* type_name() { return "bezier"; }

  Bezier_surface(std::size_t n_u, std::size_t n_v, std::vector<Vec3> control_points,
                 std::vector<double> weights = {})
      : Nurbs_surface(degree_of(n_u), internal::bezier_knots(degree_of(n_u)), degree_of(n_v),
                      internal::bezier_knots(degree_of(n_v)), n_u, n_v, std::move(control_points),
                      std::move(weights)) {}

private:
  static int degree_of(std::size_t n) {
    if (n < 2)
      throw std::invalid_argument("Bezier patch needs at least 2 control points per direction");
    return static_cast<int>(n) - 1;
  }
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
