// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_PROMINENT_BILATERAL_FILTER_H
#define PROMINENT_PROMINENT_BILATERAL_FILTER_H

#include <prominent/compute_prominent_field.h>
#include <prominent/enhancement_results.h>
#include <prominent/internal/flat_mesh.h>
#include <prominent/internal/mesh_scale.h>
#include <prominent/internal/named_parameter_tools.h>
#include <prominent/internal/relief_enhancer.h>
#include <prominent/length.h>
#include <prominent/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <cstdint>
#include <vector>

namespace prominent {

namespace internal {

/// default sigma_c in units of l, number of filter iterations and inflation factor mu: chosen with the
/// synthetic sweep of benchmark/RESULTS-enhance.md ("Shrinkage compensation"): with mu = 1 each iteration
/// removes noise without sinking plateaus, so a wider filter and more iterations pay: 1.75 l and 4
/// iterations. Without the inflating pass (mu = 0, the paper's filter) the best were 1.25 l and 3.
constexpr double default_filter_scale_factor = 1.75;
constexpr int default_filter_iterations = 4;
constexpr double default_inflation_factor = 1;
/// the copy the field is computed on gets this many Fleishman iterations first (METHOD.md §6: "the field
/// computed once on a slightly pre-smoothed copy").
constexpr int default_pre_smoothing_iterations = 1;

inline Length default_filter_scale() {
  return edge_lengths(default_filter_scale_factor);
}

/// returns, in the order of `flat`, 1 for the vertices `np`'s `vertex_is_constrained_map` marks.
template <typename FlatMesh, typename NamedParameters>
std::vector<std::uint8_t> constrained_flags(const FlatMesh& flat, const NamedParameters& np) {
  std::vector<std::uint8_t> flags(flat.size(), 0);
  if constexpr (has_parameter<NamedParameters, CGAL::internal_np::vertex_is_constrained_t>()) {
    const auto map = parameters::get_parameter(np, CGAL::internal_np::vertex_is_constrained);
    for (std::size_t i = 0; i < flat.size(); ++i) flags[i] = get(map, flat.vertices[i]) ? 1 : 0;
  }
  return flags;
}

/// reads a vertex map of numbers into a vector in the order of `flat`.
template <typename FlatMesh, typename VertexScalarMap>
std::vector<double> read_scalars(const FlatMesh& flat, VertexScalarMap map) {
  std::vector<double> values(flat.size());
  for (std::size_t i = 0; i < flat.size(); ++i) values[i] = CGAL::to_double(get(map, flat.vertices[i]));
  return values;
}

/// reads a vertex map of vectors into a vector in the order of `flat`.
template <typename FlatMesh, typename VertexVectorMap>
std::vector<Eigen::Vector3d> read_vectors(const FlatMesh& flat, VertexVectorMap map) {
  std::vector<Eigen::Vector3d> values(flat.size());
  for (std::size_t i = 0; i < flat.size(); ++i) {
    const auto v = get(map, flat.vertices[i]);
    values[i] = Eigen::Vector3d(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
  }
  return values;
}

/// writes the positions of `flat` that differ from `original` through `vpm` (the others keep their exact
/// value, which matters for exact kernels).
template <typename FlatMesh, typename VertexPointMap>
void write_points(const FlatMesh& flat, const std::vector<Eigen::Vector3d>& original, VertexPointMap vpm) {
  using Point_3 = typename boost::property_traits<VertexPointMap>::value_type;
  for (std::size_t i = 0; i < flat.size(); ++i)
    if (flat.points[i] != original[i])
      put(vpm, flat.vertices[i], Point_3(flat.points[i].x(), flat.points[i].y(), flat.points[i].z()));
}

/// The prominent field of a copy of the mesh pre-smoothed by Fleishman's filter (METHOD.md §6), computed
/// once for the enhancement steps: the directions s and the base normals, in the order of `flat`.
struct Enhancement_field {
  std::vector<Eigen::Vector3d> directions, base_normals;
  std::vector<double> betas;  ///< beta of Eq. 4: 1 on the features (an output of the chain, for reports)
  Prominent_field_result result;
};

/// computes the `Enhancement_field` of `tmesh` (positions those of `flat`) with the field parameters of
/// `np`; the field solver keeps its own iteration limit (`number_of_iterations` means filter iterations).
template <typename GeomTraits, typename TriangleMesh, typename FlatMesh, typename NamedParameters>
Enhancement_field compute_enhancement_field(const TriangleMesh& tmesh, const FlatMesh& flat,
                                            const std::vector<std::uint8_t>& is_constrained, double sigma_c,
                                            double inflation, int pre_smoothing_iterations, int threads,
                                            double l, const NamedParameters& np) {
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  FlatMesh copy = flat;
  if (pre_smoothing_iterations > 0) {
    Relief_enhancer<FlatMesh> smoother(copy, is_constrained, threads, false, l);
    smoother.filter(pre_smoothing_iterations, sigma_c, nullptr, inflation);
  }
  auto smoothed = get(CGAL::dynamic_vertex_property_t<Point_3>(), tmesh);
  for (std::size_t i = 0; i < copy.size(); ++i)
    put(smoothed, copy.vertices[i], Point_3(copy.points[i].x(), copy.points[i].y(), copy.points[i].z()));
  auto direction_map = get(CGAL::dynamic_vertex_property_t<Vector_3>(), tmesh);
  auto base_map = get(CGAL::dynamic_vertex_property_t<Vector_3>(), tmesh);
  auto beta_map = get(CGAL::dynamic_vertex_property_t<double>(), tmesh);
  Enhancement_field field;
  field.result =
      compute_prominent_field(tmesh, direction_map,
                              with_parameter<internal_np::beta_map_t>(
                                  with_parameter<internal_np::base_normal_map_t>(
                                      with_parameter<CGAL::internal_np::number_of_iterations_t>(
                                          with_parameter<CGAL::internal_np::vertex_point_t>(np, smoothed),
                                          Smooth_field_settings{}.maximal_iterations),
                                      base_map),
                                  beta_map));
  field.directions = read_vectors(flat, direction_map);
  field.betas = read_scalars(flat, beta_map);
  field.base_normals = read_vectors(flat, base_map);
  return field;
}

}  // namespace internal

/// smooths `tmesh` with the prominent bilateral filter (paper Eq. 7-8, METHOD.md §6 step 1): each vertex
/// moves along its normal by a weighted mean of its neighbours' signed heights, the weights falling with
/// distance (sigma_c), height difference (sigma_s = 0.5 sigma_c) and offset along the prominent direction
/// (sigma_p = 0.4 sigma_c), so that noise is averaged along feature curves but not across them. With
/// `filter_kind(Bilateral_filter_kind::fleishman)` it is the filter of Fleishman et al. (2003), the same
/// code without the field term. Neighbours are the vertices reached within 2 sigma_c by connectivity.
/// [ours] Each iteration is followed by an inflating pass of the same filter that moves every vertex by
/// -mu times its displacement, never farther than its smoothing move (`inflation_factor`, default 1;
/// Taubin's lambda|mu scheme), so that smoothing
/// does not sink plateaus and ridges; `inflation_factor(0)` is the paper's filter, and with
/// `filter_kind(Bilateral_filter_kind::fleishman)` Fleishman's published filter.
/// Positions are written through the vertex point map; connectivity never changes. A move that would flip a
/// face or create a self-intersection (CGAL's exact predicates) is not made and the vertex is counted.
/// \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \param np accepts `vertex_point_map` (read and written), `geom_traits`, `filter_kind`, `filter_scale`,
///        `number_of_iterations` (default 4), `inflation_factor`, `vertex_is_constrained_map`,
///        `prominent_direction_map` (input; else the field of a copy pre-smoothed by
///        `pre_smoothing_iterations` iterations of the filter without its field term, with every parameter
///        of `compute_prominent_field`), `do_safety_check`, `number_of_threads`
/// \pre the resolved `filter_scale` is positive and `inflation_factor` is not negative
/// \return a `Bilateral_filter_result`
template <typename TriangleMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Bilateral_filter_result prominent_bilateral_filter(
    TriangleMesh& tmesh, const NamedParameters& np = CGAL::parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Geom_traits = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, tmesh));
  const auto kind =
      choose_parameter(get_parameter(np, internal_np::filter_kind), Bilateral_filter_kind::prominent);
  const Length scale =
      choose_parameter(get_parameter(np, internal_np::filter_scale), internal::default_filter_scale());
  const int iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                          internal::default_filter_iterations);
  const double inflation =
      choose_parameter(get_parameter(np, internal_np::inflation_factor), internal::default_inflation_factor);
  CGAL_precondition(inflation >= 0);
  const int pre_smoothing = choose_parameter(get_parameter(np, internal_np::pre_smoothing_iterations),
                                             internal::default_pre_smoothing_iterations);
  const int threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), 0);
  const bool is_safe = choose_parameter(get_parameter(np, internal_np::do_safety_check), true);

  auto flat =
      internal::make_flat_mesh(tmesh, vpm, get(CGAL::dynamic_vertex_property_t<internal::Index>(), tmesh));
  const std::vector<Eigen::Vector3d> original = flat.points;
  const double l = internal::median_edge_length(tmesh, vpm);
  const double sigma_c = scale.resolve(l);
  CGAL_precondition(sigma_c > 0);
  const std::vector<std::uint8_t> is_constrained = internal::constrained_flags(flat, np);
  std::vector<Eigen::Vector3d> directions;
  if (kind == Bilateral_filter_kind::prominent) {
    if constexpr (internal::has_parameter<NamedParameters, internal_np::prominent_direction_map_t>())
      directions = internal::read_vectors(flat, get_parameter(np, internal_np::prominent_direction_map));
    else
      directions = internal::compute_enhancement_field<Geom_traits>(tmesh, flat, is_constrained, sigma_c,
                                                                    inflation, pre_smoothing, threads, l, np)
                       .directions;
  }
  internal::Relief_enhancer<decltype(flat)> enhancer(flat, is_constrained, threads, is_safe, l);
  const Bilateral_filter_result result = enhancer.filter(
      iterations, sigma_c, kind == Bilateral_filter_kind::prominent ? &directions : nullptr, inflation);
  internal::write_points(flat, original, vpm);
  return result;
}

}  // namespace prominent

#endif  // PROMINENT_PROMINENT_BILATERAL_FILTER_H
