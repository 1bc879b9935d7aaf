// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/core/prominent_field.h>

#include <prominent/core/along_field.h>
#include <prominent/core/base_normals.h>
#include <prominent/core/differential_quantities.h>
#include <prominent/core/relief_directions.h>
#include <prominent/core/scan_estimates.h>
#include <prominent/core/smooth_field.h>

#include "core/feature_direction_rule.h"
#include "core/neighborhood.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace prominent::core {

namespace {

/// Times the stages of the chain and turns the progress of its first three (jets, base normals, relief
/// directions), each from 0 to 1, into one progress of the whole chain; the feature rule and the solve do
/// not report.
class Stage_clock {
 public:
  Stage_clock(const std::function<void(double)>& progress,
              std::vector<std::pair<std::string, double>>& seconds)
      : progress_(progress), seconds_(seconds), start_(std::chrono::steady_clock::now()) {}

  /// returns the progress callback of the reporting stage `stage` (empty when the chain has none).
  std::function<void(double)> progress_of(int stage) const {
    if (!progress_) return {};
    return [this, stage](double fraction) { progress_((stage + fraction) / reporting_stages); };
  }

  /// ends the stage `name`, which started when the previous one ended.
  void lap(const char* name) {
    const auto now = std::chrono::steady_clock::now();
    seconds_.emplace_back(name, std::chrono::duration<double>(now - start_).count());
    start_ = now;
  }

 private:
  static constexpr double reporting_stages = 3;
  const std::function<void(double)>& progress_;
  std::vector<std::pair<std::string, double>>& seconds_;
  std::chrono::steady_clock::time_point start_;
};

/// returns `settings` with the chain's threads and progress.
template <typename Settings>
Settings with_execution(Settings settings, int threads, std::function<void(double)> progress) {
  settings.threads = threads;
  settings.progress = std::move(progress);
  return settings;
}

/// returns 1.4826 times the median absolute deviation of `x` from its median (the standard deviation of
/// its majority, when that majority is Gaussian). \pre `x` is not empty
double robust_deviation(std::vector<double> x) {
  const auto middle = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
  std::nth_element(x.begin(), middle, x.end());
  const double median = *middle;
  for (double& y : x) y = std::abs(y - median);
  std::nth_element(x.begin(), middle, x.end());
  return 1.4826 * *middle;
}

/// returns the Pearson correlation of `a` and `b` with the squared robust deviation of each (its noise,
/// when most vertices carry noise only) taken out of its variance; -1 when either has no variance left.
double disattenuated_correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size();
  if (n < 2) return -1;
  double mean_a = 0, mean_b = 0;
  for (std::size_t i = 0; i < n; ++i) mean_a += a[i], mean_b += b[i];
  mean_a /= double(n), mean_b /= double(n);
  double aa = 0, bb = 0, ab = 0;
  for (std::size_t i = 0; i < n; ++i) {
    aa += (a[i] - mean_a) * (a[i] - mean_a);
    bb += (b[i] - mean_b) * (b[i] - mean_b);
    ab += (a[i] - mean_a) * (b[i] - mean_b);
  }
  aa /= double(n), bb /= double(n), ab /= double(n);
  const double noise_a = robust_deviation(a), noise_b = robust_deviation(b);
  const double signal_a = aa - noise_a * noise_a, signal_b = bb - noise_b * noise_b;
  if (!(signal_a > 0) || !(signal_b > 0)) return -1;
  return ab / std::sqrt(signal_a * signal_b);
}

/// sets the scan's estimated noise in `result` (`estimated_noise`, and `noise_anisotropy` where it
/// applied).
void estimate_noise(const Array_mesh& mesh, int threads, Prominent_field_result& result) {
  Scan_estimate_settings scan;
  scan.threads = threads;
  const Scan_estimates estimates = estimate_scan(mesh, scan);
  result.estimated_noise = estimates.noise;
  if (estimates.is_noise_anisotropic) result.noise_anisotropy = estimates.noise_anisotropy;
}

/// the scale test reads every vertex of a mesh up to this size, and on a larger one this many vertices in
/// `scale_test_patches` patches of nearby vertices spread over the vertex order (and the vertices their
/// averages reach): its statistics need a sample, not every vertex, and the 2-ring jets of a million
/// vertices would cost more than the rest of the test.
constexpr std::size_t scale_test_vertices = 25000;
constexpr std::size_t scale_test_patches = 32;

