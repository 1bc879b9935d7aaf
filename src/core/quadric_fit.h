// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_QUADRIC_FIT_H
#define PROMINENT_CORE_QUADRIC_FIT_H

// A least-squares quadric height fit to a few points, in the frame of their principal axes: the scan's
// noise estimate (`core::estimate_scan`) reads its residual, the outlier step of the enhancement
// (`outlier_positions`) the offset of a vertex left out of it.

#include <Eigen/Core>

#include <vector>

namespace prominent::internal {

/// The quadric h = c0 + c1 x + c2 y + c3 x^2 + c4 x y + c5 y^2 fitted to points, h along the axis of
/// their least variance, x and y along the other two, all scaled by the points' largest distance to their
/// mean.
struct Height_quadric {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< columns: the normal axis, then x and y
  double scale = 0;
  Eigen::Matrix<double, 6, 1> coefficients = Eigen::Matrix<double, 6, 1>::Zero();
  /// the residual standard deviation of the fitted points (n - 6 degrees of freedom), mesh units; NaN when
  /// the fit failed (fewer than `minimal_points`, or degenerate points)
  double residual = 0;

  bool is_valid() const;
  /// returns the signed offset of `p` from the quadric along the normal axis, mesh units.
  double offset(const Eigen::Vector3d& p) const;
  /// returns `p` moved along the normal axis onto the quadric.
  Eigen::Vector3d projected(const Eigen::Vector3d& p) const;
};

/// returns the monomials 1, x, y, x^2, x y, y^2 of the quadric height at (x, y), in the order of
/// `Height_quadric::coefficients`.
Eigen::Matrix<double, 6, 1> quadric_monomials(double x, double y);

/// sets `mean` to the mean of `points` (not empty) and `axes` to their principal axes, the columns by
/// increasing variance (the normal of a surface patch first); returns whether the eigensolver succeeded.
bool principal_axes(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& mean, Eigen::Matrix3d& axes);

/// the fewest points a quadric is fitted to (it has 6 coefficients).
constexpr std::size_t minimal_quadric_points = 10;

/// returns the quadric fitted to `points` (see `Height_quadric`).
Height_quadric fit_height_quadric(const std::vector<Eigen::Vector3d>& points);

}  // namespace prominent::internal

#endif  // PROMINENT_CORE_QUADRIC_FIT_H
