// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The OpenCASCADE adapter: reading by extension with clear errors, the traits against
// OpenCASCADE's own evaluation, and meshes of small corpus models (skipped without
// ../shared/data).

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/OCCT_brep_traits.h>
#include <CGAL/Advancing_front_surface_mesher/OCCT/read_cad.h>

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <BRepBndLib.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <TopoDS.hxx>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Traits = AFSM::OCCT_brep_traits<>;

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
