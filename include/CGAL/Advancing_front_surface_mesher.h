// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_H

/// \file Advancing_front_surface_mesher.h
/// The package's entry header: `advancing_front_surface_mesh()`, the mesher class, and the
/// concepts' models (native B-rep geometry and its traits, size specifications, front
/// priorities, the default visitor) with B-rep validation.

#include <CGAL/Advancing_front_surface_mesher/Advancing_front_mesher.h>
#include <CGAL/Advancing_front_surface_mesher/Brep_validation.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Intersection_repair.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Thin_strips.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Union_find.h>
#include <CGAL/Advancing_front_surface_mesher/Front_priority.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Brep_3.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Brep_builders.h>
#include <CGAL/Advancing_front_surface_mesher/Geometry/Native_brep_traits_3.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_result.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_visitor.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Locally_refined_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Point_source_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Uniform_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/parameters.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

/// The triangle count a size specification implies: the integral of 1 / (area of an
/// equilateral triangle of side h) over the faces' parameter boxes (an upper bound for trimmed
/// faces).
template <class BrepTraits, class Sizing>
double estimated_triangles(const BrepTraits& brep, const Sizing& sizing) {
  double n = 0;
  for (auto f : brep.faces()) {
    const Face_geometry<BrepTraits, Sizing> g(brep, f, sizing);
    const Parameter_box& b = g.box();
    const int k = 12;
    const double du = b.u.length() / k, dv = b.v.length() / k;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        const Surface_derivatives e =
            g.evaluate(Vec2(b.u.min + (i + 0.5) * du, b.v.min + (j + 0.5) * dv), 1);
        const double h = g.spacing(e.point);
        n += e.du.cross(e.dv).norm() * du * dv / (0.4330127018922193 * h * h);
      }
  }
  return n;
}

// A visitor passed by value sits const inside the named parameters: the mesher works on a copy.
// One passed with std::ref is used itself, so that its caller sees what it recorded.
template <class V>
V& mutable_visitor(V& v, std::optional<V>&) {
  return v;
}
template <class V>
V& mutable_visitor(const V& v, std::optional<V>& copy) {
  copy.emplace(v);
  return *copy;
}

// The issues of the B-rep that concern the faces to mesh.
// Defects of the CAD smaller than this fraction of the smallest mesh size are accepted.
constexpr double defect_acceptance = 0.01;

template <class BrepTraits, class FaceIndex, class Acceptance>
Brep_validation_report validate_faces(const BrepTraits& brep, const std::vector<FaceIndex>& faces,
                                      const Acceptance& acceptance) {
  Brep_validation_report all = validate_brep_locally(brep, acceptance), r;
  std::vector<bool> wanted(brep.number_of_faces(), false);
  for (FaceIndex f : faces)
    wanted[f.id()] = true;
  for (Brep_issue& i : all.issues)
    if (std::any_of(i.faces.begin(), i.faces.end(), [&](std::size_t f) { return wanted[f]; })) {
      i.faces.erase(
          std::remove_if(i.faces.begin(), i.faces.end(), [&](std::size_t f) { return !wanted[f]; }),
          i.faces.end());
      r.issues.push_back(std::move(i));
    }
  return r;
}

// Faces named by a validation issue get its reason and leave the list of faces to mesh.
template <class FaceIndex>
void exclude_invalid_faces(const Brep_validation_report& validation, std::vector<FaceIndex>& faces,
                           Mesher_result& result) {
  for (const Brep_issue& i : validation.issues)
    for (std::size_t f : i.faces) {
      Face_report& r = result.faces[f];
      if (r.status != Face_status::invalid_brep) {
        r.status = Face_status::invalid_brep;
        r.reason = "face " + std::to_string(f) + " (" + r.surface_type + "): ";
      } else {
        r.reason += "; ";
      }
      r.reason += i.entity + ": " + to_string(i.error) + ": " + i.message;
    }
  faces.erase(std::remove_if(faces.begin(), faces.end(),
                             [&](FaceIndex f) {
                               return result.faces[f.id()].status == Face_status::invalid_brep;
                             }),
              faces.end());
}

