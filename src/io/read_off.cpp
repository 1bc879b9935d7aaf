// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// OFF reader: `[ST][C][N][4]OFF` headers, '#' comments, extra per-vertex and per-face values (colours,
// normals, texture coordinates) ignored. Binary and n-dimensional OFF are refused.

#include "polygon_soup.h"

#include <algorithm>

namespace prominent::io::internal {

namespace {

/// returns the error for a header declaring `declared` `what` where the rest of the file has room for
/// at most `room`.
Mesh_io_error truncated_by_size(const std::string& path, const std::string& what, std::size_t declared,
                                std::size_t room) {
  return file_error(path, "truncated: the header declares " + std::to_string(declared) + " " + what +
                              " but the file holds at most " + std::to_string(room));
}

}  // namespace

void read_off(const std::string& path, Polygon_soup& soup) {
  const File_buffer file(path);
  Text_cursor cursor(file.begin(), file.end(), '#');
  soup.format = "off";
  const std::string keyword(cursor.next_token());
  const std::size_t suffix = keyword.size() >= 3 ? keyword.size() - 3 : 0;
  if (keyword.size() < 3 || keyword.compare(suffix, 3, "OFF") != 0)
    throw file_error(path, "not an OFF file (no OFF keyword)");
  const std::string prefix = keyword.substr(0, suffix);
  if (prefix.find('n') != std::string::npos) throw file_error(path, "n-dimensional OFF is not supported");
  if (prefix.find_first_not_of("STCN4") != std::string::npos)
    throw file_error(path, "unknown OFF variant '" + keyword + "'");
  const bool homogeneous = prefix.find('4') != std::string::npos;

  const auto truncated = [&](const std::string& what) {
    return file_error(path, "truncated: the file ends " + what);
  };
  std::int64_t counts[3] = {0, 0, 0};
  const std::string_view first = cursor.next_token();
  if (first == "BINARY") throw file_error(path, "binary OFF is not supported");
  if (!parse_integer(first, counts[0]) || !cursor.read_integer(counts[1]))
    throw file_error(path, "OFF header lacks the vertex and face counts");
  cursor.skip_line();  // the edge count, when present, is not used
  if (counts[0] < 0 || counts[1] < 0)
    throw file_error(path, "negative vertex or face count in the OFF header");
  const std::size_t vertex_count = static_cast<std::size_t>(counts[0]);
  const std::size_t face_count = static_cast<std::size_t>(counts[1]);
  // Before anything is allocated: a vertex takes at least 3 (or 4) one-character numbers and their
  // separators, a face at least its count and a separator.
  const auto bytes_left = [&] { return static_cast<std::size_t>(file.end() - cursor.position()) + 1; };
  const std::size_t smallest_vertex = homogeneous ? 8 : 6;
  if (vertex_count > bytes_left() / smallest_vertex)
    throw truncated_by_size(path, "vertices", vertex_count, bytes_left() / smallest_vertex);

  soup.points.reserve(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    double xyz[4] = {0, 0, 0, 1};
    for (int k = 0; k < (homogeneous ? 4 : 3); ++k) {
      const std::string_view token = cursor.next_token();
      if (token.empty())
        throw truncated("in vertex " + std::to_string(v) + " of the " + std::to_string(vertex_count) +
                        " the header declares");
      if (!parse_double(token, xyz[k]))
        throw file_error(path, "invalid number '" + std::string(token) + "' in vertex " + std::to_string(v));
    }
    soup.points.emplace_back(xyz[0] / xyz[3], xyz[1] / xyz[3], xyz[2] / xyz[3]);
    cursor.skip_line();
  }

  constexpr std::size_t smallest_face = 2, smallest_triangle = 8;  // "0\n", "3 0 1 2\n"
  if (face_count > bytes_left() / smallest_face)
    throw truncated_by_size(path, "faces", face_count, bytes_left() / smallest_face);
  // as many triangles as the file can hold, at most
  soup.indices.reserve(3 * std::min(face_count, bytes_left() / smallest_triangle));
  soup.offsets.reserve(std::min(face_count, bytes_left() / smallest_face) + 1);
  for (std::size_t f = 0; f < face_count; ++f) {
    const auto in_face = [&] {
      return "in face " + std::to_string(f) + " of the " + std::to_string(face_count) +
             " the header declares";
    };
    std::int64_t size = 0;
    const std::string_view size_token = cursor.next_token();
    if (size_token.empty()) throw truncated(in_face());
    if (!parse_integer(size_token, size) || size < 0)
      throw file_error(path,
                       "invalid vertex count '" + std::string(size_token) + "' in face " + std::to_string(f));
    for (std::int64_t k = 0; k < size; ++k) {
      const std::string_view token = cursor.next_token_on_line();
      std::int64_t index = 0;
      if (token.empty()) {
        if (cursor.at_end()) throw truncated(in_face());
        throw file_error(
            path, "face " + std::to_string(f) + " has fewer indices than its count " + std::to_string(size));
      }
      if (!parse_integer(token, index))
        throw file_error(path, "invalid index '" + std::string(token) + "' in face " + std::to_string(f));
      soup.indices.push_back(index);
    }
    soup.end_polygon();
    cursor.skip_line();
  }
}

}  // namespace prominent::io::internal
