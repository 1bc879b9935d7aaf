// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_DIFFERENTIAL_QUANTITIES_H
#define PROMINENT_DIFFERENTIAL_QUANTITIES_H

// Value types of estimate_differential_quantities.h, kept light so that code which only stores or
// passes them on need not include the jet-fitting machinery.
//
// Conventions (METHOD.md §0), the ones users get wrong:
// - principal curvatures are ordered by magnitude, |k1| >= |k2|; `t1` is the direction of `k1`;
// - curvature is positive where the surface bends away from its normal, i.e. on convex bulges when the
//   normals point outwards (the sign therefore follows the mesh orientation);
// - (t1, t2, normal) is a right-handed orthonormal frame: t2 = normal x t1.

#include <prominent/core/differential_quantities.h>

#include <array>
#include <cstddef>

namespace prominent {

/// Local differential quantities of one vertex.
template <typename Kernel>
struct Differential_quantities {
  typename Kernel::Vector_3 normal;  ///< unit, oriented as the area-weighted vertex normal of the mesh
  typename Kernel::FT k1 = 0;        ///< principal curvature of largest magnitude
  typename Kernel::FT k2 = 0;        ///< the other principal curvature
  typename Kernel::Vector_3 t1;      ///< unit principal direction of k1
  typename Kernel::Vector_3 t2;      ///< unit principal direction of k2, normal x t1
  /// third-order Monge coefficients in the frame (t1, t2, normal) with the convex-positive sign:
  /// the height is  -(k1 x^2 + k2 y^2)/2 - (b0 x^3 + 3 b1 x^2 y + 3 b2 x y^2 + b3 y^3)/6 + ...;
  /// zero when the jet degree is below 3.
  std::array<typename Kernel::FT, 4> b{};
  bool is_fallback = false;  ///< too few neighbours: normal from the 1-ring, zero curvature
};


}  // namespace prominent

#endif  // PROMINENT_DIFFERENTIAL_QUANTITIES_H
