// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_RASTERIZATION_RASTERIZE_BREP_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_RASTERIZATION_RASTERIZE_BREP_H

// The rasterization of a whole B-rep (paper section 6): every edge, then every face, each with
// the sampling parameters of its group, gives raster boxes; a Cartesian background mesh built
// from them is the automatic size specification.

#include <CGAL/Advancing_front_surface_mesher/Rasterization/Curve_rasterization.h>
#include <CGAL/Advancing_front_surface_mesher/Rasterization/Surface_rasterization.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Cartesian_background_mesh_size_3.h>

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

/// A named set of faces and edges rasterized with their own parameters (the paper's 'ADTs' and
/// 'Nearfield' groups). An edge takes the parameters of the first group naming it, else the
/// finest of the groups of the faces using it; a face those of the first group naming it.
struct Rasterization_group {
  std::string name;
  std::vector<std::size_t> faces, edges;
  Rasterization_parameters parameters;
};

/// The raster boxes of a B-rep, curves' first, and what it took.
struct Brep_rasterization {
  std::vector<Raster_box> boxes;
  std::size_t curve_boxes = 0, surface_boxes = 0;
  double seconds = 0;
};

namespace internal {

inline Rasterization_parameters finest(const Rasterization_parameters& a,
                                       const Rasterization_parameters& b) {
  return {std::min(a.min_length, b.min_length), std::min(a.max_length, b.max_length),
          std::min(a.max_angle, b.max_angle)};
}

// The parameters of every face and edge: the defaults overridden by the groups.
template <class Traits>
std::pair<std::vector<Rasterization_parameters>, std::vector<Rasterization_parameters>>
entity_parameters(const Traits& tr, const Rasterization_parameters& p,
                  const std::vector<Rasterization_group>& groups) {
  std::vector<std::optional<Rasterization_parameters>> face(tr.number_of_faces()),
      edge(tr.number_of_edges());
  for (const Rasterization_group& g : groups) {
    g.parameters.check();
    for (std::size_t f : g.faces) {
      if (f >= face.size())
        throw std::invalid_argument("rasterization group '" + g.name + "': no face " +
                                    std::to_string(f));
      if (!face[f])
        face[f] = g.parameters;
    }
    for (std::size_t e : g.edges) {
      if (e >= edge.size())
        throw std::invalid_argument("rasterization group '" + g.name + "': no edge " +
                                    std::to_string(e));
      if (!edge[e])
        edge[e] = g.parameters;
    }
  }
  std::vector<std::optional<Rasterization_parameters>> from_faces(edge.size());
  for (auto f : tr.faces())
    for (std::size_t l = 0; l < tr.number_of_loops(f); ++l)
      for (auto c : tr.loop(f, l)) {
        const std::size_t e = tr.edge(c).id();
        const Rasterization_parameters q = face[f.id()].value_or(p);
        from_faces[e] = from_faces[e] ? finest(*from_faces[e], q) : q;
      }
  std::vector<Rasterization_parameters> fp(face.size()), ep(edge.size());
  for (std::size_t f = 0; f < face.size(); ++f)
    fp[f] = face[f].value_or(p);
  for (std::size_t e = 0; e < edge.size(); ++e)
    ep[e] = edge[e] ? *edge[e] : from_faces[e].value_or(p);
  return {fp, ep};
}

} // namespace internal

/// Rasterizes every edge and face of `tr` with parameters `p`, or those of their group.
template <class Traits>
Brep_rasterization rasterize_brep(const Traits& tr, const Rasterization_parameters& p,
                                  const std::vector<Rasterization_group>& groups = {},
                                  const Surface_rasterization_options& o = {}) {
  p.check();
  const auto start = std::chrono::steady_clock::now();
  const auto [face_p, edge_p] = internal::entity_parameters(tr, p, groups);
  Brep_rasterization r;
  std::vector<std::vector<Raster_segment>> segments(tr.number_of_edges());
  for (auto e : tr.edges()) {
    // A construction frame far larger than the part would set the sizes otherwise.
    if (!internal::bounds_a_face(tr, e))
      continue;
    segments[e.id()] = rasterize_curve(tr, e, edge_p[e.id()]);
    // A curve shorter than Lmin asks for its own length, but not below a tenth of Lmin: an
    // edge of a few tolerances (a sliver left by the CAD) would otherwise ask for millions of
    // triangles around it.
    for (const Raster_segment& s : segments[e.id()])
      r.boxes.push_back({s.box, std::max(s.length, 0.1 * edge_p[e.id()].min_length)});
  }
  r.curve_boxes = r.boxes.size();
  const auto of_edge = [&](typename Traits::Edge_index e) -> const std::vector<Raster_segment>& {
    return segments[e.id()];
  };
  for (auto f : tr.faces()) {
    Face_rasterization fr = rasterize_face(tr, f, face_p[f.id()], of_edge, o);
    r.boxes.insert(r.boxes.end(), fr.boxes.begin(), fr.boxes.end());
  }
  r.surface_boxes = r.boxes.size() - r.curve_boxes;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

/// The smallest box holding every raster box.
inline CGAL::Bbox_3 raster_extent(const Brep_rasterization& r) {
  CGAL::Bbox_3 b;
  for (const Raster_box& x : r.boxes)
    b += x.box;
  return b;
}

/// The Cartesian background mesh of a rasterization: the boxes' extent grown by
/// `default_size` on every side, the sample lengths prolonged with `slope` up to
/// `default_size` (Lmax, usually).
template <class Kernel>
Cartesian_background_mesh_size_3<Kernel>
make_cartesian_background(const Brep_rasterization& r, double default_size, double slope) {
  if (r.boxes.empty())
    throw std::invalid_argument("rasterization: no raster box (the model has no curve or face)");
  const CGAL::Bbox_3 e = raster_extent(r);
  const double m = default_size;
  const CGAL::Bbox_3 domain(e.xmin() - m, e.ymin() - m, e.zmin() - m, e.xmax() + m, e.ymax() + m,
                            e.zmax() + m);
  using Box = typename Cartesian_background_mesh_size_3<Kernel>::Sized_box;
  std::vector<Box> boxes;
  boxes.reserve(r.boxes.size());
  for (const Raster_box& b : r.boxes)
    boxes.push_back({b.box, b.length});
  return Cartesian_background_mesh_size_3<Kernel>(domain, default_size, slope, boxes);
}

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
