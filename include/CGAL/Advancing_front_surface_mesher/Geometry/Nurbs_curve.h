// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_NURBS_CURVE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_NURBS_CURVE_H

#include <CGAL/Advancing_front_surface_mesher/Types.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Bspline_basis.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Curve_algorithms.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A non-uniform rational B-spline curve of any degree: knots (non-decreasing, n + degree + 1 of
/// them), n control points and n positive weights (all 1 when none are given). The domain is
/// [k_degree, k_n]; the ends need not be clamped.
template <int D>
class Nurbs_curve {
public:
  static constexpr const char* type_name() { return "bspline"; }

  Nurbs_curve(int degree, std::vector<double> knots, std::vector<Vec<D>> control_points,
              std::vector<double> weights = {})
      : m_basis(degree, std::move(knots), control_points.size()),
        m_points(std::move(control_points)), m_weights(std::move(weights)) {
    if (m_weights.empty())
      m_weights.assign(m_points.size(), 1.0);
    if (m_weights.size() != m_points.size())
      throw std::invalid_argument("NURBS curve: " + std::to_string(m_weights.size()) +
                                  " weights for " + std::to_string(m_points.size()) +
                                  " control points");
    for (double w : m_weights)
      if (!(w > 0) || !std::isfinite(w))
        throw std::invalid_argument("NURBS curve weights must be positive and finite");
  }

  int degree() const { return m_basis.degree(); }
  const std::vector<double>& knots() const { return m_basis.knots(); }
  const std::vector<Vec<D>>& control_points() const { return m_points; }
  const std::vector<double>& weights() const { return m_weights; }
  Interval domain() const { return {m_basis.t_min(), m_basis.t_max()}; }
  std::vector<double> breakpoints() const { return m_basis.breakpoints(); }

  /// Point and derivatives up to `order` (at most 2) of the rational curve, from the
  /// derivatives of its homogeneous form.
  Curve_derivatives<D> evaluate(double t, int order = 0) const {
    const int p = degree();
    internal::Basis_buffer n;
    const std::size_t span = m_basis.evaluate(t, order, n);
    Vec<D> a[3] = {Vec<D>::Zero(), Vec<D>::Zero(), Vec<D>::Zero()};
    double w[3] = {0, 0, 0};
    for (int k = 0; k <= order; ++k)
      for (int j = 0; j <= p; ++j) {
        const std::size_t i = span - p + j;
        const double nw = n[k * (p + 1) + j] * m_weights[i];
        a[k] += nw * m_points[i];
        w[k] += nw;
      }
    Curve_derivatives<D> r;
    r.point = a[0] / w[0];
    if (order >= 1)
      r.d1 = (a[1] - w[1] * r.point) / w[0];
    if (order >= 2)
      r.d2 = (a[2] - 2 * w[1] * r.d1 - w[2] * r.point) / w[0];
    return r;
  }
  Vec<D> point(double t) const { return evaluate(t).point; }

  Curve_projection<D> project(const Vec<D>& p, std::optional<double> hint = std::nullopt) const {
    return internal::project_on_curve<D>(*this, p, hint);
  }

private:
  internal::Bspline_basis m_basis;
  std::vector<Vec<D>> m_points;
  std::vector<double> m_weights;
};

/// A rational Bezier curve on [0, 1]: the degree is the number of control points minus one.
template <int D>
class Bezier_curve : public Nurbs_curve<D> {
public:
  static constexpr const char* type_name() { return "bezier"; }

  explicit Bezier_curve(const std::vector<Vec<D>>& control_points,
                        const std::vector<double>& weights = {})
      : Nurbs_curve<D>(degree_of(control_points), internal::bezier_knots(degree_of(control_points)),
                       control_points, weights) {}

private:
  static int degree_of(const std::vector<Vec<D>>& pts) {
    if (pts.size() < 2)
      throw std::invalid_argument("Bezier curve needs at least 2 control points");
    return static_cast<int>(pts.size()) - 1;
  }
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
