# SPDX-License-Identifier: GPL-3.0-or-later
find_package(Catch2 2 REQUIRED)
include(Catch)

# One executable keeps the number of heavy translation units (Eigen, CGAL, Catch2) small.
add_executable(afsm_tests test_main.cpp test_curves.cpp test_surfaces.cpp test_brep.cpp
                          test_policies.cpp
                          test_mesher.cpp)
target_link_libraries(afsm_tests PRIVATE CGAL::Advancing_front_surface_mesher Catch2::Catch2)
target_compile_options(afsm_tests PRIVATE ${AFSM_WARNING_FLAGS})
catch_discover_tests(afsm_tests)

# A project outside this tree finds the installed package and links it.
add_test(NAME consumer_project
         COMMAND ${CMAKE_COMMAND} -DAFSM_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)

if(AFSM_WITH_OCCT)
  # The OpenCASCADE adapter; its corpus tests skip with a message where ../shared/data is absent.
  add_executable(afsm_occt_tests test_main.cpp test_occt.cpp)
  target_include_directories(afsm_occt_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(afsm_occt_tests PRIVATE CGAL::Advancing_front_surface_mesher Catch2::Catch2
                                                ${AFSM_OCCT_LIBRARIES})
  target_compile_options(afsm_occt_tests PRIVATE ${AFSM_WARNING_FLAGS})
  target_compile_definitions(afsm_occt_tests PRIVATE
                             AFSM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  catch_discover_tests(afsm_occt_tests)
endif()
