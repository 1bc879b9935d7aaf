// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_INTERNAL_JET_QUANTITIES_CONVERSION_H
#define PROMINENT_INTERNAL_JET_QUANTITIES_CONVERSION_H

// The jets of the generic API (`Differential_quantities<Kernel>`) as the compiled core takes them.

#include <prominent/core/differential_quantities.h>
#include <prominent/differential_quantities.h>

#include <CGAL/number_utils.h>

namespace prominent::internal {

/// returns the vector `v` (a kernel's `Vector_3`) in double precision.
template <typename Vector>
Eigen::Vector3d to_double_vector(const Vector& v) {
  return Eigen::Vector3d(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
}

/// returns `q` in double precision.
template <typename Kernel>
Jet_quantities to_jet_quantities(const Differential_quantities<Kernel>& q) {
  Jet_quantities j;
  j.normal = to_double_vector(q.normal), j.t1 = to_double_vector(q.t1), j.t2 = to_double_vector(q.t2);
  j.k1 = CGAL::to_double(q.k1), j.k2 = CGAL::to_double(q.k2);
  for (int i = 0; i < 4; ++i) j.b[std::size_t(i)] = CGAL::to_double(q.b[std::size_t(i)]);
  j.is_fallback = q.is_fallback;
  return j;
}

}  // namespace prominent::internal

#endif  // PROMINENT_INTERNAL_JET_QUANTITIES_CONVERSION_H
