// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the synthetic relief generator (benchmark/synthetic): its ground truth is checked against
// independent numerical estimates made from the exact surface, not against the generator's own formulas.

#include "synthetic/synthetic_relief.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <utility>

namespace {

using namespace prominent::synthetic;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr std::size_t test_vertices = 20000;
constexpr double pi = 3.14159265358979323846;

// One relief per preset, shared by the tests (noise-free, not eroded).
const Relief& preset_relief(const std::string& name) {
  static std::map<std::string, Relief> reliefs;
  auto found = reliefs.find(name);
  if (found == reliefs.end())
    found = reliefs.emplace(name, generate_preset_relief(name, test_vertices, 0.0, false, 7)).first;
  return found->second;
}

// A straight stroke across a plane (half-thickness 0.2, 10,000 vertices, H = 4 h) with the given step.
Relief_parameters straight_stroke(Step_profile profile, double half_width_in_edges, bool is_incised = false) {
  Relief_parameters p;
  p.base = {Base_kind::plane, 0.0};
  p.motif.add_stroke(Vector2d(-0.6, 0.0), Vector2d(0.6, 0.0), 0.2);
  p.target_vertices = 10000;
  p.height_in_edges = 4.0;
  p.half_width_in_edges = half_width_in_edges;
  p.profile = profile;
  p.is_incised = is_incised;
  return p;
}

// The Jacobian of the exact surface by central differences (independent of the generator's formulas).
Eigen::Matrix<double, 3, 2> numerical_jacobian(const Relief_surface& surface, const Vector2d& uv,
                                               double step) {
  Eigen::Matrix<double, 3, 2> jacobian;
  for (int k = 0; k < 2; ++k) {
    const Vector2d offset = step * Vector2d::Unit(k);
    jacobian.col(k) = (surface.position(uv + offset) - surface.position(uv - offset)) / (2.0 * step);
  }
  return jacobian;
}

// The domain vector a with J a closest to the tangent vector t.
Vector2d domain_vector(const Eigen::Matrix<double, 3, 2>& jacobian, const Vector3d& t) {
  return (jacobian.transpose() * jacobian).ldlt().solve(jacobian.transpose() * t);
}

// Every `stride`-th vertex satisfying `keep`.
template <typename Predicate>
std::vector<std::size_t> select_vertices(const Relief& relief, std::size_t stride, Predicate keep) {
  std::vector<std::size_t> selected;
  std::size_t seen = 0;
  for (std::size_t v = 0; v < relief.number_of_vertices(); ++v)
    if (keep(v) && seen++ % stride == 0) selected.push_back(v);
  return selected;
}

TEST(SyntheticRelief, RandomStreamFollowsTheStandardEngine) {
  // The standard fixes the 10000th output of a default-seeded mt19937_64.
  Random_stream stream(5489u);
  std::uint64_t raw = 0;
  for (int i = 0; i < 10000; ++i) raw = stream.next_raw();
  EXPECT_EQ(raw, 9981545732273789042ull);

  Random_stream uniform_stream(42), reference_stream(42);
  for (int i = 0; i < 100; ++i) {
    const double u = uniform_stream.uniform();
    EXPECT_EQ(u, static_cast<double>(reference_stream.next_raw() >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }

  constexpr int samples = 400000;
  constexpr double moment_tolerance = 0.01;
  Random_stream normal_stream(3);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double x = normal_stream.normal();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
  }
  EXPECT_NEAR(sum / samples, 0.0, moment_tolerance);
  EXPECT_NEAR(sum2 / samples, 1.0, moment_tolerance);
  EXPECT_NEAR(sum4 / samples, 3.0, 5 * moment_tolerance);  // Gaussian kurtosis
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
}

TEST(SyntheticRelief, IsDeterministicForASeed) {
  const Relief a = generate_preset_relief("sphere_meander_rings", 5000, 0.3, true, 11);
  const Relief b = generate_preset_relief("sphere_meander_rings", 5000, 0.3, true, 11);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.input_positions, b.input_positions);
  EXPECT_EQ(a.clean_positions, b.clean_positions);
  EXPECT_EQ(a.directions, b.directions);
  EXPECT_EQ(a.curvatures, b.curvatures);
  EXPECT_EQ(a.is_feature, b.is_feature);
  EXPECT_EQ(a.mean_edge_length, b.mean_edge_length);

  const Relief other_seed = generate_preset_relief("sphere_meander_rings", 5000, 0.3, true, 12);
  EXPECT_NE(a.input_positions, other_seed.input_positions);

  // The mesh does not depend on the noise level, and the noise only scales.
  const Relief half_noise = generate_preset_relief("sphere_meander_rings", 5000, 0.15, true, 11);
  EXPECT_EQ(a.triangles, half_noise.triangles);
  EXPECT_EQ(a.clean_positions, half_noise.clean_positions);
  EXPECT_EQ(a.smooth_input_positions, half_noise.smooth_input_positions);
  constexpr double scaling_tolerance = 1e-12;
  for (std::size_t v = 0; v < a.number_of_vertices(); v += 37) {
    const Vector3d full = a.input_positions[v] - a.smooth_input_positions[v];
    const Vector3d half = half_noise.input_positions[v] - half_noise.smooth_input_positions[v];
    EXPECT_LT((full - 2.0 * half).norm(), scaling_tolerance);
  }
}

TEST(SyntheticRelief, PresetsAreDistinctAndNamed) {
  std::set<std::string> bases;
  for (const std::string& name : relief_preset_names()) {
    const Relief_parameters p = relief_preset(name);
    EXPECT_EQ(p.name, name);
    bases.insert(base_kind_name(p.base.kind));
    // The motif stays inside the domain, away from the boundary band.
    const auto box = p.motif.bounding_box();
    EXPECT_GT(box[0].x(), p.domain_min.x());
    EXPECT_GT(box[0].y(), p.domain_min.y());
    EXPECT_LT(box[1].x(), p.domain_max.x());
    EXPECT_LT(box[1].y(), p.domain_max.y());
    const Relief& relief = preset_relief(name);
    std::size_t features = 0;
    for (std::uint8_t f : relief.is_feature) features += f;
    EXPECT_GT(features, relief.number_of_vertices() / 20) << name;
    EXPECT_NEAR(static_cast<double>(relief.number_of_vertices()), static_cast<double>(test_vertices),
                0.02 * test_vertices);
  }
  EXPECT_EQ(bases.size(), 3u);
  EXPECT_THROW(relief_preset("no_such_relief"), std::invalid_argument);
}

TEST(SyntheticRelief, DirectionIsUnitTangentAndAcrossTheLevelCurves) {
  constexpr double unit_tolerance = 1e-12, tangent_tolerance = 1e-9, normal_tolerance = 1e-6;
  constexpr double level_curve_tolerance = 1e-4;  // |dh along the level curve| / |dh across|
  for (const std::string& name : relief_preset_names()) {
    const Relief& relief = preset_relief(name);
    const Relief_surface surface = relief.clean_surface();
    const double step = 1e-3 * relief.half_width;
    for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
      ASSERT_NEAR(relief.directions[v].norm(), 1.0, unit_tolerance);
      ASSERT_NEAR(relief.directions[v].dot(relief.clean_normals[v]), 0.0, tangent_tolerance);
    }
    std::size_t checked = 0;
    for (std::size_t v :
         select_vertices(relief, 7, [&](std::size_t v) { return relief.is_feature[v] != 0; })) {
      const Vector2d& uv = relief.domain_points[v];
      const Eigen::Matrix<double, 3, 2> jacobian = numerical_jacobian(surface, uv, step);
      const Vector3d normal = jacobian.col(0).cross(jacobian.col(1)).normalized();
      EXPECT_NEAR((normal - relief.clean_normals[v]).norm(), 0.0, normal_tolerance)
          << name << " vertex " << v;
      const Vector3d& direction = relief.directions[v];
      const Vector3d along_level = normal.cross(direction);
      const auto height_slope = [&](const Vector3d& tangent) {
        const Vector2d a = domain_vector(jacobian, tangent);
        const double length = (jacobian * a).norm();
        return (surface.height(uv + step * a / length) - surface.height(uv - step * a / length)) /
               (2.0 * step);
      };
      const double across = height_slope(direction), along = height_slope(along_level);
      EXPECT_GT(std::abs(across), 0.0) << name << " vertex " << v;
      EXPECT_LT(std::abs(along), level_curve_tolerance * std::abs(across)) << name << " vertex " << v;
      ++checked;
    }
    EXPECT_GT(checked, 100u) << name;
  }
}

