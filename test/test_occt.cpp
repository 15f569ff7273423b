// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The OpenCASCADE adapter: reading by extension with clear errors, the traits against
// OpenCASCADE's own evaluation, and meshes of small corpus models (skipped without
// ../shared/data).

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/Cad_distance.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/OCCT_brep_traits.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/OCCT_brep_traits_3.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/read_cad.h>
#include <CGAL/Advancing_front_surface_mesher/Rasterization/Rasterize_brep.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <Geom2d_Ellipse.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <Geom_BSplineCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <gp_Ax22d.hxx>
#include <Geom_SphericalSurface.hxx>
#include <gp_Circ.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRep_Builder.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <gp_Pln.hxx>
#include <gp_Pnt.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include "../src/Auto_sizing.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "test_mesh_quality.h"

namespace AFSM = CGAL::Advancing_front_surface_mesher;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Traits = AFSM::OCCT_brep_traits_3<>;

// The name before `_3` was added stays for one release, as the same type.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
static_assert(std::is_same_v<AFSM::OCCT_brep_traits<>, Traits>);
#pragma GCC diagnostic pop

namespace {

std::string corpus(const std::string& name) {
  return std::string(AFSM_SHARED_DATA_DIR) + "/cad/" + name;
}
bool have_corpus() {
  return std::ifstream(corpus("MANIFEST.tsv")).good();
}

double diagonal(const TopoDS_Shape& s) {
  Bnd_Box b;
  BRepBndLib::Add(s, b);
  double x0, y0, z0, x1, y1, z1;
  b.Get(x0, y0, z0, x1, y1, z1);
  return std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
}

} // namespace

TEST_CASE("reading reports the file and the reason", "[occt][errors]") {
  CHECK_THROWS_WITH(AFSM::read_cad("no/such/file.step"),
                    Catch::Contains("no/such/file.step: cannot open"));
  const std::string garbage = "afsm_test_garbage.step";
  std::ofstream(garbage) << "this is not STEP\n";
  CHECK_THROWS_WITH(AFSM::read_cad(garbage), Catch::Contains(garbage));
  std::remove(garbage.c_str());
  const std::string unknown = "afsm_test_unknown.xyz";
  std::ofstream(unknown) << "x\n";
  CHECK_THROWS_WITH(AFSM::read_cad(unknown), Catch::Contains("unknown CAD format"));
  std::remove(unknown.c_str());
}

TEST_CASE("the adapter agrees with OpenCASCADE's own evaluation", "[occt]") {
  if (!have_corpus()) {
    WARN("skipped: " << corpus("") << " is absent");
    return;
  }
  const TopoDS_Shape s = AFSM::read_cad(corpus("screw.step"));
  const Traits t(s);
  CHECK(t.number_of_faces() == 10);
  for (auto f : t.faces()) {
    const auto b = t.parameter_bounds(f);
    const TopoDS_Face& face = t.occt_face(f);
    const Handle(Geom_Surface) surf = BRep_Tool::Surface(face);
    for (int i = 1; i < 4; ++i) {
      const double u = b.u.min + b.u.length() * i / 4, v = b.v.min + b.v.length() * i / 4;
      const gp_Pnt p = surf->Value(u, v);
      CHECK(std::sqrt(CGAL::squared_distance(t.point(f, K::Point_2(u, v)),
                                             K::Point_3(p.X(), p.Y(), p.Z()))) < 1e-12);
      // Projection of a point moved off the surface returns to it.
      const auto n = t.normal(f, K::Point_2(u, v));
      const auto q = t.point(f, K::Point_2(u, v)) + 1e-3 * n;
      const auto r = t.project(f, q, K::Point_2(u + 1e-3 * b.u.length(), v));
      REQUIRE(r.success);
      CHECK(r.distance == Approx(1e-3).epsilon(1e-3));
    }
  }
  for (auto e : t.edges())
    if (!t.is_degenerate(e)) {
      const auto [t0, t1] = t.parameter_range(e);
      const double len = t.arc_length(e, t0, t1);
      CHECK(len > 0);
      CHECK(t.arc_length(e, t0, t.parameter_at_arc_length(e, t0, 0.5 * len)) ==
            Approx(0.5 * len).epsilon(1e-8));
    }
}

