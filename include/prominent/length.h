// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_LENGTH_H
#define PROMINENT_LENGTH_H

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace prominent {

/// A length given either in the mesh's own units or as a multiple of the mesh scale `l`
/// (the median edge length, doc/method.md §1). Every length parameter of the library takes one.
struct Length {
  double value = 0.;
  bool is_relative = false;  ///< `value` is a multiple of `l`

  Length() = default;
  /// a plain number is a length in mesh units.
  Length(double absolute_value) : value(absolute_value) {}
  Length(double length_value, bool relative) : value(length_value), is_relative(relative) {}

  /// returns the length in mesh units for a mesh whose median edge length is `l`.
  double resolve(double l) const { return is_relative ? value * l : value; }
};

/// returns a length of `factor` times the median edge length.
inline Length edge_lengths(double factor) {
  return Length{factor, true};
}

/// returns a length in the mesh's own units.
inline Length absolute_length(double value) {
  return Length{value, false};
}

/// returns the length written as a positive number in mesh units ("0.25") or a multiple of the mesh scale
/// ("2.5l" or "2.5L"), as the CLI's options and the Python module's keyword arguments take it; nothing
/// for any other text.
inline std::optional<Length> parse_length(std::string_view text) {
  const bool is_relative = !text.empty() && (text.back() == 'l' || text.back() == 'L');
  const std::string_view number = is_relative ? text.substr(0, text.size() - 1) : text;
  double value = 0;
  const char* last = number.data() + number.size();
  const auto [end, error] = std::from_chars(number.data(), last, value);
  if (number.empty() || error != std::errc() || end != last || !std::isfinite(value) || value <= 0)
    return std::nullopt;
  return Length{value, is_relative};
}

/// returns the message for a `text` that `parse_length` refuses.
inline std::string invalid_length_message(std::string_view text) {
  return "invalid length '" + std::string(text) +
         "': expected a positive number, or a multiple of the median edge length such as 2.5l";
}

}  // namespace prominent

#endif  // PROMINENT_LENGTH_H
