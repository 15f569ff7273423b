// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FACE_GEOMETRY_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_FACE_GEOMETRY_H

// One B-rep face seen by the triangulator: surface evaluation in native coordinates, the size
// specification, and the local metric M = G / h^2 (G the first fundamental form), in which a
// parameter-space vector of the target length has unit length.

#include <CGAL/Advancing_front_surface_mesher/Types.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Curve_discretizer.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/internal/Sizing_traits.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/internal/Surface_metric.h>

#include <Eigen/Dense>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

template <class Traits, class Sizing>
class Face_geometry {
public:
  using Face_index = typename Traits::Face_index;
  using Point_2 = typename Traits::Point_2;
  using Point_3 = typename Traits::Point_3;

  Face_geometry(const Traits& t, Face_index f, const Sizing& s)
      : m_t(t), m_f(f), m_s(s), m_box(t.parameter_bounds(f)), m_reversed(t.is_reversed(f)),
        m_closed_around(closes_around(t, f, m_box)) {
    survey_curvature(!has_pole(t, f), is_free_form(t.surface_type(f)));
  }

  const Traits& traits() const { return m_t; }
  Face_index face() const { return m_f; }
  const Parameter_box& box() const { return m_box; }
  double tolerance() const { return CGAL::to_double(m_t.tolerance(m_f)); }
  /// Whether the face's curvature may ask for a finer size than the specification somewhere.
  bool follows_curvature() const { return m_follow_curvature; }
  /// Whether the face's concave curvature stops at the size's floor (narrow grooves of a
  /// free-form face, stepped over).
  bool floors_concave_curvature() const { return m_floors_concave; }
  /// Whether the surface at `uv` is concave (turning towards the outside) more sharply than the
  /// size's floor for the curvature can follow.
  bool concave_beyond_floor(const Vec2& uv) const { return concave_beyond_floor(evaluate(uv, 2)); }

  Surface_derivatives evaluate(const Vec2& uv, int order) const {
    const auto e = m_t.evaluate(m_f, Point_2(uv.x(), uv.y()), order);
    Surface_derivatives d;
    d.point = to_vec3(e.point);
    d.du = to_vec3(e.du);
    d.dv = to_vec3(e.dv);
    d.duu = to_vec3(e.duu);
    d.duv = to_vec3(e.duv);
    d.dvv = to_vec3(e.dvv);
    return d;
  }
  Vec3 point(const Vec2& uv) const { return evaluate(uv, 0).point; }
  /// The natural normal Su x Sv (unit), the one a counter-clockwise parameter triangle has.
  Vec3 natural_normal(const Vec2& uv) const {
    const Vec3 n = to_vec3(m_t.normal(m_f, Point_2(uv.x(), uv.y())));
    return m_reversed ? Vec3(-n) : n;
  }
  double spacing(const Vec3& p) const {
    return CGAL::to_double(m_s.spacing(Point_3(p.x(), p.y(), p.z())));
  }
  std::optional<Vec2> project(const Vec3& p, const Vec2& hint) const {
    const auto r = m_t.project(m_f, Point_3(p.x(), p.y(), p.z()), Point_2(hint.x(), hint.y()));
    if (!r.success)
      return std::nullopt;
    return Vec2(CGAL::to_double(r.uv.x()), CGAL::to_double(r.uv.y()));
  }

  /// The parameter-space metric at uv (see local_metric()).
  Eigen::Matrix2d metric(const Vec2& uv, const Vec2& inward = Vec2::Zero()) const {
    return local_metric(uv, inward).uv;
  }

  /// The metric at uv: the size specification's (its anisotropic metric where it has one,
  /// G / h^2 otherwise), refined where the surface turns faster than max_surface_angle per
  /// target length. Where the first fundamental form is singular (a pole, an apex) it is taken
  /// at a point moved towards `inward`, which stands for the nearby interior, or else towards
  /// the face's centre: moving along a pole's line in the parameter plane stays on the pole.
  Local_metric local_metric(const Vec2& uv, const Vec2& inward = Vec2::Zero()) const {
    const double scale = std::max(m_box.u.length(), m_box.v.length());
    const Vec2 towards_centre = center() - uv;
    for (Vec2 dir : {inward.norm() > 0 ? inward : towards_centre, towards_centre}) {
      if (dir.norm() > 0)
        dir.normalize();
      Vec2 q = uv;
      for (int k = 0; k < 6; ++k) {
        const Surface_derivatives e = evaluate(q, m_follow_curvature ? 2 : 1);
        const Eigen::Matrix2d g = first_fundamental_form(e);
        const double tr = g.trace();
        if (g.determinant() > 1e-10 * tr * tr && tr > 0)
          return regular_metric(e, g);
        q = uv + dir * scale * std::pow(10.0, -6 + k);
      }
    }
    // A whole neighbourhood is singular: an isotropic guess keeps the front moving.
    const double h = spacing(point(uv));
    const Surface_derivatives e = evaluate(center(), 1);
    const double s = std::max(e.du.squaredNorm(), e.dv.squaredNorm());
    return {Eigen::Matrix2d::Identity() * s / (h * h), Eigen::Matrix3d::Identity() / (h * h),
            false};
  }