TEST(SyntheticRelief, PlaneOffTheMotifLiesOnThePlane) {
  const Relief& relief = preset_relief("plane_rosette_letters");
  constexpr double far = 10.0;                 // half-widths: s(10) ~ 2e-9
  constexpr double flatness_tolerance = 3e-9;  // relative to H, above s(10)
  std::size_t far_vertices = 0;
  for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
    const Vector3d& x = relief.clean_positions[v];
    const Vector2d& uv = relief.domain_points[v];
    // The plane's parameterisation is the identity and the height the smooth step of d.
    EXPECT_EQ(x.x(), uv.x());
    EXPECT_EQ(x.y(), uv.y());
    const double step =
        0.5 * relief.height * (1.0 - std::tanh(relief.signed_distances[v] / relief.half_width));
    ASSERT_NEAR(x.z(), step, 1e-14);
    if (relief.signed_distances[v] > far * relief.half_width) {
      ++far_vertices;
      EXPECT_LT(std::abs(x.z()), flatness_tolerance * relief.height);
      EXPECT_NEAR(relief.clean_normals[v].z(), 1.0, flatness_tolerance);
      EXPECT_NEAR(relief.curvatures[v], 0.0, 1e-6 / relief.half_width);
    }
  }
  EXPECT_GT(far_vertices, relief.number_of_vertices() / 10);
}

TEST(SyntheticRelief, CurvatureMatchesACircleThroughThreePoints) {
  constexpr double relative_tolerance = 2e-3;
  for (const std::string& name : relief_preset_names()) {
    const Relief& relief = preset_relief(name);
    const Relief_surface surface = relief.clean_surface();
    const double step = 0.01 * relief.half_width;
    // Curvatures scale like H / w^2 on the step, 1 / R on the base.
    const double scale = relief.height / (relief.half_width * relief.half_width);
    std::size_t checked = 0;
    for (std::size_t v : select_vertices(relief, 5, [&](std::size_t v) {
           return relief.singular_distances[v] > 4.0 * relief.grid_spacing &&
                  relief.boundary_distances[v] > 4.0 * relief.grid_spacing &&
                  (relief.is_feature[v] || relief.signed_distances[v] > 3.0 * relief.half_width);
         })) {
      const Vector2d& uv = relief.domain_points[v];
      const Eigen::Matrix<double, 3, 2> jacobian = numerical_jacobian(surface, uv, 1e-3 * relief.half_width);
      Vector2d a = domain_vector(jacobian, relief.directions[v]);
      a /= (jacobian * a).norm();
      const Vector3d p0 = surface.position(uv - step * a), p1 = surface.position(uv),
                     p2 = surface.position(uv + step * a);
      // Circumcentre of p0 p1 p2; its curvature vector (centre - p1) / r^2 against the outward normal.
      const Vector3d e0 = p0 - p1, e2 = p2 - p1, w = e0.cross(e2);
      const Vector3d centre_offset =
          (e0.squaredNorm() * e2.cross(w) + e2.squaredNorm() * w.cross(e0)) / (2.0 * w.squaredNorm());
      const double circle = w.squaredNorm() > 0.0
                                ? -centre_offset.dot(relief.clean_normals[v]) / centre_offset.squaredNorm()
                                : 0.0;
      EXPECT_NEAR(relief.curvatures[v], circle, relative_tolerance * (std::abs(circle) + scale))
          << name << " vertex " << v;
      ++checked;
    }
    EXPECT_GT(checked, 100u) << name;
  }
}

