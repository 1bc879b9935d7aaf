// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/compute_prominent_field.h>

#include "core/feature_direction_rule.h"

#include <synthetic/synthetic_relief.h>

#include "support/test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vector_3 = Epick::Vector_3;
using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
using Vertex = Mesh::Vertex_index;
using Eigen::Vector3d;

Vector3d to_eigen(const Vector_3& v) {
  return {v.x(), v.y(), v.z()};
}
double line_angle_degrees(const Vector3d& a, const Vector3d& b) {
  return std::acos(std::min(1., std::abs(a.normalized().dot(b.normalized())))) * 180 / M_PI;
}
double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

Mesh relief_mesh(const prominent::synthetic::Relief& relief, const std::vector<Vector3d>& positions) {
  Mesh mesh;
  for (const auto& p : positions) mesh.add_vertex(Epick::Point_3(p.x(), p.y(), p.z()));
  for (const auto& t : relief.triangles) mesh.add_face(Vertex(t[0]), Vertex(t[1]), Vertex(t[2]));
  return mesh;
}

struct Field_run {
  prominent::Prominent_field_result result;
  std::vector<Vector3d> field, normals;
};

template <typename NamedParameters = CGAL::parameters::Default_named_parameters>
Field_run run_field(const Mesh& mesh, const NamedParameters& np = CGAL::parameters::default_values()) {
  auto field = get(CGAL::dynamic_vertex_property_t<Vector_3>(), mesh);
  auto dq = get(CGAL::dynamic_vertex_property_t<prominent::Differential_quantities<Epick>>(), mesh);
  Field_run run;
  run.result = prominent::compute_prominent_field(
      mesh, field,
      prominent::internal::with_parameter<prominent::internal_np::differential_quantities_map_t>(np, dq));
  for (Vertex v : mesh.vertices()) {
    run.field.push_back(to_eigen(get(field, v)));
    run.normals.push_back(to_eigen(get(dq, v).normal));
  }
  return run;
}

/// median line angle between the field and the true feature-perpendicular direction on feature vertices.
double median_feature_error(const prominent::synthetic::Relief& relief, const std::vector<Vector3d>& field) {
  std::vector<double> errors;
  for (std::size_t i = 0; i < field.size(); ++i)
    if (relief.is_feature[i]) errors.push_back(line_angle_degrees(field[i], relief.directions[i]));
  return median(errors);
}

TEST(FeatureDirectionRule, FollowsEquationsTwoAndFour) {
  prominent::internal::Feature_rule rule;
  rule.curvature_threshold = 0.5, rule.residual_threshold = 0.3, rule.strength_threshold = 1.;
  const Vector3d t1(1, 0, 0), g(0, 1, 0);
  // flat vertex: alpha = 1, no feature
  auto flat = prominent::internal::apply_feature_rule(rule, 0.1, 0.01, t1, g, 0.9, 0.1);
  EXPECT_EQ(flat.alpha, 1.);
  EXPECT_EQ(flat.beta, 0.);
  // ridge: |k| = 10 > 4 and curved: alpha = 0, beta = 1, r = t1
  auto ridge = prominent::internal::apply_feature_rule(rule, 2., 0.2, t1, g, 0.9, 0.1);
  EXPECT_EQ(ridge.alpha, 0.);
  EXPECT_EQ(ridge.beta, 1.);
  EXPECT_LT((ridge.direction - t1).norm(), 1e-12);
  // blend: |k| = 3 gives alpha = 1/2, r halfway between g and t1 flipped towards g
  const Vector3d away = -Vector3d(1, 1, 0).normalized();  // t1 pointing away from g: flipped first
  auto blend = prominent::internal::apply_feature_rule(rule, 3., 1., away, g, 0.9, 0.1);
  EXPECT_NEAR(blend.alpha, 0.5, 1e-12);
  EXPECT_LT((blend.direction - (0.5 * g - 0.5 * away).normalized()).norm(), 1e-12);
  // step edge: low residual and strong step on a flat vertex
  auto step = prominent::internal::apply_feature_rule(rule, 0.1, 0.05, t1, g, 0.1, 2.);
  EXPECT_EQ(step.beta, 1.);
  EXPECT_LT((step.direction - g).norm(), 1e-12);
  EXPECT_EQ(step.beta_branch, prominent::internal::Beta_branch::step);
  // a weak step does not pass however small its residual
  EXPECT_EQ(prominent::internal::apply_feature_rule(rule, 0.1, 0.05, t1, g, 0.01, 0.5).beta, 0.);
  // the paper's literal test: the absolute residual against theta / l alone, whatever the strength
  prominent::internal::Feature_rule literal = rule;
  literal.literal_residual = true, literal.literal_residual_threshold = 0.2;
  const auto weak = prominent::internal::apply_feature_rule(literal, 0.1, 0.05, t1, g, 0.1, 0.);
  EXPECT_EQ(weak.beta, 1.);
  EXPECT_EQ(weak.beta_branch, prominent::internal::Beta_branch::step);
  EXPECT_EQ(prominent::internal::apply_feature_rule(literal, 0.1, 0.05, t1, g, 0.3, 2.).beta, 0.);
  EXPECT_EQ(prominent::internal::apply_feature_rule(literal, 0.1, 0.05, t1, Vector3d::Zero(), 0., 2.).beta,
            0.);
}

