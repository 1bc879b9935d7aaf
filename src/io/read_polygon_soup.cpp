// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Format dispatch and the validation every soup gets before it is turned into a mesh.

#include "polygon_soup.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace prominent::io::internal {

namespace {

/// returns the lower-case extension of `path` with its dot ("" if none).
std::string extension_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// returns "x", "y" or "z" for the first non-finite coordinate of `p`.
const char* non_finite_coordinate(const Point_3& p) {
  if (!std::isfinite(p.x())) return "x";
  if (!std::isfinite(p.y())) return "y";
  if (!std::isfinite(p.z())) return "z";
  return nullptr;
}

}  // namespace

void validate(const Polygon_soup& soup) {
  const std::int64_t base = soup.index_base;
  if (soup.points.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw file_error(soup.path, "too many vertices (" + std::to_string(soup.points.size()) + ")");
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    if (const char* axis = non_finite_coordinate(soup.points[v])) {
      const Point_3& p = soup.points[v];
      std::ostringstream what;
      what << "vertex " << v + base << " has a non-finite " << axis << " coordinate (" << p.x() << " "
           << p.y() << " " << p.z() << ")";
      throw file_error(soup.path, what.str());
    }
  }
  if (soup.number_of_polygons() == 0)
    throw file_error(soup.path, "no faces: the file has " + std::to_string(soup.points.size()) +
                                    " vertices and no polygons (a point cloud is not a mesh)");
  const std::int64_t count = static_cast<std::int64_t>(soup.points.size());
  for (std::size_t f = 0; f < soup.number_of_polygons(); ++f) {
    const std::size_t size = soup.polygon_size(f);
    if (size < 3)
      throw file_error(soup.path, "face " + std::to_string(f + base) + " has " + std::to_string(size) +
                                      " vertices; a face needs at least 3");
    for (std::size_t k = soup.offsets[f]; k < soup.offsets[f + 1]; ++k) {
      const std::int64_t index = soup.indices[k];
      if (index < 0)
        throw file_error(soup.path, "face " + std::to_string(f + base) + " has the negative vertex index " +
                                        std::to_string(index + base));
      if (index >= count)
        throw file_error(soup.path, "face " + std::to_string(f + base) + " refers to vertex " +
                                        std::to_string(index + base) + " but there are only " +
                                        std::to_string(count) + " vertices");
    }
  }
}

namespace {

/// returns the vertex count of a PLY header ("element vertex N"), 0 if none.
std::size_t ply_vertex_count(const File_buffer& file) {
  Text_cursor cursor(file.begin(), file.end());
  if (cursor.next_token_on_line() != "ply") return 0;
  while (!cursor.at_end()) {
    cursor.skip_line();
    const std::string_view keyword = cursor.next_token_on_line();
    if (keyword == "end_header") break;
    std::int64_t count = 0;
    if (keyword == "element" && cursor.next_token_on_line() == "vertex" &&
        parse_integer(cursor.next_token_on_line(), count) && count > 0)
      return static_cast<std::size_t>(count);
  }
  return 0;
}

/// returns the vertex count of an OFF header, 0 if it has none.
std::size_t off_vertex_count(const File_buffer& file) {
  Text_cursor cursor(file.begin(), file.end(), '#');
  cursor.next_token();  // the keyword
  std::int64_t count = 0;
  return parse_integer(cursor.next_token(), count) && count > 0 ? static_cast<std::size_t>(count) : 0;
}

/// returns the number of lines starting with "v " or "v\t" (OBJ vertices).
std::size_t obj_vertex_count(const File_buffer& file) {
  std::size_t count = 0;
  for (const char* line = file.begin(); line < file.end();) {
    while (line < file.end() && (*line == ' ' || *line == '\t')) ++line;
    if (file.end() - line > 1 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t')) ++count;
    const void* newline = std::memchr(line, '\n', static_cast<std::size_t>(file.end() - line));
    line = newline ? static_cast<const char*>(newline) + 1 : file.end();
  }
  return count;
}

/// returns half the triangle count of an STL file (binary: its header; ASCII: its `endfacet`s).
std::size_t stl_vertex_count(const File_buffer& file) {
  constexpr std::size_t binary_header_size = 84, binary_triangle_size = 50;
  if (file.size() >= binary_header_size) {
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, file.begin() + 80, sizeof(triangles));
    if (file.size() == binary_header_size + binary_triangle_size * std::size_t(triangles))
      return triangles / 2;
  }
  const std::string_view text(file.begin(), file.size());
  std::size_t facets = 0;
  for (std::size_t at = text.find("endfacet"); at != std::string_view::npos;
       at = text.find("endfacet", at + 8))
    ++facets;
  return facets / 2;
}

}  // namespace

Polygon_soup read_polygon_soup(const std::string& path) {
  Polygon_soup soup;
  soup.path = path;
  const std::string extension = extension_of(path);
  if (extension == ".ply") {
    read_ply(path, soup);
  } else if (extension == ".off") {
    read_off(path, soup);
  } else if (extension == ".obj") {
    read_obj(path, soup);
  } else if (extension == ".stl") {
    read_stl(path, soup);
  } else if (extension.empty()) {
    throw file_error(path, "no file extension to tell the format (expected .ply, .off, .obj or .stl)");
  } else {
    throw file_error(path, "unknown file extension '" + extension + "' (expected .ply, .off, .obj or .stl)");
  }
  validate(soup);
  return soup;
}

}  // namespace prominent::io::internal

namespace prominent::io {

std::size_t declared_vertex_count(const std::string& path) {
  // A count the file cannot hold (three one-byte coordinates per vertex at the least) is not an answer:
  // the reader refuses such a file with its own message.
  constexpr std::size_t smallest_vertex = 3;
  try {
    const internal::File_buffer file(path);
    const std::string extension = internal::extension_of(path);
    const auto if_possible = [&](std::size_t count) {
      return count <= file.size() / smallest_vertex ? count : 0;
    };
    if (extension == ".ply") return if_possible(internal::ply_vertex_count(file));
    if (extension == ".off") return if_possible(internal::off_vertex_count(file));
    if (extension == ".obj") return internal::obj_vertex_count(file);
    if (extension == ".stl") return internal::stl_vertex_count(file);
  } catch (const Mesh_io_error&) {
    // unreadable: the reader will say why
  }
  return 0;
}

}  // namespace prominent::io
