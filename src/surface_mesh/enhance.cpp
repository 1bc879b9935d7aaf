// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/internal/mesh_copy.h>
#include <prominent/surface_mesh/enhance.h>

namespace prominent::surface_mesh {

namespace {

std::vector<Eigen::Vector3d> to_eigen(const std::vector<Kernel::Vector_3>& vectors) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(vectors.size());
  for (const auto& v : vectors) out.emplace_back(v.x(), v.y(), v.z());
  return out;
}

}  // namespace

Enhancement_result enhance(Mesh& mesh, const Enhance_settings& settings, const Field_settings& field,
                           const std::vector<std::uint8_t>& is_constrained) {
  CGAL_precondition(!mesh.has_garbage());
  CGAL_precondition(is_constrained.empty() || is_constrained.size() == mesh.number_of_vertices());
  auto copy = internal::copy_mesh(mesh, mesh.points());
  const std::vector<Eigen::Vector3d> original = copy.mesh.points;
  Enhancement_inputs inputs;
  inputs.is_constrained = is_constrained;
  const auto compute_smoothed_field = [&](const Array_mesh& smoothed) {
    Mesh moved = mesh;
    for (std::size_t i = 0; i < copy.size(); ++i) {
      const Eigen::Vector3d& p = smoothed.points[i];
      moved.point(copy.vertices[i]) = Kernel::Point_3(p.x(), p.y(), p.z());
    }
    Field_settings without_progress = field;
    without_progress.threads = settings.threads;
    without_progress.progress = nullptr;
    const Field_values values = compute_field(moved, without_progress);
    Enhancement_field out;
    out.prominent_directions = to_eigen(values.prominent_directions);
    out.base_normals = to_eigen(values.base_normals);
    out.result = values.result;
    return out;
  };
  const Enhancement_result result = core::enhance_relief(copy.mesh, settings, inputs, compute_smoothed_field);
  internal::write_points(copy, original, copy.mesh.points, mesh.points());
  return result;
}

}  // namespace prominent::surface_mesh
