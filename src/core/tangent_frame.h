// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_TANGENT_FRAME_H
#define PROMINENT_SRC_CORE_TANGENT_FRAME_H

// Tangent frames (u, normal x u) and the minimal rotation between tangent planes.

#include <Eigen/Geometry>

#include <cmath>

namespace prominent::internal {

/// returns a unit vector orthogonal to the unit vector `n`.
inline Eigen::Vector3d any_orthogonal(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(axis).normalized();
}

/// returns the angle of `direction` in the tangent frame (u, normal x u).
inline double frame_angle(const Eigen::Vector3d& u, const Eigen::Vector3d& normal,
                          const Eigen::Vector3d& direction) {
  return std::atan2(normal.cross(u).dot(direction), u.dot(direction));
}

/// returns `vector` rotated by the minimal rotation taking unit `from` to unit `to`.
inline Eigen::Vector3d transport(const Eigen::Vector3d& vector, const Eigen::Vector3d& from,
                                 const Eigen::Vector3d& to) {
  return Eigen::Quaterniond::FromTwoVectors(from, to) * vector;
}

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_TANGENT_FRAME_H
