// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The base surfaces (plane, cylinder, sphere) with exact first derivatives.

#include "synthetic/synthetic_relief.h"

#include <cmath>

namespace prominent::synthetic {

namespace {

// Below this polar angle rho/R the sphere's sin(x)/x terms use their Taylor series, whose truncation error
// (x^8 / 9! relative) is far below rounding while the closed forms would lose digits to cancellation.
constexpr double series_threshold = 0.05;

// sin(x) / x.
double sinc(double x) {
  if (std::abs(x) < series_threshold) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0));
  }
  return std::sin(x) / x;
}

// (x cos x - sin x) / x^3, the derivative of sinc divided by x.
double sinc_derivative_over_x(double x) {
  if (std::abs(x) < series_threshold) {
    const double x2 = x * x;
    return -1.0 / 3.0 + x2 / 30.0 - x2 * x2 / 840.0 + x2 * x2 * x2 / 45360.0;
  }
  return (x * std::cos(x) - std::sin(x)) / (x * x * x);
}

}  // namespace

Base_frame Base_surface::frame(const Eigen::Vector2d& uv) const {
  const double u = uv.x(), v = uv.y();
  Base_frame f;
  switch (kind) {
    case Base_kind::plane:
      f.position = Eigen::Vector3d(u, v, 0.0);
      f.normal = Eigen::Vector3d::UnitZ();
      f.position_u = Eigen::Vector3d::UnitX();
      f.position_v = Eigen::Vector3d::UnitY();
      f.normal_u = f.normal_v = Eigen::Vector3d::Zero();
      break;
    case Base_kind::cylinder: {
      const double angle = u / radius, c = std::cos(angle), s = std::sin(angle);
      f.position = Eigen::Vector3d(radius * s, v, radius * c);
      f.normal = Eigen::Vector3d(s, 0.0, c);
      f.position_u = Eigen::Vector3d(c, 0.0, -s);
      f.position_v = Eigen::Vector3d::UnitY();
      f.normal_u = f.position_u / radius;
      f.normal_v = Eigen::Vector3d::Zero();
      break;
    }
    case Base_kind::sphere: {
      // Azimuthal equidistant map: the geodesic distance from the pole (0, 0, R) is rho = |(u, v)|, so
      // X = (u S, v S, R cos(rho/R)) with S = sin(rho/R) / (rho/R).
      const double x = std::sqrt(u * u + v * v) / radius;
      const double S = sinc(x), q = sinc_derivative_over_x(x) / (radius * radius);  // q = S'(rho) / rho
      f.position = Eigen::Vector3d(u * S, v * S, radius * std::cos(x));
      f.position_u = Eigen::Vector3d(S + u * u * q, u * v * q, -u * S / radius);
      f.position_v = Eigen::Vector3d(u * v * q, S + v * v * q, -v * S / radius);
      f.normal = f.position / radius;
      f.normal_u = f.position_u / radius;
      f.normal_v = f.position_v / radius;
      break;
    }
  }
  return f;
}

std::string base_kind_name(Base_kind kind) {
  switch (kind) {
    case Base_kind::plane:
      return "plane";
    case Base_kind::cylinder:
      return "cylinder";
    case Base_kind::sphere:
      return "sphere";
  }
  return "unknown";
}

}  // namespace prominent::synthetic
