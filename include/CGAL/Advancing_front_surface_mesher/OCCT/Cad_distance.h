// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_CAD_DISTANCE_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_CAD_DISTANCE_H

// CGAL before OpenCASCADE: OpenCASCADE's `Handle` macro breaks CGAL headers included after it.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Poly_Triangulation.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// How far a triangle mesh lies from the B-rep it approximates, measured at its vertices (zero
/// for a mesher whose nodes are on the surfaces) and at its triangles' centroids (the chordal
/// error). Distances are in the shape's units.
struct Cad_distance {
  std::size_t vertex_samples = 0, centroid_samples = 0;
  double vertex_max = 0, centroid_max = 0;
  double max = 0, mean = 0, rms = 0; ///< over all samples
  /// Samples whose nearest point lies on a face's boundary (measured to the face as a shape).
  std::size_t boundary_samples = 0;
};

struct Cad_distance_options {
  /// Deflection of the reference tessellation that finds each sample's face and starting
  /// parameters, relative to the bounding-box diagonal.
  double relative_deflection = 2e-4;
  /// At most this many vertices and this many centroids (every k-th), 0 for all of them.
  std::size_t max_samples_each = 0;
};

/// The faces of a shape as a fine tessellation, built once to measure any number of meshes:
/// each triangle remembers its face and the parameters of its corners, so that a sample's
/// nearest reference point gives its face and seeds the projection. It replaces the shape's
/// own triangulation (OpenCASCADE keeps it in the shared TShape).
class Cad_reference {
  using K = CGAL::Simple_cartesian<double>;
  using Triangles = std::vector<K::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

public:
  Cad_reference(const TopoDS_Shape& shape, double relative_deflection) {
    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
    if (!box.IsVoid())
      box.Get(x0, y0, z0, x1, y1, z1);
    const double diagonal =
        std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
    m_deflection = std::max(relative_deflection * diagonal, 1e-12);
    BRepTools::Clean(shape);
    BRepMesh_IncrementalMesh(shape, m_deflection, false, 0.1, false);
    TopExp::MapShapes(shape, TopAbs_FACE, m_faces);
    m_surfaces.resize(std::size_t(m_faces.Extent()));
    m_classifiers.resize(m_surfaces.size());
    for (int i = 1; i <= m_faces.Extent(); ++i)
      add_face(i - 1);
    m_tree.insert(m_triangles.begin(), m_triangles.end());
    m_tree.accelerate_distance_queries();
  }

  bool empty() const { return m_triangles.empty(); }

  double distance(const std::array<double, 3>& x, bool& on_boundary) {
    const K::Point_3 q(x[0], x[1], x[2]);
    const auto hit = m_tree.closest_point_and_primitive(q);
    const std::size_t t = std::size_t(hit.second - m_triangles.cbegin());
    const double tessellated = std::sqrt(CGAL::squared_distance(q, hit.first));
    const std::size_t f = m_face_of[t];
    const gp_Pnt2d seed = seed_parameters(t, hit.first);
    const gp_Pnt p(x[0], x[1], x[2]);
    const gp_Pnt2d uv = surface(f).NextValueOfUV(seed, p, 1e-9 * m_deflection, m_deflection);
    on_boundary = false;
    const TopAbs_State state = classifier(f).Perform(uv);
    if (state == TopAbs_IN || state == TopAbs_ON) {
      const double d = p.Distance(surface(f).Value(uv));
      // A projection that slid to another branch of the surface is not the nearest point.
      if (d <= tessellated + 2 * m_deflection)
        return d;
    }
    on_boundary = true;
    BRepExtrema_DistShapeShape e(BRepBuilderAPI_MakeVertex(p).Vertex(),
                                 TopoDS::Face(m_faces(int(f) + 1)));
    return e.IsDone() && e.NbSolution() > 0 ? std::min(e.Value(), tessellated) : tessellated;
  }

private:
  void add_face(int i) {
    const TopoDS_Face& face = TopoDS::Face(m_faces(i + 1));
    TopLoc_Location location;
    const Handle(Poly_Triangulation) tr = BRep_Tool::Triangulation(face, location);
    if (tr.IsNull() || !tr->HasUVNodes())
      return;
    const gp_Trsf to_world = location.Transformation();
    for (int k = 1; k <= tr->NbTriangles(); ++k) {
      int a = 0, b = 0, c = 0;
      tr->Triangle(k).Get(a, b, c);
      std::array<K::Point_3, 3> corner;
      std::array<gp_Pnt2d, 3> uv;
      const int n[3] = {a, b, c};
      for (int j = 0; j < 3; ++j) {
        const gp_Pnt p = tr->Node(n[j]).Transformed(to_world);
        corner[std::size_t(j)] = K::Point_3(p.X(), p.Y(), p.Z());
        uv[std::size_t(j)] = tr->UVNode(n[j]);
      }
      if (CGAL::collinear(corner[0], corner[1], corner[2]))
        continue;
      m_triangles.emplace_back(corner[0], corner[1], corner[2]);
      m_face_of.push_back(std::size_t(i));
      m_uv.push_back(uv);
    }
  }

