// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/internal/mesh_copy.h>
#include <prominent/io/mesh_io.h>

namespace prominent::io {

Array_mesh to_array_mesh(const Mesh& mesh) {
  CGAL_precondition(!mesh.has_garbage());
  return internal::copy_mesh(mesh, mesh.points()).mesh;
}

void set_points(Mesh& mesh, const std::vector<Eigen::Vector3d>& points) {
  CGAL_precondition(!mesh.has_garbage() && points.size() == mesh.number_of_vertices());
  for (auto v : mesh.vertices()) {
    const Eigen::Vector3d& p = points[std::size_t(v)];
    mesh.point(v) = Point_3(p.x(), p.y(), p.z());
  }
}

}  // namespace prominent::io
