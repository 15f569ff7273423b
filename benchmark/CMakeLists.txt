# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks (AFSM_BUILD_BENCHMARKS=ON, Release): not part of ctest. See README.md.
add_executable(afsm_bench_native Performance/native_throughput.cpp)
target_link_libraries(afsm_bench_native PRIVATE CGAL::Advancing_front_surface_mesher)
target_compile_options(afsm_bench_native PRIVATE ${AFSM_WARNING_FLAGS})
add_executable(afsm_bench_sizing Sizing/sizing_queries.cpp)
target_link_libraries(afsm_bench_sizing PRIVATE CGAL::Advancing_front_surface_mesher)
target_compile_options(afsm_bench_sizing PRIVATE ${AFSM_WARNING_FLAGS})