TEST_CASE("small corpus models mesh closed, valid and free of self-intersections",
          "[occt][corpus]") {
  if (!have_corpus()) {
    WARN("skipped: " << corpus("") << " is absent");
    return;
  }
  for (const char* name : {"cone.brep", "torus.brep", "screw.step", "kurbelwelle.stp"}) {
    INFO(name);
    const TopoDS_Shape s = AFSM::read_cad(corpus(name));
    const Traits t(s);
    INFO(AFSM::validate_brep(t).to_string());
    REQUIRE(AFSM::validate_brep(t).is_valid());
    Mesh m;
    const auto r = CGAL::advancing_front_surface_mesh(t, diagonal(s) / 60, m);
    for (const auto& f : r.faces)
      INFO(f.reason);
    CHECK(r.is_success());
    CHECK(CGAL::is_closed(m));
    CHECK(PMP::is_outward_oriented(m));
    CHECK_FALSE(PMP::does_self_intersect(m));
  }
}

TEST_CASE("a tube whose wall is thinner than its chords sag is refined along the whole wall",
          "[occt][repair]") {
  // At a size twenty times the radius the curvature sets the triangles across; the outer
  // wall's chords sink into the bore wherever they span too wide an arc, not only where the
  // first mesh happened to cross (refining only around the crossings left 57 pairs, 22 with
  // the thin-face rule). The bore, of a thirtieth of the size, had three sides around at the
  // curvature's floor (a sixteenth of the size) and its front stalled; six at least now.
  const double length = 300;
  const TopoDS_Shape outer = BRepPrimAPI_MakeCylinder(1.5875, length).Shape();
  const TopoDS_Shape bore =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -1), gp_Dir(0, 0, 1)), 1.08, length + 2).Shape();
  const TopoDS_Shape tube = BRepAlgoAPI_Cut(outer, bore).Shape();
  const Traits t(tube);
  REQUIRE(t.number_of_faces() == 4);
  for (bool thin : {false, true}) {
    Mesh m;
    const auto r =
        CGAL::advancing_front_surface_mesh(t, 35.0, m, AFSM::parameters::refine_thin_faces(thin));
    INFO("thin-face rule " << thin << ": pairs found " << r.intersecting_pairs_found << ", rounds "
                           << r.repair_rounds);
    CHECK(r.is_success());
    CHECK(CGAL::is_closed(m));
    CHECK_FALSE(PMP::does_self_intersect(m));
    CHECK(r.intersecting_pairs_left == 0);
    CHECK(r.fallback_faces() == 0);
    const double worst = afsm_test::poor_triangles(m, 0.3).second;
    INFO("worst gamma " << worst);
    CHECK(worst > 0.3);
  }
}

TEST_CASE("a sphere cut by a plane just beside its poles is meshed on its side of the plane",
          "[occt]") {
  // The cut circle passes 0.025 from both poles and misses the seam (left on the kept side): in
  // parameter space the one closed edge turns through half a period near each pole, and a
  // boundary chord across that turn took in a cap beyond the plane (at size 3 nodes 0.46 past it).
  const double r = 10, offset = 0.025;
  const TopoDS_Shape sphere =
      BRepPrimAPI_MakeSphere(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1), gp_Dir(-1, 0, 0)), r).Shape();
  const TopoDS_Shape beyond =
      BRepPrimAPI_MakeBox(gp_Pnt(offset, -2 * r, -2 * r), 2 * r, 4 * r, 4 * r).Shape();
  const Traits t(BRepAlgoAPI_Cut(sphere, beyond).Shape());
  REQUIRE(t.number_of_faces() == 2);
  for (double size : {2.0, 3.0, 7.0}) {
    Mesh m;
    const auto res = CGAL::advancing_front_surface_mesh(t, size, m);
    double farthest = -r;
    for (auto v : m.vertices())
      farthest = std::max(farthest, m.point(v).x());
    INFO("size " << size << ", farthest vertex at x = " << farthest);
    CHECK(res.is_success());
    CHECK(CGAL::is_closed(m));
    CHECK_FALSE(PMP::does_self_intersect(m));
    CHECK(farthest <= offset + 1e-6);
  }
}

