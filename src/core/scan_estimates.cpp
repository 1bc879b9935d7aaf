// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/core/scan_estimates.h>

#include <prominent/core/differential_quantities.h>

#include "core/neighborhood.h"
#include "core/parallel.h"
#include "core/quadric_fit.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace prominent::core {

namespace {

using internal::parallel_for_each_index;
using internal::Thread_local;

/// returns the `q`-quantile of `values` (reordered).
double quantile(std::vector<double>& values, double q) {
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * double(values.size())));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
  return values[k];
}

/// returns `samples` vertices of the `n` (0: all), evenly spread over the vertex order, in increasing order.
std::vector<Index> evenly_spread(std::size_t n, std::size_t samples) {
  if (samples == 0 || samples > n) samples = n;
  const double stride = double(n) / double(samples);
  std::vector<Index> spread(samples);
  for (std::size_t s = 0; s < samples; ++s)
    spread[s] = Index(std::min(n - 1, static_cast<std::size_t>(double(s) * stride)));
  spread.erase(std::unique(spread.begin(), spread.end()), spread.end());
  return spread;
}

/// returns the vertex reached from `start` by moving to the neighbour nearest to `target` while one is
/// nearer than the current vertex.
Index nearest_by_descent(const Array_mesh& mesh, Index start, const Eigen::Vector3d& target) {
  Index current = start;
  double best = (mesh.points[current] - target).squaredNorm();
  for (;;) {
    Index next = current;
    for (Index k = mesh.neighbor_offsets[current]; k < mesh.neighbor_offsets[current + 1]; ++k) {
      const Index j = mesh.neighbors[k];
      const double d = (mesh.points[j] - target).squaredNorm();
      if (d < best) {
        best = d;
        next = j;
      }
    }
    if (next == current) return current;
    current = next;
  }
}

constexpr Index no_vertex = std::numeric_limits<Index>::max();

