// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// OBJ reader: `v` and `f` lines (`f a`, `a/b`, `a//c`, `a/b/c`, negative = relative indices); vertex
// colours written as `v x y z r g b` are kept; normals, texture coordinates, groups and materials ignored.

#include "polygon_soup.h"

#include <cmath>

namespace prominent::io::internal {

namespace {

/// converts a colour channel in [0, 1] to a byte.
std::uint8_t to_byte(double channel) {
  const double clamped = channel < 0 ? 0 : channel > 1 ? 1 : channel;
  return static_cast<std::uint8_t>(std::lround(clamped * 255));
}

}  // namespace

void read_obj(const std::string& path, Polygon_soup& soup) {
  const File_buffer file(path);
  Text_cursor cursor(file.begin(), file.end(), '#');
  soup.format = "obj";
  soup.index_base = 1;
  std::vector<std::array<std::uint8_t, 3>> colors;
  bool every_vertex_has_color = true;
  while (cursor.skip_whitespace()) {
    const std::string_view keyword = cursor.next_token_on_line();
    const auto error = [&](const std::string& what) {
      return file_error(path, "line " + std::to_string(cursor.line_number(file.begin())) + ": " + what);
    };
    if (keyword == "v") {
      double values[7];
      int count = 0;
      for (std::string_view token = cursor.next_token_on_line(); !token.empty();
           token = cursor.next_token_on_line()) {
        if (count == 7) throw error("too many values on a vertex line");
        if (!parse_double(token, values[count])) throw error("invalid number '" + std::string(token) + "'");
        ++count;
      }
      if (count < 3) throw error("vertex with fewer than 3 coordinates");
      soup.points.emplace_back(values[0], values[1], values[2]);
      if (count == 6) {
        colors.push_back({to_byte(values[3]), to_byte(values[4]), to_byte(values[5])});
      } else {
        every_vertex_has_color = false;
      }
    } else if (keyword == "f") {
      const std::int64_t defined = static_cast<std::int64_t>(soup.points.size());
      for (std::string_view token = cursor.next_token_on_line(); !token.empty();
           token = cursor.next_token_on_line()) {
        std::int64_t index = 0;
        if (!parse_integer(token.substr(0, token.find('/')), index) || index == 0)
          throw error("invalid face index '" + std::string(token) + "'");
        if (index < 0) {
          if (index < -defined)  // not -index > defined: -INT64_MIN overflows
            throw error("relative face index " + std::to_string(index) + " reaches before the first vertex");
          index += defined;  // -1 is the last vertex defined so far
        } else {
          index -= 1;
        }
        soup.indices.push_back(index);
      }
      soup.end_polygon();
    }
    cursor.skip_line();
  }
  if (every_vertex_has_color && !colors.empty()) soup.attributes.colors = std::move(colors);
}

}  // namespace prominent::io::internal
