// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_COMPUTE_COLORING_H
#define PROMINENT_COMPUTE_COLORING_H

// Prominent coloring (paper §5, Eq. 9; METHOD.md §7) and its baselines: a scalar per vertex mapped to a
// grey level or a colour through the transfer  1/2 + arctan(lambda x) / pi  (or a linear range), then
// through a named colour map. The same `Color_mapping` can be reused across a batch of meshes so that
// equal scalars get equal colours.
//
// Scale rule of the data-chosen lambda: lambda = tan(0.45 pi) / P95(|x|), so that the 95th percentile of
// |x| maps to 0.05 or 0.95 of the map. Curvature scales as 1/s when a mesh is scaled by s, hence lambda
// scales as s and lambda x, the colours, do not change.

#include <prominent/differential_quantities.h>
#include <prominent/internal/color_map_tables.h>

#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

namespace prominent {

/// The named colour maps: `grey` (dark = low, as the paper's figures), `inverted_grey` (dark = high) and
/// `uniform`, a perceptually uniform blue-to-yellow map whose Oklab lightness grows linearly.
enum class Color_map_name { grey, inverted_grey, uniform };

/// How a scalar becomes a value in [0, 1] of the colour map.
enum class Color_transfer {
  arctan,  ///< 1/2 + arctan(lambda x) / pi  (Eq. 9)
  linear   ///< (x - low) / (high - low), clamped to [0, 1]
};

/// Which per-vertex scalar a curvature coloring shows (METHOD.md §7); all convex-positive.
enum class Curvature_scalar {
  prominent,      ///< kappa(s) = k1 <s,t1>^2 + k2 <s,t2>^2, s the prominent direction (Eq. 9)
  mean,           ///< (k1 + k2) / 2
  maximal,        ///< k1, the principal curvature of largest magnitude
  maximal_signed  ///< max(k1, k2), the larger signed principal curvature
};

/// An RGB colour, 8 bits per channel.
using Rgb = std::array<std::uint8_t, 3>;

/// A scalar-to-colour mapping: a transfer and a colour map. Plain value; reuse one for a batch.
class Color_mapping {
 public:
  /// the arctan transfer with `lambda` > 0 (mesh units of the scalar's inverse).
  static Color_mapping arctan(double lambda, Color_map_name map = Color_map_name::grey) {
    Color_mapping m;
    m.transfer_ = Color_transfer::arctan;
    m.lambda_ = lambda;
    m.map_ = map;
    return m;
  }
  /// the linear transfer: `low` maps to 0, `high` to 1. \pre low < high
  static Color_mapping linear(double low, double high, Color_map_name map = Color_map_name::grey) {
    Color_mapping m;
    m.transfer_ = Color_transfer::linear;
    m.low_ = low;
    m.high_ = high;
    m.map_ = map;
    return m;
  }

  Color_transfer transfer() const { return transfer_; }
  Color_map_name map() const { return map_; }
  double lambda() const { return lambda_; }
  double low() const { return low_; }
  double high() const { return high_; }

  /// returns the position of `x` in the colour map, in [0, 1]; NaN maps to 1/2.
  double value(double x) const {
    if (std::isnan(x)) return 0.5;
    if (transfer_ == Color_transfer::arctan) return 0.5 + std::atan(lambda_ * x) / internal::pi;
    return std::clamp((x - low_) / (high_ - low_), 0.0, 1.0);
  }
  /// returns the colour of `x`.
  Rgb color(double x) const { return color_of_value(value(x), map_); }

  /// returns the colour at position `t` in [0, 1] of `map`.
  static Rgb color_of_value(double t, Color_map_name map) {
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
    const auto& table = internal::uniform_color_table();
    return table[static_cast<std::size_t>(std::lround(t * double(table.size() - 1)))];
  }

