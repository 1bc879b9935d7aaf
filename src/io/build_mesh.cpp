// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// From a validated soup to a triangle Surface_mesh: kept as is when it already is an oriented manifold
// mesh, otherwise repaired (CGAL's repair_polygon_soup steps) and oriented (orient_polygon_soup).

#include "polygon_soup.h"

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Projection_traits_3.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace prominent::io::internal {

namespace {

/// Counts what `orient_polygon_soup` does; it copies its visitor, hence the pointer.
struct Orientation_counter : PMP::Default_orientation_visitor {
  Soup_repair* repair;
  explicit Orientation_counter(Soup_repair* r) : repair(r) {}
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t) {
    repair->cut_edges.emplace(std::min(a, b), std::max(a, b));
  }
  void polygon_orientation_reversed(std::size_t) { ++repair->reversed_polygons; }
};

/// returns the polygons of `soup` as triangles.
std::vector<std::array<std::size_t, 3>> triangles_of(const Polygon_soup& soup) {
  std::vector<std::array<std::size_t, 3>> triangles(soup.number_of_polygons());
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k) triangles[f][k] = static_cast<std::size_t>(soup.indices[3 * f + k]);
  return triangles;
}

/// returns the polygons of `soup` as index vectors.
std::vector<std::vector<std::size_t>> polygons_of(const Polygon_soup& soup) {
  std::vector<std::vector<std::size_t>> polygons(soup.number_of_polygons());
  for (std::size_t f = 0; f < polygons.size(); ++f)
    polygons[f].assign(soup.indices.begin() + static_cast<std::ptrdiff_t>(soup.offsets[f]),
                       soup.indices.begin() + static_cast<std::ptrdiff_t>(soup.offsets[f + 1]));
  return polygons;
}

/// counts the polygons of more than 3 vertices.
template <typename PolygonRange>
std::size_t count_non_triangles(const PolygonRange& polygons) {
  return static_cast<std::size_t>(std::count_if(polygons.begin(), polygons.end(),
                                                [](const auto& polygon) { return polygon.size() > 3; }));
}

/// the largest face whose simplicity is checked before its triangulation (the check is quadratic)
constexpr std::size_t largest_checked_face = 1000;

/// returns true if face `f` of `mesh`, projected along its normal, is a simple polygon: no two edges
/// meet but consecutive ones at their common vertex, and no edge folds back on the previous one. CGAL's
/// triangulation of a face by a constrained Delaunay triangulation assumes it; on a self-overlapping face
/// it binds a reference to a null face (UBSan) or leaves a corrupt mesh whose faces never close (found
/// by fuzz_read_stl and fuzz_read_obj).
bool is_simple_face(Mesh::Face_index f, const Mesh& mesh) {
  const Kernel::Vector_3 normal = PMP::compute_face_normal(f, mesh);
  if (normal == CGAL::NULL_VECTOR) return false;
  // an orthonormal basis (u, w) of the plane across the normal
  const Kernel::Vector_3 n = normal / std::sqrt(normal.squared_length());
  const Kernel::Vector_3 axis = std::abs(n.x()) < 0.5 ? Kernel::Vector_3(1, 0, 0) : Kernel::Vector_3(0, 1, 0);
  Kernel::Vector_3 u = CGAL::cross_product(n, axis);
  u = u / std::sqrt(u.squared_length());
  const Kernel::Vector_3 w = CGAL::cross_product(n, u);
  std::vector<Kernel::Point_2> corners;
  for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
    const Kernel::Vector_3 p = mesh.point(v) - CGAL::ORIGIN;
    corners.emplace_back(p * u, p * w);
  }
  const std::size_t size = corners.size();
  const auto edge = [&](std::size_t i) { return Kernel::Segment_2(corners[i], corners[(i + 1) % size]); };
  for (std::size_t i = 0; i < size; ++i) {
    const Kernel::Point_2 &a = corners[i], &b = corners[(i + 1) % size], &c = corners[(i + 2) % size];
    if (CGAL::collinear(a, b, c) && (a - b) * (c - b) >= 0) return false;  // folds back (or repeats)
    for (std::size_t j = i + 2; j < size; ++j) {
      if ((j + 1) % size == i) continue;  // consecutive
      if (CGAL::do_intersect(edge(i), edge(j))) return false;
    }
  }
  // and simple in the projection the triangulation itself uses (exact predicates on the 3D points along
  // the face normal): the rounded plane coordinates above can call a polygon simple that CGAL's
  // projection does not, and its triangulation then read an uninitialised flag (UBSan, found by
  // fuzz_repair_mesh)
  std::vector<Kernel::Point_3> points;
  for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) points.push_back(mesh.point(v));
  return CGAL::is_simple_2(points.begin(), points.end(), CGAL::Projection_traits_3<Kernel>(normal));
}