TEST_CASE("a cone's apex keeps the size of the triangles around it", "[occt][thin]") {
  // At the apex the seam's two sides meet on the degenerate edge: the metric there, sought along
  // the pole's line in the parameter plane, was a guess from the face's centre (a fiftieth of the
  // size), and the thin-strip pass graded the seam down to it: 50 nodes within one size of the
  // apex and a fan of slivers (gamma 0.19) around it.
  const double size = 12;
  // Apex first along the seam (the surface's reference radius 0) and apex last.
  for (const TopoDS_Shape& cone :
       {BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 0, 300), gp_Dir(0, 0, -1)), 0, 100, 300).Shape(),
        BRepPrimAPI_MakeCone(100, 0, 300).Shape()}) {
    const Traits t(cone);
    REQUIRE(t.number_of_faces() == 2);
    Mesh m;
    const auto r = CGAL::advancing_front_surface_mesh(t, size, m);
    CHECK(r.is_success());
    CHECK(CGAL::is_closed(m));
    double shortest = size;
    for (auto e : m.edges())
      shortest = std::min(shortest, PMP::edge_length(e, m));
    const double worst = afsm_test::poor_triangles(m, 0.3).second;
    INFO("shortest edge " << shortest << ", worst gamma " << worst << ", thin-strip zones "
                          << r.thin_strip_zones);
    CHECK(shortest > size / 8);
    CHECK(worst > 0.3);
  }
}

namespace {
std::string wing() {
  return std::string(AFSM_SOURCE_DIR) + "/examples/data/wing.step";
}
} // namespace

TEST_CASE("the bundled wing is read with its unit, scaled and meshed closed", "[occt]") {
  const AFSM::Cad_model m = AFSM::read_cad_model(wing());
  CHECK(m.format == "STEP");
  CHECK(m.file_unit.find("illimetre") != std::string::npos);
  CHECK(m.unit_in_metres == Approx(1e-3));
  CHECK(m.solids == 1);
  CHECK(m.faces == 4);
  CHECK(m.free_edges == 0);
  CHECK(m.diagonal == Approx(std::sqrt(1000.0 * 1000 + 3000.0 * 3000 + 120.0 * 120)).epsilon(0.01));
  AFSM::Cad_read_options o;
  o.scale = 0.001;
  const AFSM::Cad_model metres = AFSM::read_cad_model(wing(), o);
  CHECK(metres.diagonal == Approx(m.diagonal / 1000).epsilon(1e-6));
  CHECK(metres.unit_in_metres == Approx(1.0));
  Mesh mesh;
  const auto r = CGAL::advancing_front_surface_mesh(Traits(metres.shape), 0.05, mesh);
  CHECK(r.is_success());
  CHECK(r.boundary_edges == 0);
  CHECK(PMP::is_outward_oriented(mesh));
}

TEST_CASE("unsewn faces are sewn so that their meshes conform", "[occt]") {
  // The six faces of a box, each with its own edges: an IGES-like face soup.
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(2, 3, 4).Shape();
  BRep_Builder b;
  // Each face written and read back on its own gets edges of its own.
  TopoDS_Compound separate;
  b.MakeCompound(separate);
  for (TopExp_Explorer f(box, TopAbs_FACE); f.More(); f.Next()) {
    std::stringstream ss;
    BRepTools::Write(f.Current(), ss);
    TopoDS_Shape copy;
    BRepTools::Read(copy, ss, b);
    b.Add(separate, copy);
  }
  const std::string path = "afsm_test_soup.brep";
  BRepTools::Write(separate, path.c_str());
  AFSM::Cad_read_options never;
  never.sew = AFSM::Cad_read_options::Sewing::never;
  const AFSM::Cad_model raw = AFSM::read_cad_model(path, never);
  CHECK(raw.free_edges == 24);
  const AFSM::Cad_model sewn = AFSM::read_cad_model(path);
  std::remove(path.c_str());
  CHECK(sewn.sewn);
  CHECK(sewn.free_edges == 0);
  Mesh mesh;
  const auto r = CGAL::advancing_front_surface_mesh(Traits(sewn.shape), 0.5, mesh);
  CHECK(r.is_success());
  CHECK(r.boundary_edges == 0);
}

