// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The counts of `prominent info`, on the soup as stored and on the mesh read_mesh makes of it.

#include <prominent/core/scan_estimates.h>
#include <prominent/io/mesh_report.h>

#include "polygon_soup.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>
#include <numeric>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace prominent::io {

namespace {

using internal::Polygon_soup;

/// returns the box around `points`.
template <typename PointRange>
Bounding_box bounding_box_of(const PointRange& points) {
  Bounding_box box;
  box.min.fill(std::numeric_limits<double>::infinity());
  box.max.fill(-std::numeric_limits<double>::infinity());
  for (const Point_3& p : points) {
    for (int k = 0; k < 3; ++k) {
      box.min[k] = std::min(box.min[k], p[k]);
      box.max[k] = std::max(box.max[k], p[k]);
    }
  }
  return box;
}

/// returns how many points are at exactly the position of another one.
template <typename PointRange>
std::size_t count_duplicate_points(const PointRange& range) {
  std::vector<Point_3> points(range.begin(), range.end());
  std::sort(points.begin(), points.end());
  return static_cast<std::size_t>(points.end() - std::unique(points.begin(), points.end()));
}

/// returns how many of the index lists `polygons[i]` have the vertex set of an earlier one.
std::size_t count_duplicate_polygons(std::vector<std::vector<std::size_t>> polygons) {
  for (auto& polygon : polygons) std::sort(polygon.begin(), polygon.end());
  std::sort(polygons.begin(), polygons.end());
  return static_cast<std::size_t>(polygons.end() - std::unique(polygons.begin(), polygons.end()));
}

/// returns true if polygon `f` of `soup` repeats a vertex or has all its points on one line.
bool is_degenerate_polygon(const Polygon_soup& soup, std::size_t f) {
  const auto first = soup.indices.begin() + static_cast<std::ptrdiff_t>(soup.offsets[f]);
  const auto last = soup.indices.begin() + static_cast<std::ptrdiff_t>(soup.offsets[f + 1]);
  std::vector<std::int64_t> sorted(first, last);
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return true;
  const Point_3& p = soup.points[static_cast<std::size_t>(*first)];
  const auto other =
      std::find_if(first, last, [&](std::int64_t i) { return soup.points[std::size_t(i)] != p; });
  if (other == last) return true;
  const Point_3& q = soup.points[static_cast<std::size_t>(*other)];
  return std::all_of(first, last,
                     [&](std::int64_t i) { return CGAL::collinear(p, q, soup.points[std::size_t(i)]); });
}

/// A union-find over indices, for connected components.
class Disjoint_sets {
 public:
  explicit Disjoint_sets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::size_t(0));
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
};

/// counts the edges of the soup by kind.
void count_soup_edges(const Polygon_soup& soup, Soup_statistics& statistics) {
  struct Edge {
    std::int64_t low, high;
    bool is_forward;
    bool operator<(const Edge& other) const { return low != other.low ? low < other.low : high < other.high; }
  };
  std::vector<Edge> edges;
  edges.reserve(soup.indices.size());
  for (std::size_t f = 0; f < soup.number_of_polygons(); ++f) {
    const std::size_t n = soup.polygon_size(f);
    for (std::size_t k = 0; k < n; ++k) {
      const std::int64_t a = soup.indices[soup.offsets[f] + k],
                         b = soup.indices[soup.offsets[f] + (k + 1) % n];
      if (a != b) edges.push_back(Edge{std::min(a, b), std::max(a, b), a < b});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].low == edges[i].low && edges[j].high == edges[i].high) ++j;
    ++statistics.edges;
    if (j - i == 1) ++statistics.border_edges;
    if (j - i > 2) ++statistics.non_manifold_edges;
    if (j - i == 2 && edges[i].is_forward == edges[i + 1].is_forward) ++statistics.inconsistent_edges;
    i = j;
  }
}