/// builds `mesh` from a soup that is a valid polygon mesh and triangulates it; returns the number of
/// polygons that were split into triangles.
template <typename PolygonRange>
std::size_t build_triangulated(const std::string& path, const std::vector<Point_3>& points,
                               const PolygonRange& polygons, Mesh& mesh) {
  make_polygon_mesh(points, polygons, mesh);  // polygon_soup_to_polygon_mesh's mesh, in linear time
  const std::size_t non_triangles = count_non_triangles(polygons);
  if (non_triangles == 0) return 0;
  const auto failed = [&] {
    return file_error(path,
                      "could not triangulate all of its " + std::to_string(non_triangles) + " polygons");
  };
  std::vector<Mesh::Face_index> faces(mesh.faces().begin(), mesh.faces().end());
  for (const Mesh::Face_index f : faces) {
    const std::size_t degree = mesh.degree(f);
    if (degree <= 3) continue;
    // quads are split along a diagonal; a larger face that is not simple is filled as a hole instead
    const bool is_cdt_safe = degree == 4 || (degree <= largest_checked_face && is_simple_face(f, mesh));
    if (!PMP::triangulate_face(f, mesh, CGAL::parameters::use_delaunay_triangulation(is_cdt_safe)))
      throw failed();
  }
  if (!CGAL::is_valid_polygon_mesh(mesh)) throw failed();
  // A diagonal that joins two vertices an edge already joins makes a second edge between them: the mesh is
  // valid as a halfedge structure, but a file has no way to tell the two edges apart, so that what is
  // written would read back non-manifold, as another mesh (found by fuzz_repair_mesh)
  std::vector<Mesh::Vertex_index> ends;
  for (const Mesh::Vertex_index v : mesh.vertices()) {
    ends.clear();
    for (const Mesh::Halfedge_index h : CGAL::halfedges_around_source(v, mesh))
      ends.push_back(mesh.target(h));
    std::sort(ends.begin(), ends.end());
    if (std::adjacent_find(ends.begin(), ends.end()) != ends.end())
      throw file_error(path, "the triangulation of its " + std::to_string(non_triangles) +
                                 " polygons of more than 3 corners joins two vertices by two edges (a "
                                 "polygon's diagonal is an edge of another polygon); split them into "
                                 "triangles before reading");
  }
  // The triangulation of a face removes it and adds its triangles: without this, a mesh read from a
  // pentagon could not be written (found by fuzz_repair_mesh). Vertices are not removed: their order stays.
  mesh.collect_garbage();
  return non_triangles;
}

/// copies the attributes of the file's vertices to the mesh's, matching vertices by position when a repair
/// renumbered them (every repaired point is at the position of some input point: the first one is used).
void copy_attributes(const Polygon_soup& soup, const Mesh& mesh, bool is_order_preserved,
                     Vertex_table& attributes) {
  attributes = Vertex_table{};
  if (is_order_preserved) {
    attributes = soup.attributes;
    return;
  }
  struct Point_hash {
    std::size_t operator()(const Point_3& p) const {
      const std::hash<double> h;
      return h(p.x()) ^ (h(p.y()) * 0x9E3779B97F4A7C15ull) ^ (h(p.z()) * 0xC2B2AE3D27D4EB4Full);
    }
  };
  std::unordered_map<Point_3, std::size_t, Point_hash> first_at;
  first_at.reserve(soup.points.size());
  for (std::size_t v = 0; v < soup.points.size(); ++v) first_at.try_emplace(soup.points[v], v);
  std::vector<std::size_t> source;
  source.reserve(mesh.number_of_vertices());
  for (const auto v : mesh.vertices()) source.push_back(first_at.at(mesh.point(v)));
  for (const Vertex_table::Column& column : soup.attributes.columns) {
    std::vector<float> values(source.size());
    for (std::size_t v = 0; v < source.size(); ++v) values[v] = column.values[source[v]];
    attributes.add(column.name, std::move(values));
  }
  if (!soup.attributes.colors.empty()) {
    attributes.colors.resize(source.size());
    for (std::size_t v = 0; v < source.size(); ++v) attributes.colors[v] = soup.attributes.colors[source[v]];
  }
}

}  // namespace

