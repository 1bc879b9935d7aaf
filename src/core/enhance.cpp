// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/core/enhancement.h>

#include "core/checked_moves.h"
#include "core/normal_filter.h"
#include "core/outliers.h"
#include "core/planar_regions.h"
#include "core/relief_enhancer.h"

#include <prominent/core/prominent_field.h>
#include <prominent/core/scan_estimates.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <chrono>
#include <utility>

namespace prominent::core {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

Enhancement_result enhance_relief(Array_mesh& mesh, const Enhance_settings& settings,
                                  const Enhancement_inputs& inputs) {
  const std::size_t n = mesh.size();
  CGAL_precondition(settings.inflation_factor >= 0);
  CGAL_precondition(inputs.prominent_directions.empty() || inputs.prominent_directions.size() == n);
  CGAL_precondition(inputs.base_normals.empty() || inputs.base_normals.size() == n);
  CGAL_precondition(inputs.betas.empty() || inputs.betas.size() == n);
  CGAL_precondition(inputs.is_constrained.empty() || inputs.is_constrained.size() == n);
  const double l = mesh.median_edge_length;
  const double sigma_c = settings.filter_scale.resolve(l);
  CGAL_precondition(sigma_c > 0);
  const double mu = settings.inflation_factor;
  const bool is_prominent = settings.filter_kind == Bilateral_filter_kind::prominent;
  const bool is_normal_filter = settings.filter_kind == Bilateral_filter_kind::normals;
  const bool is_one_ring = settings.filter_neighborhood == Filter_neighborhood::one_ring;
  const bool is_steered = is_normal_filter && settings.normal_along_factor > 1;
  // tau kappa is a length: tau = flow_step * l, so that edge_lengths(f) is f l^2
  const double tau = settings.flow_step.resolve(l) * l;
  const double cap = settings.flow_step_cap.resolve(l);
  const double radius = settings.height_range_radius.resolve(l);
  std::vector<std::uint8_t> is_constrained = inputs.is_constrained;
  is_constrained.resize(n, 0);

  Enhancement_result result;
  result.number_of_vertices = n;
  result.median_edge_length = l;
  const std::vector<Eigen::Vector3d> original = mesh.points;
  std::vector<Eigen::Vector3d> directions = inputs.prominent_directions, base_normals = inputs.base_normals;
  std::vector<double> betas = inputs.betas;
  const bool needs_directions =
      settings.flow_iterations != 0 || (settings.bilateral_iterations != 0 && (is_prominent || is_steered));
  auto start = Clock::now();
  if (needs_directions && (directions.empty() || (settings.flow_iterations != 0 && base_normals.empty()))) {
    Array_mesh smoothed = mesh;
    if (settings.pre_smoothing_iterations > 0) {
      internal::Relief_enhancer smoother(smoothed, is_constrained, settings.threads, false, l);
      smoother.filter(settings.pre_smoothing_iterations, sigma_c, nullptr, mu, is_one_ring);
      smoothed.median_edge_length = median_edge_length(smoothed);
    }
    Field_settings field_settings = settings.field;
    field_settings.threads = settings.threads;
    field_settings.progress = nullptr;
    Field_values field = compute_prominent_field(smoothed, field_settings);
    result.is_field_computed = true;
    result.field = field.result;
    if (directions.empty()) directions = std::move(field.prominent_directions);
    if (base_normals.empty()) base_normals = std::move(field.base_normals);
    betas = std::move(field.betas);
  }
  result.field_seconds = seconds_since(start);

  // the input's noise, estimated once, before any step moves it, when a step derives a parameter from it;
  // a scan without measurable noise is neither relaxed nor filtered (benchmark/RESULTS-enhance.md, "Clean
  // scans")
  const bool is_range_factor_automatic = is_normal_filter && settings.bilateral_iterations != 0 &&
                                         !(settings.normal_range_sigma > 0) &&
                                         !(settings.normal_range_factor > 0);
  const bool is_outlier_step = settings.outlier_threshold > 0 && settings.bilateral_iterations != 0;
  const bool is_plane_step =
      is_normal_filter && settings.plane_flatness > 0 && settings.bilateral_iterations != 0;
  if ((settings.tangential_iterations == automatic_iterations && settings.bilateral_iterations != 0) ||
      settings.bilateral_iterations == automatic_iterations ||
      (is_normal_filter && settings.normal_iterations == automatic_iterations) || is_range_factor_automatic ||
      is_outlier_step || is_plane_step) {
    Scan_estimate_settings scan_settings;
    scan_settings.threads = settings.threads;
    scan_settings.is_feature_scale_wanted = is_range_factor_automatic;
    result.scan = estimate_scan(mesh, scan_settings);
  }
  const bool is_quiet = result.scan.noise < Noise_adapted_scales::quiet_noise;

  internal::Relief_enhancer enhancer(mesh, is_constrained, settings.threads, settings.do_safety_check, l);
  start = Clock::now();
  // sparse outliers onto the surface through their 2-ring, before anything averages them in; on a scan
  // without measurable noise (where the filter does not run) a scanner's spikes too
  if (is_outlier_step) {
    internal::Outlier_parameters outliers;
    outliers.noise = (is_quiet ? quiet_outlier_noise : result.scan.noise) * l;
    outliers.threshold = settings.outlier_threshold;
    outliers.threads = settings.threads;
    std::vector<Eigen::Vector3d> moved =
        internal::outlier_positions(mesh, outliers, is_constrained, result.number_of_outliers);
    if (result.number_of_outliers > 0) enhancer.move_to(std::move(moved));
  }
  result.tangential_iterations = settings.tangential_iterations;
  if (result.tangential_iterations == automatic_iterations)
    result.tangential_iterations =
        settings.bilateral_iterations == 0 || is_quiet ? 0 : automatic_tangential_iterations;
  if (result.tangential_iterations > 0)
    enhancer.relax_tangentially(result.tangential_iterations, tangential_step,
                                directions.empty() ? nullptr : &directions, betas.empty() ? nullptr : &betas);
  if (is_normal_filter && settings.bilateral_iterations != 0) {
    internal::Normal_filter_parameters parameters;
    parameters.spatial_sigma = settings.normal_scale.resolve(l);
    parameters.range_sigma = settings.normal_range_sigma;
    parameters.range_factor = settings.normal_range_factor;
    if (!(parameters.range_factor > 0))
      parameters.range_factor = feature_adapted_range_factor(result.scan.feature_scale);
    parameters.along_factor = settings.normal_along_factor;
    parameters.directions = is_steered ? &directions : nullptr;
    parameters.feature_weights = is_steered && !betas.empty() ? &betas : nullptr;
    parameters.unguided_spread_factor = settings.normal_unguided_spread_factor;
    parameters.threads = settings.threads;
    internal::Normal_filter filter(mesh, parameters);
    // one iteration: the normals of the current surface filtered once, then the surface fitted to them
    std::vector<Eigen::Vector3d> fitted = mesh.points;
    internal::Vertex_fit_buffers fit_buffers;
    const auto step = [&] {
      filter.set_points(fitted);
      filter.iterate(1);
      internal::fit_vertices_to_normals(mesh, fitted, filter.normals(), settings.vertex_iterations,
                                        is_constrained, settings.threads, fit_buffers);
    };
    int iterations = 0;
    if (settings.normal_iterations == automatic_iterations && is_quiet) {
      // a clean scan is not filtered, as with the other filters
    } else if (settings.normal_iterations == automatic_iterations) {
      // the discrepancy principle: filter until the fitted surface is as far from the input as the noise
      const double target = settings.normal_discrepancy * result.scan.noise * l;
      double previous = 0;
      std::vector<Eigen::Vector3d> previous_fit = mesh.points;
      while (iterations < automatic_normal_iteration_limit) {
        step();
        ++iterations;
        const double discrepancy =
            internal::normal_discrepancy(mesh, fitted, mesh.points, is_constrained, settings.threads);
        if (discrepancy >= target) {
          if (target - previous < discrepancy - target) {  // the closer of the two
            fitted.swap(previous_fit);
            --iterations;
          }
          break;
        }
        if (discrepancy < previous * 1.001) break;  // the filter has converged short of the target
        previous = discrepancy;
        previous_fit = fitted;
      }
    } else {
      for (iterations = 0; iterations < settings.normal_iterations; ++iterations) step();
    }
    // the filtered normals are the surface the safety check keeps the faces facing along: under noise along
    // the surface the input's own faces, folded over, turn its mollified normals (RESULTS-enhance.md,
    // "The safety check's reference")
    if (iterations > 0) enhancer.set_surface_normals(filter.normals());
    const std::vector<Eigen::Vector3d> unfiltered =
        is_plane_step && iterations > 0 ? mesh.points : std::vector<Eigen::Vector3d>();
    result.bilateral = enhancer.move_to(std::move(fitted));
    // planar regions onto their planes, tested on the scan before the filter, in a move of their own: the
    // filter's move has untangled what it could, so the check refuses any defect the planes would add
    if (is_plane_step && iterations > 0) {
      internal::Plane_snap_parameters planes;
      planes.noise = result.scan.noise * l;
      planes.flatness = settings.plane_flatness;
      planes.threads = settings.threads;
      std::vector<Eigen::Vector3d> planar = mesh.points;
      const internal::Plane_snap_result snapped =
          internal::snap_planar_regions(mesh, planar, unfiltered, is_constrained, planes);
      result.number_of_planes = snapped.number_of_regions;
      result.number_of_plane_vertices = snapped.number_of_snapped;
      result.number_of_curved_regions = snapped.number_of_rejected;
      result.number_of_plane_folds = snapped.number_of_folded;
      result.number_of_plane_folds_left = snapped.number_of_still_folded;
      if (snapped.number_of_snapped > 0) {
        // inside a region the plane is the surface the faces must face along: the filtered normals of faces
        // folded over follow the fold, and would count their unfolding as folding them
        std::vector<Eigen::Vector3d> surface = filter.normals();
        for (std::size_t f = 0; f < surface.size(); ++f)
          if (!snapped.plane_normals[f].isZero()) surface[f] = snapped.plane_normals[f];
        enhancer.set_surface_normals(surface);
        enhancer.move_to(std::move(planar));
      }
    }
    result.bilateral.iterations = iterations;
    result.bilateral.filter_scale = parameters.spatial_sigma;
    if (!filter.range_sigmas().empty()) {
      result.bilateral.first_range_sigma = filter.range_sigmas().front();
      result.bilateral.last_range_sigma = filter.range_sigmas().back();
      result.bilateral.range_factor = parameters.range_factor;
    }
    // of the result, after the safety check held some moves back
    result.normal_discrepancy =
        internal::normal_discrepancy(mesh, mesh.points, original, is_constrained, settings.threads) / l;
  } else {
    int iterations = settings.bilateral_iterations;
    if (iterations == automatic_iterations) iterations = is_quiet ? 0 : automatic_bilateral_iterations;
    result.bilateral =
        enhancer.filter(iterations, sigma_c, is_prominent ? &directions : nullptr, mu, is_one_ring);
  }
  result.bilateral_seconds = seconds_since(start);
  start = Clock::now();
  // the vertices the flow may move (> 1/2): the given features, or the field's if asked
  std::vector<double> flow_mask;
  if (!inputs.betas.empty())
    flow_mask = inputs.betas;
  else if (settings.is_flow_on_features_only && !betas.empty())
    flow_mask = betas;
  result.flow = enhancer.flow(settings.flow_iterations, tau, cap, radius, directions, base_normals,
                              flow_mask.empty() ? nullptr : &flow_mask);
  result.flow_seconds = seconds_since(start);

  result.number_of_held_back = enhancer.number_of_held_back();
  for (std::size_t i = 0; i < n; ++i)
    result.largest_move = std::max(result.largest_move, (mesh.points[i] - original[i]).norm());
  return result;
}

}  // namespace prominent::core

namespace prominent::internal {

std::size_t apply_checked_moves(const Array_mesh& mesh, std::vector<Eigen::Vector3d>& points,
                                std::vector<Eigen::Vector3d> proposed,
                                const std::vector<Eigen::Vector3d>& surface_normals, int threads) {
  Move_safety safety(mesh, threads);
  if (!surface_normals.empty()) safety.set_surface_normals(surface_normals);
  std::vector<std::uint8_t> is_held_back(mesh.size(), 0);
  return safety.apply(points, proposed, is_held_back);
}

}  // namespace prominent::internal

namespace prominent {

double feature_adapted_range_factor(double feature_scale) {
  using F = Feature_adapted_range_factor;
  if (!(feature_scale > 0)) return F::wide_factor;
  const double t = std::clamp(
      (feature_scale - F::narrow_feature_scale) / (F::wide_feature_scale - F::narrow_feature_scale), 0.0,
      1.0);
  return F::narrow_factor + t * (F::wide_factor - F::narrow_factor);
}

}  // namespace prominent
