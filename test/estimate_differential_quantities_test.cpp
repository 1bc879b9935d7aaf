// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/estimate_differential_quantities.h>

#include "support/test_meshes.h"

#include <CGAL/Eigen_svd.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface_mesh = CGAL::Surface_mesh<Epick::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<Epick>;
using Dq = prominent::Differential_quantities<Epick>;
using Eigen::Vector3d;
using prominent::test::Soup;

Vector3d to_eigen(const Epick::Vector_3& v) {
  return {v.x(), v.y(), v.z()};
}

/// runs the estimation on a mesh of type Mesh built from `soup`; returns the results in point order.
template <typename Mesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Dq> estimate(const Soup& soup, const NamedParameters& np = CGAL::parameters::default_values(),
                         prominent::Differential_quantities_result* result = nullptr) {
  const Mesh mesh = prominent::test::build_mesh<Mesh>(soup);
  auto map = get(CGAL::dynamic_vertex_property_t<Dq>(), mesh);
  const auto r = prominent::estimate_differential_quantities(mesh, map, np);
  if (result) *result = r;
  std::vector<Dq> out;
  for (auto v : vertices(mesh)) out.push_back(get(map, v));
  return out;
}

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

/// angle in degrees between two lines (directions up to sign).
double line_angle(const Vector3d& a, const Vector3d& b) {
  return std::acos(std::min(1., std::abs(a.normalized().dot(b.normalized())))) * 180. / M_PI;
}

// Convex-positive curvature of a height field z = f(x, y) with the upward normal: minus the eigenvalues
// of the shape operator I^-1 II, directions lifted to 3-D, ordered by magnitude.
struct Exact_curvature {
  double k1, k2;
  Vector3d t1;
};
Exact_curvature height_field_curvature(double fx, double fy, double fxx, double fxy, double fyy) {
  const double w = std::sqrt(1 + fx * fx + fy * fy);
  Eigen::Matrix2d first, second;
  first << 1 + fx * fx, fx * fy, fx * fy, 1 + fy * fy;
  second << fxx / w, fxy / w, fxy / w, fyy / w;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(second, first);
  Eigen::Vector2d k = -solver.eigenvalues();
  int i1 = std::abs(k(0)) >= std::abs(k(1)) ? 0 : 1;
  const Eigen::Vector2d d = solver.eigenvectors().col(i1);
  return {k(i1), k(1 - i1), Vector3d(d(0), d(1), fx * d(0) + fy * d(1)).normalized()};
}

/// indices of patch points whose parameters lie in the central `fraction` of the domain.
std::vector<std::size_t> central_points(const Soup& soup, double fraction) {
  Eigen::Vector2d lo = soup.parameters[0], hi = soup.parameters[0];
  for (const auto& p : soup.parameters) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector2d center = (lo + hi) / 2, half = (hi - lo) * fraction / 2;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < soup.parameters.size(); ++i)
    if (((soup.parameters[i] - center).cwiseAbs() - half).maxCoeff() <= 0) out.push_back(i);
  return out;
}

template <typename Mesh>
class DifferentialQuantitiesTyped : public ::testing::Test {};
using Mesh_models = ::testing::Types<Surface_mesh, Polyhedron>;
TYPED_TEST_SUITE(DifferentialQuantitiesTyped, Mesh_models);

// On a sphere the 3rd-degree jet over the 2-ring has an O(h^2) bias from the quartic term of the
// sphere's height function: worst 0.71 % at 2562 vertices (level 4), the same for every radius.
constexpr double sphere_relative_tolerance = 8e-3;

TYPED_TEST(DifferentialQuantitiesTyped, SphereCurvatureIsInverseRadiusAndNormalsPointOut) {
  for (double radius : {0.5, 5., 500.}) {
    const Soup soup = prominent::test::make_sphere(radius, 4);
    prominent::Differential_quantities_result result;
    const auto dq = estimate<TypeParam>(soup, CGAL::parameters::default_values(), &result);
    EXPECT_EQ(result.number_of_fallbacks, 0u);
    for (std::size_t i = 0; i < dq.size(); ++i) {
      EXPECT_NEAR(dq[i].k1 * radius, 1., sphere_relative_tolerance) << "radius " << radius;
      EXPECT_NEAR(dq[i].k2 * radius, 1., sphere_relative_tolerance) << "radius " << radius;
      EXPECT_GT(to_eigen(dq[i].normal).dot(soup.points[i].normalized()), 0.9999);
    }
  }
}

