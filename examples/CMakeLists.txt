# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(native_brep_tour native_brep_tour.cpp)
target_link_libraries(native_brep_tour PRIVATE CGAL::Advancing_front_surface_mesher)
target_compile_options(native_brep_tour PRIVATE ${AFSM_WARNING_FLAGS})
