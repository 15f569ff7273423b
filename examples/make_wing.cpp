// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

// Builds the project's own test wing with OpenCASCADE and writes it as STEP: a swept, tapered
// wing of NACA 0012 sections (chord 1000 mm at the root, 500 mm at the tip, span 3000 mm,
// leading edge swept back 500 mm) closed by flat root and tip caps, with a sharp trailing edge.
// examples/data/wing.step is this program's output.
//
// Usage: make_wing OUTPUT.step

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <Geom_BSplineCurve.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Writer.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pnt.hxx>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace {

// Half thickness of the NACA 0012 at chord fraction x, with the closed-trailing-edge coefficient.
double naca0012(double x) {
  return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                0.1036 * x * x * x * x);
}

// One surface of a section (upper: sign +1) from the leading edge to the trailing edge, as an
// interpolating B-spline; cosine spacing puts points where the curvature is.
TopoDS_Wire section(double chord, double x_le, double y, int n = 41) {
  auto side = [&](double sign) {
    Handle(TColgp_HArray1OfPnt) pts = new TColgp_HArray1OfPnt(1, n);
    for (int i = 0; i < n; ++i) {
      const double s = 0.5 * (1 - std::cos(M_PI * i / (n - 1)));
      pts->SetValue(i + 1, gp_Pnt(x_le + chord * s, y, sign * chord * naca0012(s)));
    }
    GeomAPI_Interpolate interp(pts, false, 1e-9);
    interp.Perform();
    return BRepBuilderAPI_MakeEdge(interp.Curve()).Edge();
  };
  BRepBuilderAPI_MakeWire w;
  w.Add(side(+1));
  w.Add(side(-1));
  return w.Wire();
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_wing OUTPUT.step\n";
    return 1;
  }
  BRepOffsetAPI_ThruSections loft(true, false, 1e-6);
  loft.AddWire(section(1000, 0, 0));
  loft.AddWire(section(500, 500, 3000));
  loft.Build();
  if (!loft.IsDone()) {
    std::cerr << "make_wing: the loft failed\n";
    return 1;
  }
  const TopoDS_Shape wing = loft.Shape();
  if (!BRepCheck_Analyzer(wing).IsValid()) {
    std::cerr << "make_wing: OpenCASCADE finds the wing invalid\n";
    return 1;
  }
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  Interface_Static::SetCVal("write.step.unit", "MM");
  STEPControl_Writer writer;
  const std::string out = argv[1], tmp = out + ".part";
  if (writer.Transfer(wing, STEPControl_AsIs) != IFSelect_RetDone ||
      writer.Write(tmp.c_str()) != IFSelect_RetDone || std::rename(tmp.c_str(), out.c_str()) != 0) {
    std::remove(tmp.c_str());
    std::cerr << "make_wing: " << out << ": cannot write the STEP file\n";
    return 1;
  }
  std::cout << "make_wing: wrote " << out << "\n";
  return 0;
}
