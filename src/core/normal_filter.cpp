// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "core/normal_filter.h"

#include "core/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace prominent::internal {

namespace {

/// returns the unit direction across the features at face `f`: the mean of its vertices' line field
/// (signs aligned to the first), projected into the face's plane; zero where there is none.
Eigen::Vector3d face_direction(const Array_mesh& mesh, Index f,
                               const std::vector<Eigen::Vector3d>& directions,
                               const Eigen::Vector3d& normal) {
  const auto& t = mesh.triangles[f];
  Eigen::Vector3d sum = directions[t[0]];
  for (int k = 1; k < 3; ++k) sum += directions[t[k]].dot(sum) < 0 ? -directions[t[k]] : directions[t[k]];
  return unit_or_zero(sum - sum.dot(normal) * normal);
}

/// the smallest automatic range sigma (a difference of unit normals: about 0.06 degrees).
constexpr double minimal_range_sigma = 1e-3;

/// returns the median (the upper one of an even count) of `values`, which must not be empty, reordering
/// `scratch` (a copy that reuses its memory from call to call).
double median_of(const std::vector<double>& values, std::vector<double>& scratch) {
  scratch.assign(values.begin(), values.end());
  const auto middle = scratch.begin() + std::ptrdiff_t(scratch.size() / 2);
  std::nth_element(scratch.begin(), middle, scratch.end());
  return *middle;
}

}  // namespace

void vertex_ring_faces(const Array_mesh& mesh, std::vector<Index>& offsets, std::vector<Index>& faces) {
  const std::size_t m = mesh.triangles.size();
  offsets.assign(m + 1, 0);
  faces.clear();
  std::vector<Index> ring;
  for (std::size_t f = 0; f < m; ++f) {
    ring.clear();
    for (Index v : mesh.triangles[f])
      ring.insert(ring.end(), mesh.vertex_faces.begin() + mesh.face_offsets[v],
                  mesh.vertex_faces.begin() + mesh.face_offsets[v + 1]);
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    faces.insert(faces.end(), ring.begin(), ring.end());
    offsets[f + 1] = Index(faces.size());
  }
}

Normal_filter::Normal_filter(const Array_mesh& mesh, const Normal_filter_parameters& parameters)
    : mesh_(mesh), parameters_(parameters) {
  const std::size_t m = mesh.triangles.size();
  set_points(mesh.points);
  vertex_ring_faces(mesh, offsets_, ring_);
  along_sigma_.assign(m, parameters.spatial_sigma);
  if (parameters.directions) {
    across_.resize(m);
    parallel_for_each_index(m, parameters.threads, {}, [&](std::size_t f) {
      across_[f] = face_direction(mesh, Index(f), *parameters.directions, normals_[f]);
      double weight = 1;
      if (parameters.feature_weights) {
        const auto& t = mesh.triangles[f];
        const auto& w = *parameters.feature_weights;
        weight = std::clamp((w[t[0]] + w[t[1]] + w[t[2]]) / 3, 0., 1.);
      }
      along_sigma_[f] = parameters.spatial_sigma * (1 + (parameters.along_factor - 1) * weight);
    });
  }
}

void Normal_filter::set_points(const std::vector<Eigen::Vector3d>& points) {
  // in place: a 1M-vertex scan's three arrays are 112 MB, which fresh allocations at every iteration
  // would fault in page by page again
  const std::size_t m = mesh_.triangles.size();
  centroids_.resize(m);
  areas_.resize(m);
  normals_.resize(m);
  parallel_for_each_index(m, parameters_.threads, {}, [&](std::size_t f) {
    const auto& t = mesh_.triangles[f];
    centroids_[f] = (points[t[0]] + points[t[1]] + points[t[2]]) / 3;
    const Eigen::Vector3d area_normal = face_area_normal(mesh_, points, Index(f));
    const double norm = area_normal.norm();
    areas_[f] = std::isfinite(norm) ? 0.5 * norm : 0.;
    normals_[f] = unit_or_zero(area_normal);
  });
}

