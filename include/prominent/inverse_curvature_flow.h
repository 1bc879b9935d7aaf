// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_INVERSE_CURVATURE_FLOW_H
#define PROMINENT_INVERSE_CURVATURE_FLOW_H

#include <prominent/compute_base_normals.h>
#include <prominent/enhancement_results.h>
#include <prominent/prominent_bilateral_filter.h>

#include <cstdint>
#include <vector>

namespace prominent {

namespace internal {

/// tau in units of l^2, the step cap and the radius of the height ranges in units of l, and the iteration
/// limit, chosen with the synthetic sweep of benchmark/RESULTS-enhance.md (noise 0.3 l, plain and eroded
/// reliefs). With kappa(s) averaged along the features, tau = 0.08 l^2 over 5 iterations brings eroded
/// reliefs 0.004-0.006 l closer to the sharp original than no flow; 0.2 l^2 sharpens already sharp steps
/// past their true profile (+1.5 degrees of mean normal error on the plain reliefs).
constexpr double default_flow_step_factor = 0.08;
constexpr double default_flow_step_cap_factor = 0.1;
constexpr double default_height_range_radius_factor = 3;
/// (`automatic_iterations` runs it until the stopping rule ends it)
constexpr int default_flow_iterations = 5;

inline Length default_flow_step() {
  return edge_lengths(default_flow_step_factor);
}
inline Length default_flow_step_cap() {
  return edge_lengths(default_flow_step_cap_factor);
}
inline Length default_height_range_radius() {
  return edge_lengths(default_height_range_radius_factor);
}

/// The resolved parameters of the flow.
struct Flow_settings {
  int iterations = default_flow_iterations;
  double tau = 0, cap = 0, radius = 0;  ///< mesh units (tau: units^2)
};

/// reads the flow's parameters from `np`, resolving lengths against `l`; `iterations_tag` names the
/// iteration limit (CGAL's `number_of_iterations` alone, `flow_iterations` in `enhance_relief`).
template <typename IterationsTag, typename NamedParameters>
Flow_settings flow_settings(const NamedParameters& np, IterationsTag iterations_tag, double l) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Flow_settings settings;
  settings.iterations = choose_parameter(get_parameter(np, iterations_tag), default_flow_iterations);
  // tau kappa is a length: tau = flow_step * l, so that edge_lengths(f) is f l^2
  settings.tau =
      Length(choose_parameter(get_parameter(np, internal_np::flow_step), default_flow_step())).resolve(l) * l;
  settings.cap =
      Length(choose_parameter(get_parameter(np, internal_np::flow_step_cap), default_flow_step_cap()))
          .resolve(l);
  settings.radius = Length(choose_parameter(get_parameter(np, internal_np::height_range_radius),
                                            default_height_range_radius()))
                        .resolve(l);
  return settings;
}

}  // namespace internal

/// steepens the relief of `tmesh` by the inverse-curvature flow in the prominent direction (METHOD.md §6
/// step 2): each iteration moves every vertex (only those where a given `beta_map` is 1, if one is given)
/// with normal speed tau kappa(s), capped, where kappa(s) is
/// the normal curvature along the prominent direction s (convex-positive: convex parts rise, concave parts
/// sink, so the slope between a ridge and a valley grows). Stopping rule (paper Fig. 11): a vertex whose
/// height over its base normal would leave the range of heights its neighbourhood had before the flow is
/// clamped to the bound and frozen. The flow stops when every free vertex is frozen, when the largest step
/// is negligible, or at the iteration limit. Normals and kappa(s) are recomputed each iteration; s and the
/// base normals stay fixed. A move that would flip a face or create a self-intersection (CGAL's exact
/// predicates) is not made and the vertex is counted. Connectivity never changes.
/// \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \param np accepts `vertex_point_map` (read and written), `geom_traits`, `number_of_iterations`
///        (default `automatic_iterations`), `flow_step`, `flow_step_cap`, `height_range_radius`,
///        `vertex_is_constrained_map`, `prominent_direction_map`, `base_normal_map` and `beta_map` (inputs;
///        else the field of the mesh with the parameters of `compute_prominent_field`), `do_safety_check`,
///        `number_of_threads`
/// \return a `Curvature_flow_result`: iterations, why it stopped, frozen and held-back counts
template <typename TriangleMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Curvature_flow_result inverse_curvature_flow(TriangleMesh& tmesh,
                                             const NamedParameters& np = CGAL::parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Geom_traits = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, tmesh));
  const int threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), 0);
  const bool is_safe = choose_parameter(get_parameter(np, internal_np::do_safety_check), true);
  auto flat =
      internal::make_flat_mesh(tmesh, vpm, get(CGAL::dynamic_vertex_property_t<internal::Index>(), tmesh));
  const std::vector<Eigen::Vector3d> original = flat.points;
  const double l = internal::median_edge_length(tmesh, vpm);
  const internal::Flow_settings settings =
      internal::flow_settings(np, CGAL::internal_np::number_of_iterations, l);
  const std::vector<std::uint8_t> is_constrained = internal::constrained_flags(flat, np);

  std::vector<Eigen::Vector3d> directions, base_normals;
  std::vector<double> betas;
  if constexpr (internal::has_parameter<NamedParameters, internal_np::beta_map_t>())
    betas = internal::read_scalars(flat, get_parameter(np, internal_np::beta_map));
  constexpr bool has_directions =
      internal::has_parameter<NamedParameters, internal_np::prominent_direction_map_t>();
  constexpr bool has_base = internal::has_parameter<NamedParameters, internal_np::base_normal_map_t>();
  if constexpr (has_directions)
    directions = internal::read_vectors(flat, get_parameter(np, internal_np::prominent_direction_map));
  if constexpr (has_base)
    base_normals = internal::read_vectors(flat, get_parameter(np, internal_np::base_normal_map));
  if constexpr (!has_directions) {
    internal::Enhancement_field field = internal::compute_enhancement_field<Geom_traits>(
        tmesh, flat, is_constrained, 1., 0., 0, threads, l, np);
    directions = std::move(field.directions);
    if constexpr (!has_base) base_normals = std::move(field.base_normals);
  } else if constexpr (!has_base) {
    auto base_map = get(CGAL::dynamic_vertex_property_t<typename Geom_traits::Vector_3>(), tmesh);
    compute_base_normals(tmesh, base_map, np);
    base_normals = internal::read_vectors(flat, base_map);
  }
  internal::Relief_enhancer<decltype(flat)> enhancer(flat, is_constrained, threads, is_safe, l);
  const Curvature_flow_result result =
      enhancer.flow(settings.iterations, settings.tau, settings.cap, settings.radius, directions,
                    base_normals, betas.empty() ? nullptr : &betas);
  internal::write_points(flat, original, vpm);
  return result;
}

}  // namespace prominent

#endif  // PROMINENT_INVERSE_CURVATURE_FLOW_H
