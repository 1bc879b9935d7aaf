// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_CONNECTION_LAPLACIAN_H
#define PROMINENT_SRC_CORE_CONNECTION_LAPLACIAN_H

// Cotangent weights (paper Eq. 5, Meyer et al. 2002) and the discrete Levi-Civita connection between
// neighbouring tangent frames (paper Fig. 6): the frame of a neighbour j is rotated onto p's tangent
// plane by the minimal rotation taking n_j to n_p, and theta_pj is the angle of its first axis in p's
// frame. A tangent vector of angle phi in j's frame has angle phi + theta_pj in p's frame, and
// theta_jp = -theta_pj up to rounding.

#include <prominent/core/array_mesh.h>
#include "core/parallel.h"
#include "core/tangent_frame.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace prominent::internal {

/// cotangents beyond this (angles under ~1e-4 rad, i.e. degenerate triangles) are not trusted.
constexpr double maximal_cotangent = 1e4;

/// Per directed edge k (the CSR position of neighbour j in p's row): cotangent weight and connection.
struct Connection {
  std::vector<double> weights;  ///< (cot gamma + cot delta) / 2, clamped at 0
  std::vector<double> angles;   ///< theta_pj
  std::size_t number_of_degenerate_corners = 0;
};

/// returns the CSR position of neighbour `j` in the row of `i`, or `npos`.
inline std::size_t neighbor_position(const Array_mesh& flat, Index i, Index j) {
  for (Index k = flat.neighbor_offsets[i]; k < flat.neighbor_offsets[i + 1]; ++k)
    if (flat.neighbors[k] == j) return k;
  return std::size_t(-1);
}

/// computes cotangent weights and connection angles for the frames (`u[i]`, `normals[i]`), one row of
/// the CSR adjacency at a time, in parallel: row p sums, over the triangles around p, the cotangent of
/// the corner facing each edge (p, q), in triangle order, so results do not depend on the thread count.
inline Connection make_connection(const Array_mesh& flat, const std::vector<Eigen::Vector3d>& normals,
                                  const std::vector<Eigen::Vector3d>& u) {
  Connection connection;
  connection.weights.assign(flat.neighbors.size(), 0.);
  connection.angles.assign(flat.neighbors.size(), 0.);
  // a corner faces an edge shared by two rows; its degeneracy is counted in the row of the edge's
  // smaller end
  std::vector<std::uint32_t> degenerate(flat.size(), 0);
  parallel_for_each_index(flat.size(), 0, {}, [&](std::size_t row) {
    const Index p = Index(row);
    for (Index f = flat.face_offsets[p]; f < flat.face_offsets[p + 1]; ++f) {
      const auto& t = flat.triangles[flat.vertex_faces[f]];
      const int at = t[0] == p ? 0 : t[1] == p ? 1 : 2;
      for (int side = 1; side <= 2; ++side) {
        const int corner = (at + side) % 3;  // faces the edge from p to the triangle's remaining vertex
        const Index a = t[corner], b = t[(corner + 1) % 3], c = t[(corner + 2) % 3];
        const Index q = b == p ? c : b;
        const Eigen::Vector3d e1 = flat.points[b] - flat.points[a], e2 = flat.points[c] - flat.points[a];
        const double sine = e1.cross(e2).norm(), cosine = e1.dot(e2);
        double cotangent = sine > 0 ? cosine / sine : 0.;
        if (!(std::abs(cotangent) <= maximal_cotangent)) {
          degenerate[row] += p < q;
          cotangent = 0.;
        }
        const std::size_t k = neighbor_position(flat, p, q);
        if (k != std::size_t(-1)) connection.weights[k] += cotangent / 2;
      }
    }
    for (Index k = flat.neighbor_offsets[p]; k < flat.neighbor_offsets[p + 1]; ++k) {
      connection.weights[k] = std::max(connection.weights[k], 0.);
      const Index j = flat.neighbors[k];
      connection.angles[k] = frame_angle(u[p], normals[p], transport(u[j], normals[j], normals[p]));
    }
  });
  for (std::uint32_t count : degenerate) connection.number_of_degenerate_corners += count;
  return connection;
}

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_CONNECTION_LAPLACIAN_H
