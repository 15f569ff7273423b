// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TOOL_WRITE_FILE_H
#define CGAL_AFSM_TOOL_WRITE_FILE_H

// The tool's files are written under a temporary name and renamed, so that a failed or
// interrupted run never leaves a half-written one.

#include "Interrupt.h"

#include <cstdio>
#include <fstream>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace afsm_tool {

/// Writes through `write(stream)` to `path`.part and renames it; throws naming the file and
/// `what` it is.
inline void write_atomically(const std::string& path, const std::string& what,
                             const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".part";
  const Partial_file guard(tmp);
  {
    std::ofstream os(tmp);
    if (os)
      write(os);
    if (!os) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": cannot write the " + what);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write the " + what);
  }
}

} // namespace afsm_tool

#endif