/// counts what is in the soup as stored.
Soup_statistics compute_soup_statistics(const Polygon_soup& soup,
                                        const std::vector<std::vector<std::size_t>>& polygons) {
  Soup_statistics statistics;
  statistics.points = soup.points.size();
  statistics.polygons = soup.number_of_polygons();
  std::vector<bool> is_used(soup.points.size(), false);
  Disjoint_sets components(soup.points.size());
  for (std::size_t f = 0; f < soup.number_of_polygons(); ++f) {
    if (soup.polygon_size(f) > 3) ++statistics.larger_polygons;
    if (is_degenerate_polygon(soup, f)) ++statistics.degenerate_polygons;
    const std::size_t first = std::size_t(soup.indices[soup.offsets[f]]);
    for (std::size_t k = soup.offsets[f]; k < soup.offsets[f + 1]; ++k) {
      is_used[std::size_t(soup.indices[k])] = true;
      components.join(std::size_t(soup.indices[k]), first);
    }
  }
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    if (!is_used[v]) {
      ++statistics.isolated_points;
    } else if (components.find(v) == v) {
      ++statistics.connected_components;
    }
  }
  count_soup_edges(soup, statistics);
  statistics.non_manifold_vertices = internal::count_non_manifold_vertices(soup);
  statistics.duplicate_polygons = count_duplicate_polygons(polygons);
  statistics.duplicate_points = count_duplicate_points(soup.points);
  statistics.bounding_box = bounding_box_of(soup.points);
  return statistics;
}

/// counts what is in the mesh.
Mesh_statistics compute_mesh_statistics(Mesh& mesh) {
  Mesh_statistics statistics;
  statistics.vertices = mesh.number_of_vertices();
  statistics.faces = mesh.number_of_faces();
  statistics.edges = mesh.number_of_edges();
  for (const auto e : mesh.edges())
    if (mesh.is_border(e)) ++statistics.border_edges;
  std::vector<bool> is_visited(mesh.number_of_halfedges(), false);
  for (const auto h : mesh.halfedges()) {
    if (!mesh.is_border(h) || is_visited[h.idx()]) continue;
    ++statistics.boundary_loops;
    for (auto g = h; !is_visited[g.idx()]; g = mesh.next(g)) is_visited[g.idx()] = true;
  }
  auto component = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:prominent_component", 0).first;
  statistics.connected_components = PMP::connected_components(mesh, component);
  mesh.remove_property_map(component);
  std::vector<std::vector<std::size_t>> faces;
  faces.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces()) {
    std::vector<std::size_t> face;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) face.push_back(v.idx());
    faces.push_back(std::move(face));
  }
  statistics.duplicate_faces = count_duplicate_polygons(std::move(faces));
  statistics.degenerate_faces = count_degenerate_faces(mesh);
  std::vector<Point_3> points;
  points.reserve(mesh.number_of_vertices());
  for (const auto v : mesh.vertices()) {
    if (mesh.is_isolated(v)) ++statistics.isolated_vertices;
    points.push_back(mesh.point(v));
  }
  std::vector<Mesh::Halfedge_index> umbrellas;  // one halfedge per umbrella of each non-manifold vertex
  PMP::non_manifold_vertices(mesh, std::back_inserter(umbrellas));
  std::vector<Mesh::Vertex_index> pinched;
  for (const auto h : umbrellas) pinched.push_back(mesh.target(h));
  std::sort(pinched.begin(), pinched.end());
  statistics.non_manifold_vertices =
      static_cast<std::size_t>(std::unique(pinched.begin(), pinched.end()) - pinched.begin());
  statistics.duplicate_points = count_duplicate_points(points);
  statistics.bounding_box = bounding_box_of(points);
  if (mesh.number_of_faces() > 0) {
    const Array_mesh flat = to_array_mesh(mesh);
    statistics.median_edge_length = flat.median_edge_length;
    Scan_estimate_settings settings;
    settings.is_feature_scale_wanted = true;
    const Scan_estimates estimates = core::estimate_scan(flat, settings);
    statistics.noise = estimates.noise;
    statistics.isotropic_noise = estimates.isotropic_noise;
    statistics.noise_anisotropy = estimates.noise_anisotropy;
    statistics.noise_anisotropy_error = estimates.noise_anisotropy_error;
    statistics.is_noise_anisotropic = estimates.is_noise_anisotropic;
    statistics.feature_scale = estimates.feature_scale;
    statistics.feature_jet_radius = estimates.feature_jet_radius;
  }
  return statistics;
}

