// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Nanoseconds per spacing() query of the size specifications, for growing numbers of sources.
// Sources are spread over a cube whose side grows with the cube root of their number, so that
// about the same share of the points is refined at every count (printed).
// Then the meshing slowdown each causes: a sphere meshed at the same target size through each
// specification, time per triangle relative to the uniform size.
// Usage: afsm_bench_sizing [queries]

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Cartesian_background_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Minimum_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Source_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Tetrahedral_background_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Uniform_mesh_size_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;

template <class Size>
double ns_per_query(const Size& s, const std::vector<P>& q, double& sink) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const P& p : q)
    sink += CGAL::to_double(s.spacing(p));
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(q.size());
}

// A block of n^3 cubes of side `cell` from `lo`, six tetrahedra each, every node of size h.
AFSM::Tetrahedral_background_mesh_size_3<K> block_grid(int n, double lo, double cell, double h,
                                                       double stretch) {
  using Grid = AFSM::Tetrahedral_background_mesh_size_3<K>;
  return Grid::block(
      P(lo, lo, lo), cell, n,
      [&](const P& p) {
        Grid::Node node{p, h, {}};
        if (stretch > 1)
          node.stretching.push_back({K::Vector_3(1, 0, 0), stretch});
        return node;
      },
      h);
}

template <class Size>
void mesh_row(const char* name, const AFSM::Native_brep_traits_3<>& t, const Size& size,
              double& uniform_us) {
  CGAL::Surface_mesh<P> m;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = CGAL::advancing_front_surface_mesh(t, size, m);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double us = 1e6 * s / double(m.number_of_faces());
  if (uniform_us == 0)
    uniform_us = us;
  std::printf("| %s | %zu | %s | %.3f | %.2f | %.2f |\n", name, std::size_t(m.number_of_faces()),
              r.is_success() ? "yes" : "no", s, us, us / uniform_us);
}

