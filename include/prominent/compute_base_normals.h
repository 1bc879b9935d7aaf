// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_COMPUTE_BASE_NORMALS_H
#define PROMINENT_COMPUTE_BASE_NORMALS_H

#include <prominent/internal/flat_mesh.h>
#include <prominent/internal/mesh_scale.h>
#include <prominent/internal/parallel.h>
#include <prominent/length.h>
#include <prominent/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace prominent {

/// What `compute_base_normals` did.
struct Base_normals_result {
  std::size_t number_of_vertices = 0;
  /// vertices whose weighted face normals have no area or cancel out: they get their area-weighted vertex
  /// normal instead (the zero vector for a vertex without faces)
  std::size_t number_of_degenerate = 0;
  double median_edge_length = 0;     ///< l, the mesh scale
  double base_scale = 0;             ///< resolved sigma_b, mesh units
  double mean_faces_per_vertex = 0;  ///< faces averaged per vertex, the cost driver (~ (2 sigma_b / l)^2 * 7)
};

namespace internal {

/// default sigma_b in units of l. It must exceed the width of the relief's features (a few edges on a
/// scanned relief) so that a feature does not tilt its own base, and stay below the base's radius of
/// curvature; 6 l is a starting point until the synthetic benchmark sets it (METHOD.md §2).
constexpr double default_base_scale_factor = 6;
/// the Gaussian is cut where the centroid is farther than this many sigma_b (METHOD.md §2).
constexpr double base_support_in_sigmas = 2;
/// the weighted normal sum is degenerate when its length is below this fraction of the summed weighted
/// areas: the face normals cancel (a sheet folded on itself) and the direction is rounding noise.
constexpr double base_normal_cancellation_threshold = 1e-9;

inline Length default_base_scale() {
  return edge_lengths(default_base_scale_factor);
}

/// writes `values[i]` (double vectors) through `map` for the i-th vertex of `flat`, as `Vector_3`.
template <typename Vector_3, typename FlatMesh, typename VertexVectorMap>
void write_vectors(const FlatMesh& flat, const std::vector<Eigen::Vector3d>& values, VertexVectorMap map) {
  for (std::size_t i = 0; i < flat.size(); ++i)
    put(map, flat.vertices[i], Vector_3(values[i].x(), values[i].y(), values[i].z()));
}

/// returns the indices 0..n-1 of `points` sorted along a Morton (Z-order) curve of their bounding box:
/// neighbourhood loops visited in this order reuse the cache, whatever the order of the mesh (a shuffled
/// mesh otherwise costs ~4x). Ties keep the index order, so the result is deterministic.
inline std::vector<Index> morton_order(const std::vector<Eigen::Vector3d>& points) {
  auto spread = [](std::uint64_t v) {  // the 21 low bits of v, two zero bits between consecutive ones
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (const Eigen::Vector3d& p : points)
    if (p.allFinite()) low = low.cwiseMin(p), high = high.cwiseMax(p);
  const double extent = (high - low).maxCoeff();
  const double scale = extent > 0 ? double((1 << 21) - 1) / extent : 0.;
  std::vector<std::pair<std::uint64_t, Index>> keys(points.size());
  for (Index i = 0; i < points.size(); ++i) {
    std::uint64_t key = 0;
    if (points[i].allFinite()) {
      const Eigen::Vector3d q = (points[i] - low) * scale;
      key = spread(std::uint64_t(q.x())) | spread(std::uint64_t(q.y())) << 1 |
            spread(std::uint64_t(q.z())) << 2;
    }
    keys[i] = {key, i};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<Index> order(points.size());
  for (std::size_t k = 0; k < keys.size(); ++k) order[k] = keys[k].second;
  return order;
}

/// Base normals of Kolomenkin et al. (IJCV 2011, Eq. 1; METHOD.md §2):
///   nbar_p = normalize(sum_f A_f exp(-|c_f - p|^2 / 2 sigma_b^2) n_f)
/// over the faces reached from the faces incident to p through edge-adjacent faces whose centroid c_f
/// lies within 2 sigma_b of p: a connectivity ball, so that the two sides of a thin part do not mix.
/// The faces incident to p always count, so a tiny sigma_b degrades to a vertex normal, not a failure.
template <typename FlatMesh>
class Base_normal_estimator {
 public:
  Base_normal_estimator(const FlatMesh& flat, double sigma) : flat_(flat), sigma_(sigma) {
    // faces are stored in the Morton order of their centroids, for the locality of the searches
    const std::size_t m = flat.triangles.size();
    std::vector<Eigen::Vector3d> centroids(m);
    for (Index f = 0; f < m; ++f) {
      const auto& t = flat.triangles[f];
      centroids[f] = (flat.points[t[0]] + flat.points[t[1]] + flat.points[t[2]]) / 3;
    }
    const std::vector<Index> face_order = morton_order(centroids);
    std::vector<Index> rank(m);
    faces_.resize(m);
    for (Index k = 0; k < m; ++k) {
      const Index f = face_order[k];
      rank[f] = k;
      faces_[k].centroid = centroids[f];
      faces_[k].area_normal = 0.5 * face_area_normal(flat, f);
      faces_[k].area = faces_[k].area_normal.norm();
    }
    build_face_adjacency(face_order, rank);
    vertex_faces_.resize(flat.vertex_faces.size());
    for (std::size_t r = 0; r < vertex_faces_.size(); ++r) vertex_faces_[r] = rank[flat.vertex_faces[r]];
    vertex_order_ = morton_order(flat.points);
  }

  /// computes the base normal of every vertex (0 to n-1) with at most `threads` threads.
  std::vector<Eigen::Vector3d> run(int threads, const std::function<void(double)>& progress,
                                   Base_normals_result& result) const {
    std::vector<Eigen::Vector3d> normals(flat_.size());
    std::vector<unsigned char> is_degenerate(flat_.size(), 0);
    std::vector<Index> faces_used(flat_.size(), 0);
    Thread_local<Scratch> scratch([this] { return Scratch(flat_.triangles.size()); });
    parallel_for_each_index(flat_.size(), threads, progress, [&](std::size_t k) {
      const Index i = vertex_order_[k];
      normals[i] = estimate(i, scratch.local(), is_degenerate[i], faces_used[i]);
    });
    double total_faces = 0;
    for (std::size_t i = 0; i < flat_.size(); ++i) {
      result.number_of_degenerate += is_degenerate[i];
      total_faces += faces_used[i];
    }
    result.number_of_vertices = flat_.size();
    result.base_scale = sigma_;
    result.mean_faces_per_vertex = flat_.size() > 0 ? total_faces / double(flat_.size()) : 0.;
    return normals;
  }

 private:
  struct Scratch {
    explicit Scratch(std::size_t number_of_faces) : stamp(number_of_faces, 0) {}
    std::vector<std::uint32_t> stamp;
    std::uint32_t generation = 0;
    std::vector<Index> queue;
  };

  // the faces sharing an edge with face k (in storage order): adjacent_[adjacent_offsets_[k] .. [k+1])
  void build_face_adjacency(const std::vector<Index>& face_order, const std::vector<Index>& rank) {
    const std::size_t m = flat_.triangles.size();
    adjacent_offsets_.assign(1, 0);
    adjacent_offsets_.reserve(m + 1);
    adjacent_.reserve(3 * m);
    for (Index k = 0; k < m; ++k) {
      const Index f = face_order[k];
      const auto& t = flat_.triangles[f];
      for (int e = 0; e < 3; ++e) {
        const Index a = t[e], b = t[(e + 1) % 3];
        for (Index r = flat_.face_offsets[a]; r < flat_.face_offsets[a + 1]; ++r) {
          const Index g = flat_.vertex_faces[r];
          const auto& s = flat_.triangles[g];
          if (g != f && (s[0] == b || s[1] == b || s[2] == b)) adjacent_.push_back(rank[g]);
        }
      }
      adjacent_offsets_.push_back(Index(adjacent_.size()));
    }
  }

  Eigen::Vector3d estimate(Index i, Scratch& scratch, unsigned char& is_degenerate, Index& faces_used) const {
    if (++scratch.generation == 0) {  // wrapped around: clear the stamps once every 2^32 vertices
      std::fill(scratch.stamp.begin(), scratch.stamp.end(), 0);
      scratch.generation = 1;
    }
    const std::uint32_t generation = scratch.generation;
    const Eigen::Vector3d p = flat_.points[i];
    const double support = base_support_in_sigmas * sigma_;
    const double squared_support = support * support, inverse_two_variance = 1 / (2 * sigma_ * sigma_);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weighted_area = 0;
    auto accumulate = [&](Index f, double squared_distance) {
      const double weight = std::exp(-squared_distance * inverse_two_variance);
      sum += weight * faces_[f].area_normal;
      weighted_area += weight * faces_[f].area;
    };
    auto& queue = scratch.queue;
    queue.clear();
    for (Index r = flat_.face_offsets[i]; r < flat_.face_offsets[i + 1]; ++r) {
      const Index f = vertex_faces_[r];
      if (scratch.stamp[f] == generation) continue;
      scratch.stamp[f] = generation;
      queue.push_back(f);
      accumulate(f, (faces_[f].centroid - p).squaredNorm());
    }
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const Index f = queue[k];
      for (Index r = adjacent_offsets_[f]; r < adjacent_offsets_[f + 1]; ++r) {
        const Index g = adjacent_[r];
        if (scratch.stamp[g] == generation) continue;
        scratch.stamp[g] = generation;
        const double squared_distance = (faces_[g].centroid - p).squaredNorm();
        if (squared_distance > squared_support) continue;
        queue.push_back(g);
        accumulate(g, squared_distance);
      }
    }
    faces_used = Index(queue.size());

    const double norm = sum.norm();
    if (weighted_area > 0 && norm > base_normal_cancellation_threshold * weighted_area && std::isfinite(norm))
      return sum / norm;
    is_degenerate = 1;
    return area_weighted_vertex_normal(flat_, i);
  }

  struct Face {
    Eigen::Vector3d centroid, area_normal;  ///< area_normal: area times unit normal
    double area;
  };

  const FlatMesh& flat_;
  double sigma_;
  std::vector<Face> faces_;                         ///< in the Morton order of their centroids
  std::vector<Index> adjacent_offsets_, adjacent_;  ///< face adjacency, in storage order
  std::vector<Index> vertex_faces_;                 ///< `flat_.vertex_faces` in storage order
  std::vector<Index> vertex_order_;                 ///< the order the vertices are processed in
};

}  // namespace internal

/// computes the base normal of every vertex of `tmesh` into `base_normal_map` (METHOD.md §2): the
/// Gaussian-weighted (scale sigma_b) average of the area-weighted face normals reached from the vertex by
/// connectivity within 2 sigma_b, normalised. The normal of the smooth base under the relief, oriented
/// like the faces. Vertices are not moved.
/// \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \tparam VertexVectorMap a writable vertex property map with value type `Vector_3` of the kernel
/// \param np accepts `vertex_point_map`, `geom_traits`, `base_scale`, `number_of_threads`,
///        `progress_callback` (see parameters.h)
/// \pre `tmesh` is a triangle mesh and the resolved `base_scale` is positive
/// \return a `Base_normals_result` with the resolved sigma_b and the count of degenerate vertices
template <typename TriangleMesh, typename VertexVectorMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Base_normals_result compute_base_normals(const TriangleMesh& tmesh, VertexVectorMap base_normal_map,
                                         const NamedParameters& np = CGAL::parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Geom_traits = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tmesh));
  const Length scale =
      choose_parameter(get_parameter(np, internal_np::base_scale), internal::default_base_scale());
  const int threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), 0);
  const auto progress =
      choose_parameter(get_parameter(np, internal_np::progress_callback), std::function<void(double)>());

  Base_normals_result result;
  result.median_edge_length = internal::median_edge_length(tmesh, vpm);
  const auto flat =
      internal::make_flat_mesh(tmesh, vpm, get(CGAL::dynamic_vertex_property_t<internal::Index>(), tmesh));
  CGAL_precondition(scale.resolve(result.median_edge_length) > 0);
  const internal::Base_normal_estimator<internal::Flat_mesh<TriangleMesh>> estimator(
      flat, scale.resolve(result.median_edge_length));
  internal::write_vectors<typename Geom_traits::Vector_3>(flat, estimator.run(threads, progress, result),
                                                          base_normal_map);
  return result;
}

}  // namespace prominent

#endif  // PROMINENT_COMPUTE_BASE_NORMALS_H
