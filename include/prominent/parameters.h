// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_PARAMETERS_H
#define PROMINENT_PARAMETERS_H

// The library's own named parameters, declared once. A chain may start with a prominent tag and be
// continued by CGAL's own tags (`prominent::parameters::jet_degree(3).vertex_point_map(vpm)`), or be a
// plain CGAL chain (`CGAL::parameters::vertex_point_map(vpm)`); every algorithm reads both kinds.
//
// Every length parameter takes a `prominent::Length` (see length.h): `edge_lengths(2.5)` is 2.5 times
// the median edge length `l` of the mesh, `absolute_length(0.1)` is in mesh units; a plain number is
// taken as absolute. (Every algorithm header includes length.h with its settings.)

#include <CGAL/Named_function_parameters.h>

// The list of the named parameters: X(name) for each, with what it is (most are documented at the field
// of the settings struct they set). From it come, for each name, the tag `internal_np::name_t`, the chain
// method `.name(value)` and the function object `parameters::name(value)`.
// clang-format off
#define PROMINENT_NAMED_PARAMETERS(X) \
  /* differential quantities (estimate_differential_quantities.h) */ \
  X(neighborhood_rings) /* see Differential_quantities_settings::rings (core/differential_quantities.h) */ \
  X(neighborhood_radius) /* see Differential_quantities_settings::radius */ \
  X(jet_degree) /* see Differential_quantities_settings::degree */ \
  X(adaptive_scale) /* see Field_settings::is_scale_adaptive; giving neighborhood_rings or neighborhood_radius turns it off */ \
  X(scale_agreement_threshold) /* see Field_settings::scale_agreement_threshold (0: no scale test) */ \
  X(svd_traits) /* `prominent::Normal_equations_svd_traits()` or `CGAL::Eigen_svd()`, see Differential_quantities_settings::solver */ \
  /* execution (every algorithm) */ \
  X(number_of_threads) /* number of threads; 0 (default) lets TBB choose, 1 runs sequentially. Results do not depend on it. */ \
  X(progress_callback) /* a callable `void(double fraction_done)` invoked from the calling thread between blocks of work. */ \
  /* prominent field (compute_prominent_field.h and its parts) */ \
  /* field block: base normals and relief directions (compute_base_normals.h, compute_relief_directions.h) */ \
  X(base_scale) /* see Base_normals_settings::base_scale (core/base_normals.h) */ \
  X(base_normal_map) /* input: a readable vertex property map of base normals (`Vector_3`, oriented like the surface normals); computed with `compute_base_normals` when absent. */ \
  X(fit_radius) /* see Relief_directions_settings::fit_radius (core/relief_directions.h) */ \
  X(relief_residual_map) /* output: a writable vertex property map receiving the relative step-edge residual eps_r in [0, 1] (`FT`; 0 for a perfect step, 1 where there is no relief or the fit failed). */ \
  X(relief_absolute_residual_map) /* output: a writable vertex property map receiving the paper's absolute step-edge residual (`FT`, a curvature in mesh units^-1: 0 for a perfect step or a plane, 1/sqrt(6) of the curvature on a sphere, infinite where the fit failed), the eps_r compared with theta / l by `literal_edge_threshold`. */ \
  X(relief_strength_map) /* output: a writable vertex property map receiving the step strength (`FT`, mesh units): the height variation of the best step profile across the disk of radius R; 0 where the fit failed. */ \
  X(relief_bend_map) /* output: a writable vertex property map receiving the step's bend (`FT`, mesh units): the largest distance of the best step profile from the line between its ends over [-R, R]; 0 on a plane. */ \
  X(relief_curvature_map) /* output: a writable vertex property map receiving the normal curvature kappa(g) of the fitted height image in the relief direction (`FT`, convex-positive); relief edges are its zero crossings. */ \
  /* field block: the smooth field (compute_smooth_field.h) */ \
  X(field_representation) /* see Smooth_field_settings::representation (core/smooth_field.h) */ \
  X(field_solver) /* see Smooth_field_settings::solver */ \
  X(constraint_weight) /* see Smooth_field_settings::constraint_weight (the chain's default: Field_settings::smooth) */ \
  X(solver_tolerance) /* see Smooth_field_settings::tolerance; the iteration limit is CGAL's `number_of_iterations` (Smooth_field_settings::maximal_iterations) */ \
  /* field block: the whole chain (compute_prominent_field.h); every map given to the chain is an output */ \
  X(differential_quantities_map) /* output: `Differential_quantities<Kernel>` per vertex (estimate_differential_quantities.h). */ \
  X(relief_direction_map) /* output: the relief direction g per vertex (`Vector_3`, compute_relief_directions.h). */ \
  X(alpha_map) /* output: alpha of Eq. 2 per vertex (`FT`). */ \
  X(beta_map) /* output: beta of Eq. 4 per vertex (`FT`, 0 or 1). */ \
  X(feature_direction_map) /* output: the prominent direction on features r of Eq. 2 per vertex (`Vector_3`, unit). */ \
  X(prominent_curvature_map) /* output: the normal curvature along the prominent direction, k1<s,t1>^2 + k2<s,t2>^2 (`FT`). */ \
  X(curvature_threshold) /* see Field_settings::curvature_threshold (core/prominent_field.h) */ \
  X(residual_threshold) /* see Field_settings::residual_threshold */ \
  X(strength_threshold) /* see Field_settings::strength_threshold */ \
  X(strength_noise_factor) /* see Field_settings::strength_noise_factor */ \
  X(bend_threshold) /* see Field_settings::bend_threshold */ \
  X(bend_noise_factor) /* see Field_settings::bend_noise_factor */ \
  X(literal_edge_threshold) /* see Field_settings::literal_edge_threshold */ \
  /* enhancement block (enhance_relief.h; each documented at its field of `Enhance_settings`) */ \
  X(filter_kind) /* see `Enhance_settings::filter_kind` */ \
  X(filter_scale) /* see `Enhance_settings::filter_scale` */ \
  X(filter_neighborhood) /* see `Enhance_settings::filter_neighborhood` */ \
  X(inflation_factor) /* see `Enhance_settings::inflation_factor` */ \
  X(prominent_direction_map) /* input: a readable vertex map of prominent directions (`Vector_3`, a line field), e.g. from `compute_prominent_field`; see `Enhancement_inputs::prominent_directions` */ \
  X(flow_step) /* see `Enhance_settings::flow_step` */ \
  X(flow_step_cap) /* see `Enhance_settings::flow_step_cap` */ \
  X(height_range_radius) /* see `Enhance_settings::height_range_radius` */ \
  X(bilateral_iterations) /* see `Enhance_settings::bilateral_iterations` */ \
  X(flow_iterations) /* see `Enhance_settings::flow_iterations` */ \
  X(pre_smoothing_iterations) /* see `Enhance_settings::pre_smoothing_iterations` */ \
  X(do_safety_check) /* see `Enhance_settings::do_safety_check` */ \
  X(normal_iterations) /* see `Enhance_settings::normal_iterations` */ \
  X(vertex_iterations) /* see `Enhance_settings::vertex_iterations` */ \
  X(normal_scale) /* see `Enhance_settings::normal_scale` */ \
  X(normal_range_sigma) /* see `Enhance_settings::normal_range_sigma` */ \
  X(normal_range_factor) /* see `Enhance_settings::normal_range_factor` */ \
  X(normal_unguided_spread_factor) /* see `Enhance_settings::normal_unguided_spread_factor` */ \
  X(normal_along_factor) /* see `Enhance_settings::normal_along_factor` */ \
  X(normal_discrepancy) /* see `Enhance_settings::normal_discrepancy` */ \
  X(outlier_threshold) /* see `Enhance_settings::outlier_threshold` */ \
  X(plane_flatness) /* see `Enhance_settings::plane_flatness` */ \
  X(flow_on_features_only) /* see `Enhance_settings::is_flow_on_features_only` */ \
  X(tangential_iterations) /* see `Enhance_settings::tangential_iterations` */ \
  /* coloring and curves block (compute_coloring.h, smooth_along_field.h, extract_curves.h) */ \
  X(color_mapping) /* see `Color_mapping` (core/coloring.h): the mapping `compute_coloring` uses as is (for a batch) */ \
  X(color_transfer) /* see `Coloring_settings::transfer` */ \
  X(arctan_lambda) /* see `Coloring_settings::lambda` */ \
  X(colormap) /* see `Coloring_settings::colormap` */ \
  X(sigma_along) /* see `Along_field_settings::sigma_along` */ \
  X(sigma_across) /* see `Along_field_settings::sigma_across` */ \
  X(curve_type) /* see `Curves_settings::type` */ \
  X(curve_strength_threshold) /* see `Curves_settings::strength_threshold` */ \
  X(minimal_curve_segments) /* see `Curves_settings::minimal_segments` */ \
  /* relief visualizations block (compute_relief_visualization.h; each documented at its field of `Relief_visualization_settings`) */ \
  X(visualization_method) /* see `Relief_visualization_settings::method` */ \
  X(detail_scale) /* see `Relief_visualization_settings::detail_scale` */ \
  X(visualization_scale) /* see `Relief_visualization_settings::scale` */ \
  X(msii_radii) /* see `Relief_visualization_settings::msii_radii` */ \
  X(occlusion_directions) /* see `Relief_visualization_settings::occlusion_directions` */ \
  X(exaggerated_scales) /* see `Relief_visualization_settings::exaggerated_scales` */ \
  X(exaggeration) /* see `Relief_visualization_settings::exaggeration` */ \
  X(radiance_enhancement) /* see `Relief_visualization_settings::radiance_enhancement` */ \
  X(radiance_alpha) /* see `Relief_visualization_settings::radiance_alpha` */ \
  X(light_direction) /* see `Relief_visualization_settings::light_direction` (a kernel's `Vector_3`) */ \
  /* end of the list */
