// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_COMPUTE_SMOOTH_FIELD_H
#define PROMINENT_COMPUTE_SMOOTH_FIELD_H

#include <prominent/internal/mesh_arrays.h>
#include <prominent/internal/smooth_field_solver.h>
#include <prominent/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

namespace prominent {

/// computes the smoothest unit tangent field of `tmesh` that equals `direction_map` where
/// `beta_map` is 1 (METHOD.md §5; paper Eq. 3, 5, 6): the minimiser of the cotangent-weighted
/// connection Dirichlet energy, by default as a line field (s and -s are the same direction), solved
/// through `CGAL::Eigen_solver_traits`. Writes unit tangent vectors to `field_map`.
/// \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \tparam DirectionMap readable vertex map, value `Vector_3`: the constraint directions r (projected on
///         the tangent plane; a zero vector means no direction)
/// \tparam BetaMap readable vertex map, value convertible to double in [0, 1]: constrained where > 0.5
///         (hard constraints), or the constraint's weight (soft constraints)
/// \tparam FieldMap writable vertex map, value `Vector_3`
/// \param np accepts `vertex_point_map`, `geom_traits`, `vertex_normal_map` (input: unit normals, else the
///        area-weighted ones), `field_representation`, `field_solver`, `constraint_weight`,
///        `solver_tolerance`, `number_of_iterations` (see parameters.h)
/// \return whether the solve succeeded, its residual and the counts of what it did
template <typename TriangleMesh, typename DirectionMap, typename BetaMap, typename FieldMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Smooth_field_result compute_smooth_field(const TriangleMesh& tmesh, DirectionMap direction_map,
                                         BetaMap beta_map, FieldMap field_map,
                                         const NamedParameters& np = CGAL::parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Vector_3 = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type::Vector_3;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tmesh));
  Smooth_field_settings settings;
  settings.representation =
      choose_parameter(get_parameter(np, internal_np::field_representation), settings.representation);
  settings.solver = choose_parameter(get_parameter(np, internal_np::field_solver), settings.solver);
  settings.constraint_weight = choose_parameter(get_parameter(np, internal_np::constraint_weight), 0.);
  settings.tolerance = choose_parameter(get_parameter(np, internal_np::solver_tolerance), settings.tolerance);
  settings.maximal_iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                                 settings.maximal_iterations);

  const auto arrays = internal::mesh_arrays(tmesh, vpm, np);
  const internal::Flat_mesh<TriangleMesh>& flat = arrays->flat;
  const internal::Field_input input = internal::make_field_input(
      flat, direction_map, beta_map, get_parameter(np, CGAL::internal_np::vertex_normal_map));
  std::vector<Eigen::Vector3d> field;
  const Smooth_field_result result =
      internal::Smooth_field_solver<internal::Flat_mesh<TriangleMesh>>(flat, input, settings).run(field);
  for (std::size_t i = 0; i < flat.size(); ++i)
    put(field_map, flat.vertices[i], Vector_3(field[i].x(), field[i].y(), field[i].z()));
  return result;
}

}  // namespace prominent

#endif  // PROMINENT_COMPUTE_SMOOTH_FIELD_H
