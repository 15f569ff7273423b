// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_FILE_EXTENSION_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_UTILITY_INTERNAL_FILE_EXTENSION_H

// The lower-case extension of a file name, for the readers and writers that go by it. No CGAL
// or OpenCASCADE include: both sides use it, and their headers must come in a set order.

#include <algorithm>
#include <cctype>
#include <string>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// "dir.v2/Part.STEP" -> "step"; "" when the last path component has no dot.
inline std::string extension_of(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