void Normal_filter::iterate(int iterations) {
  const std::size_t m = mesh_.triangles.size();
  const double spatial = 1 / (2 * parameters_.spatial_sigma * parameters_.spatial_sigma);
  guidance_.resize(m);
  patch_means_.resize(m);
  patch_spreads_.resize(m);
  next_.resize(m);
  for (int iteration = 0; iteration < iterations; ++iteration) {
    if (parameters_.is_guided) {
      // each face's patch (its vertex ring): the area-weighted mean normal and how far the normals stray
      parallel_for_each_index(m, parameters_.threads, {}, [&](std::size_t f) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (Index k = offsets_[f]; k < offsets_[f + 1]; ++k) sum += areas_[ring_[k]] * normals_[ring_[k]];
        const Eigen::Vector3d mean = unit_or_zero(sum);
        double spread = 0;
        for (Index k = offsets_[f]; k < offsets_[f + 1]; ++k)
          if (areas_[ring_[k]] > 0) spread = std::max(spread, (normals_[ring_[k]] - mean).squaredNorm());
        patch_means_[f] = mean;
        patch_spreads_[f] = mean.squaredNorm() > 0 ? spread : std::numeric_limits<double>::infinity();
      });
      // the guidance of a face: the mean of the most consistent patch among those containing it
      best_spreads_.resize(m);
      parallel_for_each_index(m, parameters_.threads, {}, [&](std::size_t f) {
        Index best = Index(f);
        for (Index k = offsets_[f]; k < offsets_[f + 1]; ++k)
          if (patch_spreads_[ring_[k]] < patch_spreads_[best]) best = ring_[k];
        guidance_[f] = patch_means_[best].squaredNorm() > 0 ? patch_means_[best] : normals_[f];
        best_spreads_[f] = patch_spreads_[best];
      });
      // a face whose most consistent patch still strays far more than the scan's typical one (the median)
      // has no consistent side, as on a ridge narrower than a patch: its own normal guides it
      if (parameters_.unguided_spread_factor > 0 && m > 0) {
        const double bound = parameters_.unguided_spread_factor * median_of(best_spreads_, median_scratch_);
        parallel_for_each_index(m, parameters_.threads, {}, [&](std::size_t f) {
          if (best_spreads_[f] > bound) guidance_[f] = normals_[f];
        });
      }
    }
    const std::vector<Eigen::Vector3d>& compared = parameters_.is_guided ? guidance_ : normals_;
    double sigma = parameters_.range_sigma;
    if (!(sigma > 0)) {
      // automatic: a multiple of how much the compared normals of neighbouring faces typically differ,
      // which is small on a scan of flat parts and creases, larger on one of organic detail, and shrinks
      // as the iterations remove the noise
      typical_.assign(m, 0);
      parallel_for_each_index(m, parameters_.threads, {}, [&](std::size_t f) {
        double sum = 0;
        std::size_t count = 0;
        for (Index k = offsets_[f]; k < offsets_[f + 1]; ++k) {
          const Index j = ring_[k];
          if (j == f || !(areas_[j] > 0)) continue;
          sum += (compared[f] - compared[j]).squaredNorm();
          ++count;
        }
        typical_[f] = count > 0 ? sum / double(count) : 0;
      });
      sigma = m > 0 ? std::max(minimal_range_sigma,
                               parameters_.range_factor * std::sqrt(median_of(typical_, median_scratch_)))
                    : minimal_range_sigma;
    }
    range_sigmas_.push_back(sigma);
    const double range = 1 / (2 * sigma * sigma);
    parallel_for_each_index(m, parameters_.threads, {}, [&](std::size_t f) {
      if (!(areas_[f] > 0)) {
        next_[f] = normals_[f];
        return;
      }
      const Eigen::Vector3d& c = centroids_[f];
      const bool is_anisotropic = !across_.empty() && across_[f].squaredNorm() > 0;
      const double along = is_anisotropic ? 1 / (2 * along_sigma_[f] * along_sigma_[f]) : spatial;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (Index k = offsets_[f]; k < offsets_[f + 1]; ++k) {
        const Index j = ring_[k];
        if (!(areas_[j] > 0)) continue;
        const Eigen::Vector3d d = centroids_[j] - c;
        double exponent;
        if (is_anisotropic) {
          const double a = d.dot(across_[f]);
          exponent = a * a * spatial + (d.squaredNorm() - a * a) * along;
        } else {
          exponent = d.squaredNorm() * spatial;
        }
        exponent += (compared[f] - compared[j]).squaredNorm() * range;
        sum += areas_[j] * std::exp(-exponent) * normals_[j];
      }
      const Eigen::Vector3d unit = unit_or_zero(sum);
      next_[f] = unit.squaredNorm() > 0 ? unit : normals_[f];
    });
    normals_.swap(next_);
    ++iterations_;
  }
}

