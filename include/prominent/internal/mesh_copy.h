// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_INTERNAL_MESH_COPY_H
#define PROMINENT_INTERNAL_MESH_COPY_H

// What every generic public function does around its call into the compiled core: copy the mesh into an
// `Array_mesh` (vertex i is the i-th vertex of `vertices(tmesh)`, its neighbours in the order the mesh turns
// around it), read optional input maps into arrays, and write the core's arrays to the output maps.

#include <prominent/core/array_mesh.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <vector>

namespace prominent::internal {

/// An `Array_mesh` and the vertex of the original mesh behind each of its vertices.
template <typename TriangleMesh>
struct Mesh_copy {
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  Array_mesh mesh;
  std::vector<vertex_descriptor> vertices;  ///< vertices[i] is array vertex i

  std::size_t size() const { return vertices.size(); }
};

/// copies `tmesh`, with positions read through `vpm`, into arrays.
/// \pre `tmesh` is a triangle mesh
template <typename TriangleMesh, typename VertexPointMap>
Mesh_copy<TriangleMesh> copy_mesh(const TriangleMesh& tmesh, VertexPointMap vpm) {
  Mesh_copy<TriangleMesh> copy;
  Array_mesh& mesh = copy.mesh;
  auto index_map = get(CGAL::dynamic_vertex_property_t<Index>(), tmesh);
  const std::size_t n = num_vertices(tmesh);
  copy.vertices.reserve(n);
  mesh.points.reserve(n);
  for (auto v : vertices(tmesh)) {
    put(index_map, v, Index(copy.vertices.size()));
    copy.vertices.push_back(v);
    const auto& p = get(vpm, v);
    mesh.points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  mesh.neighbor_offsets.assign(1, 0);
  mesh.neighbor_offsets.reserve(n + 1);
  mesh.neighbors.reserve(2 * num_edges(tmesh));
  for (auto v : copy.vertices) {
    const auto h = halfedge(v, tmesh);
    if (h != boost::graph_traits<TriangleMesh>::null_halfedge())
      for (auto w : vertices_around_target(h, tmesh)) mesh.neighbors.push_back(get(index_map, w));
    mesh.neighbor_offsets.push_back(Index(mesh.neighbors.size()));
  }
  mesh.triangles.reserve(num_faces(tmesh));
  for (auto f : faces(tmesh)) {
    std::array<Index, 3> triangle{};
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, tmesh), tmesh)) {
      if (k < 3) triangle[k] = get(index_map, v);
      ++k;
    }
    CGAL_precondition(k == 3);
    mesh.triangles.push_back(triangle);
  }
  finish_array_mesh(mesh);
  return copy;
}

/// returns the copy of `tmesh` with the positions of the `vertex_point_map` of `np` (default: the mesh's).
template <typename TriangleMesh, typename NamedParameters>
Mesh_copy<TriangleMesh> copy_mesh_of(const TriangleMesh& tmesh, const NamedParameters& np) {
  return copy_mesh(tmesh, CGAL::parameters::choose_parameter(
                              CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tmesh)));
}

/// returns the values of the readable vertex map `map`, in array order, converted to `Value`.
template <typename Value, typename TriangleMesh, typename VertexMap>
std::vector<Value> read_scalars(const Mesh_copy<TriangleMesh>& copy, VertexMap map) {
  std::vector<Value> values(copy.size());
  for (std::size_t i = 0; i < copy.size(); ++i)
    values[i] = Value(CGAL::to_double(get(map, copy.vertices[i])));
  return values;
}

/// returns the vectors of the readable vertex map `map` (a kernel's `Vector_3`), in array order.
template <typename TriangleMesh, typename VertexVectorMap>
std::vector<Eigen::Vector3d> read_vectors(const Mesh_copy<TriangleMesh>& copy, VertexVectorMap map) {
  std::vector<Eigen::Vector3d> values(copy.size());
  for (std::size_t i = 0; i < copy.size(); ++i) {
    const auto& v = get(map, copy.vertices[i]);
    values[i] = Eigen::Vector3d(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
  }
  return values;
}

/// writes `values[i]` to the writable vertex map `map` at array vertex i, as the map's value type.
template <typename TriangleMesh, typename VertexMap, typename Value>
void write_scalars(const Mesh_copy<TriangleMesh>& copy, const std::vector<Value>& values, VertexMap map) {
  using Map_value = typename boost::property_traits<VertexMap>::value_type;
  for (std::size_t i = 0; i < copy.size(); ++i) put(map, copy.vertices[i], Map_value(values[i]));
}

/// writes `values[i]` to the writable vertex map `map` (a kernel's `Vector_3`) at array vertex i.
template <typename TriangleMesh, typename VertexVectorMap>
void write_vectors(const Mesh_copy<TriangleMesh>& copy, const std::vector<Eigen::Vector3d>& values,
                   VertexVectorMap map) {
  using Vector_3 = typename boost::property_traits<VertexVectorMap>::value_type;
  for (std::size_t i = 0; i < copy.size(); ++i)
    put(map, copy.vertices[i], Vector_3(values[i].x(), values[i].y(), values[i].z()));
}

/// writes `points[i]` to the writable vertex point map `vpm` at array vertex i, leaving unchanged the
/// vertices whose point equals `original[i]` (an exact kernel keeps its exact coordinates there).
template <typename TriangleMesh, typename VertexPointMap>
void write_points(const Mesh_copy<TriangleMesh>& copy, const std::vector<Eigen::Vector3d>& original,
                  const std::vector<Eigen::Vector3d>& points, VertexPointMap vpm) {
  using Point_3 = typename boost::property_traits<VertexPointMap>::value_type;
  for (std::size_t i = 0; i < copy.size(); ++i)
    if (points[i] != original[i])
      put(vpm, copy.vertices[i], Point_3(points[i].x(), points[i].y(), points[i].z()));
}

}  // namespace prominent::internal

#endif  // PROMINENT_INTERNAL_MESH_COPY_H