// The bodies of an assembly when the caller does not name them: the faces joined through
// shared mesh edges.
inline std::vector<std::size_t> connected_faces(const Merged_mesh& m, std::size_t faces) {
  Union_find sets(faces);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges; // (edge, CAD face)
  edges.reserve(3 * m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      edges.push_back({Merged_mesh::edge_key(m.triangles[t][k], m.triangles[t][(k + 1) % 3]),
                       m.triangle_face[t]});
  std::sort(edges.begin(), edges.end());
  for (std::size_t k = 1; k < edges.size(); ++k)
    if (edges[k].first == edges[k - 1].first)
      sets.join(edges[k].second, edges[k - 1].second);
  return sets.roots();
}

// Triangle pairs that cut each other after the merge: the faces around those a finer mesh can
// mend are meshed again with the size halved there, a bounded number of rounds; the face pairs
// at fault in the CAD are reported instead. The round that left the fewest pairs is kept, and
// the rounds stop when the pairs multiply (refining next to a CAD defect only adds to them).
template <class BrepTraits, class Mesher, class Refined, class FaceIndex, class Visitor>
void repair_intersections(const BrepTraits& brep, Mesher& mesher, Refined& refined,
                          const std::vector<FaceIndex>& faces, std::vector<Face_mesh>& meshes,
                          Merged_mesh& merged, std::vector<std::size_t> groups,
                          std::size_t max_rounds, Visitor& visitor, Mesher_result& result) {
  if (groups.size() < brep.number_of_faces())
    groups = connected_faces(merged, brep.number_of_faces());
  std::optional<std::pair<Merged_mesh, Mesher_result>> best;
  for (std::size_t round = 0;; ++round) {
    std::vector<bool> interior(merged.points.size());
    for (std::size_t v = 0; v < interior.size(); ++v)
      interior[v] = merged.vertex_entity[v].kind == Brep_entity::face;
    Intersection_analysis a =
        Intersection_classifier<BrepTraits, std::vector<Vec3>,
                                std::vector<std::array<std::uint32_t, 3>>, Refined>(
            brep, merged.points, merged.triangles, merged.triangle_face, groups, interior, refined)
            .run(round < max_rounds, [&](std::uint32_t f) { return mesher.guarded(FaceIndex(f)); });
    if (round == 0)
      result.intersecting_pairs_found = long(a.pairs);
    result.intersecting_pairs_left = long(a.pairs);
    result.cad_defects = std::move(a.defects);
    result.close_sheets = std::move(a.close_sheets);
    const bool better =
        !best || result.intersecting_pairs_left < best->second.intersecting_pairs_left;
    // Pairs that multiply as the size shrinks (beyond the few a settling mesh moves around) are
    // not a mesh's: stop there.
    const bool diverging =
        best && result.intersecting_pairs_left > 2 * best->second.intersecting_pairs_left + 100;
    if ((a.zones.empty() && a.folded_faces.empty()) || round == max_rounds || diverging ||
        visitor.stop_requested()) {
      if (!better) {
        const std::size_t rounds = result.repair_rounds, zones = result.refinement_zones;
        std::vector<std::size_t> guarded = std::move(result.fold_guarded_faces);
        merged = std::move(best->first);
        result = std::move(best->second);
        result.repair_rounds = rounds;
        result.refinement_zones = zones;
        result.fold_guarded_faces = std::move(guarded);
      }
      return;
    }
    if (better)
      best.emplace(merged, result);
    refined.refine(a.zones);
    result.refinement_zones += a.zones.size();
    // A face that cut itself is meshed again with its folds guarded: where its parametrization
    // is distorted was not measured well enough.
    for (std::uint32_t f : a.folded_faces) {
      mesher.guard_folds(FaceIndex(f));
      result.fold_guarded_faces.push_back(f);
    }
    const Boundary_numbering before = mesher.boundary_numbering();
    mesher.discretize_curves(a.zones);
    result.boundary_splits = mesher.boundary_splits();
    mesher.remesh_changed(faces, meshes, before, a.zones, result);
    mesher.split_shared_chords(faces, meshes);
    result.degenerate_triangles_removed = 0;
    merged = mesher.merge(faces, meshes, result);
    ++result.repair_rounds;
  }
}

// The thin-strip rule, in two rounds: the second measures the widths again on the finer
// boundary the first gave, and refines where the first one's samples were too sparse. Then the
// nodes across strips one row wide are made to alternate.
template <class BrepTraits, class Mesher, class Refined, class FaceIndex>
void refine_thin_faces(const BrepTraits& brep, Mesher& mesher, Refined& refined,
                       const std::vector<FaceIndex>& faces, Mesher_result& result) {
  using Finder = Thin_strip_finder<BrepTraits, Refined>;
  std::vector<bool> thin(brep.number_of_faces(), false);
  for (int round = 0; round < 2; ++round) {
    std::vector<FaceIndex> reached;
    const std::vector<Refinement_zone> zones =
        Finder(brep, refined, mesher.boundary_numbering(), mesher.wedge_corners())
            .zones(faces, &reached);
    if (zones.empty())
      break;
    for (FaceIndex f : reached)
      thin[f.id()] = true;
    refined.refine(zones);
    result.thin_strip_zones += zones.size();
    result.thin_faces = std::size_t(std::count(thin.begin(), thin.end(), true));
    mesher.discretize_curves(zones);
  }
  const auto moved =
      Finder(brep, refined, mesher.boundary_numbering(), mesher.wedge_corners()).staggered(faces);
  result.staggered_edges = moved.size();
  mesher.move_edge_nodes(moved);
}

template <class Sizing>
void check_sizing(const Sizing& sizing) {
  const double h = CGAL::to_double(sizing.min_spacing());
  if (!(h > 0) || !std::isfinite(h)) {
    std::ostringstream os;
    os << "mesh size specification: the minimum spacing must be a positive number, got " << h;
    throw std::invalid_argument(os.str());
  }
}

} // namespace internal

