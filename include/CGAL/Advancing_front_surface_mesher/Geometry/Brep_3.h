// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_BREP_3_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_GEOMETRY_BREP_3_H

#include <CGAL/Advancing_front_surface_mesher/Brep_index.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Curve.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Surface.h>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A boundary representation built from native curves and surfaces.
///
/// Conventions (the same for every model of `BrepMeshingTraits_3`):
/// - an edge has a parameter range [t_min, t_max], runs from its source vertex (at t_min) to its
///   target vertex (at t_max), and has a 3D curve unless it is degenerate (a pole);
/// - a coedge is one use of an edge by a face: it carries the edge's parameter curve on that
///   face, parametrized by the edge's own parameter t ("same parameter"), and says whether the
///   loop runs along the edge (t increasing) or against it;
/// - a face's first loop is its outer loop; in the parameter plane of the surface (u to the
///   right, v up) every loop leaves the face on its left: the outer loop is counter-clockwise,
///   inner loops clockwise, whatever the face's orientation;
/// - a face is `reversed` when its outward normal is -(Su x Sv) rather than Su x Sv;
/// - a seam edge is used twice by one face, once in each direction, with two parameter curves.
class Brep_3 {
public:
  using Vertex_index = Brep_vertex_index;
  using Edge_index = Brep_edge_index;
  using Coedge_index = Brep_coedge_index;
  using Face_index = Brep_face_index;

  /// OpenCASCADE's Precision::Confusion(), the usual tolerance of exact CAD geometry.
  static constexpr double default_tolerance = 1e-7;

  struct Vertex {
    Vec3 point;
    double tolerance;
  };
  struct Edge {
    std::optional<Curve_3> curve; // empty for a degenerate edge
    Interval range;
    Vertex_index source, target;
    double tolerance;
    std::vector<Coedge_index> coedges;
  };
  struct Coedge {
    Edge_index edge;
    bool reversed;
    Curve_2 parameter_curve;
    Face_index face;
    std::size_t loop;
  };
  struct Face {
    std::shared_ptr<const Surface> surface;
    bool reversed;
    double tolerance;
    std::vector<std::vector<Coedge_index>> loops; // the first is the outer loop
    Parameter_box parameter_box;                  // of the loops' parameter curves
  };
  /// One entry of a loop given to add_loop().
  struct Loop_item {
    Edge_index edge;
    bool reversed;
    Curve_2 parameter_curve;
  };

  Vertex_index add_vertex(const Vec3& p, double tolerance = default_tolerance) {
    if (!p.allFinite())
      throw std::invalid_argument("vertex " + std::to_string(m_vertices.size()) +
                                  ": coordinates are not finite");
    m_vertices.push_back({p, tolerance});
    return Vertex_index(m_vertices.size() - 1);
  }

  /// An edge on the part `range` of `curve` (its whole domain when omitted).
  Edge_index add_edge(Curve_3 curve, Vertex_index source, Vertex_index target,
                      std::optional<Interval> range = std::nullopt,
                      double tolerance = default_tolerance) {
    check(source, "edge source");
    check(target, "edge target");
    const Interval dom = Advancing_front_surface_mesher::domain(curve);
    const Interval r = range ? *range : dom;
    const double slack = 1e-12 * (1 + std::abs(dom.min) + std::abs(dom.max));
    if (!(r.max > r.min) || r.min < dom.min - slack || r.max > dom.max + slack)
      throw std::invalid_argument("edge " + std::to_string(m_edges.size()) +
                                  ": parameter range is empty or outside its curve's domain");
    m_edges.push_back({std::move(curve), r, source, target, tolerance, {}});
    return Edge_index(m_edges.size() - 1);
  }

