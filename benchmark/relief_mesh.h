// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_BENCHMARK_RELIEF_MESH_H
#define PROMINENT_BENCHMARK_RELIEF_MESH_H

// Builds a Surface_mesh from a generated relief (its noisy input positions, same vertex order), and the
// benchmark relief of each size.

#include <prominent/io/mesh_io.h>

#include <synthetic/synthetic_relief.h>

#include <map>
#include <stdexcept>

namespace prominent::benchmark {

/// returns the input mesh of `relief` (vertex i = relief vertex i).
inline io::Mesh make_relief_mesh(const synthetic::Relief& relief) {
  io::Mesh mesh;
  mesh.reserve(relief.input_positions.size(), 3 * relief.triangles.size() / 2, relief.triangles.size());
  for (const auto& p : relief.input_positions) mesh.add_vertex(io::Point_3(p.x(), p.y(), p.z()));
  for (const auto& t : relief.triangles)
    if (mesh.add_face(io::Mesh::Vertex_index(t[0]), io::Mesh::Vertex_index(t[1]),
                      io::Mesh::Vertex_index(t[2])) == io::Mesh::null_face())
      throw std::runtime_error("the triangulation is not a manifold mesh");  // never expected: a grid
  return mesh;
}

/// returns the benchmark relief (the sample's preset, noise 0.3 l, seed 1) with about `vertices` vertices,
/// generated once per size and shared by every benchmark of the program.
inline const io::Mesh& relief_mesh(std::size_t vertices) {
  static std::map<std::size_t, io::Mesh> cache;
  auto it = cache.find(vertices);
  if (it == cache.end())
    it = cache
             .emplace(vertices, make_relief_mesh(synthetic::generate_preset_relief("plane_rosette_letters",
                                                                                   vertices, 0.3, false, 1)))
             .first;
  return it->second;
}

}  // namespace prominent::benchmark

#endif  // PROMINENT_BENCHMARK_RELIEF_MESH_H
