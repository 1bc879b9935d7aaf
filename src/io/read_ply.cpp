// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// PLY reader: ASCII and binary of either byte order, any scalar types, faces as index lists or as
// `tristrips` (which CGAL 5.5's reader drops silently). The file is memory-mapped and decoded in one
// pass with a switch per value, without per-element virtual calls: CGAL's reader takes ~1.5 s for a
// million vertices.

#include "polygon_soup.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <optional>

namespace prominent::io::internal {

namespace {

enum class Scalar_type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

/// returns the size in bytes of a value of type `type`.
std::size_t size_of(Scalar_type type) {
  switch (type) {
    case Scalar_type::int8:
    case Scalar_type::uint8:
      return 1;
    case Scalar_type::int16:
    case Scalar_type::uint16:
      return 2;
    case Scalar_type::int32:
    case Scalar_type::uint32:
    case Scalar_type::float32:
      return 4;
    case Scalar_type::float64:
      return 8;
  }
  return 0;
}

/// parses a PLY type name, in either the old (`uchar`) or the sized (`uint8`) spelling.
std::optional<Scalar_type> parse_scalar_type(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar_type::int8;
  if (name == "uchar" || name == "uint8") return Scalar_type::uint8;
  if (name == "short" || name == "int16") return Scalar_type::int16;
  if (name == "ushort" || name == "uint16") return Scalar_type::uint16;
  if (name == "int" || name == "int32") return Scalar_type::int32;
  if (name == "uint" || name == "uint32") return Scalar_type::uint32;
  if (name == "float" || name == "float32") return Scalar_type::float32;
  if (name == "double" || name == "float64") return Scalar_type::float64;
  return std::nullopt;
}

bool is_integral(Scalar_type type) {
  return type != Scalar_type::float32 && type != Scalar_type::float64;
}

struct Ply_property {
  std::string name;
  Scalar_type type = Scalar_type::float32;  ///< of the value, or of the items of a list
  bool is_list = false;
  Scalar_type count_type = Scalar_type::uint8;
};

struct Ply_element {
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;

  /// returns the size of one instance in a binary file, or 0 if it has a list.
  std::size_t fixed_size() const {
    std::size_t size = 0;
    for (const Ply_property& property : properties) {
      if (property.is_list) return 0;
      size += size_of(property.type);
    }
    return size;
  }
};

enum class Ply_encoding { ascii, binary_little_endian, binary_big_endian };

struct Ply_header {
  Ply_encoding encoding = Ply_encoding::ascii;
  std::vector<Ply_element> elements;
  const char* data = nullptr;  ///< first byte after `end_header` and its newline
};

/// parses the header of a PLY file; throws on anything malformed.
Ply_header parse_header(const std::string& path, const File_buffer& file) {
  Text_cursor cursor(file.begin(), file.end());
  if (cursor.next_token_on_line() != "ply") throw file_error(path, "not a PLY file (no 'ply' magic line)");
  Ply_header header;
  bool has_format = false;
  while (true) {
    cursor.skip_line();
    if (cursor.at_end()) throw file_error(path, "truncated PLY header (no end_header)");
    const std::size_t line = cursor.line_number(file.begin());
    const std::string_view keyword = cursor.next_token_on_line();
    const auto malformed = [&](const std::string& what) {
      return file_error(path, "PLY header line " + std::to_string(line) + ": " + what);
    };
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      cursor.skip_line();
      header.data = cursor.position();
      break;
    }
    if (keyword == "format") {
      const std::string_view encoding = cursor.next_token_on_line();
      if (encoding == "ascii") {
        header.encoding = Ply_encoding::ascii;
      } else if (encoding == "binary_little_endian") {
        header.encoding = Ply_encoding::binary_little_endian;
      } else if (encoding == "binary_big_endian") {
        header.encoding = Ply_encoding::binary_big_endian;
      } else {
        throw malformed("unknown format '" + std::string(encoding) + "'");
      }
      has_format = true;
    } else if (keyword == "element") {
      Ply_element element;
      element.name = std::string(cursor.next_token_on_line());
      std::int64_t count = -1;
      if (element.name.empty() || !parse_integer(cursor.next_token_on_line(), count) || count < 0)
        throw malformed("expected 'element NAME COUNT'");
      element.count = static_cast<std::size_t>(count);
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) throw malformed("property before any element");
      Ply_property property;
      std::string_view type = cursor.next_token_on_line();
      if (type == "list") {
        property.is_list = true;
        const auto count_type = parse_scalar_type(cursor.next_token_on_line());
        if (!count_type || !is_integral(*count_type))
          throw malformed("list count type must be an integer type");
        property.count_type = *count_type;
        type = cursor.next_token_on_line();
      }
      const auto value_type = parse_scalar_type(type);
      if (!value_type) throw malformed("unknown property type '" + std::string(type) + "'");
      property.type = *value_type;
      property.name = std::string(cursor.next_token_on_line());
      if (property.name.empty()) throw malformed("property without a name");
      header.elements.back().properties.push_back(std::move(property));
    } else {
      throw malformed("unknown keyword '" + std::string(keyword) + "'");
    }
  }
  if (!has_format) throw file_error(path, "PLY header has no format line");
  return header;
}

