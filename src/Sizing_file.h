// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef AFSM_TOOL_SIZING_FILE_H
#define AFSM_TOOL_SIZING_FILE_H

// The size-specification file of `afsm mesh --sizing FILE` (YAML, read with yaml-cpp; the format
// is in doc/Advancing_front_surface_mesher/sizing_file.md): a background size and point, line
// and triangle sources. Every error names the file, the line and what is wrong.

#include <CGAL/Advancing_front_surface_mesher/Sizing/Source_mesh_size_3.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace afsm_tool {

template <class Kernel>
class Sizing_file_reader {
public:
  using Sizes = CGAL::Advancing_front_surface_mesher::Source_mesh_size_3<Kernel>;
  using Point_3 = typename Kernel::Point_3;

  explicit Sizing_file_reader(std::string path) : m_path(std::move(path)) {}

  Sizes read() const {
    if (!std::ifstream(m_path).good())
      throw std::runtime_error(m_path + ": cannot open the sizing file");
    YAML::Node root;
    try {
      root = YAML::LoadFile(m_path);
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(where(e.mark) + "not a valid YAML file: " + e.msg);
    }
    if (!root.IsMap())
      throw std::runtime_error(m_path + ": expected keys 'background' and 'sources'");
    known_keys(root, {"background", "sources"});
    if (!root["background"])
      throw std::runtime_error(m_path + ": the background size is missing ('background: H')");
    Sizes s(positive(root["background"], "the background size"));
    if (const YAML::Node list = root["sources"]) {
      if (!list.IsSequence())
        throw std::runtime_error(where(list.Mark()) + "'sources' must be a list");
      for (const YAML::Node& item : list)
        add_source(s, item);
    }
    return s;
  }

private:
  std::string where(const YAML::Mark& m) const {
    return m_path + ":" + std::to_string(m.line + 1) + ": ";
  }
  void known_keys(const YAML::Node& map, const std::set<std::string>& keys) const {
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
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
