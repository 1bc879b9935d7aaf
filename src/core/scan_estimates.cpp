// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/core/scan_estimates.h>

#include <prominent/core/constants.h>
#include <prominent/core/differential_quantities.h>

#include "core/neighborhood.h"
#include "core/parallel.h"
#include "core/quadric_fit.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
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

/// returns `samples` vertices of the `n` (0: all) scattered over the vertex order by the golden ratio's
/// multiples, in increasing order: unlike an even stride, they do not fall into one column of a scan
/// stored row by row when the stride is a multiple of the row's length.
std::vector<Index> scattered(std::size_t n, std::size_t samples) {
  if (samples == 0 || samples >= n) return evenly_spread(n, 0);
  constexpr double golden = 0.6180339887498949;
  std::vector<Index> spread(samples);
  for (std::size_t s = 0; s < samples; ++s) {
    const double fraction = std::fmod(0.5 + double(s) * golden, 1.0);
    spread[s] = Index(std::min(n - 1, static_cast<std::size_t>(fraction * double(n))));
  }
  std::sort(spread.begin(), spread.end());
  spread.erase(std::unique(spread.begin(), spread.end()), spread.end());
  return spread;
}

// The noise's anisotropy (doc/method.md §13, "Noise correlated along one direction"): the variance of
// short height profiles through a vertex, in the direction in which the scan around it varies most,
// against the variance in a direction of no preference.
constexpr int profile_rings = 3;       // a profile patch: the vertex's 3-ring
constexpr int partner_ring = 7;        // the partners that choose the direction: 7 edges away...
constexpr int partner_sectors = 6;     // ... one per sector of the tangent plane around the vertex
constexpr int profile_directions = 6;  // directions k pi / 6 of the tangent plane
// 5 parallel strips across a direction, each 0.8 l wide and 4.2 l long (a 2-ring's extent): a quadratic is
// fitted along each
constexpr int strips_per_side = 2;
constexpr double strip_width = 0.8;
constexpr double strip_half_length = 2.1;
constexpr int anisotropy_groups = 10;  // the standard error: from 10 interleaved groups of the samples
// it applies where it exceeds 1 by 3 standard errors and by 5 %: on relief the partners choose the
// direction across the features, whose profiles the quadratics fit less well; noise independent from
// vertex to vertex reads 0.99-1.02 on the validation families and the noisy real scans
constexpr double anisotropy_significance = 3;
constexpr double anisotropy_least_effect = 0.05;

/// a vertex's 3-ring in its principal frame: each point's height along the normal and its tangent
/// coordinates u, v, from the vertex, in units of l.
struct Profile_patch {
  Eigen::Vector3d normal, u, v;
  std::vector<Eigen::Vector3d> local;  // (height, u, v)
  bool is_valid = false;
};

void make_profile_patch(const Array_mesh& mesh, const std::vector<Index>& ring, double l,
                        Profile_patch& patch) {
  patch.is_valid = false;
  patch.local.clear();
  if (ring.size() < internal::minimal_quadric_points) return;
  // in units of l from the vertex, whatever the scan's scale and position
  const Eigen::Vector3d& origin = mesh.points[ring.front()];
  std::vector<Eigen::Vector3d>& offsets = patch.local;
  for (Index j : ring) offsets.push_back((mesh.points[j] - origin) / l);
  Eigen::Vector3d mean;
  Eigen::Matrix3d axes;
  if (!internal::principal_axes(offsets, mean, axes)) return;
  patch.normal = axes.col(0);
  patch.u = axes.col(1);
  patch.v = axes.col(2);
  for (Eigen::Vector3d& d : offsets) d = Eigen::Vector3d(patch.normal.dot(d), patch.u.dot(d), patch.v.dot(d));
  patch.is_valid = true;
}