TEST_CASE("wireframe beside the faces sets no size", "[occt][rasterization]") {
  // A 2 x 3 x 4 box and, in the same file, a construction edge two million long: the sizes
  // follow the box, not the edge (taken with it, the relative sizes are a million times too
  // coarse and the automatic size's background asks for more cells than it may hold).
  BRep_Builder b;
  TopoDS_Compound c;
  b.MakeCompound(c);
  b.Add(c, BRepPrimAPI_MakeBox(2, 3, 4).Shape());
  b.Add(c, BRepBuilderAPI_MakeEdge(gp_Pnt(-1e6, 0, 0), gp_Pnt(1e6, 0, 0)).Edge());
  const std::string path = "afsm_test_wireframe.brep";
  BRepTools::Write(c, path.c_str());
  const AFSM::Cad_model m = AFSM::read_cad_model(path);
  std::remove(path.c_str());
  CHECK(m.diagonal == Approx(std::sqrt(29.0)).epsilon(1e-3));
  const Traits brep(m.shape);
  const AFSM::Rasterization_parameters p{m.diagonal / 500, m.diagonal / 40, 0.26};
  const AFSM::Brep_rasterization r = AFSM::rasterize_brep(brep, p);
  CHECK(r.curve_boxes > 0);
  const CGAL::Bbox_3 e = AFSM::raster_extent(r);
  CHECK(e.xmin() > -1);
  CHECK(e.xmax() < 3);
  const auto bg = AFSM::make_cartesian_background<K>(r, p.max_length, 0.3);
  CHECK(bg.spacing(K::Point_3(1, 1.5, 2)) <= p.max_length + 1e-9);
}

TEST_CASE("a cavity touching the outer shell is found and removed; one inside is kept", "[occt]") {
  // A 10 mm cube with two cavities: one strictly inside, one sharing the plane x = 0.
  const TopoDS_Shape outer = BRepPrimAPI_MakeBox(10, 10, 10).Shape();
  const TopoDS_Shape inside = BRepPrimAPI_MakeBox(gp_Pnt(4, 4, 4), 2, 2, 2).Shape();
  const TopoDS_Shape touching = BRepPrimAPI_MakeBox(gp_Pnt(0, 1, 1), 2, 2, 2).Shape();
  auto shell_of = [](const TopoDS_Shape& s) {
    return TopoDS::Shell(TopExp_Explorer(s, TopAbs_SHELL).Current());
  };
  BRep_Builder b;
  TopoDS_Solid solid;
  b.MakeSolid(solid);
  b.Add(solid, shell_of(outer));
  b.Add(solid, shell_of(inside).Reversed());
  b.Add(solid, shell_of(touching).Reversed());
  const std::vector<AFSM::Stray_cavity> c = AFSM::stray_cavities(solid);
  REQUIRE(c.size() == 1);
  CHECK(c[0].solid == 0);
  CHECK(c[0].shell == 2);
  CHECK(c[0].faces == std::vector<std::size_t>{12, 13, 14, 15, 16, 17});
  const std::string path = "afsm_test_cavities.brep";
  BRepTools::Write(solid, path.c_str());
  const AFSM::Cad_model m = AFSM::read_cad_model(path);
  AFSM::Cad_read_options keep;
  keep.remove_stray_cavities = false;
  const AFSM::Cad_model kept = AFSM::read_cad_model(path, keep);
  std::remove(path.c_str());
  CHECK(m.cavities_removed == 1);
  CHECK(m.shells == 2);
  CHECK(m.faces == 12);
  CHECK(kept.cavities_removed == 0);
  CHECK(kept.stray_cavities.size() == 1);
  CHECK(kept.shells == 3);
  // What is left meshes as a valid solid with its inner cavity.
  Mesh mesh;
  const auto r = CGAL::advancing_front_surface_mesh(Traits(m.shape), 1.0, mesh);
  CHECK(r.is_success());
  CHECK(CGAL::is_closed(mesh));
  CHECK_FALSE(PMP::does_self_intersect(mesh));
}

