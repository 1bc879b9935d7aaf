// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_ENHANCE_RELIEF_H
#define PROMINENT_ENHANCE_RELIEF_H

#include <prominent/core/enhancement.h>
#include <prominent/internal/field_parameters.h>
#include <prominent/internal/mesh_copy.h>
#include <prominent/internal/named_parameter_tools.h>
#include <prominent/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <cstdint>
#include <vector>

namespace prominent {

namespace internal {

/// returns the settings of `enhance_relief` given in `np`, the others at their defaults.
template <typename NamedParameters>
Enhance_settings enhance_settings(const NamedParameters& np) {
  Enhance_settings s;
  s.field = field_settings_from(np);
  // the enhancement's field keeps the fixed scale unless asked (see `Enhance_settings::field`)
  if constexpr (!has_parameter<NamedParameters, internal_np::adaptive_scale_t>())
    s.field.is_scale_adaptive = false;
  // the chain keeps its solver's own iteration limit: `number_of_iterations` is not the enhancement's
  s.field.smooth.maximal_iterations = Field_settings{}.smooth.maximal_iterations;
  internal::override_from(np, internal_np::filter_kind, s.filter_kind);
  internal::override_from(np, internal_np::filter_scale, s.filter_scale);
  internal::override_from(np, internal_np::filter_neighborhood, s.filter_neighborhood);
  internal::override_from(np, internal_np::bilateral_iterations, s.bilateral_iterations);
  internal::override_from(np, internal_np::inflation_factor, s.inflation_factor);
  internal::override_from(np, internal_np::pre_smoothing_iterations, s.pre_smoothing_iterations);
  internal::override_from(np, internal_np::flow_iterations, s.flow_iterations);
  internal::override_from(np, internal_np::flow_step, s.flow_step);
  internal::override_from(np, internal_np::flow_step_cap, s.flow_step_cap);
  internal::override_from(np, internal_np::height_range_radius, s.height_range_radius);
  internal::override_from(np, internal_np::do_safety_check, s.do_safety_check);
  internal::override_from(np, internal_np::normal_iterations, s.normal_iterations);
  internal::override_from(np, internal_np::vertex_iterations, s.vertex_iterations);
  internal::override_from(np, internal_np::normal_scale, s.normal_scale);
  internal::override_from(np, internal_np::normal_range_sigma, s.normal_range_sigma);
  internal::override_from(np, internal_np::normal_range_factor, s.normal_range_factor);
  internal::override_from(np, internal_np::normal_along_factor, s.normal_along_factor);
  internal::override_from(np, internal_np::normal_unguided_spread_factor, s.normal_unguided_spread_factor);
  internal::override_from(np, internal_np::normal_discrepancy, s.normal_discrepancy);
  internal::override_from(np, internal_np::outlier_threshold, s.outlier_threshold);
  internal::override_from(np, internal_np::plane_flatness, s.plane_flatness);
  internal::override_from(np, internal_np::tangential_iterations, s.tangential_iterations);
  internal::override_from(np, internal_np::flow_on_features_only, s.is_flow_on_features_only);
  internal::override_from(np, internal_np::number_of_threads, s.threads);
  return s;
}

/// returns the optional inputs of `enhance_relief` given in `np`, in the order of `copy`.
template <typename TriangleMesh, typename NamedParameters>
Enhancement_inputs enhancement_inputs(const Mesh_copy<TriangleMesh>& copy, const NamedParameters& np) {
  using parameters::get_parameter;
  Enhancement_inputs inputs;
  if constexpr (has_parameter<NamedParameters, internal_np::prominent_direction_map_t>())
    inputs.prominent_directions = read_vectors(copy, get_parameter(np, internal_np::prominent_direction_map));
  if constexpr (has_parameter<NamedParameters, internal_np::base_normal_map_t>())
    inputs.base_normals = read_vectors(copy, get_parameter(np, internal_np::base_normal_map));
  if constexpr (has_parameter<NamedParameters, internal_np::beta_map_t>())
    inputs.betas = read_scalars<double>(copy, get_parameter(np, internal_np::beta_map));
  if constexpr (has_parameter<NamedParameters, CGAL::internal_np::vertex_is_constrained_t>()) {
    const auto map = get_parameter(np, CGAL::internal_np::vertex_is_constrained);
    inputs.is_constrained.resize(copy.size());
    for (std::size_t i = 0; i < copy.size(); ++i)
      inputs.is_constrained[i] = get(map, copy.vertices[i]) ? 1 : 0;
  }
  return inputs;
}

}  // namespace internal

/// enhances the relief of `tmesh` (paper §4, doc/method.md §8): computes the prominent field once on a copy
/// pre-smoothed by the prominent filter without its field term, relaxes the sampling along the surface,
/// then (step 1) by default filters the face normals with a bilateral filter steered by the field and fits
/// the vertices to them, until the surface lies one estimated noise deviation from the input. When asked
/// (`flow_iterations(default_flow_iterations)`), step 2 steepens the result with the inverse-curvature flow
/// in the prominent direction and its stopping rule (restricted to the vertices where a given `beta_map` is
/// 1). The parameters choose the steps: `bilateral_iterations(0)` skips step 1,
/// `filter_kind(Bilateral_filter_kind::prominent)` is the paper's prominent bilateral filter (Eq. 7-8) with
/// its inflating passes (`inflation_factor(0)`: the paper's filter as published),
/// `filter_kind(Bilateral_filter_kind::fleishman)` the filter of Fleishman et al. (2003), the same without
/// the field term. Positions are written through the vertex point map; vertex order and connectivity never
/// change. A move that would fold faces over or make faces intersect (CGAL's exact predicates), more than it
/// unfolds and separates around its vertex, is held back and counted: on a mesh without folds or
/// self-intersections, none is created. \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \param np accepts `vertex_point_map` (read and written), `geom_traits`, `filter_kind`, `filter_scale`,
/// `filter_neighborhood`,
///        `inflation_factor`, `bilateral_iterations`, `flow_iterations`, `pre_smoothing_iterations`,
///        `flow_step`, `flow_step_cap`, `height_range_radius`, `vertex_is_constrained_map`,
///        `prominent_direction_map`, `base_normal_map` and `beta_map` (inputs; else computed by the field
///        chain), `do_safety_check`, `number_of_threads`, with `filter_kind(Bilateral_filter_kind::normals)`
///        `normal_iterations`, `vertex_iterations`, `normal_scale`, `normal_range_sigma`,
///        `normal_range_factor`, `normal_along_factor`, `normal_unguided_spread_factor` and
///        `normal_discrepancy`, `flow_on_features_only` (see `Enhance_settings`), and the parameters of
///        `compute_prominent_field`
/// \pre the resolved `filter_scale` is positive and `inflation_factor` is not negative
/// \return an `Enhancement_result`: what the field, the filter and the flow did
template <typename TriangleMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Enhancement_result enhance_relief(TriangleMesh& tmesh,
                                  const NamedParameters& np = CGAL::parameters::default_values()) {
  const auto vpm =
      parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_property_map(CGAL::vertex_point, tmesh));
  auto copy = internal::copy_mesh(tmesh, vpm);
  const std::vector<Eigen::Vector3d> original = copy.mesh.points;
  const Enhancement_result result =
      core::enhance_relief(copy.mesh, internal::enhance_settings(np), internal::enhancement_inputs(copy, np));
  internal::write_points(copy, original, copy.mesh.points, vpm);
  return result;
}

}  // namespace prominent

#endif  // PROMINENT_ENHANCE_RELIEF_H
