// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SMOOTH_ALONG_FIELD_H
#define PROMINENT_SMOOTH_ALONG_FIELD_H

// Anisotropic smoothing of a per-vertex scalar along the feature lines of a direction field [ours]
// (core/along_field.h holds the method and the settings).

#include <prominent/core/along_field.h>
#include <prominent/internal/mesh_copy.h>
#include <prominent/internal/named_parameter_tools.h>
#include <prominent/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <vector>

namespace prominent {

/// writes to `smoothed_map` the scalars of `scalar_map` averaged with the weights
/// exp(-a^2 / 2 sigma_along^2 - c^2 / 2 sigma_across^2), where c = <q - p, m> is the offset of a
/// neighbour q across the feature and a = <q - p, n_p x m> along it, m the mean of the directions s_p and
/// s_q (from `direction_map`) in p's tangent plane, so that the window bends with a feature line that
/// bends; neighbours are the vertices reached by connectivity within 3 sigma_along. A vertex with a zero
/// direction keeps its value.
/// \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \tparam VertexScalarMap a readable vertex property map of numbers
/// \tparam VertexVectorMap a readable vertex property map of unit tangent vectors (`Vector_3`), e.g. the
///         prominent field (a line field: s and -s give the same)
/// \tparam VertexSmoothedMap a writable vertex property map of numbers
/// \param np accepts `sigma_along`, `sigma_across` (see `Along_field_settings`), `number_of_threads`,
///        `vertex_point_map` and `vertex_normal_map` (unit normals; default the area-weighted vertex normals)
template <typename TriangleMesh, typename VertexScalarMap, typename VertexVectorMap,
          typename VertexSmoothedMap, typename NamedParameters = CGAL::parameters::Default_named_parameters>
void smooth_along_field(const TriangleMesh& tmesh, VertexScalarMap scalar_map, VertexVectorMap direction_map,
                        VertexSmoothedMap smoothed_map,
                        const NamedParameters& np = CGAL::parameters::default_values()) {
  using parameters::get_parameter;
  Along_field_settings s;
  internal::override_from(np, internal_np::sigma_along, s.sigma_along);
  internal::override_from(np, internal_np::sigma_across, s.sigma_across);
  internal::override_from(np, internal_np::number_of_threads, s.threads);
  const internal::Mesh_copy<TriangleMesh> copy = internal::copy_mesh_of(tmesh, np);
  std::vector<Eigen::Vector3d> normals;  // empty: the area-weighted normals
  if constexpr (internal::has_parameter<NamedParameters, CGAL::internal_np::vertex_normal_map_t>())
    normals = internal::read_vectors(copy, get_parameter(np, CGAL::internal_np::vertex_normal_map));
  internal::write_scalars(
      copy,
      core::smooth_along_field(copy.mesh, internal::read_scalars<double>(copy, scalar_map),
                               internal::read_vectors(copy, direction_map), normals, s),
      smoothed_map);
}

}  // namespace prominent

#endif  // PROMINENT_SMOOTH_ALONG_FIELD_H
