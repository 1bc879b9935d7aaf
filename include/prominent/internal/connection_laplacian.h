// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_INTERNAL_CONNECTION_LAPLACIAN_H
#define PROMINENT_INTERNAL_CONNECTION_LAPLACIAN_H

// Cotangent weights (paper Eq. 5, Meyer et al. 2002) and the discrete Levi-Civita connection between
// neighbouring tangent frames (paper Fig. 6): the frame of a neighbour j is rotated onto p's tangent
// plane by the minimal rotation taking n_j to n_p, and theta_pj is the angle of its first axis in p's
// frame. A tangent vector of angle phi in j's frame has angle phi + theta_pj in p's frame, and
// theta_jp = -theta_pj up to rounding.

#include <prominent/internal/flat_mesh.h>
#include <prominent/internal/tangent_frame.h>

#include <cmath>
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
template <typename FlatMesh>
std::size_t neighbor_position(const FlatMesh& flat, Index i, Index j) {
  for (Index k = flat.neighbor_offsets[i]; k < flat.neighbor_offsets[i + 1]; ++k)
    if (flat.neighbors[k] == j) return k;
  return std::size_t(-1);
}

/// computes cotangent weights and connection angles for the frames (`u[i]`, `normals[i]`).
template <typename FlatMesh>
Connection make_connection(const FlatMesh& flat, const std::vector<Eigen::Vector3d>& normals,
                           const std::vector<Eigen::Vector3d>& u) {
  Connection connection;
  connection.weights.assign(flat.neighbors.size(), 0.);
  connection.angles.assign(flat.neighbors.size(), 0.);
  for (const auto& t : flat.triangles)
    for (int corner = 0; corner < 3; ++corner) {
      const Index a = t[corner], b = t[(corner + 1) % 3], c = t[(corner + 2) % 3];
      const Eigen::Vector3d e1 = flat.points[b] - flat.points[a], e2 = flat.points[c] - flat.points[a];
      const double sine = e1.cross(e2).norm(), cosine = e1.dot(e2);
      double cotangent = sine > 0 ? cosine / sine : 0.;
      if (!(std::abs(cotangent) <= maximal_cotangent)) {
        ++connection.number_of_degenerate_corners;
        cotangent = 0.;
      }
      for (auto [p, q] : {std::pair<Index, Index>{b, c}, std::pair<Index, Index>{c, b}}) {
        const std::size_t k = neighbor_position(flat, p, q);
        if (k != std::size_t(-1)) connection.weights[k] += cotangent / 2;
      }
    }
  for (double& w : connection.weights) w = std::max(w, 0.);
  for (Index p = 0; p < flat.size(); ++p)
    for (Index k = flat.neighbor_offsets[p]; k < flat.neighbor_offsets[p + 1]; ++k) {
      const Index j = flat.neighbors[k];
      connection.angles[k] = frame_angle(u[p], normals[p], transport(u[j], normals[j], normals[p]));
    }
  return connection;
}

}  // namespace prominent::internal

#endif  // PROMINENT_INTERNAL_CONNECTION_LAPLACIAN_H
