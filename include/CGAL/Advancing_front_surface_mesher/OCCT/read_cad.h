// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_READ_CAD_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_OCCT_READ_CAD_H

// Reads a STEP, IGES or OpenCASCADE BREP file (by extension, or by content when the extension
// says nothing), then optionally heals, sews, scales and selects solids. Every error names the
// file and the reason; OpenCASCADE exceptions never escape as such.

#include <CGAL/Advancing_front_surface_mesher/OCCT/Finite_geometry.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/Stray_cavities.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/File_extension.h>

#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <STEPControl_Reader.hxx>
#include <StepRepr_RepresentationItem.hxx>
#include <StepShape_Face.hxx>
#include <StepShape_FaceBound.hxx>
#include <StepShape_HArray1OfFaceBound.hxx>
#include <Interface_InterfaceModel.hxx>
#include <TransferBRep.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XSControl_TransferReader.hxx>
#include <XSControl_WorkSession.hxx>
#include <ShapeFix_Shape.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_TShape.hxx>
#include <gp_Trsf.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// How `read_cad_model()` prepares a shape.
struct Cad_read_options {
  /// When to sew faces into shells that share their edges.
  enum class Sewing {
    automatic, ///< when the model has free edges, i.e. edges on a single face (unsewn IGES)
    always,
    never
  };
  bool heal = false; ///< run OpenCASCADE's ShapeFix_Shape
  /// Remove the cavities that are not strictly inside their solid's outer shell (see
  /// stray_cavities()): their faces lie on the outer shell's, so no mesh of the solid as given
  /// is free of self-intersections.
  bool remove_stray_cavities = true;
  Sewing sew = Sewing::automatic;
  double sewing_tolerance = 0;     ///< 0: 1e-6 of the bounding-box diagonal, at least 1e-7
  double scale = 1;                ///< applied to the coordinates after reading
  std::vector<std::size_t> solids; ///< the solid ids to keep (0-based); empty: the whole shape
};

/// A shape read from a file, with what was done to it.
struct Cad_model {
  TopoDS_Shape shape;
  std::string path;
  std::string format;    ///< "STEP", "IGES" or "BREP"
  std::string file_unit; ///< the length unit the file declares ("" for BREP, which has none)
  /// The unit of `shape`'s coordinates in metres: STEP and IGES are converted to millimetres by
  /// OpenCASCADE, BREP keeps its numbers; `scale` divides it.
  double unit_in_metres = 1e-3;
  std::size_t solids = 0, shells = 0, faces = 0;
  std::size_t free_edges_read = 0, free_edges = 0; ///< edges on one face, before and after
  bool healed = false, sewn = false;
  /// Cavities not strictly inside their solid (face ids of the shape as read and sewn), removed
  /// unless the options say otherwise (`cavities_removed`).
  std::vector<Stray_cavity> stray_cavities;
  std::size_t cavities_removed = 0;
  double sewing_tolerance = 0; ///< the one that gave the shape, when sewn
  double diagonal = 0;         ///< of the bounding box, in the shape's units
  double area = 0;             ///< of all faces, in the shape's units squared
  /// The names a STEP file gives its solids and faces (representation items), in the order of
  /// `TopExp::MapShapes`; "" where none. Empty when preparation changed how many there are.
  std::vector<std::string> solid_names, face_names;
  std::size_t named_entities() const {
    std::size_t n = 0;
    for (const auto* v : {&solid_names, &face_names})
      for (const std::string& x : *v)
        n += !x.empty();
    return n;
  }
};

namespace internal {

// The format by extension, else by the first bytes: STEP opens with ISO-10303-21, BREP with
// OpenCASCADE's header, IGES has an 'S' in column 73 of its first line.
inline std::string cad_format(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext == "step" || ext == "stp" || ext == "p21")
    return "STEP";
  if (ext == "iges" || ext == "igs")
    return "IGES";
  if (ext == "brep" || ext == "brp")
    return "BREP";
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  if (line.rfind("ISO-10303-21", 0) == 0)
    return "STEP";
  if (line.find("CASCADE Topology") != std::string::npos || line.find("DBRep_") == 0)
    return "BREP";
  if (line.size() >= 73 && line[72] == 'S')
    return "IGES";
  return "";
}

