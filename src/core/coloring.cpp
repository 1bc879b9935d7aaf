// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Prominent coloring in the compiled core (see prominent/core/coloring.h).

#include <prominent/core/coloring.h>

#include "core/color_map_tables.h"

#include <cmath>

namespace prominent {

Rgb Color_mapping::color_of_value(double t, Color_map_name map) {
  t = std::clamp(t, 0.0, 1.0);
  const auto grey = [](double g) {
    const auto c = static_cast<std::uint8_t>(std::lround(255.0 * g));
    return Rgb{c, c, c};
  };
  switch (map) {
    case Color_map_name::grey:
      return grey(t);
    case Color_map_name::inverted_grey:
      return grey(1.0 - t);
    case Color_map_name::uniform:
      break;
  }
  const auto& table = core::uniform_color_table();
  return table[static_cast<std::size_t>(std::lround(t * double(table.size() - 1)))];
}

namespace core {

double absolute_percentile(const std::vector<double>& values, double q) {
  std::vector<double> magnitudes;
  for (const double x : values)
    if (std::isfinite(x)) magnitudes.push_back(std::abs(x));
  if (magnitudes.empty()) return 0;
  const auto rank = static_cast<std::ptrdiff_t>(std::floor(q * double(magnitudes.size() - 1)));
  std::nth_element(magnitudes.begin(), magnitudes.begin() + rank, magnitudes.end());
  return magnitudes[std::size_t(rank)];
}

namespace {

/// returns P95(|x|) of `values`, the largest |x| when that is 0, and 0 when every value is 0.
double data_scale(const std::vector<double>& values) {
  const double scale = absolute_percentile(values, lambda_percentile);
  return scale > 0 ? scale : absolute_percentile(values, 1.0);
}

}  // namespace

double arctan_lambda_from_data(const std::vector<double>& values) {
  const double scale = data_scale(values);
  if (!(scale > 0)) return 1.0;
  return std::tan(0.5 * pi * lambda_saturation) / scale;
}

Color_mapping linear_mapping_from_data(const std::vector<double>& values, Color_map_name map) {
  double scale = data_scale(values);
  if (!(scale > 0)) scale = 1.0;
  return Color_mapping::linear(-scale, scale, map);
}

Color_mapping make_color_mapping(const std::vector<double>& values, const Coloring_settings& settings) {
  if (settings.transfer == Color_transfer::linear) return linear_mapping_from_data(values, settings.colormap);
  const double lambda = settings.lambda > 0 ? settings.lambda : arctan_lambda_from_data(values);
  return Color_mapping::arctan(lambda, settings.colormap);
}

const std::array<Rgb, uniform_table_size>& uniform_color_table() {
  static const auto table = [] {
    std::array<Rgb, uniform_table_size> t{};
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double f = double(i) / double(t.size() - 1);
      const double L = uniform_lightness_start + f * (uniform_lightness_end - uniform_lightness_start);
      const double C = uniform_chroma_start + f * (uniform_chroma_end - uniform_chroma_start);
      const double h = (uniform_hue_start + f * (uniform_hue_end - uniform_hue_start)) * pi / 180.0;
      const auto rgb = in_gamut_color(L, C, h);
      for (int c = 0; c < 3; ++c)
        t[i][c] = static_cast<std::uint8_t>(std::lround(255.0 * srgb_encode(rgb[c])));
    }
    return t;
  }();
  return table;
}

Coloring_result compute_coloring(const std::vector<double>& scalars, const Color_mapping& mapping,
                                 std::vector<Rgb>& colors) {
  Coloring_result result;
  result.mapping = mapping;
  colors.resize(scalars.size());
  bool has_finite = false;
  for (std::size_t v = 0; v < scalars.size(); ++v) {
    ++result.number_of_vertices;
    const double x = scalars[v];
    colors[v] = mapping.color(x);
    if (!std::isfinite(x)) {
      ++result.number_of_non_finite;
      continue;
    }
    result.minimum = has_finite ? std::min(result.minimum, x) : x;
    result.maximum = has_finite ? std::max(result.maximum, x) : x;
    has_finite = true;
  }
  result.lowest_value = mapping.value(result.minimum);
  result.highest_value = mapping.value(result.maximum);
  return result;
}

}  // namespace core
}  // namespace prominent
