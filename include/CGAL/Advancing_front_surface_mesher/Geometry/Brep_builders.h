// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_BREP_BUILDERS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_BREP_BUILDERS_H

// Small B-reps for examples, tests and benchmarks; each exercises a feature of the topology
// (seams, poles, double periodicity, holes, distorted parametrization, shared free-form edges).

#include <CGAL/Advancing_front_surface_mesher/Geometry/Brep_3.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

// Corners of a hexahedron as in a unit cube (bit 0: x, bit 1: y, bit 2: z), and its faces as
// corner quadruples counter-clockwise seen from outside.
constexpr std::array<std::array<int, 4>, 6> hex_faces{
    {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};

/// A closed body of hexahedral topology: 8 vertices, 12 edges, 6 four-sided faces. `edge_curve`
/// gives the curve from corner a to corner b on [0, 1]; `face_surface` gives a face's surface
/// from its corners and the edge curves along its sides (the side from corner k to corner k+1
/// oriented that way), and `corner_uv` the parameters of the corners on that surface. Natural
/// normals must point outwards.
struct Hex_spec {
  std::array<Vec3, 8> corners;
  std::function<Curve_3(int a, int b)> edge_curve;
  std::function<Surface(const std::array<int, 4>& corners)> face_surface;
  std::function<std::array<Vec2, 4>(const std::array<int, 4>& corners)> corner_uv;
};

inline Brep_3 make_hexahedron(const Hex_spec& spec) {
  Brep_3 b;
  std::array<Brep_3::Vertex_index, 8> v;
  for (int i = 0; i < 8; ++i)
    v[i] = b.add_vertex(spec.corners[i]);
  std::map<std::pair<int, int>, Brep_3::Edge_index> edges;
  auto edge = [&](int a, int c) {
    const auto key = std::minmax(a, c);
    auto it = edges.find(key);
    if (it == edges.end())
      it = edges
               .emplace(key, b.add_edge(spec.edge_curve(key.first, key.second), v[key.first],
                                        v[key.second]))
               .first;
    return it->second;
  };
  for (const auto& fc : hex_faces) {
    const Brep_3::Face_index f = b.add_face(spec.face_surface(fc));
    const std::array<Vec2, 4> uv = spec.corner_uv(fc);
    std::vector<Brep_3::Loop_item> loop;
    for (int k = 0; k < 4; ++k) {
      const int a = fc[k], c = fc[(k + 1) % 4];
      const bool rev = a > c;
      // Parametrized like its edge: from the edge's source (the lower corner) to its target.
      const Vec2 from = rev ? uv[(k + 1) % 4] : uv[k], to = rev ? uv[k] : uv[(k + 1) % 4];
      loop.push_back({edge(a, c), rev, Line_segment<2>(from, to)});
    }
    b.add_loop(f, std::move(loop));
  }
  return b;
}

inline std::array<Vec3, 8> box_corners(const Vec3& lo, const Vec3& hi) {
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[i] = Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  return c;
}

/// The iso-curve of a NURBS surface at its first or last u (or v): an exact NURBS curve, since
/// the knots are clamped there.
inline Nurbs_curve<3> boundary_curve(const Nurbs_surface& s, bool along_u, bool at_end) {
  std::vector<Vec3> pts;
  std::vector<double> w;
  const std::size_t n = along_u ? s.n_u() : s.n_v();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = along_u ? k : (at_end ? s.n_u() - 1 : 0);
    const std::size_t j = along_u ? (at_end ? s.n_v() - 1 : 0) : k;
    pts.push_back(s.control_point(i, j));
    w.push_back(s.weight(i, j));
  }
  return along_u ? Nurbs_curve<3>(s.degree_u(), s.knots_u(), pts, w)
                 : Nurbs_curve<3>(s.degree_v(), s.knots_v(), pts, w);
}