TEST_CASE("solids are selected by id; a missing one is named", "[occt]") {
  if (!have_corpus()) {
    WARN("skipped: " << corpus("") << " is absent");
    return;
  }
  AFSM::Cad_read_options o;
  o.solids = {0, 2};
  const AFSM::Cad_model m = AFSM::read_cad_model(corpus("as1_oc_214.stp"), o);
  CHECK(m.solids == 2);
  o.solids = {99};
  CHECK_THROWS_WITH(AFSM::read_cad_model(corpus("as1_oc_214.stp"), o),
                    Catch::Contains("no solid 99"));
}

TEST_CASE("a face without a surface is named", "[occt][errors]") {
  BRep_Builder b;
  TopoDS_Face f;
  b.MakeFace(f);
  TopoDS_Compound c;
  b.MakeCompound(c);
  b.Add(c, f);
  CHECK_THROWS_WITH(Traits(c), Catch::Contains("face 0: no surface"));
}

TEST_CASE("a loop that passes a pole without its degenerate edge gets one, as a CAD repair",
          "[occt][robustness]") {
  // A quarter of the unit sphere's northern half; its wire rebuilt without the pole's
  // degenerate edge: closed in 3D (both meridians end at the pole vertex), not in (u, v).
  Handle(Geom_SphericalSurface) sphere = new Geom_SphericalSurface(gp_Ax3(), 1.0);
  const double hp = M_PI / 2;
  const TopoDS_Face full = BRepBuilderAPI_MakeFace(sphere, 0, hp, 0, hp, 1e-7);
  BRepBuilderAPI_MakeWire wire;
  std::size_t dropped = 0;
  for (TopExp_Explorer e(full, TopAbs_EDGE); e.More(); e.Next()) {
    if (BRep_Tool::Degenerated(TopoDS::Edge(e.Current()))) {
      ++dropped;
      continue;
    }
    wire.Add(TopoDS::Edge(e.Current()));
  }
  REQUIRE(dropped == 1);
  REQUIRE(wire.IsDone());
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(sphere, wire.Wire(), true);
  const Traits t(face);
  REQUIRE(t.repairs().size() == 1);
  CHECK_THAT(t.repairs()[0], Catch::Contains("degenerate edge") && Catch::Contains("pole"));
  CHECK(AFSM::validate_brep(t).is_valid());
  Mesh m;
  const AFSM::Mesher_result r = CGAL::advancing_front_surface_mesh(t, 0.1, m);
  REQUIRE(r.is_success());
  CHECK_FALSE(PMP::does_self_intersect(m));
  std::size_t at_pole = 0;
  for (auto v : m.vertices())
    at_pole += (m.point(v) - K::Point_3(0, 0, 1)).squared_length() < 1e-14;
  CHECK(at_pole == 1);
  // The sphere as OpenCASCADE makes it keeps its degenerate edges: nothing to mend.
  CHECK(Traits(BRepPrimAPI_MakeSphere(1.0).Shape()).repairs().empty());
}

TEST_CASE("a parameter curve far from its edge is rebuilt from the edge, as a CAD repair",
          "[occt][robustness]") {
  // A unit disk whose boundary's parameter curve is an ellipse through the circle's ends:
  // 0.05 off the edge halfway, five hundred thousand times its tolerance.
  const TopoDS_Edge circle = BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(), 1.0));
  TopoDS_Face disk = BRepBuilderAPI_MakeFace(BRepBuilderAPI_MakeWire(circle).Wire(), true);
  TopoDS_Edge e = TopoDS::Edge(TopExp_Explorer(disk, TopAbs_EDGE).Current());
  BRep_Builder().UpdateEdge(e, new Geom2d_Ellipse(gp_Ax22d(), 1.0, 0.95), disk, 1e-7);
  const Traits t(disk);
  REQUIRE(t.repairs().size() == 1);
  CHECK_THAT(t.repairs()[0], Catch::Contains("parameter curve rebuilt"));
  CHECK(AFSM::validate_brep(t).is_valid());
  Mesh m;
  REQUIRE(CGAL::advancing_front_surface_mesh(t, 0.1, m).is_success());
  CHECK_FALSE(PMP::does_self_intersect(m));
}

