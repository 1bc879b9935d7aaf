// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SURFACE_MESH_ESTIMATE_CURVATURE_H
#define PROMINENT_SURFACE_MESH_ESTIMATE_CURVATURE_H

// The jets of the compiled core for a `CGAL::Surface_mesh<Epick::Point_3>` (compiled in src/surface_mesh/),
// so that the CLI need not copy the mesh itself: its settings and values are the core's
// (core/differential_quantities.h).

#include <prominent/core/differential_quantities.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

namespace prominent::surface_mesh {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Curvature_settings = prominent::Differential_quantities_settings;

/// estimates the differential quantities of every vertex of `mesh`, in vertex order.
/// \pre `mesh` has no garbage (its vertex indices are 0 to n-1)
/// \return one entry per vertex (index = vertex index) and the result summary in `result`.
std::vector<Jet_quantities> estimate_curvature(const Mesh& mesh, const Curvature_settings& settings,
                                               Differential_quantities_result& result);

}  // namespace prominent::surface_mesh

#endif  // PROMINENT_SURFACE_MESH_ESTIMATE_CURVATURE_H