TEST(SyntheticRelief, CurvatureOfAStraightStepMatchesTheProfile) {
  // Across a straight stroke on a plane the normal section is the graph of h(t) = H s(t / w), whose
  // curvature is -h'' / (1 + h'^2)^(3/2) (convex top positive).
  const Relief relief = generate_relief(straight_stroke(Step_profile::tanh, 2.0));
  constexpr double curvature_tolerance = 1e-6;
  std::size_t checked = 0;
  for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
    const Vector2d& uv = relief.domain_points[v];
    if (std::abs(uv.x()) > 0.5 || std::abs(relief.signed_distances[v]) > 3.0 * relief.half_width) continue;
    const double H = relief.height, w = relief.half_width, t = relief.signed_distances[v] / w;
    const double sech2 = 1.0 - std::tanh(t) * std::tanh(t);
    const double slope = -0.5 * H / w * sech2, second = H / (w * w) * sech2 * std::tanh(t);
    const double expected = -second / std::pow(1.0 + slope * slope, 1.5);
    EXPECT_NEAR(relief.curvatures[v], expected, curvature_tolerance * H / (w * w));
    // The direction is across the stroke: in the x = 0 plane.
    EXPECT_NEAR(relief.directions[v].x(), 0.0, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 500u);
}

TEST(SyntheticRelief, IncisedRoundedAndRampProfilesHaveTheirCurvature) {
  // The same straight stroke with the rounded profile, incised: h(t) = H (1 - sin(pi t / 2)) / 2 for |t| < 1
  // with H < 0, flat beyond; and with the ramp: straight over |t| < 0.9, flat beyond |t| > 1.1.
  for (const Step_profile profile : {Step_profile::rounded, Step_profile::ramp}) {
    SCOPED_TRACE(step_profile_name(profile));
    const Relief relief = generate_relief(straight_stroke(profile, 3.0, true));
    const double H = relief.height, w = relief.half_width;
    EXPECT_LT(H, 0.0);
    std::size_t checked = 0, steep = 0;
    for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
      const Vector2d& uv = relief.domain_points[v];
      const double t = relief.signed_distances[v] / w;
      if (std::abs(uv.x()) > 0.5 || std::abs(t) > 2.0 || std::abs(std::abs(t) - 1.0) < 0.15) continue;
      double expected = 0.0, height = t < 0.0 ? H : 0.0;
      if (std::abs(t) < 1.0 && profile == Step_profile::rounded) {
        const double slope = -0.25 * pi * H / w * std::cos(0.5 * pi * t);
        const double second = 0.125 * pi * pi * H / (w * w) * std::sin(0.5 * pi * t);
        expected = -second / std::pow(1.0 + slope * slope, 1.5);
        height = 0.5 * H * (1.0 - std::sin(0.5 * pi * t));
      } else if (std::abs(t) < 1.0) {
        height = 0.5 * H * (1.0 - t);
      }
      EXPECT_NEAR(relief.clean_positions[v].z(), height, 1e-9 * std::abs(H));
      EXPECT_NEAR(relief.curvatures[v], expected, 1e-5 * std::abs(H) / (w * w)) << "t " << t;
      steep += std::abs(t) < 1.0;
      ++checked;
    }
    EXPECT_GT(checked, 500u);
    EXPECT_GT(steep, 100u);
  }
  // The ramp's profile: half-way at t = 0, flat beyond the blends, and half the straight slope at a crease.
  EXPECT_NEAR(step_profile_value(Step_profile::ramp, 0.0), 0.5, 1e-15);
  EXPECT_NEAR(step_profile_value(Step_profile::ramp, 1.2), 0.0, 1e-15);
  EXPECT_NEAR(step_profile_value(Step_profile::ramp, -1.2), 1.0, 1e-15);
  double slope = 0.0;
  step_profile_value(Step_profile::ramp, 1.0, &slope);
  EXPECT_NEAR(slope, -0.25, 1e-12);  // half-way through the blend, half the straight part's -1/2
}