/// One face on a whole NURBS patch with clamped knots, bounded by its four iso-curves; an
/// optional circular hole (centre and radius in the parameter plane) is cut out of it.
inline Brep_3 make_patch_face(const Nurbs_surface& s, std::optional<std::pair<Vec2, double>> hole) {
  Brep_3 b;
  const Parameter_box d = s.bounds();
  auto surf = std::make_shared<const Surface>(s);
  const Vec2 c00(d.u.min, d.v.min), c10(d.u.max, d.v.min), c11(d.u.max, d.v.max),
      c01(d.u.min, d.v.max);
  const auto v00 = b.add_vertex(s.point(c00)), v10 = b.add_vertex(s.point(c10)),
             v11 = b.add_vertex(s.point(c11)), v01 = b.add_vertex(s.point(c01));
  const auto bottom = b.add_edge(boundary_curve(s, true, false), v00, v10);
  const auto right = b.add_edge(boundary_curve(s, false, true), v10, v11);
  const auto top = b.add_edge(boundary_curve(s, true, true), v01, v11);
  const auto left = b.add_edge(boundary_curve(s, false, false), v00, v01);
  const auto f = b.add_face(surf);
  b.add_loop(f, {{bottom, false, Line_segment<2>(c00, c10, d.u.min, d.u.max)},
                 {right, false, Line_segment<2>(c10, c11, d.v.min, d.v.max)},
                 {top, true, Line_segment<2>(c01, c11, d.u.min, d.u.max)},
                 {left, true, Line_segment<2>(c00, c01, d.v.min, d.v.max)}});
  if (hole) {
    const Circle_arc<2> circle(hole->first, Vec2(1, 0), Vec2(0, 1), hole->second);
    const auto vh = b.add_vertex(s.point(circle.point(0)));
    const auto eh = b.add_edge(Curve_on_surface(surf, circle), vh, vh);
    b.add_loop(f, {{eh, true, circle}}); // clockwise: an inner loop
  }
  return b;
}

} // namespace internal

/// An axis-aligned box: 6 planar faces, 12 line edges, 8 vertices.
inline Brep_3 make_box(const Vec3& lo, const Vec3& hi) {
  if (!((hi - lo).minCoeff() > 0))
    throw std::invalid_argument("make_box: every side must have a positive length");
  internal::Hex_spec s;
  s.corners = internal::box_corners(lo, hi);
  s.edge_curve = [c = s.corners](int a, int b) { return Curve_3(Line_segment<3>(c[a], c[b])); };
  s.face_surface = [c = s.corners](const std::array<int, 4>& q) {
    return Surface(
        Plane(Frame(c[q[0]], (c[q[1]] - c[q[0]]).cross(c[q[3]] - c[q[0]]), c[q[1]] - c[q[0]])));
  };
  s.corner_uv = [c = s.corners](const std::array<int, 4>& q) {
    const double a = (c[q[1]] - c[q[0]]).norm(), h = (c[q[3]] - c[q[0]]).norm();
    return std::array<Vec2, 4>{Vec2(0, 0), Vec2(a, 0), Vec2(a, h), Vec2(0, h)};
  };
  return internal::make_hexahedron(s);
}

/// A closed cylinder of the given radius and height on the z axis, base at z = 0: a lateral
/// face with a seam (a line used twice by that face), a top disk, and a base disk whose face is
/// `reversed` (its plane's normal is +z, the body's outside is -z).
inline Brep_3 make_cylinder(double radius, double height) {
  if (!(radius > 0 && height > 0))
    throw std::invalid_argument("make_cylinder: radius and height must be positive");
  constexpr double tp = internal::two_pi;
  Brep_3 b;
  const Frame base(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX());
  const Frame top(Vec3(0, 0, height), Vec3::UnitZ(), Vec3::UnitX());
  const auto v0 = b.add_vertex(Vec3(radius, 0, 0)), v1 = b.add_vertex(Vec3(radius, 0, height));
  const auto e_base = b.add_edge(Circle_arc<3>(base.origin, base.x, base.y, radius), v0, v0);
  const auto e_top = b.add_edge(Circle_arc<3>(top.origin, top.x, top.y, radius), v1, v1);
  const auto e_seam =
      b.add_edge(Line_segment<3>(Vec3(radius, 0, 0), Vec3(radius, 0, height), 0, height), v0, v1);
  const auto lateral = b.add_face(Cylinder(base, radius));
  b.add_loop(lateral, {{e_base, false, Line_segment<2>(Vec2(0, 0), Vec2(tp, 0), 0, tp)},
                       {e_seam, false, Line_segment<2>(Vec2(tp, 0), Vec2(tp, height), 0, height)},
                       {e_top, true, Line_segment<2>(Vec2(0, height), Vec2(tp, height), 0, tp)},
                       {e_seam, true, Line_segment<2>(Vec2(0, 0), Vec2(0, height), 0, height)}});
  const Circle_arc<2> disk(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), radius);
  const auto f_top = b.add_face(Plane(top));
  b.add_loop(f_top, {{e_top, false, disk}});
  const auto f_base = b.add_face(Plane(base), /*reversed=*/true);
  b.add_loop(f_base, {{e_base, false, disk}});
  return b;
}

