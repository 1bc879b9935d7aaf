// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_NEIGHBORHOOD_H
#define PROMINENT_SRC_CORE_NEIGHBORHOOD_H

// Breadth-first gathering of vertex neighbourhoods of an `Array_mesh` (k-rings, connectivity balls).

#include <prominent/core/array_mesh.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace prominent::internal {

using prominent::Index;

/// Breadth-first gathering of vertex neighbourhoods over a flat mesh; one object per thread.
class Neighborhood_gatherer {
 public:
  explicit Neighborhood_gatherer(std::size_t number_of_vertices) : stamp_(number_of_vertices, 0) {}

  /// collects into `out` vertex `seed` (first) and every vertex at most `rings` edges from it, ring by
  /// ring; returns where the last ring (exactly `rings` edges away) begins in `out` (`out.size()`: the
  /// mesh ends before it).
  std::size_t gather_rings(const Array_mesh& flat, Index seed, int rings, std::vector<Index>& out) {
    start(seed, out);
    std::size_t ring_begin = 0;
    for (int r = 0; r < rings; ++r) {
      const std::size_t ring_end = out.size();
      for (std::size_t k = ring_begin; k < ring_end; ++k)
        visit_neighbors(flat, out[k], out, [](Index) { return true; });
      if (out.size() == ring_end) return out.size();
      ring_begin = ring_end;
    }
    return ring_begin;
  }

  /// collects into `out` vertex `seed` (first) and every vertex reached from it through vertices
  /// within Euclidean distance `radius` of the seed.
  void gather_ball(const Array_mesh& flat, Index seed, double radius, std::vector<Index>& out) {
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

  template <typename Accept>
  void visit_neighbors(const Array_mesh& flat, Index i, std::vector<Index>& out, Accept accept) {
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

#endif  // PROMINENT_SRC_CORE_NEIGHBORHOOD_H