inline std::size_t count(const TopoDS_Shape& s, TopAbs_ShapeEnum type) {
  TopTools_IndexedMapOfShape m;
  TopExp::MapShapes(s, type, m);
  return std::size_t(m.Extent());
}

// Edges used by exactly one face (seams count twice on their face, degenerated edges not at
// all). A face that the compound holds twice (STEP roots naming one representation) is one.
inline std::size_t free_edges(const TopoDS_Shape& s) {
  TopTools_IndexedDataMapOfShapeListOfShape m;
  TopExp::MapShapesAndAncestors(s, TopAbs_EDGE, TopAbs_FACE, m);
  std::size_t n = 0;
  const auto distinct_faces = [](const TopTools_ListOfShape& faces) {
    TopTools_IndexedMapOfShape d;
    for (const TopoDS_Shape& f : faces)
      d.Add(f);
    return d.Extent();
  };
  for (int i = 1; i <= m.Extent(); ++i)
    if (distinct_faces(m(i)) == 1 && !BRep_Tool::Degenerated(TopoDS::Edge(m.FindKey(i))) &&
        !BRep_Tool::IsClosed(TopoDS::Edge(m.FindKey(i)), TopoDS::Face(m(i).First())))
      ++n;
  return n;
}

// The faces' box: what is meshed sets the sizes, not the wireframe a file may carry beside it
// (construction edges of a frame a million units wide around a part of a hundred).
inline double diagonal(const TopoDS_Shape& s) {
  Bnd_Box box;
  for (TopExp_Explorer e(s, TopAbs_FACE); e.More(); e.Next())
    BRepBndLib::Add(e.Current(), box);
  if (box.IsVoid())
    BRepBndLib::Add(s, box);
  if (box.IsVoid())
    return 0;
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  return std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
}

// A face whose bound refers to an entity the file lacks reads as a null bound, which
// OpenCASCADE's transfer dereferences: such a face is refused before the transfer.
inline void check_step_face_bounds(const Handle(Interface_InterfaceModel) & model,
                                   const std::string& path) {
  for (int i = 1; !model.IsNull() && i <= model->NbEntities(); ++i) {
    const Handle(StepShape_Face) face = Handle(StepShape_Face)::DownCast(model->Value(i));
    if (face.IsNull())
      continue;
    const Handle(StepShape_HArray1OfFaceBound) bounds = face->Bounds();
    bool missing = bounds.IsNull();
    for (int k = 1; !missing && k <= bounds->Length(); ++k)
      missing = bounds->Value(k).IsNull();
    if (missing)
      throw std::runtime_error(path + ": face entity " +
                               std::string(model->StringLabel(face)->ToCString()) +
                               " refers to a bound the file does not hold");
  }
}

