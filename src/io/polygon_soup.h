// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_IO_POLYGON_SOUP_H
#define PROMINENT_SRC_IO_POLYGON_SOUP_H

// Internal to src/io/: the polygon soup every reader produces, the file buffer the readers parse and
// the steps between a soup and a mesh. Nothing here is installed.

#include <prominent/io/mesh_io.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace prominent::io::internal {

/// Points and polygons exactly as stored in a file (indices are 0-based, not yet validated).
struct Polygon_soup {
  std::string path;
  std::string format;  ///< as in `Read_report::format`
  std::vector<Point_3> points;
  std::vector<std::int64_t> indices;    ///< all polygons, concatenated
  std::vector<std::size_t> offsets{0};  ///< polygon i is indices[offsets[i], offsets[i + 1])
  int index_base = 0;                   ///< how the file numbers vertices and faces (OBJ: 1), for messages
  Vertex_table attributes;              ///< PLY vertex properties other than x y z
  std::vector<std::string> notes;       ///< how the file was decoded, when that is worth saying

  /// returns the number of polygons.
  std::size_t number_of_polygons() const { return offsets.size() - 1; }
  /// returns the number of vertices of polygon `i`.
  std::size_t polygon_size(std::size_t i) const { return offsets[i + 1] - offsets[i]; }
  /// closes the polygon made of the indices appended since the previous one.
  void end_polygon() { offsets.push_back(indices.size()); }
};

/// A whole file mapped read-only into memory; throws `Mesh_io_error` if it cannot be opened or is empty.
class File_buffer {
 public:
  explicit File_buffer(const std::string& path);
  ~File_buffer();
  File_buffer(const File_buffer&) = delete;
  File_buffer& operator=(const File_buffer&) = delete;

  const char* begin() const { return data_; }
  const char* end() const { return data_ + size_; }
  std::size_t size() const { return size_; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

/// returns a `Mesh_io_error` whose message is "`path`: `what`".
Mesh_io_error file_error(const std::string& path, const std::string& what);

/// A cursor over text: whitespace-separated tokens, optional comments to the end of the line.
class Text_cursor {
 public:
  Text_cursor(const char* begin, const char* end, char comment = '\0')
      : position_(begin), end_(end), comment_(comment) {}

  /// skips spaces, tabs, carriage returns and comments, but not newlines; returns true at a newline or the
  /// end.
  bool skip_blanks();
  /// skips whitespace including newlines, and comments; returns false at the end.
  bool skip_whitespace();
  /// moves past the next newline.
  void skip_line();
  /// returns the next token of the current line (empty at a newline or the end).
  std::string_view next_token_on_line();
  /// returns the next token, crossing newlines (empty at the end).
  std::string_view next_token();
  /// reads a number anywhere ahead; returns false if the next token is missing or not a number.
  bool read_double(double& value);
  /// reads an integer anywhere ahead; returns false if the next token is missing or not an integer.
  bool read_integer(std::int64_t& value);
  /// returns the 1-based line number of the cursor (counted on demand).
  std::size_t line_number(const char* begin) const;

  const char* position() const { return position_; }
  bool at_end() const { return position_ == end_; }

 private:
  const char* position_;
  const char* end_;
  char comment_;
};

/// parses a decimal number; returns false unless all of `token` is one.
bool parse_double(std::string_view token, double& value);
/// parses a decimal integer; returns false unless all of `token` is one.
bool parse_integer(std::string_view token, std::int64_t& value);

/// reads the polygon soup of a PLY, OFF, OBJ or STL file (without validating it).
void read_ply(const std::string& path, Polygon_soup& soup);
void read_off(const std::string& path, Polygon_soup& soup);
void read_obj(const std::string& path, Polygon_soup& soup);
void read_stl(const std::string& path, Polygon_soup& soup);

/// throws unless every point of `soup` is finite and every polygon valid (with at least one polygon).
void validate(const Polygon_soup& soup);

/// reads the file by its extension and validates it: finite coordinates, indices in range, polygons of
/// at least 3 vertices, at least one polygon. Throws `Mesh_io_error`.
Polygon_soup read_polygon_soup(const std::string& path);

/// returns the number of vertices whose polygons do not form a single fan (a path or a cycle of polygons
/// through shared edges, each edge shared by at most two).
std::size_t count_non_manifold_vertices(const Polygon_soup& soup);
/// returns what `CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh` returns, in linear time
/// after a sort.
bool is_polygon_mesh(const Polygon_soup& soup);

/// builds `mesh` from polygons that form a valid polygon mesh (`is_polygon_mesh`, or CGAL's
/// `is_polygon_soup_a_polygon_mesh`): the mesh `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh`
/// makes, with the same indices and links, in time linear in the number of corners (CGAL's is quadratic in
/// the degree of a vertex).
void make_polygon_mesh(const std::vector<Point_3>& points,
                       const std::vector<std::array<std::size_t, 3>>& triangles, Mesh& mesh);
void make_polygon_mesh(const std::vector<Point_3>& points,
                       const std::vector<std::vector<std::size_t>>& polygons, Mesh& mesh);

/// What the repair of a soup changed, one count per step of CGAL's `repair_polygon_soup` and
/// `orient_polygon_soup`.
struct Soup_repair {
  std::size_t merged_points = 0;             ///< duplicate points merged into one
  std::size_t simplified_polygons = 0;       ///< polygons that lost repeated consecutive vertices
  std::size_t split_polygons = 0;            ///< pinched polygons split in several
  std::size_t removed_invalid_polygons = 0;  ///< polygons left with fewer than 3 vertices
  std::size_t removed_duplicate_polygons = 0;
  std::size_t removed_isolated_points = 0;
  std::size_t reversed_polygons = 0;   ///< polygons whose orientation was flipped
  std::size_t non_manifold_edges = 0;  ///< edges shared by more than two polygons (or misoriented)
  std::size_t duplicated_points = 0;   ///< points duplicated to make edges and vertices manifold
  std::set<std::pair<std::size_t, std::size_t>> cut_edges;  ///< the edges counted in `non_manifold_edges`

  /// returns one line per step that changed something.
  std::vector<std::string> describe() const;
  /// returns true if the vertices after the repair are not those of the input, in order.
  bool changes_vertices() const { return merged_points + removed_isolated_points + duplicated_points > 0; }
};

/// repairs and orients `points` and `polygons` in place; returns what it changed.
Soup_repair repair_and_orient(std::vector<Point_3>& points, std::vector<std::vector<std::size_t>>& polygons);

/// converts `soup` into `mesh` (triangulated), repairing it if it is not a valid oriented manifold mesh;
/// copies the attributes of the soup (remapped after a repair) into `attributes` when given.
Read_report build_mesh(const Polygon_soup& soup, Mesh& mesh, Vertex_table* attributes,
                       const Read_options& options);

}  // namespace prominent::io::internal

#endif  // PROMINENT_SRC_IO_POLYGON_SOUP_H
