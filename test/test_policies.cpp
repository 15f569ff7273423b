// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Front priorities, the uniform size specification and the detection of optional members.
// Includes the entry header, so that it is compiled on its own in every build.

#include <CGAL/Advancing_front_surface_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/internal/Sizing_traits.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

template <class Priority>
std::vector<std::size_t> order(const Priority& p, std::vector<AFSM::Front_side_info> sides) {
  std::sort(sides.begin(), sides.end(), [&](const auto& a, const auto& b) { return p(a) < p(b); });
  std::vector<std::size_t> ids;
  for (const auto& s : sides)
    ids.push_back(s.id);
  return ids;
}

// Three sides of nearly the same length (one slightly shorter but young) and one long side.
const std::vector<AFSM::Front_side_info> front{
    {1.00, 1.0, 0, 10}, {0.98, 1.0, 7, 11}, {1.01, 1.0, 3, 12}, {2.5, 1.0, 1, 13}};

struct Bare_sizing { // the required members only
  double spacing(const K::Point_3&) const { return 2.0; }
  double min_spacing() const { return 0.5; }
};

} // namespace

TEST_CASE("Shortest_side_first takes the shortest side, ties by id", "[priority]") {
  CHECK(order(AFSM::Shortest_side_first(), front) == std::vector<std::size_t>{11, 10, 12, 13});
  const AFSM::Shortest_side_first p;
  CHECK(p({1.0, 1.0, 5, 1}) < p({1.0, 1.0, 0, 2}));
}

TEST_CASE("Old_sides_first takes the oldest side of the shortest length class", "[priority]") {
  const AFSM::Old_sides_first p(1.25);
  // 0.98, 1.00 and 1.01 share class 0: they go by age (10 entered at step 0, 12 at step 3,
  // 11 at step 7), before the long side.
  CHECK(p.length_class(front[0]) == 0);
  CHECK(p.length_class(front[1]) == 0);
  CHECK(p.length_class(front[3]) == 4);
  CHECK(order(p, front) == std::vector<std::size_t>{10, 12, 11, 13});
  // A very fine class ratio separates them again: shortest first.
  CHECK(order(AFSM::Old_sides_first(1.001), front) == std::vector<std::size_t>{11, 10, 12, 13});
  // Classes are relative to the local target: the same ratio means the same class.
  CHECK(p.length_class({0.01, 0.01, 0, 0}) == p.length_class({10.0, 10.0, 0, 1}));
  CHECK_THROWS_WITH(AFSM::Old_sides_first(1.0), Catch::Contains("above 1"));
}

TEST_CASE("uniform size specification", "[sizing]") {
  const AFSM::Uniform_mesh_size_3<K> s(0.25);
  CHECK(s.spacing(K::Point_3(1, 2, 3)) == 0.25);
  CHECK(s.min_spacing() == 0.25);
  CHECK(s.min_spacing(CGAL::Bbox_3(0, 0, 0, 1, 1, 1)) == 0.25);
  const Eigen::Vector3d v = Eigen::Vector3d(1, 2, 2).normalized() * 0.25;
  CHECK(std::sqrt(v.dot(s.metric(K::Point_3(0, 0, 0)) * v)) == Approx(1.0));
  CHECK_THROWS_WITH(AFSM::Uniform_mesh_size_3<K>(-1.0), Catch::Contains("positive"));
  CHECK_THROWS(AFSM::Uniform_mesh_size_3<K>(std::nan("")));
}

TEST_CASE("optional members of a size specification are detected", "[sizing]") {
  STATIC_REQUIRE(AFSM::internal::Has_metric<AFSM::Uniform_mesh_size_3<K>, K::Point_3>::value);
  STATIC_REQUIRE_FALSE(AFSM::internal::Has_metric<Bare_sizing, K::Point_3>::value);
  STATIC_REQUIRE(AFSM::internal::Has_box_min_spacing<AFSM::Uniform_mesh_size_3<K>>::value);
  CHECK(AFSM::internal::min_spacing_in(Bare_sizing(), CGAL::Bbox_3(0, 0, 0, 1, 1, 1)) == 0.5);
}

TEST_CASE("the default visitor accepts the native index types and never stops", "[visitor]") {
  AFSM::Default_mesher_visitor v;
  v.on_face_started(AFSM::Brep_3::Face_index(0));
  v.on_edge_discretized(AFSM::Brep_3::Edge_index(3), 12);
  v.on_triangle_created(AFSM::Brep_3::Face_index(0), 0, 1, 2);
  v.on_face_finished(AFSM::Brep_3::Face_index(0), true);
  CHECK_FALSE(v.stop_requested());
}
