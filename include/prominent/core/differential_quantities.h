// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_DIFFERENTIAL_QUANTITIES_H
#define PROMINENT_CORE_DIFFERENTIAL_QUANTITIES_H

// Jets (METHOD.md §1): per-vertex normal, principal curvatures and directions and third-order coefficients
// fitted with CGAL::Monge_via_jet_fitting, over an `Array_mesh`.
//
// Conventions (METHOD.md §0), the ones users get wrong:
// - principal curvatures are ordered by magnitude, |k1| >= |k2|; `t1` is the direction of `k1`;
// - curvature is positive where the surface bends away from its normal, i.e. on convex bulges when the
//   normals point outwards (the sign therefore follows the mesh orientation);
// - (t1, t2, normal) is a right-handed orthonormal frame: t2 = normal x t1.

#include <prominent/core/array_mesh.h>
#include <prominent/length.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace prominent {

/// Local differential quantities of one vertex in double precision (the conventions above); the generic
/// API's `Differential_quantities<Kernel>` holds the same in the kernel's types.
struct Jet_quantities {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, oriented as the area-weighted vertex normal
  Eigen::Vector3d t1 = Eigen::Vector3d::Zero();      ///< unit principal direction of k1
  Eigen::Vector3d t2 = Eigen::Vector3d::Zero();      ///< unit principal direction of k2, normal x t1
  double k1 = 0;                                     ///< principal curvature of largest magnitude
  double k2 = 0;                                     ///< the other principal curvature
  /// third-order Monge coefficients in the frame (t1, t2, normal) with the convex-positive sign:
  /// the height is  -(k1 x^2 + k2 y^2)/2 - (b0 x^3 + 3 b1 x^2 y + 3 b2 x y^2 + b3 y^3)/6 + ...;
  /// zero when the jet degree is below 3.
  std::array<double, 4> b{};
  bool is_fallback = false;  ///< too few neighbours: normal from the 1-ring, zero curvature
};

/// Which least-squares solver fits the jets.
enum class Jet_solver {
  /// `prominent::Normal_equations_svd_traits`: Cholesky of the normal equations where they are well
  /// conditioned, else column-pivoting QR; ~3x faster than the SVD, the same jets to ~1e-9 (default)
  normal_equations,
  cgal_svd  ///< `CGAL::Eigen_svd`, CGAL's own Jacobi SVD
};

/// Settings of `estimate_differential_quantities`.
struct Differential_quantities_settings {
  /// number of rings of the jet-fitting neighbourhood; ignored when `radius` is positive.
  int rings = 2;
  /// radius of the jet-fitting neighbourhood (vertices reached by connectivity within it); 0: use `rings`.
  Length radius{};
  /// degree of the fitted jet, 2 to 4 (3 is needed for `b`).
  int degree = 3;
  /// the least-squares solver of the fits.
  Jet_solver solver = Jet_solver::normal_equations;
  /// number of threads; 0 lets TBB choose, 1 runs sequentially. Results do not depend on it.
  int threads = 0;
  /// optional, called with the fraction done from the calling thread between blocks of work.
  std::function<void(double)> progress;
};

/// What `estimate_differential_quantities` did.
struct Differential_quantities_result {
  std::size_t number_of_vertices = 0;
  std::size_t number_of_widened = 0;          ///< vertices whose neighbourhood had to grow to fit the jet
  std::size_t number_of_fallbacks = 0;        ///< vertices given the 1-ring normal and zero curvature
  std::size_t number_of_ill_conditioned = 0;  ///< fits whose condition number exceeded 1e12
  double median_edge_length = 0;              ///< l, the mesh scale
  double neighborhood_radius = 0;             ///< resolved radius (mesh units), 0 when rings were used
  int neighborhood_rings = 0;
  int jet_degree = 0;
};

/// returns the normal curvature of the jet `q` in the tangent direction `s` (unit), Euler's formula
/// k1 <s, t1>^2 + k2 <s, t2>^2 (convex-positive).
inline double normal_curvature(const Jet_quantities& q, const Eigen::Vector3d& s) {
  const double c1 = s.dot(q.t1), c2 = s.dot(q.t2);
  return q.k1 * c1 * c1 + q.k2 * c2 * c2;
}

namespace core {

/// estimates the differential quantities of every vertex of `mesh` into `out` (resized to the vertex
/// count). A vertex with too few neighbours for the jet widens its neighbourhood, and failing that gets
/// the 1-ring normal and zero curvature; both are counted in the result.
/// \pre `2 <= settings.degree <= 4` and `settings.rings >= 1` or a positive `settings.radius`
Differential_quantities_result estimate_differential_quantities(
    const Array_mesh& mesh, const Differential_quantities_settings& settings,
    std::vector<Jet_quantities>& out);

}  // namespace core
}  // namespace prominent

#endif  // PROMINENT_CORE_DIFFERENTIAL_QUANTITIES_H