/// measures `estimates.feature_scale` (see `Scan_estimates`), `estimates.noise` being set.
void estimate_feature_scale(const Array_mesh& mesh, const Scan_estimate_settings& settings,
                            Scan_estimates& estimates) {
  const std::size_t n = mesh.size();
  const double l = mesh.median_edge_length;
  const int lags = std::max(1, static_cast<int>(settings.feature_window / settings.feature_step));
  const std::vector<Index> sampled = evenly_spread(n, settings.feature_samples);

  // the jets of the coloring at this noise: 2 rings, or the radius the noise asks for
  Differential_quantities_settings jets_settings;
  jets_settings.threads = settings.threads;
  const double radius = noise_adapted_scales(estimates.noise).jet_radius;
  if (radius > 0) jets_settings.radius = edge_lengths(radius);
  estimates.feature_jet_radius = radius;
  std::vector<Jet_quantities> jets;
  estimate_differential_quantities_at(mesh, jets_settings, sampled, jets);

  // from each sampled vertex, walk along the surface to either side along t1 in steps of
  // `feature_step` l: a point moved in the tangent plane of the vertex nearest to it, which the descent
  // follows; the walk ends at a border (the point leaves the surface) or a vertex without a normal
  std::vector<Index> walked(sampled.size() * std::size_t(2 * lags), no_vertex);
  parallel_for_each_index(sampled.size(), settings.threads, {}, [&](std::size_t s) {
    const Index start = sampled[s];
    const Jet_quantities& q = jets[start];
    if (q.is_fallback || q.t1.isZero()) return;
    for (int side = 0; side < 2; ++side) {
      Index current = start;
      Eigen::Vector3d point = mesh.points[start], along = (side == 0 ? 1.0 : -1.0) * q.t1;
      for (int k = 0; k < lags; ++k) {
        point += settings.feature_step * l * along;
        current = nearest_by_descent(mesh, current, point);
        const Eigen::Vector3d normal = area_weighted_vertex_normal(mesh, current);
        point -= (point - mesh.points[current]).dot(normal) * normal;
        along = unit_or_zero(along - along.dot(normal) * normal);
        if (normal.isZero() || along.isZero() || (point - mesh.points[current]).norm() > 0.75 * l) break;
        walked[s * std::size_t(2 * lags) + std::size_t(side * lags + k)] = current;
      }
    }
  });
  std::vector<Index> reached;
  std::vector<std::uint8_t> is_fitted(n, 0);
  for (Index i : sampled) is_fitted[i] = 1;
  for (Index j : walked)
    if (j != no_vertex && !is_fitted[j]) {
      is_fitted[j] = 1;
      reached.push_back(j);
    }
  std::sort(reached.begin(), reached.end());
  // the second fit resets every vertex's jet (one array of the vertex count, not two): keep the samples'
  std::vector<Jet_quantities> sampled_jets;
  sampled_jets.reserve(sampled.size());
  for (Index i : sampled) sampled_jets.push_back(jets[i]);
  estimate_differential_quantities_at(mesh, jets_settings, reached, jets);
  for (std::size_t s = 0; s < sampled.size(); ++s) jets[sampled[s]] = sampled_jets[s];

  // the autocorrelation, summed in the vertex order (the result does not depend on the threads)
  const auto mean_curvature = [&](Index i) { return 0.5 * (jets[i].k1 + jets[i].k2); };
  std::vector<double> products(std::size_t(lags), 0), squares(std::size_t(lags), 0);
  std::size_t used = 0;
  for (std::size_t s = 0; s < sampled.size(); ++s) {
    const double h = mean_curvature(sampled[s]);
    bool is_used = false;
    for (int k = 0; k < 2 * lags; ++k) {
      const Index j = walked[s * std::size_t(2 * lags) + std::size_t(k)];
      if (j == no_vertex) continue;
      products[std::size_t(k % lags)] += h * mean_curvature(j);
      squares[std::size_t(k % lags)] += h * h;
      is_used = true;
    }
    if (is_used) ++used;
  }
  estimates.number_of_feature_samples = used;
  double previous = 1;  // the autocorrelation at lag 0
  for (int k = 0; k < lags; ++k) {
    if (!(squares[std::size_t(k)] > 0)) return;  // no curvature, or no walk this far
    const double c = products[std::size_t(k)] / squares[std::size_t(k)];
    if (c <= 0) {  // the first zero, between lags k and k + 1 (in steps)
      estimates.feature_scale = (double(k) + previous / (previous - c)) * settings.feature_step;
      return;
    }
    previous = c;
  }
}

}  // namespace

Scan_estimates estimate_scan(const Array_mesh& mesh, const Scan_estimate_settings& settings) {
  Scan_estimates estimates;
  const double l = mesh.median_edge_length;
  estimates.median_edge_length = l;
  const std::size_t n = mesh.size();
  if (n == 0 || !(l > 0)) return estimates;
  const std::vector<Index> sampled = evenly_spread(n, settings.samples);
  std::vector<double> residuals(sampled.size(), std::numeric_limits<double>::quiet_NaN());
  Thread_local<internal::Neighborhood_gatherer> gatherers([n] { return internal::Neighborhood_gatherer(n); });
  Thread_local<std::vector<Index>> rings([] { return std::vector<Index>(); });
  Thread_local<std::vector<Eigen::Vector3d>> points([] { return std::vector<Eigen::Vector3d>(); });
  parallel_for_each_index(sampled.size(), settings.threads, {}, [&](std::size_t s) {
    const Index i = sampled[s];
    std::vector<Index>& ring = rings.local();
    gatherers.local().gather_rings(mesh, i, 2, ring);
    std::vector<Eigen::Vector3d>& local = points.local();
    local.clear();
    for (Index j : ring) local.push_back(mesh.points[j]);
    residuals[s] = internal::fit_height_quadric(local).residual;
  });
  residuals.erase(
      std::remove_if(residuals.begin(), residuals.end(), [](double r) { return !std::isfinite(r); }),
      residuals.end());
  estimates.number_of_samples = residuals.size();
  if (residuals.empty()) return estimates;
  estimates.noise = quantile(residuals, 0.5) / l;
  estimates.noise_p90 = quantile(residuals, 0.9) / l;
  if (settings.is_feature_scale_wanted) estimate_feature_scale(mesh, settings, estimates);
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
