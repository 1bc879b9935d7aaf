// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// STL reader, ASCII or binary (told apart by the binary size formula, since binary files often start
// with "solid" too). STL stores every triangle's corners separately: exactly equal corners are merged
// here, in order of first appearance, since that sharing is what the format leaves implicit.

#include "polygon_soup.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace prominent::io::internal {

namespace {

constexpr std::size_t binary_header_size = 84;    // 80-byte comment + triangle count
constexpr std::size_t binary_triangle_size = 50;  // normal, 3 corners (floats), attribute word

/// Merges exactly equal corners into shared points.
class Corner_welder {
 public:
  explicit Corner_welder(Polygon_soup& soup) : soup_(soup) {}

  /// returns the index of the point at (x, y, z), adding it if new.
  std::int64_t index_of(double x, double y, double z) {
    const Key key{x, y, z};
    const auto [it, is_new] = indices_.try_emplace(key, static_cast<std::int64_t>(soup_.points.size()));
    if (is_new) soup_.points.emplace_back(x, y, z);
    return it->second;
  }

 private:
  struct Key {
    double x, y, z;
    bool operator==(const Key& other) const {
      return std::memcmp(this, &other, sizeof(Key)) ==
             0;  // bitwise: NaN corners stay distinct per bit pattern
    }
  };
  struct Key_hash {
    std::size_t operator()(const Key& key) const {
      std::uint64_t bits[3];
      std::memcpy(bits, &key, sizeof(bits));
      std::uint64_t h = bits[0] * 0x9E3779B97F4A7C15ull;
      h = (h ^ (h >> 29) ^ bits[1]) * 0xBF58476D1CE4E5B9ull;
      h = (h ^ (h >> 31) ^ bits[2]) * 0x94D049BB133111EBull;
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };
  Polygon_soup& soup_;
  std::unordered_map<Key, std::int64_t, Key_hash> indices_;
};

/// reads a little-endian float.
float load_float(const char* p) {
  float value;
  std::memcpy(&value, p, sizeof(float));
  return value;
}

void read_binary(const File_buffer& file, std::size_t triangles, Polygon_soup& soup) {
  soup.format = "stl";
  Corner_welder welder(soup);
  soup.indices.reserve(3 * triangles);
  soup.offsets.reserve(triangles + 1);
  const char* record = file.begin() + binary_header_size;
  for (std::size_t t = 0; t < triangles; ++t, record += binary_triangle_size) {
    for (int corner = 0; corner < 3; ++corner) {
      const char* xyz = record + 12 * (corner + 1);
      soup.indices.push_back(welder.index_of(load_float(xyz), load_float(xyz + 4), load_float(xyz + 8)));
    }
    soup.end_polygon();
  }
}

void read_ascii(const std::string& path, const File_buffer& file, Polygon_soup& soup) {
  soup.format = "stl";
  Corner_welder welder(soup);
  Text_cursor cursor(file.begin(), file.end());
  bool in_facet = false;
  for (std::string_view token = cursor.next_token(); !token.empty(); token = cursor.next_token()) {
    const auto error = [&](const std::string& what) {
      return file_error(path, "line " + std::to_string(cursor.line_number(file.begin())) + ": " + what);
    };
    if (token == "facet") {
      if (in_facet) throw error("facet without endfacet");
      in_facet = true;
      cursor.skip_line();  // the stored normal is recomputed from the corners
    } else if (token == "vertex") {
      if (!in_facet) throw error("vertex outside a facet");
      double xyz[3];
      for (double& value : xyz) {
        const std::string_view number = cursor.next_token();
        if (number.empty()) throw file_error(path, "truncated: the file ends inside a facet");
        if (!parse_double(number, value)) throw error("invalid number '" + std::string(number) + "'");
      }
      soup.indices.push_back(welder.index_of(xyz[0], xyz[1], xyz[2]));
    } else if (token == "endfacet") {
      if (!in_facet) throw error("endfacet without facet");
      soup.end_polygon();
      in_facet = false;
    }
  }
  if (in_facet) throw file_error(path, "truncated: the file ends inside a facet");
}

}  // namespace

void read_stl(const std::string& path, Polygon_soup& soup) {
  const File_buffer file(path);
  if (file.size() >= binary_header_size) {
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, file.begin() + 80, sizeof(triangles));
    if (file.size() == binary_header_size + binary_triangle_size * std::size_t(triangles)) {
      read_binary(file, triangles, soup);
      return;
    }
  }
  const std::string_view start(file.begin(), std::min<std::size_t>(file.size(), 5));
  const std::string_view head(file.begin(), std::min<std::size_t>(file.size(), 512));
  if (start != "solid" || head.find('\0') != std::string_view::npos) {
    if (file.size() >= binary_header_size)
      throw file_error(path, "truncated or malformed binary STL: size does not match its triangle count");
    throw file_error(path, "not an STL file");
  }
  read_ascii(path, file, soup);
}

}  // namespace prominent::io::internal
