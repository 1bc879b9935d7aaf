// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_PLANAR_REGIONS_H
#define PROMINENT_CORE_PLANAR_REGIONS_H

// The enhancement's plane step (doc/method.md §8, "Planar regions"): after the normal filter, the regions of
// the filtered surface that are planes (a relief's flat ground, a tablet's field, a CAD model's faces) are
// put onto their plane. A filter averages its noise over a few faces only, so it leaves a low-frequency
// waviness on flat ground that more iterations remove only slowly and at the cost of the relief; a region
// found flat is flattened at once. A region is grown over the faces from the smoothest ones, and is put onto
// its plane only when the input itself shows it flat: the quadric fitted to the input's vertices of the
// region departs from a plane, with confidence (two standard errors), by less than the noise in height and
// by less in angle than the filtered normals already stray from the plane on average, so that the plane
// cannot turn a normal further from the truth than the filter left it. On a curved base (a cylinder, a
// sphere, a bust) no region passes, so nothing is faceted. The vertices just outside a region share the
// waviness its plane removed (the foot of a step): they follow the plane part of the way. Faces that noise
// along the surface folded over are taken into the region and unfolded in its plane.

#include <prominent/core/array_mesh.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace prominent::internal {

/// The parameters of `snap_planar_regions`.
struct Plane_snap_parameters {
  double noise = 0;  ///< the scan's noise (standard deviation along the normals), mesh units
  /// a region is put onto its plane when the quadric fitted to the input over it departs from its own best
  /// plane by less than this many `noise` at every vertex, two standard errors included (and by less in
  /// angle than the filtered normals' mean angle to the plane)
  double flatness = 1;
  double growth_angle = 8;  ///< degrees: a face joins a region when its normal is this close to the plane's
  double growth_distance = 3;       ///< ... and its vertices are within this many `noise` of the plane
  std::size_t minimal_faces = 200;  ///< smaller regions are not planes (the test has too little power)
  /// the vertices of a region go onto its plane; a vertex k rings outside it (k <= extension_rings) moves
  /// by (extension_rings + 1 - k) / (extension_rings + 2 - k) of the mean move of its neighbours one ring
  /// in, so that the move fades linearly to none extension_rings + 1 rings out
  int extension_rings = 3;
  /// passes filling a region's holes: the faces next to it whose vertices are all the region's (folded
  /// over by noise along the surface, or turned by it beyond `growth_angle`) join it
  int fill_passes = 3;
  /// faces folded over inside a flat region are unfolded in its plane by at most this many passes that move
  /// their inside vertices, and those around them, to their neighbours' centroid (0: left folded)
  int unfold_passes = 30;
  int threads = 0;  ///< 0: TBB's choice, 1: sequential
};

/// What `snap_planar_regions` did.
struct Plane_snap_result {
  std::size_t number_of_regions = 0;       ///< regions put onto their plane
  std::size_t number_of_snapped = 0;       ///< vertices moved: onto a plane, or beside one
  std::size_t number_of_rejected = 0;      ///< regions grown but found curved by the input
  std::size_t number_of_folded = 0;        ///< faces of the flat regions facing against their plane
  std::size_t number_of_still_folded = 0;  ///< ... and those left so by the unfolding
  /// per face, the normal of the plane of the flat region it belongs to, zero for the others: the surface
  /// the faces of a region must face along (empty when no region is flat)
  std::vector<Eigen::Vector3d> plane_normals;
};

/// moves the vertices of `mesh` at `points` (the filtered surface) inside the planar regions of that
/// surface onto their planes, the regions tested on `input` (one position per vertex: the scan before the
/// filter); constrained vertices do not move. Nothing moves when `parameters.noise` is not positive.
Plane_snap_result snap_planar_regions(const Array_mesh& mesh, std::vector<Eigen::Vector3d>& points,
                                      const std::vector<Eigen::Vector3d>& input,
                                      const std::vector<std::uint8_t>& is_constrained,
                                      const Plane_snap_parameters& parameters);

}  // namespace prominent::internal

#endif  // PROMINENT_CORE_PLANAR_REGIONS_H
