// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_COLORING_H
#define PROMINENT_CORE_COLORING_H

// Prominent coloring (paper §5, Eq. 9; doc/method.md §9) and its baselines in the compiled core: a scalar per
// vertex mapped to a grey level or a colour through the transfer  1/2 + arctan(lambda x) / pi  (or a linear
// range), then through a named colour map. The same `Color_mapping` can be reused across a batch of meshes
// so that equal scalars get equal colours.
//
// Scale rule of the data-chosen lambda: lambda = tan(0.45 pi) / P95(|x|), so that the 95th percentile of
// |x| maps to 0.05 or 0.95 of the map. Curvature scales as 1/s when a mesh is scaled by s, hence lambda
// scales as s and lambda x, the colours, do not change.

#include <prominent/core/constants.h>
#include <prominent/core/field_types.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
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

/// Which per-vertex scalar a curvature coloring shows (doc/method.md §9); all convex-positive.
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
    if (transfer_ == Color_transfer::arctan) return 0.5 + std::atan(lambda_ * x) / pi;
    return std::clamp((x - low_) / (high_ - low_), 0.0, 1.0);
  }
  /// returns the colour of `x`.
  Rgb color(double x) const { return color_of_value(value(x), map_); }

  /// returns the colour at position `t` in [0, 1] of `map`.
  static Rgb color_of_value(double t, Color_map_name map);

 private:
  Color_transfer transfer_ = Color_transfer::arctan;
  Color_map_name map_ = Color_map_name::grey;
  double lambda_ = 1, low_ = 0, high_ = 1;
};

/// How `compute_coloring` chooses its mapping when none is given (the named parameters `color_transfer`,
/// `arctan_lambda` and `colormap`; the CLI's --transfer, --lambda and --colormap).
struct Coloring_settings {
  /// arctan (Eq. 9), or linear over [-P95(|x|), P95(|x|)] (zero in the middle, as the arctan transfer)
  Color_transfer transfer = Color_transfer::arctan;
  /// lambda of the arctan transfer, in inverse units of the scalar; 0: tan(0.45 pi) / P95(|x|), chosen
  /// from the data (scale-invariant)
  double lambda = 0;
  Color_map_name colormap = Color_map_name::grey;  ///< the colour map
};

/// What `compute_coloring` did.
struct Coloring_result {
  std::size_t number_of_vertices = 0;
  std::size_t number_of_non_finite = 0;        ///< scalars that were NaN or infinite (NaN: middle colour)
  double minimum = 0, maximum = 0;             ///< of the finite scalars
  double lowest_value = 0, highest_value = 0;  ///< their positions in the colour map, in [0, 1]
  Color_mapping mapping;                       ///< the mapping used
};

/// returns the PLY column (and Python key) of a curvature scalar: prominent_curvature, mean_curvature,
/// maximal_curvature or maximal_signed_curvature.
inline const char* curvature_scalar_column(Curvature_scalar kind) {
  switch (kind) {
    case Curvature_scalar::prominent:
      return "prominent_curvature";
    case Curvature_scalar::mean:
      return "mean_curvature";
    case Curvature_scalar::maximal:
      return "maximal_curvature";
    case Curvature_scalar::maximal_signed:
      return "maximal_signed_curvature";
  }
  return "curvature";
}

/// returns the scalar `kind` of `q`; `prominent_direction` is used by `Curvature_scalar::prominent` only.
inline double curvature_scalar(const Jet_quantities& q, Curvature_scalar kind,
                               const Eigen::Vector3d& prominent_direction) {
  switch (kind) {
    case Curvature_scalar::prominent:
      return normal_curvature(q, prominent_direction);
    case Curvature_scalar::mean:
      return 0.5 * (q.k1 + q.k2);
    case Curvature_scalar::maximal:
      return q.k1;
    case Curvature_scalar::maximal_signed:
      return std::max(q.k1, q.k2);
  }
  return 0;
}

namespace core {

/// the data-chosen lambda maps the `lambda_percentile` of |x| to 1/2 +- `lambda_saturation` / 2.
constexpr double lambda_percentile = 0.95;
constexpr double lambda_saturation = 0.9;

/// returns the value at fraction `q` of the finite |x| in `values` (the element of rank floor(q (n - 1))),
/// or 0 when there is none.
double absolute_percentile(const std::vector<double>& values, double q);

/// returns lambda = tan(0.45 pi) / P95(|x|) for the scalars `values`: the 95th percentile of |x| maps to
/// 0.05 or 0.95 of the colour map. Falls back to the largest |x| when the percentile is 0, and to 1 when
/// every value is 0 (all then map to 1/2). Non-finite values are ignored.
double arctan_lambda_from_data(const std::vector<double>& values);

/// returns the linear range [-P95(|x|), P95(|x|)] of `values` as a mapping (zero in the middle, as the
/// arctan transfer); falls back like `arctan_lambda_from_data`.
Color_mapping linear_mapping_from_data(const std::vector<double>& values, Color_map_name map);

/// returns the mapping `settings` choose for `values`.
Color_mapping make_color_mapping(const std::vector<double>& values, const Coloring_settings& settings);

/// the number of colours of the uniform map.
constexpr std::size_t uniform_table_size = 256;
/// returns the colours of the uniform map (computed once).
const std::array<Rgb, uniform_table_size>& uniform_color_table();

/// writes `colors[i] = mapping.color(scalars[i])` for every scalar.
/// \return the range of the scalars, where it landed in the colour map, and `mapping`
Coloring_result compute_coloring(const std::vector<double>& scalars, const Color_mapping& mapping,
                                 std::vector<Rgb>& colors);

}  // namespace core
}  // namespace prominent

#endif  // PROMINENT_CORE_COLORING_H
