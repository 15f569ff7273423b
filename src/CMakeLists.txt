# SPDX-License-Identifier: GPL-3.0-or-later
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_executable(afsm afsm.cpp)
target_include_directories(afsm SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(afsm PRIVATE CGAL::Advancing_front_surface_mesher Boost::program_options
                                   nlohmann_json::nlohmann_json yaml-cpp ${AFSM_OCCT_LIBRARIES})
target_compile_options(afsm PRIVATE ${AFSM_WARNING_FLAGS})
target_compile_definitions(afsm PRIVATE AFSM_VERSION="${PROJECT_VERSION}")
install(TARGETS afsm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
