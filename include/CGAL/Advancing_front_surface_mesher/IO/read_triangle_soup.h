// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_IO_READ_TRIANGLE_SOUP_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_IO_READ_TRIANGLE_SOUP_H

// Any mesher's surface mesh as points and triangles, so that one piece of code grades them all:
// Gmsh's .msh (ASCII 2.2 and 4.1: triangles, quadrangles split in two, the second-order ones by
// their corners, other elements skipped) by its own reader, the formats CGAL reads (.off, .obj,
// .ply, .stl, ...) by CGAL, polygons split into fans. Exactly coincident points are merged
// unless asked otherwise (STL repeats them per triangle).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <array>
#include <cstddef>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

struct Triangle_soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::size_t split_polygons = 0; ///< polygons of more than three corners split into triangles
};

namespace internal {

// Corners of a Gmsh element type that make its surface triangles (0: not a surface element).
inline int msh_surface_corners(int type) {
  switch (type) {
  case 2:  // triangle
  case 9:  // 6-node triangle
  case 21: // 10-node triangle
    return 3;
  case 3:  // quadrangle
  case 10: // 9-node quadrangle
  case 16: // 8-node quadrangle
    return 4;
  default:
    return 0;
  }
}

class Msh_reader {
public:
  Msh_reader(std::istream& in, std::string path) : m_in(in), m_path(std::move(path)) {}

  Triangle_soup read() {
    std::string line;
    while (next(line)) {
      if (line == "$MeshFormat")
        format();
      else if (line == "$Nodes")
        m_v4 ? nodes4() : nodes2();
      else if (line == "$Elements")
        m_v4 ? elements4() : elements2();
    }
    if (!m_format_seen)
      fail("no $MeshFormat section: not a Gmsh mesh");
    return std::move(m_soup);
  }

private:
  bool next(std::string& line) {
    if (!std::getline(m_in, line))
      return false;
    ++m_line;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    return true;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(m_path + ":" + std::to_string(m_line) + ": " + why);
  }
  std::istringstream fields() {
    std::string line;
    if (!next(line))
      fail("the file ends inside a section");
    return std::istringstream(line);
  }

  void format() {
    std::istringstream f = fields();
    double version = 0;
    int binary = -1;
    if (!(f >> version >> binary))
      fail("unreadable $MeshFormat line");
    if (binary != 0)
      fail("binary .msh is not read: write it as ASCII (gmsh -format msh41 or -save_all ASCII)");
    if (!(version >= 2 && version < 3) && !(version >= 4.1 && version < 5))
      fail("MSH version " + std::to_string(version) + " is not read (2.2 and 4.1 are)");
    m_v4 = version >= 4;
    m_format_seen = true;
  }

  std::size_t add_point(double x, double y, double z) {
    m_soup.points.push_back({x, y, z});
    return m_soup.points.size() - 1;
  }
  void add_element(int corners, const std::vector<std::size_t>& tags) {
    std::array<std::size_t, 4> v{};
    for (int k = 0; k < corners; ++k) {
      const auto it = m_node.find(tags[std::size_t(k)]);
      if (it == m_node.end())
        fail("element refers to node " + std::to_string(tags[std::size_t(k)]) +
             ", which $Nodes did not define");
      v[std::size_t(k)] = it->second;
    }
    m_soup.triangles.push_back({v[0], v[1], v[2]});
    if (corners == 4) {
      m_soup.triangles.push_back({v[0], v[2], v[3]});
      ++m_soup.split_polygons;
    }
  }

