// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "core/quadric_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace prominent::internal {

Eigen::Matrix<double, 6, 1> quadric_monomials(double x, double y) {
  Eigen::Matrix<double, 6, 1> row;
  row << 1, x, y, x * x, x * y, y * y;
  return row;
}

bool Height_quadric::is_valid() const {
  return std::isfinite(residual) && scale > 0;
}

double Height_quadric::offset(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = axes.transpose() * (p - mean) / scale;
  return (q.x() - quadric_monomials(q.y(), q.z()).dot(coefficients)) * scale;
}

Eigen::Vector3d Height_quadric::projected(const Eigen::Vector3d& p) const {
  return p - offset(p) * axes.col(0);
}

bool principal_axes(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& mean,
                    Eigen::Matrix3d& axes) {
  mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  axes = eigen.eigenvectors();
  return eigen.info() == Eigen::Success && eigen.eigenvalues().allFinite();
}

Height_quadric fit_height_quadric(const std::vector<Eigen::Vector3d>& points) {
  Height_quadric fit;
  fit.residual = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = points.size();
  if (n < minimal_quadric_points) return fit;
  principal_axes(points, fit.mean, fit.axes);  // unchecked: non-finite points give a non-finite residual
  for (const auto& p : points) fit.scale = std::max(fit.scale, (p - fit.mean).norm());
  if (!(fit.scale > 0)) return fit;
  Eigen::Matrix<double, 6, 6> normal_matrix = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> right = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<Eigen::Matrix<double, 6, 1>> rows(n);
  std::vector<double> heights(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d q = fit.axes.transpose() * (points[k] - fit.mean) / fit.scale;
    rows[k] = quadric_monomials(q.y(), q.z());
    heights[k] = q.x();
    normal_matrix += rows[k] * rows[k].transpose();
    right += rows[k] * heights[k];
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(normal_matrix);
  if (solver.info() != Eigen::Success) return fit;
  fit.coefficients = solver.solve(right);
  double sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = heights[k] - rows[k].dot(fit.coefficients);
    sum += r * r;
  }
  fit.residual = std::sqrt(sum / double(n - 6)) * fit.scale;
  return fit;
}

}  // namespace prominent::internal
