# SPDX-License-Identifier: GPL-3.0-or-later
find_package(Catch2 2 REQUIRED)
include(Catch)

# One executable keeps the number of heavy translation units (Eigen, CGAL, Catch2) small.
add_executable(afsm_tests test_main.cpp test_curves.cpp test_surfaces.cpp test_brep.cpp
                          test_policies.cpp
                          test_mesher.cpp test_metric.cpp test_sizing.cpp test_rasterization.cpp)
target_link_libraries(afsm_tests PRIVATE CGAL::Advancing_front_surface_mesher Catch2::Catch2)
target_compile_options(afsm_tests PRIVATE ${AFSM_WARNING_FLAGS})
catch_discover_tests(afsm_tests)

# The front's bookkeeping and the triangle measures: light, so built in the sanitizer build too,
# where AFSM_CHECK_INVARIANTS keeps the preconditions that its tests provoke.
add_executable(afsm_front_tests test_main.cpp test_front.cpp)
target_link_libraries(afsm_front_tests PRIVATE CGAL::Advancing_front_surface_mesher Catch2::Catch2)
target_compile_options(afsm_front_tests PRIVATE ${AFSM_WARNING_FLAGS})
catch_discover_tests(afsm_front_tests PROPERTIES LABELS sanitize)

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
                                                ${AFSM_OCCT_LIBRARIES} TKPrim TKBO)
  target_compile_options(afsm_occt_tests PRIVATE ${AFSM_WARNING_FLAGS})
  target_compile_definitions(afsm_occt_tests PRIVATE
                             AFSM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                             AFSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Also run by the sanitizer build of .ci/run (label sanitize). OpenCASCADE has no frame
  # pointers: only the slow unwinder sees past it to the frames test/lsan.supp names (slow on
  # every allocation, so only here).
  if(AFSM_SANITIZE)
    catch_discover_tests(afsm_occt_tests PROPERTIES LABELS sanitize ENVIRONMENT
                         "ASAN_OPTIONS=handle_segv=0:fast_unwind_on_malloc=0:detect_leaks=1")
  else()
    catch_discover_tests(afsm_occt_tests PROPERTIES LABELS sanitize)
  endif()
endif()

# The package's layers: no header includes one of a higher layer (test/check_include_layers.py
# names them), and each header compiles alone, included twice. The headers' objects are built
# by the test, not by every build: 70-odd translation units of CGAL and Eigen.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME include_layers COMMAND ${Python3_EXECUTABLE}
                                       ${CMAKE_CURRENT_SOURCE_DIR}/check_include_layers.py
                                       ${PROJECT_SOURCE_DIR}/include)