constexpr bool host_is_little_endian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

/// loads a `T` stored at `p`, reversing its bytes if `swap`.
template <typename T>
T load(const char* p, bool swap) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

/// loads a value of type `type` stored at `p`, converted to `Result` (floats to integers by truncation).
template <typename Result>
Result load_as(const char* p, Scalar_type type, bool swap) {
  switch (type) {
    case Scalar_type::int8:
      return static_cast<Result>(load<std::int8_t>(p, false));
    case Scalar_type::uint8:
      return static_cast<Result>(load<std::uint8_t>(p, false));
    case Scalar_type::int16:
      return static_cast<Result>(load<std::int16_t>(p, swap));
    case Scalar_type::uint16:
      return static_cast<Result>(load<std::uint16_t>(p, swap));
    case Scalar_type::int32:
      return static_cast<Result>(load<std::int32_t>(p, swap));
    case Scalar_type::uint32:
      return static_cast<Result>(load<std::uint32_t>(p, swap));
    case Scalar_type::float32:
      return static_cast<Result>(load<float>(p, swap));
    case Scalar_type::float64:
      return static_cast<Result>(load<double>(p, swap));
  }
  return 0;
}

/// Where each vertex property goes.
enum class Vertex_target { x, y, z, red, green, blue, column, ignored };

/// What the reader does with the properties of the vertex element.
struct Vertex_layout {
  std::vector<Vertex_target> targets;  ///< one per property
  std::vector<std::size_t> columns;    ///< column of each property whose target is `column`
  bool has_colors = false;
};

/// decides where each vertex property goes and creates the attribute columns.
Vertex_layout make_vertex_layout(const std::string& path, const Ply_element& vertex, Polygon_soup& soup) {
  Vertex_layout layout;
  int coordinates = 0, channels = 0;
  for (const Ply_property& property : vertex.properties) {
    const std::string& name = property.name;
    Vertex_target target = Vertex_target::column;
    if (property.is_list) {
      target = Vertex_target::ignored;
    } else if (name == "x" || name == "y" || name == "z") {
      target = name == "x" ? Vertex_target::x : name == "y" ? Vertex_target::y : Vertex_target::z;
      ++coordinates;
    } else if (property.type == Scalar_type::uint8 && (name == "red" || name == "green" || name == "blue")) {
      target = name == "red"     ? Vertex_target::red
               : name == "green" ? Vertex_target::green
                                 : Vertex_target::blue;
      ++channels;
    }
    layout.targets.push_back(target);
    layout.columns.push_back(soup.attributes.columns.size());
    if (target == Vertex_target::column) {
      if (soup.attributes.find(name))
        throw file_error(path, "PLY vertex property '" + name + "' appears twice");
      soup.attributes.add(name, std::vector<float>(vertex.count));
    }
  }
  if (coordinates != 3) throw file_error(path, "PLY vertex element lacks one of the properties x, y, z");
  layout.has_colors = channels == 3;
  if (layout.has_colors) soup.attributes.colors.assign(vertex.count, {0, 0, 0});
  if (channels != 0 && channels != 3) {
    // A lone colour channel is kept as a float column rather than dropped.
    for (std::size_t p = 0; p < layout.targets.size(); ++p) {
      const Vertex_target target = layout.targets[p];
      if (target == Vertex_target::red || target == Vertex_target::green || target == Vertex_target::blue) {
        layout.targets[p] = Vertex_target::column;
        layout.columns[p] = soup.attributes.columns.size();
        soup.attributes.add(vertex.properties[p].name, std::vector<float>(vertex.count));
      }
    }
  }
  return layout;
}

