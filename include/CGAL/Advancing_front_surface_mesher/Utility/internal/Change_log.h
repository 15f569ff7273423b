// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_CHANGE_LOG_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_CHANGE_LOG_H

// The regions a changeable size specification changed, by version: remeshing asks which part
// of space changed since the version its mesh was made with.

#include <CGAL/Bbox_3.h>

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

class Change_log {
public:
  static CGAL::Bbox_3 empty_box() {
    const double inf = std::numeric_limits<double>::infinity();
    return CGAL::Bbox_3(inf, inf, inf, -inf, -inf, -inf);
  }

  /// A change in `region`; returns the new version.
  std::size_t record(const CGAL::Bbox_3& region) {
    m_log.push_back({++m_version, region});
    return m_version;
  }
  std::size_t version() const { return m_version; }
  /// The box holding every region changed after `version` (empty, min > max, if none).
  CGAL::Bbox_3 changed_since(std::size_t version) const {
    CGAL::Bbox_3 b = empty_box();
    for (const auto& [v, box] : m_log)
      if (v > version)
        b += box;
    return b;
  }

private:
  std::size_t m_version = 0;
  std::vector<std::pair<std::size_t, CGAL::Bbox_3>> m_log;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
