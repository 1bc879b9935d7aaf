// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_ALONG_FIELD_H
#define PROMINENT_CORE_ALONG_FIELD_H

// Anisotropic smoothing of a per-vertex scalar along the feature lines of a direction field [ours], in the
// compiled core: the prominent field points across the relief's features, and a relief's cross-section
// changes little along a feature, so averaging a scalar such as kappa(s) with a wide Gaussian along the
// feature (perpendicular to s in the tangent plane) and a narrow one across it lowers the noise without
// blurring the step. Behind `prominent::smooth_along_field` and the curvature of the inverse-curvature flow.

#include <prominent/core/array_mesh.h>
#include <prominent/length.h>

#include <Eigen/Core>

#include <vector>

namespace prominent {

/// Settings of `smooth_along_field` (benchmark/RESULTS-coloring.md: at noise 0.3 l, Spearman 0.90 against
/// 0.81 for Eq. 9 as printed, with 2 l along and 0.5 l across).
struct Along_field_settings {
  Length sigma_along = edge_lengths(2);     ///< sigma of the Gaussian along the feature lines
  Length sigma_across = edge_lengths(0.5);  ///< sigma of the Gaussian across them (along the field)
  /// neighbours are the vertices reached by connectivity within this many sigma_along
  double reach = 3;
  int threads = 0;  ///< 0: TBB's choice
};

namespace core {

/// writes to `out` the `values` averaged with the weights exp(-a^2 / 2 sigma_along^2 - c^2 / 2
/// sigma_across^2), where c = <q - p, m> is the offset of a neighbour q across the feature and
/// a = <q - p, n_p x m> the offset along it, over the vertices reached from p through vertices within
/// `reach` sigma_along of p. m is the mean of the line directions s_p and s_q in p's tangent plane, so that
/// the window bends with a feature line that bends (q on the same circle as p has c = 0; s_p where s_q is
/// zero). `across[i]` (s_p) and `normals[i]` are unit vectors; a vertex where either is zero keeps its
/// value. Lengths in mesh units.
void average_along_directions(const Array_mesh& mesh, const std::vector<double>& values,
                              const std::vector<Eigen::Vector3d>& across,
                              const std::vector<Eigen::Vector3d>& normals, double sigma_along,
                              double sigma_across, double reach, int threads, std::vector<double>& out);

/// `average_along_directions` of several scalars at once (`out[k]` from `values[k]`; one neighbourhood and
/// one set of weights per vertex for all of them), at the vertices `at` only (empty: all; elsewhere `out`
/// is 0), which reads `values` at the vertices within `reach` sigma_along of them only.
void average_along_directions(const Array_mesh& mesh, const std::vector<const std::vector<double>*>& values,
                              const std::vector<Eigen::Vector3d>& across,
                              const std::vector<Eigen::Vector3d>& normals, double sigma_along,
                              double sigma_across, double reach, int threads,
                              const std::vector<std::vector<double>*>& out, const std::vector<Index>& at);

/// returns `values` averaged along the feature lines of `directions` (`average_along_directions` with the
/// lengths of `settings` resolved with the mesh's median edge length). An empty `normals` stands for the
/// area-weighted vertex normals.
std::vector<double> smooth_along_field(const Array_mesh& mesh, const std::vector<double>& values,
                                       const std::vector<Eigen::Vector3d>& directions,
                                       const std::vector<Eigen::Vector3d>& normals,
                                       const Along_field_settings& settings);

}  // namespace core
}  // namespace prominent

#endif  // PROMINENT_CORE_ALONG_FIELD_H
