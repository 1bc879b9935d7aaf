// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SURFACE_MESH_ESTIMATE_CURVATURE_H
#define PROMINENT_SURFACE_MESH_ESTIMATE_CURVATURE_H

// The library instantiated once for `CGAL::Surface_mesh<Epick::Point_3>` (compiled in src/surface_mesh/,
// target prominent::surface_mesh) so that the CLI and the tests do not recompile the jet fitting.

#include <prominent/differential_quantities.h>
#include <prominent/length.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <functional>
#include <vector>

namespace prominent::surface_mesh {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// Settings of `estimate_curvature`, one per named parameter of `estimate_differential_quantities`.
struct Curvature_settings {
  int rings = 2;                         ///< k-ring neighbourhood, used when `radius.value <= 0`
  Length radius{};                       ///< connectivity ball of this radius instead of rings
  int degree = 3;                        ///< jet degree, 2 to 4
  bool use_cgal_svd = false;             ///< CGAL's default `Eigen_svd` traits instead of the faster default
  int threads = 0;                       ///< 0: TBB's choice
  std::function<void(double)> progress;  ///< optional, called with the fraction done
};

/// estimates the differential quantities of every vertex of `mesh`, in vertex order.
/// \return one entry per vertex (index = vertex index) and the result summary in `result`.
std::vector<Differential_quantities<Kernel>> estimate_curvature(const Mesh& mesh,
                                                                const Curvature_settings& settings,
                                                                Differential_quantities_result& result);

}  // namespace prominent::surface_mesh

#endif  // PROMINENT_SURFACE_MESH_ESTIMATE_CURVATURE_H