/// A sphere centred at the origin: one face, a seam (the meridian at u = 0) and two degenerate
/// edges at the poles.
inline Brep_3 make_sphere(double radius) {
  if (!(radius > 0))
    throw std::invalid_argument("make_sphere: radius must be positive");
  constexpr double tp = internal::two_pi, hp = internal::pi / 2;
  Brep_3 b;
  const auto south = b.add_vertex(Vec3(0, 0, -radius)), north = b.add_vertex(Vec3(0, 0, radius));
  const auto seam = b.add_edge(
      Circle_arc<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), radius, -hp, hp), south, north);
  const auto ps = b.add_degenerate_edge(south, {0, tp});
  const auto pn = b.add_degenerate_edge(north, {0, tp});
  const auto f = b.add_face(Sphere(Frame(), radius));
  b.add_loop(f, {{ps, false, Line_segment<2>(Vec2(0, -hp), Vec2(tp, -hp), 0, tp)},
                 {seam, false, Line_segment<2>(Vec2(tp, -hp), Vec2(tp, hp), -hp, hp)},
                 {pn, true, Line_segment<2>(Vec2(0, hp), Vec2(tp, hp), 0, tp)},
                 {seam, true, Line_segment<2>(Vec2(0, -hp), Vec2(0, hp), -hp, hp)}});
  return b;
}

/// A torus around the z axis: one doubly periodic face bounded by two seams (a parallel and a
/// meridian circle) that meet at its only vertex.
inline Brep_3 make_torus(double major_radius, double minor_radius) {
  const Torus t(Frame(), major_radius, minor_radius); // validates the radii
  constexpr double tp = internal::two_pi;
  Brep_3 b;
  const auto v = b.add_vertex(Vec3(major_radius + minor_radius, 0, 0));
  const auto parallel = b.add_edge(
      Circle_arc<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), major_radius + minor_radius), v, v);
  const auto meridian = b.add_edge(
      Circle_arc<3>(Vec3(major_radius, 0, 0), Vec3::UnitX(), Vec3::UnitZ(), minor_radius), v, v);
  const auto f = b.add_face(t);
  b.add_loop(f, {{parallel, false, Line_segment<2>(Vec2(0, 0), Vec2(tp, 0), 0, tp)},
                 {meridian, false, Line_segment<2>(Vec2(tp, 0), Vec2(tp, tp), 0, tp)},
                 {parallel, true, Line_segment<2>(Vec2(0, tp), Vec2(tp, tp), 0, tp)},
                 {meridian, true, Line_segment<2>(Vec2(0, 0), Vec2(0, tp), 0, tp)}});
  return b;
}

/// A wavy bicubic NURBS patch of about 4 x 3 units with non-uniform knots and weights.
inline Nurbs_surface make_wavy_nurbs_surface(double u_max = 1, double v_max = 1) {
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      pts.emplace_back(i, 0.75 * j, 0.35 * std::sin(1.3 * i + 0.4) * std::cos(1.1 * j));
      w.push_back(1.0 + 0.25 * ((i * j) % 3));
    }
  return Nurbs_surface(3, {0, 0, 0, 0, 0.4 * u_max, u_max, u_max, u_max, u_max}, 3,
                       {0, 0, 0, 0, 0.55 * v_max, v_max, v_max, v_max, v_max}, 5, 5, pts, w);
}

/// One face on a whole NURBS patch (clamped knots), bounded by its four iso-curves.
inline Brep_3 make_nurbs_patch(const Nurbs_surface& surface) {
  return internal::make_patch_face(surface, std::nullopt);
}

