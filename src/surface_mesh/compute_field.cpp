// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/surface_mesh/compute_field.h>

#include <prominent/internal/mesh_copy.h>

namespace prominent::surface_mesh {

Field_values compute_field(const Mesh& mesh, const Field_settings& settings) {
  // Vertex indices of a Surface_mesh without garbage are 0..n-1, the order of the array mesh.
  CGAL_precondition(!mesh.has_garbage());
  return core::compute_prominent_field(internal::copy_mesh(mesh, mesh.points()).mesh, settings);
}

std::vector<Kernel::Vector_3> to_kernel_vectors(const std::vector<Eigen::Vector3d>& vectors) {
  std::vector<Kernel::Vector_3> out;
  out.reserve(vectors.size());
  for (const Eigen::Vector3d& v : vectors) out.emplace_back(v.x(), v.y(), v.z());
  return out;
}

std::vector<Differential_quantities<Kernel>> to_kernel_quantities(
    const std::vector<Jet_quantities>& quantities) {
  std::vector<Differential_quantities<Kernel>> out;
  out.reserve(quantities.size());
  for (const Jet_quantities& q : quantities) out.push_back(to_differential_quantities<Kernel>(q));
  return out;
}

}  // namespace prominent::surface_mesh