std::vector<std::string> Soup_repair::describe() const {
  std::vector<std::string> lines;
  const auto add = [&](std::size_t count, const std::string& what) {
    if (count > 0) lines.push_back(std::to_string(count) + " " + what);
  };
  add(merged_points, "duplicate points merged");
  add(simplified_polygons, "polygons with repeated consecutive vertices simplified");
  add(split_polygons, "pinched polygons split");
  add(removed_invalid_polygons, "degenerate polygons (fewer than 3 distinct vertices) removed");
  add(removed_duplicate_polygons, "duplicate polygons removed");
  add(removed_isolated_points, "isolated points removed");
  add(non_manifold_edges, "non-manifold edges (more than two faces) cut apart");
  add(reversed_polygons, "polygons reversed to orient the surface consistently");
  add(duplicated_points, "points duplicated to make non-manifold vertices manifold");
  return lines;
}

Soup_repair repair_and_orient(std::vector<Point_3>& points, std::vector<std::vector<std::size_t>>& polygons) {
  // The steps of PMP::repair_polygon_soup, in its order, called one by one for their counts.
  Soup_repair repair;
  const Kernel traits;
  repair.merged_points = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  repair.simplified_polygons = PMP::internal::simplify_polygons_in_polygon_soup(points, polygons, traits);
  repair.split_polygons = PMP::internal::split_pinched_polygons_in_polygon_soup(points, polygons, traits);
  repair.removed_invalid_polygons = PMP::internal::remove_invalid_polygons_in_polygon_soup(points, polygons);
  repair.removed_duplicate_polygons = PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons);
  repair.removed_isolated_points = PMP::remove_isolated_points_in_polygon_soup(points, polygons);
  const std::size_t before_orientation = points.size();
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(Orientation_counter(&repair)));
  repair.duplicated_points = points.size() - before_orientation;
  repair.non_manifold_edges = repair.cut_edges.size();
  return repair;
}

Read_report build_mesh(const Polygon_soup& soup, Mesh& mesh, Vertex_table* attributes,
                       const Read_options& options) {
  Read_report report;
  report.format = soup.format;
  report.input_points = soup.points.size();
  report.input_polygons = soup.number_of_polygons();
  if (is_polygon_mesh(soup)) {
    if (soup.indices.size() == 3 * soup.number_of_polygons()) {
      build_triangulated(soup.path, soup.points, triangles_of(soup), mesh);
    } else {
      report.triangulated_polygons = build_triangulated(soup.path, soup.points, polygons_of(soup), mesh);
    }
    if (attributes) copy_attributes(soup, mesh, true, *attributes);
    return report;
  }
  std::vector<std::vector<std::size_t>> polygons = polygons_of(soup);
  if (!options.allow_repair)
    throw file_error(soup.path, "not a manifold, consistently oriented mesh, and repair is disabled");

  std::vector<Point_3> points = soup.points;
  const Soup_repair repair = repair_and_orient(points, polygons);
  if (polygons.empty()) throw file_error(soup.path, "no faces left after removing degenerate polygons");
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw file_error(soup.path, "could not be repaired into a manifold mesh");
  report.triangulated_polygons = build_triangulated(soup.path, points, polygons, mesh);
  report.repaired = true;
  report.repairs = repair.describe();
  report.vertex_order_preserved = !repair.changes_vertices();
  if (attributes) copy_attributes(soup, mesh, report.vertex_order_preserved, *attributes);
  return report;
}

}  // namespace prominent::io::internal
