// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef AFSM_TOOL_SIZING_FILE_H
#define AFSM_TOOL_SIZING_FILE_H

// The size-specification file of `afsm mesh --sizing FILE` (YAML, read with yaml-cpp; the format
// is in doc/Advancing_front_surface_mesher/sizing_file.md): a background size, point, line and
// triangle sources, and a tetrahedral background grid in a file of its own. Every error names
// the file, the line and what is wrong.

#include <CGAL/Advancing_front_surface_mesher/Sizing/Cartesian_background_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Source_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Tetrahedral_background_mesh_size_3.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace afsm_tool {

template <class Kernel>
class Sizing_file_reader {
public:
  using Sizes = CGAL::Advancing_front_surface_mesher::Source_mesh_size_3<Kernel>;
  using Grid = CGAL::Advancing_front_surface_mesher::Tetrahedral_background_mesh_size_3<Kernel>;
  using Cartesian = CGAL::Advancing_front_surface_mesher::Cartesian_background_mesh_size_3<Kernel>;
  using Point_3 = typename Kernel::Point_3;

  explicit Sizing_file_reader(std::string path) : m_path(std::move(path)) {}

  /// The sources, and the grid the file names in `background_grid` (a path relative to the
  /// sizing file's folder), whose outside size is the background.
  struct Result {
    Sizes sources;
    std::optional<Grid> grid;
    std::optional<Cartesian> cartesian;
  };

  Result read_all() const {
    const YAML::Node root = load();
    Result r{read_sources(root), std::nullopt, std::nullopt};
    if (const YAML::Node c = root["cartesian_background"])
      r.cartesian.emplace(read_cartesian(c, CGAL::to_double(r.sources.background())));
    if (const YAML::Node g = root["background_grid"]) {
      std::string path;
      try {
        path = g.as<std::string>();
      } catch (const YAML::Exception&) {
        throw std::runtime_error(where(g.Mark()) + "'background_grid' must be a file name");
      }
      if (!path.empty() && path[0] != '/') {
        const auto slash = m_path.find_last_of('/');
        if (slash != std::string::npos)
          path = m_path.substr(0, slash + 1) + path;
      }
      r.grid.emplace(Sizing_file_reader(path).read_grid(CGAL::to_double(r.sources.background())));
    }
    return r;
  }

  Sizes read() const { return read_sources(load()); }

  /// A grid file: `nodes` ([x, y, z, h] or [x, y, z, h, dx, dy, dz, ratio, ...]) and
  /// `tetrahedra` ([a, b, c, d], 0-based node indices).
  Grid read_grid(double outside) const {
    const YAML::Node root = load();
    known_keys(root, {"nodes", "tetrahedra"});
    const YAML::Node nodes = root["nodes"], tets = root["tetrahedra"];
    if (!nodes || !nodes.IsSequence() || !tets || !tets.IsSequence())
      throw std::runtime_error(m_path +
                               ": a background grid has the lists 'nodes' and 'tetrahedra'");
    std::vector<typename Grid::Node> n;
    for (const YAML::Node& x : nodes) {
      if (!x.IsSequence() || x.size() < 4 || (x.size() - 4) % 4 != 0 || x.size() > 16)
        throw std::runtime_error(where(x.Mark()) +
                                 "a node is [x, y, z, size] followed by up to three "
                                 "[dx, dy, dz, ratio] stretchings");
      typename Grid::Node node{Point_3(number(x[0], "x"), number(x[1], "y"), number(x[2], "z")),
                               number(x[3], "the size"),
                               {}};
      for (std::size_t k = 4; k < x.size(); k += 4)
        node.stretching.push_back(
            {typename Kernel::Vector_3(number(x[k], "dx"), number(x[k + 1], "dy"),
                                       number(x[k + 2], "dz")),
             number(x[k + 3], "the ratio")});
      n.push_back(node);
    }
    std::vector<std::array<std::size_t, 4>> t;
    for (const YAML::Node& x : tets) {
      if (!x.IsSequence() || x.size() != 4)
        throw std::runtime_error(where(x.Mark()) + "a tetrahedron is [a, b, c, d]");
      std::array<std::size_t, 4> ids;
      for (int k = 0; k < 4; ++k) {
        const double v = number(x[k], "a node index");
        if (!(v >= 0) || v != std::floor(v))
          throw std::runtime_error(where(x[k].Mark()) + "a node index is a whole number >= 0");
        ids[k] = std::size_t(v);
      }
      t.push_back(ids);
    }
    try {
      return Grid(std::move(n), std::move(t), outside);
    } catch (const std::invalid_argument& e) {
      // The grid names the node or tetrahedron: point at its line.
      const std::string what = e.what();
      std::smatch m;
      if (std::regex_search(what, m, std::regex("(node|tetrahedron) ([0-9]+):"))) {
        const YAML::Node list = m[1] == "node" ? nodes : tets;
        const std::size_t i = std::stoul(m[2]);
        if (i < list.size())
          throw std::runtime_error(where(list[i].Mark()) + what);
      }
      throw std::runtime_error(m_path + ": " + what);
    }
  }

