// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Throughput and memory of the mesher on a native shape at a uniform size, single thread:
//   afsm_bench_native sphere|torus|nurbs SIZE [OUTPUT.msh]
// prints one JSON line: triangles, seconds of the meshing call, triangles per second, peak
// heap bytes during the call (counted by the global operator new) and per output triangle,
// and the quality figures (median gamma, share of edges within [0.707, 1.414] x SIZE).

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/IO/write_mesh.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <malloc.h>
#include <new>
#include <string>
#include <vector>

namespace {
std::atomic<std::size_t> g_current{0}, g_peak{0};
void count_in(void* p) {
  if (!p)
    return;
  const std::size_t now = g_current += malloc_usable_size(p);
  std::size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
}
} // namespace

void* operator new(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p)
    throw std::bad_alloc();
  count_in(p);
  return p;
}
void operator delete(void* p) noexcept {
  if (p)
    g_current -= malloc_usable_size(p);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  operator delete(p);
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void operator delete[](void* p) noexcept {
  operator delete(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  operator delete(p);
}

namespace AFSM = CGAL::Advancing_front_surface_mesher;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s sphere|torus|nurbs SIZE [OUTPUT.msh]\n", argv[0]);
    return 2;
  }
  const std::string shape = argv[1];
  const double h = std::atof(argv[2]);
  AFSM::Brep_3 b;
  if (shape == "sphere")
    b = AFSM::make_sphere(1);
  else if (shape == "torus")
    b = AFSM::make_torus(3, 1);
  else if (shape == "nurbs")
    b = AFSM::make_nurbs_patch(AFSM::make_wavy_nurbs_surface());
  else {
    std::fprintf(stderr, "unknown shape %s\n", shape.c_str());
    return 2;
  }
  const AFSM::Native_brep_traits_3<> t(b);
  Mesh m;
  auto patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  const std::size_t base = g_current.load();
  g_peak = base;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = CGAL::advancing_front_surface_mesh(
      t, h, m, AFSM::parameters::maximum_number_of_triangles(1e9).face_patch_map(patch));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double peak = double(g_peak.load() - base);
  std::vector<double> g;
  for (auto f : m.faces()) {
    std::array<AFSM::Vec3, 3> p;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      p[k++] = AFSM::Vec3(m.point(v).x(), m.point(v).y(), m.point(v).z());
    g.push_back(AFSM::internal::gamma_quality(p[0], p[1], p[2]));
  }
  std::nth_element(g.begin(), g.begin() + g.size() / 2, g.end());
  std::size_t in = 0;
  for (auto e : m.edges()) {
    const double l =
        std::sqrt(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
    in += l >= h / std::sqrt(2.0) && l <= h * std::sqrt(2.0);
  }
  std::printf(
      "{\"mesher\": \"afsm\", \"shape\": \"%s\", \"size\": %g, \"ok\": %s, \"triangles\": %zu, "
      "\"seconds\": %.3f, \"triangles_per_second\": %.0f, \"peak_heap_bytes\": %.0f, "
      "\"bytes_per_triangle\": %.1f, \"median_gamma\": %.4f, \"conformity\": %.4f, "
      "\"seconds_triangulate\": %.3f, \"seconds_enhance\": %.3f, \"seconds_merge\": %.3f}\n",
      shape.c_str(), h, r.is_success() ? "true" : "false", r.triangles, s, r.triangles / s, peak,
      peak / r.triangles, g[g.size() / 2], double(in) / m.number_of_edges(), r.seconds_triangulate,
      r.seconds_enhance, r.seconds_merge);
  if (argc > 3)
    AFSM::write_mesh(argv[3], m, patch);
  return r.is_success() ? 0 : 1;
}
