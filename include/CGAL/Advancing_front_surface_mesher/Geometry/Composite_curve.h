// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_COMPOSITE_CURVE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_COMPOSITE_CURVE_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/Circle_arc.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Line_segment.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Nurbs_curve.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// The curve types a composite curve is made of.
template <int D>
using Simple_curve = std::variant<Line_segment<D>, Circle_arc<D>, Bezier_curve<D>, Nurbs_curve<D>>;

/// A spline composite curve: pieces joined end to start, parametrized one after the other, so
/// that piece i covers [T_i, T_i + (its own parameter length)] with T_0 = t_min.
template <int D>
class Composite_curve {
public:
  static constexpr const char* type_name() { return "composite"; }

  /// Throws when consecutive pieces are farther apart than `tolerance`.
  explicit Composite_curve(std::vector<Simple_curve<D>> pieces, double t_min = 0,
                           double tolerance = 1e-7)
      : m_pieces(std::move(pieces)) {
    if (m_pieces.empty())
      throw std::invalid_argument("composite curve needs at least one piece");
    m_offsets.push_back(t_min);
    for (std::size_t i = 0; i < m_pieces.size(); ++i) {
      const Interval d = piece_domain(i);
      m_offsets.push_back(m_offsets.back() + d.length());
      if (i > 0) {
        const double gap =
            (piece_eval(i - 1, piece_domain(i - 1).max, 0).point - piece_eval(i, d.min, 0).point)
                .norm();
        if (gap > tolerance)
          throw std::invalid_argument("composite curve: piece " + std::to_string(i) + " starts " +
                                      std::to_string(gap) + " away from the end of piece " +
                                      std::to_string(i - 1));
      }
    }
  }

  const std::vector<Simple_curve<D>>& pieces() const { return m_pieces; }
  Interval domain() const { return {m_offsets.front(), m_offsets.back()}; }

  std::vector<double> breakpoints() const {
    std::vector<double> b;
    for (std::size_t i = 0; i < m_pieces.size(); ++i) {
      const double a = piece_domain(i).min;
      for (double t : std::visit([](const auto& c) { return c.breakpoints(); }, m_pieces[i]))
        if (b.empty() || m_offsets[i] + (t - a) > b.back())
          b.push_back(m_offsets[i] + (t - a));
    }
    return b;
  }

  Curve_derivatives<D> evaluate(double t, int order = 0) const {
    const std::size_t i = piece_at(t);
    return piece_eval(i, local(i, t), order);
  }
  Vec<D> point(double t) const { return evaluate(t).point; }

  /// The nearest point over all pieces (each projected with its own method).
  Curve_projection<D> project(const Vec<D>& p, std::optional<double> hint = std::nullopt) const {
    Curve_projection<D> best;
    for (std::size_t i = 0; i < m_pieces.size(); ++i) {
      std::optional<double> h;
      if (hint && *hint >= m_offsets[i] && *hint <= m_offsets[i + 1])
        h = local(i, *hint);
      Curve_projection<D> r =
          std::visit([&](const auto& c) { return c.project(p, h); }, m_pieces[i]);
      if (r.success && (!best.success || r.distance < best.distance)) {
        best = r;
        best.parameter = m_offsets[i] + (r.parameter - piece_domain(i).min);
      }
    }
    return best;
  }

private:
  Interval piece_domain(std::size_t i) const {
    return std::visit([](const auto& c) { return c.domain(); }, m_pieces[i]);
  }
  Curve_derivatives<D> piece_eval(std::size_t i, double t, int order) const {
    return std::visit([&](const auto& c) { return c.evaluate(t, order); }, m_pieces[i]);
  }
  std::size_t piece_at(double t) const {
    auto it = std::upper_bound(m_offsets.begin() + 1, m_offsets.end() - 1, t);
    return static_cast<std::size_t>(it - m_offsets.begin()) - 1;
  }
  double local(std::size_t i, double t) const { return piece_domain(i).min + (t - m_offsets[i]); }

  std::vector<Simple_curve<D>> m_pieces;
  std::vector<double> m_offsets;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
