# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(Advancing_front_surface_mesher VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AFSM_BUILD_TESTS "Build the Catch2 tests" ON)
option(AFSM_BUILD_EXAMPLES "Build the examples" ON)
option(AFSM_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(AFSM_WITH_MPI "Build the MPI driver" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# CGAL brings Boost and GMP/MPFR; Eigen is used for the small linear algebra of the geometry.
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(Advancing_front_surface_mesher INTERFACE)
add_library(CGAL::Advancing_front_surface_mesher ALIAS Advancing_front_surface_mesher)
target_compile_features(Advancing_front_surface_mesher INTERFACE cxx_std_17)
target_include_directories(
  Advancing_front_surface_mesher
  INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Advancing_front_surface_mesher INTERFACE CGAL::CGAL Boost::boost
                                                               Eigen3::Eigen)

install(TARGETS Advancing_front_surface_mesher EXPORT Advancing_front_surface_mesherTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(AFSM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Advancing_front_surface_mesher)
install(EXPORT Advancing_front_surface_mesherTargets NAMESPACE CGAL:: DESTINATION ${AFSM_CMAKE_DIR})
configure_package_config_file(
  cmake/Advancing_front_surface_mesherConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Advancing_front_surface_mesherConfig.cmake
  INSTALL_DESTINATION ${AFSM_CMAKE_DIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/Advancing_front_surface_mesherConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Advancing_front_surface_mesherConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Advancing_front_surface_mesherConfigVersion.cmake
        DESTINATION ${AFSM_CMAKE_DIR})

# Warnings for the project's own targets; the headers are compiled by every test, so a warning in
# them shows up here. -Werror is an option (CI sets it) so that a newer compiler does not break a
# user's build.
option(AFSM_WERROR "Treat warnings in the project's own targets as errors" OFF)
set(AFSM_WARNING_FLAGS -Wall -Wextra -Wpedantic)
if(AFSM_WERROR)
  list(APPEND AFSM_WARNING_FLAGS -Werror)
endif()

# Sanitizer builds: AFSM_SANITIZE=address,undefined instruments every target built here (the
# headers through the tests and the tool). OpenCASCADE, CGAL's libraries and the system's are not
# instrumented; test/lsan.supp holds the suppressions proven to be inside them.
set(AFSM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
if(AFSM_SANITIZE)
  # -O1: the instrumented headers compile several times slower at -O2; GCC's flow analysis under
  # the sanitizers reports uninitialized members inside libstdc++'s <regex> that are not.
  add_compile_options(-fsanitize=${AFSM_SANITIZE} -fno-omit-frame-pointer -O1
                      -fno-sanitize-recover=all -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=${AFSM_SANITIZE})
endif()

# Invariant checks in an optimized build, as a Debug build has them: ON keeps the package's (and
# CGAL's) preconditions and assertions, EXPENSIVE adds CGAL_CHECK_EXPENSIVE (whole-structure
# checks, such as the front's consistency at the end of each face). .ci/run's sanitizer build
# is the checking build (ON).
set(AFSM_CHECK_INVARIANTS OFF CACHE STRING "Keep assertions in optimized builds: OFF, ON or EXPENSIVE")
if(AFSM_CHECK_INVARIANTS)
  # CGAL_DEBUG: CGAL's checks whatever NDEBUG says; the standard assert and Eigen's stay off.
  add_compile_definitions(CGAL_DEBUG)
  if(AFSM_CHECK_INVARIANTS STREQUAL "EXPENSIVE")
    add_compile_definitions(CGAL_CHECK_EXPENSIVE)
  endif()
endif()

# The OpenCASCADE adapter, the CAD readers and the afsm tool are built wherever what they need
# is installed; a status line names what is missing where it is not.
find_package(OpenCASCADE QUIET)
find_package(Boost 1.74 QUIET COMPONENTS program_options)
find_package(nlohmann_json 3 QUIET)
find_package(yaml-cpp QUIET)
set(afsm_occt_missing)
if(NOT OpenCASCADE_FOUND)
  list(APPEND afsm_occt_missing "OpenCASCADE (libocct-*-dev)")
endif()
if(NOT TARGET Boost::program_options)
  list(APPEND afsm_occt_missing "Boost.Program_options (libboost-program-options-dev)")
endif()
if(NOT nlohmann_json_FOUND)
  list(APPEND afsm_occt_missing "nlohmann_json (nlohmann-json3-dev)")
endif()
if(NOT yaml-cpp_FOUND)
  list(APPEND afsm_occt_missing "yaml-cpp (libyaml-cpp-dev)")
endif()
if(afsm_occt_missing)
  set(afsm_occt_default OFF)
else()
  set(afsm_occt_default ON)
endif()
option(AFSM_WITH_OCCT "Build the OpenCASCADE adapter, the CAD readers and the afsm tool"
       ${afsm_occt_default})
if(afsm_occt_missing)
  string(REPLACE ";" ", " afsm_occt_missing "${afsm_occt_missing}")
  if(AFSM_WITH_OCCT)
    message(WARNING "AFSM_WITH_OCCT is ON but ${afsm_occt_missing} not found: the OpenCASCADE "
                    "adapter, the CAD readers and the afsm tool are skipped")
  else()
    message(STATUS "Not found: ${afsm_occt_missing}; the OpenCASCADE adapter, the CAD readers "
                   "and the afsm tool are not built")
  endif()
  set(AFSM_WITH_OCCT OFF)
endif()
if(AFSM_WITH_OCCT)
  message(STATUS "OpenCASCADE ${OpenCASCADE_VERSION}: the adapter, the CAD readers and the afsm "
                 "tool are built")
  # What the adapter and the readers need: geometry, topology, healing, STEP and IGES.
  set(AFSM_OCCT_LIBRARIES TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKMesh
                          TKShHealing TKXSBase TKSTEPBase TKSTEP TKIGES)
endif()
if(AFSM_WITH_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(WARNING "AFSM_WITH_MPI is ON but MPI was not found: the MPI driver is skipped")
    set(AFSM_WITH_MPI OFF)
  endif()
endif()

if(AFSM_WITH_OCCT)
  # The afsm tool: the command line through Boost.Program_options, the report through nlohmann::json.
  add_subdirectory(src)
endif()
if(AFSM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(AFSM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(AFSM_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