/// lists what is wrong with the file, one line per kind of problem.
std::vector<std::string> list_problems(const Mesh_report& report) {
  std::vector<std::string> problems;
  const auto add = [&](std::size_t count, const std::string& what) {
    if (count > 0) problems.push_back(std::to_string(count) + " " + what);
  };
  const Soup_statistics& soup = report.soup;
  const Mesh_statistics& mesh = report.mesh;
  if (report.read.repaired)
    problems.push_back("not a manifold, consistently oriented mesh as stored: reading repairs it");
  if (!report.read.vertex_order_preserved)
    problems.push_back("the repair changes the vertices: their order and count differ from the file");
  add(soup.non_manifold_vertices, "non-manifold vertices");
  add(soup.non_manifold_edges, "non-manifold edges (more than two faces)");
  add(soup.inconsistent_edges, "edges between inconsistently oriented faces");
  add(soup.duplicate_points, "duplicate points");
  add(soup.degenerate_polygons, "degenerate faces");
  add(soup.duplicate_polygons, "duplicate faces");
  add(soup.isolated_points, "isolated vertices");
  if (mesh.border_edges > 0)
    problems.push_back("open surface: " + std::to_string(mesh.border_edges) + " border edges in " +
                       std::to_string(mesh.boundary_loops) + " boundary loops");
  if (mesh.connected_components > 1)
    problems.push_back(std::to_string(mesh.connected_components) + " connected components");
  return problems;
}

}  // namespace

std::size_t count_degenerate_faces(const Mesh& mesh) {
  std::size_t count = 0;
  for (const auto f : mesh.faces()) count += PMP::is_degenerate_triangle_face(f, mesh) ? 1 : 0;
  return count;
}

Mesh_report compute_mesh_report(const std::string& path) {
  const Polygon_soup soup = internal::read_polygon_soup(path);
  Mesh_report report;
  report.path = path;
  report.format = soup.format;
  report.notes = soup.notes;
  std::vector<std::vector<std::size_t>> polygons(soup.number_of_polygons());
  for (std::size_t f = 0; f < polygons.size(); ++f)
    for (std::size_t k = soup.offsets[f]; k < soup.offsets[f + 1]; ++k)
      polygons[f].push_back(std::size_t(soup.indices[k]));
  report.soup = compute_soup_statistics(soup, polygons);

  Mesh mesh;
  report.read = internal::build_mesh(soup, mesh, nullptr, Read_options{});
  report.mesh = compute_mesh_statistics(mesh);

  std::vector<Point_3> points = soup.points;
  report.full_repair = internal::repair_and_orient(points, polygons).describe();
  report.problems = list_problems(report);
  return report;
}

// The JSON of the report: each struct an object whose keys are its members' names.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Bounding_box, min, max)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Soup_statistics, points, polygons, larger_polygons, edges, border_edges,
                                   non_manifold_edges, inconsistent_edges, non_manifold_vertices,
                                   connected_components, degenerate_polygons, duplicate_polygons,
                                   isolated_points, duplicate_points, bounding_box)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Read_report, format, input_points, input_polygons, triangulated_polygons,
                                   repaired, vertex_order_preserved, repairs)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Mesh_statistics, vertices, faces, edges, border_edges, boundary_loops,
                                   connected_components, non_manifold_vertices, degenerate_faces,
                                   duplicate_faces, isolated_vertices, duplicate_points, bounding_box,
                                   median_edge_length, noise, isotropic_noise, noise_anisotropy,
                                   noise_anisotropy_error, is_noise_anisotropic, feature_scale,
                                   feature_jet_radius)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Mesh_report, path, format, notes, soup, read, mesh, full_repair, problems)

std::string write_mesh_report_json(const Mesh_report& report) {
  return nlohmann::json(report).dump(2);
}

}  // namespace prominent::io
