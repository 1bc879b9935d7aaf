// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_INTERNAL_ALONG_FIELD_AVERAGE_H
#define PROMINENT_INTERNAL_ALONG_FIELD_AVERAGE_H

// Compatibility forwarder to `core::average_along_directions` (prominent/core/along_field.h) for the callers
// that still hold a `Flat_mesh`; removed once they work on an `Array_mesh`.

#include <prominent/core/along_field.h>

#include <type_traits>
#include <vector>

namespace prominent::internal {

/// `core::average_along_directions` on a flat mesh (its points and neighbour lists are copied).
template <typename FlatMesh>
void average_along_directions(const FlatMesh& flat, const std::vector<double>& values,
                              const std::vector<Eigen::Vector3d>& across,
                              const std::vector<Eigen::Vector3d>& normals, double sigma_along,
                              double sigma_across, double reach, int threads, std::vector<double>& out) {
  if constexpr (std::is_same_v<FlatMesh, Array_mesh>) {
    core::average_along_directions(flat, values, across, normals, sigma_along, sigma_across, reach, threads,
                                   out);
  } else {
    Array_mesh mesh;
    mesh.points = flat.points;
    mesh.neighbor_offsets = flat.neighbor_offsets;
    mesh.neighbors = flat.neighbors;
    core::average_along_directions(mesh, values, across, normals, sigma_along, sigma_across, reach, threads,
                                   out);
  }
}

}  // namespace prominent::internal

#endif  // PROMINENT_INTERNAL_ALONG_FIELD_AVERAGE_H