  /// `cartesian_background: {domain: [[x0, y0, z0], [x1, y1, z1]], slope: s, boxes: [{box:
  /// [[..], [..]], size: h}, ...]}`, its default size the background.
  Cartesian read_cartesian(const YAML::Node& c, double default_size) const {
    if (!c.IsMap())
      throw std::runtime_error(where(c.Mark()) +
                               "'cartesian_background' has 'domain', 'slope' and 'boxes'");
    known_keys(c, {"domain", "slope", "boxes"});
    for (const char* k : {"domain", "slope"})
      if (!c[k])
        throw std::runtime_error(where(c.Mark()) + "the Cartesian background has no '" + k + "'");
    const CGAL::Bbox_3 domain = box(c["domain"], "the domain");
    const double slope = positive(c["slope"], "the slope");
    std::vector<typename Cartesian::Sized_box> boxes;
    if (const YAML::Node list = c["boxes"]) {
      if (!list.IsSequence())
        throw std::runtime_error(where(list.Mark()) + "'boxes' must be a list");
      for (const YAML::Node& b : list) {
        if (!b.IsMap())
          throw std::runtime_error(where(b.Mark()) + "a box has 'box' and 'size'");
        known_keys(b, {"box", "size"});
        if (!b["box"] || !b["size"])
          throw std::runtime_error(where(b.Mark()) + "a box has 'box' and 'size'");
        boxes.push_back({box(b["box"], "a box"), positive(b["size"], "the box size")});
      }
    }
    try {
      return Cartesian(domain, default_size, slope, boxes);
    } catch (const std::exception& e) {
      throw std::runtime_error(where(c.Mark()) + e.what());
    }
  }

private:
  CGAL::Bbox_3 box(const YAML::Node& n, const std::string& what) const {
    const auto p = points(n, 2, what);
    return CGAL::Bbox_3(CGAL::to_double(p[0].x()), CGAL::to_double(p[0].y()),
                        CGAL::to_double(p[0].z()), CGAL::to_double(p[1].x()),
                        CGAL::to_double(p[1].y()), CGAL::to_double(p[1].z()));
  }

  /// The largest sizing or grid file read: a grid of about 1.5 million tetrahedra. The YAML
  /// tree takes about 75 bytes per byte of the file while it is read (5 GB at the limit).
  static constexpr std::uintmax_t max_file_bytes = std::uintmax_t(64) << 20;
  /// The most sources a sizing file may hold: each size query visits every source whose
  /// reach holds the point, so beyond it meshing would take time in their number.
  static constexpr std::size_t max_sources = 100000;

  YAML::Node load() const {
    if (!std::ifstream(m_path).good())
      throw std::runtime_error(m_path + ": cannot open the file");
    // A device or a pipe would be read without end.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(m_path, ec))
      throw std::runtime_error(m_path + ": not a regular file");
    if (std::filesystem::file_size(m_path, ec) > max_file_bytes)
      throw std::runtime_error(m_path + ": larger than 64 MiB, the most a sizing file may be");
    YAML::Node root;
    try {
      root = YAML::LoadFile(m_path);
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(where(e.mark) + "not a valid YAML file: " + e.msg);
    }
    if (!root.IsMap())
      throw std::runtime_error(m_path + ": expected a map of keys");
    return root;
  }

