// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/compute_smooth_field.h>

#include "support/test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <gtest/gtest.h>

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vector_3 = Epick::Vector_3;
using Surface_mesh = CGAL::Surface_mesh<Epick::Point_3>;
using Eigen::Vector3d;
using prominent::test::Soup;

Vector3d to_eigen(const Vector_3& v) {
  return {v.x(), v.y(), v.z()};
}
double line_angle_degrees(const Vector3d& a, const Vector3d& b) {
  return std::acos(std::min(1., std::abs(a.normalized().dot(b.normalized())))) * 180 / M_PI;
}

struct Field_case {
  std::vector<Vector3d> directions;
  std::vector<double> betas;
};

/// solves the field on a mesh of type Mesh built from `soup`; returns it in point order.
template <typename Mesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Vector3d> solve(const Soup& soup, const Field_case& c,
                            prominent::Smooth_field_result* result = nullptr,
                            const NamedParameters& np = CGAL::parameters::default_values()) {
  const Mesh mesh = prominent::test::build_mesh<Mesh>(soup);
  auto directions = get(CGAL::dynamic_vertex_property_t<Vector_3>(), mesh);
  auto betas = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  auto field = get(CGAL::dynamic_vertex_property_t<Vector_3>(), mesh);
  std::size_t i = 0;
  for (auto v : vertices(mesh)) {
    put(directions, v, Vector_3(c.directions[i].x(), c.directions[i].y(), c.directions[i].z()));
    put(betas, v, c.betas[i]);
    ++i;
  }
  const auto r = prominent::compute_smooth_field(mesh, directions, betas, field, np);
  if (result) *result = r;
  std::vector<Vector3d> out;
  for (auto v : vertices(mesh)) out.push_back(to_eigen(get(field, v)));
  return out;
}

Soup plane(int n = 40) {
  return prominent::test::make_patch([](double u, double v) { return Vector3d(u, v, 0.); }, -1, 1, -1, 1, n,
                                     0.25);
}

/// constraints on two vertical bands x < -0.8 and x > 0.8, pointing along x (flipped on the right).
Field_case two_bands(const Soup& soup, bool flip_right) {
  Field_case c;
  for (const auto& p : soup.points) {
    const bool band = std::abs(p.x()) > 0.8;
    c.directions.push_back(band ? Vector3d((flip_right && p.x() > 0) ? -1 : 1, 0, 0) : Vector3d(0.3, 0.9, 0));
    c.betas.push_back(band ? 1. : 0.);
  }
  return c;
}

template <typename Mesh>
class SmoothFieldTyped : public ::testing::Test {};
using Mesh_models = ::testing::Types<Surface_mesh, CGAL::Polyhedron_3<Epick>>;
TYPED_TEST_SUITE(SmoothFieldTyped, Mesh_models);

TYPED_TEST(SmoothFieldTyped, InterpolatesParallelConstraintsExactlyOnAPlane) {
  const Soup soup = plane();
  prominent::Smooth_field_result result;
  const auto field = solve<TypeParam>(soup, two_bands(soup, false), &result);
  EXPECT_TRUE(result.is_solved);
  EXPECT_LT(result.relative_residual, 1e-6);
  EXPECT_GT(result.number_of_free, 0u);
  for (const auto& s : field) {
    EXPECT_NEAR(s.norm(), 1., 1e-12);
    EXPECT_NEAR(s.z(), 0., 1e-12);
    EXPECT_LT(line_angle_degrees(s, Vector3d::UnitX()), 1e-3);
  }
}

TEST(SmoothField, LineFieldIgnoresConstraintSigns) {
  const Soup soup = plane();
  const auto same = solve<Surface_mesh>(soup, two_bands(soup, false));
  const auto flipped = solve<Surface_mesh>(soup, two_bands(soup, true));
  for (std::size_t i = 0; i < same.size(); ++i) EXPECT_LT(line_angle_degrees(same[i], flipped[i]), 1e-3);
}

