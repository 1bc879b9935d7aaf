// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_COMPUTE_PROMINENT_FIELD_H
#define PROMINENT_COMPUTE_PROMINENT_FIELD_H

#include <prominent/core/prominent_field.h>
#include <prominent/compute_base_normals.h>
#include <prominent/compute_relief_directions.h>
#include <prominent/compute_smooth_field.h>
#include <prominent/estimate_differential_quantities.h>
#include <prominent/internal/feature_direction_rule.h>
#include <prominent/internal/mesh_arrays.h>
#include <prominent/internal/named_parameter_tools.h>
#include <prominent/parameters.h>

#include <array>

namespace prominent {


namespace internal {

/// defaults of the feature tests (METHOD.md §4), chosen with benchmark/RESULTS.md's field sweep.
/// c_kappa: the paper's 3 (a radius of a third of an edge) would hold almost nowhere.
constexpr double default_curvature_threshold = 1.0;
constexpr double default_residual_threshold = 0.5;
constexpr double default_strength_threshold_factor = 1.0;  ///< in units of l

/// soft constraints (METHOD.md §5) let the smoothness term average the noise of r along features.
constexpr double default_constraint_weight = 0.1;

/// The whole chain of the prominent field, each part through its public algorithm.
template <typename TriangleMesh, typename GeomTraits>
class Prominent_field_chain {
  using FT = typename GeomTraits::FT;
  using Vector_3 = typename GeomTraits::Vector_3;

 public:
  explicit Prominent_field_chain(const TriangleMesh& tmesh) : tmesh_(tmesh) {}

  template <typename VertexVectorMap, typename NamedParameters>
  Prominent_field_result run(VertexVectorMap prominent_map, const NamedParameters& np) {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    Prominent_field_result result;
    result.number_of_vertices = num_vertices(tmesh_);
    // one flat copy of the mesh for every stage
    const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                      get_const_property_map(CGAL::vertex_point, tmesh_));
    const auto shared_np = with_parameter<internal_np::mesh_arrays_t>(np, make_mesh_arrays(tmesh_, vpm));

    auto dq_map =
        output_vertex_map<Differential_quantities<GeomTraits>, internal_np::differential_quantities_map_t>(
            np, tmesh_);
    result.differential_quantities = estimate_differential_quantities(tmesh_, dq_map, shared_np);
    result.median_edge_length = result.differential_quantities.median_edge_length;
    const Normal_of_differential_quantities_map<decltype(dq_map)> normal_map{dq_map};
    auto base_map = output_vertex_map<Vector_3, internal_np::base_normal_map_t>(np, tmesh_);
    result.base_normals = compute_base_normals(tmesh_, base_map, shared_np);

    auto relief_map = output_vertex_map<Vector_3, internal_np::relief_direction_map_t>(np, tmesh_);
    auto residual_map = output_vertex_map<FT, internal_np::relief_residual_map_t>(np, tmesh_);
    auto strength_map = output_vertex_map<FT, internal_np::relief_strength_map_t>(np, tmesh_);
    result.relief_directions = compute_relief_directions(
        tmesh_, relief_map,
        with_parameter<internal_np::relief_strength_map_t>(
            with_parameter<internal_np::relief_residual_map_t>(
                with_parameter<CGAL::internal_np::vertex_normal_map_t>(
                    with_parameter<internal_np::base_normal_map_t>(shared_np, base_map), normal_map),
                residual_map),
            strength_map));

    const double l = result.median_edge_length;
    Feature_rule rule;
    rule.curvature_threshold =
        choose_parameter(get_parameter(np, internal_np::curvature_threshold), default_curvature_threshold) /
        l;
    rule.residual_threshold =
        choose_parameter(get_parameter(np, internal_np::residual_threshold), default_residual_threshold);
    rule.strength_threshold = Length(choose_parameter(get_parameter(np, internal_np::strength_threshold),
                                                      edge_lengths(default_strength_threshold_factor)))
                                  .resolve(l);
    const double literal = choose_parameter(get_parameter(np, internal_np::literal_edge_threshold), 0.);
    rule.literal_residual = literal > 0;
    rule.literal_residual_threshold = literal / l;
    result.curvature_threshold = rule.curvature_threshold;
    result.strength_threshold = rule.strength_threshold;
    result.residual_threshold = rule.residual_threshold;

