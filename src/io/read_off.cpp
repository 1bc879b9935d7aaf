// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// OFF reader: `[ST][C][N][4]OFF` headers, '#' comments, extra per-vertex and per-face values (colours,
// normals, texture coordinates) ignored. Binary and n-dimensional OFF are refused.

#include "polygon_soup.h"

namespace prominent::io::internal {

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

  soup.indices.reserve(3 * face_count);
  soup.offsets.reserve(face_count + 1);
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
