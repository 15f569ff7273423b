// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Advancing_front_surface_mesher.h>

#include <cstdio>

namespace AFSM = CGAL::Advancing_front_surface_mesher;

int main() {
  const AFSM::Brep_3 body = AFSM::make_nurbs_body();
  const AFSM::Native_brep_traits_3<> traits(body);
  const bool valid = AFSM::validate_brep(traits).is_valid();
  std::printf("consumer: %zu faces, valid %d\n", traits.number_of_faces(), valid ? 1 : 0);
  return valid ? 0 : 1;
}