void fit_vertices_to_normals(const Array_mesh& mesh, std::vector<Eigen::Vector3d>& points,
                             const std::vector<Eigen::Vector3d>& normals, int iterations,
                             const std::vector<std::uint8_t>& is_constrained, int threads,
                             Vertex_fit_buffers& buffers) {
  const std::size_t n = mesh.size(), m = mesh.triangles.size();
  // per face, the offset of its plane along its filtered normal: the normal times the centroid (one number
  // per face to read, not a centroid)
  std::vector<Eigen::Vector3d>& next = buffers.next;
  std::vector<double>& plane_offsets = buffers.plane_offsets;
  next.resize(n);
  plane_offsets.resize(m);
  for (int iteration = 0; iteration < iterations; ++iteration) {
    parallel_for_each_index(m, threads, {}, [&](std::size_t f) {
      const auto& t = mesh.triangles[f];
      plane_offsets[f] = normals[f].dot(points[t[0]] + points[t[1]] + points[t[2]]) / 3;
    });
    parallel_for_each_index(n, threads, {}, [&](std::size_t i) {
      next[i] = points[i];
      if (!is_constrained.empty() && is_constrained[i]) return;
      Eigen::Vector3d move = Eigen::Vector3d::Zero();
      std::size_t count = 0;
      for (Index k = mesh.face_offsets[i]; k < mesh.face_offsets[i + 1]; ++k) {
        const Index f = mesh.vertex_faces[k];
        const Eigen::Vector3d& normal = normals[f];
        if (normal.squaredNorm() == 0) continue;
        move += normal * (plane_offsets[f] - normal.dot(points[i]));
        ++count;
      }
      if (count > 0) next[i] = points[i] + move / double(count);
    });
    points.swap(next);
  }
}

double normal_discrepancy(const Array_mesh& mesh, const std::vector<Eigen::Vector3d>& points,
                          const std::vector<Eigen::Vector3d>& reference,
                          const std::vector<std::uint8_t>& is_constrained, int threads) {
  const std::size_t n = mesh.size();
  std::vector<double> offsets(n, -1);  // |offset along the normal|, or -1 for a constrained vertex
  parallel_for_each_index(n, threads, {}, [&](std::size_t i) {
    if (!is_constrained.empty() && is_constrained[i]) return;
    const Eigen::Vector3d normal = area_weighted_vertex_normal(mesh, points, Index(i));
    offsets[i] = std::abs(normal.dot(points[i] - reference[i]));
  });
  offsets.erase(std::remove(offsets.begin(), offsets.end(), -1.), offsets.end());
  if (offsets.empty()) return 0;
  // winsorised at 3 robust deviations (1.4826 times the median): an outlier of the input, which the filter
  // moves far, counts as a vertex moved 3 deviations, not as one moved its whole distance
  std::vector<double> scratch;
  const double bound = 3 * 1.482602218505602 * median_of(offsets, scratch);
  double total = 0;
  for (double d : offsets) total += std::min(d, bound) * std::min(d, bound);
  return std::sqrt(total / double(offsets.size()));
}

}  // namespace prominent::internal
