// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_PARAMETERS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_PARAMETERS_H

// The package's own named parameters. CGAL's chainable list cannot be extended from outside,
// so each of ours is a free function that takes the parameters built so far as an optional
// second argument:
//   namespace AFSM_np = CGAL::Advancing_front_surface_mesher::parameters;
//   auto np = AFSM_np::enhance(false, AFSM_np::ideal_point_method(m)).verbose(true);
// CGAL's own tags (face_patch_map, vertex_point_map, edge_is_constrained_map, visitor, verbose)
// chain as members as usual.

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal_np {
enum front_priority_t { front_priority };
enum ideal_point_method_t { ideal_point_method };
enum enhance_t { enhance };
enum faces_to_mesh_t { faces_to_mesh };
enum maximum_number_of_triangles_t { maximum_number_of_triangles };
enum vertex_brep_entity_map_t { vertex_brep_entity_map };
enum skip_invalid_faces_t { skip_invalid_faces };
enum repair_intersections_t { repair_intersections };
enum maximum_repair_rounds_t { maximum_repair_rounds };
enum face_groups_t { face_groups };
enum check_3d_everywhere_t { check_3d_everywhere };
enum refine_thin_faces_t { refine_thin_faces };
enum minimum_curvature_size_t { minimum_curvature_size };
} // namespace internal_np

namespace parameters {

// CGAL's: a call without named parameters passes `parameters::default_values()`.
using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::default_values;
/// Deprecated: `CGAL::Default` is another thing; use `Default_named_parameters`.
using Default [[deprecated("use parameters::Default_named_parameters")]] = Default_named_parameters;

#define CGAL_AFSM_NAMED_PARAMETER(NAME)                                                            \
  template <class T, class Base = Default_named_parameters>                                        \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t, Base> NAME(                            \
      const T& value, const Base& base = Base()) {                                                 \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t, Base>(value, base);           \
  }

/// The front priority object (a model of `FrontPriority`); its type is the compile-time policy.
CGAL_AFSM_NAMED_PARAMETER(front_priority)
/// `Ideal_point_method::improved` (default) or `Ideal_point_method::standard`.
CGAL_AFSM_NAMED_PARAMETER(ideal_point_method)
/// `false` switches the enhancer (swaps and smoothing) off.
CGAL_AFSM_NAMED_PARAMETER(enhance)
/// A range of face ids (`std::size_t`) to mesh; all faces by default.
CGAL_AFSM_NAMED_PARAMETER(faces_to_mesh)
/// The estimated triangle count above which meshing is refused (default 50 million).
CGAL_AFSM_NAMED_PARAMETER(maximum_number_of_triangles)
/// A writable property map from the output mesh's vertices to `Brep_entity`.
CGAL_AFSM_NAMED_PARAMETER(vertex_brep_entity_map)
/// `true`: a face that validation finds unfit is reported as `Face_status::invalid_brep` and the
/// others are meshed; `false` (default): `Invalid_brep` is thrown.
CGAL_AFSM_NAMED_PARAMETER(skip_invalid_faces)
/// `false`: the merged mesh is not checked for triangles that cut each other, nor repaired.
CGAL_AFSM_NAMED_PARAMETER(repair_intersections)
/// Rounds of meshing again, finer, around intersecting triangle pairs (`std::size_t`, default 3).
CGAL_AFSM_NAMED_PARAMETER(maximum_repair_rounds)
/// A range (`std::size_t` per face id) naming each face's body: intersections between bodies
/// are contacts of an assembly, not repaired.
CGAL_AFSM_NAMED_PARAMETER(face_groups)
/// `true`: every candidate triangle is checked in 3D against the face's triangles and front
/// (exact predicates); by default only where the parametrization is measured to be distorted.
CGAL_AFSM_NAMED_PARAMETER(check_3d_everywhere)
/// `true`: the size is brought down across faces narrower than it (the thin-strip rule: at most
/// twice the width across a strip, in the size's metric) and along boundaries to the faces'
/// curvature; on by default.
CGAL_AFSM_NAMED_PARAMETER(refine_thin_faces)
/// The smallest size the concave curvature of a free-form face may ask for (`double`; default
/// 0: ten times below the specified size). An automatic size, which follows the curvature down
/// to its own floor, passes that floor: a groove narrower than it is stepped over.
CGAL_AFSM_NAMED_PARAMETER(minimum_curvature_size)

#undef CGAL_AFSM_NAMED_PARAMETER

} // namespace parameters
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