/// \ingroup PkgAdvancingFrontSurfaceMesherRef
/// Meshes the faces of a B-rep into `mesh`, any `MutableFaceGraph`, and reports what it did.
///
/// Throws `std::invalid_argument` for an empty B-rep or an invalid size, `Invalid_brep` with
/// every problem for an invalid B-rep, and `std::length_error` when the estimated triangle
/// count exceeds the limit; nothing is written into `mesh` then. A face that cannot be meshed
/// does not throw: its report carries the reason and the other faces are meshed.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{front_priority}
///     \cgalParamDescription{the order in which front sides are advanced (a compile-time policy)}
///     \cgalParamType{a model of `FrontPriority`}
///     \cgalParamDefault{`Old_sides_first()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{ideal_point_method}
///     \cgalParamDescription{how the apex of a front side's triangle is placed}
///     \cgalParamType{`Ideal_point_method`}
///     \cgalParamDefault{`Ideal_point_method::improved`}
///   \cgalParamNEnd
///   \cgalParamNBegin{enhance}
///     \cgalParamDescription{whether a face whose front closed is improved by swaps and smoothing}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{check_3d_everywhere}
///     \cgalParamDescription{whether every candidate triangle is also checked in 3D (clearance from
///     the front, no cut through the face's triangles), not only where the parametrization is
///     distorted} \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{faces_to_mesh}
///     \cgalParamDescription{the faces to mesh; the others are reported as not meshed}
///     \cgalParamType{a range of `std::size_t` face ids}
///     \cgalParamDefault{all faces}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_triangles}
///     \cgalParamDescription{the estimated triangle count above which meshing is refused with
///     `std::length_error`} \cgalParamType{a number} \cgalParamDefault{`5e7`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the output mesh's point map}
///     \cgalParamType{a model of `WritablePropertyMap` from
///     `boost::graph_traits<FaceGraph>::vertex_descriptor` to the mesh's point type}
///     \cgalParamDefault{`get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_patch_map}
///     \cgalParamDescription{written: the B-rep face of each mesh face}
///     \cgalParamType{a model of `WritablePropertyMap` from
///     `boost::graph_traits<FaceGraph>::face_descriptor` to `std::size_t`} \cgalParamDefault{none
///     (not written)}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_is_constrained_map}
///     \cgalParamDescription{written: whether a mesh edge lies on a B-rep edge}
///     \cgalParamType{a model of `WritablePropertyMap` from
///     `boost::graph_traits<FaceGraph>::edge_descriptor` to `bool`} \cgalParamDefault{none (not
///     written)}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_brep_entity_map}
///     \cgalParamDescription{written: the B-rep vertex, edge (with its parameter) or face (with its
///     parameters) of each mesh vertex} \cgalParamType{a model of `WritablePropertyMap` from
///     `boost::graph_traits<FaceGraph>::vertex_descriptor` to `Brep_entity`} \cgalParamDefault{none
///     (not written)}
///   \cgalParamNEnd
///   \cgalParamNBegin{skip_invalid_faces}
///     \cgalParamDescription{whether faces that validation finds unfit are reported as
///     `Face_status::invalid_brep` and the others meshed, instead of `Invalid_brep` being thrown}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{repair_intersections}
///     \cgalParamDescription{whether the merged mesh is checked for intersecting triangles and
///     repaired} \cgalParamType{`bool`} \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_repair_rounds}
///     \cgalParamDescription{how many times the faces around intersecting triangle pairs are meshed
///     again with the size halved there (0: the intersections are counted, not repaired)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{`3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_groups}
///     \cgalParamDescription{each face's body (e.g. its solid): triangles of different bodies may
///     touch, as in an assembly, and are neither counted nor repaired} \cgalParamType{a range of
///     `std::size_t`, one per face} \cgalParamDefault{the faces joined through shared edges}
///   \cgalParamNEnd
///   \cgalParamNBegin{refine_thin_faces}
///     \cgalParamDescription{whether the size across faces narrower than it follows their width (at
///     most twice the width across, in the size's metric) and the size along a face's boundary
///     follows the face's own metric there (`false` keeps the size, and slivers, across thin
///     strips)} \cgalParamType{`bool`} \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_curvature_size}
///     \cgalParamDescription{the smallest size the concave curvature of a free-form face may ask
///     for; an automatic size passes its own floor, so that a groove narrower than the size beside
///     it is stepped over rather than followed by slivers} \cgalParamType{a number}
///     \cgalParamDefault{`0` (down to a tenth of the size)}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{told of each step, and may stop the run}
///     \cgalParamType{a model of `AdvancingFrontMesherVisitor`}
///     \cgalParamDefault{`Default_mesher_visitor()` (does nothing)}
///   \cgalParamNEnd
///   \cgalParamNBegin{verbose}
///     \cgalParamDescription{whether a summary is printed to `std::cerr`}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class BrepTraits, class Sizing, class FaceGraph,
          class NamedParameters = parameters::Default_named_parameters,
          std::enable_if_t<!std::is_arithmetic<Sizing>::value, int> = 0>
