// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Smoothing along the feature lines of a direction field (see prominent/core/along_field.h).

#include <prominent/core/along_field.h>
#include "core/neighborhood.h"
#include "core/parallel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace prominent::core {

namespace {

/// the unit mean of the line directions `s` and `t` (t's sign matched to s's; t zero: s alone) in the
/// tangent plane of `normal`; `s` where that degenerates.
Eigen::Vector3d across_of(const Eigen::Vector3d& s, const Eigen::Vector3d& t, const Eigen::Vector3d& normal) {
  Eigen::Vector3d mean = t.dot(s) < 0 ? Eigen::Vector3d(s - t) : Eigen::Vector3d(s + t);
  mean -= mean.dot(normal) * normal;
  const double norm = mean.norm();
  return norm > 1e-9 ? Eigen::Vector3d(mean / norm) : s;
}

}  // namespace

void average_along_directions(const Array_mesh& mesh, const std::vector<const std::vector<double>*>& values,
                              const std::vector<Eigen::Vector3d>& across,
                              const std::vector<Eigen::Vector3d>& normals, double sigma_along,
                              double sigma_across, double reach, int threads,
                              const std::vector<std::vector<double>*>& out, const std::vector<Index>& at) {
  using internal::Neighborhood_gatherer;
  using internal::Thread_local;
  const std::size_t n = mesh.size(), m = values.size();
  for (std::size_t k = 0; k < m; ++k) out[k]->assign(n, 0.);
  const double along_weight = 1 / (2 * sigma_along * sigma_along);
  const double across_weight = 1 / (2 * sigma_across * sigma_across);
  Thread_local<Neighborhood_gatherer> gatherers([n] { return Neighborhood_gatherer(n); });
  Thread_local<std::vector<Index>> neighborhoods([] { return std::vector<Index>(); });
  Thread_local<std::vector<double>> sums([m] { return std::vector<double>(m); });
  internal::parallel_for_each_index(at.empty() ? n : at.size(), threads, {}, [&](std::size_t index) {
    const std::size_t i = at.empty() ? index : std::size_t(at[index]);
    for (std::size_t k = 0; k < m; ++k) (*out[k])[i] = (*values[k])[i];
    const Eigen::Vector3d& s = across[i];
    const Eigen::Vector3d& normal = normals[i];
    if (s.isZero() || normal.isZero()) return;
    std::vector<Index>& neighbors = neighborhoods.local();
    gatherers.local().gather_ball(mesh, Index(i), reach * sigma_along, neighbors);
    std::vector<double>& sum = sums.local();
    std::fill(sum.begin(), sum.end(), 0.);
    double weights = 0;
    for (Index q : neighbors) {
      const Eigen::Vector3d d = mesh.points[q] - mesh.points[i];
      // the offsets in the frame of the mean of s_p and s_q, which follows a feature line that bends:
      // the chord between two points of a circle is perpendicular to the mean of their radii
      const Eigen::Vector3d mean = across_of(s, across[q], normal);
      const double a = d.dot(normal.cross(mean)), c = d.dot(mean);
      const double w = std::exp(-(a * a * along_weight + c * c * across_weight));
      for (std::size_t k = 0; k < m; ++k) sum[k] += w * (*values[k])[q];
      weights += w;
    }
    if (!(weights > 0)) return;
    for (std::size_t k = 0; k < m; ++k)
      if (std::isfinite(sum[k])) (*out[k])[i] = sum[k] / weights;
  });
}

void average_along_directions(const Array_mesh& mesh, const std::vector<double>& values,
                              const std::vector<Eigen::Vector3d>& across,
                              const std::vector<Eigen::Vector3d>& normals, double sigma_along,
                              double sigma_across, double reach, int threads, std::vector<double>& out) {
  average_along_directions(mesh, std::vector<const std::vector<double>*>{&values}, across, normals,
                           sigma_along, sigma_across, reach, threads, std::vector<std::vector<double>*>{&out},
                           {});
}

std::vector<double> smooth_along_field(const Array_mesh& mesh, const std::vector<double>& values,
                                       const std::vector<Eigen::Vector3d>& directions,
                                       const std::vector<Eigen::Vector3d>& normals,
                                       const Along_field_settings& settings) {
  std::vector<Eigen::Vector3d> area_weighted;
  if (normals.empty()) {
    area_weighted.resize(mesh.size());
    for (std::size_t i = 0; i < mesh.size(); ++i)
      area_weighted[i] = area_weighted_vertex_normal(mesh, Index(i));
  }
  const double l = mesh.median_edge_length;
  std::vector<double> out;
  average_along_directions(mesh, values, directions, normals.empty() ? area_weighted : normals,
                           settings.sigma_along.resolve(l), settings.sigma_across.resolve(l), settings.reach,
                           settings.threads, out);
  return out;
}

}  // namespace prominent::core