TEST(SmoothField, VectorModeEqualsLineModeWhereConstraintsAreConsistentlyOriented) {
  // a curved field: constraints rotate with the position, so the interpolation is not trivial
  const Soup soup = plane(50);
  Field_case c;
  for (const auto& p : soup.points) {
    const double angle = 0.6 * p.y();
    const bool band = std::abs(p.x()) > 0.7 || std::abs(p.y()) > 0.7;
    c.directions.push_back(Vector3d(std::cos(angle), std::sin(angle), 0));
    c.betas.push_back(band ? 1. : 0.);
  }
  const auto line = solve<Surface_mesh>(soup, c);
  const auto vector = solve<Surface_mesh>(
      soup, c, nullptr, prominent::parameters::field_representation(prominent::Field_representation::vector));
  double worst = 0;
  for (std::size_t i = 0; i < line.size(); ++i)
    worst = std::max(worst, line_angle_degrees(line[i], vector[i]));
  // both interpolate the same turning field (0.6 rad across the domain); harmonic interpolation of
  // e^{i phi} and of e^{2i phi} differ at second order in the turn: measured 0.91 degrees at most
  EXPECT_LT(worst, 1.5);
  // and the interior follows the constraints' rotation
  for (std::size_t i = 0; i < line.size(); ++i) {
    const double angle = 0.6 * soup.points[i].y();
    EXPECT_LT(line_angle_degrees(line[i], Vector3d(std::cos(angle), std::sin(angle), 0)), 3.);
  }
}

TEST(SmoothField, VectorModeOrientsFlippedConstraints) {
  const Soup soup = plane();
  const auto field = solve<Surface_mesh>(
      soup, two_bands(soup, true), nullptr,
      prominent::parameters::field_representation(prominent::Field_representation::vector));
  for (const auto& s : field) EXPECT_LT(line_angle_degrees(s, Vector3d::UnitX()), 1e-3);
}

TEST(SmoothField, DirectAndIterativeSolversAgree) {
  const Soup soup = plane(30);
  Field_case c;
  for (const auto& p : soup.points) {
    c.directions.push_back(Vector3d(std::cos(3 * p.x() * p.y()), std::sin(3 * p.x() * p.y()), 0));
    c.betas.push_back(std::abs(p.x() + 0.3 * p.y()) < 0.1 ? 1. : 0.);
  }
  const auto iterative = solve<Surface_mesh>(soup, c);
  const auto direct = solve<Surface_mesh>(
      soup, c, nullptr, prominent::parameters::field_solver(prominent::Field_solver::direct));
  for (std::size_t i = 0; i < iterative.size(); ++i)
    EXPECT_LT(line_angle_degrees(iterative[i], direct[i]), 1e-2);
}

TEST(SmoothField, IsTangentAndUnitOnASphere) {
  const Soup soup = prominent::test::make_sphere(3., 3);
  Field_case c;
  for (const auto& p : soup.points) {
    const Vector3d east = Vector3d::UnitZ().cross(p).normalized();  // along the parallels
    c.directions.push_back(east);
    c.betas.push_back(std::abs(p.z()) < 0.5 ? 1. : 0.);
  }
  prominent::Smooth_field_result result;
  const auto field = solve<Surface_mesh>(soup, c, &result);
  EXPECT_TRUE(result.is_solved);
  for (std::size_t i = 0; i < field.size(); ++i) {
    const Vector3d n = soup.points[i].normalized();
    EXPECT_NEAR(field[i].norm(), 1., 1e-12);
    EXPECT_LT(std::abs(field[i].dot(n)), 0.05);  // tangent to the mesh normal, close to the sphere's
  }
}

TEST(SmoothField, ComponentWithoutConstraintsKeepsItsDirectionsAndIsCounted) {
  Soup soup = plane(10);
  Soup other = plane(10);
  const std::size_t offset = soup.points.size();
  for (auto& p : other.points) soup.points.push_back(p + Vector3d(5, 0, 0));
  for (auto t : other.triangles) soup.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  Field_case c;
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    c.directions.push_back(i < offset ? Vector3d(1, 0, 0) : Vector3d(0, 1, 0));
    c.betas.push_back(i < offset && soup.points[i].x() < -0.5 ? 1. : 0.);
  }
  prominent::Smooth_field_result result;
  const auto field = solve<Surface_mesh>(soup, c, &result);
  EXPECT_TRUE(result.is_solved);
  EXPECT_EQ(result.number_of_unconstrained_components, 1u);
  for (std::size_t i = offset; i < field.size(); ++i)
    EXPECT_LT(line_angle_degrees(field[i], Vector3d::UnitY()), 1e-3);
}

TEST(SmoothField, SoftConstraintsStayCloseToTheirDirections) {
  const Soup soup = plane();
  Field_case c = two_bands(soup, false);
  for (std::size_t i = 0; i < soup.points.size(); ++i)
    if (c.betas[i] > 0 && soup.points[i].y() > 0.5)
      c.directions[i] = Vector3d(1, 0.2, 0);  // a slight conflict
  const auto field = solve<Surface_mesh>(soup, c, nullptr, prominent::parameters::constraint_weight(10.));
  for (std::size_t i = 0; i < field.size(); ++i)
    if (c.betas[i] > 0) {
      EXPECT_LT(line_angle_degrees(field[i], c.directions[i]), 12.);
    }
}

}  // namespace