/// returns a colour channel stored as `value` (a uchar in binary files, any number in ASCII ones) as a byte.
std::uint8_t to_channel(double value) {
  if (!(value > 0)) return 0;  // NaN too
  return value >= 255 ? 255 : static_cast<std::uint8_t>(value);
}

/// stores value `value` of property `p` of vertex `v`.
void store_vertex_value(Polygon_soup& soup, const Vertex_layout& layout, std::size_t p, std::size_t v,
                        double value, double (&xyz)[3]) {
  switch (layout.targets[p]) {
    case Vertex_target::x:
      xyz[0] = value;
      break;
    case Vertex_target::y:
      xyz[1] = value;
      break;
    case Vertex_target::z:
      xyz[2] = value;
      break;
    case Vertex_target::red:
      soup.attributes.colors[v][0] = to_channel(value);
      break;
    case Vertex_target::green:
      soup.attributes.colors[v][1] = to_channel(value);
      break;
    case Vertex_target::blue:
      soup.attributes.colors[v][2] = to_channel(value);
      break;
    case Vertex_target::column:
      soup.attributes.columns[layout.columns[p]].values[v] = static_cast<float>(value);
      break;
    case Vertex_target::ignored:
      break;
  }
}

/// What an element of the file provides: vertices, polygons, triangle strips or nothing we use.
enum class Element_kind { vertex, face, tristrips, other };

/// classifies `element` and finds its index list (`list_property`) for faces and strips.
Element_kind classify(const std::string& path, const Ply_element& element, std::size_t& list_property) {
  if (element.name == "vertex") return Element_kind::vertex;
  if (element.name != "face" && element.name != "tristrips") return Element_kind::other;
  for (std::size_t p = 0; p < element.properties.size(); ++p) {
    const Ply_property& property = element.properties[p];
    if (property.is_list && (property.name == "vertex_indices" || property.name == "vertex_index")) {
      if (!is_integral(property.type))
        throw file_error(path, "PLY " + element.name + " indices must have an integer type");
      list_property = p;
      return element.name == "face" ? Element_kind::face : Element_kind::tristrips;
    }
  }
  throw file_error(path, "PLY element '" + element.name + "' has no vertex_indices list");
}

/// Decodes triangle strips into triangles: -1 restarts a strip, every other triangle is flipped to keep
/// one orientation, and triangles with a repeated vertex (the strip's joints) are skipped.
class Strip_decoder {
 public:
  explicit Strip_decoder(Polygon_soup& soup) : soup_(soup) {}

  /// adds the next index of the strip.
  void add(std::int64_t index) {
    if (index == -1) {
      count_ = 0;
      return;
    }
    window_[0] = window_[1];
    window_[1] = window_[2];
    window_[2] = index;
    if (++count_ < 3) return;
    const std::int64_t a = window_[0], b = window_[1], c = window_[2];
    if (a == b || b == c || a == c) {
      ++skipped_;
      return;
    }
    if ((count_ - 3) % 2 == 0) {
      soup_.indices.insert(soup_.indices.end(), {a, b, c});
    } else {
      soup_.indices.insert(soup_.indices.end(), {b, a, c});
    }
    soup_.end_polygon();
  }
  /// ends a strip (one list of the element).
  void end_list() { count_ = 0; }
  /// returns the number of degenerate strip triangles skipped.
  std::size_t skipped() const { return skipped_; }