TEST_CASE("a spike that returns to its vertex within the tolerance is dropped, as a CAD repair",
          "[occt][robustness]") {
  // A unit square whose loop, at corner a (tolerance 1e-3), runs out to a vertex 2.2e-4 away
  // and back along a second edge: a hair of no width that no front can close.
  BRep_Builder b;
  const auto vertex = [&](double x, double y) {
    TopoDS_Vertex v;
    b.MakeVertex(v, gp_Pnt(x, y, 0), 1e-7);
    return v;
  };
  const TopoDS_Vertex a = vertex(0, 0), c1 = vertex(1, 0), c2 = vertex(1, 1), c3 = vertex(0, 1),
                      tip = vertex(2e-4, 1e-4);
  TopoDS_Wire w;
  b.MakeWire(w);
  for (const auto& [from, to] : {std::pair{a, c1}, {c1, c2}, {c2, c3}, {c3, a}, {a, tip}, {tip, a}})
    b.Add(w, BRepBuilderAPI_MakeEdge(from, to).Edge());
  b.UpdateVertex(a, 1e-3);
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(gp_Pln(), w, true);
  const Traits t(face);
  REQUIRE(t.repairs().size() == 1);
  CHECK_THAT(t.repairs()[0], Catch::Contains("spike") && Catch::Contains("dropped"));
  CHECK(t.loop(Traits::Face_index(0), 0).size() == 4);
  CHECK(AFSM::validate_brep(t).is_valid());
  Mesh m;
  const AFSM::Mesher_result r = CGAL::advancing_front_surface_mesh(t, 0.1, m);
  REQUIRE(r.is_success());
  CHECK_FALSE(PMP::does_self_intersect(m));
  CHECK(std::abs(PMP::area(m) - 1.0) < 1e-9);
  // The square without the spike: nothing to mend.
  CHECK(Traits(BRepBuilderAPI_MakeFace(gp_Pln(), 0, 1, 0, 1).Face()).repairs().empty());
}

TEST_CASE("an edge's curve that leaves its face is rebuilt from the face, as a CAD repair",
          "[occt][robustness]") {
  // A unit square whose side y = 0 has a 3D curve bowing 0.02 above the plane (within its
  // tolerance, 0.03), at the same parameters as the side's parameter curve.
  TopoDS_Face face = BRepBuilderAPI_MakeFace(gp_Pln(), 0, 1, 0, 1).Face();
  TopoDS_Edge side;
  for (TopExp_Explorer x(face, TopAbs_EDGE); x.More(); x.Next()) {
    double t0, t1;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(x.Current()), t0, t1);
    if (c->Value(t0).Y() == 0 && c->Value(t1).Y() == 0)
      side = TopoDS::Edge(x.Current());
  }
  REQUIRE_FALSE(side.IsNull());
  double t0, t1;
  const Handle(Geom_Curve) line = BRep_Tool::Curve(side, t0, t1);
  TColgp_Array1OfPnt poles(1, 3);
  poles(1) = line->Value(t0);
  poles(2) = gp_Pnt(0.5, 0, 0.04);
  poles(3) = line->Value(t1);
  TColStd_Array1OfReal knots(1, 2);
  knots(1) = t0;
  knots(2) = t1;
  TColStd_Array1OfInteger mults(1, 2);
  mults(1) = mults(2) = 3;
  BRep_Builder().UpdateEdge(side, new Geom_BSplineCurve(poles, knots, mults, 2), 0.03);
  const Traits t(face);
  REQUIRE(t.repairs().size() == 1);
  CHECK_THAT(t.repairs()[0], Catch::Contains("curve rebuilt from its faces"));
  Mesh m;
  REQUIRE(CGAL::advancing_front_surface_mesh(t, 0.1, m).is_success());
  // Every node on the plane, the side's included: the faces, not the curve, are the surface.
  double worst = 0;
  for (auto v : m.vertices())
    worst = std::max(worst, std::abs(m.point(v).z()));
  CHECK(worst < 1e-9);
  CHECK(std::abs(PMP::area(m) - 1.0) < 1e-9);
}

