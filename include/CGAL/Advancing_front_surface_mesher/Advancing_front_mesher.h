// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_ADVANCING_FRONT_SURFACE_MESHER_ADVANCING_FRONT_MESHER_H
#define CGAL_ADVANCING_FRONT_SURFACE_MESHER_ADVANCING_FRONT_MESHER_H

// The mesher, step by step (paper figure 4): discretize every B-rep edge once, build each
// face's initial front, triangulate it, enhance it, merge the face meshes by their shared edge
// nodes. The steps are public so that remeshing and parallel drivers can call them one by one;
// a face's mesh depends only on that face, its boundary nodes and the size specification.

#include <CGAL/Advancing_front_surface_mesher/Front_priority.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_options.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_result.h>
#include <CGAL/Advancing_front_surface_mesher/Mesher_visitor.h>
#include <CGAL/Advancing_front_surface_mesher/Sizing/Refinement_zone.h>
#include <CGAL/Advancing_front_surface_mesher/Utility/internal/Box_hierarchy.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Curve_discretizer.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Enhancer.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Face_geometry.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Face_mesh_border.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Front_crossings.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Front_triangulator.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Hole_closer.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Initial_front.h>
#include <CGAL/Advancing_front_surface_mesher/internal/Wedge_corners.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <type_traits>
#include <unordered_set>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Advancing_front_surface_mesher {

namespace internal {
template <class G, class = void>
struct Has_reserve : std::false_type {};
template <class G>
struct Has_reserve<G, std::void_t<decltype(reserve(std::declval<G&>(), 0, 0, 0))>>
    : std::true_type {};
} // namespace internal

/// What a mesh vertex lies on: a B-rep vertex, an edge (at parameter `u`) or a face (at
/// `(u, v)`).
struct Brep_entity {
  enum Kind { vertex, edge, face } kind = vertex;
  std::size_t id = 0;
  double u = 0, v = 0;
};

/// The merged mesh as arrays: points, triangles (outward oriented), and per element the B-rep
/// entity it belongs to.
struct Merged_mesh {
  std::vector<Vec3> points;
  std::vector<Brep_entity> vertex_entity;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> triangle_face;
  std::unordered_set<std::uint64_t> brep_edges; // undirected vertex pairs lying on B-rep edges
  static std::uint64_t edge_key(std::size_t a, std::size_t b) { return internal::edge_key(a, b); }
};

/// \ingroup PkgAdvancingFrontSurfaceMesherRef
/// The advancing-front surface mesher over a model of `BrepMeshingTraits_3` and of
/// `MeshSizeSpecification_3`, with a `FrontPriority` policy and a visitor.
template <class BrepTraits, class Sizing, class Priority = Old_sides_first,
          class Visitor = Default_mesher_visitor>
class Advancing_front_mesher {
public:
  using Face_index = typename BrepTraits::Face_index;
  using Geometry = internal::Face_geometry<BrepTraits, Sizing>;
  using Face_mesh = internal::Face_mesh;
  using Front = std::vector<std::array<std::uint32_t, 2>>;

  using Options = Mesher_options;

  Advancing_front_mesher(const BrepTraits& brep, const Sizing& sizing, const Priority& priority,
                         Visitor& visitor, const Options& options)
      : m_brep(brep), m_sizing(sizing), m_priority(priority), m_visitor(visitor), m_opt(options) {}

  /// Step 1: the nodes of every B-rep edge, once; both faces of an edge use them.
  void discretize_curves() {
    std::vector<internal::Edge_discretization> old;
    discretize_curves_keeping(old, internal::Box_hierarchy());
  }
  /// Step 1 again after the size was brought down in `zones`: the edges out of their reach
  /// keep their nodes (their sizes did not change), the others are divided anew.
  void discretize_curves(const std::vector<Refinement_zone>& zones) {
    std::vector<std::pair<CGAL::Bbox_3, std::size_t>> boxes;
    for (std::size_t z = 0; z < zones.size(); ++z)
      boxes.push_back({zones[z].bbox(), z});
    internal::Box_hierarchy reach;
    reach.build(std::move(boxes));
    std::vector<internal::Edge_discretization> old = std::move(m_num.edges);
    discretize_curves_keeping(old, reach);
  }