 private:
  Polygon_soup& soup_;
  std::int64_t window_[3] = {0, 0, 0};
  std::size_t count_ = 0;
  std::size_t skipped_ = 0;
};

/// The values of a binary PLY body, read one after the other; every read is checked against the file's end.
class Binary_scanner {
 public:
  Binary_scanner(const std::string& path, const char* begin, const char* end, bool swap)
      : path_(path), position_(begin), end_(end), swap_(swap) {}

  /// checks that the file can hold the `count` instances `element` declares, before anything is allocated.
  void begin_element(const Ply_element& element) {
    std::size_t smallest = 0;  // bytes of one instance whose lists are empty
    for (const Ply_property& property : element.properties)
      smallest += size_of(property.is_list ? property.count_type : property.type);
    is_fixed_ = smallest == element.fixed_size();
    if (smallest == 0 || element.count <= bytes_left() / smallest) return;
    if (is_fixed_) throw truncated(element, bytes_left() / smallest);
    throw file_error(path_, "truncated: the header declares " + std::to_string(element.count) + " " +
                                element.name + " elements but the file holds at most " +
                                std::to_string(bytes_left() / smallest));
  }
  /// skips the whole element if its instances have a fixed size; returns false otherwise.
  bool skip_fixed(const Ply_element& element) {
    if (!is_fixed_) return false;
    position_ += element.count * element.fixed_size();  // checked by `begin_element`
    return true;
  }
  /// returns the value of `property` of instance `i`.
  double value(const Ply_element& element, std::size_t i, const Ply_property& property) {
    if (!is_fixed_) require(element, i, size_of(property.type));
    const double value = load_as<double>(position_, property.type, swap_);
    position_ += size_of(property.type);
    return value;
  }
  /// skips the value of `property` of instance `i`.
  void skip_value(const Ply_element& element, std::size_t i, const Ply_property& property) {
    if (!is_fixed_) require(element, i, size_of(property.type));
    position_ += size_of(property.type);
  }
  /// returns the length of the list `property` of instance `i`, its items checked to be in the file.
  std::size_t list_length(const Ply_element& element, std::size_t i, const Ply_property& property) {
    require(element, i, size_of(property.count_type));
    const std::int64_t count = load_as<std::int64_t>(position_, property.count_type, swap_);
    position_ += size_of(property.count_type);
    if (count < 0)
      throw file_error(path_, element.name + " " + std::to_string(i) + " has a negative list length");
    require(element, i, static_cast<std::size_t>(count) * size_of(property.type));
    return static_cast<std::size_t>(count);
  }
  /// returns the next item of a list whose length `list_length` returned.
  std::int64_t list_item(const Ply_element&, std::size_t, const Ply_property& property) {
    const std::int64_t value = load_as<std::int64_t>(position_, property.type, swap_);
    position_ += size_of(property.type);
    return value;
  }
  /// skips the list `property` of instance `i`.
  void skip_list(const Ply_element& element, std::size_t i, const Ply_property& property) {
    position_ += list_length(element, i, property) * size_of(property.type);
  }
  /// returns how many instances of `element` whose list `list_property` holds 3 items the rest of the file
  /// can hold, at most: what is worth reserving for a face element.
  std::size_t room_for_triangles(const Ply_element& element, const Ply_property& list_property) const {
    std::size_t size = 0;
    for (const Ply_property& property : element.properties)
      size += property.is_list ? size_of(property.count_type) : size_of(property.type);
    return bytes_left() / (size + 3 * size_of(list_property.type));
  }

 private:
  std::size_t bytes_left() const { return static_cast<std::size_t>(end_ - position_); }

  Mesh_io_error truncated(const Ply_element& element, std::size_t where) const {
    return file_error(path_, "truncated: the header declares " + std::to_string(element.count) + " " +
                                 element.name + " elements but the file ends in " + element.name + " " +
                                 std::to_string(where));
  }

  /// throws unless `bytes` more bytes follow (while reading instance `i` of `element`).
  void require(const Ply_element& element, std::size_t i, std::size_t bytes) const {
    if (bytes > bytes_left()) throw truncated(element, i);
  }