TEST(DifferentialQuantities, SphereErrorShrinksFourfoldPerSubdivision) {
  auto worst_error = [](int level) {
    double worst = 0;
    for (const Dq& q : estimate<Surface_mesh>(prominent::test::make_sphere(1., level)))
      worst = std::max({worst, std::abs(q.k1 - 1), std::abs(q.k2 - 1)});
    return worst;
  };
  const double coarse = worst_error(4), fine = worst_error(5);
  EXPECT_LT(fine, 0.3 * coarse);
  EXPECT_LT(fine, 2e-3);
}

TYPED_TEST(DifferentialQuantitiesTyped, FrameIsRightHandedOrthonormalAndOrderedByMagnitude) {
  const Soup soup = prominent::test::make_patch(
      [](double u, double v) { return Vector3d(u, v, 0.3 * u * u - 0.2 * v * v + 0.1 * u * v * v); }, -1, 1,
      -1, 1, 30);
  for (const Dq& q : estimate<TypeParam>(soup)) {
    const Vector3d n = to_eigen(q.normal), t1 = to_eigen(q.t1), t2 = to_eigen(q.t2);
    EXPECT_NEAR(n.norm(), 1., 1e-12);
    EXPECT_NEAR(t1.norm(), 1., 1e-12);
    EXPECT_NEAR(n.dot(t1), 0., 1e-12);
    EXPECT_LT((n.cross(t1) - t2).norm(), 1e-12);
    EXPECT_GE(std::abs(q.k1), std::abs(q.k2));
  }
}

TYPED_TEST(DifferentialQuantitiesTyped, ConvexBulgeIsPositiveAndSaddleHasBothSigns) {
  // z = -(2x^2 + y^2)/2 with the upward normal bulges towards the normal side: convex, both positive.
  const Soup cap = prominent::test::make_patch(
      [](double u, double v) { return Vector3d(u, v, -(2 * u * u + v * v) / 2); }, -0.5, 0.5, -0.5, 0.5, 40);
  const Soup saddle = prominent::test::make_patch([](double u, double v) { return Vector3d(u, v, u * v); },
                                                  -0.5, 0.5, -0.5, 0.5, 40);
  const auto dq_cap = estimate<TypeParam>(cap);
  const auto dq_saddle = estimate<TypeParam>(saddle);
  for (std::size_t i : central_points(cap, 0.6)) {
    EXPECT_GT(dq_cap[i].k1, 0.);
    EXPECT_GT(dq_cap[i].k2, 0.);
    EXPECT_LT(dq_saddle[i].k1 * dq_saddle[i].k2, 0.);
  }
}

/// median relative errors of k1, k2 and median angle error of t1 against `exact` on the central points.
struct Patch_errors {
  double k1, k2, t1_degrees;
};
template <typename Mesh>
Patch_errors patch_errors(const std::function<Vector3d(double, double)>& surface,
                          const std::function<Exact_curvature(double, double)>& exact, double extent, int n) {
  const Soup soup = prominent::test::make_patch(surface, -extent, extent, -extent, extent, n);
  const auto dq = estimate<Mesh>(soup);
  std::vector<double> e1, e2, angle;
  for (std::size_t i : central_points(soup, 0.6)) {
    const auto& uv = soup.parameters[i];
    const Exact_curvature c = exact(uv.x(), uv.y());
    const double scale = std::max(std::abs(c.k1), 1e-12);
    e1.push_back(std::abs(dq[i].k1 - c.k1) / scale);
    e2.push_back(std::abs(dq[i].k2 - c.k2) / scale);
    if (std::abs(std::abs(c.k1) - std::abs(c.k2)) > 0.1 * scale)
      angle.push_back(line_angle(to_eigen(dq[i].t1), c.t1));
  }
  return {median(e1), median(e2), angle.empty() ? 0. : median(angle)};
}

TEST(DifferentialQuantities, HeightFieldsMatchAnalyticCurvatureAndConvergeUnderRefinement) {
  struct Case {
    const char* name;
    std::function<Vector3d(double, double)> surface;
    std::function<Exact_curvature(double, double)> exact;
    double tolerance;  // median relative error at the finer resolution
  };
  const std::vector<Case> cases = {
      {"saddle z=xy", [](double x, double y) { return Vector3d(x, y, x * y); },
       [](double x, double y) { return height_field_curvature(y, x, 0, 1, 0); }, 2e-3},
      {"paraboloid z=-(x^2+3y^2)/2",
       [](double x, double y) { return Vector3d(x, y, -(x * x + 3 * y * y) / 2); },
       [](double x, double y) { return height_field_curvature(-x, -3 * y, -1, 0, -3); }, 5e-3},
  };
  for (const Case& c : cases) {
    const Patch_errors coarse = patch_errors<Surface_mesh>(c.surface, c.exact, 0.5, 24);
    const Patch_errors fine = patch_errors<Surface_mesh>(c.surface, c.exact, 0.5, 48);
    EXPECT_LT(fine.k1, c.tolerance) << c.name;
    EXPECT_LT(fine.k2, c.tolerance) << c.name;
    EXPECT_LT(fine.t1_degrees, 1.) << c.name;
    EXPECT_LT(fine.k1, 0.7 * coarse.k1) << c.name << ": error must shrink under refinement";
  }
}

