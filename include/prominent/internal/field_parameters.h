// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_INTERNAL_FIELD_PARAMETERS_H
#define PROMINENT_INTERNAL_FIELD_PARAMETERS_H

// The unpacking of the field chain's named parameters into the core's settings structs, written once for
// every generic function that takes them (the field's stages, the whole chain, and the enhancement, which
// forwards them to the chain). Each default is the settings struct's own member initialiser.

#include <prominent/core/field_types.h>
#include <prominent/internal/mesh_copy.h>
#include <prominent/internal/named_parameter_tools.h>
#include <prominent/parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <functional>
#include <type_traits>

namespace CGAL {
class Eigen_svd;
}  // namespace CGAL

namespace prominent {
class Normal_equations_svd_traits;

namespace internal {

/// returns the `Jet_solver` of the `SvdTraits` type given as `svd_traits`.
template <typename SvdTraits>
constexpr Jet_solver jet_solver_of() {
  static_assert(
      std::is_same_v<SvdTraits, Normal_equations_svd_traits> || std::is_same_v<SvdTraits, CGAL::Eigen_svd>,
      "svd_traits: the compiled jet fitting takes prominent::Normal_equations_svd_traits or "
      "CGAL::Eigen_svd");
  return std::is_same_v<SvdTraits, CGAL::Eigen_svd> ? Jet_solver::cgal_svd : Jet_solver::normal_equations;
}

/// returns `settings` with `number_of_threads` and `progress_callback` of `np`, when given.
template <typename Settings, typename NamedParameters>
Settings with_execution_parameters(Settings settings, const NamedParameters& np) {
  override_from(np, internal_np::number_of_threads, settings.threads);
  override_from(np, internal_np::progress_callback, settings.progress);
  return settings;
}

/// the settings of `estimate_differential_quantities` given by `np`.
template <typename NamedParameters>
Differential_quantities_settings differential_quantities_settings_from(const NamedParameters& np) {
  Differential_quantities_settings settings;
  override_from(np, internal_np::neighborhood_rings, settings.rings);
  override_from(np, internal_np::neighborhood_radius, settings.radius);
  override_from(np, internal_np::jet_degree, settings.degree);
  using Svd_traits =
      typename CGAL::internal_np::Lookup_named_param_def<internal_np::svd_traits_t, NamedParameters,
                                                         Normal_equations_svd_traits>::type;
  settings.solver = jet_solver_of<Svd_traits>();
  return with_execution_parameters(settings, np);
}

/// the settings of `compute_base_normals` given by `np`.
template <typename NamedParameters>
Base_normals_settings base_normals_settings_from(const NamedParameters& np) {
  Base_normals_settings settings;
  override_from(np, internal_np::base_scale, settings.base_scale);
  return with_execution_parameters(settings, np);
}

/// the settings of `compute_relief_directions` given by `np`.
template <typename NamedParameters>
Relief_directions_settings relief_directions_settings_from(const NamedParameters& np) {
  Relief_directions_settings settings;
  override_from(np, internal_np::fit_radius, settings.fit_radius);
  return with_execution_parameters(settings, np);
}

/// `defaults` overridden by the smooth field's parameters given in `np`.
template <typename NamedParameters>
Smooth_field_settings smooth_field_settings_from(const NamedParameters& np, Smooth_field_settings defaults) {
  Smooth_field_settings settings = defaults;
  override_from(np, internal_np::field_representation, settings.representation);
  override_from(np, internal_np::field_solver, settings.solver);
  override_from(np, internal_np::constraint_weight, settings.constraint_weight);
  override_from(np, internal_np::solver_tolerance, settings.tolerance);
  override_from(np, CGAL::internal_np::number_of_iterations, settings.maximal_iterations);
  return settings;
}

/// the settings of the whole field chain (`compute_prominent_field`) given by `np`.
template <typename NamedParameters>
Field_settings field_settings_from(const NamedParameters& np) {
  Field_settings settings = with_execution_parameters(Field_settings{}, np);
  settings.jets = differential_quantities_settings_from(np);
  // an explicit neighbourhood wins over the one the scan's noise would choose
  settings.is_scale_adaptive = !has_parameter<NamedParameters, internal_np::neighborhood_rings_t>() &&
                               !has_parameter<NamedParameters, internal_np::neighborhood_radius_t>();
  override_from(np, internal_np::adaptive_scale, settings.is_scale_adaptive);
  override_from(np, internal_np::scale_agreement_threshold, settings.scale_agreement_threshold);
  settings.base_scale = base_normals_settings_from(np).base_scale;
  settings.fit_radius = relief_directions_settings_from(np).fit_radius;
  override_from(np, internal_np::curvature_threshold, settings.curvature_threshold);
  override_from(np, internal_np::residual_threshold, settings.residual_threshold);
  override_from(np, internal_np::strength_threshold, settings.strength_threshold);
  override_from(np, internal_np::strength_noise_factor, settings.strength_noise_factor);
  override_from(np, internal_np::bend_threshold, settings.bend_threshold);
  override_from(np, internal_np::bend_noise_factor, settings.bend_noise_factor);
  override_from(np, internal_np::literal_edge_threshold, settings.literal_edge_threshold);
  settings.smooth = smooth_field_settings_from(np, settings.smooth);
  return settings;
}

/// writes `values` to the output map given under `Tag` in `np`, if any (scalars or vectors).
template <typename Tag, typename NamedParameters, typename TriangleMesh, typename Value>
void write_if_given(const NamedParameters& np, const Mesh_copy<TriangleMesh>& copy,
                    const std::vector<Value>& values) {
  if constexpr (has_parameter<NamedParameters, Tag>()) {
    if constexpr (std::is_same_v<Value, Eigen::Vector3d>)
      write_vectors(copy, values, parameters::get_parameter(np, Tag{}));
    else
      write_scalars(copy, values, parameters::get_parameter(np, Tag{}));
  }
}

/// returns the vectors of the input map given under `Tag` in `np`, or none when it is not given.
template <typename Tag, typename NamedParameters, typename TriangleMesh>
std::vector<Eigen::Vector3d> read_if_given(const NamedParameters& np, const Mesh_copy<TriangleMesh>& copy) {
  if constexpr (has_parameter<NamedParameters, Tag>())
    return read_vectors(copy, parameters::get_parameter(np, Tag{}));
  else
    return {};
}

}  // namespace internal
}  // namespace prominent

#endif  // PROMINENT_INTERNAL_FIELD_PARAMETERS_H