  const std::string& path_;
  const char* position_;
  const char* end_;
  bool swap_;
  bool is_fixed_ = false;
};

/// The values of an ASCII PLY body, read token by token.
class Ascii_scanner {
 public:
  Ascii_scanner(const std::string& path, const char* begin, const char* end)
      : path_(path), end_(end), cursor_(begin, end) {}

  /// checks that the file can hold the `count` instances `element` declares (each value takes at least a
  /// character and a separator), before anything is allocated.
  void begin_element(const Ply_element& element) {
    const std::size_t smallest = 2 * element.properties.size();
    const std::size_t left = bytes_left();
    if (smallest > 0 && element.count > left / smallest)
      throw file_error(path_, "truncated: the header declares " + std::to_string(element.count) + " " +
                                  element.name + " elements but the file holds at most " +
                                  std::to_string(left / smallest));
  }
  /// skips an element without properties (nothing to read, however many instances it declares).
  bool skip_fixed(const Ply_element& element) { return element.properties.empty(); }
  double value(const Ply_element& element, std::size_t i, const Ply_property&) {
    const std::string_view text = token(element, i);
    double value = 0;
    if (!parse_double(text, value))
      throw file_error(
          path_, "invalid number '" + std::string(text) + "' in " + element.name + " " + std::to_string(i));
    return value;
  }
  void skip_value(const Ply_element& element, std::size_t i, const Ply_property& property) {
    value(element, i, property);
  }
  std::size_t list_length(const Ply_element& element, std::size_t i, const Ply_property& property) {
    const std::int64_t count = integer(element, i);
    if (count < 0)
      throw file_error(path_, element.name + " " + std::to_string(i) + " has a negative list length");
    // each item takes at least a character and a separator
    const std::size_t room = bytes_left() / 2;
    if (static_cast<std::uint64_t>(count) > room)
      throw file_error(path_, "truncated: " + element.name + " " + std::to_string(i) + " declares a " +
                                  property.name + " list of " + std::to_string(count) +
                                  " items but the file holds at most " + std::to_string(room));
    return static_cast<std::size_t>(count);
  }
  std::int64_t list_item(const Ply_element& element, std::size_t i, const Ply_property&) {
    return integer(element, i);
  }
  void skip_list(const Ply_element& element, std::size_t i, const Ply_property& property) {
    const std::size_t count = list_length(element, i, property);
    for (std::size_t k = 0; k < count; ++k) value(element, i, property);
  }
  std::size_t room_for_triangles(const Ply_element&, const Ply_property&) const {
    return bytes_left() / 8;  // "3 0 1 2\n"
  }

 private:
  std::size_t bytes_left() const { return static_cast<std::size_t>(end_ - cursor_.position()) + 1; }

  /// returns the next token, throwing if the file ends (while reading instance `i` of `element`).
  std::string_view token(const Ply_element& element, std::size_t i) {
    const std::string_view token = cursor_.next_token();
    if (token.empty())
      throw file_error(path_, "truncated: the header declares " + std::to_string(element.count) + " " +
                                  element.name + " elements but the file ends in " + element.name + " " +
                                  std::to_string(i));
    return token;
  }

  std::int64_t integer(const Ply_element& element, std::size_t i) {
    const std::string_view text = token(element, i);
    std::int64_t value = 0;
    if (!parse_integer(text, value))
      throw file_error(
          path_, "invalid integer '" + std::string(text) + "' in " + element.name + " " + std::to_string(i));
    return value;
  }

  const std::string& path_;
  const char* end_;
  Text_cursor cursor_;
};

/// reads the vertex element into the soup with `in` (a binary or ASCII scanner).
template <typename Scanner>
void read_vertices(const std::string& path, const Ply_element& element, Scanner& in, Polygon_soup& soup) {
  in.begin_element(element);
  const Vertex_layout layout = make_vertex_layout(path, element, soup);
  soup.points.reserve(element.count);
  for (std::size_t v = 0; v < element.count; ++v) {
    double xyz[3] = {0, 0, 0};
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Ply_property& property = element.properties[p];
      if (property.is_list)
        in.skip_list(element, v, property);
      else
        store_vertex_value(soup, layout, p, v, in.value(element, v, property), xyz);
    }
    soup.points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
}

