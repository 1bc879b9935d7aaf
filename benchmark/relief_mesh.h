// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_BENCHMARK_RELIEF_MESH_H
#define PROMINENT_BENCHMARK_RELIEF_MESH_H

// Builds a Surface_mesh from a generated relief (its noisy input positions, same vertex order).

#include <prominent/io/mesh_io.h>

#include <synthetic/synthetic_relief.h>

namespace prominent::benchmark {

/// returns the input mesh of `relief` (vertex i = relief vertex i).
inline io::Mesh make_relief_mesh(const synthetic::Relief& relief) {
  io::Mesh mesh;
  mesh.reserve(relief.input_positions.size(), 3 * relief.triangles.size() / 2, relief.triangles.size());
  for (const auto& p : relief.input_positions) mesh.add_vertex(io::Point_3(p.x(), p.y(), p.z()));
  for (const auto& t : relief.triangles)
    mesh.add_face(io::Mesh::Vertex_index(t[0]), io::Mesh::Vertex_index(t[1]), io::Mesh::Vertex_index(t[2]));
  return mesh;
}

}  // namespace prominent::benchmark

#endif  // PROMINENT_BENCHMARK_RELIEF_MESH_H
