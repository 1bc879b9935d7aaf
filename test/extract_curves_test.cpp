// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Tests of extract_curves.h: exact zero crossings of linear and quadratic scalars (open and closed
// curves, the strength threshold), one relief-edge polyline at a straight step within a stated distance,
// and a ridge and a valley at the crest of a Gaussian ridge.

#include <prominent/core/prominent_field.h>
#include <prominent/estimate_differential_quantities.h>
#include <prominent/extract_curves.h>
#include <prominent/io/mesh_io.h>

#include "support/test_meshes.h"

#include <CGAL/property_map.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using Mesh = prominent::io::Mesh;
using Point = Mesh::Point;
using Polylines = std::vector<prominent::Feature_polyline<Point>>;

Mesh make_grid(double half_size, int cells, const std::function<double(double, double)>& height) {
  return prominent::test::build_mesh<Mesh>(
      prominent::test::make_patch([&](double u, double v) { return Eigen::Vector3d(u, v, height(u, v)); },
                                  -half_size, half_size, -half_size, half_size, cells));
}

/// returns samples of `value(point)` and `strength(point)` at the corners of a face.
template <typename Value, typename Strength>
auto samples_of(const Mesh& mesh, Value value, Strength strength) {
  return [&mesh, value, strength](Mesh::Face_index f) {
    prominent::Face_samples s;
    int k = 0;
    for (auto v : vertices_around_face(mesh.halfedge(f), mesh)) {
      s.values[k] = value(mesh.point(v));
      s.strengths[k] = strength(mesh.point(v));
      ++k;
    }
    return s;
  };
}

TEST(ExtractCurves, LinearScalarGivesOneExactOpenLine) {
  const Mesh mesh = make_grid(1, 20, [](double, double) { return 0.0; });
  Polylines lines;
  const auto result = prominent::extract_zero_crossing_curves(
      mesh,
      samples_of(
          mesh, [](const Point& p) { return p.x() - 0.3; }, [](const Point&) { return 1.0; }),
      lines, prominent::parameters::curve_strength_threshold(0.5));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].is_closed);
  EXPECT_EQ(result.number_of_polylines, 1u);
  double low = 1, high = -1;
  for (const Point& p : lines[0].points) {
    EXPECT_NEAR(p.x(), 0.3, 1e-12);
    low = std::min(low, p.y()), high = std::max(high, p.y());
  }
  EXPECT_NEAR(low, -1, 1e-12);
  EXPECT_NEAR(high, 1, 1e-12);
}

TEST(ExtractCurves, CircleIsOneClosedLineAndTheThresholdCutsIt) {
  const Mesh mesh = make_grid(1, 40, [](double, double) { return 0.0; });
  const auto circle = [](const Point& p) { return p.x() * p.x() + p.y() * p.y() - 0.25; };
  Polylines lines;
  prominent::extract_zero_crossing_curves(mesh, samples_of(mesh, circle, [](const Point&) { return 1.0; }),
                                          lines, prominent::parameters::curve_strength_threshold(0.5));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].is_closed);
  const double h = 2.0 / 40;
  for (const Point& p : lines[0].points)
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.5, h * h) << "interpolation error";
  // Strength 1 above y = 0 only: one open arc, all above.
  Polylines upper;
  prominent::extract_zero_crossing_curves(
      mesh, samples_of(mesh, circle, [](const Point& p) { return p.y() > 0 ? 1.0 : 0.0; }), upper,
      prominent::parameters::curve_strength_threshold(0.75));
  ASSERT_EQ(upper.size(), 1u);
  EXPECT_FALSE(upper[0].is_closed);
  for (const Point& p : upper[0].points) EXPECT_GT(p.y(), -h);
}

/// a straight step of height 2 and half-width 1.5 along the y axis, edge length ~1 (as the field tests).
constexpr double step_height = 2, step_width = 1.5, step_half_size = 15;
constexpr int step_cells = 30;
/// bounds on the distance of the relief edge to the true edge x = 0 (in median edge lengths l), away
/// from the border (|y| < 12): the mean and the largest.
constexpr double edge_mean_bound = 0.25, edge_max_bound = 0.6;

TEST(ExtractCurves, StepEdgeGivesOneReliefEdgeAtTheStep) {
  const Mesh mesh = make_grid(step_half_size, step_cells, [](double x, double) {
    return step_height * 0.5 * (1 - std::tanh(x / step_width));
  });
  const prominent::Field_values values = prominent::core::compute_prominent_field(
      prominent::io::to_array_mesh(mesh), prominent::Field_settings{});
  ASSERT_TRUE(values.result.is_solved);
  Polylines lines;
  prominent::extract_curves(mesh, lines,
                            prominent::parameters::curve_type(prominent::Curve_type::relief_edge)
                                .relief_curvature_map(CGAL::make_property_map(values.relief_curvatures))
                                .relief_strength_map(CGAL::make_property_map(values.relief_strengths))
                                .curve_strength_threshold(values.result.strength_threshold));
  ASSERT_EQ(lines.size(), 1u);
  const double l = values.result.median_edge_length;
  double sum = 0, largest = 0;
  std::size_t count = 0;
  for (const Point& p : lines[0].points) {
    if (std::abs(p.y()) > 12) continue;
    sum += std::abs(p.x()), largest = std::max(largest, std::abs(p.x())), ++count;
  }
  ASSERT_GT(count, 20u);
  EXPECT_LT(sum / double(count), edge_mean_bound * l);
  EXPECT_LT(largest, edge_max_bound * l);
}

TEST(ExtractCurves, RidgeAndValleyAtTheCrest) {
  for (const double sign : {1.0, -1.0}) {
    const Mesh mesh = make_grid(10, 40, [sign](double x, double) { return sign * 2 * std::exp(-x * x / 8); });
    std::vector<prominent::Differential_quantities<prominent::io::Kernel>> quantities(
        mesh.number_of_vertices());
    const prominent::Differential_quantities_result result =
        prominent::estimate_differential_quantities(mesh, CGAL::make_property_map(quantities));
    Polylines lines;
    const auto type = sign > 0 ? prominent::Curve_type::ridge : prominent::Curve_type::valley;
    const auto quantity_map = CGAL::make_property_map(quantities);
    prominent::extract_curves(mesh, lines,
                              prominent::parameters::curve_type(type)
                                  .differential_quantities_map(quantity_map)
                                  .curve_strength_threshold(0.1));
    ASSERT_GE(lines.size(), 1u) << sign;
    std::size_t inner = 0;
    for (const auto& line : lines)
      for (const Point& p : line.points) {
        if (std::abs(p.y()) > 8) continue;
        EXPECT_LT(std::abs(p.x()), 0.5 * result.median_edge_length) << sign;
        ++inner;
      }
    EXPECT_GT(inner, 20u) << sign;
    // The other kind finds nothing here.
    Polylines none;
    const auto other = sign > 0 ? prominent::Curve_type::valley : prominent::Curve_type::ridge;
    prominent::extract_curves(mesh, none,
                              prominent::parameters::curve_type(other)
                                  .differential_quantities_map(quantity_map)
                                  .curve_strength_threshold(0.1));
    for (const auto& line : none)
      for (const Point& p : line.points) EXPECT_GT(std::abs(p.x()), 2.0) << "only on the flanks' inflections";
  }
}

}  // namespace
