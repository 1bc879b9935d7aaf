// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Format dispatch and the validation every soup gets before it is turned into a mesh.

#include "polygon_soup.h"

#include <algorithm>
#include <cctype>
#include <cmath>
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
