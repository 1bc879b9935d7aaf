// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/surface_mesh/estimate_curvature.h>

#include <prominent/internal/mesh_copy.h>

namespace prominent::surface_mesh {

std::vector<Jet_quantities> estimate_curvature(const Mesh& mesh, const Curvature_settings& settings,
                                               Differential_quantities_result& result) {
  // Vertex indices of a Surface_mesh without garbage are 0..n-1, the order of the array mesh.
  CGAL_precondition(!mesh.has_garbage());
  std::vector<Jet_quantities> quantities;
  result = core::estimate_differential_quantities(internal::copy_mesh(mesh, mesh.points()).mesh, settings,
                                                  quantities);
  return quantities;
}

}  // namespace prominent::surface_mesh
