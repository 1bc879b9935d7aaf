// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_BENCHMARK_SCALE_SELECTION_H
#define PROMINENT_BENCHMARK_SCALE_SELECTION_H

// Per-vertex curvature scale selection, for the experiment of `coloring_quality --select` (issue 12;
// benchmark/RESULTS-coloring.md, "A scale chosen per vertex"): the normal curvature along the prominent
// field estimated by jets of growing neighbourhoods, and two rules choosing one of them per vertex, each
// with the noise of every estimate measured on the scan itself:
// - the intersection of confidence intervals (ICI; Goldenshluger and Nemirovski 1997, Katkovnik 1999): the
//   largest scale whose interval c_k +- g sigma_k meets those of every smaller scale;
// - Lepski's rule (Lepski 1991): the largest scale whose difference to every smaller one stays within g
//   times that difference's own deviation.
// Deviations are robust (1.4826 x the median absolute deviation over all vertices, which the features,
// fewer than half of them, do not move).

#include <prominent/core/array_mesh.h>
#include <prominent/core/differential_quantities.h>
#include <prominent/core/field_types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace prominent::benchmark {

/// The normal curvatures of every scale, smallest first.
struct Multiscale_curvatures {
  std::vector<double> radii;                    ///< in l; 2 rings counted as 2 l
  std::vector<std::vector<double>> curvatures;  ///< [scale][vertex]
};

/// returns 1.4826 times the median absolute deviation of `x` around its median.
inline double robust_deviation(std::vector<double> x) {
  x.erase(std::remove_if(x.begin(), x.end(), [](double v) { return !std::isfinite(v); }), x.end());
  if (x.empty()) return 0;
  const auto middle = x.begin() + std::ptrdiff_t(x.size() / 2);
  std::nth_element(x.begin(), middle, x.end());
  const double median = *middle;
  for (double& v : x) v = std::abs(v - median);
  std::nth_element(x.begin(), middle, x.end());
  return 1.4826 * *middle;
}

/// the curvature along `directions` of jets at each radius of `radii` (in l; 0: 2 rings).
inline Multiscale_curvatures estimate_multiscale_curvatures(const Array_mesh& mesh,
                                                            const std::vector<Eigen::Vector3d>& directions,
                                                            const std::vector<double>& radii, int threads) {
  Multiscale_curvatures m;
  for (const double r : radii) {
    Differential_quantities_settings jets;
    jets.threads = threads;
    if (r > 0) jets.radius = edge_lengths(r);
    std::vector<Jet_quantities> q;
    core::estimate_differential_quantities(mesh, jets, q);
    std::vector<double> c(mesh.size());
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = normal_curvature(q[i], directions[i]);
    m.radii.push_back(r > 0 ? r : 2.0);
    m.curvatures.push_back(std::move(c));
  }
  return m;
}

/// ICI: each scale's deviation from its difference to the largest scale (nested least squares: the
/// difference's variance is the smaller fit's less the larger's; a fit's deviation falls as r^-3).
inline std::vector<double> select_by_intervals(const Multiscale_curvatures& m, double g) {
  const std::size_t scales = m.curvatures.size(), n = m.curvatures.at(0).size(), last = scales - 1;
  std::vector<double> deviations(scales, 0), difference(n);
  for (std::size_t k = 0; k < last; ++k) {
    for (std::size_t i = 0; i < n; ++i) difference[i] = m.curvatures[k][i] - m.curvatures[last][i];
    const double ratio = std::pow(m.radii[k] / m.radii[last], 6);
    deviations[k] = robust_deviation(difference) / std::sqrt(std::max(1 - ratio, 1e-3));
  }
  if (last > 0) deviations[last] = deviations[last - 1] * std::pow(m.radii[last - 1] / m.radii[last], 3);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    double low = -std::numeric_limits<double>::infinity(), high = -low;
    std::size_t keep = 0;
    for (std::size_t k = 0; k < scales; ++k) {
      low = std::max(low, m.curvatures[k][i] - g * deviations[k]);
      high = std::min(high, m.curvatures[k][i] + g * deviations[k]);
      if (!(low <= high)) break;
      keep = k;
    }
    out[i] = m.curvatures[keep][i];
  }
  return out;
}

/// Lepski: every pair's difference deviation measured directly.
inline std::vector<double> select_by_differences(const Multiscale_curvatures& m, double g) {
  const std::size_t scales = m.curvatures.size(), n = m.curvatures.at(0).size();
  std::vector<std::vector<double>> deviation(scales, std::vector<double>(scales, 0));
  std::vector<double> difference(n);
  for (std::size_t k = 1; k < scales; ++k)
    for (std::size_t j = 0; j < k; ++j) {
      for (std::size_t i = 0; i < n; ++i) difference[i] = m.curvatures[k][i] - m.curvatures[j][i];
      deviation[k][j] = robust_deviation(difference);
    }
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t keep = 0;
    for (std::size_t k = 1; k < scales; ++k) {
      bool agrees = true;
      for (std::size_t j = 0; j < k && agrees; ++j)
        agrees = std::abs(m.curvatures[k][i] - m.curvatures[j][i]) <= g * deviation[k][j];
      if (!agrees) break;
      keep = k;
    }
    out[i] = m.curvatures[keep][i];
  }
  return out;
}

}  // namespace prominent::benchmark

#endif  // PROMINENT_BENCHMARK_SCALE_SELECTION_H
