// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/core/array_mesh.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace prominent {

double median_edge_length(const Array_mesh& mesh) {
  std::vector<double> lengths;
  lengths.reserve(mesh.neighbors.size() / 2);
  for (Index i = 0; i < mesh.size(); ++i)
    for (Index k = mesh.neighbor_offsets[i]; k < mesh.neighbor_offsets[i + 1]; ++k) {
      const Index j = mesh.neighbors[k];
      if (j <= i) continue;
      const double length = (mesh.points[i] - mesh.points[j]).norm();
      if (std::isfinite(length)) lengths.push_back(length);
    }
  if (lengths.empty()) return 0.;
  auto middle = lengths.begin() + std::ptrdiff_t(lengths.size() / 2);
  std::nth_element(lengths.begin(), middle, lengths.end());
  return *middle;
}

void finish_array_mesh(Array_mesh& mesh) {
  const std::size_t n = mesh.size();
  std::vector<Index> face_count(n + 1, 0);
  for (const auto& triangle : mesh.triangles)
    for (Index i : triangle) ++face_count[i + 1];
  mesh.face_offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) mesh.face_offsets[i + 1] = mesh.face_offsets[i] + face_count[i + 1];
  mesh.vertex_faces.resize(mesh.face_offsets[n]);
  std::vector<Index> cursor(mesh.face_offsets.begin(), mesh.face_offsets.end() - 1);
  for (Index f = 0; f < mesh.triangles.size(); ++f)
    for (Index i : mesh.triangles[f]) mesh.vertex_faces[cursor[i]++] = f;
  mesh.median_edge_length = median_edge_length(mesh);
}

Array_mesh make_array_mesh(std::vector<Eigen::Vector3d> points, std::vector<std::array<Index, 3>> triangles) {
  Array_mesh mesh;
  mesh.points = std::move(points);
  mesh.triangles = std::move(triangles);
  const std::size_t n = mesh.size();
  // Each triangle (a, b, c) gives vertex a the directed pair b -> c; chaining the pairs of a vertex walks
  // around it. Start a chain where the previous element is missing (a boundary) so open fans come out whole.
  std::vector<std::vector<std::pair<Index, Index>>> fans(n);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) fans[t[k]].emplace_back(t[(k + 1) % 3], t[(k + 2) % 3]);
  mesh.neighbor_offsets.assign(1, 0);
  mesh.neighbor_offsets.reserve(n + 1);
  std::vector<Index> ring;
  for (std::size_t i = 0; i < n; ++i) {
    auto& fan = fans[i];
    ring.clear();
    std::vector<bool> used(fan.size(), false);
    auto is_target = [&](Index v) {
      return std::any_of(fan.begin(), fan.end(), [v](const auto& pair) { return pair.second == v; });
    };
    for (std::size_t start = 0; start < fan.size(); ++start) {
      // prefer a chain start whose first vertex ends no pair (a boundary of the fan)
      std::size_t first = fan.size();
      for (std::size_t k = 0; k < fan.size(); ++k)
        if (!used[k] && !is_target(fan[k].first)) {
          first = k;
          break;
        }
      if (first == fan.size())
        for (std::size_t k = 0; k < fan.size(); ++k)
          if (!used[k]) {
            first = k;
            break;
          }
      if (first == fan.size()) break;
      Index current = fan[first].first;
      const Index chain_start = current;
      if (std::find(ring.begin(), ring.end(), current) == ring.end()) ring.push_back(current);
      for (std::size_t k = first; k < fan.size();) {
        used[k] = true;
        current = fan[k].second;
        if (current != chain_start && std::find(ring.begin(), ring.end(), current) == ring.end())
          ring.push_back(current);
        k = fan.size();
        for (std::size_t m = 0; m < fan.size(); ++m)
          if (!used[m] && fan[m].first == current) {
            k = m;
            break;
          }
      }
    }
    mesh.neighbors.insert(mesh.neighbors.end(), ring.begin(), ring.end());
    mesh.neighbor_offsets.push_back(Index(mesh.neighbors.size()));
  }
  finish_array_mesh(mesh);
  return mesh;
}

}  // namespace prominent
