// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_IO_WRITE_MESH_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_IO_WRITE_MESH_H

// Writes a triangle mesh by file extension: OFF, STL, PLY and OBJ through CGAL's writers; legacy
// VTK, VTK XML (.vtu) and Medit (.mesh) with the B-rep face of every triangle; Gmsh .msh 4.1 with
// one surface entity and one physical group per B-rep face (no library writes that format). The
// file is written beside its target under a temporary name and renamed, so that a failed or
// interrupted write never leaves a partial mesh behind.

#include <CGAL/Advancing_front_surface_mesher/Utility/internal/File_extension.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

template <class Mesh, class FacePatchMap>
struct Indexed_mesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> patch;

  Indexed_mesh(const Mesh& m, FacePatchMap fpm) {
    std::unordered_map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t,
                       boost::hash<typename boost::graph_traits<Mesh>::vertex_descriptor>>
        id;
    const auto vpm = get(CGAL::vertex_point, m);
    for (auto v : vertices(m)) {
      id[v] = points.size();
      const auto& p = get(vpm, v);
      points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    }
    for (auto f : faces(m)) {
      std::array<std::size_t, 3> t{};
      int k = 0;
      for (auto v : CGAL::vertices_around_face(halfedge(f, m), m))
        if (k < 3)
          t[k++] = id[v];
      triangles.push_back(t);
      patch.push_back(std::size_t(get(fpm, f)));
    }
  }
};

template <class IM>
void write_vtk(std::ostream& os, const IM& m) {
  os.precision(17);
  os << "# vtk DataFile Version 3.0\nAdvancing_front_surface_mesher\nASCII\nDATASET POLYDATA\n";
  os << "POINTS " << m.points.size() << " double\n";
  for (const auto& p : m.points)
    os << p[0] << " " << p[1] << " " << p[2] << "\n";
  os << "POLYGONS " << m.triangles.size() << " " << 4 * m.triangles.size() << "\n";
  for (const auto& t : m.triangles)
    os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  os << "CELL_DATA " << m.triangles.size() << "\nSCALARS brep_face int 1\nLOOKUP_TABLE default\n";
  for (std::size_t p : m.patch)
    os << p << "\n";
}

// Gmsh 4.1: B-rep face k is surface entity k + 1 and physical group k + 1 named "face_k".
template <class IM>
void write_msh41(std::ostream& os, const IM& m) {
  os.precision(17);
  std::map<std::size_t, std::vector<std::size_t>> by_patch;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    by_patch[m.patch[t]].push_back(t);
  os << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  os << "$PhysicalNames\n" << by_patch.size() << "\n";
  for (const auto& [p, ts] : by_patch)
    os << "2 " << p + 1 << " \"face_" << p << "\"\n";
  os << "$EndPhysicalNames\n$Entities\n0 0 " << by_patch.size() << " 0\n";
  for (const auto& [p, ts] : by_patch) {
    std::array<double, 3> lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::max()};
    std::array<double, 3> hi{-lo[0], -lo[1], -lo[2]};
    for (std::size_t t : ts)
      for (std::size_t v : m.triangles[t])
        for (int c = 0; c < 3; ++c) {
          lo[c] = std::min(lo[c], m.points[v][c]);
          hi[c] = std::max(hi[c], m.points[v][c]);
        }
    os << p + 1 << " " << lo[0] << " " << lo[1] << " " << lo[2] << " " << hi[0] << " " << hi[1]
       << " " << hi[2] << " 1 " << p + 1 << " 0\n";
  }
  os << "$EndEntities\n";
  // Every node in the block of the first surface: shared nodes belong to one entity only.
  const std::size_t n = m.points.size(), first = by_patch.empty() ? 1 : by_patch.begin()->first + 1;
  os << "$Nodes\n1 " << n << " 1 " << n << "\n2 " << first << " 0 " << n << "\n";
  for (std::size_t i = 0; i < n; ++i)
    os << i + 1 << "\n";
  for (const auto& p : m.points)
    os << p[0] << " " << p[1] << " " << p[2] << "\n";
  os << "$EndNodes\n$Elements\n"
     << by_patch.size() << " " << m.triangles.size() << " 1 " << m.triangles.size() << "\n";
  std::size_t tag = 1;
  for (const auto& [p, ts] : by_patch) {
    os << "2 " << p + 1 << " 2 " << ts.size() << "\n";
    for (std::size_t t : ts)
      os << tag++ << " " << m.triangles[t][0] + 1 << " " << m.triangles[t][1] + 1 << " "
         << m.triangles[t][2] + 1 << "\n";
  }
  os << "$EndElements\n";
}