TEST_CASE("a parameter curve that strays from an edge its other face follows is rebuilt",
          "[occt][robustness]") {
  // A unit box; on one face, the parameter curve of one side bows 0.02 into the face (a bump
  // within the side's raised tolerance, 0.03), while the other face follows the side.
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(1, 1, 1).Shape();
  TopTools_IndexedDataMapOfShapeListOfShape faces_of;
  TopExp::MapShapesAndAncestors(box, TopAbs_EDGE, TopAbs_FACE, faces_of);
  const TopoDS_Edge side = TopoDS::Edge(faces_of.FindKey(1));
  const TopoDS_Face face = TopoDS::Face(faces_of.FindFromIndex(1).First());
  double t0, t1;
  const Handle(Geom2d_Curve) line = BRep_Tool::CurveOnSurface(side, face, t0, t1);
  gp_Pnt2d a, mid, b;
  gp_Vec2d d;
  line->D1(0.5 * (t0 + t1), mid, d);
  a = line->Value(t0);
  b = line->Value(t1);
  TColgp_Array1OfPnt2d poles(1, 3);
  poles(1) = a;
  poles(2) = mid.Translated(0.04 * gp_Vec2d(-d.Y(), d.X()).Normalized());
  poles(3) = b;
  TColStd_Array1OfReal knots(1, 2);
  knots(1) = t0;
  knots(2) = t1;
  TColStd_Array1OfInteger mults(1, 2);
  mults(1) = mults(2) = 3;
  BRep_Builder().UpdateEdge(side, new Geom2d_BSplineCurve(poles, knots, mults, 2), face, 0.03);
  const Traits t(box);
  REQUIRE(t.repairs().size() == 1);
  CHECK_THAT(t.repairs()[0],
             Catch::Contains("edge 0: parameter curve rebuilt") && Catch::Contains("strayed"));
  // Both faces' parameter curves now map onto the side.
  for (auto c : t.coedges(Traits::Edge_index(0))) {
    const double tm = 0.5 * (t0 + t1);
    const auto on_face = t.point(t.face(c), t.parameter_point(c, tm));
    CHECK(CGAL::squared_distance(on_face, t.point(Traits::Edge_index(0), tm)) < 1e-12);
  }
  Mesh m;
  REQUIRE(CGAL::advancing_front_surface_mesh(t, 0.1, m).is_success());
  CHECK(CGAL::is_closed(m));
  CHECK_FALSE(PMP::does_self_intersect(m));
}