endif()
file(GLOB_RECURSE afsm_headers RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/CGAL/Advancing_front_surface_mesher/*.h)
list(APPEND afsm_headers CGAL/Advancing_front_surface_mesher.h)
set(header_sources)
foreach(h ${afsm_headers})
  if(h MATCHES "/OCCT/" AND NOT AFSM_WITH_OCCT)
    continue()
  endif()
  string(MAKE_C_IDENTIFIER ${h} id)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/header_alone/${id}.cpp)
  file(CONFIGURE OUTPUT ${src} CONTENT "#include <${h}>\n#include <${h}>\n")
  list(APPEND header_sources ${src})
endforeach()
add_library(afsm_header_alone OBJECT EXCLUDE_FROM_ALL ${header_sources})
target_link_libraries(afsm_header_alone PRIVATE CGAL::Advancing_front_surface_mesher)
target_compile_options(afsm_header_alone PRIVATE ${AFSM_WARNING_FLAGS})
if(AFSM_WITH_OCCT)
  target_include_directories(afsm_header_alone SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
endif()
add_test(NAME headers_compile_alone
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target afsm_header_alone
                 --config $<CONFIG> -j2)
set_tests_properties(headers_compile_alone PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE)

if(AFSM_WITH_OCCT)
  # The afsm tool end to end: bad input gives its exit code and a message naming the cause and
  # leaves no file; good input gives a checked mesh.
  set(case_script ${CMAKE_CURRENT_SOURCE_DIR}/run_afsm_case.cmake)
  set(case_dir ${CMAKE_CURRENT_BINARY_DIR}/afsm_cases)
  file(MAKE_DIRECTORY ${case_dir})
  function(afsm_case name input)
    cmake_parse_arguments(C "NEEDS_FILE;CHECK_REPORT"
                          "EXIT;MESSAGE;OUTPUT;MIN_CONFORMITY;MAX_SLOPE;COMMAND" "ARGS;EXPECT_FILES"
                          ${ARGN})
    if(NOT C_COMMAND)
      set(C_COMMAND mesh)
    endif()
    string(REPLACE ";" " " expect_files "${C_EXPECT_FILES}")
    if(NOT C_EXIT)
      set(C_EXIT 0)
    endif()
    if(NOT C_OUTPUT)
      set(C_OUTPUT ${name}.msh)
    endif()
    string(REPLACE ";" " " args "${C_ARGS}")
    add_test(NAME afsm_${name}
             COMMAND ${CMAKE_COMMAND} -DAFSM=$<TARGET_FILE:afsm> -DINPUT=${input}
                     -DOUTPUT=${case_dir}/${C_OUTPUT} -DREPORT=${case_dir}/${name}.json
                     -DEXPECT_EXIT=${C_EXIT} -DEXPECT_MESSAGE=${C_MESSAGE} -DNEEDS_FILE=${C_NEEDS_FILE}
                     -DCHECK_REPORT=${C_CHECK_REPORT} -DMIN_CONFORMITY=${C_MIN_CONFORMITY}
                     -DMAX_SLOPE=${C_MAX_SLOPE} -DSUBCOMMAND=${C_COMMAND}
                     "-DEXPECT_FILES=${expect_files}" -DARGS=${args} -P ${case_script})
    set_tests_properties(afsm_${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
    if(NOT C_NEEDS_FILE)
      # The cases on the project's own files run in the sanitizer build too.
      set_tests_properties(afsm_${name} PROPERTIES LABELS sanitize)
    endif()
  endfunction()

  set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  afsm_case(missing_file ${data}/no_such_file.step EXIT 2 MESSAGE "no_such_file.step: cannot open")
  afsm_case(garbage_bytes ${data}/garbage.step EXIT 2 MESSAGE "garbage.step: not a readable STEP")
  afsm_case(empty_step ${data}/empty.step EXIT 2 MESSAGE "empty.step: the STEP file holds no shape")
  # The readers of sizing files (test/fuzz/fuzz_sizing_file.cpp) and of meshes
  # (fuzz_mesh_file.cpp) fuzzed by their own mutation drivers: every mutant read (positive,
  # finite sizes; finite points, corners among them, graded) or refused naming the file. With
  # AFSM_LIBFUZZER=ON and clang, each is also a libFuzzer target.
  find_package(yaml-cpp REQUIRED)
  option(AFSM_LIBFUZZER "Build the libFuzzer targets of the sizing and mesh readers (clang)" OFF)
  function(afsm_fuzz_target name source)
    add_executable(afsm_fuzz_${name} fuzz/${source})
    target_link_libraries(afsm_fuzz_${name} PRIVATE CGAL::Advancing_front_surface_mesher yaml-cpp)
    target_compile_options(afsm_fuzz_${name} PRIVATE ${AFSM_WARNING_FLAGS})
    if(AFSM_LIBFUZZER AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      add_executable(afsm_libfuzzer_${name} fuzz/${source})
      target_compile_definitions(afsm_libfuzzer_${name} PRIVATE AFSM_LIBFUZZER)
      target_compile_options(afsm_libfuzzer_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_options(afsm_libfuzzer_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_libraries(afsm_libfuzzer_${name} PRIVATE CGAL::Advancing_front_surface_mesher
                                                           yaml-cpp)
    endif()
  endfunction()
  afsm_fuzz_target(sizing fuzz_sizing_file.cpp)
  afsm_fuzz_target(mesh fuzz_mesh_file.cpp)
  # What .ci/run builds for the sanitizer label, as one target: the top-level Makefile builds
  # the targets named on its command line one after another, the dependencies of one in
  # parallel.
  add_custom_target(afsm_sanitize_label_targets)
  add_dependencies(afsm_sanitize_label_targets afsm afsm_occt_tests afsm_front_tests afsm_fuzz_sizing
                   afsm_fuzz_mesh)
  set(sizing_seeds ${data}/wing_sizes.yaml ${data}/wing_cartesian_sizes.yaml
                   ${data}/wing_grid_sizes.yaml ${data}/wing_grid.yaml ${data}/onera_m6_sizes.yaml
                   ${data}/sizing_radii.yaml)
  add_test(NAME fuzz_sizing_file COMMAND afsm_fuzz_sizing 4000 1 ${sizing_seeds})
  file(GLOB mesh_seeds ${data}/mesh_seeds/*)
  add_test(NAME fuzz_mesh_file COMMAND afsm_fuzz_mesh 20000 1 ${mesh_seeds})
  # The slowest tests start first (COST), so that the others run beside them.
  set_tests_properties(fuzz_sizing_file fuzz_mesh_file PROPERTIES LABELS "fuzz;sanitize"
                                                                  TIMEOUT 300 COST 100)

  # Found by mutation fuzzing (test/fuzz/mutate_cad.py): each crashed, looped or misled before.
  # A LINE whose vector is missing: OpenCASCADE's STEP reader dereferences it (read in a child).
  afsm_case(fuzz_line_without_vector ${data}/fuzz_line_without_vector.step EXIT 2
            MESSAGE "STEP reader crashed on this file")
  # A box cut off inside its shapes: the BREP reader reads the end of the file forever; the run's
  # time limit stops it (by default two minutes and 20 s per megabyte, then exit 2).
  afsm_case(fuzz_truncated_shapes ${data}/fuzz_truncated_shapes.brep EXIT 3 ARGS --time-limit 2
            MESSAGE "time limit of 2 s reached while reading")
  # A plane through NaN and a line through z = 1e308: named, not a bad_alloc or a bad option.
  afsm_case(fuzz_nan_surface ${data}/fuzz_nan_surface.brep EXIT 2
            MESSAGE "face 5: its geometry holds a number that is not finite")
  afsm_case(fuzz_huge_curve ${data}/fuzz_huge_curve.brep EXIT 2
            MESSAGE "edge 1: its geometry holds a number that is not finite or beyond 1e.12")
  # A box whose stored triangulation (from the file, unused by the mesher) holds a node at
  # z = 1e308, from which the bounding box was taken (sizes infinite, exit 1 before); and one
  # whose triangle refers to a node the triangulation lacks.
  afsm_case(fuzz_triangulation_node ${data}/fuzz_triangulation_node.brep EXIT 2
            MESSAGE "face 5: .*stored triangulation node 1 .0, 0, 1e.308.")
  afsm_case(fuzz_triangulation_index ${data}/fuzz_triangulation_index.brep EXIT 2
            MESSAGE "face 2: its stored triangulation's triangle 2 refers to node 9 of 4")
  # Mesh files graded (test/fuzz/fuzz_mesh_file.cpp found them): a PLY property before any
  # element, which CGAL's reader stores into an element that is not there (a crash before);
  # an OFF face claiming 2^31 corners, which CGAL's reader reads one by one (a minute before).
  afsm_case(fuzz_ply_property_first ${data}/fuzz_ply_property_first.ply COMMAND grade EXIT 2
            OUTPUT fuzz_ply.json MESSAGE "fuzz_ply_property_first.ply:3: a property before any element")
  afsm_case(fuzz_off_huge_face ${data}/fuzz_off_huge_face.off COMMAND grade EXIT 2
            OUTPUT fuzz_off.json MESSAGE "fuzz_off_huge_face.off:6: a face of 2147483648 corners")
  # A .msh 2.2 element claiming 2^31 - 1 tags: each read from the exhausted line (40 s before).
  afsm_case(fuzz_msh_many_tags ${data}/fuzz_msh_many_tags.msh COMMAND grade EXIT 2
            OUTPUT fuzz_msh.json MESSAGE "fuzz_msh_many_tags.msh:12: element with fewer tags")
  set_tests_properties(afsm_fuzz_msh_many_tags PROPERTIES TIMEOUT 20)
  set(wing ${PROJECT_SOURCE_DIR}/examples/data/wing.step)
  afsm_case(wrong_priority ${wing} EXIT 1 MESSAGE "--priority must be" ARGS --priority fastest)
  afsm_case(wrong_size ${wing} EXIT 1 MESSAGE "--size must be a positive" ARGS --size -3)
  afsm_case(wrong_format ${wing} EXIT 1 MESSAGE "unknown mesh format" OUTPUT wing.xyz)
  afsm_case(wrong_face ${wing} EXIT 1 MESSAGE "no face 9" ARGS --faces 2,9)
  afsm_case(too_many_triangles ${wing} EXIT 1 MESSAGE "more than the limit" ARGS --size 0.01)
  afsm_case(wrong_min_quality ${wing} EXIT 1 MESSAGE "--min-quality must be" ARGS --min-quality 2)
  # No mesh has every triangle equilateral: the run fails, names faces, writes nothing.
  afsm_case(min_quality_unmet ${wing} EXIT 3 ARGS --size 40 --min-quality 0.999
            MESSAGE "triangles with gamma below 0.999 \\(--min-quality\\): face [0-9]+ \\(")
  afsm_case(min_quality_met ${wing} CHECK_REPORT ARGS --size 40 --min-quality 0.05)
  afsm_case(wing_thin_refinement ${wing} CHECK_REPORT ARGS --size 40 --thin-refinement)
  # The bundled wing in every output format.
  foreach(ext msh vtk vtu mesh off stl obj ply)
    afsm_case(wing_${ext} ${wing} CHECK_REPORT OUTPUT wing.${ext} ARGS --size 40)
  endforeach()
  afsm_case(wing_shortest_side_first ${wing} CHECK_REPORT ARGS --size 40 --priority
            shortest-side-first)

  # A sizing file: sources refine the wing; each bad file names its line and the cause.
  afsm_case(wing_sizing ${wing} CHECK_REPORT MIN_CONFORMITY 0.85 ARGS --sizing
            ${CMAKE_CURRENT_SOURCE_DIR}/data/wing_sizes.yaml)
  set(sizing_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  afsm_case(sizing_negative ${wing} EXIT 2 MESSAGE "sizing_negative.yaml:4: the source size must be positive"
            ARGS --sizing ${sizing_data}/sizing_negative.yaml)
  afsm_case(sizing_radii ${wing} EXIT 2 MESSAGE "sizing_radii.yaml:6: the radii must satisfy 0 <= r1 < r2"
            ARGS --sizing ${sizing_data}/sizing_radii.yaml)
  afsm_case(sizing_nan ${wing} EXIT 2 MESSAGE "sizing_nan.yaml:3: a coordinate of a point source must be finite"
            ARGS --sizing ${sizing_data}/sizing_nan.yaml)
  afsm_case(sizing_unknown_key ${wing} EXIT 2 MESSAGE "sizing_unknown_key.yaml:4: unknown key 'sise'"
            ARGS --sizing ${sizing_data}/sizing_unknown_key.yaml)
  afsm_case(sizing_degenerate ${wing} EXIT 2 MESSAGE "sizing_degenerate.yaml:3: triangle source: its corners are collinear"
            ARGS --sizing ${sizing_data}/sizing_degenerate.yaml)
  afsm_case(sizing_malformed ${wing} EXIT 2 MESSAGE "sizing_malformed.yaml:2: not a valid YAML file"
            ARGS --sizing ${sizing_data}/sizing_malformed.yaml)
  afsm_case(sizing_missing ${wing} EXIT 2 MESSAGE "nothere.yaml: cannot open the file"
            ARGS --sizing ${sizing_data}/nothere.yaml)
  afsm_case(wing_grid ${wing} CHECK_REPORT ARGS --sizing ${sizing_data}/wing_grid_sizes.yaml)
  afsm_case(sizing_grid_degenerate ${wing} EXIT 2
            MESSAGE "grid_degenerate.yaml:7: background grid tetrahedron 0: degenerate"
            ARGS --sizing ${sizing_data}/sizing_grid_degenerate.yaml)
  afsm_case(wing_cartesian ${wing} CHECK_REPORT MIN_CONFORMITY 0.85 ARGS --sizing
            ${sizing_data}/wing_cartesian_sizes.yaml)
  afsm_case(sizing_cartesian_slope ${wing} EXIT 2
            MESSAGE "sizing_cartesian_slope.yaml:4: the slope must be positive"
            ARGS --sizing ${sizing_data}/sizing_cartesian_slope.yaml)
  afsm_case(sizing_and_size ${wing} EXIT 1 MESSAGE "give --size or --sizing, not both"
            ARGS --sizing ${sizing_data}/wing_sizes.yaml --size 3)

  # The automatic size (rasterization): a checked mesh graded by the slope, the VTK views, the
  # sizing file of `afsm rasterize` read back to the same mesh, and the parameters' errors.
  afsm_case(wing_auto ${wing} CHECK_REPORT MIN_CONFORMITY 0.9 MAX_SLOPE 0.5197
            EXPECT_FILES ${case_dir}/wing_boxes.vtk ${case_dir}/wing_cells.vtk
            ARGS --auto --raster-boxes ${case_dir}/wing_boxes.vtk
                 --raster-cells ${case_dir}/wing_cells.vtk)
  afsm_case(wing_rasterize ${wing} COMMAND rasterize OUTPUT wing_sizes.yaml CHECK_REPORT
            ARGS --lmax 60 --angle 20)
  afsm_case(two_parts_auto ${data}/two_parts.step CHECK_REPORT MAX_SLOPE 0.1733
            ARGS --auto --slope 0.1)
  # `afsm mesh MODEL --auto` needs no other argument: the mesh goes to MODEL's name with .msh.
  file(MAKE_DIRECTORY ${case_dir}/default_output)
  add_test(NAME afsm_auto_default_output COMMAND afsm mesh ${wing} --auto -q
           WORKING_DIRECTORY ${case_dir}/default_output)
  set_tests_properties(afsm_auto_default_output PROPERTIES FIXTURES_SETUP default_output)
  add_test(NAME afsm_auto_default_output_written
           COMMAND ${CMAKE_COMMAND} -E md5sum ${case_dir}/default_output/wing.msh)
  set_tests_properties(afsm_auto_default_output_written PROPERTIES FIXTURES_REQUIRED default_output)
  afsm_case(auto_lmin_above_lmax ${wing} EXIT 1 MESSAGE "--lmin must not exceed --lmax"
            ARGS --auto --lmin 50 --lmax 10)
  afsm_case(auto_bad_slope ${wing} EXIT 1 MESSAGE "--slope must be a positive number"
            ARGS --auto --slope 0)
  afsm_case(auto_bad_angle ${wing} EXIT 1 MESSAGE "--angle must be in" ARGS --auto --angle -5)
  afsm_case(auto_and_size ${wing} EXIT 1 MESSAGE "give one of --size, --relative-size, --sizing and --auto"
            ARGS --auto --size 3)
  afsm_case(auto_options_with_size ${wing} EXIT 1 MESSAGE "go with the automatic size"
            ARGS --lmax 3 --size 30)
  # No size option: the automatic size, bounded by --lmax alone.
  afsm_case(default_size_is_automatic ${wing} CHECK_REPORT MAX_SLOPE 0.5197 ARGS --lmax 60)
  afsm_case(time_limit_bad ${wing} EXIT 1 MESSAGE "--time-limit must be a positive" ARGS
            --time-limit 0)
  # Reading alone takes longer than 10 ms: the faces stop and fail, nothing is written.
  afsm_case(time_limit_reached ${wing} EXIT 3 ARGS --size 5 --time-limit 0.01
            MESSAGE "time limit of 0.01 s reached")
  # Faces the limit stops are named on one line, not one failure each. The limit must fall
  # after the reading (in a child process) and inside the first face's front, which polls it.
  # Not in the sanitizer build: there the reading's child ended past 3 s, and in one run of two
  # alone past 8 s, so no limit is sure to fall inside the front.
  afsm_case(time_limit_stopped_faces ${wing} EXIT 3 ARGS --size 2 --time-limit 3
            MESSAGE "STOPPED: [1-4] faces not meshed, the run was at its time limit before they were done: faces [0-3]")
  if(AFSM_SANITIZE)
    set_tests_properties(afsm_time_limit_stopped_faces PROPERTIES LABELS "")
  endif()
  afsm_case(auto_group_no_face ${wing} EXIT 1 MESSAGE "no face 99" ARGS --auto --group faces=99)
  afsm_case(auto_group_no_name ${data}/two_parts.step EXIT 1
            MESSAGE "no solid or face is named 'Wheel[*]'" ARGS --auto --group names=Wheel*)
  afsm_case(rasterize_bad_angle ${wing} COMMAND rasterize OUTPUT bad.yaml EXIT 1
            MESSAGE "--angle must be in" ARGS --angle 0)
  afsm_case(rasterize_missing_file ${data}/no_such_file.step COMMAND rasterize OUTPUT none.yaml
            EXIT 2 MESSAGE "no_such_file.step: cannot open")

  # afsm info describes the model and a face loop by loop; a face that does not exist is named.
  add_test(NAME afsm_info_wing COMMAND afsm info ${wing} --face 0)
  set_tests_properties(afsm_info_wing PROPERTIES PASS_REGULAR_EXPRESSION
                       "1 solids, 1 shells, 4 faces.*validation: 0 issues.*face 0: bspline.*loop 0 \\(outer\\)")
  add_test(NAME afsm_info_names COMMAND afsm info ${data}/two_parts.step)
  set_tests_properties(afsm_info_names PROPERTIES PASS_REGULAR_EXPRESSION
                       "solid names: 0 'Housing' 1 'Sensor_probe'.*face names: [0-9]+ 'Housing_bottom'")
  add_test(NAME afsm_info_no_such_face COMMAND afsm info ${wing} --face 7)
  set_tests_properties(afsm_info_no_such_face PROPERTIES PASS_REGULAR_EXPRESSION
                       "no face 7 \\(the model has 4\\)")

  # The grading code of the comparison (`afsm grade`) against the independent yardstick in
  # ../shared/tools/meshstat, built here when it is beside the project.
  set(meshstat_source ${PROJECT_SOURCE_DIR}/../shared/tools/meshstat)
  set(meshstat_binary "")
  if(EXISTS ${meshstat_source}/CMakeLists.txt)
    include(ExternalProject)
    ExternalProject_Add(meshstat SOURCE_DIR ${meshstat_source}
                        BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/meshstat
                        CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release INSTALL_COMMAND "")
    set(meshstat_binary ${CMAKE_CURRENT_BINARY_DIR}/meshstat/meshstat)
  endif()
  # SIGTERM mid-run: exit 130 within the grace time, no mesh and no temporary file left.
  add_test(NAME afsm_interrupt_ends_promptly
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interrupt.sh $<TARGET_FILE:afsm> ${wing}
                   ${case_dir}/interrupt)
  set_tests_properties(afsm_interrupt_ends_promptly PROPERTIES PASS_REGULAR_EXPRESSION "PASSED"
                       TIMEOUT 60)
  find_program(AFSM_GMSH gmsh)
  add_test(NAME afsm_grade_agrees_with_meshstat
           COMMAND ${CMAKE_COMMAND} -DAFSM=$<TARGET_FILE:afsm> -DMESHSTAT=${meshstat_binary}
                   -DMODEL=${wing} -DWORK=${case_dir}/grade -DGMSH=${AFSM_GMSH}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_grade_crosscheck.cmake)
  set_tests_properties(afsm_grade_agrees_with_meshstat PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  afsm_case(grade_missing_mesh ${data}/no_such_mesh.msh COMMAND grade OUTPUT unused.json EXIT 2
            MESSAGE "no_such_mesh.msh")
  afsm_case(grade_bad_size ${wing} COMMAND grade OUTPUT unused.json EXIT 1
            MESSAGE "--size wants a positive number" ARGS --size 0)
  # The comparison driver on the bundled wing: a row for every mesher.
  if(Python3_FOUND)
    add_test(NAME compare_driver_smoke
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.py
                     ${PROJECT_BINARY_DIR} ${wing} ${case_dir}/compare)
    # A two-minute slice of the mutation fuzzing, on the project's own models: every mutant
    # ends with exit 0 and a complete mesh, or 2, 3, 5 with a message; no signal, no hang.
    add_test(NAME fuzz_cad_slice
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/mutate_cad.py
                     --afsm $<TARGET_FILE:afsm> --inputs ${wing} ${data}/two_parts.step
                     ${data}/box.brep --count 100000 --budget 110 --seed 15
                     --timeout 40 --mesh-time-limit 10 --jobs 1)
    set_tests_properties(fuzz_cad_slice PROPERTIES LABELS "fuzz;sanitize" TIMEOUT 300 COST 200)
  endif()

  # A CI-sized subset of the shared corpus (about 5 k triangles each), skipped without it.
  set(cad ${PROJECT_SOURCE_DIR}/../shared/data/cad)
  # Every model at a uniform diagonal / 50, but two at their 20 k benchmark size:
  # wing_fuselage, the default being coarse enough to fold two triangles at its nose pole, and
  # inventor_11752, whose 1.6 mm wide annulus (face 1007) the default size cannot close.
  set(corpus_models screw.step cone.brep torus.brep kurbelwelle.stp nist_ctc_01.stp pump_carter.stp
                    as1_oc_214.stp model1.igs sunglasses_lens.igs hemisphere_cylinder.stp onera_m6.stp
                    bottle.brep hammer.iges t106_blade.step fusee.stp problem_sphere.brep motor_c.brep
                    block.stp)
  foreach(model ${corpus_models})
    afsm_case(corpus_${model} ${cad}/${model} NEEDS_FILE CHECK_REPORT ARGS --relative-size 0.02)
  endforeach()
  # A CI-sized subset of the extended corpus at the default (automatic) size, each model one of
  # the remedies': loops touching at a vertex and the Delaunay fallback (ec_turbine), a
  # projected parameter curve a period away (trj4_s1-tu), a gap within the vertex tolerance
  # (bug8363), a loop of two edges (MODERN_Sink), a stalled plane (bug25837_S).
  set(extended ${PROJECT_SOURCE_DIR}/../shared/data/cad-extended)
  foreach(model ec_turbine-A.stp trj4_s1-tu-214.stp bug8363_f45.igs MODERN_Sink_1.brep
                bug25837_S.igs)
    afsm_case(extended_${model} ${extended}/${model} NEEDS_FILE CHECK_REPORT)
  endforeach()
  # Repairs of this session's kind: a sphere whose outer loop BRepTools mistakes for a hole
  # (trj4_s1-ai), thin concentric spheres whose chords cut each other, meshed again finer
  # (trj3_s1-ac), two interpenetrating boxes sewn into one shell named as a CAD defect (BIGES),
  # a face given twice left out on request (trj1_t4m-pe).
  afsm_case(extended_outer_loop ${extended}/trj4_s1-ai-214.stp NEEDS_FILE CHECK_REPORT
            ARGS --relative-size 0.02)
  afsm_case(extended_thin_walls ${extended}/trj3_s1-ac-214.stp NEEDS_FILE CHECK_REPORT
            ARGS --relative-size 0.02)
  afsm_case(extended_crossing_faces ${extended}/BIGES.igs NEEDS_FILE EXIT 5
            MESSAGE "CAD defect: faces [0-9]+ and [0-9]+ cross each other")
  afsm_case(extended_duplicate_face ${extended}/trj1_t4m-pe.stp NEEDS_FILE EXIT 5
            MESSAGE "CAD defect: faces 6 and 10 lie on one another" ARGS --relative-size 0.02)
  afsm_case(extended_drop_duplicates ${extended}/trj1_t4m-pe.stp NEEDS_FILE CHECK_REPORT
            ARGS --relative-size 0.02 --drop-duplicates)
  # A surface that passes through itself (OCC131-2 face 0), a curve given as two edges that three
  # faces meet along (bm2_pe_t4-A): named, exit 5; a loop's spike within its vertex's tolerance
  # dropped (bug8363, at its 20 k size, where the front could not close it).
  afsm_case(extended_self_crossing_face ${extended}/OCC131-2.igs NEEDS_FILE EXIT 5
            MESSAGE "CAD defect: face 0 crosses itself")
  afsm_case(extended_coincident_edges ${extended}/bm2_pe_t4-A.stp NEEDS_FILE EXIT 5
            MESSAGE "CAD defect: faces 1 and 2 meet along edges 6 and 8")
  afsm_case(extended_spike ${extended}/bug8363_f45.igs NEEDS_FILE CHECK_REPORT ARGS --size 0.333)
  # Edges judged against their faces: curves with a hook at a vertex rebuilt from the faces
  # (bug25013_25013faces), a sphere's parameter curve straying near its poles rebuilt from the
  # edge (trj5_k1-ec, automatic size), a curve that ends inside its vertex's raised tolerance
  # meshed without nodes there (trj6_pm4, at its 20 k size).
  afsm_case(extended_curve_off_faces ${extended}/bug25013_25013faces.stp NEEDS_FILE CHECK_REPORT
            ARGS --size 0.0777)
  afsm_case(extended_stray_parameter_curve ${extended}/trj5_k1-ec-214.stp NEEDS_FILE CHECK_REPORT)
  afsm_case(extended_hook_in_tolerance ${extended}/trj6_pm4-ec-203.stp NEEDS_FILE CHECK_REPORT
            ARGS --size 5.573)
  # Slits 0.001 wide between coaxial cylinders: the pairs left are named with the gap and the
  # size that would end them.
  afsm_case(extended_close_sheets ${extended}/bug27453_165-174_piattello.stp NEEDS_FILE EXIT 3
            ARGS --size 3.062
            MESSAGE "CLOSE SHEETS: faces [0-9]+ and [0-9]+ lie 0.001 apart, less than their chords. sagitta .[0-9.]+ at size [0-9.]+.: their meshes cross .[0-9]+ triangle pairs. unless the size there is below about 0.1")
  # A face whose bound the file lacks: refused by name, not a crash inside the reader.
  afsm_case(extended_missing_bound ${extended}/bug33665.step NEEDS_FILE EXIT 2
            MESSAGE "face entity #17 refers to a bound the file does not hold")
  afsm_case(corpus_wing_fuselage.step ${cad}/wing_fuselage.step NEEDS_FILE CHECK_REPORT
            ARGS --size 5.5)
  # Its rods (radius 1.6 mm, 1140 mm long) are meshed along the curvature, its two cavities
  # touching the outer shell removed.
  # The paper's ONERA M6 wing graded by line sources along its leading and trailing edges.
  afsm_case(corpus_onera_m6_sources ${cad}/onera_m6.stp NEEDS_FILE CHECK_REPORT MIN_CONFORMITY 0.85
            ARGS --sizing ${CMAKE_CURRENT_SOURCE_DIR}/data/onera_m6_sizes.yaml)
  afsm_case(corpus_inventor_11752.stp ${cad}/inventor_11752.stp NEEDS_FILE CHECK_REPORT
            ARGS --size 16.8)
  # The automatic size on the corpus: every face meshed, every solid checked, the size graded
  # (sqrt(3) * slope along any segment); a STEP solid name selects a group.
  foreach(model ${corpus_models} wing_fuselage.step)
    afsm_case(corpus_auto_${model} ${cad}/${model} NEEDS_FILE CHECK_REPORT MAX_SLOPE 0.5197
              ARGS --auto)
  endforeach()
  afsm_case(corpus_auto_group_kurbelwelle ${cad}/kurbelwelle.stp NEEDS_FILE CHECK_REPORT
            ARGS --auto --group names=PartBody)
endif()
