// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SURFACE_MESH_COMPUTE_FIELD_H
#define PROMINENT_SURFACE_MESH_COMPUTE_FIELD_H

// `compute_prominent_field` instantiated once for `CGAL::Surface_mesh<Epick::Point_3>` (compiled in
// src/surface_mesh/, target prominent::surface_mesh) so that the CLI does not compile the chain. The
// chain's header is included for its result type and its defaults only; nothing is instantiated here.

#include <prominent/compute_prominent_field.h>
#include <prominent/length.h>
#include <prominent/surface_mesh/estimate_curvature.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace prominent::surface_mesh {

/// Settings of `compute_field`, one per named parameter of `compute_prominent_field`; the defaults are
/// the library's.
struct Field_settings {
  int rings = internal::Differential_quantities_settings{}.rings;      ///< k-ring of the jet fit
  int degree = internal::Differential_quantities_settings{}.degree;    ///< jet degree, 2 to 4
  Length base_scale = internal::default_base_scale();                  ///< sigma_b of the base normals
  Length fit_radius = internal::default_fit_radius();                  ///< R of the height image fit
  double curvature_threshold = internal::default_curvature_threshold;  ///< c_kappa (times 1 / l)
  double residual_threshold = internal::default_residual_threshold;    ///< of the relative eps_r
  Length strength_threshold = edge_lengths(internal::default_strength_threshold_factor);
  double literal_edge_threshold = 0;  ///< the paper's theta on the absolute residual; 0: off
  /// 0: hard (Dirichlet) constraints, > 0 soft; the default is compute_prominent_field's
  double constraint_weight = internal::default_constraint_weight;
  Field_representation representation = Smooth_field_settings{}.representation;
  Field_solver solver = Smooth_field_settings{}.solver;
  int threads = 0;                       ///< 0: TBB's choice
  std::function<void(double)> progress;  ///< optional, called with the fraction done of the whole chain
};

/// What `compute_field` computed, one entry per vertex (index = vertex index), and what the chain did.
struct Field_values {
  std::vector<Differential_quantities<Kernel>> differential_quantities;  ///< normals, k1, k2, t1, t2, b
  std::vector<Kernel::Vector_3> base_normals;
  std::vector<Kernel::Vector_3> relief_directions;  ///< g
  std::vector<double> relief_residuals;             ///< eps_r in [0, 1]
  std::vector<double> relief_strengths;             ///< height variation of the fitted step (mesh units)
  std::vector<double> relief_curvatures;  ///< kappa(g) of the height image fit; relief edges: its zeros
  std::vector<double> alphas, betas;      ///< Eq. 2 and Eq. 4
  std::vector<Kernel::Vector_3> prominent_directions;  ///< unit tangent vectors, a line field
  std::vector<double> prominent_curvatures;            ///< kappa(s), convex-positive
  Prominent_field_result result;
  /// seconds per stage of the chain, in order; empty when the stages could not be told apart
  std::vector<std::pair<std::string, double>> stage_seconds;
};

/// computes the prominent field of `mesh` and every intermediate (METHOD.md §1-5), in vertex order.
/// \pre `mesh` has no garbage (its vertex indices are 0 to n-1) and the resolved lengths are positive
Field_values compute_field(const Mesh& mesh, const Field_settings& settings);

}  // namespace prominent::surface_mesh

#endif  // PROMINENT_SURFACE_MESH_COMPUTE_FIELD_H
