// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_OUTLIERS_H
#define PROMINENT_CORE_OUTLIERS_H

// The enhancement's outlier step (doc/method.md §8, "Outliers"): a vertex far off the quadric through its
// 2-ring, itself left out, where that quadric fits the 2-ring as well as the noise allows and no neighbour
// lies off its own quadric to the same side, is a sparse outlier (a scanner's spike); it is moved onto the
// quadric before the filter.

#include <prominent/core/array_mesh.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace prominent::internal {

/// The parameters of `outlier_positions`.
struct Outlier_parameters {
  double noise = 0;  ///< the scan's noise (standard deviation along the normals), mesh units
  /// an outlier lies more than this many `noise` off its 2-ring's quadric, and no neighbour lies more than
  /// half as many off its own to the same side
  double threshold = 6;
  double fit_factor = 2;  ///< ... and the quadric fits the 2-ring within this many `noise`
  int threads = 0;
};

/// returns the positions of `mesh` with every outlier (not constrained) moved onto the quadric through its
/// 2-ring, and their number in `number_of_outliers`; no outlier when `parameters.noise` is not positive.
std::vector<Eigen::Vector3d> outlier_positions(const Array_mesh& mesh, const Outlier_parameters& parameters,
                                               const std::vector<std::uint8_t>& is_constrained,
                                               std::size_t& number_of_outliers);

}  // namespace prominent::internal

#endif  // PROMINENT_CORE_OUTLIERS_H
