// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_INTERNAL_ALONG_FIELD_AVERAGE_H
#define PROMINENT_INTERNAL_ALONG_FIELD_AVERAGE_H

// The anisotropic Gaussian average of a per-vertex scalar along the feature lines of a direction field, on a
// flat mesh: behind `prominent::smooth_along_field` and the curvature of the inverse-curvature flow.

#include <prominent/internal/flat_mesh.h>
#include <prominent/internal/parallel.h>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace prominent::internal {

/// writes to `out` the `values` averaged with the weights exp(-a^2 / 2 sigma_along^2 - c^2 / 2
/// sigma_across^2), where c = <q - p, s_p> is the offset of a neighbour q across the feature and
/// a = <q - p, n_p x s_p> the offset along it, over the vertices reached from p through vertices within
/// `reach` sigma_along of p. `across[i]` (s_p) and `normals[i]` are unit vectors; a vertex where either is
/// zero keeps its value.
template <typename FlatMesh>
void average_along_directions(const FlatMesh& flat, const std::vector<double>& values,
                              const std::vector<Eigen::Vector3d>& across,
                              const std::vector<Eigen::Vector3d>& normals, double sigma_along,
                              double sigma_across, double reach, int threads, std::vector<double>& out) {
  const std::size_t n = flat.size();
  out.resize(n);
  const double along_weight = 1 / (2 * sigma_along * sigma_along);
  const double across_weight = 1 / (2 * sigma_across * sigma_across);
  Thread_local<Neighborhood_gatherer> gatherers([n] { return Neighborhood_gatherer(n); });
  Thread_local<std::vector<Index>> neighborhoods([] { return std::vector<Index>(); });
  parallel_for_each_index(n, threads, {}, [&](std::size_t i) {
    out[i] = values[i];
    const Eigen::Vector3d& s = across[i];
    if (s.isZero() || normals[i].isZero()) return;
    const Eigen::Vector3d along = normals[i].cross(s).normalized();
    std::vector<Index>& neighbors = neighborhoods.local();
    gatherers.local().gather_ball(flat, Index(i), reach * sigma_along, neighbors);
    double sum = 0, weights = 0;
    for (Index q : neighbors) {
      const Eigen::Vector3d d = flat.points[q] - flat.points[i];
      const double a = d.dot(along), c = d.dot(s);
      const double w = std::exp(-(a * a * along_weight + c * c * across_weight));
      sum += w * values[q];
      weights += w;
    }
    if (weights > 0 && std::isfinite(sum)) out[i] = sum / weights;
  });
}

}  // namespace prominent::internal

#endif  // PROMINENT_INTERNAL_ALONG_FIELD_AVERAGE_H