class ProminentFieldOnReliefs : public ::testing::TestWithParam<const char*> {};

// 20k-vertex reliefs, noise 0.15 l: the field is within 12 degrees (median, feature vertices) of the true
// perpendicular to the feature curves, unit and tangent everywhere.
constexpr double feature_median_tolerance_degrees = 12.;

TEST_P(ProminentFieldOnReliefs, IsPerpendicularToFeaturesUnitAndTangent) {
  const auto relief = prominent::synthetic::generate_preset_relief(GetParam(), 20000, 0.15, false, 3);
  const Mesh mesh = relief_mesh(relief, relief.input_positions);
  const Field_run run = run_field(mesh);
  EXPECT_TRUE(run.result.is_solved);
  EXPECT_LE(run.result.field.relative_residual, prominent::default_solver_tolerance);
  EXPECT_LT(median_feature_error(relief, run.field), feature_median_tolerance_degrees);
  for (std::size_t i = 0; i < run.field.size(); ++i) {
    EXPECT_NEAR(run.field[i].norm(), 1., 1e-9);
    EXPECT_LT(std::abs(run.field[i].dot(run.normals[i])), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Families, ProminentFieldOnReliefs,
                         ::testing::Values("plane_rosette_letters", "cylinder_rings_strokes",
                                           "sphere_meander_rings"));

// The default tolerance of the field's CG is loose enough to save iterations and tight enough not to
// matter: the field moves by far less than its ~2-degree error against the truth (100k vertices: 0.011
// degrees at most, benchmark/RESULTS-field.md §8).
TEST(ProminentField, DefaultSolverToleranceMovesTheFieldByLessThanATenthOfADegree) {
  const auto relief =
      prominent::synthetic::generate_preset_relief("plane_rosette_letters", 20000, 0.3, false, 5);
  const Mesh mesh = relief_mesh(relief, relief.input_positions);
  const Field_run loose = run_field(mesh);
  const Field_run tight = run_field(mesh, prominent::parameters::solver_tolerance(1e-10));
  ASSERT_TRUE(loose.result.is_solved && tight.result.is_solved);
  EXPECT_LT(loose.result.field.iterations, tight.result.field.iterations);
  double worst = 0;
  for (std::size_t i = 0; i < loose.field.size(); ++i)
    worst = std::max(worst, line_angle_degrees(loose.field[i], tight.field[i]));
  EXPECT_LT(worst, 0.1);
}

TEST(ProminentField, IsSmoothAwayFromFeatures) {
  const auto relief =
      prominent::synthetic::generate_preset_relief("plane_rosette_letters", 20000, 0.15, false, 3);
  const Mesh mesh = relief_mesh(relief, relief.input_positions);
  const Field_run run = run_field(mesh);
  // mean angle between neighbouring directions, where neither is constrained: well below the raw
  // relief directions' (random off the features); measured 7.6 degrees at noise 0.15 l
  std::vector<double> angles;
  auto beta = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  const Field_run with_beta = run_field(mesh, prominent::parameters::beta_map(beta));
  for (auto e : mesh.edges()) {
    const Vertex a = mesh.vertex(e, 0), b = mesh.vertex(e, 1);
    if (get(beta, a) > 0.5 || get(beta, b) > 0.5) continue;
    angles.push_back(line_angle_degrees(with_beta.field[a], with_beta.field[b]));
  }
  ASSERT_FALSE(angles.empty());
  double mean = 0;
  for (double a : angles) mean += a / double(angles.size());
  EXPECT_LT(mean, 10.);
  double raw = 0;
  std::size_t counted = 0;
  auto relief_map = get(CGAL::dynamic_vertex_property_t<Vector_3>(), mesh);
  run_field(mesh, prominent::parameters::relief_direction_map(relief_map));
  for (auto e : mesh.edges()) {
    const Vertex a = mesh.vertex(e, 0), b = mesh.vertex(e, 1);
    if (get(beta, a) > 0.5 || get(beta, b) > 0.5) continue;
    raw += line_angle_degrees(to_eigen(get(relief_map, a)), to_eigen(get(relief_map, b)));
    ++counted;
  }
  EXPECT_LT(mean, 0.5 * raw / double(counted));
}

TEST(ProminentField, IsInvariantUnderRotationTranslationAndScaling) {
  const auto relief =
      prominent::synthetic::generate_preset_relief("plane_rosette_letters", 8000, 0.15, false, 5);
  const Mesh mesh = relief_mesh(relief, relief.input_positions);
  const Field_run reference = run_field(mesh);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(1.1, Vector3d(0.3, -1, 2).normalized()).toRotationMatrix();
  struct Transform {
    double scale;
    bool rotate;
  };
  for (const Transform& t : {Transform{1., true}, Transform{1e-3, false}, Transform{1e3, true}}) {
    std::vector<Vector3d> moved;
    for (const auto& p : relief.input_positions)
      moved.push_back(t.scale * (t.rotate ? Vector3d(rotation * p) : p) + Vector3d(7, -3, 11) * t.scale);
    const Field_run run = run_field(relief_mesh(relief, moved));
    std::vector<double> errors;
    for (std::size_t i = 0; i < moved.size(); ++i)
      errors.push_back(line_angle_degrees(
          run.field[i], t.rotate ? Vector3d(rotation * reference.field[i]) : reference.field[i]));
    EXPECT_LT(median(errors), 1e-3) << "scale " << t.scale;
    EXPECT_LT(*std::max_element(errors.begin(), errors.end()), 1.) << "scale " << t.scale;
  }
}

// The paper's Eq. 4 compares eps_r with theta / l: with eps_r a curvature (the absolute residual, 1 /
// (sqrt(6) rho) on a sphere of radius rho) the test gives the same answer on scaled copies, and it has no
// strength threshold (the sphere's step strength, ~0.3 l, is below the default 1 l). A theta twice the
// sphere's l eps_r marks every vertex, half of it none, at every scale.
TEST(ProminentField, LiteralStepTestComparesTheAbsoluteResidualWithThetaOverL) {
  const prominent::test::Soup sphere = prominent::test::make_sphere(1., 4);
  for (double rho : {1e-3, 1., 1e3}) {
    const Mesh mesh =
        prominent::test::build_mesh<Mesh>(sphere, [&](const Vector3d& p) { return Vector3d(rho * p); });
    const double l = run_field(mesh).result.median_edge_length;
    const double sphere_theta = l / (std::sqrt(6.) * rho);  // l eps_r on the sphere
    for (double factor : {2., 0.5}) {
      const Field_run run = run_field(
          mesh, prominent::parameters::literal_edge_threshold(factor * sphere_theta).curvature_threshold(3.));
      const auto& branches = run.result.beta_branches;
      const std::size_t marked = run.result.number_of_vertices - branches[0];
      EXPECT_EQ(marked, factor > 1 ? run.result.number_of_vertices : 0u)
          << "rho " << rho << " factor " << factor;
      EXPECT_EQ(branches[1] + branches[3], 0u) << "no ridge on a sphere";
    }
  }
}

// vertex_normal_map is an output of the chain: the jets' unit normals, oriented as the mesh (outwards on a
// sphere), the normals the later stages used.
TEST(ProminentField, WritesTheJetNormalsToTheVertexNormalMap) {
  const Mesh mesh = prominent::test::build_mesh<Mesh>(prominent::test::make_sphere(2., 3));
  auto normals = get(CGAL::dynamic_vertex_property_t<Vector_3>(), mesh);
  const Field_run run = run_field(mesh, CGAL::parameters::vertex_normal_map(normals));
  ASSERT_TRUE(run.result.is_solved);
  for (Vertex v : mesh.vertices()) {
    const Vector3d n = to_eigen(get(normals, v));
    EXPECT_EQ(n, run.normals[std::size_t(v)]);
    EXPECT_NEAR(n.norm(), 1., 1e-12);
    const auto& p = mesh.point(v);
    EXPECT_LT(line_angle_degrees(n, Vector3d(p.x(), p.y(), p.z())), 0.1);
    EXPECT_GT(n.dot(Vector3d(p.x(), p.y(), p.z())), 0.);
  }
}

TEST(ProminentField, HandlesSeveralComponentsOneWithoutFeatures) {
  const auto relief =
      prominent::synthetic::generate_preset_relief("plane_rosette_letters", 8000, 0.1, false, 2);
  Mesh mesh = relief_mesh(relief, relief.input_positions);
  // a flat square far away: no feature at all
  std::vector<Vertex> grid;
  const int n = 20;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) grid.push_back(mesh.add_vertex(Epick::Point_3(10 + 0.05 * i, 0.05 * j, 0)));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vertex a = grid[j * (n + 1) + i], b = grid[j * (n + 1) + i + 1],
                   c = grid[(j + 1) * (n + 1) + i + 1], d = grid[(j + 1) * (n + 1) + i];
      mesh.add_face(a, b, c);
      mesh.add_face(a, c, d);
    }
  const Field_run run = run_field(mesh);
  EXPECT_TRUE(run.result.is_solved);
  EXPECT_GE(run.result.field.number_of_unconstrained_components, 1u);
  for (const auto& s : run.field) EXPECT_NEAR(s.norm(), 1., 1e-9);
}