  /// The boundary segments halved because an initial front crossed itself there or a chord
  /// in a face's parameter plane strayed from its edge.
  std::size_t boundary_splits() const {
    std::size_t n = 0;
    for (const internal::Edge_discretization& d : m_num.edges)
      n += d.splits;
    return n;
  }
  const internal::Boundary_numbering& boundary_numbering() const { return m_num; }
  /// Step 1 amended: the edges in `moved` get these interior nodes (parameters, in order along
  /// the edge), then the boundary is settled again as after discretize_curves().
  void move_edge_nodes(const std::vector<std::pair<std::size_t, std::vector<double>>>& moved) {
    if (moved.empty())
      return;
    for (const auto& [e, inner] : moved) {
      internal::Edge_discretization& d = m_num.edges[e];
      std::vector<double> t{d.t.front()};
      t.insert(t.end(), inner.begin(), inner.end());
      t.push_back(d.t.back());
      std::vector<Vec3> points{d.points.front()};
      for (std::size_t k = 1; k + 1 < t.size(); ++k)
        points.push_back(internal::to_vec3(m_brep.point(typename BrepTraits::Edge_index(e), t[k])));
      points.push_back(d.points.back());
      d.t = std::move(t);
      d.points = std::move(points);
    }
    settle_boundary();
  }
  /// The faces' sharp corners, towards which their edges were graded.
  const internal::Wedge_corners& wedge_corners() const { return m_wedges; }

private:
  // Rounds in a row in which the crossing chords of an edge grew by half or more: their
  // sagitta is then 4^6 times smaller, the curves closer than that lie on one another.
  static constexpr int max_doubling_rounds = 6;

  // The nodes of every edge but those in `old` (same ids) whose nodes lie out of `changed`'s
  // boxes, then the splits that keep parameter chords on their edges and part crossing fronts.
  void discretize_curves_keeping(std::vector<internal::Edge_discretization>& old,
                                 const internal::Box_hierarchy& changed) {
    m_num = internal::Boundary_numbering();
    m_num.number_of_vertices = m_brep.number_of_vertices();
    m_num.vertex = internal::pole_vertex_ids(m_brep);
    const std::vector<std::size_t> min_segments = internal::minimum_segments(m_brep);
    m_wedges = internal::wedge_corners(m_brep, m_sizing);
    std::vector<std::optional<Geometry>> faces(m_brep.number_of_faces());
    for (auto e : m_brep.edges()) {
      if (e.id() < old.size() && !reaches(changed, old[e.id()]))
        m_num.edges.push_back(std::move(old[e.id()]));
      else
        m_num.edges.push_back(
            internal::bounds_a_face(m_brep, e)
                ? internal::discretize_edge(m_brep, e, m_sizing, min_segments[e.id()],
                                            density_along_faces(e, faces), m_wedges.finest(e.id()))
                : unused_edge(e));
    }
    settle_boundary();
  }

  // The edges' nodes numbered, then the splits that keep parameter chords on their edges and
  // part crossing fronts.
  void settle_boundary() {
    number_boundary_nodes();
    m_discretized = true;
    // A front whose polygon crosses itself cannot be meshed: the crossing segments are halved
    // (in both faces of the edge) until no face's initial front crosses, a bounded number of
    // times. Then the nodes are final and shared.
    m_crossed.assign(m_brep.number_of_faces(), {});
    // First the segments whose parameter chords stray from their edges, each round halving
    // them: a pole's cap of radius r takes log2(size / r) rounds.
    std::vector<char> unsettled(m_brep.number_of_edges(), 1);
    for (int round = 0; round < 16; ++round)
      if (!split_segments([&](auto found) { for_each_straying_segment(unsettled, found); },
                          [](std::size_t, std::size_t) { return true; })
               .found)
        break;
    number_boundary_nodes();
    // Crossings that the halvings did not part are the curves': those faces are refused, and
    // their edges are not halved again when a repair round divides the curves anew. A halving
    // parts two close curves where their chords' sagitta falls below the gap: the chords
    // crossing there may nearly double for a few rounds (the ends of the overlap aside), but
    // where they do round after round the curves lie on one another, and ten rounds are 2^10
    // times the nodes.
    m_unparted.resize(m_num.edges.size(), 0);
    std::vector<std::size_t> before(m_num.edges.size(), 0);
    std::vector<int> doubled(m_num.edges.size(), 0);
    auto allow = [&](std::size_t e, std::size_t n) {
      doubled[e] = before[e] > 0 && 2 * n >= 3 * before[e] ? doubled[e] + 1 : 0;
      before[e] = n;
      if (doubled[e] >= max_doubling_rounds)
        m_unparted[e] = 1;
      return !m_unparted[e];
    };
    bool crossing = true;
    for (int round = 0; round < 10 && crossing; ++round) {
      const Split_round r =
          split_segments([this](auto found) { for_each_crossing_segment(found); }, allow);
      crossing = r.found;
      if (!r.split)
        break;
      number_boundary_nodes();
    }
    if (crossing) {
      m_crossed = crossing_edges();
      for (const std::vector<std::size_t>& edges : m_crossed)
        for (std::size_t e : edges)
          m_unparted[e] = 1;
    }
    for (auto e : m_brep.edges())
      m_visitor.on_edge_discretized(e, m_num.edges[e.id()].t.size());
  }

