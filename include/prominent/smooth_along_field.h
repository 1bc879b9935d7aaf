// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SMOOTH_ALONG_FIELD_H
#define PROMINENT_SMOOTH_ALONG_FIELD_H

// Anisotropic smoothing of a per-vertex scalar along the feature lines of a direction field [ours]: the
// prominent field points across the relief's features, and a relief's cross-section changes little along
// a feature, so averaging a scalar such as kappa(s) with a wide Gaussian along the feature (perpendicular
// to s in the tangent plane) and a narrow one across it lowers the noise without blurring the step.

#include <prominent/internal/flat_mesh.h>
#include <prominent/internal/parallel.h>

#include <CGAL/boost/graph/properties.h>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace prominent {

/// returns `values` (one per vertex, in the order of `vertices(tmesh)`) averaged with the weights
/// exp(-a^2 / 2 sigma_along^2 - c^2 / 2 sigma_across^2), where c = <q - p, s_p> is the offset of a
/// neighbour q across the feature and a = <q - p, n_p x s_p> along it; neighbours are the vertices reached
/// by connectivity within 3 sigma_along. `directions` and `normals` are unit vectors in the same order
/// (`Vector_3` with x() y() z()); a vertex with a zero direction keeps its value.
/// \tparam TriangleMesh a model of `FaceListGraph`; triangles only
template <typename TriangleMesh, typename VertexPointMap, typename Vector>
std::vector<double> smooth_along_field(const TriangleMesh& tmesh, VertexPointMap vpm,
                                       const std::vector<double>& values,
                                       const std::vector<Vector>& directions,
                                       const std::vector<Vector>& normals, double sigma_along,
                                       double sigma_across, int threads = 0) {
  auto index_map = get(CGAL::dynamic_vertex_property_t<internal::Index>(), tmesh);
  const internal::Flat_mesh<TriangleMesh> flat = internal::make_flat_mesh(tmesh, vpm, index_map);
  const std::size_t n = flat.size();
  std::vector<double> out(values);
  const double reach = 3 * sigma_along;
  const auto to_eigen = [](const Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
  internal::Thread_local<std::vector<internal::Index>> stamps_storage(
      [n] { return std::vector<internal::Index>(n, internal::Index(-1)); });
  internal::parallel_for_each_index(n, threads, {}, [&](std::size_t i) {
    const Eigen::Vector3d s = to_eigen(directions[i]);
    const Eigen::Vector3d normal = to_eigen(normals[i]);
    if (s.squaredNorm() == 0 || normal.squaredNorm() == 0) return;
    const Eigen::Vector3d along = normal.cross(s).normalized();
    std::vector<internal::Index>& stamps = stamps_storage.local();
    std::vector<internal::Index> queue{internal::Index(i)};
    stamps[i] = internal::Index(i);
    double sum = 0, weights = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const internal::Index q = queue[head];
      const Eigen::Vector3d d = flat.points[q] - flat.points[i];
      const double a = d.dot(along), c = d.dot(s);
      const double w =
          std::exp(-a * a / (2 * sigma_along * sigma_along) - c * c / (2 * sigma_across * sigma_across));
      sum += w * values[q], weights += w;
      for (internal::Index k = flat.neighbor_offsets[q]; k < flat.neighbor_offsets[q + 1]; ++k) {
        const internal::Index j = flat.neighbors[k];
        if (stamps[j] == internal::Index(i)) continue;
        stamps[j] = internal::Index(i);
        if ((flat.points[j] - flat.points[i]).squaredNorm() <= reach * reach) queue.push_back(j);
      }
    }
    if (weights > 0) out[i] = sum / weights;
  });
  return out;
}

}  // namespace prominent

#endif  // PROMINENT_SMOOTH_ALONG_FIELD_H