TEST(SyntheticRelief, RidgeProfileMakesARidgeOrAValleyAlongTheOutline) {
  // h(t) = H (1 + cos(pi t)) / 2 over |t| < 1, 0 elsewhere: a ridge on the outline of a raised stroke
  // (crest curvature pi^2 H / (2 w^2), convex positive), a valley of an incised one; flat inside and out.
  for (const bool is_incised : {false, true}) {
    SCOPED_TRACE(is_incised ? "incised" : "raised");
    const Relief relief = generate_relief(straight_stroke(Step_profile::ridge, 3.0, is_incised));
    const double H = relief.height, w = relief.half_width;
    EXPECT_EQ(H < 0.0, is_incised);
    std::size_t checked = 0, crest = 0;
    for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
      const Vector2d& uv = relief.domain_points[v];
      const double t = relief.signed_distances[v] / w;
      if (std::abs(uv.x()) > 0.5 || std::abs(t) > 2.0 || std::abs(std::abs(t) - 1.0) < 0.05) continue;
      double expected = 0.0, height = 0.0;
      if (std::abs(t) < 1.0) {
        const double slope = -0.5 * pi * H / w * std::sin(pi * t);
        const double second = -0.5 * pi * pi * H / (w * w) * std::cos(pi * t);
        expected = -second / std::pow(1.0 + slope * slope, 1.5);
        height = 0.5 * H * (1.0 + std::cos(pi * t));
      }
      EXPECT_NEAR(relief.clean_positions[v].z(), height, 1e-9 * std::abs(H));
      EXPECT_NEAR(relief.curvatures[v], expected, 1e-5 * std::abs(H) / (w * w)) << "t " << t;
      if (std::abs(t) < 0.1) {
        EXPECT_GT(relief.curvatures[v] * H,
                  0.5 * 0.5 * pi * pi * H * H / (w * w));  // slope-reduced off the crest
        ++crest;
      }
      ++checked;
    }
    EXPECT_GT(checked, 500u);
    EXPECT_GT(crest, 20u);
  }
  EXPECT_EQ(step_profile_value(Step_profile::ridge, 0.0), 1.0);
  EXPECT_EQ(step_profile_value(Step_profile::ridge, -1.5), 0.0);
  EXPECT_EQ(step_profile_value(Step_profile::ridge, 1.5), 0.0);
}

TEST(SyntheticRelief, ResolvedCurvatureAveragesAcrossTheFeature) {
  // On a smooth wide step the resolved curvature is close to the curvature; on the ramp its peaks at the
  // creases are lower and wider, with the same sign.
  for (const Step_profile profile : {Step_profile::tanh, Step_profile::ramp}) {
    SCOPED_TRACE(step_profile_name(profile));
    const Relief relief = generate_relief(straight_stroke(profile, 3.0));
    double largest = 0.0, largest_resolved = 0.0, largest_difference = 0.0;
    for (std::size_t v = 0; v < relief.number_of_vertices(); ++v)
      if (relief.is_feature[v]) largest = std::max(largest, std::abs(relief.curvatures[v]));
    std::size_t opposite = 0, features = 0;
    for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
      if (!relief.is_feature[v]) {
        EXPECT_EQ(relief.resolved_curvatures[v], relief.curvatures[v]);
        continue;
      }
      ++features;
      largest_resolved = std::max(largest_resolved, std::abs(relief.resolved_curvatures[v]));
      largest_difference =
          std::max(largest_difference, std::abs(relief.resolved_curvatures[v] - relief.curvatures[v]));
      opposite += relief.resolved_curvatures[v] * relief.curvatures[v] < 0 &&
                  std::abs(relief.curvatures[v]) > 0.2 * largest;
    }
    EXPECT_GT(features, 500u);
    EXPECT_EQ(opposite, 0u);
    if (profile == Step_profile::tanh)
      EXPECT_LT(largest_difference, 0.05 * largest);
    else
      EXPECT_LT(largest_resolved, 0.6 * largest);
  }
}

TEST(SyntheticRelief, ScanLineNoiseIsCorrelatedAlongTheRowsOnly) {
  Relief_parameters p = relief_preset("plane_rosette_letters");
  p.target_vertices = test_vertices;
  p.noise = 0.3;
  p.scan_line_correlation_in_edges = 10.0;
  const Relief relief = generate_relief(p);
  const std::size_t columns = relief.grid_columns, rows = relief.grid_rows;
  std::vector<double> offset(relief.number_of_vertices());
  double sum2 = 0.0;
  for (std::size_t v = 0; v < offset.size(); ++v) {
    offset[v] =
        (relief.input_positions[v] - relief.smooth_input_positions[v]).dot(relief.smooth_input_normals[v]) /
        relief.mean_edge_length;
    sum2 += offset[v] * offset[v];
  }
  EXPECT_NEAR(std::sqrt(sum2 / offset.size()), 0.3, 0.03 * 0.3 * 3.0);  // fewer independent samples
  double along = 0.0, across = 0.0;
  for (std::size_t j = 0; j + 1 < rows; ++j)
    for (std::size_t i = 0; i + 1 < columns; ++i) {
      along += offset[j * columns + i] * offset[j * columns + i + 1];
      across += offset[j * columns + i] * offset[(j + 1) * columns + i];
    }
  const double pairs = double((rows - 1) * (columns - 1));
  EXPECT_NEAR(along / pairs / (sum2 / offset.size()), std::exp(-0.1), 0.05);
  EXPECT_NEAR(across / pairs / (sum2 / offset.size()), 0.0, 0.05);
}

TEST(SyntheticRelief, OutliersAreSparseAndOfTheirSize) {
  Relief_parameters p = relief_preset("plane_rosette_letters");
  p.target_vertices = test_vertices;
  p.outlier_fraction = 0.01;
  p.outlier_size_in_edges = 4.0;
  const Relief relief = generate_relief(p);
  std::size_t outliers = 0;
  for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
    const double offset =
        (relief.input_positions[v] - relief.clean_positions[v]).norm() / relief.mean_edge_length;
    if (relief.is_outlier[v]) {
      ++outliers;
      EXPECT_GE(offset, 2.0 - 1e-9);
      EXPECT_LE(offset, 4.0 + 1e-9);
    } else {
      EXPECT_EQ(offset, 0.0);
    }
  }
  EXPECT_NEAR(double(outliers) / relief.number_of_vertices(), 0.01, 0.002);
}

