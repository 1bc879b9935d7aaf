// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_FIELD_TYPES_H
#define PROMINENT_CORE_FIELD_TYPES_H

// The value types of the prominent field chain (doc/method.md §1-7), in one light header shared by the core's
// function headers (core/differential_quantities.h ... core/prominent_field.h), the unpacking of the generic
// headers' named parameters (internal/field_parameters.h), the enhancement and the coloring: per stage its
// settings (the one definition of each parameter's default and meaning), its result, its per-vertex values.

#include <prominent/length.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace prominent {

// ---- differential quantities ----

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

// ---- base normals ----

/// Settings of `compute_base_normals`.
struct Base_normals_settings {
  /// the Gaussian scale sigma_b (faces are gathered by connectivity within 2 sigma_b). It must exceed the
  /// width of the relief's features (a few edges on a scanned relief) so that a feature does not tilt its
  /// own base, and stay below the base's radius of curvature (doc/method.md §3). 8 l: the field benchmark's
  /// sweep (benchmark/RESULTS-field.md) improves from 6 l to 8 l on every family at noise 0.3 l and
  /// flattens beyond (10-16 l gain < 0.3 degrees in median).
  Length base_scale = edge_lengths(8);
  /// number of threads; 0 lets TBB choose, 1 runs sequentially. Results do not depend on it.
  int threads = 0;
  /// optional, called with the fraction done from the calling thread between blocks of work.
  std::function<void(double)> progress;
};

/// What `compute_base_normals` did.
struct Base_normals_result {
  std::size_t number_of_vertices = 0;
  /// vertices whose weighted face normals have no area or cancel out: they get their area-weighted vertex
  /// normal instead (the zero vector for a vertex without faces)
  std::size_t number_of_degenerate = 0;
  double median_edge_length = 0;  ///< l, the mesh scale
  double base_scale = 0;          ///< resolved sigma_b, mesh units
  /// faces averaged per vertex (~ (2 sigma_b / l)^2 * 7), the cost driver when the faces are summed one
  /// by one
  double mean_faces_per_vertex = 0;
  /// whether the faces were summed by patches (large meshes at a large sigma_b) rather than one by one
  bool is_summed_by_patches = false;
  std::size_t number_of_patches = 0;   ///< the patches the faces were summed in (0 when one by one)
  double mean_patches_per_vertex = 0;  ///< patches summed per vertex, the cost driver of the patch sums
};

// ---- relief directions ----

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

/// The per-vertex outputs of `core::compute_relief_directions`, one entry per vertex.
struct Relief_direction_values {
  std::vector<Eigen::Vector3d> directions;  ///< g, unit, oriented uphill
  std::vector<double> residuals;            ///< relative step residual eps_r in [0, 1]
  /// the paper's absolute step residual, a curvature (mesh units^-1, infinite where the fit failed)
  std::vector<double> absolute_residuals;
  std::vector<double> strengths;  ///< the fitted step's height variation over [-R, R] (mesh units)
  /// the fitted step's bend (mesh units): the largest distance of its profile from the straight line
  /// between its ends over [-R, R]; 0 on a plane however steep, about a fifth of the height on a step
  std::vector<double> bends;
  std::vector<double> curvatures;  ///< kappa(g) of the height image fit (mesh units^-1, convex-positive)
};

// ---- smooth field ----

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

// ---- prominent field ----