  /// The point on the ray from `uv` along `dir` (parameter space) whose 3D distance from
  /// `from` is `dist` (bisection; the ray's far end when the face is smaller than that).
  Vec2 at_distance(const Vec2& uv, const Vec2& dir, const Vec3& from, double dist) const {
    const Vec2 d = dir.normalized();
    double lo = 0, hi = std::abs(d.x()) * m_box.u.length() + std::abs(d.y()) * m_box.v.length();
    if ((point(uv + hi * d) - from).norm() < dist)
      return uv + hi * d;
    for (int it = 0; it < 40; ++it) {
      const double x = 0.5 * (lo + hi);
      ((point(uv + x * d) - from).norm() < dist ? lo : hi) = x;
    }
    return uv + hi * d;
  }

  Vec2 center() const {
    return Vec2(0.5 * (m_box.u.min + m_box.u.max), 0.5 * (m_box.v.min + m_box.v.max));
  }

private:
  static bool is_free_form(const std::string& type) {
    for (const char* analytic : {"plane", "cylinder", "cone", "sphere", "torus"})
      if (type == analytic)
        return false;
    return true;
  }

  // Towards a pole (a cone's apex, a sphere's pole) the curvature grows without bound while
  // the pole's fan closes the face anyway: such faces keep the specified size.
  static bool has_pole(const Traits& t, Face_index f) {
    for (std::size_t l = 0; l < t.number_of_loops(f); ++l)
      for (const auto& c : t.loop(f, l))
        if (t.is_degenerate(t.edge(c)))
          return true;
    return false;
  }

  // Whether the face's parameter range spans a whole period of its surface (a tube, a bore).
  static bool closes_around(const Traits& t, Face_index f, const Parameter_box& box) {
    const auto whole = [](bool periodic, double period, double length) {
      return periodic && period > 0 && length >= (1 - 1e-6) * period;
    };
    return whole(t.is_u_periodic(f), CGAL::to_double(t.u_period(f)), box.u.length()) ||
           whole(t.is_v_periodic(f), CGAL::to_double(t.v_period(f)), box.v.length());
  }