TEST(SyntheticRelief, ValidationFamiliesDrawTheirMotifFromTheSeed) {
  const std::vector<std::string> names = validation_family_names();
  EXPECT_EQ(names.size(), 11u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const Relief_parameters first = validation_family(name, 10000, 0.3, 1);
    const Relief_parameters again = validation_family(name, 10000, 0.3, 1);
    const Relief_parameters other = validation_family(name, 10000, 0.3, 2);
    ASSERT_EQ(first.motif.pieces().size(), again.motif.pieces().size());
    const auto key = [](const Relief_parameters& p) {
      const Motif::Piece& piece = p.motif.pieces()[0];
      return Vector3d(piece.a.x() + piece.centre.x(), piece.a.y() + piece.centre.y(), piece.half_thickness);
    };
    EXPECT_EQ(key(first), key(again));
    EXPECT_NE(key(first), key(other));
    const Relief relief = generate_relief(first);
    std::size_t features = 0;
    for (std::uint8_t f : relief.is_feature) features += f;
    EXPECT_GT(features, relief.number_of_vertices() / 20);
    EXPECT_EQ(first.name, name);
  }
  EXPECT_THROW(validation_family("no_such_family", 10000, 0.0, 1), std::invalid_argument);
}

TEST(SyntheticRelief, CurvedBasesHaveTheirCurvatureAwayFromTheMotif) {
  constexpr double base_tolerance = 1e-6;
  constexpr double far = 12.0;  // half-widths: the relief's own curvature there is ~1e-9 of H / w^2
  // A small ring leaves most of each patch far from the motif, with directions of every orientation.
  const auto small_motif = [](Base_kind kind, double radius) {
    Relief_parameters p;
    p.base = {kind, radius};
    p.domain_min = Vector2d(-0.8, -0.8);
    p.domain_max = Vector2d(0.8, 0.8);
    p.motif.add_ring(Vector2d(0.1, -0.05), 0.12, 0.03);
    p.target_vertices = 10000;
    return generate_relief(p);
  };
  {
    const Relief relief = small_motif(Base_kind::cylinder, 0.7);
    const double radius = relief.parameters.base.radius;
    double smallest = 1.0, largest = 0.0;
    std::size_t far_vertices = 0;
    for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
      if (relief.signed_distances[v] < far * relief.half_width) continue;
      // Normal curvature of a cylinder: cos^2 of the angle to the circumferential direction, over R.
      const Vector3d around = relief.parameters.base.frame(relief.domain_points[v]).position_u;
      const double cos2 = std::pow(relief.directions[v].dot(around), 2);
      EXPECT_NEAR(relief.curvatures[v], cos2 / radius, base_tolerance / radius) << "vertex " << v;
      // Outward: away from the axis (the y axis).
      const Vector3d& x = relief.clean_positions[v];
      EXPECT_NEAR((relief.clean_normals[v] - Vector3d(x.x(), 0.0, x.z()) / radius).norm(), 0.0, 1e-9);
      smallest = std::min(smallest, cos2);
      largest = std::max(largest, cos2);
      ++far_vertices;
    }
    EXPECT_GT(far_vertices, relief.number_of_vertices() / 2);
    EXPECT_LT(smallest, 0.05);  // both axial and circumferential directions occur
    EXPECT_GT(largest, 0.95);
  }
  {
    const Relief relief = small_motif(Base_kind::sphere, 1.1);
    const double radius = relief.parameters.base.radius;
    std::size_t far_vertices = 0;
    for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
      if (relief.signed_distances[v] < far * relief.half_width) continue;
      EXPECT_NEAR(relief.curvatures[v], 1.0 / radius, base_tolerance / radius) << "vertex " << v;
      EXPECT_NEAR(relief.clean_positions[v].norm(), radius, 1e-9 * radius);
      EXPECT_NEAR((relief.clean_normals[v] - relief.clean_positions[v] / radius).norm(), 0.0, 1e-9);
      ++far_vertices;
    }
    EXPECT_GT(far_vertices, relief.number_of_vertices() / 2);
  }
}

TEST(SyntheticRelief, SphereDomainIsGeodesicPolar) {
  // The map is azimuthal equidistant: the geodesic distance from the pole is |(u, v)|, and it is smooth at
  // the pole (series branch) and away from it (closed form).
  const Base_surface sphere{Base_kind::sphere, 2.0};
  for (const Vector2d& uv :
       {Vector2d(0.0, 0.0), Vector2d(1e-3, -2e-3), Vector2d(0.05, 0.08), Vector2d(0.9, -1.7)}) {
    const Base_frame f = sphere.frame(uv);
    const double polar_angle = std::acos(std::clamp(f.position.z() / 2.0, -1.0, 1.0));
    EXPECT_NEAR(2.0 * polar_angle, uv.norm(), 1e-7);
    EXPECT_NEAR(f.position.norm(), 2.0, 1e-14);
    const double step = 1e-6;
    for (int k = 0; k < 2; ++k) {
      const Vector2d offset = step * Vector2d::Unit(k);
      const Vector3d numerical = (sphere.position(uv + offset) - sphere.position(uv - offset)) / (2.0 * step);
      const Vector3d exact = k == 0 ? f.position_u : f.position_v;
      EXPECT_NEAR((numerical - exact).norm(), 0.0, 1e-8);
    }
  }
}