  // Whether a box of `changed` meets the edge: its nodes' box grown by half its longest
  // segment, for the curve between nodes.
  static bool reaches(const internal::Box_hierarchy& changed,
                      const internal::Edge_discretization& d) {
    if (d.points.empty())
      return true;
    CGAL::Bbox_3 b;
    double longest = 0;
    for (std::size_t k = 0; k < d.points.size(); ++k) {
      const Vec3& p = d.points[k];
      b += CGAL::Bbox_3(p.x(), p.y(), p.z(), p.x(), p.y(), p.z());
      if (k > 0)
        longest = std::max(longest, (p - d.points[k - 1]).norm());
    }
    const double r = 0.5 * longest;
    b = CGAL::Bbox_3(b.xmin() - r, b.ymin() - r, b.zmin() - r, b.xmax() + r, b.ymax() + r,
                     b.zmax() + r);
    bool hit = false;
    changed.for_each_overlapping(b, [&](std::size_t) { hit = true; });
    return hit;
  }

public:
  /// Step 2: the face's boundary nodes (into `mesh`) and its initial front.
  Front initial_front(Face_index f, Face_mesh& mesh) const {
    require_discretized();
    const Geometry g(m_brep, f, m_sizing);
    return internal::Initial_front_builder<BrepTraits, Sizing>(g, m_num).build(mesh);
  }

  /// Steps 3 and 4: triangulates the region bounded by `front` and enhances it.
  Face_report triangulate(Face_index f, Face_mesh& mesh, const Front& front) {
    Face_report rep;
    rep.face = f.id();
    rep.surface_type = m_brep.surface_type(f);
    rep.boundary_nodes = mesh.boundary_nodes;
    const Geometry g(m_brep, f, m_sizing);
    m_visitor.on_face_started(f);
    auto t0 = std::chrono::steady_clock::now();
    if (f.id() < m_crossed.size() && !m_crossed[f.id()].empty()) {
      // No front closes a region whose boundary crosses itself; the CAD is at fault.
      rep.status = Face_status::invalid_brep;
      rep.reason = "its boundary crosses itself in the parameter plane (edges";
      for (std::size_t e : m_crossed[f.id()])
        rep.reason += " " + std::to_string(e);
      rep.reason += ": their curves cross, halving the segments did not part them)";
    } else {
      // Scoped: the front's index and queues are gone before the enhancer allocates its own.
      Mesher_options o = m_opt;
      o.check_3d_everywhere = o.check_3d_everywhere || guarded(f);
      internal::Front_triangulator<Geometry, Priority, Visitor> tri(g, m_priority, m_visitor, o,
                                                                    rep);
      rep.status = tri.run(mesh, front);
      // A stalled front's holes are refined by the fallback first: closed from their own nodes
      // alone they come out as fans of slivers across the hole.
      if (rep.status == Face_status::front_stalled &&
          !close_holes(g, mesh, tri.remaining_sides(), rep))
        rep.status = tri.force_holes();
      if (rep.status == Face_status::front_stalled || rep.status == Face_status::step_limit)
        close_by_fallback(g, mesh, tri.remaining_sides(), front, rep);
      if (rep.status == Face_status::meshed &&
          !internal::fills_front(mesh.nodes, mesh.triangles, front))
        close_whole_face(g, mesh, front, rep);
    }
    auto t1 = std::chrono::steady_clock::now();
    m_seconds_triangulate += std::chrono::duration<double>(t1 - t0).count();
    // The enhancer's moves are judged in the parameter plane and the surface's normal, neither of
    // which tells the two sheets of a fold apart.
    if (rep.status == Face_status::meshed && m_opt.enhance && !guarded(f))
      internal::Enhancer<Geometry>(g, mesh, rep.anisotropic_sides > 0).run();
    m_seconds_enhance +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    if (rep.status != Face_status::meshed && rep.reason.empty())
      rep.reason = to_string(rep.status);
    if (rep.status != Face_status::meshed)
      rep.reason = "face " + std::to_string(f.id()) + " (" + rep.surface_type + "): " + rep.reason;
    rep.triangles = mesh.triangles.size();
    rep.interior_nodes = mesh.nodes.size() - mesh.boundary_nodes;
    m_visitor.on_face_finished(f, rep);
    return rep;
  }

  /// Steps 2 to 4 for one face.
  Face_report mesh_face(Face_index f, Face_mesh& mesh) {
    const Front front = initial_front(f, mesh);
    return triangulate(f, mesh, front);
  }

  /// Step 4b: two faces that share two boundary nodes may each join them by an interior edge
  /// (a chord); merged, that edge would carry four triangles. Each chord that another face (or a
  /// B-rep edge) already has is split at its parameter midpoint in the later face, in the
  /// order of `faces`. Returns the number of chords split.
  std::size_t split_shared_chords(const std::vector<Face_index>& faces,
                                  std::vector<Face_mesh>& meshes) const {
    require_discretized();
    std::unordered_set<std::uint64_t> taken;
    for (auto e : m_brep.edges())
      for_each_segment(
          e, [&](std::size_t a, std::size_t b) { taken.insert(Merged_mesh::edge_key(a, b)); });
    std::size_t split = 0;
    for (std::size_t i = 0; i < faces.size(); ++i)
      split += split_chords(faces[i], meshes[i], taken);
    return split;
  }