inline TopoDS_Shape read_step(const std::string& path, Cad_model& m) {
  STEPControl_Reader r;
  if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
    throw std::runtime_error(path + ": not a readable STEP file");
  check_step_face_bounds(r.WS()->Model(), path);
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  r.FileUnits(lengths, angles, solid_angles);
  if (!lengths.IsEmpty())
    m.file_unit = lengths.First().ToCString();
  if (r.TransferRoots() == 0)
    throw std::runtime_error(path + ": the STEP file holds no shape OpenCASCADE can transfer");
  const TopoDS_Shape shape = r.OneShape();
  // The names of the representation items (MANIFOLD_SOLID_BREP, ADVANCED_FACE ...) whose
  // transfer gave a solid or a face of the shape.
  const Handle(Transfer_TransientProcess) tp = r.WS()->TransferReader()->TransientProcess();
  const Handle(Interface_InterfaceModel) model = r.WS()->Model();
  auto names = [&](TopAbs_ShapeEnum type) {
    TopTools_IndexedMapOfShape map;
    TopExp::MapShapes(shape, type, map);
    std::vector<std::string> out(std::size_t(map.Extent()));
    if (tp.IsNull() || model.IsNull())
      return out;
    // By the underlying shape: the item's result may sit in the assembly under a location.
    std::map<const TopoDS_TShape*, std::size_t> index;
    for (int k = 1; k <= map.Extent(); ++k)
      index.emplace(map(k).TShape().get(), std::size_t(k - 1));
    for (int i = 1; i <= model->NbEntities(); ++i) {
      const Handle(StepRepr_RepresentationItem) item =
          Handle(StepRepr_RepresentationItem)::DownCast(model->Value(i));
      if (item.IsNull() || item->Name().IsNull() || item->Name()->Length() == 0)
        continue;
      const TopoDS_Shape s = TransferBRep::ShapeResult(tp, item);
      if (s.IsNull() || s.ShapeType() != type)
        continue;
      const auto k = index.find(s.TShape().get());
      if (k != index.end())
        out[k->second] = item->Name()->ToCString();
    }
    return out;
  };
  m.solid_names = names(TopAbs_SOLID);
  m.face_names = names(TopAbs_FACE);
  return shape;
}

inline TopoDS_Shape read_iges(const std::string& path, Cad_model& m) {
  IGESControl_Reader r;
  if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
    throw std::runtime_error(path + ": not a readable IGES file");
  const Handle(TCollection_HAsciiString) unit = r.IGESModel()->GlobalSection().UnitName();
  if (!unit.IsNull())
    m.file_unit = unit->ToCString();
  if (r.TransferRoots() == 0)
    throw std::runtime_error(path + ": the IGES file holds no shape OpenCASCADE can transfer");
  return r.OneShape();
}

inline TopoDS_Shape select_solids(const TopoDS_Shape& s, const std::vector<std::size_t>& ids,
                                  const std::string& path) {
  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(s, TopAbs_SOLID, solids);
  BRep_Builder b;
  TopoDS_Compound c;
  b.MakeCompound(c);
  for (std::size_t id : ids) {
    if (id >= std::size_t(solids.Extent()))
      throw std::invalid_argument(path + ": no solid " + std::to_string(id) + " (the model has " +
                                  std::to_string(solids.Extent()) + ")");
    b.Add(c, solids(int(id) + 1));
  }
  return c;
}

inline void prepare(Cad_model& m, const Cad_read_options& o) {
  m.free_edges_read = free_edges(m.shape);
  const double diag = diagonal(m.shape);
  if (o.heal) {
    ShapeFix_Shape fix(m.shape);
    fix.SetPrecision(std::max(1e-7, 1e-7 * diag));
    fix.SetMaxTolerance(std::max(1e-4, 1e-3 * diag));
    fix.Perform();
    m.shape = fix.Shape();
    m.healed = true;
  }
  const bool sew = o.sew == Cad_read_options::Sewing::always ||
                   (o.sew == Cad_read_options::Sewing::automatic && free_edges(m.shape) > 0 &&
                    count(m.shape, TopAbs_FACE) > 1);
  if (sew) {
    // A given tolerance is used as it is; by default 1e-5 of the diagonal, then 1e-4 when edges
    // stay free (CAD writers leave gaps of that order between faces meant to meet).
    std::vector<double> tolerances{o.sewing_tolerance};
    if (!(o.sewing_tolerance > 0))
      tolerances = {std::max(1e-7, 1e-5 * diag), std::max(1e-6, 1e-4 * diag)};
    const TopoDS_Shape read = m.shape;
    for (double tol : tolerances) {
      BRepBuilderAPI_Sewing sewing(tol);
      sewing.Add(read);
      sewing.Perform();
      // Sewing only helps when it closes gaps; a shape it cannot improve is kept as read.
      const TopoDS_Shape& sewn = sewing.SewedShape();
      if (!sewn.IsNull() && free_edges(sewn) < free_edges(m.shape)) {
        m.shape = sewn;
        m.sewn = true;
        m.sewing_tolerance = tol;
      }
      if (free_edges(m.shape) == 0)
        break;
    }
  }
  m.stray_cavities = stray_cavities(m.shape);
  if (o.remove_stray_cavities && !m.stray_cavities.empty()) {
    m.shape = remove_cavities(m.shape, m.stray_cavities);
    m.cavities_removed = m.stray_cavities.size();
  }
  if (!o.solids.empty())
    m.shape = select_solids(m.shape, o.solids, m.path);
  if (o.scale != 1) {
    if (!(o.scale > 0) || !std::isfinite(o.scale))
      throw std::invalid_argument(m.path + ": the scale must be a positive number");
    gp_Trsf t;
    t.SetScale(gp_Pnt(0, 0, 0), o.scale);
    m.shape = BRepBuilderAPI_Transform(m.shape, t, true).Shape();
    m.unit_in_metres /= o.scale;
  }
}

} // namespace internal

