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