TEST(SyntheticRelief, NoiseHasTheRequestedDeviation) {
  constexpr double deviation_tolerance = 0.03;  // relative; ~20k samples give ~0.5% standard error
  for (double noise : {0.15, 0.3, 0.5}) {
    const Relief relief = generate_preset_relief("cylinder_rings_strokes", test_vertices, noise, false, 5);
    EXPECT_EQ(relief.noise_sigma, noise * relief.mean_edge_length);
    double normal_sum = 0.0, normal_sum2 = 0.0, tangential_sum2 = 0.0;
    const std::size_t n = relief.number_of_vertices();
    for (std::size_t v = 0; v < n; ++v) {
      const Vector3d offset =
          (relief.input_positions[v] - relief.clean_positions[v]) / relief.mean_edge_length;
      const double along = offset.dot(relief.clean_normals[v]);
      normal_sum += along;
      normal_sum2 += along * along;
      tangential_sum2 += (offset - along * relief.clean_normals[v]).squaredNorm();
    }
    const double normal_deviation = std::sqrt(normal_sum2 / n);
    const double tangential_deviation = std::sqrt(tangential_sum2 / (2.0 * n));  // per tangential axis
    EXPECT_NEAR(normal_sum / n, 0.0, 0.02 * noise);
    EXPECT_NEAR(normal_deviation, noise, deviation_tolerance * noise);
    EXPECT_NEAR(tangential_deviation, relief.parameters.tangential_noise_ratio * noise,
                deviation_tolerance * noise);
  }
  const Relief& noise_free = preset_relief("cylinder_rings_strokes");
  EXPECT_EQ(noise_free.input_positions, noise_free.clean_positions);
}

TEST(SyntheticRelief, TriangulationIsConsistentlyOrientedWithOutwardNormals) {
  for (const std::string& name : relief_preset_names()) {
    const Relief& relief = preset_relief(name);
    const std::size_t n = relief.number_of_vertices();
    std::set<std::pair<std::int32_t, std::int32_t>> directed;
    for (const auto& t : relief.triangles) {
      for (int k = 0; k < 3; ++k) {
        ASSERT_GE(t[k], 0);
        ASSERT_LT(static_cast<std::size_t>(t[k]), n);
        // A directed edge used twice would mean two triangles with opposite orientations (or overlapping).
        ASSERT_TRUE(directed.emplace(t[k], t[(k + 1) % 3]).second) << name;
      }
    }
    std::size_t boundary_edges = 0, undirected = 0;
    for (const auto& [a, b] : directed) {
      if (directed.count({b, a})) {
        if (a < b) ++undirected;
        continue;
      }
      ++boundary_edges;
      ++undirected;
      EXPECT_EQ(relief.boundary_distances[a], 0.0) << name;
      EXPECT_EQ(relief.boundary_distances[b], 0.0) << name;
    }
    EXPECT_EQ(boundary_edges, 2 * (relief.grid_columns - 1) + 2 * (relief.grid_rows - 1)) << name;
    // A disc: V - E + F = 1.
    EXPECT_EQ(
        static_cast<long>(n) - static_cast<long>(undirected) + static_cast<long>(relief.triangles.size()), 1);

    for (const auto& t : relief.triangles) {
      const Vector3d& a = relief.clean_positions[t[0]];
      const Vector3d face_normal = (relief.clean_positions[t[1]] - a).cross(relief.clean_positions[t[2]] - a);
      ASSERT_GT(face_normal.norm(), 0.0);
      Vector3d outward = Vector3d::UnitZ();  // plane
      if (relief.parameters.base.kind == Base_kind::cylinder) outward = Vector3d(a.x(), 0.0, a.z());
      if (relief.parameters.base.kind == Base_kind::sphere) outward = a;
      EXPECT_GT(face_normal.dot(outward), 0.0) << name;
      EXPECT_GT(face_normal.dot(relief.clean_normals[t[0]]), 0.0) << name;
    }
  }
}

TEST(SyntheticRelief, EdgeLengthsAreMeasured) {
  const Relief& relief = preset_relief("plane_rosette_letters");
  std::vector<double> lengths;
  std::set<std::pair<std::int32_t, std::int32_t>> seen;
  for (const auto& t : relief.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto edge = std::minmax(t[k], t[(k + 1) % 3]);
      if (seen.insert(edge).second)
        lengths.push_back(
            (relief.smooth_input_positions[edge.first] - relief.smooth_input_positions[edge.second]).norm());
    }
  double sum = 0.0;
  for (double l : lengths) sum += l;
  EXPECT_NEAR(relief.mean_edge_length, sum / lengths.size(), 1e-12 * relief.mean_edge_length);
  std::sort(lengths.begin(), lengths.end());
  const std::size_t m = lengths.size() / 2;
  const double median = lengths.size() % 2 ? lengths[m] : 0.5 * (lengths[m - 1] + lengths[m]);
  EXPECT_NEAR(relief.median_edge_length, median, 1e-12 * relief.mean_edge_length);
  // The relief's parameters are in edge units: a few edges high, one to a few edges wide.
  EXPECT_NEAR(relief.height / relief.grid_spacing, relief.parameters.height_in_edges, 1e-12);
  EXPECT_GT(relief.mean_edge_length, relief.grid_spacing);
  EXPECT_LT(relief.mean_edge_length, 1.5 * relief.grid_spacing);
}

