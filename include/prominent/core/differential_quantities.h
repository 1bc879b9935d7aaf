// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_DIFFERENTIAL_QUANTITIES_H
#define PROMINENT_CORE_DIFFERENTIAL_QUANTITIES_H

// Stand-in of the FIELD helper's header (branch core-field) with the declarations this branch uses; the
// merge of core-field replaces it.

#include <Eigen/Core>

#include <array>

namespace prominent {

/// The jet of one vertex in double precision (the conventions of differential_quantities.h).
struct Jet_quantities {
  Eigen::Vector3d normal, t1, t2;
  double k1, k2;
  std::array<double, 4> b;
  bool is_fallback;
};

/// returns the normal curvature of `q` in the unit tangent direction `s`: k1 <s,t1>^2 + k2 <s,t2>^2
/// (convex-positive; even in s, as the line field requires).
inline double normal_curvature(const Jet_quantities& q, const Eigen::Vector3d& s) {
  const double c1 = s.dot(q.t1), c2 = s.dot(q.t2);
  return q.k1 * c1 * c1 + q.k2 * c2 * c2;
}

}  // namespace prominent

#endif  // PROMINENT_CORE_DIFFERENTIAL_QUANTITIES_H
