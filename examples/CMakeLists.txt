# SPDX-License-Identifier: GPL-3.0-or-later
foreach(example native_brep_tour mesh_native_sphere front_priorities stretched_ideal_point)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Advancing_front_surface_mesher)
  target_compile_options(${example} PRIVATE ${AFSM_WARNING_FLAGS})
endforeach()

if(AFSM_BUILD_TESTS)
  # Each example is also a test: it exits non-zero when its result is wrong.
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME example_native_brep_tour COMMAND native_brep_tour)
  add_test(NAME example_mesh_native_sphere COMMAND mesh_native_sphere 0.05 ${out}/sphere.msh)
  add_test(NAME example_front_priorities COMMAND front_priorities 0.02 ${out}/front_history.csv)
  add_test(NAME example_stretched_ideal_point COMMAND stretched_ideal_point 0.1 ${out}/stretched)
endif()

if(AFSM_WITH_OCCT)
  # The bundled wing (examples/data/wing.step) is this program's output.
  add_executable(make_wing make_wing.cpp)
  target_include_directories(make_wing SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(make_wing PRIVATE ${AFSM_OCCT_LIBRARIES} TKOffset)
  target_compile_options(make_wing PRIVATE ${AFSM_WARNING_FLAGS})
  if(AFSM_BUILD_TESTS)
    add_test(NAME example_make_wing COMMAND make_wing ${CMAKE_CURRENT_BINARY_DIR}/wing.step)
  endif()
endif()