/// The vertices the scale test averages at (`centres`; empty: all) and those it needs the jets of
/// (`needed`; empty: all).
struct Scale_test_sample {
  std::vector<Index> centres, needed;
};

/// returns the sample of the scale test on `mesh` whose averages reach `reach` (mesh units).
Scale_test_sample scale_test_sample(const Array_mesh& mesh, double reach) {
  Scale_test_sample sample;
  const std::size_t n = mesh.size();
  if (n <= scale_test_vertices) return sample;
  const std::size_t per_patch = scale_test_vertices / scale_test_patches;
  internal::Neighborhood_gatherer gatherer(n);
  std::vector<std::uint8_t> is_centre(n, 0), is_needed(n, 0);
  std::vector<Index> patch, ball;
  for (std::size_t p = 0; p < scale_test_patches; ++p) {
    const Index seed = Index(p * n / scale_test_patches);
    std::size_t previous = 0;
    for (int rings = 1;; ++rings) {  // grow the patch ring by ring until it is large enough or stops
      gatherer.gather_rings(mesh, seed, rings, patch);
      if (patch.size() >= per_patch || patch.size() == previous) break;
      previous = patch.size();
    }
    for (Index i : patch)
      if (!is_centre[i]) is_centre[i] = 1, sample.centres.push_back(i);
  }
  for (Index i : sample.centres) {
    gatherer.gather_ball(mesh, i, reach, ball);
    for (Index j : ball)
      if (!is_needed[j]) is_needed[j] = 1, sample.needed.push_back(j);
  }
  return sample;
}

}  // namespace

