// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_CHECKED_MOVES_H
#define PROMINENT_SRC_CORE_CHECKED_MOVES_H

// One batch of vertex moves through the enhancement's safety check (`Move_safety`, core/move_safety.h),
// compiled once in the core (src/core/enhance.cpp), so that a test can drive the check without compiling
// CGAL's intersection code again.

#include <prominent/core/array_mesh.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace prominent::internal {

/// applies the moves `proposed` (one position per vertex of `mesh`) to `points` through the safety check,
/// with `surface_normals` (one unit normal per face) as the surface the faces must keep facing along, or
/// the mollified normals of `mesh.points` when it is empty; returns the number of vertices held back.
std::size_t apply_checked_moves(const Array_mesh& mesh, std::vector<Eigen::Vector3d>& points,
                                std::vector<Eigen::Vector3d> proposed,
                                const std::vector<Eigen::Vector3d>& surface_normals, int threads);

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_CHECKED_MOVES_H