/// Settings of the whole chain (`compute_prominent_field`). The defaults of the feature tests (doc/method.md
/// §6) were chosen with benchmark/RESULTS.md's field sweep.
struct Field_settings {
  /// the jets (its `threads` and `progress` are not used: the chain's are)
  Differential_quantities_settings jets;
  /// true: the jets' neighbourhood follows the scan's noise (`core::estimate_scan`): the radius of
  /// `noise_adapted_scales(noise)` where the noise asks for one, `jets.rings` otherwise (doc/method.md §13);
  /// ignored when `jets.radius` is set. The named parameters
  /// `neighborhood_rings` and `neighborhood_radius`, and the CLI's --rings and --radius, turn it off.
  bool is_scale_adaptive = true;
  /// with `is_scale_adaptive` and a jet radius chosen by the noise: the least agreement between the relief
  /// seen along the field at that radius and at 2 rings (`Prominent_field_result::scale_agreement`) at
  /// which the radius stands; below it the relief is finer than the radius (ridges and valleys narrower
  /// than the jets), and the curvatures come from 2-ring jets, along the field of the radius (doc/method.md
  /// §13). Two estimates of the same relief agree at about 1 or more (their shared noise lifts the
  /// corrected correlation above 1). 1.1 is the middle of the plateau of thresholds (1.02-1.2) over which the
  /// prominent coloring's mean score on the validation families' tuning seed gains 0.013-0.015; there the
  /// ridges and valleys agree at 0.84-1.06, the steps at 1.00 and more (benchmark/RESULTS-coloring.md,
  /// "Relief finer than the noise's scale"). 0: no test.
  double scale_agreement_threshold = 1.1;
  /// sigma_b of the base normals, see `Base_normals_settings::base_scale`
  Length base_scale = Base_normals_settings{}.base_scale;
  /// R of the height image and step-edge fit, see `Relief_directions_settings::fit_radius`
  Length fit_radius = Relief_directions_settings{}.fit_radius;
  /// c_kappa of Eq. 2 and 4: principal curvatures below c_kappa / l count as flat. The paper's 3, chosen
  /// on reliefs with ridges and valleys (doc/method.md §6, benchmark/RESULTS-field.md §11): there the step
  /// fit's direction is better than the principal one, and the step test finds the crests anyway.
  double curvature_threshold = 3.0;
  /// the step-edge test of Eq. 4 passes below this relative residual eps_r in [0, 1] ...
  double residual_threshold = 0.5;
  /// ... and above this step strength (the height variation of the fitted step)
  Length strength_threshold = edge_lengths(1);
  /// ... and above `strength_noise_factor` times the scan's estimated noise (`core::estimate_scan`, the
  /// noise's standard deviation), whichever is larger: on pure noise the fitted step's strength reaches
  /// ~4 sigma at its 99th percentile; 3 halves the false alarms at noise 0.5 l at no cost to the field
  /// (doc/method.md §6, benchmark/RESULTS-field.md §10). 0: no noise share.
  double strength_noise_factor = 3;
  /// ... and a bend of the fitted step (its profile's largest distance from the straight line between its
  /// ends, `Relief_direction_values::bends`) above the larger of this and `bend_noise_factor` times the
  /// scan's estimated noise (`core::estimate_scan`): a plane tilted over the base is fitted exactly by a
  /// "step" of any height, and without this test every slope of a high relief passed (doc/method.md §6).
  /// Zero (both): no bend test.
  Length bend_threshold = edge_lengths(0);
  double bend_noise_factor = 0;
  /// theta > 0: the paper's literal step test of Eq. 4 instead of the two above, eps_r < theta / l with
  /// eps_r the absolute residual of the step fit and no strength test; 0: off. theta is a pure number and
  /// l a length, so eps_r is a curvature (mesh units^-1) and the test gives the same answer on a scaled
  /// copy of the mesh: eps_r = sqrt(12 int_disk (I - E)^2 / (pi R^6)), the curvature of the umbilic cap
  /// with the residual's energy over the fit disk (0 on a perfect step and on a plane, kappa / sqrt(6) on a
  /// sphere of curvature kappa; doc/method.md §5-6). Flat vertices pass it: the paper's test has no
  /// strength threshold.
  double literal_edge_threshold = 0;
  /// the smooth field solve. The chain's constraint weight is 0.1: soft constraints (doc/method.md §7) let
  /// the smoothness term average the noise of r along features (`compute_smooth_field` alone defaults to 0,
  /// hard constraints).
  Smooth_field_settings smooth = Smooth_field_settings::with_constraint_weight(0.1);
  /// number of threads of every stage; 0 lets TBB choose, 1 runs sequentially. Results do not depend on it.
  int threads = 0;
  /// optional, called with the fraction done of the whole chain, from the calling thread.
  std::function<void(double)> progress;
};

/// returns the default settings of the chain at the fixed scale (`is_scale_adaptive` false).
inline Field_settings fixed_scale_field_settings() {
  Field_settings settings;
  settings.is_scale_adaptive = false;
  return settings;
}

/// What `compute_prominent_field` did.
struct Prominent_field_result {
  bool is_solved = false;  ///< the field solve succeeded
  /// the scan's noise (`Scan_estimates::noise`, in l) when the scale was adaptive or the bend test asked for
  /// it, else -1
  double estimated_noise = -1;
  /// the factor the noise's anisotropy multiplied that estimate by (`Scan_estimates::noise_anisotropy`
  /// where `is_noise_anisotropic`; 1: none)
  double noise_anisotropy = 1;
  /// the jets' radius the noise chose, in l; 0 when the jets used their rings (or a given radius)
  double adaptive_jet_radius = 0;
  /// the along-field smoothing of the prominent coloring the noise asks for, in l (0: none); the chain
  /// does not apply it (`smooth_along_field` does), it reports it
  double adaptive_smoothing = 0;
  /// with a jet radius chosen by the noise: the Pearson correlation over the vertices of kappa(s) along the
  /// field from the jets of that radius and from 2-ring jets, each averaged along the field with the
  /// `adaptive_smoothing`, the noise's share taken out of both variances (the squared robust deviation over
  /// the vertices, most of which are flat: Spearman's correction for attenuation); -1 when not measured.
  /// Noise shared by the two estimates lifts it above 1 where they see the same relief.
  double scale_agreement = -1;
  /// the scale test failed (`scale_agreement` below `Field_settings::scale_agreement_threshold`): the
  /// jets (`Field_values::differential_quantities`) and the prominent curvatures are of 2 rings, the field
  /// of `adaptive_jet_radius`
  bool is_fine_relief = false;
  Differential_quantities_result differential_quantities;
  Base_normals_result base_normals;
  Relief_directions_result relief_directions;
  Smooth_field_result field;
  double median_edge_length = 0;   ///< l
  double curvature_threshold = 0;  ///< resolved c_kappa / l (mesh units^-1)
  double strength_threshold = 0;   ///< resolved: the larger of the setting and the noise's share, mesh units
  double bend_threshold = 0;       ///< resolved: the larger of the setting and the noise's share, mesh units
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
  /// the absolute step residual, a curvature (mesh units^-1; infinite where the fit failed): the eps_r of
  /// the literal test
  std::vector<double> relief_absolute_residuals;
  std::vector<double> relief_strengths;  ///< height variation of the fitted step (mesh units)
  std::vector<double> relief_bends;  ///< bend of the fitted step (mesh units, see Relief_direction_values)
  std::vector<double> relief_curvatures;     ///< kappa(g) of the height image fit; relief edges: its zeros
  std::vector<double> alphas, betas;         ///< Eq. 2 and Eq. 4
  std::vector<double> prominent_curvatures;  ///< kappa(s) = k1 <s, t1>^2 + k2 <s, t2>^2, convex-positive
  Prominent_field_result result;
  /// seconds per stage of the chain, in order: jets, base normals, relief directions, features and field
  /// solve
  std::vector<std::pair<std::string, double>> stage_seconds;
};

}  // namespace prominent

#endif  // PROMINENT_CORE_FIELD_TYPES_H
