// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Shapes narrower than a target length where a front closes in a strip: a plane strip, a thin
// annulus, a fillet of small radius between two planes.

#ifndef CGAL_AFSM_TEST_THIN_SHAPES_H
#define CGAL_AFSM_TEST_THIN_SHAPES_H

#include <CGAL/Advancing_front_surface_mesher/Geometry/Brep_3.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Circle_arc.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Cylinder.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Line_segment.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Nurbs_curve.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Nurbs_surface.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Plane.h>

#include <array>
#include <cmath>
#include <vector>

namespace afsm_test {

namespace AFSM = CGAL::Advancing_front_surface_mesher;

/// The rectangle [0, a] x [0, b] of the plane z = 0: one face, four line edges.
inline AFSM::Brep_3 make_rectangle(double a, double b) {
  using AFSM::Vec2;
  using AFSM::Vec3;
  AFSM::Brep_3 r;
  const std::array<Vec3, 4> c{Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(a, b, 0), Vec3(0, b, 0)};
  std::array<AFSM::Brep_3::Vertex_index, 4> v;
  for (int k = 0; k < 4; ++k)
    v[k] = r.add_vertex(c[k]);
  const auto f = r.add_face(AFSM::Plane(AFSM::Frame(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX())));
  std::vector<AFSM::Brep_3::Loop_item> loop;
  for (int k = 0; k < 4; ++k) {
    const Vec3 &p = c[k], &q = c[(k + 1) % 4];
    const auto e = r.add_edge(AFSM::Line_segment<3>(p, q), v[k], v[(k + 1) % 4]);
    loop.push_back({e, false, AFSM::Line_segment<2>(Vec2(p.x(), p.y()), Vec2(q.x(), q.y()))});
  }
  r.add_loop(f, loop);
  return r;
}

/// The polygon through `corners` (counter-clockwise) in the plane z = 0: one face, line edges.
inline AFSM::Brep_3 make_polygon(const std::vector<AFSM::Vec2>& corners) {
  using AFSM::Vec2;
  using AFSM::Vec3;
  AFSM::Brep_3 r;
  std::vector<AFSM::Brep_3::Vertex_index> v;
  for (const Vec2& c : corners)
    v.push_back(r.add_vertex(Vec3(c.x(), c.y(), 0)));
  const auto f = r.add_face(AFSM::Plane(AFSM::Frame(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX())));
  std::vector<AFSM::Brep_3::Loop_item> loop;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vec2 &p = corners[k], &q = corners[(k + 1) % corners.size()];
    const auto e = r.add_edge(AFSM::Line_segment<3>(Vec3(p.x(), p.y(), 0), Vec3(q.x(), q.y(), 0)),
                              v[k], v[(k + 1) % corners.size()]);
    loop.push_back({e, false, AFSM::Line_segment<2>(p, q)});
  }
  r.add_loop(f, loop);
  return r;
}

/// A lens `length` long and `width` wide in the plane z = 0: two circular arcs from (0, 0) to
/// (length, 0), one bulging down, one up, meeting at two sharp tips. Each side is one edge from
/// tip to tip, so the two sides form a wedge at both ends.
inline AFSM::Brep_3 make_lens(double length, double width) {
  using AFSM::Vec2;
  using AFSM::Vec3;
  constexpr double quarter = AFSM::internal::two_pi / 4;
  const double s = width / 2, half = length / 2;
  const double radius = (half * half + s * s) / (2 * s), phi = std::asin(half / radius);
  AFSM::Brep_3 r;
  const auto a = r.add_vertex(Vec3(0, 0, 0)), b = r.add_vertex(Vec3(length, 0, 0));
  const auto f = r.add_face(AFSM::Plane(AFSM::Frame(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX())));
  // The lower arc runs from (0, 0) to (length, 0) around a centre above it, the upper one back.
  const Vec2 below(half, radius - s), above(half, s - radius);
  const auto lower =
      r.add_edge(AFSM::Circle_arc<3>(Vec3(below.x(), below.y(), 0), Vec3::UnitX(), Vec3::UnitY(),
                                     radius, -quarter - phi, -quarter + phi),
                 a, b);
  const auto upper =
      r.add_edge(AFSM::Circle_arc<3>(Vec3(above.x(), above.y(), 0), Vec3::UnitX(), Vec3::UnitY(),
                                     radius, quarter - phi, quarter + phi),
                 b, a);
  r.add_loop(
      f,
      {{lower, false,
        AFSM::Circle_arc<2>(below, Vec2(1, 0), Vec2(0, 1), radius, -quarter - phi, -quarter + phi)},
       {upper, false,
        AFSM::Circle_arc<2>(above, Vec2(1, 0), Vec2(0, 1), radius, quarter - phi, quarter + phi)}});
  return r;
}

