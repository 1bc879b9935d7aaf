// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_COLOR_MAP_TABLES_H
#define PROMINENT_SRC_CORE_COLOR_MAP_TABLES_H

// How the table of the perceptually uniform colour map is made (core::uniform_color_table, coloring.cpp):
// generated (not copied) from Oklab (B. Ottosson, "A perceptual color space for image processing", 2020: the
// Oklab-to-linear-sRGB matrices below) and the sRGB transfer function (IEC 61966-2-1). The map runs, like
// viridis, from dark blue-violet through teal and green to light yellow: Oklab lightness grows linearly with
// the value, so equal steps of the value are equal steps of perceived lightness, and the hue turns steadily;
// chroma is lowered where a colour would leave the sRGB gamut.

#include <prominent/core/coloring.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace prominent::core {

/// the uniform map's path in Oklab (lightness L, chroma C, hue h in degrees) from value 0 to value 1.
constexpr double uniform_lightness_start = 0.32, uniform_lightness_end = 0.93;
constexpr double uniform_hue_start = 290.0, uniform_hue_end = 100.0;
constexpr double uniform_chroma_start = 0.10, uniform_chroma_end = 0.17;
/// bisection steps of the gamut reduction of the chroma (2^-30 of the chroma: far below 8-bit steps).
constexpr int gamut_bisection_steps = 30;

/// returns the linear sRGB of Oklab (L, a, b).
inline std::array<double, 3> oklab_to_linear_srgb(double L, double a, double b) {
  const double l = L + 0.3963377774 * a + 0.2158037573 * b;
  const double m = L - 0.1055613458 * a - 0.0638541728 * b;
  const double s = L - 0.0894841775 * a - 1.2914855480 * b;
  const double l3 = l * l * l, m3 = m * m * m, s3 = s * s * s;
  return {4.0767416621 * l3 - 3.3077115913 * m3 + 0.2309699292 * s3,
          -1.2684380046 * l3 + 2.6097574011 * m3 - 0.3413193965 * s3,
          -0.0041960863 * l3 - 0.7034186147 * m3 + 1.7076147010 * s3};
}

/// returns the sRGB-encoded value of a linear channel in [0, 1].
inline double srgb_encode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

/// returns whether a linear sRGB colour is inside the gamut.
inline bool is_in_gamut(const std::array<double, 3>& rgb) {
  return std::all_of(rgb.begin(), rgb.end(), [](double c) { return c >= 0.0 && c <= 1.0; });
}

/// returns the linear sRGB of lightness `L`, hue `hue` (radians) and the largest chroma up to `chroma`
/// that stays inside the gamut.
inline std::array<double, 3> in_gamut_color(double L, double chroma, double hue) {
  const auto at = [&](double c) { return oklab_to_linear_srgb(L, c * std::cos(hue), c * std::sin(hue)); };
  if (is_in_gamut(at(chroma))) return at(chroma);
  double low = 0, high = chroma;
  for (int i = 0; i < gamut_bisection_steps; ++i) {
    const double middle = 0.5 * (low + high);
    (is_in_gamut(at(middle)) ? low : high) = middle;
  }
  return at(low);
}

}  // namespace prominent::core

#endif  // PROMINENT_SRC_CORE_COLOR_MAP_TABLES_H