  /// A degenerate edge: a pole or collapsed side, a point in 3D but a curve in parameter space.
  Edge_index add_degenerate_edge(Vertex_index vertex, Interval range,
                                 double tolerance = default_tolerance) {
    return add_degenerate_edge(vertex, vertex, range, tolerance);
  }
  /// The same between two vertices at one point (CAD writers give a pole a vertex per edge
  /// that reaches it).
  Edge_index add_degenerate_edge(Vertex_index source, Vertex_index target, Interval range,
                                 double tolerance = default_tolerance) {
    check(source, "degenerate edge vertex");
    check(target, "degenerate edge vertex");
    if (!(range.max > range.min))
      throw std::invalid_argument("degenerate edge " + std::to_string(m_edges.size()) +
                                  ": parameter range is empty");
    m_edges.push_back({std::nullopt, range, source, target, tolerance, {}});
    return Edge_index(m_edges.size() - 1);
  }

  Face_index add_face(std::shared_ptr<const Surface> surface, bool reversed = false,
                      double tolerance = default_tolerance) {
    if (!surface)
      throw std::invalid_argument("face " + std::to_string(m_faces.size()) + ": no surface");
    constexpr double inf = std::numeric_limits<double>::infinity();
    m_faces.push_back({std::move(surface), reversed, tolerance, {}, {{inf, -inf}, {inf, -inf}}});
    return Face_index(m_faces.size() - 1);
  }
  Face_index add_face(Surface surface, bool reversed = false,
                      double tolerance = default_tolerance) {
    return add_face(std::make_shared<const Surface>(std::move(surface)), reversed, tolerance);
  }

  /// Appends a loop to a face (the first one added is the outer loop). Geometric consistency
  /// is not checked here but by validate_brep(), which reports every problem at once.
  std::size_t add_loop(Face_index f, std::vector<Loop_item> items) {
    check(f, "loop face");
    if (items.empty())
      throw std::invalid_argument("face " + std::to_string(f.id()) + ": empty loop");
    Face& face = m_faces[f.id()];
    const std::size_t loop = face.loops.size();
    std::vector<Coedge_index> ids;
    for (Loop_item& it : items) {
      check(it.edge, "loop edge");
      const Coedge_index c(m_coedges.size());
      m_coedges.push_back({it.edge, it.reversed, std::move(it.parameter_curve), f, loop});
      m_edges[it.edge.id()].coedges.push_back(c);
      ids.push_back(c);
      extend_parameter_box(face, m_coedges.back());
    }
    face.loops.push_back(std::move(ids));
    return loop;
  }

  std::size_t number_of_vertices() const { return m_vertices.size(); }
  std::size_t number_of_edges() const { return m_edges.size(); }
  std::size_t number_of_coedges() const { return m_coedges.size(); }
  std::size_t number_of_faces() const { return m_faces.size(); }

  const Vertex& vertex(Vertex_index v) const { return m_vertices.at(v.id()); }
  const Edge& edge(Edge_index e) const { return m_edges.at(e.id()); }
  const Coedge& coedge(Coedge_index c) const { return m_coedges.at(c.id()); }
  const Face& face(Face_index f) const { return m_faces.at(f.id()); }

private:
  template <class Tag>
  void check(Brep_index<Tag> i, const char* what) const {
    std::size_t n = 0;
    if constexpr (std::is_same_v<Tag, internal::Vertex_tag>)
      n = m_vertices.size();
    else if constexpr (std::is_same_v<Tag, internal::Edge_tag>)
      n = m_edges.size();
    else
      n = m_faces.size();
    if (i.id() >= n)
      throw std::out_of_range(std::string(what) + ": no entity with index " +
                              std::to_string(i.id()));
  }

  // The box is sampled, not bounded exactly: it tells the parameter region of a face, for
  // scaling and searching, not a containment test.
  void extend_parameter_box(Face& face, const Coedge& c) const {
    const Interval r = m_edges[c.edge.id()].range;
    Parameter_box& b = face.parameter_box;
    for (int k = 0; k <= 64; ++k) {
      const Vec2 uv =
          Advancing_front_surface_mesher::point(c.parameter_curve, r.min + r.length() * k / 64);
      b.u.min = std::min(b.u.min, uv.x());
      b.u.max = std::max(b.u.max, uv.x());
      b.v.min = std::min(b.v.min, uv.y());
      b.v.max = std::max(b.v.max, uv.y());
    }
  }

  std::vector<Vertex> m_vertices;
  std::vector<Edge> m_edges;
  std::vector<Coedge> m_coedges;
  std::vector<Face> m_faces;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