TEST(DifferentialQuantities, CylinderHasOnePrincipalCurvatureAcrossTheAxis) {
  const double radius = 2.;
  for (int n : {24, 48}) {
    const Soup soup = prominent::test::make_patch(
        [&](double u, double v) {
          return Vector3d(radius * std::sin(u / radius), v, radius * std::cos(u / radius));
        },
        -1, 1, -1, 1, n);
    const auto dq = estimate<Surface_mesh>(soup);
    std::vector<double> e1, e2, axis_angle;
    for (std::size_t i : central_points(soup, 0.6)) {
      e1.push_back(std::abs(dq[i].k1 * radius - 1));
      e2.push_back(std::abs(dq[i].k2 * radius));
      axis_angle.push_back(90. - line_angle(to_eigen(dq[i].t1), Vector3d::UnitY()));
    }
    const double tolerance = n == 24 ? 4e-3 : 1e-3;
    EXPECT_LT(median(e1), tolerance) << n;
    EXPECT_LT(median(e2), tolerance) << n;
    EXPECT_LT(median(axis_angle), 0.5) << n;
  }
}

TEST(DifferentialQuantities, TorusCurvaturesFollowTubeAndRing) {
  const double big = 3., small = 1.;
  const Soup soup = prominent::test::make_patch(
      [&](double u, double v) {
        return Vector3d((big + small * std::cos(v)) * std::cos(u), (big + small * std::cos(v)) * std::sin(u),
                        small * std::sin(v));
      },
      -0.8, 0.8, -1.5, 1.5, 60);
  const auto dq = estimate<Surface_mesh>(soup);
  std::vector<double> e1, e2;
  for (std::size_t i : central_points(soup, 0.6)) {
    const double v = soup.parameters[i].y();
    e1.push_back(std::abs(dq[i].k1 - 1 / small) * small);
    e2.push_back(std::abs(dq[i].k2 - std::cos(v) / (big + small * std::cos(v))) * small);
  }
  EXPECT_LT(median(e1), 5e-3);
  EXPECT_LT(median(e2), 5e-3);
}

/// a noisy bumpy patch: stresses the fit without an exact answer.
Soup bumpy_patch(int n = 40) {
  return prominent::test::make_patch(
      [](double u, double v) {
        return Vector3d(u, v, 0.2 * std::sin(3 * u) * std::cos(2 * v) + 0.01 * std::sin(41 * u + 17 * v));
      },
      -1, 1, -1, 1, n, 0.3);
}

TEST(DifferentialQuantities, IsInvariantUnderRotationAndScaling) {
  const Soup soup = bumpy_patch();
  const auto reference = estimate<Surface_mesh>(soup);
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Soup rotated = soup;
  for (auto& p : rotated.points) p = rotation * p + Vector3d(10, -4, 2);
  const auto turned = estimate<Surface_mesh>(rotated);
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const double scale = 1 + std::abs(reference[i].k1);
    EXPECT_NEAR(turned[i].k1, reference[i].k1, 1e-7 * scale);
    EXPECT_NEAR(turned[i].k2, reference[i].k2, 1e-7 * scale);
    EXPECT_LT((to_eigen(turned[i].normal) - rotation * to_eigen(reference[i].normal)).norm(), 1e-7);
  }
  for (double factor : {1e-3, 1e3}) {
    Soup scaled = soup;
    for (auto& p : scaled.points) p *= factor;
    const auto result = estimate<Surface_mesh>(scaled);
    for (std::size_t i = 0; i < soup.points.size(); ++i) {
      const double scale = 1 + std::abs(reference[i].k1);
      EXPECT_NEAR(result[i].k1 * factor, reference[i].k1, 1e-7 * scale) << factor;
      EXPECT_NEAR(result[i].k2 * factor, reference[i].k2, 1e-7 * scale) << factor;
      EXPECT_NEAR(result[i].b[0] * factor * factor, reference[i].b[0],
                  1e-6 * (1 + std::abs(reference[i].b[0])));
    }
  }
}