// clang-format on

namespace prominent {
namespace internal_np {

#define PROMINENT_NAMED_PARAMETER_TAG(name) enum name##_t{name};
PROMINENT_NAMED_PARAMETERS(PROMINENT_NAMED_PARAMETER_TAG)
#undef PROMINENT_NAMED_PARAMETER_TAG

}  // namespace internal_np

/// A named-parameter chain that starts with a prominent tag; CGAL's own tags continue it.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base> {
  using Cgal_base = CGAL::Named_function_parameters<T, Tag, Base>;
  using self = Named_parameters<T, Tag, Base>;
  using Cgal_base::Cgal_base;

  template <typename NewTag, typename K>
  Named_parameters<K, NewTag, self> add(const K& k) const {
    return Named_parameters<K, NewTag, self>(k, *this);
  }

#define PROMINENT_NAMED_PARAMETER_METHOD(name) \
  template <typename K>                        \
  auto name(const K& k) const {                \
    return add<internal_np::name##_t>(k);      \
  }
  PROMINENT_NAMED_PARAMETERS(PROMINENT_NAMED_PARAMETER_METHOD)
#undef PROMINENT_NAMED_PARAMETER_METHOD
};

namespace internal {
/// the function object behind each `prominent::parameters::X(value)`.
template <typename Tag>
struct Parameter_name {
  template <typename K>
  Named_parameters<K, Tag> operator()(const K& k) const {
    return Named_parameters<K, Tag>(k);
  }
};
}  // namespace internal

namespace parameters {
using CGAL::parameters::choose_parameter;
using CGAL::parameters::default_values;
using CGAL::parameters::get_parameter;

#define PROMINENT_NAMED_PARAMETER_OBJECT(name) \
  inline constexpr internal::Parameter_name<internal_np::name##_t> name{};
PROMINENT_NAMED_PARAMETERS(PROMINENT_NAMED_PARAMETER_OBJECT)
#undef PROMINENT_NAMED_PARAMETER_OBJECT

}  // namespace parameters

}  // namespace prominent

#endif  // PROMINENT_PARAMETERS_H