    auto alpha_map = output_vertex_map<FT, internal_np::alpha_map_t>(np, tmesh_);
    auto beta_map = output_vertex_map<FT, internal_np::beta_map_t>(np, tmesh_);
    auto feature_map = output_vertex_map<Vector_3, internal_np::feature_direction_map_t>(np, tmesh_);
    for (auto v : vertices(tmesh_)) {
      const auto& dq = get(dq_map, v);
      const Feature_direction feature =
          apply_feature_rule(rule, CGAL::to_double(dq.k1), CGAL::to_double(dq.k2), to_eigen_vector(dq.t1),
                             to_eigen_vector(get(relief_map, v)), CGAL::to_double(get(residual_map, v)),
                             CGAL::to_double(get(strength_map, v)));
      ++result.alpha_branches[std::size_t(feature.alpha_branch)];
      ++result.beta_branches[std::size_t(feature.beta_branch)];
      put(alpha_map, v, FT(feature.alpha));
      put(beta_map, v, FT(feature.beta));
      put(feature_map, v, Vector_3(feature.direction.x(), feature.direction.y(), feature.direction.z()));
    }

    const double constraint_weight =
        choose_parameter(get_parameter(np, internal_np::constraint_weight), default_constraint_weight);
    result.field = compute_smooth_field(
        tmesh_, feature_map, beta_map, prominent_map,
        with_parameter<internal_np::constraint_weight_t>(
            with_parameter<CGAL::internal_np::vertex_normal_map_t>(shared_np, normal_map),
            constraint_weight));
    result.is_solved = result.field.is_solved;

    if constexpr (has_parameter<NamedParameters, internal_np::prominent_curvature_map_t>()) {
      auto curvature_map = get_parameter(np, internal_np::prominent_curvature_map);
      for (auto v : vertices(tmesh_)) {
        const auto& dq = get(dq_map, v);
        const Vector_3 s = get(prominent_map, v);
        const FT c1 = s * dq.t1, c2 = s * dq.t2;
        put(curvature_map, v, FT(dq.k1 * c1 * c1 + dq.k2 * c2 * c2));
      }
    }
    return result;
  }

 private:
  const TriangleMesh& tmesh_;
};

}  // namespace internal

/// computes the prominent field of `tmesh` (paper §3, METHOD.md §1-5): jets, base normals, relief
/// directions and step residuals, the prominent direction r on features (Eq. 2) with its confidence beta
/// (Eq. 4), and the smoothest line field through r where beta = 1 (Eq. 3, 5, 6). Writes unit tangent
/// vectors to `prominent_map` — a line field: v and -v are the same direction.
/// \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \tparam VertexVectorMap a writable vertex property map with value type `Vector_3` of the kernel
/// \param np accepts the parameters of `estimate_differential_quantities`, `compute_base_normals`,
///        `compute_relief_directions` and `compute_smooth_field`, `curvature_threshold`,
///        `residual_threshold`, `strength_threshold`, `literal_edge_threshold`, and as optional OUTPUTS
///        (every intermediate): `differential_quantities_map`, `vertex_normal_map`, `base_normal_map`,
///        `relief_direction_map`, `relief_residual_map`, `relief_strength_map`, `alpha_map`, `beta_map`,
///        `feature_direction_map`, `prominent_curvature_map` (see parameters.h)
/// \return a `Prominent_field_result`: whether the field solve succeeded, its residual, the resolved
///         lengths and the fractions of vertices in each branch of Eq. 2 and Eq. 4
template <typename TriangleMesh, typename VertexVectorMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Prominent_field_result compute_prominent_field(
    const TriangleMesh& tmesh, VertexVectorMap prominent_map,
    const NamedParameters& np = CGAL::parameters::default_values()) {
  using Geom_traits = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  internal::Prominent_field_chain<TriangleMesh, Geom_traits> chain(tmesh);
  return chain.run(prominent_map, np);
}

}  // namespace prominent

#endif  // PROMINENT_COMPUTE_PROMINENT_FIELD_H
