// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_PROMINENT_FIELD_H
#define PROMINENT_CORE_PROMINENT_FIELD_H

// The whole prominent field chain (paper §3, METHOD.md §1-5) over an `Array_mesh`: jets, base normals,
// relief directions and step residuals, the prominent direction r on features (Eq. 2) with its confidence
// beta (Eq. 4), and the smoothest line field through r where beta = 1 (Eq. 3, 5, 6). Each stage runs once,
// on the one array mesh.

#include <prominent/core/array_mesh.h>
#include <prominent/core/base_normals.h>
#include <prominent/core/differential_quantities.h>
#include <prominent/core/relief_directions.h>
#include <prominent/core/smooth_field.h>
#include <prominent/length.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace prominent {

/// Settings of the whole chain (`compute_prominent_field`). The defaults of the feature tests (METHOD.md
/// §4) were chosen with benchmark/RESULTS.md's field sweep.
struct Field_settings {
  /// the jets (its `threads` and `progress` are not used: the chain's are)
  Differential_quantities_settings jets;
  /// sigma_b of the base normals, see `Base_normals_settings::base_scale`
  Length base_scale = Base_normals_settings{}.base_scale;
  /// R of the height image and step-edge fit, see `Relief_directions_settings::fit_radius`
  Length fit_radius = Relief_directions_settings{}.fit_radius;
  /// c_kappa of Eq. 2 and 4: principal curvatures below c_kappa / l count as flat. The paper's 3 (a radius
  /// of a third of an edge) would hold almost nowhere.
  double curvature_threshold = 1.0;
  /// the step-edge test of Eq. 4 passes below this relative residual eps_r in [0, 1] ...
  double residual_threshold = 0.5;
  /// ... and above this step strength (the height variation of the fitted step)
  Length strength_threshold = edge_lengths(1);
  /// the paper's literal step test instead: absolute residual below theta / l with theta this value; 0: off
  double literal_edge_threshold = 0;
  /// the smooth field solve. The chain's constraint weight is 0.1: soft constraints (METHOD.md §5) let the
  /// smoothness term average the noise of r along features (`compute_smooth_field` alone defaults to 0,
  /// hard constraints).
  Smooth_field_settings smooth = Smooth_field_settings::with_constraint_weight(0.1);
  /// number of threads of every stage; 0 lets TBB choose, 1 runs sequentially. Results do not depend on it.
  int threads = 0;
  /// optional, called with the fraction done of the whole chain, from the calling thread.
  std::function<void(double)> progress;
};

/// What `compute_prominent_field` did.
struct Prominent_field_result {
  bool is_solved = false;  ///< the field solve succeeded
  Differential_quantities_result differential_quantities;
  Base_normals_result base_normals;
  Relief_directions_result relief_directions;
  Smooth_field_result field;
  double median_edge_length = 0;   ///< l
  double curvature_threshold = 0;  ///< resolved c_kappa / l (mesh units^-1)
  double strength_threshold = 0;   ///< resolved, mesh units
  double residual_threshold = 0;
  std::size_t number_of_vertices = 0;
  /// vertices per branch of Eq. 2: low curvature, low ratio (alpha = 1), high ratio (alpha = 0), blend
  std::array<std::size_t, 4> alpha_branches{};
  /// vertices per branch of Eq. 4: none (beta = 0), ridge/valley, step edge, both
  std::array<std::size_t, 4> beta_branches{};
};

/// What the chain computed, one entry per vertex (index = vertex index of the array mesh), and what it did.
struct Field_values {
  std::vector<Jet_quantities> differential_quantities;  ///< normals, k1, k2, t1, t2, b
  std::vector<Eigen::Vector3d> base_normals;
  std::vector<Eigen::Vector3d> relief_directions;     ///< g
  std::vector<Eigen::Vector3d> prominent_directions;  ///< unit tangent vectors, a line field
  std::vector<Eigen::Vector3d> feature_directions;    ///< r of Eq. 2 (unit)
  std::vector<double> relief_residuals;               ///< eps_r in [0, 1]
  std::vector<double> relief_strengths;               ///< height variation of the fitted step (mesh units)
  std::vector<double> relief_curvatures;     ///< kappa(g) of the height image fit; relief edges: its zeros
  std::vector<double> alphas, betas;         ///< Eq. 2 and Eq. 4
  std::vector<double> prominent_curvatures;  ///< kappa(s) = k1 <s, t1>^2 + k2 <s, t2>^2, convex-positive
  Prominent_field_result result;
  /// seconds per stage of the chain, in order: jets, base normals, relief directions, features and field
  /// solve
  std::vector<std::pair<std::string, double>> stage_seconds;
};

namespace core {

/// computes the prominent field of `mesh` and every intermediate.
/// \pre the resolved lengths are positive
Field_values compute_prominent_field(const Array_mesh& mesh, const Field_settings& settings);

}  // namespace core
}  // namespace prominent

#endif  // PROMINENT_CORE_PROMINENT_FIELD_H
