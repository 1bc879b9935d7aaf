// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The relief surface P = X + H s(d / w) N and its exact ground truth at a domain point.

#include "synthetic/synthetic_relief.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace prominent::synthetic {

namespace {

// Central-difference step along the direction, relative to the smallest length of the surface (the step's
// half-width or the base radius). With Richardson extrapolation of the steps e and 2e the truncation error
// is O((e/w)^4) ~ 1e-7 relative, while rounding stays ~1e-16 |P| / e^2, far below the curvatures measured.
constexpr double curvature_step = 0.02;
// Below this norm the gradient of d is the zero vector of a skeleton point.
constexpr double minimal_gradient_norm = 0.5;

// The ramp's creases are rounded over |t -+ 1| < ramp_rounding (a parabolic blend, tangent-continuous).
constexpr double ramp_rounding = 0.1;

// g(t) = clamp(t, -1, 1) with the corners rounded, and g'(t), for t >= 0 (g is odd).
std::pair<double, double> rounded_clamp(double t) {
  if (t <= 1.0 - ramp_rounding) return {t, 1.0};
  if (t >= 1.0 + ramp_rounding) return {1.0, 0.0};
  const double excess = t - (1.0 - ramp_rounding);
  return {t - excess * excess / (4.0 * ramp_rounding), 1.0 - excess / (2.0 * ramp_rounding)};
}

}  // namespace

std::string step_profile_name(Step_profile profile) {
  switch (profile) {
    case Step_profile::tanh:
      return "tanh";
    case Step_profile::ramp:
      return "ramp";
    case Step_profile::rounded:
      return "rounded";
    case Step_profile::ridge:
      return "ridge";
  }
  return "unknown";
}

double step_profile_value(Step_profile profile, double t, double* derivative) {
  double value = 0.0, slope = 0.0;
  switch (profile) {
    case Step_profile::tanh: {
      const double th = std::tanh(t);
      value = 0.5 * (1.0 - th);
      slope = -0.5 * (1.0 - th * th);
      break;
    }
    case Step_profile::ramp: {
      const auto [g, g_slope] = rounded_clamp(std::abs(t));
      value = 0.5 * (1.0 - std::copysign(g, t));
      slope = -0.5 * g_slope;
      break;
    }
    case Step_profile::rounded:
      if (std::abs(t) < 1.0) {
        value = 0.5 * (1.0 - std::sin(0.5 * pi * t));
        slope = -0.25 * pi * std::cos(0.5 * pi * t);
      } else {
        value = t < 0.0 ? 1.0 : 0.0;
      }
      break;
    case Step_profile::ridge:
      if (std::abs(t) < 1.0) {
        value = 0.5 * (1.0 + std::cos(pi * t));
        slope = -0.5 * pi * std::sin(pi * t);
      }
      break;
  }
  if (derivative) *derivative = slope;
  return value;
}

Relief_surface::Relief_surface(const Base_surface& base, const Motif& motif, double height, double half_width,
                               Step_profile profile)
    : base_(base), motif_(motif), height_(height), half_width_(half_width), profile_(profile) {
  if (!(half_width > 0.0) || !std::isfinite(height))
    throw std::invalid_argument("relief surface: the half-width must be positive and the height finite");
  if (motif.pieces().empty()) throw std::invalid_argument("relief surface: the motif is empty");
}

double Relief_surface::height(const Eigen::Vector2d& uv) const {
  return height_ * step_profile_value(profile_, motif_.signed_distance(uv).value / half_width_);
}

Eigen::Vector3d Relief_surface::position(const Eigen::Vector2d& uv) const {
  const Base_frame f = base_.frame(uv);
  return f.position + height(uv) * f.normal;
}

Eigen::Vector3d Relief_surface::position_on_piece(int piece, const Eigen::Vector2d& uv) const {
  const Base_frame f = base_.frame(uv);
  return f.position +
         height_ * step_profile_value(profile_, motif_.piece_signed_distance(piece, uv) / half_width_) *
             f.normal;
}

Eigen::Matrix<double, 3, 2> Relief_surface::jacobian(const Base_frame& f, const Motif_distance& d) const {
  // dP = dX + dh N + h dN, with dh = H s'(d/w) / w grad d.
  double slope = 0.0;
  const double h = height_ * step_profile_value(profile_, d.value / half_width_, &slope);
  const Eigen::Vector2d height_gradient = height_ * slope / half_width_ * d.gradient;
  Eigen::Matrix<double, 3, 2> result;
  result.col(0) = f.position_u + height_gradient.x() * f.normal + h * f.normal_u;
  result.col(1) = f.position_v + height_gradient.y() * f.normal + h * f.normal_v;
  return result;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> Relief_surface::position_and_normal(
    const Eigen::Vector2d& uv, const Motif_distance& d) const {
  const Base_frame f = base_.frame(uv);
  const Eigen::Matrix<double, 3, 2> dp = jacobian(f, d);
  return {f.position + height_ * step_profile_value(profile_, d.value / half_width_) * f.normal,
          dp.col(0).cross(dp.col(1)).normalized()};
}

Surface_sample Relief_surface::sample(const Eigen::Vector2d& uv, const Motif_distance& d) const {
  const Base_frame f = base_.frame(uv);
  Surface_sample result;
  result.signed_distance = d.value;
  result.height = height_ * step_profile_value(profile_, d.value / half_width_);
  result.position = f.position + result.height * f.normal;
  const Eigen::Matrix<double, 3, 2> jacobian = this->jacobian(f, d);
  result.normal = jacobian.col(0).cross(jacobian.col(1)).normalized();

  // The surface gradient of d is dP G^-1 grad d, G = dP^T dP the first fundamental form: it is tangent and
  // orthogonal (in 3-D) to every tangent dP(a) with <grad d, a> = 0, i.e. to the level curves of d and h.
  result.has_direction = d.gradient.norm() > minimal_gradient_norm;
  Eigen::Vector2d domain_direction = Eigen::Vector2d::UnitX();
  if (result.has_direction) {
    const Eigen::Matrix2d metric = jacobian.transpose() * jacobian;
    domain_direction = metric.ldlt().solve(d.gradient);
  }
  result.domain_direction = domain_direction.normalized();
  const Eigen::Vector3d tangent = jacobian * result.domain_direction;
  result.direction = tangent.normalized();

  // Meusnier: for any surface curve c(t) = P(uv + t a), the normal curvature along c'(0) is
  // <c''(0), n> / |c'(0)|^2; the sign makes convex bulges positive for outward normals. The curve follows the
  // minimising piece so that a seam within the stencil does not blend two pieces.
  const double scale = base_.kind == Base_kind::plane ? half_width_ : std::min(half_width_, base_.radius);
  const double e = curvature_step * scale;
  const auto second_difference = [&](double h) {
    const Eigen::Vector3d forward = position_on_piece(d.piece, uv + h * result.domain_direction);
    const Eigen::Vector3d backward = position_on_piece(d.piece, uv - h * result.domain_direction);
    return Eigen::Vector3d((forward - 2.0 * result.position + backward) / (h * h));
  };
  const Eigen::Vector3d acceleration = (4.0 * second_difference(e) - second_difference(2.0 * e)) / 3.0;
  result.normal_curvature = -acceleration.dot(result.normal) / tangent.squaredNorm();
  return result;
}

}  // namespace prominent::synthetic