  void nodes2() {
    std::size_t n = 0;
    if (!(fields() >> n))
      fail("unreadable node count");
    for (std::size_t i = 0; i < n; ++i) {
      std::istringstream f = fields();
      std::size_t tag;
      double x, y, z;
      if (!(f >> tag >> x >> y >> z))
        fail("unreadable node");
      m_node[tag] = add_point(x, y, z);
    }
  }
  void elements2() {
    std::size_t n = 0;
    if (!(fields() >> n))
      fail("unreadable element count");
    for (std::size_t i = 0; i < n; ++i) {
      std::istringstream f = fields();
      std::size_t tag;
      int type, ntags;
      if (!(f >> tag >> type >> ntags))
        fail("unreadable element");
      for (int k = 0, t; k < ntags; ++k)
        f >> t;
      const int corners = msh_surface_corners(type);
      if (corners == 0)
        continue;
      std::vector<std::size_t> nodes(static_cast<std::size_t>(corners));
      for (auto& x : nodes)
        if (!(f >> x))
          fail("element with too few nodes");
      add_element(corners, nodes);
    }
  }
  void nodes4() {
    std::size_t blocks, n, lo, hi;
    if (!(fields() >> blocks >> n >> lo >> hi))
      fail("unreadable $Nodes header");
    for (std::size_t b = 0; b < blocks; ++b) {
      int dim, entity, parametric;
      std::size_t count;
      if (!(fields() >> dim >> entity >> parametric >> count))
        fail("unreadable node block header");
      std::vector<std::size_t> tags(count);
      for (auto& t : tags)
        if (!(fields() >> t))
          fail("unreadable node tag");
      for (std::size_t t : tags) {
        double x, y, z;
        if (!(fields() >> x >> y >> z))
          fail("unreadable node coordinates");
        m_node[t] = add_point(x, y, z);
      }
    }
  }
  void elements4() {
    std::size_t blocks, n, lo, hi;
    if (!(fields() >> blocks >> n >> lo >> hi))
      fail("unreadable $Elements header");
    for (std::size_t b = 0; b < blocks; ++b) {
      int dim, entity, type;
      std::size_t count;
      if (!(fields() >> dim >> entity >> type >> count))
        fail("unreadable element block header");
      const int corners = msh_surface_corners(type);
      for (std::size_t i = 0; i < count; ++i) {
        std::istringstream f = fields();
        if (corners == 0)
          continue;
        std::size_t tag;
        std::vector<std::size_t> nodes(static_cast<std::size_t>(corners));
        f >> tag;
        for (auto& x : nodes)
          if (!(f >> x))
            fail("element with too few nodes");
        add_element(corners, nodes);
      }
    }
  }

  std::istream& m_in;
  std::string m_path;
  std::size_t m_line = 0;
  bool m_v4 = false, m_format_seen = false;
  std::unordered_map<std::size_t, std::size_t> m_node; // Gmsh tag -> point
  Triangle_soup m_soup;
};

// One index per distinct point (exact comparison), triangles renumbered.
inline void merge_coincident_points(Triangle_soup& s) {
  std::map<std::array<double, 3>, std::size_t> id;
  std::vector<std::size_t> to(s.points.size());
  std::vector<std::array<double, 3>> kept;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const auto [it, fresh] = id.emplace(s.points[i], kept.size());
    if (fresh)
      kept.push_back(s.points[i]);
    to[i] = it->second;
  }
  for (auto& t : s.triangles)
    for (auto& v : t)
      v = to[v];
  s.points = std::move(kept);
}

} // namespace internal

/// The triangles of the mesh file `path` (format by extension). Throws `std::runtime_error`
/// naming the file (and the line, for .msh) and the reason.
inline Triangle_soup read_triangle_soup(const std::string& path, bool merge_coincident = true) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot open the file");
  Triangle_soup s;
  const auto dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext == "msh") {
    s = internal::Msh_reader(in, path).read();
  } else {
    std::vector<CGAL::Epick::Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    if (!CGAL::IO::read_polygon_soup(path, points, polygons))
      throw std::runtime_error(path + ": not a mesh CGAL can read (.off, .obj, .ply, .stl, ...)");
    for (const auto& p : points)
      s.points.push_back({p.x(), p.y(), p.z()});
    for (const auto& p : polygons) {
      if (p.size() < 3)
        continue;
      for (std::size_t k = 1; k + 1 < p.size(); ++k)
        s.triangles.push_back({p[0], p[k], p[k + 1]});
      s.split_polygons += p.size() > 3;
    }
  }
  if (merge_coincident)
    internal::merge_coincident_points(s);
  return s;
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
