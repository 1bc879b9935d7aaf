// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_RELIEF_DIRECTIONS_H
#define PROMINENT_CORE_RELIEF_DIRECTIONS_H

// Relief directions and step-edge residuals (Kolomenkin et al., IJCV 2011, §3 and Eq. 4; METHOD.md §2-3)
// over an `Array_mesh`.

#include <prominent/core/array_mesh.h>
#include <prominent/core/base_normals.h>
#include <prominent/length.h>

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace prominent {

/// Settings of `compute_relief_directions`.
struct Relief_directions_settings {
  /// the radius R of the local height image and of the step-edge disk (neighbours gathered by
  /// connectivity within it). 3.5 l holds ~40 neighbours, which averages scanner noise of 0.3 l out of the
  /// step fit while staying inside a feature's width; chosen by the field benchmark (a 2.5 l disk gave a 2
  /// degrees larger median error at noise 0.3 l, benchmark/RESULTS.md).
  Length fit_radius = edge_lengths(3.5);
  /// number of threads; 0 lets TBB choose, 1 runs sequentially. Results do not depend on it.
  int threads = 0;
  /// optional, called with the fraction done from the calling thread between blocks of work.
  std::function<void(double)> progress;
};

/// What `compute_relief_directions` did.
struct Relief_directions_result {
  std::size_t number_of_vertices = 0;
  std::size_t number_of_widened = 0;         ///< vertices whose neighbourhood had to grow to hold a cubic fit
  std::size_t number_of_quadratic_fits = 0;  ///< the cubic was not determined: fitted a quadratic
  /// no fit (too few neighbours, a degenerate neighbourhood or no normal): the direction is an arbitrary
  /// unit tangent (zero without a normal), the residual 1, the strength and the curvature 0
  std::size_t number_of_failures = 0;
  /// surface normal nearly orthogonal to the base normal, where the lift along the base normal is
  /// unstable: the step direction was projected orthogonally on the tangent plane instead
  std::size_t number_of_projected = 0;
  double median_edge_length = 0;           ///< l, the mesh scale
  double fit_radius = 0;                   ///< resolved R, mesh units
  bool has_computed_base_normals = false;  ///< the generic function computed the base normals itself
  Base_normals_result base_normals;        ///< what the base normals did, when they were computed there
};

namespace core {

/// computes the relief direction g of every vertex of `mesh` into `directions`: the unit tangent direction
/// across the best-fitting step edge of the local height image over the base plane, oriented uphill
/// (towards the side the base normal points to), with the relative step residual eps_r in [0, 1] into
/// `residuals`, the step strength (mesh units) into `strengths` and the normal curvature kappa(g) of the
/// height image (convex-positive) into `curvatures`; every output is resized to the vertex count.
/// `normals` (surface normals) and `base_normals` are normalised here (zero or non-finite: none);
/// `normals` may be empty: the area-weighted vertex normals are used.
/// \pre the resolved `settings.fit_radius` is positive; `base_normals` has one entry per vertex and
///      `normals` one or none
Relief_directions_result compute_relief_directions(
    const Array_mesh& mesh, const std::vector<Eigen::Vector3d>& normals,
    const std::vector<Eigen::Vector3d>& base_normals, const Relief_directions_settings& settings,
    std::vector<Eigen::Vector3d>& directions, std::vector<double>& residuals, std::vector<double>& strengths,
    std::vector<double>& curvatures);

}  // namespace core
}  // namespace prominent

#endif  // PROMINENT_CORE_RELIEF_DIRECTIONS_H
