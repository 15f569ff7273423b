# SPDX-License-Identifier: GPL-3.0-or-later
# A project of a user: it knows the package only through its installed config.
cmake_minimum_required(VERSION 3.20)
project(afsm_consumer LANGUAGES CXX)
find_package(Advancing_front_surface_mesher 0.1 REQUIRED)
get_target_property(inc CGAL::Advancing_front_surface_mesher INTERFACE_INCLUDE_DIRECTORIES)
message(STATUS "Advancing_front_surface_mesher headers: ${inc}")
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Advancing_front_surface_mesher)
