// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The paper's failing case (section 3, figures 7-9): a NURBS patch whose parametrization is
// stretched 500:1, meshed with the standard and with the improved ideal point, with the
// counters that show where the standard method's Newton iteration diverges.
// Usage: stretched_ideal_point [SIZE] [OUTPUT_PREFIX]

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/IO/write_mesh.h>

#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <cstdlib>
#include <string>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv) {
  const double size = argc > 1 ? std::atof(argv[1]) : 0.1;
  const std::string prefix = argc > 2 ? argv[2] : "stretched";
  const AFSM::Brep_3 patch = AFSM::make_stretched_nurbs_patch(500);
  const AFSM::Native_brep_traits_3<> t(patch);
  bool improved_ok = false;
  std::array<AFSM::Ideal_point_statistics, 2> history;
  for (auto method : {AFSM::Ideal_point_method::standard, AFSM::Ideal_point_method::improved}) {
    const char* name = method == AFSM::Ideal_point_method::standard ? "standard" : "improved";
    Mesh m;
    auto fp = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
    const auto r = CGAL::advancing_front_surface_mesh(
        t, size, m, AFSM::parameters::ideal_point_method(method).face_patch_map(fp));
    const auto& s = r.ideal_point;
    std::printf(
        "%-8s ideal point: %s, %zu triangles; %zu ideal points, %zu Newton steps, %zu restarts, "
        "%zu 3D fallbacks, %zu not converged\n",
        name, r.is_success() ? "meshed" : "FAILED", r.triangles, s.calls, s.newton_iterations,
        s.restarts, s.fallbacks, s.failures);
    AFSM::write_mesh(prefix + "_" + name + ".vtk", m, fp);
    AFSM::write_mesh(prefix + "_" + name + ".off", m, fp);
    history[method == AFSM::Ideal_point_method::standard ? 0 : 1] = s;
    if (method == AFSM::Ideal_point_method::improved)
      improved_ok = r.is_success() && s.failures * 100 <= s.calls;
  }
  // The convergence history: the mean log10 relative residual before each Newton step.
  std::ofstream os(prefix + "_convergence.csv");
  os << "step,standard,standard_samples,improved,improved_samples\n";
  for (std::size_t k = 0; k < history[0].residual_samples.size(); ++k) {
    os << k;
    for (const auto& h : history) {
      const std::size_t n = h.residual_samples[k];
      os << "," << (n ? std::to_string(h.log10_residual_sum[k] / double(n)) : "") << "," << n;
    }
    os << "\n";
  }
  std::printf("meshes: %s_{standard,improved}.{vtk,off}; convergence: %s_convergence.csv\n",
              prefix.c_str(), prefix.c_str());
  return improved_ok ? 0 : 1;
}