  /// Step 5: the face meshes merged by their shared boundary nodes (exactly: by index), the
  /// triangles oriented along the faces' outward normals, the ones collapsed at poles removed.
  /// `meshes[i]` belongs to `faces[i]`; interior nodes are numbered in the order of `faces`.
  Merged_mesh merge(const std::vector<Face_index>& faces, const std::vector<Face_mesh>& meshes,
                    Mesher_result& result) const {
    require_discretized();
    CGAL_precondition_msg(meshes.size() == faces.size(), "one face mesh per face");
    Merged_mesh out;
    for (auto v : m_brep.vertices()) {
      out.points.push_back(internal::to_vec3(m_brep.point(v)));
      out.vertex_entity.push_back({Brep_entity::vertex, v.id(), 0, 0});
    }
    for (auto e : m_brep.edges()) {
      const auto& d = m_num.edges[e.id()];
      if (m_brep.is_degenerate(e))
        continue;
      for (std::size_t k = 1; k + 1 < d.t.size(); ++k) {
        out.points.push_back(d.points[k]);
        out.vertex_entity.push_back({Brep_entity::edge, e.id(), d.t[k], 0});
      }
    }
    if (m_num.total +
            [&] {
              std::size_t n = 0;
              for (const Face_mesh& fm : meshes)
                n += fm.nodes.size();
              return n;
            }() >=
        std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("merge: more than 4 billion mesh vertices");
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const Face_mesh& m = meshes[i];
      CGAL_precondition_msg(m.boundary_nodes <= m.nodes.size(),
                            "a face mesh's initial front is among its nodes");
      std::vector<std::size_t> id(m.nodes.size());
      for (std::size_t k = 0; k < m.nodes.size(); ++k) {
        if (k < m.boundary_nodes) {
          // Boundary nodes are numbered once for all faces: shared edges meet by index.
          CGAL_assertion_msg(m.nodes[k].vertex < m_num.total,
                             "a boundary node carries its number in the boundary numbering");
          id[k] = m.nodes[k].vertex;
          continue;
        }
        id[k] = out.points.size();
        out.points.push_back(m.nodes[k].point);
        out.vertex_entity.push_back(
            {Brep_entity::face, faces[i].id(), m.nodes[k].uv.x(), m.nodes[k].uv.y()});
      }
      // Consecutive boundary nodes that are not both on a pole are B-rep edge pieces.
      const bool rev = m_brep.is_reversed(faces[i]);
      for (const internal::Triangle& t : m.triangles) {
        CGAL_assertion(t[0] < id.size() && t[1] < id.size() && t[2] < id.size());
        std::array<std::uint32_t, 3> g{std::uint32_t(id[t[0]]), std::uint32_t(id[t[1]]),
                                       std::uint32_t(id[t[2]])};
        if (g[0] == g[1] || g[1] == g[2] || g[2] == g[0]) {
          ++result.degenerate_triangles_removed;
          continue;
        }
        if (rev)
          std::swap(g[1], g[2]);
        out.triangles.push_back(g);
        out.triangle_face.push_back(std::uint32_t(faces[i].id()));
      }
    }
    mark_brep_edges(out);
    count_edges(out, result);
    return out;
  }