Field_values compute_prominent_field(const Array_mesh& mesh, const Field_settings& settings) {
  const std::size_t n = mesh.size();
  Field_values values;
  Prominent_field_result& result = values.result;
  result.number_of_vertices = n;
  Stage_clock clock(settings.progress, values.stage_seconds);

  Differential_quantities_settings jets = settings.jets;
  if (settings.is_scale_adaptive && !(jets.radius.value > 0)) {
    estimate_noise(mesh, settings.threads, result);
    const Noise_adapted_scales scales = noise_adapted_scales(result.estimated_noise);
    result.adaptive_jet_radius = scales.jet_radius;
    result.adaptive_smoothing = scales.smoothing_along;
    if (result.adaptive_jet_radius > 0) jets.radius = edge_lengths(result.adaptive_jet_radius);
  }
  result.differential_quantities = estimate_differential_quantities(
      mesh, with_execution(jets, settings.threads, clock.progress_of(0)), values.differential_quantities);
  result.median_edge_length = result.differential_quantities.median_edge_length;
  clock.lap("jets");

  Base_normals_settings base;
  base.base_scale = settings.base_scale;
  result.base_normals = compute_base_normals(
      mesh, with_execution(base, settings.threads, clock.progress_of(1)), values.base_normals);
  clock.lap("base normals");

  std::vector<Eigen::Vector3d> normals(n);
  for (std::size_t i = 0; i < n; ++i) normals[i] = values.differential_quantities[i].normal;
  Relief_directions_settings relief;
  relief.fit_radius = settings.fit_radius;
  Relief_direction_values reliefs;
  result.relief_directions =
      compute_relief_directions(mesh, normals, values.base_normals,
                                with_execution(relief, settings.threads, clock.progress_of(2)), reliefs);
  values.relief_directions = std::move(reliefs.directions);
  values.relief_residuals = std::move(reliefs.residuals);
  values.relief_absolute_residuals = std::move(reliefs.absolute_residuals);
  values.relief_strengths = std::move(reliefs.strengths);
  values.relief_bends = std::move(reliefs.bends);
  values.relief_curvatures = std::move(reliefs.curvatures);
  clock.lap("relief directions");

  const double l = result.median_edge_length;
  internal::Feature_rule rule;
  rule.curvature_threshold = settings.curvature_threshold / l;
  rule.residual_threshold = settings.residual_threshold;
  rule.strength_threshold = settings.strength_threshold.resolve(l);
  rule.literal_residual = settings.literal_edge_threshold > 0;
  rule.literal_residual_threshold = settings.literal_edge_threshold / l;
  if ((settings.bend_noise_factor > 0 || settings.strength_noise_factor > 0) &&
      result.estimated_noise < 0)  // not estimated for the jets
    estimate_noise(mesh, settings.threads, result);
  rule.bend_threshold =
      std::max(settings.bend_threshold.resolve(l),
               settings.bend_noise_factor > 0 ? settings.bend_noise_factor * result.estimated_noise * l : 0.);
  result.bend_threshold = rule.bend_threshold;
  if (settings.strength_noise_factor > 0)
    rule.strength_threshold =
        std::max(rule.strength_threshold, settings.strength_noise_factor * result.estimated_noise * l);
  result.curvature_threshold = rule.curvature_threshold;
  result.strength_threshold = rule.strength_threshold;
  result.residual_threshold = rule.residual_threshold;
  values.alphas.resize(n);
  values.betas.resize(n);
  values.feature_directions.resize(n);
  const std::vector<double>& step_residuals =
      rule.literal_residual ? values.relief_absolute_residuals : values.relief_residuals;
  for (std::size_t i = 0; i < n; ++i) {
    const Jet_quantities& q = values.differential_quantities[i];
    const internal::Feature_direction feature =
        internal::apply_feature_rule(rule, q.k1, q.k2, q.t1, values.relief_directions[i], step_residuals[i],
                                     values.relief_strengths[i], values.relief_bends[i]);
    ++result.alpha_branches[std::size_t(feature.alpha_branch)];
    ++result.beta_branches[std::size_t(feature.beta_branch)];
    values.alphas[i] = feature.alpha;
    values.betas[i] = feature.beta;
    values.feature_directions[i] = feature.direction;
  }

  result.field = compute_smooth_field(mesh, normals, values.feature_directions, values.betas, settings.smooth,
                                      values.prominent_directions);
  result.is_solved = result.field.is_solved;
  values.prominent_curvatures.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    values.prominent_curvatures[i] =
        normal_curvature(values.differential_quantities[i], values.prominent_directions[i]);
  clock.lap("features and field solve");

  // the scale test (doc/method.md §13): does the relief along the field look at the noise's radius as it
  // does at 2 rings?
  if (settings.is_scale_adaptive && result.adaptive_jet_radius > 0 && result.adaptive_smoothing > 0 &&
      settings.scale_agreement_threshold > 0 && result.is_solved) {
    Differential_quantities_settings fine = with_execution(settings.jets, settings.threads, {});
    fine.radius = Length{};
    const double l = mesh.median_edge_length;
    const Along_field_settings smoothing;
    const double along = result.adaptive_smoothing * l, across = smoothing.sigma_across.resolve(l);
    const Scale_test_sample sample = scale_test_sample(mesh, smoothing.reach * along);
    std::vector<Jet_quantities> at_rings;
    Differential_quantities_result fine_result =
        sample.needed.empty() ? estimate_differential_quantities(mesh, fine, at_rings)
                              : estimate_differential_quantities_at(mesh, fine, sample.needed, at_rings);
    std::vector<double> fine_curvatures(n);
    for (std::size_t i = 0; i < n; ++i)
      fine_curvatures[i] = normal_curvature(at_rings[i], values.prominent_directions[i]);
    // both averaged along the field as the coloring averages kappa(s), then compared at the sample
    std::vector<Eigen::Vector3d> field_normals(n);
    for (std::size_t i = 0; i < n; ++i) field_normals[i] = values.differential_quantities[i].normal;
    std::vector<double> fine_averaged, averaged;
    average_along_directions(mesh, {&fine_curvatures, &values.prominent_curvatures},
                             values.prominent_directions, field_normals, along, across, smoothing.reach,
                             settings.threads, {&fine_averaged, &averaged}, sample.centres);
    if (!sample.centres.empty()) {
      std::vector<double> fine_at, at;
      for (Index i : sample.centres) fine_at.push_back(fine_averaged[i]), at.push_back(averaged[i]);
      fine_averaged = std::move(fine_at), averaged = std::move(at);
    }
    result.scale_agreement = disattenuated_correlation(fine_averaged, averaged);
    if (result.scale_agreement >= 0 && result.scale_agreement < settings.scale_agreement_threshold) {
      if (!sample.needed.empty()) {  // the jets of every vertex now
        fine_result = estimate_differential_quantities(mesh, fine, at_rings);
        for (std::size_t i = 0; i < n; ++i)
          fine_curvatures[i] = normal_curvature(at_rings[i], values.prominent_directions[i]);
      }
      result.is_fine_relief = true;
      values.differential_quantities = std::move(at_rings);
      result.differential_quantities = fine_result;
      values.prominent_curvatures = std::move(fine_curvatures);
    }
    clock.lap("scale test");
  }
  return values;
}

}  // namespace prominent::core
