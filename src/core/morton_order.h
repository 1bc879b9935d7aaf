// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_MORTON_ORDER_H
#define PROMINENT_SRC_CORE_MORTON_ORDER_H

// A cache-friendly visiting order of points, whatever the order of the mesh.

#include <prominent/core/array_mesh.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace prominent::internal {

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

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_MORTON_ORDER_H
