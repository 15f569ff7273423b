// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The advancing front's bookkeeping (sides, loops, queue) and the triangle measures the
// per-face steps share.

#include <CGAL/Advancing_front_surface_mesher/internal/Advancing_front.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Triangle_quality.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace AFSM = CGAL::Advancing_front_surface_mesher;
using AFSM::Vec2;
using AFSM::Vec3;
using AFSM::internal::no_id;
using Front = AFSM::internal::Advancing_front<double>;

namespace {

// The loop 0 -> 1 -> 2 -> 3 -> 0 of n sides, each queued with key `keys[i]`.
Front loop(std::uint32_t n, const std::vector<double>& keys) {
  Front f;
  f.reset_nodes(n);
  for (std::uint32_t i = 0; i < n; ++i)
    f.queue(f.add(i, (i + 1) % n), keys[i]);
  return f;
}

std::vector<std::uint32_t> drain(Front& f) {
  std::vector<std::uint32_t> order;
  while (auto s = f.pop())
    order.push_back(*s);
  return order;
}

AFSM::internal::Face_node node_with_normal(const Vec3& n) {
  return {Vec2::Zero(), Vec3::Zero(), AFSM::internal::no_vertex, n};
}

} // namespace

TEST_CASE("a front loop knows its sides, their neighbours and its length") {
  Front f = loop(4, {0, 0, 0, 0});
  REQUIRE(f.size() == 4);
  REQUIRE(f.is_valid());
  const std::uint32_t s12 = f.find(1, 2);
  REQUIRE(s12 != no_id);
  CHECK(f.find(2, 1) == no_id); // sides are directed
  CHECK(f.previous_node(s12) == 0);
  CHECK(f.next_node(s12) == 3);
  CHECK(f.loop_length(s12, 100) == 4);
  CHECK(f.loop_length(s12, 2) == 3); // counted up to the limit, then one more
  for (std::uint32_t i = 0; i < 4; ++i)
    CHECK(f.on_front(i));
}

TEST_CASE("a triangle on a front side replaces it by the two others") {
  // Closing corner 1 of the square: side (0, 1) and (1, 2) go, (0, 2) comes.
  Front f = loop(4, {0, 0, 0, 0});
  f.kill(f.find(0, 1));
  f.kill(f.find(1, 2));
  const std::uint32_t s02 = f.add(0, 2);
  REQUIRE(f.is_valid());
  CHECK(f.size() == 3);
  CHECK(f.peak_size() == 4);
  CHECK(!f.on_front(1));
  CHECK(f.loop_length(s02, 100) == 3);
  CHECK(f.previous_node(s02) == 3);
  CHECK(f.next_node(s02) == 3); // a loop of three sides: both neighbours are its third node
  const auto live = f.live_sides();
  REQUIRE(live.size() == 3);
  CHECK(live.back() == std::array<std::uint32_t, 2>{0, 2});
}

TEST_CASE("the front hands out its live sides by key, ties by age") {
  Front f = loop(5, {2.0, 1.0, 2.0, 0.5, 1.0});
  f.kill(3); // lazily dropped from the queue
  CHECK(drain(f) == std::vector<std::uint32_t>{1, 4, 0, 2});
  CHECK(f.queue_empty());
}

TEST_CASE("deferred sides come back once, and only those still alive") {
  Front f = loop(4, {0, 1, 2, 3});
  REQUIRE(drain(f).size() == 4);
  for (std::uint32_t s : {2u, 0u, 3u})
    f.defer(s);
  f.kill(0);
  f.requeue_deferred([](std::uint32_t s) { return -double(s); });
  CHECK(!f.has_deferred());
  CHECK(drain(f) == std::vector<std::uint32_t>{3, 2});
}

TEST_CASE("a queue full of dead sides is compacted without changing the order") {
  // Many sides made and killed (as a front advancing over a large face does) leave far more
  // queue entries than live sides: the front drops the dead ones when it pops.
  Front f;
  f.reset_nodes(3000);
  std::vector<std::uint32_t> kept;
  for (std::uint32_t i = 0; i + 1 < 3000; ++i) {
    const std::uint32_t s = f.add(i, i + 1);
    f.queue(s, double((i * 7919) % 3001));
    if (i % 500 == 0)
      kept.push_back(s);
    else
      f.kill(s);
  }
  std::sort(kept.begin(), kept.end(),
            [](std::uint32_t a, std::uint32_t b) { return (a * 7919) % 3001 < (b * 7919) % 3001; });
  CHECK(drain(f) == kept);
  REQUIRE(f.is_valid());
}