  // Barycentric coordinates of the nearest point carried to the corners' parameters.
  gp_Pnt2d seed_parameters(std::size_t t, const K::Point_3& x) const {
    const K::Triangle_3& tri = m_triangles[t];
    const K::Vector_3 e0 = tri[1] - tri[0], e1 = tri[2] - tri[0], w = x - tri[0];
    const double d00 = e0 * e0, d01 = e0 * e1, d11 = e1 * e1, d20 = w * e0, d21 = w * e1;
    const double den = d00 * d11 - d01 * d01;
    const double b1 = den > 0 ? (d11 * d20 - d01 * d21) / den : 0;
    const double b2 = den > 0 ? (d00 * d21 - d01 * d20) / den : 0;
    const auto& uv = m_uv[t];
    return gp_Pnt2d(uv[0].X() + b1 * (uv[1].X() - uv[0].X()) + b2 * (uv[2].X() - uv[0].X()),
                    uv[0].Y() + b1 * (uv[1].Y() - uv[0].Y()) + b2 * (uv[2].Y() - uv[0].Y()));
  }

  // Built on first use: most samples of a mesh touch few of a big model's faces at a time.
  ShapeAnalysis_Surface& surface(std::size_t f) {
    if (!m_surfaces[f])
      m_surfaces[f] = std::make_unique<ShapeAnalysis_Surface>(
          BRep_Tool::Surface(TopoDS::Face(m_faces(int(f) + 1))));
    return *m_surfaces[f];
  }

  BRepTopAdaptor_FClass2d& classifier(std::size_t f) {
    if (!m_classifiers[f])
      m_classifiers[f] =
          std::make_unique<BRepTopAdaptor_FClass2d>(TopoDS::Face(m_faces(int(f) + 1)), 1e-7);
    return *m_classifiers[f];
  }

  double m_deflection = 0;
  TopTools_IndexedMapOfShape m_faces;
  Triangles m_triangles;
  std::vector<std::size_t> m_face_of;
  std::vector<std::array<gp_Pnt2d, 3>> m_uv;
  Tree m_tree;
  std::vector<std::unique_ptr<ShapeAnalysis_Surface>> m_surfaces;
  std::vector<std::unique_ptr<BRepTopAdaptor_FClass2d>> m_classifiers;
};

/// Measures the distance of the mesh (`points`, `triangles`) to the faces of the reference's
/// shape: exact on
/// the surfaces (Newton projection from the nearest point of a fine tessellation, kept when it
/// falls inside the trimmed face, else the distance to the face as a shape). Throws
/// `std::runtime_error` when the shape has no face that can be tessellated.
inline Cad_distance cad_distance(Cad_reference& reference,
                                 const std::vector<std::array<double, 3>>& points,
                                 const std::vector<std::array<std::size_t, 3>>& triangles,
                                 const Cad_distance_options& options = {}) {
  if (reference.empty())
    throw std::runtime_error("the CAD model has no face that OpenCASCADE can tessellate");
  Cad_distance r;
  double sum = 0, sum2 = 0;
  const auto stride = [&](std::size_t n) {
    const std::size_t m = options.max_samples_each;
    return m == 0 || n <= m ? std::size_t(1) : (n + m - 1) / m;
  };
  const auto measure = [&](const std::array<double, 3>& x, double& max, std::size_t& count) {
    bool on_boundary = false;
    const double d = reference.distance(x, on_boundary);
    r.boundary_samples += on_boundary;
    max = std::max(max, d);
    sum += d;
    sum2 += d * d;
    ++count;
  };
  // Only vertices that a triangle uses: a writer's unused nodes are not part of the surface.
  std::vector<char> used(points.size(), 0);
  for (const auto& t : triangles)
    for (std::size_t v : t)
      used[v] = 1;
  for (std::size_t i = 0, k = stride(points.size()); i < points.size(); i += k)
    if (used[i])
      measure(points[i], r.vertex_max, r.vertex_samples);
  for (std::size_t i = 0, k = stride(triangles.size()); i < triangles.size(); i += k) {
    const auto& t = triangles[i];
    std::array<double, 3> c;
    for (int d = 0; d < 3; ++d)
      c[std::size_t(d)] = (points[t[0]][std::size_t(d)] + points[t[1]][std::size_t(d)] +
                           points[t[2]][std::size_t(d)]) /
                          3;
    measure(c, r.centroid_max, r.centroid_samples);
  }
  const double n = double(r.vertex_samples + r.centroid_samples);
  r.max = std::max(r.vertex_max, r.centroid_max);
  r.mean = n > 0 ? sum / n : 0;
  r.rms = n > 0 ? std::sqrt(sum2 / n) : 0;
  return r;
}

/// The same with a reference built for this one mesh (`options.relative_deflection`).
inline Cad_distance cad_distance(const TopoDS_Shape& shape,
                                 const std::vector<std::array<double, 3>>& points,
                                 const std::vector<std::array<std::size_t, 3>>& triangles,
                                 const Cad_distance_options& options = {}) {
  Cad_reference reference(shape, options.relative_deflection);
  return cad_distance(reference, points, triangles, options);
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_CAD_DISTANCE_H