// Medit: B-rep face k is reference k + 1 of its triangles.
template <class IM>
void write_medit(std::ostream& os, const IM& m) {
  os.precision(17);
  os << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << m.points.size() << "\n";
  for (const auto& p : m.points)
    os << p[0] << " " << p[1] << " " << p[2] << " 0\n";
  os << "Triangles\n" << m.triangles.size() << "\n";
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    os << m.triangles[t][0] + 1 << " " << m.triangles[t][1] + 1 << " " << m.triangles[t][2] + 1
       << " " << m.patch[t] + 1 << "\n";
  os << "End\n";
}

// VTK XML unstructured grid (ASCII), the B-rep face as cell data.
template <class IM>
void write_vtu(std::ostream& os, const IM& m) {
  os.precision(17);
  const std::size_t n = m.triangles.size();
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
     << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << m.points.size() << "\" NumberOfCells=\""
     << n << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
     << "format=\"ascii\">\n";
  for (const auto& p : m.points)
    os << p[0] << " " << p[1] << " " << p[2] << "\n";
  os << "</DataArray>\n</Points>\n<Cells>\n"
     << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : m.triangles)
    os << t[0] << " " << t[1] << " " << t[2] << "\n";
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 1; i <= n; ++i)
    os << 3 * i << "\n";
  os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i)
    os << "5\n";
  os << "</DataArray>\n</Cells>\n<CellData Scalars=\"brep_face\">\n"
     << "<DataArray type=\"Int64\" Name=\"brep_face\" format=\"ascii\">\n";
  for (std::size_t p : m.patch)
    os << p << "\n";
  os << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

inline bool is_own_format(const std::string& ext) {
  return ext == "vtk" || ext == "vtu" || ext == "msh" || ext == "mesh";
}

} // namespace internal

/// The formats `write_mesh()` knows, by extension.
inline bool is_supported_mesh_format(const std::string& path) {
  const std::string e = internal::extension_of(path);
  return e == "off" || e == "stl" || e == "ply" || e == "obj" || internal::is_own_format(e);
}

/// Writes `mesh` to `path` (format by extension). `face_patch_map` gives each triangle's B-rep
/// face, kept by the VTK and Gmsh writers. Throws `std::runtime_error` naming the file and the
/// reason; the target is never left half-written.
template <class Mesh, class FacePatchMap>
void write_mesh(const std::string& path, const Mesh& mesh, FacePatchMap face_patch_map) {
  const std::string ext = internal::extension_of(path);
  if (!is_supported_mesh_format(path))
    throw std::runtime_error(path + ": unknown mesh format '." + ext +
                             "' (use .msh, .vtk, .vtu, .mesh, .off, .stl, .obj or .ply)");
  const std::string tmp = path + ".part";
  bool ok = false;
  if (internal::is_own_format(ext)) {
    std::ofstream os(tmp);
    if (os) {
      const internal::Indexed_mesh<Mesh, FacePatchMap> im(mesh, face_patch_map);
      if (ext == "vtk")
        internal::write_vtk(os, im);
      else if (ext == "vtu")
        internal::write_vtu(os, im);
      else if (ext == "mesh")
        internal::write_medit(os, im);
      else
        internal::write_msh41(os, im);
      os.close();
      ok = bool(os);
    }
  } else {
    // CGAL picks the writer from the extension, so the temporary keeps it.
    const std::string tmp_ext = path + ".part." + ext;
    ok = CGAL::IO::write_polygon_mesh(tmp_ext, mesh, CGAL::parameters::stream_precision(17));
    if (ok && std::rename(tmp_ext.c_str(), tmp.c_str()) != 0)
      ok = false;
    if (!ok)
      std::remove(tmp_ext.c_str());
  }
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write the mesh (is the directory writable?)");
  }
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