  /// Writes a merged mesh into any `MutableFaceGraph`, filling the output property maps.
  template <class FaceGraph, class VPM, class FacePatchMap, class EdgeMap, class EntityMap>
  void write(const Merged_mesh& m, FaceGraph& g, VPM vpm, FacePatchMap fpm, EdgeMap ecm,
             EntityMap vem, Mesher_result& result) const {
    using GT = boost::graph_traits<FaceGraph>;
    using P = typename boost::property_traits<VPM>::value_type;
    if constexpr (internal::Has_reserve<FaceGraph>::value) // no growth by doubling
      reserve(g, typename GT::vertices_size_type(num_vertices(g) + m.points.size()),
              typename GT::edges_size_type(num_edges(g) + 3 * m.triangles.size() / 2 +
                                           m.triangles.size() / 64 + 16),
              typename GT::faces_size_type(num_faces(g) + m.triangles.size()));
    // Only the points of triangles: a B-rep vertex joined to another (a pole) or on no meshed
    // face is no mesh vertex.
    std::vector<bool> used(m.points.size(), false);
    for (const auto& t : m.triangles)
      for (std::uint32_t v : t)
        used[v] = true;
    std::vector<typename GT::vertex_descriptor> vd(m.points.size(), GT::null_vertex());
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      if (!used[i])
        continue;
      vd[i] = add_vertex(g);
      put(vpm, vd[i], P(m.points[i].x(), m.points[i].y(), m.points[i].z()));
      put(vem, vd[i], m.vertex_entity[i]);
    }
    // Copies of vertices where separate sheets touch (shells meeting at a corner): a face graph
    // holds one fan per vertex, so the other fans get a copy with the same point and entity.
    std::map<std::size_t, std::vector<typename GT::vertex_descriptor>> copies;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& ids = m.triangles[t];
      std::array<typename GT::vertex_descriptor, 3> tri{vd[ids[0]], vd[ids[1]], vd[ids[2]]};
      auto f = CGAL::Euler::add_face(tri, g);
      if (f == GT::null_face())
        f = add_face_with_copies(g, vpm, vem, m, ids, copies, tri);
      if (f == GT::null_face()) {
        ++result.nonmanifold_edges; // the face graph cannot hold it
        continue;
      }
      put(fpm, f, m.triangle_face[t]);
      // The face's halfedges run along its vertex triple: mark those on B-rep edges.
      for (auto h : CGAL::halfedges_around_face(halfedge(f, g), g)) {
        const auto s = source(h, g), d = target(h, g);
        std::size_t is = 0, id = 0;
        for (int k = 0; k < 3; ++k) {
          if (tri[k] == s)
            is = ids[k];
          if (tri[k] == d)
            id = ids[k];
        }
        if (m.brep_edges.count(Merged_mesh::edge_key(is, id)))
          put(ecm, edge(h, g), true);
      }
    }
    result.vertices = num_vertices(g);
    result.triangles = num_faces(g);
  }

  /// Face `f` meshed from now on with the 3D check on every candidate and neither swaps nor
  /// smoothing (a face whose mesh cut itself where the parametrization did not look
  /// distorted), and meshed again by the next `remesh_changed`.
  void guard_folds(Face_index f) {
    if (f.id() >= m_guarded.size())
      m_guarded.resize(f.id() + 1, false);
    m_guarded[f.id()] = true;
    m_newly_guarded.push_back(f.id());
  }
  bool guarded(Face_index f) const { return f.id() < m_guarded.size() && m_guarded[f.id()]; }
  /// Step 6, after the size was refined in `zones` and the curves discretized again: meshes
  /// again each face the zones reach, whose boundary nodes moved since `before` or that
  /// `guard_folds` named since; the others keep their mesh, with their boundary nodes
  /// renumbered. Returns the faces meshed again.
  template <class Zones>
  std::size_t remesh_changed(const std::vector<Face_index>& faces, std::vector<Face_mesh>& meshes,
                             const internal::Boundary_numbering& before, const Zones& zones,
                             Mesher_result& result) {
    require_discretized();
    std::size_t remeshed = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      Face_report& r = result.faces[faces[i].id()];
      if (r.status == Face_status::stopped || r.status == Face_status::invalid_brep)
        continue;
      const bool guarded_now = std::find(m_newly_guarded.begin(), m_newly_guarded.end(),
                                         faces[i].id()) != m_newly_guarded.end();
      if (!guarded_now && !boundary_moved(faces[i], before) && !reached(meshes[i], zones)) {
        renumber_boundary(meshes[i], before);
        continue;
      }
      if (m_visitor.stop_requested()) {
        r.status = Face_status::stopped;
        meshes[i].triangles.clear();
        continue;
      }
      meshes[i] = Face_mesh();
      r = mesh_face(faces[i], meshes[i]);
      if (r.status != Face_status::meshed)
        meshes[i].triangles.clear();
      ++remeshed;
    }
    m_newly_guarded.clear();
    return remeshed;
  }

