# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks (AFSM_BUILD_BENCHMARKS=ON, Release): not part of ctest. See README.md.
add_executable(afsm_bench_native Performance/native_throughput.cpp)
target_link_libraries(afsm_bench_native PRIVATE CGAL::Advancing_front_surface_mesher)
target_compile_options(afsm_bench_native PRIVATE ${AFSM_WARNING_FLAGS})
add_executable(afsm_bench_sizing Sizing/sizing_queries.cpp)
target_link_libraries(afsm_bench_sizing PRIVATE CGAL::Advancing_front_surface_mesher)
target_compile_options(afsm_bench_sizing PRIVATE ${AFSM_WARNING_FLAGS})

# The peers of the comparison driver (compare.py): CGAL's meshers on the OpenCASCADE model, and
# Netgen through nglib when libnglib-dev is installed.
if(AFSM_WITH_OCCT)
  add_executable(afsm_peer_cgal Peers/cgal_peers.cpp Peers/cgal_parametric_delaunay.cpp)
  # Mesh_2 with CGAL's assertions on: a violated one fails a face instead of crashing the run.
  set_source_files_properties(Peers/cgal_parametric_delaunay.cpp PROPERTIES COMPILE_OPTIONS -UNDEBUG)
  target_include_directories(afsm_peer_cgal SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(afsm_peer_cgal PRIVATE CGAL::Advancing_front_surface_mesher
                                               ${AFSM_OCCT_LIBRARIES})
  # GCC 12 sees uninitialized Boost.Graph edges inside Mesh_3's feature detection.
  target_compile_options(afsm_peer_cgal PRIVATE ${AFSM_WARNING_FLAGS} -Wno-maybe-uninitialized)
  find_path(AFSM_NGLIB_INCLUDE netgen/nglib.h)
  find_library(AFSM_NGLIB nglib PATHS /usr/lib/x86_64-linux-gnu/netgen)
  if(AFSM_NGLIB_INCLUDE AND AFSM_NGLIB)
    add_executable(afsm_peer_netgen Peers/netgen_surface.cpp)
    target_include_directories(afsm_peer_netgen SYSTEM PRIVATE ${AFSM_NGLIB_INCLUDE})
    target_link_libraries(afsm_peer_netgen PRIVATE ${AFSM_NGLIB})
    target_compile_features(afsm_peer_netgen PRIVATE cxx_std_17)
  else()
    message(STATUS "nglib not found (libnglib-dev): the Netgen peer is not built")
  endif()
endif()
