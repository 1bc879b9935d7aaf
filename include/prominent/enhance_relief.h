// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_ENHANCE_RELIEF_H
#define PROMINENT_ENHANCE_RELIEF_H

#include <prominent/compute_prominent_field.h>
#include <prominent/enhancement_results.h>
#include <prominent/inverse_curvature_flow.h>
#include <prominent/prominent_bilateral_filter.h>

#include <chrono>
#include <cstdint>
#include <vector>

namespace prominent {

/// What `enhance_relief` did.
struct Enhancement_result {
  bool is_field_computed = false;  ///< the field was computed (not given, and a step needed it)
  Prominent_field_result field;    ///< the field chain's result, when computed
  Bilateral_filter_result bilateral;
  Curvature_flow_result flow;
  std::size_t number_of_vertices = 0;
  std::size_t number_of_held_back = 0;  ///< vertices held back by the safety check in either step
  double largest_move = 0;              ///< largest distance of a vertex from its input position
  double median_edge_length = 0;        ///< l
  double field_seconds = 0, bilateral_seconds = 0, flow_seconds = 0;  ///< wall time of each stage
};

namespace internal {

/// The whole enhancement: field on a pre-smoothed copy, bilateral iterations, flow.
template <typename TriangleMesh, typename GeomTraits>
class Relief_enhancement {
 public:
  explicit Relief_enhancement(TriangleMesh& tmesh) : tmesh_(tmesh) {}

  template <typename NamedParameters>
  Enhancement_result run(const NamedParameters& np) {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    using Clock = std::chrono::steady_clock;
    const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                      get_property_map(CGAL::vertex_point, tmesh_));
    const auto kind =
        choose_parameter(get_parameter(np, internal_np::filter_kind), Bilateral_filter_kind::prominent);
    const Length scale =
        choose_parameter(get_parameter(np, internal_np::filter_scale), default_filter_scale());
    const int bilateral_iterations =
        choose_parameter(get_parameter(np, internal_np::bilateral_iterations), default_filter_iterations);
    const double inflation =
        choose_parameter(get_parameter(np, internal_np::inflation_factor), default_inflation_factor);
    CGAL_precondition(inflation >= 0);
    const int pre_smoothing = choose_parameter(get_parameter(np, internal_np::pre_smoothing_iterations),
                                               default_pre_smoothing_iterations);
    const int threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), 0);
    const bool is_safe = choose_parameter(get_parameter(np, internal_np::do_safety_check), true);

    Enhancement_result result;
    auto flat = make_flat_mesh(tmesh_, vpm, get(CGAL::dynamic_vertex_property_t<Index>(), tmesh_));
    const std::vector<Eigen::Vector3d> original = flat.points;
    const double l = median_edge_length(tmesh_, vpm);
    result.number_of_vertices = flat.size();
    result.median_edge_length = l;
    const double sigma_c = scale.resolve(l);
    CGAL_precondition(sigma_c > 0);
    const Flow_settings flow = flow_settings(np, internal_np::flow_iterations, l);
    const std::vector<std::uint8_t> is_constrained = constrained_flags(flat, np);

    const bool needs_directions =
        flow.iterations != 0 || (bilateral_iterations > 0 && kind == Bilateral_filter_kind::prominent);
    std::vector<Eigen::Vector3d> directions, base_normals;
    std::vector<double> betas;
    auto start = Clock::now();
    if constexpr (has_parameter<NamedParameters, internal_np::beta_map_t>())
      betas = read_scalars(flat, get_parameter(np, internal_np::beta_map));
    if constexpr (has_parameter<NamedParameters, internal_np::prominent_direction_map_t>())
      directions = read_vectors(flat, get_parameter(np, internal_np::prominent_direction_map));
    if constexpr (has_parameter<NamedParameters, internal_np::base_normal_map_t>())
      base_normals = read_vectors(flat, get_parameter(np, internal_np::base_normal_map));
    if (needs_directions && (directions.empty() || (flow.iterations != 0 && base_normals.empty()))) {
      Enhancement_field field = compute_enhancement_field<GeomTraits>(
          tmesh_, flat, is_constrained, sigma_c, inflation, pre_smoothing, threads, l, np);
      result.is_field_computed = true;
      result.field = field.result;
      if (directions.empty()) directions = std::move(field.directions);
      if (base_normals.empty()) base_normals = std::move(field.base_normals);
    }
    result.field_seconds = std::chrono::duration<double>(Clock::now() - start).count();

    Relief_enhancer<decltype(flat)> enhancer(flat, is_constrained, threads, is_safe, l);
    start = Clock::now();
    result.bilateral =
        enhancer.filter(bilateral_iterations, sigma_c,
                        kind == Bilateral_filter_kind::prominent ? &directions : nullptr, inflation);
    result.bilateral_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    start = Clock::now();
    result.flow = enhancer.flow(flow.iterations, flow.tau, flow.cap, flow.radius, directions, base_normals,
                                betas.empty() ? nullptr : &betas);
    result.flow_seconds = std::chrono::duration<double>(Clock::now() - start).count();

    result.number_of_held_back = enhancer.number_of_held_back();
    for (std::size_t i = 0; i < flat.size(); ++i)
      result.largest_move = std::max(result.largest_move, (flat.points[i] - original[i]).norm());
    write_points(flat, original, vpm);
    return result;
  }

 private:
  TriangleMesh& tmesh_;
};

}  // namespace internal

/// enhances the relief of `tmesh` (paper §4, METHOD.md §6): computes the prominent field once on a copy
/// pre-smoothed by the filter without its field term, smooths the mesh with the prominent bilateral filter
/// and its inflating passes (step 1, see `prominent_bilateral_filter`), then steepens it with the
/// inverse-curvature flow and its stopping rule (step 2, see `inverse_curvature_flow`; restricted to the
/// vertices where a given `beta_map` is 1). Positions are written through the vertex point map; vertex order
/// and connectivity never change. Moves that would flip a face or create a self-intersection (CGAL's exact
/// predicates) are held back and counted. \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \param np accepts `vertex_point_map` (read and written), `geom_traits`, `filter_kind`, `filter_scale`,
///        `inflation_factor`, `bilateral_iterations` (0 skips step 1), `flow_iterations` (0 skips step 2;
///        `automatic_iterations` runs it until its stopping rule ends it), `pre_smoothing_iterations`,
///        `flow_step`, `flow_step_cap`, `height_range_radius`, `vertex_is_constrained_map`,
///        `prominent_direction_map`, `base_normal_map` and `beta_map` (inputs; else computed by the field
///        chain), `do_safety_check`, `number_of_threads`, and the parameters of `compute_prominent_field`
/// \pre the resolved `filter_scale` is positive and `inflation_factor` is not negative
/// \return an `Enhancement_result`: what the field, the filter and the flow did
template <typename TriangleMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Enhancement_result enhance_relief(TriangleMesh& tmesh,
                                  const NamedParameters& np = CGAL::parameters::default_values()) {
  using Geom_traits = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  return internal::Relief_enhancement<TriangleMesh, Geom_traits>(tmesh).run(np);
}

}  // namespace prominent

#endif  // PROMINENT_ENHANCE_RELIEF_H