int main(int argc, char** argv) {
  const std::size_t queries = argc > 1 ? std::size_t(std::atol(argv[1])) : 1000000;
  double sink = 0;
  std::printf("| specification | sources | ns per query | queries finer than the background |\n");
  std::printf("|---|---|---|---|\n");
  {
    const AFSM::Uniform_mesh_size_3<K> u(1.0);
    std::vector<P> q(queries, P(0, 0, 0));
    std::printf("| uniform | 0 | %.1f | 0 |\n", ns_per_query(u, q, sink));
  }
  for (std::size_t n : {10u, 1000u, 100000u}) {
    CGAL::Random rnd(1);
    // About one source per 1000 unit cubes; reach about 5 units.
    const double side = 10 * std::cbrt(double(n));
    AFSM::Source_mesh_size_3<K> s(10.0);
    auto rp = [&] {
      return P(rnd.get_double(0, side), rnd.get_double(0, side), rnd.get_double(0, side));
    };
    for (std::size_t i = 0; i < n; ++i) {
      const P a = rp();
      const double delta = rnd.get_double(1, 3), r1 = rnd.get_double(0, 1);
      const double r2 = r1 + rnd.get_double(0.5, 1.5);
      if (i % 3 == 0)
        s.insert_point_source(a, delta, r1, r2);
      else if (i % 3 == 1)
        s.insert_line_source(a, P(a.x() + 2, a.y() + 1, a.z()), delta, r1, r2);
      else
        s.insert_triangle_source(a, P(a.x() + 2, a.y(), a.z()), P(a.x(), a.y() + 2, a.z()), delta,
                                 r1, r2);
    }
    std::vector<P> q;
    q.reserve(queries);
    for (std::size_t i = 0; i < queries; ++i)
      q.push_back(rp());
    s.spacing(q[0]); // builds the index
    // The share of query points some source refines, on a sample.
    std::size_t hits = 0;
    const std::size_t sample = std::min<std::size_t>(queries, 10000);
    for (std::size_t i = 0; i < sample; ++i)
      hits += s.spacing(q[i]) < 10.0;
    std::printf("| sources (point, line, triangle) | %zu | %.1f | %.2f |\n", n,
                ns_per_query(s, q, sink), double(hits) / double(sample));
  }
  {
    // A 26^3 block of cubes, six tetrahedra each (105 456), one stretching per node.
    const int n = 26;
    const auto g = block_grid(n, 0, 1, 0.5, 3.0);

    CGAL::Random rnd(2);
    std::vector<P> random, walk;
    for (std::size_t i = 0; i < queries; ++i) {
      random.push_back(P(rnd.get_double(0, n), rnd.get_double(0, n), rnd.get_double(0, n)));
      // A front's queries: small steps along a path through the grid.
      const double t = double(i) / double(queries);
      walk.push_back(P(n * t, 0.5 * n + 5 * std::sin(40 * t), 0.5 * n + 5 * std::cos(40 * t)));
    }
    std::printf("| tetrahedral grid, random points | %zu tetrahedra | %.1f | |\n",
                g.number_of_tetrahedra(), ns_per_query(g, random, sink));
    std::printf("| tetrahedral grid, points along a path | %zu tetrahedra | %.1f | |\n",
                g.number_of_tetrahedra(), ns_per_query(g, walk, sink));
  }
  {
    // About a million leaves: a slab of size 0.005 graded through the unit cube.
    using Cartesian = AFSM::Cartesian_background_mesh_size_3<K>;
    const auto t0 = std::chrono::steady_clock::now();
    const Cartesian c(CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 0.1, 0.2,
                      {{CGAL::Bbox_3(0, 0, 0.45, 1, 1, 0.5), 0.005}});
    const double build =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CGAL::Random rnd(4);
    std::vector<P> q;
    for (std::size_t i = 0; i < queries; ++i)
      q.push_back(P(rnd.get_double(0, 1), rnd.get_double(0, 1), rnd.get_double(0, 1)));
    std::printf("| Cartesian background, random points (built in %.1f s) | %zu leaves | %.1f | |\n",
                build, c.number_of_leaves(), ns_per_query(c, q, sink));
  }
  {
    const AFSM::Brep_3 sphere = AFSM::make_sphere(1);
    const AFSM::Native_brep_traits_3<> t(sphere);
    const double h = 0.01;
    std::printf("\n| sphere (radius 1) meshed through | triangles | all faces meshed | s | "
                "µs per triangle | slowdown |\n|---|---|---|---|---|---|\n");
    double uniform_us = 0;
    mesh_row("uniform size 0.01", t, h, uniform_us);
    CGAL::Random rnd(5);
    AFSM::Source_mesh_size_3<K> sources(h);
    for (int i = 0; i < 1000; ++i)
      sources.insert_point_source(
          P(rnd.get_double(-1, 1), rnd.get_double(-1, 1), rnd.get_double(-1, 1)), 0.5 * h, 0.0,
          0.02);
    mesh_row("1000 point sources (0.005 near each), background 0.01", t, sources, uniform_us);
    mesh_row("tetrahedral grid, 105 456 tetrahedra, size 0.01 at every node", t,
             block_grid(26, -1.3, 2.6 / 26, h, 1.0), uniform_us);
    mesh_row("tetrahedral grid, size 0.01 stretched 2:1 along x", t,
             block_grid(26, -1.3, 2.6 / 26, h, 2.0), uniform_us);
    // Cells of 0.08 around the sphere (about 20 000 leaves), size 0.01 at every corner.
    const AFSM::Cartesian_background_mesh_size_3<K> cartesian(
        CGAL::Bbox_3(-1.3, -1.3, -1.3, 1.3, 1.3, 1.3), h, 0.2,
        {{CGAL::Bbox_3(-1.1, -1.1, -1.1, 1.1, 1.1, 1.1), 0.1}});
    char name[128];
    std::snprintf(name, sizeof name, "Cartesian background, %zu leaves, size 0.01 everywhere",
                  cartesian.number_of_leaves());
    mesh_row(name, t, cartesian, uniform_us);
    mesh_row("minimum of the uniform size and the 1000 sources", t,
             AFSM::Minimum_mesh_size_3<AFSM::Uniform_mesh_size_3<K>, AFSM::Source_mesh_size_3<K>>(
                 AFSM::Uniform_mesh_size_3<K>(h), sources),
             uniform_us);
  }
  std::fprintf(stderr, "(checksum %g)\n", sink);
}
