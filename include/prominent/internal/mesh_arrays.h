// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_INTERNAL_MESH_ARRAYS_H
#define PROMINENT_INTERNAL_MESH_ARRAYS_H

// What every stage of the field chain reads first: the flat copy of the mesh (flat_mesh.h) and its
// median edge length l. An algorithm called alone makes them; a caller running several algorithms on
// the same mesh (compute_prominent_field) makes them once and hands them down through the internal
// named parameter `internal_np::mesh_arrays`, instead of four copies of a million-vertex mesh.

#include <prominent/internal/flat_mesh.h>
#include <prominent/internal/mesh_scale.h>
#include <prominent/internal/named_parameter_tools.h>

#include <CGAL/boost/graph/properties.h>

#include <memory>

namespace prominent::internal {

template <typename TriangleMesh>
struct Mesh_arrays {
  Flat_mesh<TriangleMesh> flat;
  double median_edge_length = 0;  ///< l
};

/// makes the arrays of `tmesh` with positions read through `vpm`.
template <typename TriangleMesh, typename VertexPointMap>
std::shared_ptr<const Mesh_arrays<TriangleMesh>> make_mesh_arrays(const TriangleMesh& tmesh,
                                                                  VertexPointMap vpm) {
  auto arrays = std::make_shared<Mesh_arrays<TriangleMesh>>();
  arrays->median_edge_length = median_edge_length(tmesh, vpm);
  arrays->flat = make_flat_mesh(tmesh, vpm, get(CGAL::dynamic_vertex_property_t<Index>(), tmesh));
  return arrays;
}

/// returns the arrays a caller handed down in `np`, or makes them.
/// \pre arrays handed down were made from `tmesh` and `vpm`
template <typename TriangleMesh, typename VertexPointMap, typename NamedParameters>
std::shared_ptr<const Mesh_arrays<TriangleMesh>> mesh_arrays(const TriangleMesh& tmesh, VertexPointMap vpm,
                                                             const NamedParameters& np) {
  if constexpr (has_parameter<NamedParameters, internal_np::mesh_arrays_t>())
    return parameters::get_parameter(np, internal_np::mesh_arrays);
  else
    return make_mesh_arrays(tmesh, vpm);
}

}  // namespace prominent::internal

#endif  // PROMINENT_INTERNAL_MESH_ARRAYS_H