TEST(ProminentField, SurvivesDegenerateTriangles) {
  const auto relief =
      prominent::synthetic::generate_preset_relief("cylinder_rings_strokes", 8000, 0.1, false, 2);
  std::vector<Vector3d> positions = relief.input_positions;
  // collapse a few triangles onto a line: a vertex moved onto the midpoint of the opposite edge
  for (std::size_t f = 100; f < relief.triangles.size(); f += 997) {
    const auto& t = relief.triangles[f];
    positions[t[0]] = (positions[t[1]] + positions[t[2]]) / 2;
  }
  const Field_run run = run_field(relief_mesh(relief, positions));
  EXPECT_TRUE(run.result.is_solved);
  for (const auto& s : run.field) EXPECT_TRUE(s.allFinite() && std::abs(s.norm() - 1) < 1e-9);
}

}  // namespace

namespace {

TEST(ComputeProminentField, AnExplicitNeighbourhoodTurnsTheAdaptiveScaleOff) {
  namespace params = prominent::parameters;
  using prominent::internal::field_settings_from;
  EXPECT_TRUE(field_settings_from(CGAL::parameters::default_values()).is_scale_adaptive);
  EXPECT_FALSE(field_settings_from(params::neighborhood_rings(2)).is_scale_adaptive);
  EXPECT_FALSE(
      field_settings_from(params::neighborhood_radius(prominent::edge_lengths(3))).is_scale_adaptive);
  EXPECT_FALSE(field_settings_from(params::adaptive_scale(false)).is_scale_adaptive);
  EXPECT_TRUE(field_settings_from(params::neighborhood_rings(3).adaptive_scale(true)).is_scale_adaptive);
}

}  // namespace
