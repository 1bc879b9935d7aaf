// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/core/base_normals.h>

#include "core/base_normal_estimator.h"

#include <CGAL/assertions.h>

namespace prominent::core {

Base_normals_result compute_base_normals(const Array_mesh& mesh, const Base_normals_settings& settings,
                                         std::vector<Eigen::Vector3d>& out) {
  Base_normals_result result;
  result.median_edge_length = mesh.median_edge_length;
  const double sigma = settings.base_scale.resolve(result.median_edge_length);
  CGAL_precondition(sigma > 0);
  const internal::Base_normal_estimator estimator(mesh, sigma);
  out = estimator.run(settings.threads, settings.progress, result);
  return result;
}

}  // namespace prominent::core