 private:
  Color_transfer transfer_ = Color_transfer::arctan;
  Color_map_name map_ = Color_map_name::grey;
  double lambda_ = 1, low_ = 0, high_ = 1;
};

namespace internal {

/// the data-chosen lambda maps the `lambda_percentile` of |x| to 1/2 +- `lambda_saturation` / 2.
constexpr double lambda_percentile = 0.95;
constexpr double lambda_saturation = 0.9;

/// returns the value at fraction `q` of the finite |x| in `values` (the element of rank floor(q (n - 1))),
/// or 0 when there is none.
template <typename Range>
double absolute_percentile(const Range& values, double q) {
  std::vector<double> magnitudes;
  for (const auto& x : values)
    if (std::isfinite(double(x))) magnitudes.push_back(std::abs(double(x)));
  if (magnitudes.empty()) return 0;
  const auto rank = static_cast<std::ptrdiff_t>(std::floor(q * double(magnitudes.size() - 1)));
  std::nth_element(magnitudes.begin(), magnitudes.begin() + rank, magnitudes.end());
  return magnitudes[std::size_t(rank)];
}

}  // namespace internal

/// returns lambda = tan(0.45 pi) / P95(|x|) for the scalars `values` (a range of numbers): the 95th
/// percentile of |x| maps to 0.05 or 0.95 of the colour map. Falls back to the largest |x| when the
/// percentile is 0, and to 1 when every value is 0 (all then map to 1/2). Non-finite values are ignored.
template <typename Range>
double arctan_lambda_from_data(const Range& values) {
  double scale = internal::absolute_percentile(values, internal::lambda_percentile);
  if (!(scale > 0)) scale = internal::absolute_percentile(values, 1.0);
  if (!(scale > 0)) return 1.0;
  return std::tan(0.5 * internal::pi * internal::lambda_saturation) / scale;
}

/// returns the linear range [-P95(|x|), P95(|x|)] of `values` as a mapping (zero in the middle, as the
/// arctan transfer); falls back like `arctan_lambda_from_data`.
template <typename Range>
Color_mapping linear_mapping_from_data(const Range& values, Color_map_name map = Color_map_name::grey) {
  double scale = internal::absolute_percentile(values, internal::lambda_percentile);
  if (!(scale > 0)) scale = internal::absolute_percentile(values, 1.0);
  if (!(scale > 0)) scale = 1.0;
  return Color_mapping::linear(-scale, scale, map);
}

/// returns the normal curvature of `dq` in the unit tangent direction `s`: k1 <s,t1>^2 + k2 <s,t2>^2
/// (convex-positive; even in s, as the line field requires).
template <typename Kernel>
typename Kernel::FT normal_curvature(const Differential_quantities<Kernel>& dq,
                                     const typename Kernel::Vector_3& s) {
  const auto c1 = s * dq.t1, c2 = s * dq.t2;
  return dq.k1 * c1 * c1 + dq.k2 * c2 * c2;
}

/// returns the scalar `kind` of `dq`; `prominent_direction` is used by `Curvature_scalar::prominent` only.
template <typename Kernel>
typename Kernel::FT curvature_scalar(const Differential_quantities<Kernel>& dq, Curvature_scalar kind,
                                     const typename Kernel::Vector_3& prominent_direction) {
  switch (kind) {
    case Curvature_scalar::prominent:
      return normal_curvature(dq, prominent_direction);
    case Curvature_scalar::mean:
      return 0.5 * (dq.k1 + dq.k2);
    case Curvature_scalar::maximal:
      return dq.k1;
    case Curvature_scalar::maximal_signed:
      return std::max(dq.k1, dq.k2);
  }
  return 0;
}

/// What `compute_coloring` did.
struct Coloring_result {
  std::size_t number_of_vertices = 0;
  std::size_t number_of_non_finite = 0;        ///< scalars that were NaN or infinite (NaN: middle colour)
  double minimum = 0, maximum = 0;             ///< of the finite scalars
  double lowest_value = 0, highest_value = 0;  ///< their positions in the colour map, in [0, 1]
};

/// colors every vertex of `tmesh`: `color_map[v] = mapping.color(scalar_map[v])`.
/// \tparam TriangleMesh a model of `VertexListGraph`
/// \tparam VertexScalarMap a readable vertex property map of numbers
/// \tparam VertexColorMap a writable vertex property map whose value type is `Rgb` or is constructible
///         from three `unsigned char` (e.g. `CGAL::IO::Color`)
/// \return the range of the scalars and where it landed in the colour map
template <typename TriangleMesh, typename VertexScalarMap, typename VertexColorMap>
Coloring_result compute_coloring(const TriangleMesh& tmesh, VertexScalarMap scalar_map,
                                 VertexColorMap color_map, const Color_mapping& mapping) {
  using Color = typename boost::property_traits<VertexColorMap>::value_type;
  Coloring_result result;
  bool has_finite = false;
  for (auto v : vertices(tmesh)) {
    ++result.number_of_vertices;
    const double x = double(get(scalar_map, v));
    const Rgb rgb = mapping.color(x);
    if constexpr (std::is_same_v<Color, Rgb>)
      put(color_map, v, rgb);
    else
      put(color_map, v, Color(rgb[0], rgb[1], rgb[2]));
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

}  // namespace prominent

#endif  // PROMINENT_COMPUTE_COLORING_H
