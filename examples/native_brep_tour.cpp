// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Builds the package's native test shapes, validates each B-rep and prints what it holds,
// through the BrepMeshingTraits_3 interface only: faces with their surface type, orientation,
// loops and parameter box; edges with their curve type and length; and the surface area.

#include <CGAL/Advancing_front_surface_mesher.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
using Traits = AFSM::Native_brep_traits_3<>;

namespace {

// Area of a face by the midpoint rule over its parameter box, keeping the cells whose centre is
// inside the loops (even-odd rule on the sampled parameter polygons).
double face_area(const Traits& t, Traits::Face_index f) {
  std::vector<std::vector<Traits::Point_2>> polys;
  for (std::size_t l = 0; l < t.number_of_loops(f); ++l) {
    std::vector<Traits::Point_2> poly;
    for (auto c : t.loop(f, l)) {
      const auto [t0, t1] = t.parameter_range(t.edge(c));
      for (int k = 0; k < 64; ++k) {
        const double s = k / 64.0;
        poly.push_back(
            t.parameter_point(c, t.is_reversed(c) ? t1 + (t0 - t1) * s : t0 + (t1 - t0) * s));
      }
    }
    polys.push_back(poly);
  }
  auto inside = [&](const Traits::Point_2& p) {
    bool in = false;
    for (const auto& poly : polys)
      for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
        if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
            p.x() <
                (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) +
                    poly[i].x())
          in = !in;
    return in;
  };
  const AFSM::Parameter_box b = t.parameter_bounds(f);
  const int n = 300;
  const double du = b.u.length() / n, dv = b.v.length() / n;
  double area = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Traits::Point_2 uv(b.u.min + (i + 0.5) * du, b.v.min + (j + 0.5) * dv);
      if (!inside(uv))
        continue;
      const auto e = t.evaluate(f, uv, 1);
      area += std::sqrt(CGAL::cross_product(e.du, e.dv).squared_length()) * du * dv;
    }
  return area;
}

bool tour(const char* name, const AFSM::Brep_3& brep) {
  const Traits t(brep);
  const AFSM::Brep_validation_report report = AFSM::validate_brep(t);
  std::printf("%s: %zu faces, %zu edges, %zu vertices, %s\n", name, t.number_of_faces(),
              t.number_of_edges(), t.number_of_vertices(), report.is_valid() ? "valid" : "INVALID");
  if (!report.is_valid())
    std::printf("%s", report.to_string().c_str());
  double total = 0;
  for (auto f : t.faces()) {
    const AFSM::Parameter_box b = t.parameter_bounds(f);
    const double a = face_area(t, f);
    total += a;
    std::printf("  face %zu: %-9s %s, %zu loop(s), u [%.4g, %.4g] v [%.4g, %.4g], area %.5g\n",
                f.id(), t.surface_type(f).c_str(), t.is_reversed(f) ? "reversed" : "forward ",
                t.number_of_loops(f), b.u.min, b.u.max, b.v.min, b.v.max, a);
  }
  for (auto e : t.edges()) {
    const auto [t0, t1] = t.parameter_range(e);
    int uses = 0;
    bool seam = false;
    for (auto c : t.coedges(e)) {
      ++uses;
      seam = seam || t.is_seam(c);
    }
    std::printf("  edge %zu: %-16s length %.5g, %d use(s)%s\n", e.id(), t.curve_type(e).c_str(),
                t.arc_length(e, t0, t1), uses, seam ? ", seam" : "");
  }
  std::printf("  surface area %.6g\n", total);
  return report.is_valid();
}

} // namespace

int main() {
  bool ok = true;
  ok &= tour("box 2 x 1 x 0.5", AFSM::make_box(AFSM::Vec3(0, 0, 0), AFSM::Vec3(2, 1, 0.5)));
  ok &= tour("cylinder r 1 h 2", AFSM::make_cylinder(1, 2));
  ok &= tour("sphere r 1", AFSM::make_sphere(1));
  ok &= tour("torus R 3 r 1", AFSM::make_torus(3, 1));
  ok &= tour("trimmed NURBS patch with a hole", AFSM::make_trimmed_nurbs_patch_with_hole());
  ok &= tour("NURBS patch stretched 500:1", AFSM::make_stretched_nurbs_patch(500));
  ok &= tour("NURBS body", AFSM::make_nurbs_body());
  std::printf("%s\n", ok ? "all B-reps valid" : "some B-reps are INVALID");
  return ok ? 0 : 1;
}