/// The ring between radii `inner` and `outer` around the origin in the plane z = 0.
inline AFSM::Brep_3 make_annulus(double inner, double outer) {
  using AFSM::Vec2;
  using AFSM::Vec3;
  AFSM::Brep_3 r;
  const auto f = r.add_face(AFSM::Plane(AFSM::Frame(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX())));
  for (double radius : {outer, inner}) {
    const auto v = r.add_vertex(Vec3(radius, 0, 0));
    const auto e =
        r.add_edge(AFSM::Circle_arc<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), radius), v, v);
    // The inner loop runs clockwise: the face lies on its left.
    r.add_loop(
        f, {{e, radius == inner, AFSM::Circle_arc<2>(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), radius)}});
  }
  return r;
}

/// Two planes joined by a quarter cylinder of `radius` (a rounded edge), all `depth` long along
/// z: the plane x = radius for y in [-side, 0], the arc, the plane y = radius for x in
/// [-side, 0]. An open shell of three faces, oriented outwards from the cylinder's axis.
inline AFSM::Brep_3 make_fillet(double radius, double side, double depth) {
  using AFSM::Vec2;
  using AFSM::Vec3;
  using Line2 = AFSM::Line_segment<2>;
  using Line3 = AFSM::Line_segment<3>;
  constexpr double quarter = AFSM::internal::two_pi / 4;
  AFSM::Brep_3 b;
  const Vec3 z(0, 0, depth);
  const Vec3 a0(radius, 0, 0), b0(0, radius, 0), pa(radius, -side, 0), pb(-side, radius, 0);
  const auto va0 = b.add_vertex(a0), va1 = b.add_vertex(a0 + z);
  const auto vb0 = b.add_vertex(b0), vb1 = b.add_vertex(b0 + z);
  const auto vpa0 = b.add_vertex(pa), vpa1 = b.add_vertex(pa + z);
  const auto vpb0 = b.add_vertex(pb), vpb1 = b.add_vertex(pb + z);
  // The cylinder's edges: its two lines (shared with the planes) and two quarter circles.
  const auto ea = b.add_edge(Line3(a0, a0 + z, 0, depth), va0, va1);
  const auto eb = b.add_edge(Line3(b0, b0 + z, 0, depth), vb0, vb1);
  const auto arc0 =
      b.add_edge(AFSM::Circle_arc<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), radius), va0, vb0,
                 AFSM::Interval{0, quarter});
  const auto arc1 = b.add_edge(AFSM::Circle_arc<3>(z, Vec3::UnitX(), Vec3::UnitY(), radius), va1,
                               vb1, AFSM::Interval{0, quarter});
  const auto cyl =
      b.add_face(AFSM::Cylinder(AFSM::Frame(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX()), radius));
  b.add_loop(cyl, {{arc0, false, Line2(Vec2(0, 0), Vec2(quarter, 0), 0, quarter)},
                   {eb, false, Line2(Vec2(quarter, 0), Vec2(quarter, depth), 0, depth)},
                   {arc1, true, Line2(Vec2(0, depth), Vec2(quarter, depth), 0, quarter)},
                   {ea, true, Line2(Vec2(0, 0), Vec2(0, depth), 0, depth)}});
  // Plane x = radius: u = z, v = -y, normal +x.
  const auto top_a = b.add_edge(Line3(a0 + z, pa + z), va1, vpa1);
  const auto end_a = b.add_edge(Line3(pa + z, pa), vpa1, vpa0);
  const auto bottom_a = b.add_edge(Line3(pa, a0), vpa0, va0);
  const auto fa = b.add_face(AFSM::Plane(AFSM::Frame(a0, Vec3::UnitX(), Vec3::UnitZ())));
  b.add_loop(fa, {{ea, false, Line2(Vec2(0, 0), Vec2(depth, 0), 0, depth)},
                  {top_a, false, Line2(Vec2(depth, 0), Vec2(depth, side))},
                  {end_a, false, Line2(Vec2(depth, side), Vec2(0, side))},
                  {bottom_a, false, Line2(Vec2(0, side), Vec2(0, 0))}});
  // Plane y = radius: u = -x, v = z, normal +y.
  const auto bottom_b = b.add_edge(Line3(b0, pb), vb0, vpb0);
  const auto end_b = b.add_edge(Line3(pb, pb + z), vpb0, vpb1);
  const auto top_b = b.add_edge(Line3(pb + z, b0 + z), vpb1, vb1);
  const auto fb = b.add_face(AFSM::Plane(AFSM::Frame(b0, Vec3::UnitY(), -Vec3::UnitX())));
  b.add_loop(fb, {{bottom_b, false, Line2(Vec2(0, 0), Vec2(side, 0))},
                  {end_b, false, Line2(Vec2(side, 0), Vec2(side, depth))},
                  {top_b, false, Line2(Vec2(side, depth), Vec2(0, depth))},
                  {eb, true, Line2(Vec2(0, 0), Vec2(0, depth), 0, depth)}});
  return b;
}

