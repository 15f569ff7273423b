// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_INTERSECTION_REPAIR_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_INTERNAL_INTERSECTION_REPAIR_H

// The triangle pairs of a merged mesh that cut each other, sorted into what a finer mesh mends
// (chords of curved faces cutting a close neighbour: thin walls, small dihedral angles, folds)
// and what it cannot, because the CAD itself is at fault: two faces whose surfaces cross, or
// that lie on one another, or one face whose surface passes through itself, or two faces that
// meet along one curve given twice (coincident edges). The test is on the CAD, not on the mesh: the
// vertices of a mesh triangle lie exactly on their own face's surface, so when those of one face
// are found on both sides of the other face's surface, well beyond the tolerances, the surfaces
// cross.

#include <CGAL/Advancing_front_surface_mesher/Mesh_quality.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_result.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Locally_refined_mesh_size_3.h>
#include <CGAL/Advancing_front_surface_mesher/Types.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Coincident_edges.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {
namespace internal {

struct Intersection_analysis {
  std::size_t pairs = 0; ///< triangle pairs of one body that intersect
  std::vector<Refinement_zone> zones;
  std::vector<Cad_defect> defects;
  std::vector<Close_sheets> close_sheets;
  std::vector<std::uint32_t> folded_faces; ///< unguarded faces with intersecting pairs of their own
};

/// What the intersecting pairs of a mesh (`points`, `triangles`, the CAD face of each) say.
/// New zones halve the current size of `sizing` (a `Locally_refined_mesh_size_3`) around the
/// pairs a finer mesh can mend.
template <class BrepTraits, class Points, class Triangles, class Refined>
class Intersection_classifier {
  using Point_3 = typename BrepTraits::Point_3;

public:
  /// `group[f]`: the body of CAD face f; pairs between bodies are contacts of an assembly.
  /// `interior[v]`: whether vertex v lies inside its face (not on a B-rep edge or vertex).
  Intersection_classifier(const BrepTraits& brep, const Points& points, const Triangles& triangles,
                          const std::vector<std::uint32_t>& triangle_face,
                          const std::vector<std::size_t>& group, const std::vector<bool>& interior,
                          const Refined& sizing)
      : m_brep(brep), m_p(points), m_t(triangles), m_face(triangle_face), m_group(group),
        m_interior(interior), m_sizing(sizing) {}

  /// `with_zones`: whether the refinement zones are wanted (not after the last round).
  /// `guarded(f)`: whether face f was meshed with its folds guarded already; the pairs of a face
  /// of its own get zones only then (it is meshed again guarded at the same size first).
  template <class Guarded>
  Intersection_analysis run(bool with_zones, const Guarded& guarded) {
    Intersection_analysis out;
    std::vector<std::array<double, 3>> pts(m_p.size());
    for (std::size_t i = 0; i < m_p.size(); ++i)
      pts[i] = {m_p[i].x(), m_p[i].y(), m_p[i].z()};
    std::vector<std::array<std::size_t, 3>> tris(m_t.size());
    for (std::size_t i = 0; i < m_t.size(); ++i)
      tris[i] = {m_t[i][0], m_t[i][1], m_t[i][2]};
    std::vector<std::pair<std::size_t, std::size_t>> pairs = self_intersecting_pairs(pts, tris);
    pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                               [&](const auto& q) {
                                 return m_group[m_face[q.first]] != m_group[m_face[q.second]];
                               }),
                pairs.end());
    std::sort(pairs.begin(), pairs.end()); // whatever order the search found them in
    out.pairs = pairs.size();
    if (pairs.empty())
      return out;
    index_vertex_faces(pairs);
    // Pairs by face pair; the CAD is asked about a face pair once, on a sample of its pairs.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> by_faces;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const std::uint32_t f = m_face[pairs[k].first], g = m_face[pairs[k].second];
      by_faces[{std::min(f, g), std::max(f, g)}].push_back(k);
    }
    std::unordered_set<std::uint64_t> zone_cells;
    for (const auto& [fg, ks] : by_faces) {
      if (std::optional<Cad_defect> d = cad_defect(fg.first, fg.second, pairs, ks)) {
        out.defects.push_back(*d);
        continue;
      }
      const bool folded = fg.first == fg.second;
      if (folded && !guarded(fg.first)) {
        out.folded_faces.push_back(fg.first);
        continue;
      }
      if (!folded)
        if (std::optional<Close_sheets> c = close_sheets(fg.first, fg.second, pairs, ks))
          out.close_sheets.push_back(*c);
      if (with_zones)
        for (std::size_t k : ks)
          add_zone(pairs[k], zone_cells, out.zones);
    }
    if (with_zones && !out.close_sheets.empty())
      near_sheet_zones(out.close_sheets, out.zones);
    return out;
  }