TEST_CASE("node slots are made for a tried node and given back") {
  Front f = loop(3, {0, 0, 0});
  f.push_node();
  CHECK(!f.on_front(3));
  f.pop_node();
  f.push_node();
  f.queue(f.add(2, 3), 0);
  CHECK(f.on_front(3));
  CHECK(f.is_valid());
}

TEST_CASE("triangle shape measures: equilateral 1, degenerate 0, metric-mapped") {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0.5, std::sqrt(3.0) / 2, 0);
  CHECK(AFSM::internal::gamma_quality(a, b, c) == Approx(1.0));
  CHECK(AFSM::internal::gamma_quality(a, b, Vec3(2, 0, 0)) == Approx(0.0).margin(1e-15));
  CHECK(AFSM::internal::best_quality_with_angle(M_PI / 3) == Approx(1.0));
  CHECK(AFSM::internal::isosceles_quality(std::sqrt(3.0) / 2) == Approx(1.0));
  CHECK(AFSM::internal::corner_angle(a, b, c) == Approx(M_PI / 3));
  // A triangle squeezed by 10 in y is equilateral in the metric that stretches y by 10.
  const Vec3 squeezed(0.5, std::sqrt(3.0) / 20, 0);
  CHECK(AFSM::internal::gamma_quality(a, b, squeezed) < 0.2);
  const Eigen::Matrix3d m = Eigen::Vector3d(1, 100, 1).asDiagonal();
  CHECK(AFSM::internal::mapped_quality(a, b, squeezed, m) == Approx(1.0));
  AFSM::internal::Local_metric iso;
  iso.anisotropic = false;
  CHECK(AFSM::internal::metric_quality(a, b, squeezed, iso) ==
        Approx(AFSM::internal::gamma_quality(a, b, squeezed)));
}

TEST_CASE("orientation and the corner-normal test") {
  CHECK(AFSM::internal::left_turn(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)));
  CHECK(!AFSM::internal::left_turn(Vec2(0, 0), Vec2(0, 1), Vec2(1, 0)));
  CHECK(!AFSM::internal::left_turn(Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)));  // collinear
  const Vec3 up(0, 0, 1), tilted = Vec3(std::sin(1.4), 0, std::cos(1.4)); // 80 degrees off
  const auto n_up = node_with_normal(up), n_tilted = node_with_normal(tilted);
  const auto pole = node_with_normal(Vec3::Zero()); // a pole's node has no normal: not counted
  const Vec3 nt(0, 0, 2);
  CHECK(AFSM::internal::faces_every_corner(nt, n_up, n_up, pole, 0.5));
  CHECK(!AFSM::internal::faces_every_corner(nt, n_up, n_tilted, n_up, 0.5));
  CHECK(AFSM::internal::faces_every_corner(nt, n_up, n_tilted, n_up, 0.1));
  CHECK(!AFSM::internal::faces_every_corner(-nt, n_up, n_up, pole, 0.0));
  AFSM::internal::Face_node p = n_up, q = n_up;
  CHECK(!AFSM::internal::same_vertex(p, q)); // interior nodes have no mesh vertex yet
  p.vertex = q.vertex = 7;
  CHECK(AFSM::internal::same_vertex(p, q));
  CHECK(AFSM::internal::edge_key(3, 9) == AFSM::internal::edge_key(9, 3));
}

TEST_CASE("a side given twice breaks the front's precondition where invariants are checked") {
  Front f = loop(3, {0, 0, 0});
#if defined(CGAL_NO_PRECONDITIONS)
  WARN("preconditions compiled out (NDEBUG): configure with -DAFSM_CHECK_INVARIANTS=ON to run "
       "this check");
  CHECK(f.find(0, 1) != no_id);
#else
  CHECK_THROWS_AS(f.add(0, 1), CGAL::Precondition_exception);
  CHECK_THROWS_AS(f.add(1, 1), CGAL::Precondition_exception);
  CHECK(f.is_valid()); // a refused side leaves the front as it was
#endif
}
