// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_IO_WRITE_BACKGROUND_VTK_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_IO_WRITE_BACKGROUND_VTK_H

// Raster boxes and the leaves of a Cartesian background as legacy VTK unstructured grids of
// voxels, for viewing in ParaView: a box carries its sample length, a leaf its level and the
// sizes at its corners (point data, so that ParaView interpolates them as the queries do).

#include <CGAL/Bbox_3.h>

#include <array>
#include <cstddef>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

namespace internal {

// VTK_VOXEL corner order is x fastest, then y, then z: the octree's own order.
inline void write_voxel_points(std::ostream& os, const std::vector<CGAL::Bbox_3>& boxes) {
  os << "POINTS " << 8 * boxes.size() << " double\n";
  for (const CGAL::Bbox_3& b : boxes)
    for (int v = 0; v < 8; ++v)
      os << ((v & 1) ? b.xmax() : b.xmin()) << ' ' << ((v >> 1 & 1) ? b.ymax() : b.ymin()) << ' '
         << ((v >> 2 & 1) ? b.zmax() : b.zmin()) << '\n';
  os << "CELLS " << boxes.size() << ' ' << 9 * boxes.size() << '\n';
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    os << 8;
    for (std::size_t v = 0; v < 8; ++v)
      os << ' ' << 8 * i + v;
    os << '\n';
  }
  os << "CELL_TYPES " << boxes.size() << '\n';
  for (std::size_t i = 0; i < boxes.size(); ++i)
    os << "11\n";
}

inline void write_vtk_header(std::ostream& os, const char* title) {
  os.precision(17);
  os << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET UNSTRUCTURED_GRID\n";
}

} // namespace internal

/// Boxes with their lengths (`Raster_box`, or anything with `.box` and `.length`).
template <class Boxes>
void write_raster_boxes_vtk(std::ostream& os, const Boxes& boxes) {
  internal::write_vtk_header(os, "raster boxes");
  std::vector<CGAL::Bbox_3> b;
  for (const auto& x : boxes)
    b.push_back(x.box);
  internal::write_voxel_points(os, b);
  os << "CELL_DATA " << b.size() << "\nSCALARS sample_length double 1\nLOOKUP_TABLE default\n";
  for (const auto& x : boxes)
    os << x.length << '\n';
}

/// The leaves of a Cartesian background mesh (any class with `for_each_leaf(f(box, level,
/// sizes[8]))`).
template <class Background>
void write_background_cells_vtk(std::ostream& os, const Background& bg) {
  std::vector<CGAL::Bbox_3> boxes;
  std::vector<int> levels;
  std::vector<std::array<double, 8>> sizes;
  bg.for_each_leaf([&](const CGAL::Bbox_3& b, int level, const std::array<double, 8>& s) {
    boxes.push_back(b);
    levels.push_back(level);
    sizes.push_back(s);
  });
  internal::write_vtk_header(os, "Cartesian background mesh");
  internal::write_voxel_points(os, boxes);
  os << "CELL_DATA " << boxes.size() << "\nSCALARS level int 1\nLOOKUP_TABLE default\n";
  for (int l : levels)
    os << l << '\n';
  os << "POINT_DATA " << 8 * boxes.size() << "\nSCALARS size double 1\nLOOKUP_TABLE default\n";
  for (const auto& s : sizes)
    for (double x : s)
      os << x << '\n';
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