  // The largest target length at p, whatever the direction.
  double coarsest_length(const Vec3& p) const {
    if constexpr (Has_metric<Sizing, Point_3>::value) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(m_s.metric(Point_3(p.x(), p.y(), p.z())).template cast<double>(),
                       Eigen::EigenvaluesOnly);
      return es.eigenvalues()(0) > 0 ? 1 / std::sqrt(es.eigenvalues()(0)) : spacing(p);
    } else {
      return spacing(p);
    }
  }

  // One grid of samples (second derivatives) decides both face flags. Whether the curvature
  // may ask for a finer size anywhere on the face (with a margin of two for what lies between
  // the samples; the other faces skip the second derivatives), when `curvature` (no pole); and
  // on a free-form face, whether the concave curvature too sharp for the size's floor covers at
  // most a quarter of the samples: narrow bands, such as the groove a fitted surface leaves
  // along its border, and not the face's own shape (a fillet, a channel).
  void survey_curvature(bool curvature, bool free_form) {
    constexpr int n = 8;
    bool beyond_size = false;
    int sharp = 0;
    auto more = [&] { return free_form || (curvature && !beyond_size); };
    for (int i = 0; i < n && more(); ++i)
      for (int j = 0; j < n && more(); ++j) {
        const Vec2 uv(m_box.u.min + m_box.u.length() * (i + 0.5) / n,
                      m_box.v.min + m_box.v.length() * (j + 0.5) / n);
        const Surface_derivatives e = evaluate(uv, 2);
        if (free_form)
          sharp += concave_beyond_floor(e);
        if (!curvature || beyond_size)
          continue;
        const Eigen::Matrix2d g = first_fundamental_form(e);
        const double tr = g.trace();
        if (g.determinant() > 1e-10 * tr * tr && tr > 0)
          beyond_size = 2 * curvature_bound(e, g) * coarsest_length(e.point) > curvature_trigger;
      }
    m_follow_curvature = beyond_size;
    m_floors_concave = free_form && 4 * sharp <= n * n;
  }

  bool concave_beyond_floor(const Surface_derivatives& e) const {
    if constexpr (Has_minimum_curvature_spacing<Sizing, Point_3>::value) {
      const double floor = CGAL::to_double(
          m_s.minimum_curvature_spacing(Point_3(e.point.x(), e.point.y(), e.point.z())));
      if (!(floor > 0))
        return false;
      const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(second_fundamental_form(e),
                                                                         first_fundamental_form(e));
      if (es.info() != Eigen::Success)
        return false;
      const double concave =
          m_reversed ? -es.eigenvalues().minCoeff() : es.eigenvalues().maxCoeff();
      return concave * floor > max_surface_angle;
    } else {
      return false;
    }
  }

  Local_metric regular_metric(const Surface_derivatives& e, const Eigen::Matrix2d& g) const {
    if constexpr (Has_metric<Sizing, Point_3>::value) {
      const Eigen::Matrix3d t =
          m_s.metric(Point_3(e.point.x(), e.point.y(), e.point.z())).template cast<double>();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(t, Eigen::EigenvaluesOnly);
      const double lmin = es.eigenvalues()(0), lmax = es.eigenvalues()(2);
      // An isotropic metric (a uniform size's) is a scalar size.
      if (lmax <= lmin * (1 + 1e-9) && lmin > 0)
        return isotropic_metric(e, g, 1 / std::sqrt(lmin));
      const Eigen::Matrix2d m = pull_back(t, e.du, e.dv);
      double k = 0;
      if (m_follow_curvature && curvature_bound(e, g) / std::sqrt(lmax) > curvature_trigger) {
        const Eigen::Matrix2d c =
            followed_curvature(e, g, max_curvature_stretch * std::sqrt(lmax), k);
        const Eigen::Matrix2d both = metric_intersection(m, c);
        return {both, lift_metric(both, g, e.du, e.dv), true};
      }
      return {m, lift_metric(m, g, e.du, e.dv), true};
    } else {
      return isotropic_metric(e, g, spacing(e.point));
    }
  }

  // The metric of a scalar size h, refined across the curvature only where a target length
  // would turn by more than curvature_trigger: isotropic triangles of the size still follow
  // wider fillets and holes well.
  Local_metric isotropic_metric(const Surface_derivatives& e, const Eigen::Matrix2d& g,
                                double h) const {
    const Eigen::Matrix2d m = g / (h * h);
    if (m_follow_curvature && curvature_bound(e, g) * h > curvature_trigger) {
      double k = 0;
      const Eigen::Matrix2d c =
          followed_curvature(e, g, max_curvature_stretch / curvature_reference(e.point, h), k);
      if (k * h > curvature_trigger) {
        const Eigen::Matrix2d both =
            limit_stretch(metric_intersection(m, c), g, curvature_aspect());
        return {both, lift_metric(both, g, e.du, e.dv), true};
      }
    }
    return {m, Eigen::Matrix3d::Identity() / (h * h), false};
  }

  // The curvature metric (its largest curvature in `k`), the target length at least
  // 1 / `inverse_length`; concave is towards the outward normal, the natural one unless the
  // face is reversed.
  Eigen::Matrix2d followed_curvature(const Surface_derivatives& e, const Eigen::Matrix2d& g,
                                     double inverse_length, double& k) const {
    const double plain = max_surface_angle * inverse_length;
    const double concave = concave_limit(e.point, inverse_length);
    // Around a closed face no side turns by more than max_closed_side_angle, but a concave
    // groove the size's floor steps over stays stepped over.
    const double kept = m_closed_around ? max_surface_angle / max_closed_side_angle : 0;
    const double kept_concave = m_floors_concave ? 0 : kept;
    return m_reversed
               ? curvature_metric(e, g, max_surface_angle, concave, k, plain, kept_concave, kept)
               : curvature_metric(e, g, max_surface_angle, plain, k, concave, kept, kept_concave);
  }

  // The largest concave curvature followed: max_surface_angle per target length, the length
  // at least 1 / `inverse_length`. On a free-form face, where the
  // surface is concave (it turns towards the outside), the length is also at least the size's
  // floor for the curvature, unless that curvature covers much of the face: a groove narrower
  // than the floor is stepped over by triangles that lie in the air. A convex tube is followed
  // whatever its radius (a triangle over it would cut the material), and an analytic face's
  // curvature is its design (a bore whose circles are divided finely), as is a free-form face
  // curved all over (a fillet whose arcs are divided finely).
  double concave_limit(const Vec3& p, double inverse_length) const {
    double l = inverse_length;
    if constexpr (Has_minimum_curvature_spacing<Sizing, Point_3>::value) {
      if (m_floors_concave) {
        const double floor =
            CGAL::to_double(m_s.minimum_curvature_spacing(Point_3(p.x(), p.y(), p.z())));
        if (floor > 0)
          l = std::min(l, 1 / floor);
      }
    }
    return max_surface_angle * l;
  }

  double curvature_reference(const Vec3& p, double h) const {
    if constexpr (Has_curvature_spacing<Sizing, Point_3>::value)
      return std::max(h, CGAL::to_double(m_s.curvature_spacing(Point_3(p.x(), p.y(), p.z()))));
    else
      return h;
  }

  double curvature_aspect() const {
    if constexpr (Has_curvature_aspect<Sizing>::value)
      return m_s.curvature_aspect();
    else
      return default_curvature_aspect;
  }

  const Traits& m_t;
  Face_index m_f;
  const Sizing& m_s;
  Parameter_box m_box;
  bool m_reversed;
  bool m_closed_around;
  bool m_follow_curvature = false;
  bool m_floors_concave = false; // the concave curvature stops at the size's floor
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
