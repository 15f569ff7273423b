// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the tests: seeded random numbers and finite differences.

#ifndef CGAL_AFSM_TEST_SUPPORT_H
#define CGAL_AFSM_TEST_SUPPORT_H

#include <CGAL/Advancing_front_surface_mesher/Types.h>

#include <random>

namespace afsm_test {

namespace AFSM = CGAL::Advancing_front_surface_mesher;

/// Fixed seed: a failing sample is the same on every run.
class Random {
public:
  explicit Random(unsigned seed = 12345) : m_gen(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(m_gen); }
  AFSM::Vec3 unit_vector() {
    std::normal_distribution<double> n;
    AFSM::Vec3 v(n(m_gen), n(m_gen), n(m_gen));
    return v.normalized();
  }

private:
  std::mt19937 m_gen;
};

/// Central difference of f at t with step h.
template <class F>
auto central_difference(const F& f, double t, double h) {
  return ((f(t + h) - f(t - h)) / (2 * h)).eval();
}

} // namespace afsm_test

#endif
