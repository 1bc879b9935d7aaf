// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_DIFFERENTIAL_QUANTITIES_H
#define PROMINENT_CORE_DIFFERENTIAL_QUANTITIES_H

// Jets (doc/method.md §2): per-vertex normal, principal curvatures and directions and third-order
// coefficients fitted with CGAL::Monge_via_jet_fitting, over an `Array_mesh`.
//
// Conventions (doc/method.md §1), the ones users get wrong:
// - principal curvatures are ordered by magnitude, |k1| >= |k2|; `t1` is the direction of `k1`;
// - curvature is positive where the surface bends away from its normal, i.e. on convex bulges when the
//   normals point outwards (the sign therefore follows the mesh orientation);
// - (t1, t2, normal) is a right-handed orthonormal frame: t2 = normal x t1.

#include <prominent/core/array_mesh.h>
#include <prominent/core/field_types.h>

#include <Eigen/Core>

#include <vector>

namespace prominent {

namespace core {

/// estimates the differential quantities of every vertex of `mesh` into `out` (resized to the vertex
/// count). A vertex with too few neighbours for the jet widens its neighbourhood, and failing that gets
/// the 1-ring normal and zero curvature; both are counted in the result.
/// \pre `2 <= settings.degree <= 4` and `settings.rings >= 1` or a positive `settings.radius`
Differential_quantities_result estimate_differential_quantities(
    const Array_mesh& mesh, const Differential_quantities_settings& settings,
    std::vector<Jet_quantities>& out);

/// as `estimate_differential_quantities`, for the vertices `only` (`out` is resized to the vertex count;
/// the others are left default-constructed, and the result counts the fitted ones only).
Differential_quantities_result estimate_differential_quantities_at(
    const Array_mesh& mesh, const Differential_quantities_settings& settings, const std::vector<Index>& only,
    std::vector<Jet_quantities>& out);

}  // namespace core
}  // namespace prominent

#endif  // PROMINENT_CORE_DIFFERENTIAL_QUANTITIES_H