/// returns the residual variance (in l^2) of the patch's heights about a quadratic fitted along direction
/// `theta` (from u towards v) in each of 5 parallel strips across it, pooled over the strips of at least
/// 4 points; NaN where none has.
double profile_variance(const Profile_patch& patch, double theta) {
  constexpr int strips = 2 * strips_per_side + 1;
  std::array<Eigen::Matrix3d, strips> normal_matrices;
  std::array<Eigen::Vector3d, strips> rights;
  std::array<double, strips> squares{};
  std::array<int, strips> counts{};
  normal_matrices.fill(Eigen::Matrix3d::Zero());
  rights.fill(Eigen::Vector3d::Zero());
  const double c = std::cos(theta), s = std::sin(theta);
  for (const Eigen::Vector3d& q : patch.local) {
    const double along = c * q.y() + s * q.z(), across = -s * q.y() + c * q.z();
    // (written so that a NaN, or a point too far for lround, is left out)
    if (!(std::abs(along) <= strip_half_length && std::abs(across) < (strips_per_side + 0.5) * strip_width))
      continue;
    const long k = std::lround(across / strip_width);
    const std::size_t strip = std::size_t(k + strips_per_side);
    const Eigen::Vector3d monomials(1, along, along * along);
    normal_matrices[strip] += monomials * monomials.transpose();
    rights[strip] += monomials * q.x();
    squares[strip] += q.x() * q.x();
    ++counts[strip];
  }
  double total = 0;
  int degrees_of_freedom = 0;
  for (std::size_t strip = 0; strip < std::size_t(strips); ++strip) {
    if (counts[strip] < 4) continue;
    const Eigen::LDLT<Eigen::Matrix3d> solver(normal_matrices[strip]);
    if (solver.info() != Eigen::Success) continue;
    const Eigen::Vector3d coefficients = solver.solve(rights[strip]);
    total += std::max(0.0, squares[strip] - coefficients.dot(rights[strip]));
    degrees_of_freedom += counts[strip] - 3;
  }
  return degrees_of_freedom > 0 ? total / degrees_of_freedom : std::numeric_limits<double>::quiet_NaN();
}

using Profile_variances = std::array<double, profile_directions>;

/// sets `variances` to the patch's profile variances in the directions k pi / 6; false where one is NaN.
bool profile_variances(const Profile_patch& patch, Profile_variances& variances) {
  for (int k = 0; k < profile_directions; ++k) {
    variances[std::size_t(k)] = profile_variance(patch, k * pi / profile_directions);
    if (!std::isfinite(variances[std::size_t(k)])) return false;
  }
  return true;
}

/// returns the anisotropic part of the variances, b cos 2 theta + c sin 2 theta fitted to them, as a
/// tensor of the tangent plane in space: b (u u^T - v v^T) + c (u v^T + v u^T), which adds across the
/// slightly different tangent planes of nearby vertices.
Eigen::Matrix3d anisotropy_tensor(const Profile_patch& patch, const Profile_variances& variances) {
  double b = 0, c = 0;
  for (int k = 0; k < profile_directions; ++k) {
    const double theta = k * pi / profile_directions;
    b += variances[std::size_t(k)] * std::cos(2 * theta);
    c += variances[std::size_t(k)] * std::sin(2 * theta);
  }
  b *= 2.0 / profile_directions;
  c *= 2.0 / profile_directions;
  return b * (patch.u * patch.u.transpose() - patch.v * patch.v.transpose()) +
         c * (patch.u * patch.v.transpose() + patch.v * patch.u.transpose());
}

/// one sampled vertex: its profile variance in the direction its partners chose, and in the directions of
/// its own frame (a direction of no preference each).
struct Anisotropy_sample {
  double chosen = std::numeric_limits<double>::quiet_NaN();
  Profile_variances variances{};
};

/// returns the anisotropy over the samples `offset`, `offset + stride`, ...: the square root of the
/// median chosen variance over the mean over the frame's directions of the median variance in each.
double anisotropy_of(const std::vector<Anisotropy_sample>& samples, std::size_t offset, std::size_t stride) {
  std::vector<double> values;
  for (std::size_t s = offset; s < samples.size(); s += stride) values.push_back(samples[s].chosen);
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double chosen = quantile(values, 0.5);
  double reference = 0;
  for (std::size_t k = 0; k < std::size_t(profile_directions); ++k) {
    values.clear();
    for (std::size_t s = offset; s < samples.size(); s += stride) values.push_back(samples[s].variances[k]);
    reference += quantile(values, 0.5) / profile_directions;
  }
  return reference > 0 ? std::sqrt(chosen / reference) : std::numeric_limits<double>::quiet_NaN();
}