private:
  // Nodes per unit length along an edge where its faces' curvature asks for shorter triangles
  // than the size (a small fillet, a thin tube's seam): a boundary segment as long as the size
  // beside triangles a fraction of it fans slivers into the face.
  auto density_along_faces(typename BrepTraits::Edge_index e,
                           std::vector<std::optional<Geometry>>& faces) const {
    for (auto c : m_brep.coedges(e)) {
      auto& g = faces[m_brep.face(c).id()];
      if (!g)
        g.emplace(m_brep, m_brep.face(c), m_sizing);
    }
    const bool wedge = m_wedges.graded(e.id());
    return [this, e, &faces, wedge](double t, const Vec3& tangent) {
      double density = wedge ? m_wedges.density(e.id(), internal::to_vec3(m_brep.point(e, t))) : 0;
      for (auto c : m_brep.coedges(e)) {
        const Geometry& g = *faces[m_brep.face(c).id()];
        if (!g.follows_curvature())
          continue;
        const auto p = m_brep.parameter_point(c, t);
        const internal::Local_metric lm =
            g.local_metric(Vec2(CGAL::to_double(p.x()), CGAL::to_double(p.y())));
        if (lm.anisotropic)
          density = std::max(density, std::sqrt(std::max(tangent.dot(lm.xyz * tangent), 0.0)));
      }
      return density;
    };
  }
  // An edge of no face is not meshed: its ends only.
  internal::Edge_discretization unused_edge(typename BrepTraits::Edge_index e) const {
    const auto [t0, t1] = m_brep.parameter_range(e);
    internal::Edge_discretization d;
    d.t = {CGAL::to_double(t0), CGAL::to_double(t1)};
    d.points = {internal::to_vec3(m_brep.point(m_brep.source(e))),
                internal::to_vec3(m_brep.point(m_brep.target(e)))};
    return d;
  }

  bool boundary_moved(Face_index f, const internal::Boundary_numbering& before) const {
    for (std::size_t l = 0; l < m_brep.number_of_loops(f); ++l)
      for (auto c : m_brep.loop(f, l)) {
        const std::size_t e = m_brep.edge(c).id();
        if (before.edges[e].t != m_num.edges[e].t)
          return true;
      }
    return false;
  }

  template <class Zones>
  static bool reached(const Face_mesh& m, const Zones& zones) {
    if (m.nodes.empty())
      return false;
    Vec3 lo = m.nodes[0].point, hi = lo;
    for (const internal::Face_node& n : m.nodes) {
      lo = lo.cwiseMin(n.point);
      hi = hi.cwiseMax(n.point);
    }
    const CGAL::Bbox_3 box(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
    for (const auto& z : zones) {
      const Vec3 c(z.centre[0], z.centre[1], z.centre[2]);
      if (z.end ? CGAL::do_overlap(z.bbox(), box)
                : (c - c.cwiseMax(lo).cwiseMin(hi)).norm() <= z.outer())
        return true;
    }
    return false;
  }

  // The face's edges kept their nodes, but other edges' node counts shifted the global ids.
  void renumber_boundary(Face_mesh& m, const internal::Boundary_numbering& before) const {
    for (std::size_t k = 0; k < m.boundary_nodes; ++k) {
      std::size_t& v = m.nodes[k].vertex;
      if (v < before.number_of_vertices)
        continue;
      const auto it = std::upper_bound(before.edge_offset.begin(), before.edge_offset.end(), v);
      const std::size_t e = std::size_t(it - before.edge_offset.begin()) - 1;
      v = m_num.edge_offset[e] + (v - before.edge_offset[e]);
    }
  }

  void number_boundary_nodes() {
    m_num.edge_offset.clear();
    std::size_t next = m_num.number_of_vertices;
    for (auto e : m_brep.edges()) {
      m_num.edge_offset.push_back(next);
      if (!m_brep.is_degenerate(e))
        next += m_num.edges[e.id()].segments() - 1;
    }
    m_num.total = next;
    CGAL_postcondition(m_num.edge_offset.size() == m_brep.number_of_edges());
  }

  // Calls found(face, edge, segment) for each segment of a face's initial front that crosses
  // another side.
  template <class Found>
  void for_each_crossing_segment(Found found) const {
    for (auto f : m_brep.faces()) {
      Face_mesh mesh;
      std::vector<internal::Segment_source> source;
      const Geometry g(m_brep, f, m_sizing);
      const Front sides =
          internal::Initial_front_builder<BrepTraits, Sizing>(g, m_num).build(mesh, &source);
      for (std::size_t s : internal::crossing_sides(mesh.nodes, sides))
        if (source[s].edge != internal::Segment_source::none)
          found(f, source[s].edge, source[s].segment);
    }
  }

  // For each face, the edges whose segments cross another side of its initial front, sorted.
  std::vector<std::vector<std::size_t>> crossing_edges() const {
    std::vector<std::vector<std::size_t>> out(m_brep.number_of_faces());
    for_each_crossing_segment(
        [&](Face_index f, std::size_t e, std::size_t) { out[f.id()].push_back(e); });
    for (auto& edges : out) {
      std::sort(edges.begin(), edges.end());
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    }
    return out;
  }

  // Calls found(face, edge, segment) for each segment of the `unsettled` edges whose chord in a
  // face's parameter space strays from the edge; an edge stays unsettled if it had one (only
  // halved segments can stray in the next round).
  template <class Found>
  void for_each_straying_segment(std::vector<char>& unsettled, Found found) const {
    for (auto e : m_brep.edges()) {
      const internal::Edge_discretization& d = m_num.edges[e.id()];
      if (!unsettled[e.id()] || m_brep.is_degenerate(e) || !internal::bounds_a_face(m_brep, e)) {
        unsettled[e.id()] = 0;
        continue;
      }
      bool strayed = false;
      for (auto c : m_brep.coedges(e))
        for (std::size_t k = 0; k + 1 < d.t.size(); ++k)
          if (internal::parameter_chord_strays(m_brep, c, d, k)) {
            found(m_brep.face(c), e.id(), k);
            strayed = true;
          }
      unsettled[e.id()] = strayed;
    }
  }

  struct Split_round {
    bool found = false, split = false;
  };
  // One round: the segments `for_each` finds split at their parameter midpoints, on the edges
  // where `allow(edge id, segments found on it)` says so.
  template <class ForEach, class Allow>
  Split_round split_segments(ForEach for_each, Allow allow) {
    std::vector<std::vector<std::size_t>> split(m_num.edges.size());
    Split_round r;
    for_each([&](Face_index, std::size_t e, std::size_t segment) {
      split[e].push_back(segment);
      r.found = true;
    });
    for (auto e : m_brep.edges()) {
      std::vector<std::size_t>& k = split[e.id()];
      std::sort(k.begin(), k.end());
      k.erase(std::unique(k.begin(), k.end()), k.end());
      if (k.empty() || !allow(e.id(), k.size()))
        continue;
      r.split = true;
      split_edge_segments(e, k);
    }
    return r;
  }

  // The edge's segments `k` (sorted) halved at their parameter midpoints, in one pass.
  void split_edge_segments(typename BrepTraits::Edge_index e, const std::vector<std::size_t>& k) {
    internal::Edge_discretization& d = m_num.edges[e.id()];
    std::vector<double> t;
    std::vector<Vec3> points;
    t.reserve(d.t.size() + k.size());
    points.reserve(d.t.size() + k.size());
    auto next = k.begin();
    for (std::size_t i = 0; i < d.t.size(); ++i) {
      t.push_back(d.t[i]);
      points.push_back(d.points[i]);
      if (next != k.end() && *next == i && i + 1 < d.t.size()) {
        t.push_back(0.5 * (d.t[i] + d.t[i + 1]));
        points.push_back(internal::to_vec3(m_brep.point(e, t.back())));
        ++d.splits;
        ++next;
      }
    }
    d.t = std::move(t);
    d.points = std::move(points);
  }

  // What the front could not close, closed by a constrained Delaunay triangulation of the
  // remaining holes; where the front left holes the triangulation cannot keep (nodes piled up
  // in a strip thinner than the tolerances), the whole face from its initial front. The face
  // keeps its failure when even that fails.
  static void close_by_fallback(const Geometry& g, Face_mesh& mesh, const Front& open,
                                const Front& initial, Face_report& rep) {
    std::string why;
    if (!close_holes(g, mesh, open, rep) && !close_whole(g, mesh, initial, rep, why)) {
      rep.reason += "; the constrained Delaunay fallback could not close the face: " + why;
      return;
    }
    rep.status = Face_status::meshed;
    rep.reason.clear();
  }

  // The holes on the left of `open` closed by the constrained Delaunay triangulation; the face
  // is meshed then. False, the mesh untouched, where the triangulation cannot keep them.
  static bool close_holes(const Geometry& g, Face_mesh& mesh, const Front& open, Face_report& rep) {
    internal::Hole_closer<Geometry> closer(g, mesh);
    if (!closer.close(open))
      return false;
    rep.fallback_nodes = closer.added_nodes();
    rep.fallback_sides = open.size();
    rep.status = Face_status::meshed;
    rep.reason.clear();
    return true;
  }

  // The whole face closed by the constrained Delaunay triangulation from its initial front
  // (the mesh reset to its boundary nodes first); `why` says why not.
  static bool close_whole(const Geometry& g, Face_mesh& mesh, const Front& initial,
                          Face_report& rep, std::string& why) {
    mesh.nodes.resize(mesh.boundary_nodes);
    mesh.triangles.clear();
    internal::Hole_closer<Geometry> whole(g, mesh);
    if (!whole.close(initial)) {
      why = whole.failure();
      return false;
    }
    rep.fallback_nodes = whole.added_nodes();
    rep.fallback_sides = initial.size();
    return true;
  }

  // A face whose triangles do not fill its front exactly (a gap between the front's triangles
  // and the fallback's: the merged mesh would have free edges inside the face) is closed again
  // from its initial front by the triangulation alone, or fails.
  static void close_whole_face(const Geometry& g, Face_mesh& mesh, const Front& initial,
                               Face_report& rep) {
    std::string why;
    if (close_whole(g, mesh, initial, rep, why) &&
        internal::fills_front(mesh.nodes, mesh.triangles, initial))
      return;
    mesh.nodes.resize(mesh.boundary_nodes);
    mesh.triangles.clear();
    rep.fallback_nodes = 0;
    rep.fallback_sides = 0;
    rep.status = Face_status::front_stalled;
    rep.reason = "its triangles left gaps inside the face, and the constrained Delaunay "
                 "triangulation of the whole face failed: " +
                 (why.empty() ? std::string("it left gaps too") : why);
  }

  // Tries the triangle with the existing copies of its corners, then with a new copy of each
  // corner whose fan is closed (a vertex no new face can join); null when an edge is full.
  template <class FaceGraph, class VPM, class EntityMap, class Copies, class Tri>
  static auto add_face_with_copies(FaceGraph& g, VPM vpm, EntityMap vem, const Merged_mesh& m,
                                   const std::array<std::uint32_t, 3>& ids, Copies& copies,
                                   Tri& tri) {
    using GT = boost::graph_traits<FaceGraph>;
    for (int k = 0; k < 3; ++k)
      for (auto c : copies[ids[k]]) {
        Tri alt = tri;
        alt[k] = c;
        if (auto f = CGAL::Euler::add_face(alt, g); f != GT::null_face())
          return f;
      }
    bool copied = false;
    for (int k = 0; k < 3; ++k) {
      const auto v = tri[k];
      if (halfedge(v, g) == GT::null_halfedge() || CGAL::is_border(v, g))
        continue;
      const auto c = add_vertex(g);
      put(vpm, c, get(vpm, v));
      put(vem, c, m.vertex_entity[ids[k]]);
      copies[ids[k]].push_back(c);
      tri[k] = c;
      copied = true;
    }
    return copied ? CGAL::Euler::add_face(tri, g) : GT::null_face();
  }

  void require_discretized() const {
    if (!m_discretized)
      throw std::logic_error("Advancing_front_mesher: discretize_curves() must come first");
  }

  // Calls f(a, b) with the global node ids of each segment of B-rep edge e.
  template <class F>
  void for_each_segment(typename BrepTraits::Edge_index e, F f) const {
    if (m_brep.is_degenerate(e))
      return;
    const std::size_t n = m_num.edges[e.id()].t.size();
    const std::size_t s = m_brep.source(e).id(), t = m_brep.target(e).id();
    for (std::size_t k = 0; k + 1 < n; ++k)
      f(m_num.node_id(e.id(), k, s, t), m_num.node_id(e.id(), k + 1, s, t));
  }

  void mark_brep_edges(Merged_mesh& out) const {
    for (auto e : m_brep.edges())
      for_each_segment(e, [&](std::size_t a, std::size_t b) {
        out.brep_edges.insert(Merged_mesh::edge_key(a, b));
      });
  }

  // The chords of one face: local edges with two triangles whose ends are both boundary nodes.
  std::size_t split_chords(Face_index f, Face_mesh& m,
                           std::unordered_set<std::uint64_t>& taken) const {
    std::unordered_map<std::uint64_t, int> uses;
    for (const internal::Triangle& t : m.triangles)
      for (int k = 0; k < 3; ++k)
        if (t[k] < m.boundary_nodes && t[(k + 1) % 3] < m.boundary_nodes)
          ++uses[Merged_mesh::edge_key(t[k], t[(k + 1) % 3])];
    std::vector<std::uint64_t> chords;
    for (const auto& [key, n] : uses)
      if (n == 2)
        chords.push_back(key);
    std::sort(chords.begin(), chords.end()); // the same splits whatever the hash order
    std::unordered_map<std::size_t, int> copies;
    for (std::size_t k = 0; k < m.boundary_nodes; ++k)
      ++copies[m.nodes[k].vertex];
    std::size_t split = 0;
    for (std::uint64_t key : chords) {
      const std::uint32_t a = std::uint32_t(key >> 32), b = std::uint32_t(key & 0xffffffffu);
      // Poles and seams repeat a vertex along the boundary: the triangles there collapse or
      // pair up at the merge, which counts their edges itself.
      if (copies[m.nodes[a].vertex] > 1 || copies[m.nodes[b].vertex] > 1)
        continue;
      if (taken.insert(Merged_mesh::edge_key(m.nodes[a].vertex, m.nodes[b].vertex)).second)
        continue;
      split_edge(f, m, a, b);
      ++split;
    }
    return split;
  }

  // Each triangle (a, b, c) on edge ab becomes (a, mid, c) and (mid, b, c).
  void split_edge(Face_index f, Face_mesh& m, std::uint32_t a, std::uint32_t b) const {
    const Vec2 uv = 0.5 * (m.nodes[a].uv + m.nodes[b].uv);
    const auto p = m_brep.point(f, typename BrepTraits::Point_2(uv.x(), uv.y()));
    const std::uint32_t mid = std::uint32_t(m.nodes.size());
    m.nodes.push_back({uv, internal::to_vec3(p), internal::no_vertex, Vec3(0, 0, 0)});
    const std::size_t n = m.triangles.size();
    for (std::size_t i = 0; i < n; ++i) {
      internal::Triangle& t = m.triangles[i];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t x = t[k], y = t[(k + 1) % 3], z = t[(k + 2) % 3];
        if ((x == a && y == b) || (x == b && y == a)) {
          t = {x, mid, z};
          m.triangles.push_back({mid, y, z});
          break;
        }
      }
    }
  }

  static void count_edges(const Merged_mesh& m, Mesher_result& r) {
    std::unordered_map<std::uint64_t, int> count;
    count.reserve(m.triangles.size() * 2);
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k)
        ++count[Merged_mesh::edge_key(t[k], t[(k + 1) % 3])];
    r.boundary_edges = r.nonmanifold_edges = 0;
    for (const auto& [k, c] : count) {
      r.boundary_edges += c == 1;
      r.nonmanifold_edges += c > 2;
    }
  }

public:
  double seconds_triangulate() const { return m_seconds_triangulate; }
  double seconds_enhance() const { return m_seconds_enhance; }

private:
  const BrepTraits& m_brep;
  const Sizing& m_sizing;
  const Priority& m_priority;
  Visitor& m_visitor;
  Options m_opt;
  std::vector<bool> m_guarded;              // faces meshed with their folds guarded
  std::vector<std::size_t> m_newly_guarded; // to mesh again
  internal::Boundary_numbering m_num;
  internal::Wedge_corners m_wedges;
  bool m_discretized = false;
  std::vector<std::vector<std::size_t>> m_crossed; ///< per face: edges whose curves cross
  std::vector<char> m_unparted; ///< per edge: crossings that the halvings did not part
  double m_seconds_triangulate = 0, m_seconds_enhance = 0;
};

} // namespace Advancing_front_surface_mesher
} // namespace CGAL

#endif
