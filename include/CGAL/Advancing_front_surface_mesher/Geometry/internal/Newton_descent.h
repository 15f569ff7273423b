// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_NEWTON_DESCENT_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_NEWTON_DESCENT_H

// The damped step of the projections onto curves and surfaces: a Newton step that overshoots
// (far from the foot point, or where the curvature term misleads) is halved until the distance
// no longer grows, so that each iteration is a descent.

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

enum class Descent {
  improved,  ///< moved to a point no farther than before
  converged, ///< moved, by less than the tolerance: the foot point up to rounding
  none       ///< no step along the direction lowers the distance: a minimum up to rounding
};

/// Moves parameter `x` (with its evaluation `e` and squared distance `dist2` to `p`) by `step`,
/// halved up to `halvings` times until the distance does not grow. `clamp` keeps a parameter
/// in the domain, `evaluate` gives its evaluation (with a `point`), `moved(xn, en)` the length
/// of the move in 3D, compared with `tiny` before x and e are updated.
template <class X, class Evaluation, class Point, class Clamp, class Evaluate, class Moved>
Descent descend(X& x, Evaluation& e, double& dist2, X step, int halvings, const Point& p,
                Clamp clamp, Evaluate evaluate, Moved moved, double tiny) {
  for (int h = 0; h < halvings; ++h) {
    const X xn = clamp(x + step);
    Evaluation en = evaluate(xn);
    const double d2n = (en.point - p).squaredNorm();
    if (d2n <= dist2) {
      const bool small = moved(xn, en) <= tiny;
      x = xn;
      e = en;
      dist2 = d2n;
      return small ? Descent::converged : Descent::improved;
    }
    step *= 0.5;
  }
  return Descent::none;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
