// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_INTERNAL_FLAT_MESH_H
#define PROMINENT_INTERNAL_FLAT_MESH_H

// A read-only, array-based copy of a triangle mesh (double coordinates, vertex adjacency in compressed
// rows, triangles) taken once, sequentially, before the parallel per-vertex work: it is safe to read from
// any thread whatever the mesh type and kernel (lazy exact numbers are not), and it is cache friendly.

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace prominent::internal {

using Index = std::uint32_t;

/// Flat copy of a triangle mesh; vertex `i` is the i-th vertex of `vertices(tmesh)`.
template <typename TriangleMesh>
struct Flat_mesh {
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  std::vector<vertex_descriptor> vertices;
  std::vector<Eigen::Vector3d> points;
  std::vector<Index> neighbor_offsets;  ///< neighbours of i: neighbors[offsets[i] .. offsets[i+1])
  std::vector<Index> neighbors;
  std::vector<std::array<Index, 3>> triangles;
  std::vector<Index> face_offsets;  ///< faces around vertex i: vertex_faces[face_offsets[i] .. [i+1])
  std::vector<Index> vertex_faces;

  std::size_t size() const { return points.size(); }
};

/// builds the flat copy of `tmesh` with positions read through `vpm`; `index_map` (a writable vertex
/// property map) receives each vertex's index.
/// \pre `tmesh` is a triangle mesh
template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap>
Flat_mesh<TriangleMesh> make_flat_mesh(const TriangleMesh& tmesh, VertexPointMap vpm,
                                       VertexIndexMap index_map) {
  Flat_mesh<TriangleMesh> flat;
  const std::size_t n = num_vertices(tmesh);
  flat.vertices.reserve(n);
  flat.points.reserve(n);
  for (auto v : vertices(tmesh)) {
    put(index_map, v, Index(flat.vertices.size()));
    flat.vertices.push_back(v);
    const auto& p = get(vpm, v);
    flat.points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  flat.neighbor_offsets.assign(1, 0);
  flat.neighbor_offsets.reserve(n + 1);
  flat.neighbors.reserve(2 * num_edges(tmesh));
  for (auto v : flat.vertices) {
    const auto h = halfedge(v, tmesh);
    if (h != boost::graph_traits<TriangleMesh>::null_halfedge())
      for (auto w : vertices_around_target(h, tmesh)) flat.neighbors.push_back(get(index_map, w));
    flat.neighbor_offsets.push_back(Index(flat.neighbors.size()));
  }
  flat.triangles.reserve(num_faces(tmesh));
  std::vector<Index> face_count(n + 1, 0);
  for (auto f : faces(tmesh)) {
    std::array<Index, 3> triangle{};
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, tmesh), tmesh)) {
      if (k < 3) triangle[k] = get(index_map, v);
      ++k;
    }
    CGAL_precondition(k == 3);
    flat.triangles.push_back(triangle);
    for (Index i : triangle) ++face_count[i + 1];
  }
  flat.face_offsets.resize(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) flat.face_offsets[i + 1] = flat.face_offsets[i] + face_count[i + 1];
  flat.vertex_faces.resize(flat.face_offsets[n]);
  std::vector<Index> cursor(flat.face_offsets.begin(), flat.face_offsets.end() - 1);
  for (Index f = 0; f < flat.triangles.size(); ++f)
    for (Index i : flat.triangles[f]) flat.vertex_faces[cursor[i]++] = f;
  return flat;
}

/// returns twice the area times the unit normal of triangle `f` (the un-normalised cross product).
template <typename FlatMesh>
Eigen::Vector3d face_area_normal(const FlatMesh& flat, Index f) {
  const auto& t = flat.triangles[f];
  return (flat.points[t[1]] - flat.points[t[0]]).cross(flat.points[t[2]] - flat.points[t[0]]);
}

/// returns the area-weighted normal of vertex `i`, unit, or zero when its faces have no area.
template <typename FlatMesh>
Eigen::Vector3d area_weighted_vertex_normal(const FlatMesh& flat, Index i) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Index k = flat.face_offsets[i]; k < flat.face_offsets[i + 1]; ++k)
    sum += face_area_normal(flat, flat.vertex_faces[k]);
  const double norm = sum.norm();
  return norm > 0 && std::isfinite(norm) ? Eigen::Vector3d(sum / norm) : Eigen::Vector3d::Zero();
}

/// Breadth-first gathering of vertex neighbourhoods over a flat mesh; one object per thread.
class Neighborhood_gatherer {
 public:
  explicit Neighborhood_gatherer(std::size_t number_of_vertices) : stamp_(number_of_vertices, 0) {}

  /// collects into `out` vertex `seed` (first) and every vertex at most `rings` edges from it.
  template <typename FlatMesh>
  void gather_rings(const FlatMesh& flat, Index seed, int rings, std::vector<Index>& out) {
    start(seed, out);
    std::size_t ring_begin = 0;
    for (int r = 0; r < rings; ++r) {
      const std::size_t ring_end = out.size();
      for (std::size_t k = ring_begin; k < ring_end; ++k)
        visit_neighbors(flat, out[k], out, [](Index) { return true; });
      if (out.size() == ring_end) break;
      ring_begin = ring_end;
    }
  }

  /// collects into `out` vertex `seed` (first) and every vertex reached from it through vertices
  /// within Euclidean distance `radius` of the seed.
  template <typename FlatMesh>
  void gather_ball(const FlatMesh& flat, Index seed, double radius, std::vector<Index>& out) {
    start(seed, out);
    const double squared_radius = radius * radius;
    const Eigen::Vector3d& center = flat.points[seed];
    for (std::size_t k = 0; k < out.size(); ++k)
      visit_neighbors(flat, out[k], out,
                      [&](Index j) { return (flat.points[j] - center).squaredNorm() <= squared_radius; });
  }

 private:
  void start(Index seed, std::vector<Index>& out) {
    if (++generation_ == 0) {  // wrapped around: clear the stamps once every 2^32 queries
      std::fill(stamp_.begin(), stamp_.end(), 0);
      generation_ = 1;
    }
    out.clear();
    out.push_back(seed);
    stamp_[seed] = generation_;
  }

  template <typename FlatMesh, typename Accept>
  void visit_neighbors(const FlatMesh& flat, Index i, std::vector<Index>& out, Accept accept) {
    for (Index k = flat.neighbor_offsets[i]; k < flat.neighbor_offsets[i + 1]; ++k) {
      const Index j = flat.neighbors[k];
      if (stamp_[j] == generation_) continue;
      stamp_[j] = generation_;
      if (accept(j)) out.push_back(j);
    }
  }

  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
};

}  // namespace prominent::internal

#endif  // PROMINENT_INTERNAL_FLAT_MESH_H
