// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_NORMAL_FILTER_H
#define PROMINENT_SRC_CORE_NORMAL_FILTER_H

// Two-stage denoising of a triangle mesh: filter the face normals, then move the vertices until the faces
// fit the filtered normals. The normal filter is a bilateral filter over the faces around a face (the
// faces sharing a vertex with it): a spatial Gaussian of the centroid distance times a range Gaussian of
// the normal difference, as in bilateral normal filtering (Zheng et al., TVCG 2011). With guidance, the
// range weight compares guidance normals instead of the noisy normals themselves: each face's guidance is
// the mean normal of the most consistent patch containing it, the patch whose normals spread least, so
// that a patch straddling a crease never guides a face beside it (the idea of guided normal filtering,
// Zhang et al., PG 2015). With a line field (the prominent field, perpendicular to the relief's feature
// curves), the spatial Gaussian is narrow across the features and wide along them.
// The vertex update is the iterative fit of Sun et al. (TVCG 2007): each vertex moves by the mean of its
// faces' offsets along their filtered normals. The enhancement alternates the two: each iteration filters
// the normals of the current surface once (`Normal_filter::set_points`, `iterate(1)`), then fits the surface
// to them, as the local schemes of both papers do.

#include <prominent/core/array_mesh.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace prominent::internal {

/// The parameters of `Normal_filter`.
struct Normal_filter_parameters {
  double spatial_sigma = 0;  ///< sigma of the spatial Gaussian of the centroid distance, mesh units
  /// sigma of the range Gaussian of |n_i - n_j| (unit normals); 0: automatic, each iteration
  /// `range_factor` times the typical difference of the compared normals of neighbouring faces (the square
  /// root of the median over the faces of the mean squared difference to the faces around them)
  double range_sigma = 0.35;
  double range_factor = 4;  ///< with automatic `range_sigma`
  bool is_guided = true;    ///< compare guidance normals (most consistent patch) in the range weight
  /// with `is_guided`: a face whose most consistent patch strays more than this many times the median
  /// over the faces (the squared deviation of its normals from their mean, the largest one) compares its
  /// own normal instead; 0: never.
  double unguided_spread_factor = 0;
  /// a line field per vertex (may be null): the spatial Gaussian's sigma is `spatial_sigma` across it and
  /// `along_factor` times that along the feature curves, where `feature_weights` (per vertex, in [0, 1];
  /// null: 1 everywhere) says there is a feature.
  const std::vector<Eigen::Vector3d>* directions = nullptr;
  const std::vector<double>* feature_weights = nullptr;
  double along_factor = 2;
  int threads = 0;  ///< 0: TBB's choice, 1: sequential
};

/// The normal filter, run a few iterations at a time (the enhancement checks the result between them).
class Normal_filter {
 public:
  /// prepares the filter of the faces of `mesh` (which must outlive it), the normals those of `mesh`.
  Normal_filter(const Array_mesh& mesh, const Normal_filter_parameters& parameters);
  /// recomputes the face centroids, areas and normals from `points` (one per vertex of the mesh): the
  /// next iteration filters the normals of that surface.
  void set_points(const std::vector<Eigen::Vector3d>& points);
  /// runs `iterations` more iterations on the current geometry.
  void iterate(int iterations);
  /// returns the current unit normals of the faces (zero for faces without area).
  const std::vector<Eigen::Vector3d>& normals() const { return normals_; }
  /// returns the number of iterations run so far.
  int iterations() const { return iterations_; }
  /// returns the range sigma of each iteration run so far.
  const std::vector<double>& range_sigmas() const { return range_sigmas_; }

 private:
  const Array_mesh& mesh_;
  Normal_filter_parameters parameters_;
  std::vector<Eigen::Vector3d> centroids_, normals_, across_, guidance_, patch_means_, next_;
  std::vector<double> areas_, along_sigma_, patch_spreads_, best_spreads_, typical_, range_sigmas_,
      median_scratch_;
  std::vector<Index> offsets_, ring_;
  int iterations_ = 0;
};

/// The scratch of `fit_vertices_to_normals`, kept by the caller so that repeated fits reuse its memory.
struct Vertex_fit_buffers {
  std::vector<Eigen::Vector3d> next;
  std::vector<double> plane_offsets;
};

/// moves the vertices of `mesh`, at `points`, through `iterations` iterations of the vertex update
/// fitting the faces to `normals` (one unit normal per face); constrained vertices do not move.
void fit_vertices_to_normals(const Array_mesh& mesh, std::vector<Eigen::Vector3d>& points,
                             const std::vector<Eigen::Vector3d>& normals, int iterations,
                             const std::vector<std::uint8_t>& is_constrained, int threads,
                             Vertex_fit_buffers& buffers);

/// returns the root mean square over the vertices of the distance from `points` to `reference` along the
/// area-weighted vertex normals at `points` (the faces of `mesh`), skipping constrained vertices, each
/// distance winsorised at 3 robust deviations (1.4826 times their median) so that outliers of the input,
/// which the filter moves far, do not end it early.
double normal_discrepancy(const Array_mesh& mesh, const std::vector<Eigen::Vector3d>& points,
                          const std::vector<Eigen::Vector3d>& reference,
                          const std::vector<std::uint8_t>& is_constrained, int threads);

/// returns, per face of `mesh`, the faces sharing a vertex with it (itself included), in compressed rows:
/// the faces around face f are `faces[offsets[f] .. offsets[f + 1])`.
void vertex_ring_faces(const Array_mesh& mesh, std::vector<Index>& offsets, std::vector<Index>& faces);

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_NORMAL_FILTER_H
