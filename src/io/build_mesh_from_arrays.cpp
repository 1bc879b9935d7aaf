// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// build_mesh: arrays (the Python module's numpy input) through the readers' validation and repair.

#include "polygon_soup.h"

namespace prominent::io {

Read_report build_mesh(const std::string& name, const std::vector<std::array<double, 3>>& points,
                       const std::vector<std::array<std::int64_t, 3>>& triangles, Mesh& mesh,
                       const Read_options& options) {
  internal::Polygon_soup soup;
  soup.path = name;
  soup.format = "arrays";
  soup.points.reserve(points.size());
  for (const auto& p : points) soup.points.emplace_back(p[0], p[1], p[2]);
  soup.indices.reserve(3 * triangles.size());
  soup.offsets.reserve(triangles.size() + 1);
  for (const auto& t : triangles) {
    soup.indices.insert(soup.indices.end(), t.begin(), t.end());
    soup.end_polygon();
  }
  internal::validate(soup);
  return internal::build_mesh(soup, mesh, nullptr, options);
}

}  // namespace prominent::io