  Sizes read_sources(const YAML::Node& root) const {
    known_keys(root, {"background", "sources", "background_grid", "cartesian_background"});
    if (!root["background"])
      throw std::runtime_error(m_path + ": the background size is missing ('background: H')");
    Sizes s(positive(root["background"], "the background size"));
    if (const YAML::Node list = root["sources"]) {
      if (!list.IsSequence())
        throw std::runtime_error(where(list.Mark()) + "'sources' must be a list");
      if (list.size() > max_sources)
        throw std::runtime_error(where(list.Mark()) + std::to_string(list.size()) +
                                 " sources, more than the " + std::to_string(max_sources) +
                                 " a sizing file may hold");
      for (const YAML::Node& item : list)
        add_source(s, item);
    }
    return s;
  }

  std::string where(const YAML::Mark& m) const {
    return m_path + ":" + std::to_string(m.line + 1) + ": ";
  }
  void known_keys(const YAML::Node& map, const std::set<std::string>& keys) const {
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) // a YAML complex key ("? [a, b]: x")
        throw std::runtime_error(where(kv.first.Mark()) + "a key must be a name");
      const std::string k = kv.first.Scalar();
      if (!keys.count(k)) {
        std::string list;
        for (const std::string& x : keys)
          list += (list.empty() ? "" : ", ") + x;
        throw std::runtime_error(where(kv.first.Mark()) + "unknown key '" + k + "' (expected " +
                                 list + ")");
      }
    }
  }
  double number(const YAML::Node& n, const std::string& what) const {
    double x = 0;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(where(n.Mark()) + what + " must be a number");
    }
    if (!std::isfinite(x))
      throw std::runtime_error(where(n.Mark()) + what + " must be finite, got " + n.Scalar());
    // As for CAD coordinates: beyond it, extents and squared distances overflow.
    if (std::abs(x) > 1e12)
      throw std::runtime_error(where(n.Mark()) + what + " must be within 1e12 in magnitude, got " +
                               n.Scalar());
    return x;
  }
  double positive(const YAML::Node& n, const std::string& what) const {
    const double x = number(n, what);
    if (!(x > 0))
      throw std::runtime_error(where(n.Mark()) + what + " must be positive, got " + n.Scalar());
    return x;
  }
  Point_3 point(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 3)
      throw std::runtime_error(where(n.Mark()) + what + " must be [x, y, z]");
    const std::string c = "a coordinate of " + what;
    return Point_3(number(n[0], c), number(n[1], c), number(n[2], c));
  }
  std::vector<Point_3> points(const YAML::Node& n, std::size_t count,
                              const std::string& what) const {
    if (!n.IsSequence() || n.size() != count)
      throw std::runtime_error(where(n.Mark()) + what + " must be a list of " +
                               std::to_string(count) + " points [x, y, z]");
    std::vector<Point_3> p;
    for (const YAML::Node& x : n)
      p.push_back(point(x, what));
    return p;
  }

  void add_source(Sizes& s, const YAML::Node& item) const {
    if (!item.IsMap())
      throw std::runtime_error(where(item.Mark()) +
                               "a source has 'point', 'line' or 'triangle', 'size', 'r1', 'r2'");
    known_keys(item, {"point", "line", "triangle", "size", "r1", "r2"});
    const int kinds =
        int(bool(item["point"])) + int(bool(item["line"])) + int(bool(item["triangle"]));
    if (kinds != 1)
      throw std::runtime_error(where(item.Mark()) +
                               "a source has exactly one of 'point', 'line' and 'triangle'");
    for (const char* k : {"size", "r1", "r2"})
      if (!item[k])
        throw std::runtime_error(where(item.Mark()) + "the source has no '" + k + "'");
    const double delta = positive(item["size"], "the source size");
    const double r1 = number(item["r1"], "r1"), r2 = number(item["r2"], "r2");
    if (!(r1 >= 0) || !(r2 > r1))
      throw std::runtime_error(where(item["r2"].Mark()) +
                               "the radii must satisfy 0 <= r1 < r2, got r1 = " +
                               item["r1"].Scalar() + ", r2 = " + item["r2"].Scalar());
    try {
      if (item["point"]) {
        s.insert_point_source(point(item["point"], "a point source"), delta, r1, r2);
      } else if (item["line"]) {
        const auto p = points(item["line"], 2, "a line source");
        s.insert_line_source(p[0], p[1], delta, r1, r2);
      } else {
        const auto p = points(item["triangle"], 3, "a triangle source");
        s.insert_triangle_source(p[0], p[1], p[2], delta, r1, r2);
      }
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(where(item.Mark()) + e.what());
    }
  }

  std::string m_path;
};

} // namespace afsm_tool

#endif