TEST_CASE("rasterization groups by STEP names, solids and faces, with their own lengths",
          "[occt][rasterization]") {
  // Two solids named Housing (a box, one face named Housing_bottom) and Sensor_probe.
  const AFSM::Cad_model m =
      AFSM::read_cad_model(std::string(AFSM_SOURCE_DIR) + "/test/data/two_parts.step");
  REQUIRE(m.solid_names == std::vector<std::string>{"Housing", "Sensor_probe"});
  CHECK(std::count(m.face_names.begin(), m.face_names.end(), "Housing_bottom") == 1);
  const Traits brep(m.shape);
  const AFSM::Rasterization_parameters p{0.5, 10, 0.3};
  using afsm_tool::resolve_groups;
  const auto probe = resolve_groups({"probe;names=Sensor*;lmax=1"}, m, brep, p);
  REQUIRE(probe.size() == 1);
  CHECK(probe[0].name == "probe");
  CHECK(probe[0].faces.size() == 3);
  CHECK(probe[0].parameters.max_length == 1);
  CHECK(probe[0].parameters.min_length == 0.5);
  CHECK(resolve_groups({"solids=0"}, m, brep, p)[0].faces.size() == 6);
  CHECK(resolve_groups({"names=Housing_bottom"}, m, brep, p)[0].faces.size() == 1);
  CHECK(resolve_groups({"e;edges=0-2;angle=5"}, m, brep, p)[0].edges.size() == 3);
  using E = afsm_tool::Usage_error;
  CHECK_THROWS_MATCHES(resolve_groups({"x;faces=1;color=red"}, m, brep, p), E,
                       Catch::Message("--group 'x;faces=1;color=red': unknown key 'color' "
                                      "(faces, edges, solids, names, lmin, lmax, angle)"));
  CHECK_THROWS_WITH(resolve_groups({"x"}, m, brep, p), Catch::Contains("selects nothing"));
  CHECK_THROWS_WITH(resolve_groups({"names=Nope"}, m, brep, p),
                    Catch::Contains("no solid or face is named 'Nope'"));
  CHECK_THROWS_WITH(resolve_groups({"solids=5"}, m, brep, p), Catch::Contains("no solid 5"));
  CHECK_THROWS_WITH(resolve_groups({"faces=0;lmin=-1"}, m, brep, p),
                    Catch::Contains("lmin must be a positive number"));
  CHECK_THROWS_WITH(resolve_groups({"faces=0;lmin=5;lmax=2"}, m, brep, p),
                    Catch::Contains("Lmax must be at least Lmin"));
  // The group's lengths reach the background: fine on the probe, coarse on the housing.
  const auto c = AFSM::make_cartesian_background<K>(AFSM::rasterize_brep(brep, p, probe), 10, 0.3);
  CHECK(c.spacing(K::Point_3(64, 10, 15)) <= 1 + 1e-9);
  CHECK(c.spacing(K::Point_3(20, 10, 10)) > 3);
}

TEST_CASE("the distance to the CAD is exact on a curved face and past a face's boundary",
          "[occt][distance]") {
  namespace AFSM = CGAL::Advancing_front_surface_mesher;
  const double r = 2;
  const TopoDS_Shape sphere = BRepPrimAPI_MakeSphere(r).Shape();
  // Points at radius r + 0.01 k: their distance to the sphere is 0.01 k, whatever the face's
  // tessellation; the triangles' centroids lie inside, their distance known too.
  std::vector<std::array<double, 3>> points;
  std::vector<double> expected;
  for (int k = 0; k < 6; ++k) {
    const double t = 0.3 + 0.4 * k, p = 0.2 + 0.5 * k, rk = r + 0.01 * k;
    points.push_back(
        {rk * std::sin(t) * std::cos(p), rk * std::sin(t) * std::sin(p), rk * std::cos(t)});
    expected.push_back(0.01 * k);
  }
  const std::vector<std::array<std::size_t, 3>> triangles{{0, 1, 2}, {3, 4, 5}};
  const AFSM::Cad_distance d = AFSM::cad_distance(sphere, points, triangles);
  CHECK(d.vertex_samples == 6);
  CHECK(d.centroid_samples == 2);
  CHECK(d.vertex_max == Approx(0.05).margin(1e-9));
  double max_centroid = 0, sum2 = 0;
  for (const auto& t : triangles) {
    std::array<double, 3> c{};
    for (std::size_t v : t)
      for (int i = 0; i < 3; ++i)
        c[i] += points[v][i] / 3;
    const double dc = std::abs(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) - r);
    max_centroid = std::max(max_centroid, dc);
    sum2 += dc * dc;
  }
  for (double e : expected)
    sum2 += e * e;
  CHECK(d.centroid_max == Approx(max_centroid).margin(1e-9));
  CHECK(d.rms == Approx(std::sqrt(sum2 / 8)).margin(1e-9));

  // A point beside a box's face, off its edge: the nearest point is on the edge.
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(1, 1, 1).Shape();
  const std::vector<std::array<double, 3>> beyond{{1.3, 0.5, 1.4}, {0.5, 0.5, 1.0}, {0.2, 0.2, 1}};
  const AFSM::Cad_distance e = AFSM::cad_distance(box, beyond, {{0, 1, 2}});
  CHECK(e.vertex_max == Approx(0.5).margin(1e-9));
}
