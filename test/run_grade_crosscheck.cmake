# SPDX-License-Identifier: GPL-3.0-or-later
# `afsm grade` against the independent yardstick ../shared/tools/meshstat on the same files: the
# bundled wing meshed by afsm (.msh, and .stl: a soup that both merge), and by Gmsh when it is
# installed. Every figure the comparison driver reports must agree.
# -DAFSM=... -DMESHSTAT=... -DMODEL=... -DWORK=... -DGMSH=... (optional)
if(NOT EXISTS "${MESHSTAT}")
  message("SKIPPED: meshstat was not built (../shared/tools/meshstat is absent)")
  return()
endif()
file(MAKE_DIRECTORY ${WORK})
set(size 50)
execute_process(COMMAND ${AFSM} mesh ${MODEL} -o ${WORK}/afsm.msh --size ${size} -q
                RESULT_VARIABLE rc)
execute_process(COMMAND ${AFSM} mesh ${MODEL} -o ${WORK}/afsm.stl --size ${size} -q
                RESULT_VARIABLE rc2)
if(NOT rc EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "afsm mesh failed (${rc}, ${rc2})")
endif()
set(meshes ${WORK}/afsm.msh ${WORK}/afsm.stl)
if(GMSH)
  execute_process(COMMAND ${GMSH} ${MODEL} -2 -algo del2d -clmin ${size} -clmax ${size} -o
                          ${WORK}/gmsh.msh OUTPUT_QUIET ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    list(APPEND meshes ${WORK}/gmsh.msh)
  endif()
endif()

# |a - b| <= tol * max(1, |b|)
function(expect_close what a b tol)
  if(a STREQUAL "" OR b STREQUAL "")
    message(FATAL_ERROR "${what}: missing (afsm '${a}', meshstat '${b}')")
  endif()
  # CMake has no floating-point arithmetic: awk compares the numbers.
  if(a MATCHES "^-?[0-9]+$" AND b MATCHES "^-?[0-9]+$" AND tol STREQUAL "0")
    if(NOT a EQUAL b)
      message(FATAL_ERROR "${what}: afsm ${a}, meshstat ${b}")
    endif()
    return()
  endif()
  execute_process(COMMAND awk "BEGIN { a = ${a}; b = ${b}; m = (b < 0 ? -b : b); if (m < 1) m = 1;
                                       d = a - b; if (d < 0) d = -d; exit !(d <= ${tol} * m) }"
                  RESULT_VARIABLE bad)
  if(bad)
    message(FATAL_ERROR "${what}: afsm ${a}, meshstat ${b} (tolerance ${tol})")
  endif()
endfunction()

foreach(mesh ${meshes})
  execute_process(COMMAND ${AFSM} grade ${mesh} --cad ${MODEL} --size ${size}
                  OUTPUT_VARIABLE ours RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "afsm grade ${mesh}: exit ${rc}")
  endif()
  execute_process(COMMAND ${MESHSTAT} --size ${size} --cad ${MODEL} --cad-samples 100000000
                          ${mesh} OUTPUT_VARIABLE theirs ERROR_QUIET RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "meshstat ${mesh}: exit ${rc}")
  endif()
  get_filename_component(name ${mesh} NAME)
  foreach(pair "vertices;vertices;0" "triangles;triangles;0" "boundary_edges;boundary_edges;0"
               "nonmanifold_edges;nonmanifold_edges;0" "edges;edges;0"
               "self_intersecting_pairs;self_intersecting_pairs;0"
               "self_intersecting_pairs_within_component;self_intersecting_pairs_within_component;0"
               "min_angle;angle_deg.min;1e-6" "max_angle;angle_deg.max;1e-6"
               "gamma.min;gamma.min;1e-6" "gamma.median;gamma.median;1e-6"
               "gamma.mean;gamma.mean;1e-6" "gamma.p1;gamma.p1;1e-3" "gamma.p5;gamma.p5;1e-3"
               "gamma_below_0_3;gamma.frac_lt_0.3;1e-6" "size_conformity;size.conformity;1e-6"
               "distance.max;cad.max;1e-3" "distance.mean;cad.mean;1e-3"
               "distance.vertex_max;cad.vertex_max;1e-6"
               "distance.centroid_max;cad.centroid_max;1e-3")
    list(GET pair 0 our_key)
    list(GET pair 1 their_key)
    list(GET pair 2 tol)
    string(REPLACE "." ";" our_path ${our_key})
    string(REPLACE "." ";" their_path ${their_key})
    # meshstat's key frac_lt_0.3 holds a dot of its own.
    string(REPLACE "frac_lt_0;3" "frac_lt_0.3" their_path "${their_path}")
    string(JSON a GET "${ours}" ${our_path})
    string(JSON b GET "${theirs}" ${their_path})
    expect_close("${name}: ${our_key}" "${a}" "${b}" ${tol})
  endforeach()
  message(STATUS "${name}: afsm grade agrees with meshstat")
endforeach()