TEST(DifferentialQuantities, ThirdOrderCoefficientsFollowTheStatedConvention) {
  // z = -(2x^2 + y^2)/2 - (0.3x^3 + 3*0.2x^2y + 3*0.1xy^2 + 0.4y^3)/6 at the origin, normal +z:
  // k1 = 2 along x, k2 = 1, b = (0.3, 0.2, 0.1, 0.4) up to the sign of t1 (x -> -x, y -> -y flips b).
  const Soup soup = prominent::test::make_patch(
      [](double x, double y) {
        return Vector3d(x, y,
                        -(2 * x * x + y * y) / 2 -
                            (0.3 * x * x * x + 0.6 * x * x * y + 0.3 * x * y * y + 0.4 * y * y * y) / 6);
      },
      -0.05, 0.05, -0.05, 0.05, 20, 0.);
  const auto dq = estimate<Surface_mesh>(soup);
  const Dq& q = dq[10 * 21 + 10];  // the grid centre, at the origin
  EXPECT_NEAR(q.k1, 2., 1e-3);
  EXPECT_NEAR(q.k2, 1., 1e-3);
  const double sign = to_eigen(q.t1).x() > 0 ? 1. : -1.;
  const std::array<double, 4> expected = {0.3, 0.2, 0.1, 0.4};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(sign * q.b[k], expected[k], 2e-2) << "b" << k;
}

TEST(DifferentialQuantities, ResultsAreBitIdenticalForAnyThreadCount) {
  const Soup soup = bumpy_patch(120);
  const auto one = estimate<Surface_mesh>(soup, prominent::parameters::number_of_threads(1));
  const auto two = estimate<Surface_mesh>(soup, prominent::parameters::number_of_threads(2));
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(std::memcmp(&one[i].k1, &two[i].k1, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&one[i].k2, &two[i].k2, sizeof(double)), 0);
    EXPECT_TRUE(one[i].t1 == two[i].t1 && one[i].normal == two[i].normal);
  }
}

TEST(DifferentialQuantities, FastTraitsAgreeWithCgalSvd) {
  const Soup soup = bumpy_patch(60);
  const auto fast = estimate<Surface_mesh>(soup);
  const auto reference = estimate<Surface_mesh>(soup, prominent::parameters::svd_traits(CGAL::Eigen_svd()));
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const double scale = std::max(std::abs(reference[i].k1), 1e-3);
    EXPECT_NEAR(fast[i].k1, reference[i].k1, 1e-8 * scale);
    EXPECT_NEAR(fast[i].k2, reference[i].k2, 1e-8 * scale);
  }
}

TEST(DifferentialQuantities, RadiusNeighbourhoodInEdgeLengths) {
  const Soup soup = prominent::test::make_sphere(2., 4);
  prominent::Differential_quantities_result result;
  const auto dq = estimate<Surface_mesh>(
      soup, prominent::parameters::neighborhood_radius(prominent::edge_lengths(2.5)), &result);
  EXPECT_NEAR(result.neighborhood_radius, 2.5 * result.median_edge_length, 1e-12);
  // a 2.5 l ball holds more than the 2-ring, so the quartic bias is larger: measured 0.9 %
  for (const Dq& q : dq) EXPECT_NEAR(q.k1 * 2., 1., 1.2e-2);
}

TEST(DifferentialQuantities, TooFewNeighboursFallBackAndAreCounted) {
  Soup soup;  // a lone quad: four vertices cannot carry a degree-3 jet even after widening
  soup.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  soup.triangles = {{0, 1, 2}, {0, 2, 3}};
  prominent::Differential_quantities_result result;
  const auto dq = estimate<Surface_mesh>(soup, CGAL::parameters::default_values(), &result);
  EXPECT_EQ(result.number_of_fallbacks, 4u);
  for (const Dq& q : dq) {
    EXPECT_TRUE(q.is_fallback);
    EXPECT_EQ(q.k1, 0.);
    EXPECT_NEAR(to_eigen(q.normal).z(), 1., 1e-12);
  }
}

TEST(DifferentialQuantities, BoundaryVerticesWidenTheirNeighbourhood) {
  const Soup soup = bumpy_patch(10);
  prominent::Differential_quantities_result result;
  estimate<Surface_mesh>(soup, prominent::parameters::neighborhood_rings(1).jet_degree(3), &result);
  EXPECT_GT(result.number_of_widened, 0u);
  EXPECT_EQ(result.number_of_fallbacks, 0u);
}

TEST(DifferentialQuantities, RunsWithExactConstructionsKernel) {
  using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
  using Exact_mesh = CGAL::Surface_mesh<Epeck::Point_3>;
  const Exact_mesh mesh = prominent::test::build_mesh<Exact_mesh>(prominent::test::make_sphere(1., 3));
  auto map = get(CGAL::dynamic_vertex_property_t<prominent::Differential_quantities<Epeck>>(), mesh);
  const auto result = prominent::estimate_differential_quantities(mesh, map);
  EXPECT_EQ(result.number_of_fallbacks, 0u);
  for (auto v : vertices(mesh)) EXPECT_NEAR(CGAL::to_double(get(map, v).k1), 1., 0.04);  // level 3: 2.2 %
}

}  // namespace