Mesher_result
advancing_front_surface_mesh(const BrepTraits& brep, const Sizing& sizing, FaceGraph& mesh,
                             const NamedParameters& np = parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::get_parameter_reference;
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();

  if (brep.number_of_faces() == 0)
    throw std::invalid_argument("the B-rep has no face to mesh");
  // The faces in id order, whatever order they were asked in: the mesh does not depend on it.
  std::vector<typename BrepTraits::Face_index> faces;
  if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters,
                                                        internal_np::faces_to_mesh_t>::value) {
    for (std::size_t id : get_parameter(np, internal_np::faces_to_mesh)) {
      if (id >= brep.number_of_faces())
        throw std::invalid_argument("faces_to_mesh: no face " + std::to_string(id) +
                                    " (the B-rep has " + std::to_string(brep.number_of_faces()) +
                                    ")");
      faces.push_back(typename BrepTraits::Face_index(id));
    }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  } else {
    for (auto f : brep.faces())
      faces.push_back(f);
  }

  internal::check_sizing(sizing);
  // A defect is accepted where it is below a fraction of the smallest size around it.
  Brep_validation_report validation =
      internal::validate_faces(brep, faces, [&](const typename BrepTraits::Point_3& p) {
        const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()),
                     z = CGAL::to_double(p.z());
        return internal::defect_acceptance *
               CGAL::to_double(internal::min_spacing_in(sizing, CGAL::Bbox_3(x, y, z, x, y, z)));
      });
  const bool skip_invalid =
      choose_parameter(get_parameter(np, internal_np::skip_invalid_faces), false);
  if (!validation.is_valid() && !skip_invalid)
    throw Invalid_brep(std::move(validation));

  const double limit =
      double(choose_parameter(get_parameter(np, internal_np::maximum_number_of_triangles), 5e7));
  const double estimate = internal::estimated_triangles(brep, sizing);
  if (!(estimate <= limit)) {
    std::ostringstream os;
    os << "the size specification asks for about " << std::llround(estimate)
       << " triangles, more than the limit of " << std::llround(limit)
       << " (raise maximum_number_of_triangles to allow it)";
    throw std::length_error(os.str());
  }

  using Priority_t = std::decay_t<decltype(choose_parameter(
      get_parameter(np, internal_np::front_priority), Old_sides_first()))>;
  const Priority_t priority =
      choose_parameter(get_parameter(np, internal_np::front_priority), Old_sides_first());
  Default_mesher_visitor default_visitor;
  decltype(auto) given =
      choose_parameter(get_parameter_reference(np, CGAL::internal_np::visitor), default_visitor);
  using Visitor_t = std::remove_cv_t<std::remove_reference_t<decltype(given)>>;
  std::optional<Visitor_t> copy;
  Visitor_t& visitor = internal::mutable_visitor(given, copy);
  const bool verbose = choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false);

  // The size as given until intersections ask for it finer somewhere.
  using Refined = Locally_refined_mesh_size_3<Sizing>;
  Refined refined(sizing);
  refined.set_minimum_curvature_spacing(
      double(choose_parameter(get_parameter(np, internal_np::minimum_curvature_size), 0.0)));
  using Mesher = Advancing_front_mesher<BrepTraits, Refined, Priority_t, Visitor_t>;
  Mesher mesher(brep, refined, priority, visitor, mesher_options(np));

  Mesher_result result;
  for (auto f : brep.faces()) {
    Face_report r;
    r.face = f.id();
    r.surface_type = brep.surface_type(f);
    result.faces.push_back(r);
  }
  internal::exclude_invalid_faces(validation, faces, result);
  const auto t0 = clock::now();
  mesher.discretize_curves();
  if (choose_parameter(get_parameter(np, internal_np::refine_thin_faces), true)) {
    internal::refine_thin_faces(brep, mesher, refined, faces, result);
  }
  result.boundary_splits = mesher.boundary_splits();
  const auto t1 = clock::now();
  result.seconds_discretize = std::chrono::duration<double>(t1 - t0).count();
  visitor.on_stage_finished("discretize curves", result.seconds_discretize);

  std::vector<internal::Face_mesh> meshes(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (visitor.stop_requested()) {
      result.faces[faces[i].id()].status = Face_status::stopped;
      continue;
    }
    result.faces[faces[i].id()] = mesher.mesh_face(faces[i], meshes[i]);
    result.ideal_point += result.faces[faces[i].id()].ideal_point;
  }
  result.seconds_triangulate = mesher.seconds_triangulate();
  result.seconds_enhance = mesher.seconds_enhance();
  visitor.on_stage_finished("triangulate", result.seconds_triangulate);
  visitor.on_stage_finished("enhance", result.seconds_enhance);

  const auto t2 = clock::now();
  // Faces that failed keep their boundary but contribute no triangles.
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (result.faces[faces[i].id()].status != Face_status::meshed)
      meshes[i].triangles.clear();
  mesher.split_shared_chords(faces, meshes);
  Merged_mesh merged = mesher.merge(faces, meshes, result);
  result.seconds_merge = std::chrono::duration<double>(clock::now() - t2).count();
  if (choose_parameter(get_parameter(np, internal_np::repair_intersections), true)) {
    const auto t_repair = clock::now();
    const std::size_t rounds =
        choose_parameter(get_parameter(np, internal_np::maximum_repair_rounds), std::size_t(3));
    std::vector<std::size_t> groups;
    if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters,
                                                          internal_np::face_groups_t>::value)
      for (std::size_t g : get_parameter(np, internal_np::face_groups))
        groups.push_back(g);
    internal::repair_intersections(brep, mesher, refined, faces, meshes, merged, std::move(groups),
                                   rounds, visitor, result);
    result.ideal_point = Ideal_point_statistics();
    for (const Face_report& r : result.faces)
      result.ideal_point += r.ideal_point;
    result.seconds_repair = std::chrono::duration<double>(clock::now() - t_repair).count();
    visitor.on_stage_finished("repair", result.seconds_repair);
  }
  std::vector<internal::Face_mesh>().swap(meshes); // the merged arrays hold it all now
  const auto t3 = clock::now();
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_property_map(CGAL::vertex_point, mesh));
  using GT = boost::graph_traits<FaceGraph>;
  auto fpm =
      choose_parameter(get_parameter(np, CGAL::internal_np::face_patch),
                       CGAL::Constant_property_map<typename GT::face_descriptor, std::size_t>(0));
  auto ecm =
      choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                       CGAL::Constant_property_map<typename GT::edge_descriptor, bool>(false));
  auto vem = choose_parameter(
      get_parameter(np, internal_np::vertex_brep_entity_map),
      CGAL::Constant_property_map<typename GT::vertex_descriptor, Brep_entity>(Brep_entity()));
  mesher.write(merged, mesh, vpm, fpm, ecm, vem, result);
  result.size_zones = refined.zones();
  result.seconds_merge += std::chrono::duration<double>(clock::now() - t3).count();
  visitor.on_stage_finished("merge", result.seconds_merge);

  if (verbose) {
    std::cerr << "advancing_front_surface_mesh: " << faces.size() << " faces, "
              << result.failed_faces() << " failed, " << result.triangles << " triangles, "
              << result.vertices << " vertices, " << result.boundary_edges << " boundary edges, "
              << result.nonmanifold_edges << " non-manifold edges, "
              << std::chrono::duration<double>(clock::now() - t_start).count() << " s\n";
    for (const Face_report& r : result.faces)
      if (r.status != Face_status::meshed && r.status != Face_status::not_meshed)
        std::cerr << "  " << r.reason << "\n";
  }
  return result;
}

/// The same with a uniform target edge length `size`.
template <class BrepTraits, class FaceGraph,
          class NamedParameters = parameters::Default_named_parameters>
Mesher_result
advancing_front_surface_mesh(const BrepTraits& brep, double size, FaceGraph& mesh,
                             const NamedParameters& np = parameters::default_values()) {
  using Kernel = typename CGAL::Kernel_traits<typename BrepTraits::Point_3>::Kernel;
  if (!(size > 0) || !std::isfinite(size)) {
    std::ostringstream os;
    os << "target edge length must be a positive number, got " << size;
    throw std::invalid_argument(os.str());
  }
  return advancing_front_surface_mesh(brep, Uniform_mesh_size_3<Kernel>(size), mesh, np);
}

} // namespace Advancing_front_surface_mesher

using Advancing_front_surface_mesher::advancing_front_surface_mesh;

} // namespace CGAL

#endif
