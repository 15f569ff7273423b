// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_BSPLINE_BASIS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_BSPLINE_BASIS_H

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

// Inline capacity covers degrees up to 7 without touching the heap; higher degrees still work.
using Basis_buffer = boost::container::small_vector<double, 64>;

/// The B-spline basis of one parameter direction: degree, knots and the number of control points.
class Bspline_basis {
public:
  Bspline_basis() = default;
  Bspline_basis(int degree, std::vector<double> knots, std::size_t n_control)
      : m_degree(degree), m_knots(std::move(knots)), m_n(n_control) {
    if (degree < 1)
      throw std::invalid_argument("B-spline degree must be at least 1, got " +
                                  std::to_string(degree));
    if (m_knots.size() != m_n + static_cast<std::size_t>(degree) + 1)
      throw std::invalid_argument("B-spline with " + std::to_string(m_n) +
                                  " control points of degree " + std::to_string(degree) +
                                  " needs " + std::to_string(m_n + degree + 1) + " knots, got " +
                                  std::to_string(m_knots.size()));
    if (!std::is_sorted(m_knots.begin(), m_knots.end()))
      throw std::invalid_argument("B-spline knots must be non-decreasing");
    if (!(m_knots[m_n] > m_knots[degree]))
      throw std::invalid_argument("B-spline parameter domain is empty");
  }

  int degree() const { return m_degree; }
  const std::vector<double>& knots() const { return m_knots; }
  std::size_t size() const { return m_n; }
  double t_min() const { return m_knots[m_degree]; }
  double t_max() const { return m_knots[m_n]; }

  /// The distinct knot values inside the domain, ends included, in increasing order.
  std::vector<double> breakpoints() const {
    std::vector<double> b;
    for (std::size_t i = m_degree; i <= m_n; ++i)
      if (b.empty() || m_knots[i] > b.back())
        b.push_back(m_knots[i]);
    return b;
  }

  /// The index s of the knot span [k_s, k_{s+1}) holding t (the last non-empty span at t_max).
  std::size_t find_span(double t) const {
    const std::size_t p = m_degree;
    if (t >= m_knots[m_n]) {
      std::size_t s = m_n - 1;
      while (s > p && !(m_knots[s] < m_knots[s + 1]))
        --s;
      return s;
    }
    if (t <= m_knots[p])
      return p;
    auto it = std::upper_bound(m_knots.begin() + p, m_knots.begin() + m_n + 1, t);
    return static_cast<std::size_t>(it - m_knots.begin()) - 1;
  }

  /// The non-zero basis functions at t and their derivatives up to `order` (The NURBS Book, A2.3):
  /// ders[k * (p + 1) + j] is the k-th derivative of N_{span - p + j}. Returns the span.
  std::size_t evaluate(double t, int order, Basis_buffer& ders) const {
    const int w = m_degree + 1;
    ders.resize((order + 1) * w);
    // Work space on the stack up to degree 7, the usual CAD range; on the heap beyond.
    constexpr int max_w = 8;
    if (w <= max_w) {
      double ndu[max_w * max_w], left[max_w], right[max_w], a[2 * max_w];
      return evaluate_into(t, order, ders.data(), ndu, left, right, a);
    }
    std::vector<double> ndu(w * w), left(w), right(w), a(2 * w);
    return evaluate_into(t, order, ders.data(), ndu.data(), left.data(), right.data(), a.data());
  }

private:
  int m_degree = 1;
  std::vector<double> m_knots{0, 0, 1, 1};
  std::size_t m_n = 2;

  std::size_t evaluate_into(double t, int order, double* ders, double* ndu, double* left,
                            double* right, double* a) const {
    const int p = m_degree;
    const int n = std::min(order, p);
    const std::size_t span = find_span(t);
    const std::vector<double>& U = m_knots;
    const int w = p + 1;
    ndu[0] = 1.0;
    for (int j = 1; j <= p; ++j) {
      left[j] = t - U[span + 1 - j];
      right[j] = U[span + j] - t;
      double saved = 0.0;
      for (int r = 0; r < j; ++r) {
        ndu[j * w + r] = right[r + 1] + left[j - r];
        const double temp = ndu[r * w + j - 1] / ndu[j * w + r];
        ndu[r * w + j] = saved + right[r + 1] * temp;
        saved = left[j - r] * temp;
      }
      ndu[j * w + j] = saved;
    }
    for (int j = 0; j <= p; ++j)
      ders[j] = ndu[j * w + p];
    for (int k = n + 1; k <= order; ++k) // derivatives above the degree vanish
      for (int j = 0; j <= p; ++j)
        ders[k * w + j] = 0.0;
    if (n == 0)
      return span;
    for (int r = 0; r <= p; ++r) {
      int s1 = 0, s2 = 1;
      a[0] = 1.0;
      for (int k = 1; k <= n; ++k) {
        double d = 0.0;
        const int rk = r - k, pk = p - k;
        if (r >= k) {
          a[s2 * w] = a[s1 * w] / ndu[(pk + 1) * w + rk];
          d = a[s2 * w] * ndu[rk * w + pk];
        }
        const int j1 = rk >= -1 ? 1 : -rk;
        const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
        for (int j = j1; j <= j2; ++j) {
          a[s2 * w + j] = (a[s1 * w + j] - a[s1 * w + j - 1]) / ndu[(pk + 1) * w + rk + j];
          d += a[s2 * w + j] * ndu[(rk + j) * w + pk];
        }
        if (r <= pk) {
          a[s2 * w + k] = -a[s1 * w + k - 1] / ndu[(pk + 1) * w + r];
          d += a[s2 * w + k] * ndu[r * w + pk];
        }
        ders[k * w + r] = d;
        std::swap(s1, s2);
      }
    }
    double f = p;
    for (int k = 1; k <= n; ++k) {
      for (int j = 0; j <= p; ++j)
        ders[k * w + j] *= f;
      f *= (p - k);
    }
    return span;
  }
};

/// Knots of a Bezier (single-span) basis of the given degree on [0, 1].
inline std::vector<double> bezier_knots(int degree) {
  std::vector<double> k(2 * (degree + 1), 0.0);
  std::fill(k.begin() + degree + 1, k.end(), 1.0);
  return k;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