TEST(SyntheticRelief, ErosionGivesAWiderShallowerStepThanTheTruth) {
  Relief_parameters p;
  p.base = {Base_kind::plane, 0.0};
  // Oblique to the grid, so that counting vertices in a band does not alias with the grid rows.
  const Vector2d along(std::cos(0.5), std::sin(0.5));
  p.motif.add_stroke(-0.5 * along, 0.5 * along, 0.25);
  p.target_vertices = 20000;
  p.is_eroded = true;
  const Relief eroded = generate_relief(p);
  p.is_eroded = false;
  const Relief sharp = generate_relief(p);
  EXPECT_EQ(eroded.clean_positions, sharp.clean_positions);  // the truth keeps the sharp step
  EXPECT_EQ(eroded.directions, sharp.directions);
  EXPECT_EQ(eroded.curvatures, sharp.curvatures);
  EXPECT_EQ(eroded.is_feature, sharp.is_feature);
  EXPECT_EQ(sharp.smooth_input_positions, sharp.clean_positions);
  EXPECT_GT(eroded.input_half_width, eroded.half_width);

  // Width of the transition (10% to 90% of the height) along the stroke's long sides, measured on the
  // meshes: the number of vertices in it times the area per vertex over the sides' length.
  const auto transition_width = [&along](const Relief& r, const std::vector<Vector3d>& x, double height) {
    constexpr double half_length = 0.3;  // of the measured part of each side, away from the caps
    std::size_t count = 0;
    for (std::size_t v = 0; v < r.number_of_vertices(); ++v) {
      const double fraction = x[v].z() / height;
      count += std::abs(r.domain_points[v].dot(along)) < half_length && fraction > 0.1 && fraction < 0.9;
    }
    const Vector2d extent = r.parameters.domain_max - r.parameters.domain_min;
    const double area_per_vertex = extent.x() * extent.y() / ((r.grid_columns - 1) * (r.grid_rows - 1));
    return count * area_per_vertex / (2.0 * 2.0 * half_length);
  };
  const double sharp_width = transition_width(sharp, sharp.clean_positions, sharp.height);
  const double eroded_width = transition_width(eroded, eroded.smooth_input_positions, eroded.input_height);
  // s goes from 0.9 to 0.1 over 2 atanh(0.8) w = 2.197 w.
  constexpr double width_tolerance = 0.05;  // relative: sampling of a band a few vertices wide
  EXPECT_NEAR(sharp_width, 2.197 * sharp.half_width, width_tolerance * 2.197 * sharp.half_width);
  EXPECT_NEAR(eroded_width / sharp_width, p.eroded_width_factor, width_tolerance * p.eroded_width_factor);
  double highest = 0.0;
  for (const Vector3d& x : eroded.smooth_input_positions) highest = std::max(highest, x.z());
  EXPECT_LE(highest, p.eroded_height_factor * eroded.height * (1.0 + 1e-12));
  EXPECT_GT(highest, 0.99 * p.eroded_height_factor * eroded.height);
}

TEST(SyntheticRelief, SignedDistanceIsExactForThePieces) {
  // Compare each piece's distance with a brute-force distance to its skeleton curve: the nearest of dense
  // samples, refined by a ternary search between its neighbours.
  const Relief_parameters p = relief_preset("plane_rosette_letters");
  const Motif& motif = p.motif;
  constexpr int curve_samples = 2000;
  constexpr double distance_tolerance = 1e-10;
  Random_stream random(1);
  for (int i = 0; i < static_cast<int>(motif.pieces().size()); ++i) {
    const Motif::Piece& piece = motif.pieces()[i];
    const auto curve = [&piece](double s) -> Vector2d {
      if (piece.kind == Motif::Piece_kind::segment) return piece.a + s * (piece.b - piece.a);
      const double angle =
          piece.kind == Motif::Piece_kind::ring ? 2.0 * pi * s : piece.start_angle + s * piece.sweep;
      return piece.centre + piece.radius * Vector2d(std::cos(angle), std::sin(angle));
    };
    for (int trial = 0; trial < 20; ++trial) {
      const Vector2d q(random.uniform(-1.0, 1.0), random.uniform(-0.6, 0.6));
      int nearest = 0;
      for (int k = 1; k <= curve_samples; ++k)
        if ((q - curve(double(k) / curve_samples)).norm() <
            (q - curve(double(nearest) / curve_samples)).norm())
          nearest = k;
      double low = std::max(0, nearest - 1) / double(curve_samples);
      double high = std::min(curve_samples, nearest + 1) / double(curve_samples);
      for (int iteration = 0; iteration < 200; ++iteration) {
        const double a = low + (high - low) / 3.0, b = high - (high - low) / 3.0;
        if ((q - curve(a)).norm() < (q - curve(b)).norm())
          high = b;
        else
          low = a;
      }
      const double brute_force = (q - curve(0.5 * (low + high))).norm() - piece.half_thickness;
      Vector2d gradient;
      const double d = motif.piece_signed_distance(i, q, &gradient);
      EXPECT_NEAR(d, brute_force, distance_tolerance) << "piece " << i;
      EXPECT_NEAR(gradient.norm(), 1.0, 1e-12);
    }
  }
}

