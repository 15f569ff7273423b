// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_READ_CAD_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_READ_CAD_H

// Reads a STEP, IGES or OpenCASCADE BREP file by extension. Errors name the file and the reason.

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Shape.hxx>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// The shape in `path` (.step/.stp, .iges/.igs, .brep/.brp). Throws `std::runtime_error` when
/// the file is missing, unreadable, of an unknown kind, or holds no face.
inline TopoDS_Shape read_cad(const std::string& path) {
  if (!std::ifstream(path).good())
    throw std::runtime_error(path + ": cannot open the file");
  std::string ext = path.substr(
      path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.') + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  TopoDS_Shape shape;
  if (ext == "step" || ext == "stp") {
    STEPControl_Reader r;
    if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
      throw std::runtime_error(path + ": not a readable STEP file");
    r.TransferRoots();
    shape = r.OneShape();
  } else if (ext == "iges" || ext == "igs") {
    IGESControl_Reader r;
    if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
      throw std::runtime_error(path + ": not a readable IGES file");
    r.TransferRoots();
    shape = r.OneShape();
  } else if (ext == "brep" || ext == "brp") {
    BRep_Builder b;
    if (!BRepTools::Read(shape, path.c_str(), b))
      throw std::runtime_error(path + ": not a readable BREP file");
  } else {
    throw std::runtime_error(path + ": unknown CAD format '." + ext +
                             "' (use .step, .iges or .brep)");
  }
  if (shape.IsNull() || !TopExp_Explorer(shape, TopAbs_FACE).More())
    throw std::runtime_error(path + ": the file holds no face");
  return shape;
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
