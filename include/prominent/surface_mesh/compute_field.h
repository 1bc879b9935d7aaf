// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SURFACE_MESH_COMPUTE_FIELD_H
#define PROMINENT_SURFACE_MESH_COMPUTE_FIELD_H

// The prominent field chain of the compiled core for a `CGAL::Surface_mesh<Epick::Point_3>` (compiled in
// src/surface_mesh/), so that the CLI need not copy the mesh itself: its settings and values are the
// core's (core/prominent_field.h).

#include <prominent/core/prominent_field.h>
#include <prominent/differential_quantities.h>
#include <prominent/surface_mesh/estimate_curvature.h>

#include <vector>

namespace prominent::surface_mesh {

using prominent::Field_settings;
using prominent::Field_values;

/// computes the prominent field of `mesh` and every intermediate (METHOD.md §1-5), in vertex order.
/// \pre `mesh` has no garbage (its vertex indices are 0 to n-1) and the resolved lengths are positive
Field_values compute_field(const Mesh& mesh, const Field_settings& settings);

/// returns `vectors` in the kernel's type, for code that works in it.
std::vector<Kernel::Vector_3> to_kernel_vectors(const std::vector<Eigen::Vector3d>& vectors);
/// returns `quantities` in the kernel's types, for code that works in them.
std::vector<Differential_quantities<Kernel>> to_kernel_quantities(
    const std::vector<Jet_quantities>& quantities);

}  // namespace prominent::surface_mesh

#endif  // PROMINENT_SURFACE_MESH_COMPUTE_FIELD_H