private:
  // For the vertices of intersecting triangles, the CAD faces whose triangles use them: a
  // vertex on face g's boundary lies on g's surface by construction and says nothing.
  void index_vertex_faces(const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
    for (const auto& [i, j] : pairs)
      for (std::size_t t : {i, j})
        for (std::uint32_t v : m_t[t])
          m_vertex_faces[v];
    for (std::size_t t = 0; t < m_t.size(); ++t)
      for (std::uint32_t v : m_t[t]) {
        auto it = m_vertex_faces.find(v);
        if (it != m_vertex_faces.end() &&
            std::find(it->second.begin(), it->second.end(), m_face[t]) == it->second.end())
          it->second.push_back(m_face[t]);
      }
  }
  bool on_face(std::uint32_t v, std::uint32_t f) const {
    const auto& fs = m_vertex_faces.at(v);
    return std::find(fs.begin(), fs.end(), f) != fs.end();
  }

  // The signed distances from surface g of the vertices of triangle t that are not g's own,
  // found near triangle `near` of g (a foot far from it is another part of the surface); 0 for
  // those within `eps` of it. When t is a triangle of g too, the distances are to the sheet of
  // g that `near` lies on: the feet are sought from the parameters of one of its corners, inside
  // the face where it has one, and only t's corners inside the face count (those on its edges
  // lie off the surface by up to the edges' tolerances, far more than the face's: on two sheets
  // closer than that, a corner on an edge finds the other sheet as often as its own).
  std::vector<double> sides(std::size_t t, std::uint32_t g, std::size_t near, double eps) const {
    std::vector<double> s;
    const auto& q = m_t[near];
    const Vec3 c = centroid(near);
    const double reach = longest_side(near);
    const typename BrepTraits::Face_index face(g);
    const bool same_face = m_face[t] == g;
    std::optional<typename BrepTraits::Point_2> sheet;
    if (same_face) {
      const auto inside =
          std::find_if(q.begin(), q.end(), [&](std::uint32_t v) { return m_interior[v]; });
      const auto& p = m_p[inside != q.end() ? *inside : q[0]];
      const auto r = m_brep.project(face, Point_3(p.x(), p.y(), p.z()));
      if (!r.success)
        return s;
      sheet = r.uv;
    }
    for (std::uint32_t v : m_t[t]) {
      if (same_face ? !m_interior[v] || std::count(q.begin(), q.end(), v) > 0 : on_face(v, g))
        continue;
      const auto& p = m_p[v];
      const auto r = m_brep.project(face, Point_3(p.x(), p.y(), p.z()), sheet);
      // A foot past a pole (outside the bounds of a direction that does not wrap) has the
      // surface's normal turned over.
      if (!r.success || !inside_bounds(face, r.uv))
        continue;
      const auto foot = to_vec3(r.point);
      if ((foot - c).norm() > 2 * reach + (p - c).norm())
        continue;
      // No side at a pole or a collapsed edge: the normal is not defined there.
      const auto e = m_brep.evaluate(face, r.uv, 1);
      const Vec3 du = to_vec3(e.du), dv = to_vec3(e.dv);
      Vec3 n = du.cross(dv);
      if (!(n.norm() > 1e-4 * std::max(du.squaredNorm(), dv.squaredNorm())))
        continue;
      n.normalize();
      // A foot clamped to the face's parameter bounds is no orthogonal projection: its side
      // says nothing about where p is.
      const double along = (p - foot).dot(n), d = (p - foot).norm();
      if (d <= eps)
        s.push_back(0);
      else if (std::abs(along) >= 0.99 * d)
        s.push_back(along);
    }
    return s;
  }

  // Faces f and g at fault in the CAD: on a sample of their pairs, each triangle's vertices are
  // tested against the other face's surface. Within one face (f == g) only a crossing counts:
  // the triangles of a fold of the mesh lie on one sheet, those of a folded surface on two.
  std::optional<Cad_defect>
  cad_defect(std::uint32_t f, std::uint32_t g,
             const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
             const std::vector<std::size_t>& ks) const {
    const double eps = 100 * std::max(CGAL::to_double(m_brep.tolerance(face(f))),
                                      CGAL::to_double(m_brep.tolerance(face(g))));
    // Within one face more samples: a stalled front's folds lie among the sheets' pairs.
    const std::size_t samples = std::min<std::size_t>(ks.size(), f == g ? 48 : 12);
    std::size_t crossing = 0, lying = 0;
    double depth = 0;
    for (std::size_t s = 0; s < samples; ++s) {
      const auto [i, j] = pairs[ks[s * ks.size() / samples]];
      const std::size_t a = m_face[i] == f ? i : j, b = a == i ? j : i;
      bool crosses = false, lies = false;
      for (const auto& [t, other, near] : {std::array<std::size_t, 3>{a, g, b}, {b, f, a}}) {
        const std::vector<double> d = sides(t, std::uint32_t(other), near, eps);
        if (d.empty())
          continue;
        const double hi = *std::max_element(d.begin(), d.end()),
                     lo = *std::min_element(d.begin(), d.end());
        if (hi > eps && lo < -eps) {
          crosses = true;
          depth = std::max(depth, std::min(hi, -lo));
        }
        if (hi <= eps && lo >= -eps)
          lies = true;
      }
      crossing += crosses;
      lying += lies && !crosses;
    }
    if (ks.size() < 3) // too little to blame the CAD for
      return std::nullopt;
    Cad_defect d;
    d.faces = {f, g};
    d.triangle_pairs = ks.size();
    if (f == g) {
      // A third of the pairs that tell one way or the other, and a sixth of all: the others'
      // corners lie on edges, whose tolerance may exceed the sheets' distance.
      if (crossing < 3 || 3 * crossing < crossing + lying || 6 * crossing < samples)
        return std::nullopt;
      d.kind = Cad_defect::self_crossing_face;
      d.measure = depth;
      return d;
    }
    if (2 * lying > samples) {
      d.kind = Cad_defect::coincident_faces;
      d.measure = overlap_area(f, g, pairs, ks);
      return d;
    }
    if (3 * crossing >= samples && crossing > 0) {
      d.kind = Cad_defect::crossing_faces;
      d.measure = depth;
      return d;
    }
    return met_twice(f, g, pairs, ks, eps, d);
  }

  // Faces f and g whose surfaces lie closer than their chords sag: on a sample of their pairs,
  // each triangle's vertices lie on one side of the other face's surface, and its centroid lies
  // off its own surface by at least half that distance. Medians, so that a few pairs near the
  // faces' common edge do not decide.
  std::optional<Close_sheets>
  close_sheets(std::uint32_t f, std::uint32_t g,
               const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
               const std::vector<std::size_t>& ks) const {
    const std::size_t samples = std::min<std::size_t>(ks.size(), 12);
    std::vector<double> clearance, sag, size;
    for (std::size_t s = 0; s < samples; ++s) {
      const auto [i, j] = pairs[ks[s * ks.size() / samples]];
      const std::size_t a = m_face[i] == f ? i : j, b = a == i ? j : i;
      for (const auto& [t, other, near] : {std::array<std::size_t, 3>{a, g, b}, {b, f, a}}) {
        const std::vector<double> d = sides(t, std::uint32_t(other), near, 0);
        const std::optional<double> off = sagitta(t);
        if (d.empty() || !off)
          continue;
        const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
        if (*lo < 0 && *hi > 0)
          continue;
        clearance.push_back(std::min(std::abs(*lo), std::abs(*hi)));
        sag.push_back(*off);
        size.push_back(longest_side(t));
      }
    }
    if (2 * clearance.size() < samples) // most samples on one side: the test applies
      return std::nullopt;
    Close_sheets c;
    c.faces = {f, g};
    c.clearance = median(clearance);
    c.sagitta = median(sag);
    c.size = median(size);
    c.triangle_pairs = ks.size();
    if (!(c.sagitta >= 0.5 * c.clearance) || !(c.sagitta > 0))
      return std::nullopt;
    // Both sheets' chords may sag towards each other: together less than the gap.
    c.needed_size = c.size * std::sqrt(c.clearance / (2 * c.sagitta));
    return c;
  }

  // How far the centroid of triangle t lies off its own face's surface, on the sheet its first
  // corner lies on.
  std::optional<double> sagitta(std::size_t t) const {
    const std::optional<Vec3> v = sag_vector(t);
    return v ? std::optional<double>(v->norm()) : std::nullopt;
  }
  // From the centroid's foot on the surface to the centroid.
  std::optional<Vec3> sag_vector(std::size_t t) const {
    const typename BrepTraits::Face_index f(m_face[t]);
    const std::optional<typename BrepTraits::Point_2> corner = parameters(m_t[t][0], m_face[t]);
    if (!corner)
      return std::nullopt;
    const Vec3 c = centroid(t);
    const auto r = m_brep.project(f, Point_3(c.x(), c.y(), c.z()), corner);
    if (!r.success)
      return std::nullopt;
    return Vec3(c - to_vec3(r.point));
  }

  // The parameters of vertex v on face f, found once (a vertex is the corner of several
  // triangles). The search without a hint is the costly one: it starts from the parameters
  // found last on the face, and a foot off the vertex (which lies on its face's surface)
  // means another basin, searched for without hint.
  std::optional<typename BrepTraits::Point_2> parameters(std::uint32_t v, std::uint32_t f) const {
    const std::uint64_t key = std::uint64_t(v) << 32 | f;
    const auto it = m_parameters.find(key);
    if (it != m_parameters.end())
      return it->second;
    const auto& p = m_p[v];
    const Point_3 q(p.x(), p.y(), p.z());
    std::optional<typename BrepTraits::Point_2> uv;
    const auto last = m_last_parameters.find(f);
    if (last != m_last_parameters.end()) {
      const auto r = m_brep.project(face(f), q, last->second);
      const double eps = 100 * CGAL::to_double(m_brep.tolerance(face(f))) + 1e-9 * p.norm();
      if (r.success && CGAL::to_double(r.distance) <= eps)
        uv = r.uv;
    }
    if (!uv) {
      const auto r = m_brep.project(face(f), q);
      if (r.success)
        uv = r.uv;
    }
    m_parameters.emplace(key, uv);
    if (uv)
      m_last_parameters[f] = *uv;
    return uv;
  }

  static double median(std::vector<double> x) {
    std::nth_element(x.begin(), x.begin() + std::ptrdiff_t(x.size() / 2), x.end());
    return x[x.size() / 2];
  }

  // Faces f and g meeting along two coincident edges, most of the sampled pairs along them.
  std::optional<Cad_defect> met_twice(std::uint32_t f, std::uint32_t g,
                                      const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                      const std::vector<std::size_t>& ks, double eps,
                                      Cad_defect d) const {
    const auto e = coincident_edges(m_brep, face(f), face(g), eps);
    if (!e)
      return std::nullopt;
    const std::size_t samples = std::min<std::size_t>(ks.size(), 12);
    std::size_t along = 0;
    for (std::size_t s = 0; s < samples; ++s) {
      const auto [i, j] = pairs[ks[s * ks.size() / samples]];
      const std::size_t t = m_face[i] == f ? i : j;
      const Vec3 c = centroid(t);
      const auto r = m_brep.project(e->a, Point_3(c.x(), c.y(), c.z()));
      along += r.success && CGAL::to_double(r.distance) <= longest_side(t);
    }
    if (2 * along < samples)
      return std::nullopt;
    d.kind = Cad_defect::coincident_edges;
    d.edges = {e->a.id(), e->b.id()};
    d.measure = e->distance;
    std::vector<std::size_t> on_curve;
    for (const auto edge : {e->a, e->b})
      for (const auto& c : m_brep.coedges(edge))
        on_curve.push_back(m_brep.face(c).id());
    std::sort(on_curve.begin(), on_curve.end());
    d.faces_on_curve =
        std::size_t(std::unique(on_curve.begin(), on_curve.end()) - on_curve.begin());
    return d;
  }

  // The area of the triangles of either face that take part in the pairs, the smaller of the
  // two: how much of one face lies on the other.
  double overlap_area(std::uint32_t f, std::uint32_t g,
                      const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                      const std::vector<std::size_t>& ks) const {
    std::unordered_set<std::size_t> seen;
    double area[2] = {0, 0};
    for (std::size_t k : ks)
      for (std::size_t t : {pairs[k].first, pairs[k].second})
        if (seen.insert(t).second) {
          const auto& q = m_t[t];
          area[m_face[t] == g && f != g] +=
              0.5 * (m_p[q[1]] - m_p[q[0]]).cross(m_p[q[2]] - m_p[q[0]]).norm();
        }
    return std::min(area[0], area[1]);
  }

  // Two sheets closer than their chords sag cross wherever they come that close, not only where
  // they happened to cross: a round that found such sheets looks along the normal of each of
  // their triangles for another face of its body, on the side its chord sags towards, and
  // refines the triangles whose sag exceeds a quarter of the clearance so that they sag less (the
  // sag goes as the square of the size). One ball per cell of twice the triangles' size, the
  // smallest factor of the cell's triangles. Only the faces found too close are looked along:
  // on an assembly of tubes every thin wall comes that close, and refining those whose chords
  // did not cross multiplied the triangles (inventor_11752: 32 616 balls for 16 pairs).
  void near_sheet_zones(const std::vector<Close_sheets>& sheets,
                        std::vector<Refinement_zone>& zones) {
    using K = CGAL::Simple_cartesian<double>;
    using Triangle_list = std::vector<K::Triangle_3>;
    using Tree = CGAL::AABB_tree<
        CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Triangle_list::const_iterator>>>;
    const auto point = [&](std::uint32_t v) {
      return K::Point_3(m_p[v].x(), m_p[v].y(), m_p[v].z());
    };
    std::vector<char> close(m_group.size(), 0); // by face
    for (const Close_sheets& c : sheets)
      for (std::size_t f : c.faces)
        close[f] = 1;
    // The other sheets are looked for within reach of the close faces' triangles only.
    CGAL::Bbox_3 reach;
    for (std::size_t t = 0; t < m_t.size(); ++t)
      if (close[m_face[t]]) {
        const double h = longest_side(t);
        for (std::uint32_t v : m_t[t])
          reach += CGAL::Bbox_3(m_p[v].x() - h, m_p[v].y() - h, m_p[v].z() - h, m_p[v].x() + h,
                                m_p[v].y() + h, m_p[v].z() + h);
      }
    Triangle_list list;
    std::vector<std::size_t> listed; // the triangle of each entry of the list
    for (std::size_t t = 0; t < m_t.size(); ++t) {
      const auto& q = m_t[t];
      K::Triangle_3 tri(point(q[0]), point(q[1]), point(q[2]));
      if (CGAL::do_overlap(tri.bbox(), reach)) {
        list.push_back(tri);
        listed.push_back(t);
      }
    }
    const Tree tree(list.begin(), list.end());
    std::map<std::array<std::int64_t, 4>, double> cells; // (exponent, cell) -> factor
    std::vector<Triangle_list::const_iterator> hits;
    for (std::size_t t = 0; t < m_t.size(); ++t) {
      if (!close[m_face[t]])
        continue;
      const auto& q = m_t[t];
      const Vec3 c = centroid(t);
      const Vec3 n = (m_p[q[1]] - m_p[q[0]]).cross(m_p[q[2]] - m_p[q[0]]).normalized();
      const double h = longest_side(t);
      if (!n.allFinite() || !(h > 0))
        continue;
      const Vec3 a = c - 0.9 * h * n, b = c + 0.9 * h * n;
      hits.clear();
      tree.all_intersected_primitives(
          K::Segment_3(K::Point_3(a.x(), a.y(), a.z()), K::Point_3(b.x(), b.y(), b.z())),
          std::back_inserter(hits));
      double below = HUGE_VAL, above = HUGE_VAL; // the nearest other sheet along -n and +n
      for (const auto& it : hits) {
        const std::size_t u = listed[std::size_t(it - list.cbegin())];
        if (m_face[u] == m_face[t] || m_group[m_face[u]] != m_group[m_face[t]] ||
            std::any_of(q.begin(), q.end(), [&](std::uint32_t v) {
              return std::count(m_t[u].begin(), m_t[u].end(), v) > 0;
            }))
          continue;
        if (const std::optional<double> d = along_normal(c, n, u))
          (*d < 0 ? below : above) = std::min(*d < 0 ? below : above, std::abs(*d));
      }
      if (below == HUGE_VAL && above == HUGE_VAL)
        continue;
      const std::optional<Vec3> sag = sag_vector(t);
      if (!sag)
        continue;
      const double s = sag->norm(), d = sag->dot(n) < 0 ? below : above;
      const double clearance = s + d;
      if (!(s > 0.25 * clearance))
        continue;
      const double factor = std::max(0.3, 0.9 * std::sqrt(0.25 * clearance / s));
      int e = 0;
      std::frexp(h, &e);
      const double cell = std::ldexp(2.0, e); // twice the size rounded up to a power of two
      std::array<std::int64_t, 4> key{e, std::int64_t(std::floor(c.x() / cell)),
                                      std::int64_t(std::floor(c.y() / cell)),
                                      std::int64_t(std::floor(c.z() / cell))};
      auto [it, fresh] = cells.emplace(key, factor);
      if (!fresh)
        it->second = std::min(it->second, factor);
    }
    for (const auto& [key, factor] : cells) {
      const double cell = std::ldexp(2.0, int(key[0]));
      const std::array<double, 3> centre{(double(key[1]) + 0.5) * cell,
                                         (double(key[2]) + 0.5) * cell,
                                         (double(key[3]) + 0.5) * cell};
      // The cell's triangles are at least a quarter of it long.
      zones.push_back(scaled_zone(centre, 0.87 * cell, factor, 0.25 * cell));
    }
  }

  // Where the line through c along n meets the plane of triangle u, as a multiple of n (the
  // tree found that the segment meets the triangle); none when they are parallel.
  std::optional<double> along_normal(const Vec3& c, const Vec3& n, std::size_t u) const {
    const Vec3& p0 = m_p[m_t[u][0]];
    const Vec3 m = (m_p[m_t[u][1]] - p0).cross(m_p[m_t[u][2]] - p0);
    const double across = n.dot(m);
    if (!(std::abs(across) > 1e-12 * m.norm()))
      return std::nullopt;
    return (p0 - c).dot(m) / across;
  }

  // A ball around the pair at half the size there; one per cell of that size.
  void add_zone(const std::pair<std::size_t, std::size_t>& pair,
                std::unordered_set<std::uint64_t>& cells,
                std::vector<Refinement_zone>& zones) const {
    Vec3 c = Vec3::Zero();
    for (std::size_t t : {pair.first, pair.second})
      for (int k = 0; k < 3; ++k)
        c += m_p[m_t[t][k]] / 6;
    const double longest = std::max(longest_side(pair.first), longest_side(pair.second));
    const double h = std::max(
        longest, CGAL::to_double(m_sizing.spacing(typename Refined::Point_3(c.x(), c.y(), c.z()))));
    const auto cell = [&](double x) { return std::uint64_t(std::int64_t(std::floor(x / h))); };
    const std::uint64_t key =
        (cell(c.x()) * 73856093u) ^ (cell(c.y()) * 19349663u) ^ (cell(c.z()) * 83492791u);
    if (!cells.insert(key).second)
      return;
    zones.push_back(scaled_zone({c.x(), c.y(), c.z()}, 1.5 * h, 0.5, corner_spacing(pair)));
  }

  // The largest size asked for at the pair's corners: what they were meshed with, where the
  // size at their centre may be a narrower zone's.
  double corner_spacing(const std::pair<std::size_t, std::size_t>& pair) const {
    double h = 0;
    for (std::size_t t : {pair.first, pair.second})
      for (std::uint32_t v : m_t[t])
        h = std::max(h, CGAL::to_double(m_sizing.spacing(
                            typename Refined::Point_3(m_p[v].x(), m_p[v].y(), m_p[v].z()))));
    return h;
  }

  // A zone scaling the size there by `factor`, and the size the curvature's refinement is
  // bounded by too: where it is the curvature that sets the size across, only that bound
  // brings the chords closer to the surface. It asks for no less than `factor` times `length`,
  // the refined triangles' size: the sizing's factor at the centre may be a narrow zone's
  // (a slit 0.001 wide at size 0.5: 0.016), and the ball, as wide as the triangles, spread it
  // over the faces around (piattello: a plane of 17 k triangles meshed again with 16 M).
  Refinement_zone scaled_zone(const std::array<double, 3>& centre, double radius, double factor,
                              double length) const {
    Refinement_zone z(centre, radius, factor * m_sizing.factor(centre));
    z.curvature_factor = factor * m_sizing.curvature_factor(centre);
    z.min_size = factor * length;
    return z;
  }

  Vec3 centroid(std::size_t t) const {
    const auto& q = m_t[t];
    return (m_p[q[0]] + m_p[q[1]] + m_p[q[2]]) / 3;
  }
  double longest_side(std::size_t t) const {
    const auto& q = m_t[t];
    double longest = 0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (m_p[q[k]] - m_p[q[(k + 1) % 3]]).norm());
    return longest;
  }

  template <class Face, class Uv>
  bool inside_bounds(Face f, const Uv& uv) const {
    const auto b = m_brep.parameter_bounds(f);
    const double u = CGAL::to_double(uv.x()), v = CGAL::to_double(uv.y());
    const double mu = 1e-9 * (1 + b.u.length()), mv = 1e-9 * (1 + b.v.length());
    return (m_brep.is_u_periodic(f) || (u >= b.u.min - mu && u <= b.u.max + mu)) &&
           (m_brep.is_v_periodic(f) || (v >= b.v.min - mv && v <= b.v.max + mv));
  }

  static typename BrepTraits::Face_index face(std::uint32_t f) {
    return typename BrepTraits::Face_index(f);
  }

  const BrepTraits& m_brep;
  const Points& m_p;
  const Triangles& m_t;
  const std::vector<std::uint32_t>& m_face;
  const std::vector<std::size_t>& m_group;
  const std::vector<bool>& m_interior;
  const Refined& m_sizing;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> m_vertex_faces;
  mutable std::unordered_map<std::uint64_t, std::optional<typename BrepTraits::Point_2>>
      m_parameters;
  mutable std::unordered_map<std::uint32_t, typename BrepTraits::Point_2> m_last_parameters;
};

} // namespace internal
} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
