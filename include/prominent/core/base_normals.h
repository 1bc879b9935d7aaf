// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_BASE_NORMALS_H
#define PROMINENT_CORE_BASE_NORMALS_H

// Base normals (Kolomenkin et al., IJCV 2011, Eq. 1; METHOD.md §2) over an `Array_mesh`: the normal of the
// smooth base under the relief.

#include <prominent/core/array_mesh.h>
#include <prominent/length.h>

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace prominent {

/// Settings of `compute_base_normals`.
struct Base_normals_settings {
  /// the Gaussian scale sigma_b (faces are gathered by connectivity within 2 sigma_b). It must exceed the
  /// width of the relief's features (a few edges on a scanned relief) so that a feature does not tilt its
  /// own base, and stay below the base's radius of curvature (METHOD.md §2). 8 l: the field benchmark's
  /// sweep (benchmark/RESULTS-field.md) improves from 6 l to 8 l on every family at noise 0.3 l and
  /// flattens beyond (10-16 l gain < 0.3 degrees in median).
  Length base_scale = edge_lengths(8);
  /// number of threads; 0 lets TBB choose, 1 runs sequentially. Results do not depend on it.
  int threads = 0;
  /// optional, called with the fraction done from the calling thread between blocks of work.
  std::function<void(double)> progress;
};

/// What `compute_base_normals` did.
struct Base_normals_result {
  std::size_t number_of_vertices = 0;
  /// vertices whose weighted face normals have no area or cancel out: they get their area-weighted vertex
  /// normal instead (the zero vector for a vertex without faces)
  std::size_t number_of_degenerate = 0;
  double median_edge_length = 0;  ///< l, the mesh scale
  double base_scale = 0;          ///< resolved sigma_b, mesh units
  /// faces averaged per vertex (~ (2 sigma_b / l)^2 * 7), the cost driver when the faces are summed one
  /// by one
  double mean_faces_per_vertex = 0;
  /// whether the faces were summed by patches (large meshes at a large sigma_b) rather than one by one
  bool is_summed_by_patches = false;
  std::size_t number_of_patches = 0;   ///< the patches the faces were summed in (0 when one by one)
  double mean_patches_per_vertex = 0;  ///< patches summed per vertex, the cost driver of the patch sums
};

namespace core {

/// computes the base normal of every vertex of `mesh` into `out` (unit, oriented like the faces): the
/// Gaussian-weighted (scale sigma_b) average of the area-weighted face normals reached from the vertex by
/// connectivity within 2 sigma_b, normalised. Small meshes and small sigma_b get the sum face by face; the
/// others a sum by patches of faces, ~25x faster, within ~0.1 degrees (median) of it on reliefs; the
/// result tells which.
/// \pre the resolved `settings.base_scale` is positive
Base_normals_result compute_base_normals(const Array_mesh& mesh, const Base_normals_settings& settings,
                                         std::vector<Eigen::Vector3d>& out);

}  // namespace core
}  // namespace prominent

#endif  // PROMINENT_CORE_BASE_NORMALS_H
