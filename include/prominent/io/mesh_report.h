// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_IO_MESH_REPORT_H
#define PROMINENT_IO_MESH_REPORT_H

// What a mesh file contains and what is wrong with it, for `prominent info` (compiled in src/io/,
// target prominent::io). Counted twice: on the polygon soup exactly as stored, and on the triangle mesh
// `read_mesh` makes of it (after triangulation and, if the soup needed it, repair).

#include <prominent/io/mesh_io.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace prominent::io {

/// An axis-aligned box; `min` > `max` when it holds no point.
struct Bounding_box {
  std::array<double, 3> min{0, 0, 0};
  std::array<double, 3> max{0, 0, 0};
};

/// Counts on the polygon soup as stored in the file. Edges are unordered pairs of consecutive polygon
/// vertices; components are sets of polygons connected through shared vertices.
struct Soup_statistics {
  std::size_t points = 0;
  std::size_t polygons = 0;
  std::size_t larger_polygons = 0;  ///< polygons of more than 3 vertices
  std::size_t edges = 0;
  std::size_t border_edges = 0;        ///< edges of exactly one polygon
  std::size_t non_manifold_edges = 0;  ///< edges of more than two polygons
  std::size_t inconsistent_edges = 0;  ///< edges of two polygons that traverse it in the same direction
  std::size_t non_manifold_vertices =
      0;  ///< vertices whose polygons do not form one fan (or share a non-manifold edge)
  std::size_t connected_components = 0;
  std::size_t degenerate_polygons = 0;  ///< a repeated vertex or collinear points (exact predicate)
  std::size_t duplicate_polygons = 0;   ///< polygons with the vertex set of an earlier one
  std::size_t isolated_points = 0;      ///< points used by no polygon
  std::size_t duplicate_points = 0;     ///< points at exactly the position of an earlier one
  Bounding_box bounding_box;
};

/// Counts on the triangle mesh built from the soup. Components are connected through edges.
struct Mesh_statistics {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t edges = 0;
  std::size_t border_edges = 0;
  std::size_t boundary_loops = 0;
  std::size_t connected_components = 0;
  std::size_t non_manifold_vertices = 0;
  std::size_t degenerate_faces = 0;  ///< `CGAL::Polygon_mesh_processing::is_degenerate_triangle_face`
  std::size_t duplicate_faces = 0;   ///< faces with the vertices of an earlier one
  std::size_t isolated_vertices = 0;
  std::size_t duplicate_points = 0;
  Bounding_box bounding_box;
  double median_edge_length = 0;  ///< l, the mesh scale lengths are given in
  double noise = 0;               ///< the noise along the normals, in units of l (`Scan_estimates::noise`)
  double isotropic_noise = 0;     ///< `Scan_estimates::isotropic_noise`
  double noise_anisotropy = 1;    ///< `Scan_estimates::noise_anisotropy`, 1 where not measured
  double noise_anisotropy_error = 0;  ///< `Scan_estimates::noise_anisotropy_error`
  bool is_noise_anisotropic = false;  ///< `Scan_estimates::is_noise_anisotropic`
  /// the relief's feature scale in units of l, 0 when not measured (`Scan_estimates::feature_scale`)
  double feature_scale = 0;
  /// the radius of the jets it was measured with, in l; 0: 2 rings (`Scan_estimates::feature_jet_radius`)
  double feature_jet_radius = 0;
};

/// Everything `prominent info` prints about one file.
struct Mesh_report {
  std::string path;
  std::string format;              ///< as in `Read_report::format`
  std::vector<std::string> notes;  ///< how the file was decoded (triangle strips, ...)
  Soup_statistics soup;
  Read_report read;  ///< what `read_mesh` did to turn the soup into the mesh
  Mesh_statistics mesh;
  std::vector<std::string> full_repair;  ///< what CGAL's repair and orientation would change in the soup
  std::vector<std::string> problems;     ///< one line per thing wrong with the file; empty if nothing is
};

/// reads `path` and counts what it contains. Throws `Mesh_io_error` as `read_mesh` does.
Mesh_report compute_mesh_report(const std::string& path);

/// returns the number of faces of `mesh` whose vertices are collinear or repeated (CGAL's exact
/// `is_degenerate_triangle_face`).
std::size_t count_degenerate_faces(const Mesh& mesh);

/// returns `report` as a JSON document (object keys as the member names above).
std::string write_mesh_report_json(const Mesh_report& report);

}  // namespace prominent::io

#endif  // PROMINENT_IO_MESH_REPORT_H
