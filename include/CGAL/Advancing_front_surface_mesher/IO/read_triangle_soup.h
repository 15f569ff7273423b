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
#include <cmath>
#include <cstdint>
#include <filesystem>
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
  // `bytes`: the file's size, which no count of nodes may exceed.
  Msh_reader(std::istream& in, std::string path, std::uintmax_t bytes)
      : m_in(in), m_path(std::move(path)), m_bytes(bytes) {}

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
        if (!(f >> t))
          fail("element with fewer tags than it says");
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
      if (count > m_bytes)
        fail("a block of " + std::to_string(count) + " nodes in a file of " +
             std::to_string(m_bytes) + " bytes");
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
  std::uintmax_t m_bytes;
  std::size_t m_line = 0;
  bool m_v4 = false, m_format_seen = false;
  std::unordered_map<std::size_t, std::size_t> m_node; // Gmsh tag -> point
  Triangle_soup m_soup;
};

// CGAL's PLY reader takes a property before any element as one of an element that is not
// there, and element counts as they are: the header is checked first.
inline void check_ply_header(const std::string& path, std::uintmax_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  bool element = false;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    std::istringstream f(line);
    std::string keyword;
    f >> keyword;
    const auto fail = [&](const std::string& why) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + why);
    };
    if (n == 1 && keyword != "ply")
      fail("a PLY file starts with 'ply'");
    if (keyword == "end_header")
      return;
    if (keyword == "element") {
      std::string name;
      std::uintmax_t count = 0;
      if (!(f >> name >> count) || count > bytes)
        fail("an element line names the element and a count within the file's size");
      element = true;
    } else if (keyword == "property" && !element) {
      fail("a property before any element");
    }
  }
  throw std::runtime_error(path + ": the PLY header has no end_header");
}

// CGAL's OFF reader reads as many corners as a face line claims, however many the file holds:
// the claims of a plain OFF file are checked first (its variants are left to CGAL).
inline void check_off_counts(const std::string& path, std::uintmax_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::size_t n = 0;
  const auto next = [&]() {
    while (std::getline(in, line)) {
      ++n;
      const auto first = line.find_first_not_of(" \t\r");
      if (first != std::string::npos && line[first] != '#')
        return true;
    }
    return false;
  };
  if (!next() || line.compare(0, 3, "OFF") != 0)
    return;
  std::istringstream header(line.substr(3));
  std::uintmax_t vertices = 0, faces = 0;
  if (!(header >> vertices >> faces)) {
    if (!next())
      return;
    std::istringstream(line) >> vertices >> faces;
  }
  for (std::uintmax_t i = 0; i < vertices && next(); ++i) {
  }
  for (std::uintmax_t i = 0; i < faces && next(); ++i) {
    std::uintmax_t corners = 0;
    if ((std::istringstream(line) >> corners) && corners > bytes)
      throw std::runtime_error(path + ":" + std::to_string(n) + ": a face of " +
                               std::to_string(corners) + " corners in a file of " +
                               std::to_string(bytes) + " bytes");
  }
}

/// The largest coordinate a mesh read may hold, as for CAD: beyond it squared lengths overflow.
constexpr double max_mesh_coordinate = 1e12;

// Points finite and in range, corners among the points.
inline void check_soup(const Triangle_soup& s, const std::string& path) {
  for (std::size_t i = 0; i < s.points.size(); ++i)
    for (double x : s.points[i])
      if (!(std::abs(x) <= max_mesh_coordinate))
        throw std::runtime_error(path + ": vertex " + std::to_string(i) +
                                 " has a coordinate that is not finite or beyond 1e12");
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    for (std::size_t v : s.triangles[t])
      if (v >= s.points.size())
        throw std::runtime_error(path + ": triangle " + std::to_string(t) + " refers to vertex " +
                                 std::to_string(v) + " of " + std::to_string(s.points.size()));
}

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
/// naming the file (and the line, for .msh) and the reason, also for a coordinate that is not
/// finite or beyond 1e12 and a corner that is not among the points.
inline Triangle_soup read_triangle_soup(const std::string& path, bool merge_coincident = true) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot open the file");
  Triangle_soup s;
  const auto dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::uintmax_t bytes = ec ? std::uintmax_t(-1) : size;
  if (ext == "msh") {
    s = internal::Msh_reader(in, path, bytes).read();
  } else {
    std::vector<CGAL::Epick::Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    if (ext == "ply")
      internal::check_ply_header(path, bytes);
    if (ext == "off")
      internal::check_off_counts(path, bytes);
    bool read = false;
    try {
      read = CGAL::IO::read_polygon_soup(path, points, polygons);
    } catch (const std::exception& e) { // a count taken as it is: bad_alloc, length_error
      throw std::runtime_error(path + ": not a mesh CGAL can read: " + e.what());
    }
    if (!read)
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
  internal::check_soup(s, path);
  if (merge_coincident)
    internal::merge_coincident_points(s);
  return s;
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
