// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Tests of compute_coloring.h: the transfer and the colour maps' ends, constant input, the data-chosen
// lambda's scale invariance, the curvature scalars of a known jet, and the colours written on two mesh
// models.

#include <prominent/compute_coloring.h>

#include "support/test_meshes.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using prominent::Color_map_name;
using prominent::Color_mapping;
using prominent::Rgb;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// returns the Oklab-free stand-in for lightness used to check monotonicity: Rec. 709 luma.
double luma(const Rgb& c) {
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

std::vector<double> spread_values() {
  std::vector<double> values;
  for (int i = -50; i <= 50; ++i) values.push_back(0.37 * i + 0.01 * i * i * i);
  return values;
}

TEST(ComputeColoring, LinearExtremesMapToTheEndsOfEachColorMap) {
  const Color_mapping grey = Color_mapping::linear(-2, 3, Color_map_name::grey);
  EXPECT_EQ(grey.color(-2), (Rgb{0, 0, 0}));
  EXPECT_EQ(grey.color(3), (Rgb{255, 255, 255}));
  EXPECT_EQ(grey.color(-100), (Rgb{0, 0, 0})) << "clamped below";
  const Color_mapping inverted = Color_mapping::linear(-2, 3, Color_map_name::inverted_grey);
  EXPECT_EQ(inverted.color(-2), (Rgb{255, 255, 255}));
  EXPECT_EQ(inverted.color(3), (Rgb{0, 0, 0}));
  const Color_mapping uniform = Color_mapping::linear(-2, 3, Color_map_name::uniform);
  const auto& table = prominent::core::uniform_color_table();
  EXPECT_EQ(uniform.color(-2), table.front());
  EXPECT_EQ(uniform.color(3), table.back());
}

TEST(ComputeColoring, ArctanSaturatesTowardsTheEnds) {
  const Color_mapping m = Color_mapping::arctan(2.0);
  EXPECT_DOUBLE_EQ(m.value(0), 0.5);
  EXPECT_NEAR(m.value(1e9), 1.0, 1e-8);
  EXPECT_NEAR(m.value(-1e9), 0.0, 1e-8);
  EXPECT_EQ(m.color(1e12), (Rgb{255, 255, 255}));
  EXPECT_EQ(m.color(-1e12), (Rgb{0, 0, 0}));
  EXPECT_NEAR(m.value(0.5), 0.5 + std::atan(1.0) / M_PI, 1e-15) << "Eq. 9";
  EXPECT_LT(m.value(-0.1), m.value(0.1)) << "lower curvature darker";
}

TEST(ComputeColoring, DataChosenLambdaPutsThe95thPercentileAt5And95Percent) {
  const std::vector<double> values = spread_values();
  const double lambda = prominent::arctan_lambda_from_data(values);
  std::vector<double> magnitudes;
  for (double x : values) magnitudes.push_back(std::abs(x));
  std::sort(magnitudes.begin(), magnitudes.end());
  const double p95 = magnitudes[std::size_t(std::floor(0.95 * double(magnitudes.size() - 1)))];
  const Color_mapping m = Color_mapping::arctan(lambda);
  EXPECT_NEAR(m.value(p95), 0.95, 1e-12);
  EXPECT_NEAR(m.value(-p95), 0.05, 1e-12);
}

TEST(ComputeColoring, DataChosenLambdaIsScaleInvariant) {
  // Scaling a mesh by s scales curvature by 1 / s: the colours must not change.
  const std::vector<double> values = spread_values();
  const std::vector<Rgb> reference = [&] {
    const Color_mapping m = Color_mapping::arctan(prominent::arctan_lambda_from_data(values));
    std::vector<Rgb> colors;
    for (double x : values) colors.push_back(m.color(x));
    return colors;
  }();
  for (double s : {1e-3, 0.37, 25.0, 1e3}) {
    std::vector<double> scaled;
    for (double x : values) scaled.push_back(x / s);
    const double lambda = prominent::arctan_lambda_from_data(scaled);
    EXPECT_NEAR(lambda * prominent::core::absolute_percentile(scaled, 0.95), std::tan(0.45 * M_PI), 1e-9);
    const Color_mapping m = Color_mapping::arctan(lambda);
    const Color_mapping linear = prominent::linear_mapping_from_data(scaled);
    const Color_mapping linear_reference = prominent::linear_mapping_from_data(values);
    for (std::size_t i = 0; i < values.size(); ++i) {
      EXPECT_EQ(m.color(scaled[i]), reference[i]) << "s = " << s << ", x = " << values[i];
      EXPECT_EQ(linear.color(scaled[i]), linear_reference.color(values[i])) << "s = " << s;
    }
  }
}

TEST(ComputeColoring, ConstantInputGivesOneColor) {
  for (double c : {0.0, 1e-7, -3.5, 42.0}) {
    const std::vector<double> values(100, c);
    const Color_mapping m = Color_mapping::arctan(prominent::arctan_lambda_from_data(values));
    EXPECT_TRUE(std::isfinite(m.lambda()) && m.lambda() > 0) << c;
    const Color_mapping l = prominent::linear_mapping_from_data(values);
    for (double x : values) {
      EXPECT_EQ(m.color(x), m.color(c));
      EXPECT_EQ(l.color(x), l.color(c));
    }
    if (c == 0) {
      EXPECT_EQ(m.color(c), (Rgb{128, 128, 128})) << "zero is the middle grey";
    }
  }
}

TEST(ComputeColoring, UniformMapGrowsSteadilyInLightness) {
  const auto& table = prominent::core::uniform_color_table();
  for (std::size_t i = 8; i < table.size(); i += 8) EXPECT_GT(luma(table[i]), luma(table[i - 8])) << i;
  EXPECT_LT(luma(table.front()), 60);
  EXPECT_GT(luma(table.back()), 200);
}

TEST(ComputeColoring, CurvatureScalarsOfAKnownJet) {
  prominent::Differential_quantities<Kernel> dq;
  dq.normal = Kernel::Vector_3(0, 0, 1);
  dq.k1 = -3, dq.k2 = 1;
  dq.t1 = Kernel::Vector_3(1, 0, 0);
  dq.t2 = Kernel::Vector_3(0, 1, 0);
  const double c = std::cos(0.3), s = std::sin(0.3);
  const Kernel::Vector_3 direction(c, s, 0);
  using prominent::Curvature_scalar;
  EXPECT_NEAR(prominent::curvature_scalar(dq, Curvature_scalar::prominent, direction), -3 * c * c + s * s,
              1e-15);
  EXPECT_NEAR(prominent::curvature_scalar(dq, Curvature_scalar::prominent, -direction), -3 * c * c + s * s,
              1e-15)
      << "a line field: s and -s give the same";
  EXPECT_EQ(prominent::curvature_scalar(dq, Curvature_scalar::mean, direction), -1);
  EXPECT_EQ(prominent::curvature_scalar(dq, Curvature_scalar::maximal, direction), -3);
  EXPECT_EQ(prominent::curvature_scalar(dq, Curvature_scalar::maximal_signed, direction), 1);
}

template <typename Mesh>
class ComputeColoringOnMesh : public ::testing::Test {};
using Mesh_types = ::testing::Types<CGAL::Surface_mesh<Kernel::Point_3>, CGAL::Polyhedron_3<Kernel>>;
TYPED_TEST_SUITE(ComputeColoringOnMesh, Mesh_types);

TYPED_TEST(ComputeColoringOnMesh, WritesTheMappedHeightAsColors) {
  using Mesh = TypeParam;
  const Mesh mesh = prominent::test::build_mesh<Mesh>(prominent::test::make_patch(
      [](double u, double v) { return Eigen::Vector3d(u, v, 0); }, -1, 1, -1, 1, 8));
  const auto point_map = get(CGAL::vertex_point, mesh);
  auto scalar_map = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  auto color_map = get(CGAL::dynamic_vertex_property_t<Rgb>(), mesh);
  for (auto v : vertices(mesh)) put(scalar_map, v, get(point_map, v).x());
  const Color_mapping mapping = Color_mapping::linear(-1, 1);
  const prominent::Coloring_result result =
      prominent::compute_coloring(mesh, scalar_map, color_map, prominent::parameters::color_mapping(mapping));
  EXPECT_EQ(result.number_of_vertices, num_vertices(mesh));
  EXPECT_EQ(result.number_of_non_finite, 0u);
  EXPECT_DOUBLE_EQ(result.minimum, -1);
  EXPECT_DOUBLE_EQ(result.maximum, 1);
  EXPECT_DOUBLE_EQ(result.lowest_value, 0);
  EXPECT_DOUBLE_EQ(result.highest_value, 1);
  for (auto v : vertices(mesh)) EXPECT_EQ(get(color_map, v), mapping.color(get(point_map, v).x()));
}

}  // namespace
