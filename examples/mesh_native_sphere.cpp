// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Meshes a native sphere (one face, a seam and two poles) at a uniform size, checks the result
// and writes it. Usage: mesh_native_sphere [SIZE] [OUTPUT.msh|.off|.vtk|...]

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/IO/write_mesh.h>

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv) {
  const double size = argc > 1 ? std::atof(argv[1]) : 0.05;
  const std::string out = argc > 2 ? argv[2] : "sphere.msh";
  try {
    const AFSM::Brep_3 sphere = AFSM::make_sphere(1.0);
    const AFSM::Native_brep_traits_3<> traits(sphere);
    Mesh mesh;
    auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
    const AFSM::Mesher_result r = CGAL::advancing_front_surface_mesh(
        traits, size, mesh, CGAL::parameters::face_patch_map(patch));
    const bool closed = CGAL::is_closed(mesh);
    const bool outward = closed && PMP::is_outward_oriented(mesh);
    const bool self_intersecting = PMP::does_self_intersect(mesh);
    std::printf("sphere of radius 1 at size %g: %zu triangles, %zu vertices\n", size, r.triangles,
                r.vertices);
    std::printf("  closed %s, outward %s, self-intersections %s, poles collapsed %zu triangles\n",
                closed ? "yes" : "NO", outward ? "yes" : "NO", self_intersecting ? "YES" : "none",
                r.degenerate_triangles_removed);
    std::printf("  ideal points %zu, Newton steps %zu, restarts %zu, 3D fallbacks %zu\n",
                r.ideal_point.calls, r.ideal_point.newton_iterations, r.ideal_point.restarts,
                r.ideal_point.fallbacks);
    std::printf("  time: curves %.3f s, triangulation %.3f s, enhancement %.3f s, merge %.3f s\n",
                r.seconds_discretize, r.seconds_triangulate, r.seconds_enhance, r.seconds_merge);
    AFSM::write_mesh(out, mesh, patch);
    std::printf("  written to %s\n", out.c_str());
    return r.is_success() && closed && outward && !self_intersecting ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mesh_native_sphere: %s\n", e.what());
    return 2;
  }
}
