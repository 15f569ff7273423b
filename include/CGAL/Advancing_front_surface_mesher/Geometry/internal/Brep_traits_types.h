// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_BREP_TRAITS_TYPES_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_INTERNAL_BREP_TRAITS_TYPES_H

// The types every model of BrepMeshingTraits_3 in this package shares: the kernel's points and
// vectors and the evaluation and projection results (the entity indices and their ranges are
// Brep_topology's).

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <CGAL/number_utils.h>

#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

template <class Kernel>
struct Brep_traits_types {
  using Geom_traits = Kernel;
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  using Vector_3 = typename Kernel::Vector_3;
  using Point_2 = typename Kernel::Point_2;
  using Vector_2 = typename Kernel::Vector_2;

  struct Curve_evaluation {
    Point_3 point;
    Vector_3 d1, d2;
  };
  struct Surface_evaluation {
    Point_3 point;
    Vector_3 du, dv, duu, duv, dvv;
  };
  struct Curve_projection {
    bool success;
    FT parameter;
    Point_3 point;
    FT distance;
  };
  struct Surface_projection {
    bool success;
    Point_2 uv;
    Point_3 point;
    FT distance;
  };

  // Between the kernel's types and the native coordinates.
  static Point_3 to_point(const Vec3& v) { return Point_3(v.x(), v.y(), v.z()); }
  static Vector_3 to_vector(const Vec3& v) { return Vector_3(v.x(), v.y(), v.z()); }
  static Point_2 to_point2(const Vec2& v) { return Point_2(v.x(), v.y()); }
  static Vec3 to_vec(const Point_3& p) {
    return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  static Vec2 to_vec(const Point_2& p) {
    return Vec2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  }
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

// The names a traits class deriving from Brep_traits_types<Kernel> uses unqualified: the base
// depends on the template parameter, so its members need a using-declaration in each class.
#define CGAL_AFSM_BREP_TRAITS_TYPES(Kernel)                                                        \
  using Types = ::CGAL::Advancing_front_surface_mesher::internal::Brep_traits_types<Kernel>;       \
  using Types::to_point;                                                                           \
  using Types::to_point2;                                                                          \
  using Types::to_vec;                                                                             \
  using Types::to_vector;                                                                          \
  using typename Types::Curve_evaluation;                                                          \
  using typename Types::Curve_projection;                                                          \
  using typename Types::FT;                                                                        \
  using typename Types::Point_2;                                                                   \
  using typename Types::Point_3;                                                                   \
  using typename Types::Surface_evaluation;                                                        \
  using typename Types::Surface_projection;                                                        \
  using typename Types::Vector_2;                                                                  \
  using typename Types::Vector_3;

#endif
