// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "core/outliers.h"

#include "core/neighborhood.h"
#include "core/parallel.h"
#include "core/quadric_fit.h"

#include <algorithm>
#include <cmath>

namespace prominent::internal {

std::vector<Eigen::Vector3d> outlier_positions(const Array_mesh& mesh, const Outlier_parameters& parameters,
                                               const std::vector<std::uint8_t>& is_constrained,
                                               std::size_t& number_of_outliers) {
  const std::size_t n = mesh.size();
  std::vector<Eigen::Vector3d> positions = mesh.points;
  number_of_outliers = 0;
  if (!(parameters.noise > 0) || !(parameters.threshold > 0)) return positions;
  Thread_local<Neighborhood_gatherer> gatherers([n] { return Neighborhood_gatherer(n); });
  Thread_local<std::vector<Index>> rings([] { return std::vector<Index>(); });
  Thread_local<std::vector<Eigen::Vector3d>> points([] { return std::vector<Eigen::Vector3d>(); });
  // the quadric through the 2-ring of `i` without `i` and `also_left_out`
  const auto quadric_without = [&](Index i, Index also_left_out) {
    std::vector<Index>& ring = rings.local();
    gatherers.local().gather_rings(mesh, i, 2, ring);
    std::vector<Eigen::Vector3d>& others = points.local();
    others.clear();
    for (Index j : ring)
      if (j != i && j != also_left_out) others.push_back(mesh.points[j]);
    return fit_height_quadric(others);
  };
  std::vector<std::uint8_t> is_outlier(n, 0);
  parallel_for_each_index(n, parameters.threads, {}, [&](std::size_t v) {
    const Index i = Index(v);
    if (!is_constrained.empty() && is_constrained[i]) return;
    const Height_quadric quadric = quadric_without(i, i);
    if (!quadric.is_valid() || !(quadric.residual <= parameters.fit_factor * parameters.noise)) return;
    const double offset = quadric.offset(mesh.points[i]) / parameters.noise;
    if (!(std::abs(offset) > parameters.threshold)) return;
    // an outlier stands alone: a neighbour off the quadric through its own 2-ring (without the candidate)
    // to the same side by half as much marks a crease or a ridge, whose vertices lie off together (each
    // quadric's normal axis has its own sign: the neighbour's offset is taken along the candidate's)
    const Eigen::Vector3d away = std::copysign(1.0, offset) * quadric.axes.col(0);
    for (Index k = mesh.neighbor_offsets[i]; k < mesh.neighbor_offsets[i + 1]; ++k) {
      const Index j = mesh.neighbors[k];
      const Height_quadric other = quadric_without(j, i);
      if (!other.is_valid()) continue;
      const double along = other.offset(mesh.points[j]) * other.axes.col(0).dot(away) / parameters.noise;
      if (along > 0.5 * parameters.threshold) return;
    }
    positions[i] = quadric.projected(mesh.points[i]);
    is_outlier[i] = 1;
  });
  number_of_outliers = std::size_t(std::count(is_outlier.begin(), is_outlier.end(), std::uint8_t(1)));
  return positions;
}

}  // namespace prominent::internal