/// Reads, heals, sews, selects and scales the shape in `path` as `options` say. Throws
/// `std::runtime_error` (file missing, unreadable, of an unknown kind, holding no face or a
/// number that is not finite or beyond `max_cad_coordinate`, the entity named) or
/// `std::invalid_argument` (bad option), the message starting with the file name.
inline Cad_model read_cad_model(const std::string& path, const Cad_read_options& options = {}) {
  if (!std::ifstream(path).good())
    throw std::runtime_error(path + ": cannot open the file");
  Cad_model m;
  m.path = path;
  m.format = internal::cad_format(path);
  try {
    if (m.format == "STEP") {
      m.shape = internal::read_step(path, m);
    } else if (m.format == "IGES") {
      m.shape = internal::read_iges(path, m);
    } else if (m.format == "BREP") {
      BRep_Builder b;
      if (!BRepTools::Read(m.shape, path.c_str(), b))
        throw std::runtime_error(path + ": not a readable BREP file");
      m.unit_in_metres = 1; // BREP has no unit: its numbers are taken as they are
    } else {
      throw std::runtime_error(path + ": unknown CAD format (use .step, .iges or .brep)");
    }
    if (m.shape.IsNull() || !TopExp_Explorer(m.shape, TopAbs_FACE).More())
      throw std::runtime_error(path + ": the file holds no face");
    internal::check_finite_geometry(m.shape, path);
    internal::prepare(m, options);
  } catch (const Standard_Failure& e) {
    throw std::runtime_error(path + ": OpenCASCADE failed: " + e.GetMessageString());
  }
  if (!TopExp_Explorer(m.shape, TopAbs_FACE).More())
    throw std::runtime_error(path + ": no face left after selection");
  m.solids = internal::count(m.shape, TopAbs_SOLID);
  m.shells = internal::count(m.shape, TopAbs_SHELL);
  m.faces = internal::count(m.shape, TopAbs_FACE);
  if (m.solid_names.size() != m.solids || !options.solids.empty())
    m.solid_names.clear();
  if (m.face_names.size() != m.faces || !options.solids.empty())
    m.face_names.clear();
  m.free_edges = internal::free_edges(m.shape);
  m.diagonal = internal::diagonal(m.shape);
  // Every size is relative to it: a part of no extent has nothing to mesh at any size.
  if (!(m.diagonal > 0) || !std::isfinite(m.diagonal))
    throw std::runtime_error(path + ": the shape's bounding box has diagonal " +
                             internal::show(m.diagonal) + ": no size can be taken from it");
  GProp_GProps props;
  BRepGProp::SurfaceProperties(m.shape, props);
  m.area = props.Mass();
  return m;
}

/// The shape in `path` as it is read (no healing, sewing only of unsewn face sets).
inline TopoDS_Shape read_cad(const std::string& path) {
  return read_cad_model(path).shape;
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
