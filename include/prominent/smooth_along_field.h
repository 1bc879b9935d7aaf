// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SMOOTH_ALONG_FIELD_H
#define PROMINENT_SMOOTH_ALONG_FIELD_H

// Anisotropic smoothing of a per-vertex scalar along the feature lines of a direction field [ours]: the
// prominent field points across the relief's features, and a relief's cross-section changes little along
// a feature, so averaging a scalar such as kappa(s) with a wide Gaussian along the feature (perpendicular
// to s in the tangent plane) and a narrow one across it lowers the noise without blurring the step.

#include <prominent/internal/along_field_average.h>
#include <prominent/internal/flat_mesh.h>

#include <CGAL/boost/graph/properties.h>

#include <Eigen/Core>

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
  const auto to_eigen = [](const Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
  std::vector<Eigen::Vector3d> across(flat.size()), unit_normals(flat.size());
  for (std::size_t i = 0; i < flat.size(); ++i) {
    across[i] = to_eigen(directions[i]);
    unit_normals[i] = to_eigen(normals[i]);
  }
  std::vector<double> out;
  internal::average_along_directions(flat, values, across, unit_normals, sigma_along, sigma_across, 3,
                                     threads, out);
  return out;
}

}  // namespace prominent

#endif  // PROMINENT_SMOOTH_ALONG_FIELD_H