/// A trimmed NURBS patch: the whole wavy patch with a circular hole, whose trimming curve is a
/// circle in the parameter plane (its 3D edge is that circle's image on the surface).
inline Brep_3 make_trimmed_nurbs_patch_with_hole() {
  return internal::make_patch_face(make_wavy_nurbs_surface(), std::make_pair(Vec2(0.5, 0.45), 0.2));
}

/// The wavy patch with its parametrization stretched `ratio`:1 (|Sv| / |Su| about `ratio`):
/// the distorted free-form parametrization on which the standard ideal point fails.
inline Brep_3 make_stretched_nurbs_patch(double ratio = 500) {
  if (!(ratio >= 1))
    throw std::invalid_argument("make_stretched_nurbs_patch: ratio must be at least 1");
  // The patch spans about 4 units along u and 3 along v: domain lengths a and b with
  // (3 / b) / (4 / a) = ratio.
  const double a = std::sqrt(4 * ratio / 3);
  return internal::make_patch_face(make_wavy_nurbs_surface(a, 1 / a), std::nullopt);
}

/// A closed body of six bicubic Bezier faces on a cube's topology: curved shared edges (cubic
/// curves bulging outwards) and faces bulging further, so that neighbouring faces meet exactly
/// along free-form edges.
inline Brep_3 make_nurbs_body(double size = 1, double bulge = 0.15) {
  internal::Hex_spec s;
  s.corners = internal::box_corners(Vec3::Zero(), Vec3::Constant(size));
  const Vec3 centre = Vec3::Constant(0.5 * size);
  const std::array<Vec3, 8> c = s.corners;
  // The four control points of the edge from corner a to corner b (a < b).
  auto edge_points = [c, centre, bulge, size](int a, int b) {
    const Vec3 out = (0.5 * (c[a] + c[b]) - centre).normalized() * bulge * size;
    return std::array<Vec3, 4>{c[a], c[a] + (c[b] - c[a]) / 3 + out,
                               c[a] + 2 * (c[b] - c[a]) / 3 + out, c[b]};
  };
  s.edge_curve = [edge_points](int a, int b) {
    const auto p = edge_points(a, b);
    return Curve_3(Bezier_curve<3>({p[0], p[1], p[2], p[3]}));
  };
  s.face_surface = [edge_points, c, centre, bulge, size](const std::array<int, 4>& q) {
    // side k runs from corner q[k] to q[k+1]; its control points in that direction.
    auto side = [&](int k) {
      const int a = q[k], b = q[(k + 1) % 4];
      auto p = edge_points(std::min(a, b), std::max(a, b));
      if (a > b)
        std::reverse(p.begin(), p.end());
      return p;
    };
    const auto s0 = side(0), s1 = side(1), s2 = side(2), s3 = side(3);
    std::array<std::array<Vec3, 4>, 4> g; // g[i][j], i along u (q0 -> q1), j along v (q0 -> q3)
    for (int k = 0; k < 4; ++k) {
      g[k][0] = s0[k];
      g[3][k] = s1[k];
      g[3 - k][3] = s2[k];
      g[0][3 - k] = s3[k];
    }
    const Vec3 fc = 0.25 * (c[q[0]] + c[q[1]] + c[q[2]] + c[q[3]]);
    const Vec3 out = (fc - centre).normalized() * bulge * size;
    for (int i = 1; i < 3; ++i)
      for (int j = 1; j < 3; ++j) {
        const double u = i / 3.0, v = j / 3.0;
        // Bilinear blend of the boundary control net (a discrete Coons patch), pushed outwards.
        const Vec3 coons = (1 - v) * g[i][0] + v * g[i][3] + (1 - u) * g[0][j] + u * g[3][j] -
                           ((1 - u) * (1 - v) * g[0][0] + u * (1 - v) * g[3][0] +
                            (1 - u) * v * g[0][3] + u * v * g[3][3]);
        g[i][j] = coons + out;
      }
    std::vector<Vec3> pts;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        pts.push_back(g[i][j]);
    return Surface(Bezier_surface(4, 4, pts));
  };
  s.corner_uv = [](const std::array<int, 4>&) {
    return std::array<Vec2, 4>{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  };
  return internal::make_hexahedron(s);
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
