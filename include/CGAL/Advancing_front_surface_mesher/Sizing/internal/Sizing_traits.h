// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_INTERNAL_SIZING_TRAITS_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_SIZING_INTERNAL_SIZING_TRAITS_H

// Detection of the optional members of a MeshSizeSpecification_3, so that the mesher uses a
// model's anisotropic metric or its box query when it has one, and falls back otherwise.

#include <CGAL/Bbox_3.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

template <class S, class P, class = void>
struct Has_metric : std::false_type {};
template <class S, class P>
struct Has_metric<S, P,
                  std::void_t<decltype(std::declval<const S&>().metric(std::declval<const P&>()))>>
    : std::true_type {};

template <class S, class = void>
struct Has_box_min_spacing : std::false_type {};

/// How much longer along the curvature than across it a triangle may be on a face the
/// curvature refines: the size's own bound where it has one (`curvature_aspect()`),
/// default_curvature_aspect otherwise.
template <class S, class = void>
struct Has_curvature_aspect : std::false_type {};
template <class S>
struct Has_curvature_aspect<S, std::void_t<decltype(std::declval<const S&>().curvature_aspect())>>
    : std::true_type {};
/// The size the curvature's refinement is bounded by (`curvature_spacing(p)`), where the size has
/// one: the curvature refines at most max_curvature_stretch times below it, whatever the thin-face
/// zones did to the size.
template <class S, class P, class = void>
struct Has_curvature_spacing : std::false_type {};
template <class S, class P>
struct Has_curvature_spacing<
    S, P,
    std::void_t<decltype(std::declval<const S&>().curvature_spacing(std::declval<const P&>()))>>
    : std::true_type {};
/// The smallest size the curvature may ask for (`minimum_curvature_spacing(p)`), where the size
/// has one: an automatic size already follows the curvature down to its own floor.
template <class S, class P, class = void>
struct Has_minimum_curvature_spacing : std::false_type {};
template <class S, class P>
struct Has_minimum_curvature_spacing<
    S, P,
    std::void_t<decltype(std::declval<const S&>().minimum_curvature_spacing(
        std::declval<const P&>()))>> : std::true_type {};
template <class S>
struct Has_box_min_spacing<S, std::void_t<decltype(std::declval<const S&>().min_spacing(
                                  std::declval<const CGAL::Bbox_3&>()))>> : std::true_type {};

/// The smallest spacing in a box: the model's own answer where it has one, the global
/// minimum otherwise (always a valid lower bound).
template <class Sizing>
auto min_spacing_in(const Sizing& s, const CGAL::Bbox_3& box) {
  if constexpr (Has_box_min_spacing<Sizing>::value)
    return s.min_spacing(box);
  else
    return s.min_spacing();
}

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