/// A unit square sheet z = f(x), y in [0, 1], one B-spline face whose profile slopes gently
/// down towards its border x = 1, turns sharply at the bottom of a groove `width` wide and
/// `depth` deep, and rises steeply to the border (as a surface fitted to a terrain overshoots at
/// its border): concave there with a radius of about width / 2, mildly convex elsewhere.
inline AFSM::Brep_3 make_grooved_sheet(double width, double depth) {
  using AFSM::Vec2;
  using AFSM::Vec3;
  const std::vector<Vec2> profile{
      {0, 0}, {0.5, 0}, {1 - width, -depth}, {1 - 0.5 * width, -depth}, {1, 0}};
  // Knots at the control points' averages: the parameter runs nearly as x.
  std::vector<double> knots{0, 0, 0};
  for (std::size_t j = 1; j + 2 < profile.size(); ++j)
    knots.push_back(0.5 * (profile[j].x() + profile[j + 1].x()));
  knots.insert(knots.end(), {1, 1, 1});
  std::vector<Vec3> points, row0, row1;
  for (const Vec2& p : profile) {
    row0.emplace_back(p.x(), 0, p.y());
    row1.emplace_back(p.x(), 1, p.y());
    points.insert(points.end(), {row0.back(), row1.back()});
  }
  AFSM::Brep_3 b;
  const auto v00 = b.add_vertex(row0.front()), v10 = b.add_vertex(row0.back()),
             v11 = b.add_vertex(row1.back()), v01 = b.add_vertex(row1.front());
  const auto bottom = b.add_edge(AFSM::Nurbs_curve<3>(2, knots, row0), v00, v10);
  const auto right = b.add_edge(AFSM::Line_segment<3>(row0.back(), row1.back()), v10, v11);
  const auto top = b.add_edge(AFSM::Nurbs_curve<3>(2, knots, row1), v01, v11);
  const auto left = b.add_edge(AFSM::Line_segment<3>(row1.front(), row0.front()), v01, v00);
  const auto f =
      b.add_face(AFSM::Nurbs_surface(2, knots, 1, {0, 0, 1, 1}, profile.size(), 2, points));
  using Line2 = AFSM::Line_segment<2>;
  b.add_loop(f, {{bottom, false, Line2(Vec2(0, 0), Vec2(1, 0))},
                 {right, false, Line2(Vec2(1, 0), Vec2(1, 1))},
                 {top, true, Line2(Vec2(0, 1), Vec2(1, 1))},
                 {left, false, Line2(Vec2(0, 1), Vec2(0, 0))}});
  return b;
}

} // namespace afsm_test

#endif
