// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The two front priorities of the paper (section 3, figure 5) on a large planar face: the
// number of front sides over the triangulation, recorded by a visitor, and the run time.
// Usage: front_priorities [SIZE] [HISTORY.csv]

#include <CGAL/Advancing_front_surface_mesher.h>

#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

// Records the front size of face 0 after every triangle.
struct Front_history : AFSM::Default_mesher_visitor {
  std::vector<std::size_t> sides;
  template <class Face>
  void on_front_size(Face f, std::size_t, std::size_t n) {
    if (f.id() == 0)
      sides.push_back(n);
  }
};

template <class Priority>
Front_history run(const AFSM::Native_brep_traits_3<>& t, double size, const Priority& p,
                  double& seconds) {
  Front_history h;
  Mesh m;
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::advancing_front_surface_mesh(t, size, m,
                                     AFSM::parameters::front_priority(p).visitor(std::ref(h)));
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return h;
}

int main(int argc, char** argv) {
  const double size = argc > 1 ? std::atof(argv[1]) : 0.01;
  const std::string csv = argc > 2 ? argv[2] : "front_history.csv";
  const AFSM::Brep_3 plate = AFSM::make_box(AFSM::Vec3(0, 0, 0), AFSM::Vec3(2, 1, 0.05));
  const AFSM::Native_brep_traits_3<> t(plate);
  double s_old = 0, s_short = 0;
  const Front_history old_first = run(t, size, AFSM::Old_sides_first(), s_old);
  const Front_history shortest = run(t, size, AFSM::Shortest_side_first(), s_short);
  auto peak = [](const Front_history& h) {
    std::size_t p = 0;
    for (std::size_t n : h.sides)
      p = std::max(p, n);
    return p;
  };
  std::printf("plate 2 x 1 at size %g, face 0: %zu triangles\n", size, old_first.sides.size());
  std::printf("  Old_sides_first:     peak front %zu sides, whole run %.3f s\n", peak(old_first),
              s_old);
  std::printf("  Shortest_side_first: peak front %zu sides, whole run %.3f s\n", peak(shortest),
              s_short);
  std::printf("  run time ratio old/shortest: %.2f\n", s_old / s_short);
  std::ofstream os(csv);
  os << "step,old_sides_first,shortest_side_first\n";
  const std::size_t n = std::max(old_first.sides.size(), shortest.sides.size());
  for (std::size_t i = 0; i < n; ++i)
    os << i + 1 << "," << (i < old_first.sides.size() ? std::to_string(old_first.sides[i]) : "")
       << "," << (i < shortest.sides.size() ? std::to_string(shortest.sides[i]) : "") << "\n";
  std::printf("  front-size history written to %s\n", csv.c_str());
  return peak(old_first) < peak(shortest) ? 0 : 1;
}