TEST(SyntheticRelief, SingularDistanceBoundsTheKinksOfTheDistance) {
  // Away from its singular set, the gradient of a distance to points, lines and circles changes at most by
  // |x - y| / rho, rho the distance to that set. So if the returned radius s is a true bound, walking from
  // the centre outwards in steps of 5% of the remaining radius changes the gradient by at most step / (s - r
  // - step) per step, while a kink (a seam, a skeleton) crossed on the way makes it jump.
  for (const std::string& name : relief_preset_names()) {
    const Relief_parameters p = relief_preset(name);
    const Motif& motif = p.motif;
    Random_stream random(2);
    constexpr double cap = 0.05, smallest_radius = 1e-4, reach = 0.95, step_fraction = 0.05;
    std::size_t walks = 0;
    for (int trial = 0; trial < 600; ++trial) {
      const Vector2d centre(random.uniform(p.domain_min.x(), p.domain_max.x()),
                            random.uniform(p.domain_min.y(), p.domain_max.y()));
      const double radius = motif.singular_distance(centre, cap);
      if (radius < smallest_radius) continue;
      for (int k = 0; k < 4; ++k) {
        const double angle = 2.0 * pi * random.uniform();
        const Vector2d direction(std::cos(angle), std::sin(angle));
        Vector2d previous = motif.signed_distance(centre).gradient;
        for (double r = 0.0; r < reach * radius;) {
          const double step = step_fraction * (radius - r);
          const Vector2d gradient = motif.signed_distance(centre + (r + step) * direction).gradient;
          const double limit = step / (radius - r - step);
          ASSERT_LE((gradient - previous).norm(), limit * (1.0 + 1e-9) + 1e-12)
              << name << ": from (" << centre.x() << ", " << centre.y() << ") towards angle " << angle
              << ", radius " << radius << ", at r = " << r + step;
          previous = gradient;
          r += step;
        }
        ++walks;
      }
    }
    EXPECT_GT(walks, 1000u) << name;
  }

  // Known singular places: the centre of the rosette, a point on the bisector of two crossing strokes, the
  // inner corner of an L; and a smooth place: the outer corner of the L.
  Motif cross;
  cross.add_stroke(Vector2d(-1.0, 0.0), Vector2d(1.0, 0.0), 0.1);
  cross.add_stroke(Vector2d(0.0, -1.0), Vector2d(0.0, 1.0), 0.1);
  EXPECT_LT(cross.singular_distance(Vector2d(0.3, 0.3)), 1e-12);
  EXPECT_NEAR(cross.singular_distance(Vector2d(0.5, 0.3)), 0.1, 1e-12);  // half the gap 0.5 - 0.3
  Motif corner;
  corner.add_polyline({Vector2d(0.0, 1.0), Vector2d(0.0, 0.0), Vector2d(1.0, 0.0)}, 0.1);
  EXPECT_LT(corner.singular_distance(Vector2d(0.2, 0.2)), 1e-12);
  EXPECT_NEAR(corner.singular_distance(Vector2d(-0.15, -0.2)), std::hypot(0.15, 0.2), 1e-12);
  // Past the end of a short leg the seam leaves the bisector for the parabola equidistant from the long leg
  // and the short leg's end (0.2, 0): y^2 = 0.4 x - 0.04.
  Motif short_corner;
  short_corner.add_polyline({Vector2d(0.0, 1.0), Vector2d(0.0, 0.0), Vector2d(0.2, 0.0)}, 0.05);
  EXPECT_LT(short_corner.singular_distance(Vector2d(0.3, std::sqrt(0.08))), 1e-9);
  EXPECT_GT(short_corner.singular_distance(Vector2d(0.3, std::sqrt(0.08) + 0.05)), 0.0);
  // A lone arc (a "C" opening to +x): the two ends are equally near along the ray facing the opening.
  Motif arc;
  arc.add_arc(Vector2d::Zero(), 1.0, 0.25 * pi, 1.5 * pi, 0.1);
  EXPECT_LT(arc.singular_distance(Vector2d(1.5, 0.0)), 1e-12);
  EXPECT_NEAR(arc.singular_distance(Vector2d(1.5, 0.2)), 0.2, 1e-12);
  EXPECT_LT(relief_preset("plane_rosette_letters").motif.singular_distance(Vector2d(-0.55, 0.0)), 1e-12);
}

TEST(SyntheticRelief, FeatureMaskFollowsItsDefinition) {
  for (const std::string& name : relief_preset_names()) {
    const Relief& relief = preset_relief(name);
    const Relief_parameters& p = relief.parameters;
    std::size_t in_band = 0, features = 0;
    for (std::size_t v = 0; v < relief.number_of_vertices(); ++v) {
      const bool expected = std::abs(relief.signed_distances[v]) < p.feature_band * relief.half_width &&
                            relief.singular_distances[v] > p.singular_margin_in_edges * relief.grid_spacing &&
                            relief.boundary_distances[v] > p.boundary_margin_in_edges * relief.grid_spacing;
      ASSERT_EQ(relief.is_feature[v] != 0, expected) << name;
      in_band += std::abs(relief.signed_distances[v]) < p.feature_band * relief.half_width;
      features += expected;
    }
    // Seams and skeletons remove some of the band; at this coarse size the thinnest strokes are only two
    // edges thick, so the inner half of their band is close to their skeleton.
    EXPECT_LT(features, in_band) << name;
    EXPECT_GT(features, in_band / 3) << name;
  }
  // At 10^5 vertices the strokes are several edges thick and most of the band is feature.
  const Relief fine = generate_preset_relief("plane_rosette_letters", 100000, 0.0, false, 1);
  std::size_t in_band = 0, features = 0;
  for (std::size_t v = 0; v < fine.number_of_vertices(); ++v) {
    in_band += std::abs(fine.signed_distances[v]) < fine.parameters.feature_band * fine.half_width;
    features += fine.is_feature[v];
  }
  EXPECT_GT(features, 0.8 * in_band);
}

TEST(SyntheticRelief, RejectsInvalidParameters) {
  Relief_parameters p = relief_preset("cylinder_rings_strokes");
  p.target_vertices = 10;
  EXPECT_THROW(generate_relief(p), std::invalid_argument);
  p = relief_preset("cylinder_rings_strokes");
  p.base.radius = 0.2;  // the domain would wrap around the axis
  EXPECT_THROW(generate_relief(p), std::invalid_argument);
  p = relief_preset("plane_rosette_letters");
  p.jitter = 0.5;
  EXPECT_THROW(generate_relief(p), std::invalid_argument);
  p = relief_preset("plane_rosette_letters");
  p.noise = -1.0;
  EXPECT_THROW(generate_relief(p), std::invalid_argument);
  Motif letters;
  EXPECT_THROW(letters.add_letter('Q', Vector2d::Zero(), 1.0, 0.1), std::invalid_argument);
  Relief_parameters empty;
  EXPECT_THROW(generate_relief(empty), std::invalid_argument);
}

}  // namespace