/// reads a face or tristrips element with `in` (after `begin_element`): the items of the list property
/// `list_property` go to `add_index`, then `end_list` is called; the other properties are skipped.
template <typename Scanner, typename AddIndex, typename EndList>
void read_lists(const Ply_element& element, std::size_t list_property, Scanner& in, AddIndex add_index,
                EndList end_list) {
  for (std::size_t i = 0; i < element.count; ++i) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Ply_property& property = element.properties[p];
      if (p == list_property) {
        const std::size_t count = in.list_length(element, i, property);
        for (std::size_t k = 0; k < count; ++k) add_index(in.list_item(element, i, property));
        end_list();
      } else if (property.is_list) {
        in.skip_list(element, i, property);
      } else {
        in.skip_value(element, i, property);
      }
    }
  }
}

/// skips an element we do not use.
template <typename Scanner>
void skip_element(const Ply_element& element, Scanner& in) {
  in.begin_element(element);
  if (in.skip_fixed(element)) return;
  for (std::size_t i = 0; i < element.count; ++i)
    for (const Ply_property& property : element.properties) {
      if (property.is_list)
        in.skip_list(element, i, property);
      else
        in.skip_value(element, i, property);
    }
}

/// reads every element of the body with `reader` (a binary or ASCII scanner).
template <typename Reader>
void read_body(const std::string& path, const Ply_header& header, Reader& reader, Polygon_soup& soup) {
  bool has_vertices = false;
  for (const Ply_element& element : header.elements) {
    std::size_t list_property = 0;
    switch (classify(path, element, list_property)) {
      case Element_kind::vertex:
        if (has_vertices) throw file_error(path, "PLY file has two vertex elements");
        read_vertices(path, element, reader, soup);
        has_vertices = true;
        break;
      case Element_kind::face: {
        reader.begin_element(element);  // the count is checked against the file before reserving
        const std::size_t room =
            std::min(element.count, reader.room_for_triangles(element, element.properties[list_property]));
        soup.indices.reserve(soup.indices.size() + 3 * room);
        soup.offsets.reserve(soup.offsets.size() + room);
        read_lists(
            element, list_property, reader, [&](std::int64_t index) { soup.indices.push_back(index); },
            [&] { soup.end_polygon(); });
        break;
      }
      case Element_kind::tristrips: {
        reader.begin_element(element);
        Strip_decoder strips(soup);
        const std::size_t before = soup.number_of_polygons();
        read_lists(
            element, list_property, reader,
            [&](std::int64_t index) {
              if (index < -1)
                throw file_error(path, "tristrips contain the invalid index " + std::to_string(index));
              strips.add(index);
            },
            [&] { strips.end_list(); });
        soup.notes.push_back(
            "faces decoded from " + std::to_string(element.count) +
            " triangle strip list(s): " + std::to_string(soup.number_of_polygons() - before) +
            " triangles, " + std::to_string(strips.skipped()) + " degenerate strip triangles skipped");
        break;
      }
      case Element_kind::other:
        skip_element(element, reader);
        break;
    }
  }
  if (!has_vertices) throw file_error(path, "PLY file has no vertex element");
}

}  // namespace

void read_ply(const std::string& path, Polygon_soup& soup) {
  const File_buffer file(path);
  const Ply_header header = parse_header(path, file);
  if (header.encoding == Ply_encoding::ascii) {
    soup.format = "ply-ascii";
    Ascii_scanner reader(path, header.data, file.end());
    read_body(path, header, reader, soup);
  } else {
    soup.format = "ply-binary";
    const bool is_little = header.encoding == Ply_encoding::binary_little_endian;
    Binary_scanner reader(path, header.data, file.end(), is_little != host_is_little_endian);
    read_body(path, header, reader, soup);
  }
}

}  // namespace prominent::io::internal
