// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/core/smooth_field.h>

#include "core/smooth_field_solver.h"

namespace prominent::core {

Smooth_field_result compute_smooth_field(const Array_mesh& mesh, const std::vector<Eigen::Vector3d>& normals,
                                         const std::vector<Eigen::Vector3d>& directions,
                                         const std::vector<double>& betas,
                                         const Smooth_field_settings& settings,
                                         std::vector<Eigen::Vector3d>& field) {
  const std::size_t n = mesh.size();
  internal::Field_input input;
  input.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    input.normals[i] =
        normals.empty() ? area_weighted_vertex_normal(mesh, Index(i)) : normals[i].normalized();
    if (!(input.normals[i].squaredNorm() > 0.5)) input.normals[i] = Eigen::Vector3d::UnitZ();
  }
  input.directions = directions;
  input.betas = betas;
  return internal::Smooth_field_solver(mesh, input, settings).run(field);
}

}  // namespace prominent::core