/// measures `estimates.noise_anisotropy` and its error (see `Scan_estimates`).
void measure_noise_anisotropy(const Array_mesh& mesh, const Scan_estimate_settings& settings,
                              Scan_estimates& estimates) {
  const std::size_t n = mesh.size();
  const double l = mesh.median_edge_length;
  const std::vector<Index> sampled = scattered(n, settings.anisotropy_samples);
  std::vector<Anisotropy_sample> samples(sampled.size());
  Thread_local<internal::Neighborhood_gatherer> gatherers([n] { return internal::Neighborhood_gatherer(n); });
  Thread_local<std::vector<Index>> rings([] { return std::vector<Index>(); });
  Thread_local<std::vector<Index>> far_rings([] { return std::vector<Index>(); });
  Thread_local<Profile_patch> patches([] { return Profile_patch(); });
  Thread_local<Profile_patch> partner_patches([] { return Profile_patch(); });
  parallel_for_each_index(sampled.size(), settings.threads, {}, [&](std::size_t s) {
    const Index i = sampled[s];
    internal::Neighborhood_gatherer& gatherer = gatherers.local();
    std::vector<Index>& ring = rings.local();
    Profile_patch& patch = patches.local();
    gatherer.gather_rings(mesh, i, profile_rings, ring);
    make_profile_patch(mesh, ring, l, patch);
    Anisotropy_sample sample;
    if (!patch.is_valid || !profile_variances(patch, sample.variances)) return;
    // the partners, one per sector around the vertex, do not share its noise: the direction they choose
    // is one of no preference for noise independent from vertex to vertex
    std::vector<Index>& far = far_rings.local();
    const std::size_t begin = gatherer.gather_rings(mesh, i, partner_ring, far);
    // in each sector, the vertex nearest in angle to its bisector (then the lower index): the choice
    // depends on the geometry, not on the order the mesh stores its neighbours in
    std::array<Index, partner_sectors> partners;
    std::array<double, partner_sectors> offsets;
    partners.fill(no_vertex);
    offsets.fill(std::numeric_limits<double>::infinity());
    const double sector_angle = 2 * pi / partner_sectors;
    for (std::size_t k = begin; k < far.size(); ++k) {
      const Eigen::Vector3d d = mesh.points[far[k]] - mesh.points[i];
      const double angle = std::atan2(d.dot(patch.v), d.dot(patch.u));
      if (!std::isfinite(angle)) continue;
      const int sector = std::clamp(int((angle + pi) / sector_angle), 0, partner_sectors - 1);
      const double offset = std::abs(angle + pi - (sector + 0.5) * sector_angle);
      const std::size_t t = std::size_t(sector);
      if (offset < offsets[t] || (offset == offsets[t] && far[k] < partners[t])) {
        offsets[t] = offset;
        partners[t] = far[k];
      }
    }
    Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
    bool is_chosen = false;
    Profile_patch& partner = partner_patches.local();
    for (Index j : partners) {
      if (j == no_vertex) continue;
      gatherer.gather_rings(mesh, j, profile_rings, ring);
      make_profile_patch(mesh, ring, l, partner);
      Profile_variances variances;
      if (!partner.is_valid || !profile_variances(partner, variances)) continue;
      tensor += anisotropy_tensor(partner, variances);
      is_chosen = true;
    }
    if (!is_chosen) return;
    const double uu = patch.u.dot(tensor * patch.u), vv = patch.v.dot(tensor * patch.v),
                 uv = patch.u.dot(tensor * patch.v);
    sample.chosen = profile_variance(patch, 0.5 * std::atan2(2 * uv, uu - vv));
    samples[s] = sample;
  });
  samples.erase(std::remove_if(samples.begin(), samples.end(),
                               [](const Anisotropy_sample& a) { return !std::isfinite(a.chosen); }),
                samples.end());
  estimates.number_of_anisotropy_samples = samples.size();
  if (samples.size() < std::size_t(anisotropy_groups) * 20) return;  // too few for its error
  const double anisotropy = anisotropy_of(samples, 0, 1);
  double sum = 0, sum_of_squares = 0;
  for (std::size_t g = 0; g < std::size_t(anisotropy_groups); ++g) {
    const double group = anisotropy_of(samples, g, anisotropy_groups);
    sum += group;
    sum_of_squares += group * group;
  }
  const double mean = sum / anisotropy_groups;
  const double deviation =
      std::sqrt(std::max(0.0, (sum_of_squares - anisotropy_groups * mean * mean) / (anisotropy_groups - 1)));
  if (!std::isfinite(anisotropy) || !std::isfinite(deviation)) return;
  estimates.noise_anisotropy = anisotropy;
  estimates.noise_anisotropy_error = deviation / std::sqrt(double(anisotropy_groups));
  estimates.is_noise_anisotropic =
      anisotropy >
      1 + std::max(anisotropy_least_effect, anisotropy_significance * estimates.noise_anisotropy_error);
}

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
  estimates.isotropic_noise = quantile(residuals, 0.5) / l;
  estimates.noise = estimates.isotropic_noise;
  estimates.noise_p90 = quantile(residuals, 0.9) / l;
  // below the quiet level the profiles read the relief more than the noise (a corrugation of slope 0.4
  // reads 1.34 under 0.01 l of noise), and such a scan is left as it is anyway
  if (settings.anisotropy_samples > 0 && estimates.isotropic_noise >= Noise_adapted_scales::quiet_noise) {
    measure_noise_anisotropy(mesh, settings, estimates);
    if (estimates.is_noise_anisotropic) {
      estimates.noise *= estimates.noise_anisotropy;
      estimates.noise_p90 *= estimates.noise_anisotropy;
    }
  }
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
