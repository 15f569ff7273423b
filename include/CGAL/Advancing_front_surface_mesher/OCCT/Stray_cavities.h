// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_STRAY_CAVITIES_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_STRAY_CAVITIES_H

// Cavities (inner shells of a solid) that are not strictly inside the solid's outer shell.
// OpenCASCADE's checker accepts them, but a cavity that touches the outer boundary has faces
// lying on the outer shell's faces: any mesh of that solid overlaps itself there, and no volume
// mesher accepts it. Found by classifying the cavity's vertices against the outer shell.

#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepClass3d.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepTools_ReShape.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Vertex.hxx>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A cavity shell of a solid that touches or leaves the solid's outer shell.
struct Stray_cavity {
  std::size_t solid = 0;          ///< the solid's id in the shape
  std::size_t shell = 0;          ///< the shell's id in the shape
  std::vector<std::size_t> faces; ///< its face ids in the shape
  TopoDS_Shape shape;             ///< the shell itself
};

/// The cavities of the solids of `s` with a vertex that is not inside their outer shell.
inline std::vector<Stray_cavity> stray_cavities(const TopoDS_Shape& s) {
  TopTools_IndexedMapOfShape solids, shells, faces;
  TopExp::MapShapes(s, TopAbs_SOLID, solids);
  TopExp::MapShapes(s, TopAbs_SHELL, shells);
  TopExp::MapShapes(s, TopAbs_FACE, faces);
  std::vector<Stray_cavity> out;
  for (int i = 1; i <= solids.Extent(); ++i) {
    const TopoDS_Solid& solid = TopoDS::Solid(solids(i));
    const TopoDS_Shell outer = BRepClass3d::OuterShell(solid);
    if (outer.IsNull())
      continue;
    BRepBuilderAPI_MakeSolid make(outer);
    if (!make.IsDone())
      continue;
    BRepClass3d_SolidClassifier inside(make.Solid());
    for (TopExp_Explorer e(solid, TopAbs_SHELL); e.More(); e.Next()) {
      if (e.Current().IsSame(outer))
        continue;
      bool stray = false;
      for (TopExp_Explorer v(e.Current(), TopAbs_VERTEX); v.More() && !stray; v.Next()) {
        const TopoDS_Vertex& x = TopoDS::Vertex(v.Current());
        inside.Perform(BRep_Tool::Pnt(x), BRep_Tool::Tolerance(x));
        stray = inside.State() != TopAbs_IN;
      }
      if (!stray)
        continue;
      Stray_cavity c;
      c.solid = std::size_t(i - 1);
      c.shell = std::size_t(shells.FindIndex(e.Current()) - 1);
      c.shape = e.Current();
      for (TopExp_Explorer f(e.Current(), TopAbs_FACE); f.More(); f.Next())
        c.faces.push_back(std::size_t(faces.FindIndex(f.Current()) - 1));
      out.push_back(c);
    }
  }
  return out;
}

/// `s` without the given cavity shells (their solids keep their other shells).
inline TopoDS_Shape remove_cavities(const TopoDS_Shape& s, const std::vector<Stray_cavity>& c) {
  Handle(BRepTools_ReShape) r = new BRepTools_ReShape;
  for (const Stray_cavity& x : c)
    r->Remove(x.shape);
  return r->Apply(s);
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
