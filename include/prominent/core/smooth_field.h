// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_SMOOTH_FIELD_H
#define PROMINENT_CORE_SMOOTH_FIELD_H

// The smoothest tangent field through given directions (paper Eq. 3, 5, 6; METHOD.md §5) over an
// `Array_mesh`.

#include <prominent/core/array_mesh.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace prominent {

/// How the smooth field represents a direction.
enum class Field_representation {
  line,   ///< doubled angle: a line field, insensitive to the signs of the constraints (default)
  vector  ///< the paper's single angle: constraints are first oriented consistently by a traversal
};

/// Which sparse solver of CGAL's Eigen solver traits solves the field.
enum class Field_solver {
  conjugate_gradient,  ///< multigrid-preconditioned CG, warm-started from transported constraints (default)
  direct               ///< sparse LDLT factorisation
};

/// default relative residual at which the field's conjugate gradient stops. On the 100k-vertex relief of
/// the speed benchmark the field then differs from a 1e-10 solve by 4e-5 degrees on average and 0.011
/// at most (1e-7: 8e-7 and 2e-4), far under its 2-degree error against the truth, in 8 iterations
/// instead of 11 (benchmark/RESULTS-field.md §8).
constexpr double default_solver_tolerance = 1e-5;

/// Settings of `compute_smooth_field`.
struct Smooth_field_settings {
  /// line field (doubled angle) or the paper's vector field.
  Field_representation representation = Field_representation::line;
  /// the sparse solver.
  Field_solver solver = Field_solver::conjugate_gradient;
  /// 0: constrained vertices keep their direction exactly (hard, Dirichlet constraints); lambda > 0: soft
  /// constraints weighted lambda * beta relative to the smoothness term. 0 for `compute_smooth_field`
  /// called alone; the prominent field chain uses 0.1 (`Field_settings::smooth`).
  double constraint_weight = 0;
  /// relative residual at which the iterative solver stops.
  double tolerance = default_solver_tolerance;
  /// iteration limit of the iterative solver.
  int maximal_iterations = 5000;

  /// returns the default settings with `constraint_weight` set to `weight`.
  static Smooth_field_settings with_constraint_weight(double weight) {
    Smooth_field_settings settings;
    settings.constraint_weight = weight;
    return settings;
  }
};

/// What the smooth field solve did.
struct Smooth_field_result {
  bool is_solved = false;        ///< the solver converged (or the system was empty)
  double relative_residual = 0;  ///< |A z - b| / |b| of the linear system
  std::size_t iterations = 0;    ///< solver iterations (0 for the direct solver)
  std::size_t number_of_constrained = 0;
  std::size_t number_of_free = 0;
  std::size_t number_of_unconstrained_components = 0;  ///< components solved with the pull instead
  std::size_t number_of_degenerate_corners = 0;        ///< triangle corners whose cotangent was dropped
  std::size_t number_of_vanishing = 0;  ///< free vertices where |z| ~ 0: the given direction was kept
};

namespace core {

/// computes into `field` (unit tangent vectors, one per vertex) the smoothest tangent field of `mesh` that
/// equals `directions` where `betas` is 1: the minimiser of the cotangent-weighted connection Dirichlet
/// energy, by default as a line field (s and -s are the same direction).
/// `normals`: unit normals are taken normalised; empty: the area-weighted vertex normals. `directions`:
/// the constraint directions r (projected on the tangent plane; zero means none). `betas` in [0, 1]:
/// constrained where > 0.5 (hard constraints), or the constraint's weight (soft constraints).
/// \pre `directions` and `betas` have one entry per vertex, `normals` one or none
Smooth_field_result compute_smooth_field(const Array_mesh& mesh, const std::vector<Eigen::Vector3d>& normals,
                                         const std::vector<Eigen::Vector3d>& directions,
                                         const std::vector<double>& betas,
                                         const Smooth_field_settings& settings,
                                         std::vector<Eigen::Vector3d>& field);

}  // namespace core
}  // namespace prominent

#endif  // PROMINENT_CORE_SMOOTH_FIELD_H
