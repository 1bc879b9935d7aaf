// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/core/scan_estimates.h>

#include "core/neighborhood.h"
#include "core/parallel.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace prominent::core {

namespace {

using internal::parallel_for_each_index;
using internal::Thread_local;

/// the fewest points of a 2-ring fitted (a quadric has 6 coefficients).
constexpr std::size_t minimal_points = 10;

/// returns the residual standard deviation of the least-squares quadric height fit to `points` in the
/// frame of their principal axes, or NaN when there are too few points.
double quadric_residual(const std::vector<Eigen::Vector3d>& points) {
  const std::size_t n = points.size();
  if (n < minimal_points) return std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Matrix3d axes = eigen.eigenvectors();  // columns by increasing eigenvalue: normal first
  Eigen::Matrix<double, 6, 6> normal_matrix = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> right = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<Eigen::Matrix<double, 6, 1>> rows(n);
  std::vector<double> heights(n);
  double scale = 0;
  for (const auto& p : points) scale = std::max(scale, (p - mean).norm());
  if (!(scale > 0)) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d q = axes.transpose() * (points[k] - mean) / scale;
    const double x = q.y(), y = q.z();
    rows[k] << 1, x, y, x * x, x * y, y * y;
    heights[k] = q.x();
    normal_matrix += rows[k] * rows[k].transpose();
    right += rows[k] * heights[k];
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(normal_matrix);
  if (solver.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::Matrix<double, 6, 1> coefficients = solver.solve(right);
  double sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = heights[k] - rows[k].dot(coefficients);
    sum += r * r;
  }
  return std::sqrt(sum / double(n - 6)) * scale;
}

/// returns the `q`-quantile of `values` (reordered).
double quantile(std::vector<double>& values, double q) {
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * double(values.size())));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
  return values[k];
}

}  // namespace

Scan_estimates estimate_scan(const Array_mesh& mesh, const Scan_estimate_settings& settings) {
  Scan_estimates estimates;
  const double l = mesh.median_edge_length;
  estimates.median_edge_length = l;
  const std::size_t n = mesh.size();
  if (n == 0 || !(l > 0)) return estimates;
  const std::size_t samples = settings.samples == 0 ? n : std::min(n, settings.samples);
  const double stride = double(n) / double(samples);
  std::vector<double> residuals(samples, std::numeric_limits<double>::quiet_NaN());
  Thread_local<internal::Neighborhood_gatherer> gatherers([n] { return internal::Neighborhood_gatherer(n); });
  Thread_local<std::vector<Index>> rings([] { return std::vector<Index>(); });
  Thread_local<std::vector<Eigen::Vector3d>> points([] { return std::vector<Eigen::Vector3d>(); });
  parallel_for_each_index(samples, settings.threads, {}, [&](std::size_t s) {
    const Index i = Index(std::min(n - 1, static_cast<std::size_t>(double(s) * stride)));
    std::vector<Index>& ring = rings.local();
    gatherers.local().gather_rings(mesh, i, 2, ring);
    std::vector<Eigen::Vector3d>& local = points.local();
    local.clear();
    for (Index j : ring) local.push_back(mesh.points[j]);
    residuals[s] = quadric_residual(local);
  });
  residuals.erase(
      std::remove_if(residuals.begin(), residuals.end(), [](double r) { return !std::isfinite(r); }),
      residuals.end());
  estimates.number_of_samples = residuals.size();
  if (residuals.empty()) return estimates;
  estimates.noise = quantile(residuals, 0.5) / l;
  estimates.noise_p90 = quantile(residuals, 0.9) / l;
  return estimates;
}

}  // namespace prominent::core

namespace prominent {

Noise_adapted_scales noise_adapted_scales(double noise) {
  using S = Noise_adapted_scales;
  S scales;
  if (!(noise > S::quiet_noise)) return scales;
  const double t = std::min(1.0, (noise - S::quiet_noise) / (S::loud_noise - S::quiet_noise));
  scales.jet_radius = S::quiet_jet_radius + t * (S::loud_jet_radius - S::quiet_jet_radius);
  scales.smoothing_along = t * S::loud_smoothing;
  return scales;
}

}  // namespace prominent
