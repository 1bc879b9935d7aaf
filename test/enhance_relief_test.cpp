// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Tests of enhance_relief.h: the whole enhancement, and each of its steps alone (the bilateral filter with
// `flow_iterations(0)`, the inverse-curvature flow with `bilateral_iterations(0)`).
#include <prominent/enhance_relief.h>
#include <prominent/internal/mesh_scale.h>

#include "core/checked_moves.h"
#include "core/planar_regions.h"
#include "support/test_meshes.h"

#include <synthetic/synthetic_relief.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <utility>

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Epick::Point_3;
using Vector_3 = Epick::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Vertex = Mesh::Vertex_index;
using Eigen::Vector3d;
namespace np = prominent::parameters;

constexpr double degrees_per_radian = 180 / M_PI;

Vector3d to_eigen(const Point& p) {
  return {p.x(), p.y(), p.z()};
}

Mesh relief_mesh(const prominent::synthetic::Relief& relief, const std::vector<Vector3d>& positions) {
  Mesh mesh;
  for (const auto& p : positions) mesh.add_vertex(Point(p.x(), p.y(), p.z()));
  for (const auto& t : relief.triangles) mesh.add_face(Vertex(t[0]), Vertex(t[1]), Vertex(t[2]));
  return mesh;
}

template <typename PointOf>
Vector3d face_normal(const Mesh& mesh, Mesh::Face_index f, PointOf point_of) {
  auto h = mesh.halfedge(f);
  const Vector3d a = point_of(mesh.source(h)), b = point_of(mesh.target(h)),
                 c = point_of(mesh.target(mesh.next(h)));
  return (b - a).cross(c - a).normalized();
}

/// mean angle (degrees) between the face normals of `mesh` and those of the same faces at `clean`.
double mean_normal_error(const Mesh& mesh, const std::vector<Vector3d>& clean) {
  double sum = 0;
  for (auto f : mesh.faces()) {
    const Vector3d n = face_normal(mesh, f, [&](Vertex v) { return to_eigen(mesh.point(v)); });
    const Vector3d m = face_normal(mesh, f, [&](Vertex v) { return clean[std::size_t(v)]; });
    sum += std::acos(std::clamp(n.dot(m), -1., 1.)) * degrees_per_radian;
  }
  return sum / double(mesh.number_of_faces());
}

/// faces of `mesh` whose normal points away (negative dot product) from the same face at `reference`.
std::size_t count_flipped(const Mesh& mesh, const std::vector<Vector3d>& reference) {
  std::size_t flipped = 0;
  for (auto f : mesh.faces()) {
    const Vector3d n = face_normal(mesh, f, [&](Vertex v) { return to_eigen(mesh.point(v)); });
    const Vector3d m = face_normal(mesh, f, [&](Vertex v) { return reference[std::size_t(v)]; });
    if (!(n.dot(m) > 0)) ++flipped;
  }
  return flipped;
}

std::vector<Vector3d> positions(const Mesh& mesh) {
  std::vector<Vector3d> out;
  for (Vertex v : mesh.vertices()) out.push_back(to_eigen(mesh.point(v)));
  return out;
}

/// a jittered, irregular grid of the height field z = height(x) over [-1, 1]^2, n x n cells.
Mesh height_field(const std::function<double(double, double)>& height, int n, unsigned seed = 7) {
  return prominent::test::build_mesh<Mesh>(prominent::test::make_patch(
      [&](double u, double v) { return Vector3d(u, v, height(u, v)); }, -1, 1, -1, 1, n, 0.2, seed));
}

/// `height_field(height, n)` with Gaussian noise of `noise` grid spacings along z.
Mesh noisy_height_field(const std::function<double(double, double)>& height, int n, double noise,
                        unsigned seed) {
  Mesh mesh = height_field(height, n);
  std::mt19937 random(seed);
  std::normal_distribution<double> deviate(0, noise * 2.0 / n);
  for (Vertex v : mesh.vertices()) {
    const Point p = mesh.point(v);
    mesh.point(v) = Point(p.x(), p.y(), p.z() + deviate(random));
  }
  return mesh;
}

/// a vertex map returning the same value (a vector, a number) for every vertex.
template <class Value>
struct Constant_map {
  using key_type = Vertex;
  using value_type = Value;
  using reference = Value;
  using category = boost::readable_property_map_tag;
  Value value;
  friend Value get(const Constant_map& map, Vertex) { return map.value; }
};
using Constant_vector_map = Constant_map<Vector_3>;
using Constant_scalar_map = Constant_map<double>;

TEST(EnhanceRelief, KeepsAPlanePlanar) {
  // a tilted plane, irregularly triangulated: every step must leave it a plane (the signed heights of
  // the filter and the curvature of the flow are zero up to rounding)
  const Vector3d normal = Vector3d(0.3, -0.2, 1).normalized();
  Mesh mesh = height_field([](double x, double y) { return -0.3 * x + 0.2 * y; }, 40);
  // (a clean plane: the automatic filters would not run, so their iterations are given)
  Mesh normal_filtered = mesh;
  const prominent::Enhancement_result result =
      prominent::enhance_relief(mesh, np::filter_kind(prominent::Bilateral_filter_kind::prominent)
                                          .bilateral_iterations(4)
                                          .flow_iterations(prominent::default_flow_iterations));
  EXPECT_TRUE(result.field.is_solved);
  EXPECT_EQ(result.bilateral.iterations, 4);
  for (Vertex v : mesh.vertices()) EXPECT_NEAR(to_eigen(mesh.point(v)).dot(normal), 0., 1e-12);
  EXPECT_EQ(prominent::enhance_relief(normal_filtered, np::normal_iterations(4)).bilateral.iterations, 4);
  for (Vertex v : normal_filtered.vertices())
    EXPECT_NEAR(to_eigen(normal_filtered.point(v)).dot(normal), 0., 1e-12);
}

TEST(EnhanceRelief, AutomaticFilterLeavesACleanScanUnfilteredAndFiltersANoisyOne) {
  // the default `bilateral_iterations` is automatic: no filter below 0.05 l of estimated noise, 4 above
  // (the prominent filter, then the flow)
  const auto prominent_then_flow = np::filter_kind(prominent::Bilateral_filter_kind::prominent)
                                       .flow_iterations(prominent::default_flow_iterations);
  for (const double noise : {0.0, 0.2}) {
    SCOPED_TRACE(noise);
    const auto relief =
        prominent::synthetic::generate_preset_relief("plane_rosette_letters", 6000, noise, false, 3);
    Mesh mesh = relief_mesh(relief, relief.input_positions);
    const auto flow_only = [&] {
      Mesh copy = mesh;
      prominent::enhance_relief(copy, prominent_then_flow.bilateral_iterations(0));
      return copy;
    }();
    const prominent::Enhancement_result result = prominent::enhance_relief(mesh, prominent_then_flow);
    EXPECT_GT(result.scan.number_of_samples, 0u);
    if (noise == 0) {
      EXPECT_LT(result.scan.noise, prominent::Noise_adapted_scales::quiet_noise);
      EXPECT_EQ(result.bilateral.iterations, 0);
      // the flow alone: the same result as with the filter switched off by hand
      for (Vertex v : mesh.vertices()) EXPECT_EQ(mesh.point(v), flow_only.point(v));
    } else {
      EXPECT_GT(result.scan.noise, 0.1);
      EXPECT_EQ(result.bilateral.iterations, prominent::automatic_bilateral_iterations);
      std::size_t different = 0;
      for (Vertex v : mesh.vertices()) different += mesh.point(v) != flow_only.point(v);
      EXPECT_GT(different, mesh.number_of_vertices() / 2);
    }
  }
}

TEST(EnhanceRelief, TangentialRelaxationEvensOutTheSamplingInTheSurface) {
  // the relaxation alone (no filter, no flow): on a jittered grid of a tilted plane every vertex stays in
  // the plane and the edge lengths even out; on a sphere cap the vertices stay on the surface to second
  // order (a tangent-plane move of d leaves it by about kappa d^2 / 2)
  const auto spread = [](const Mesh& mesh) {  // coefficient of variation of the edge lengths
    double sum = 0, squares = 0;
    for (auto e : mesh.edges()) {
      const double length =
          std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
      sum += length, squares += length * length;
    }
    const double count = double(mesh.number_of_edges()), mean = sum / count;
    return std::sqrt(squares / count - mean * mean) / mean;
  };
  const auto relax = [](Mesh& mesh, int iterations) {
    return prominent::enhance_relief(
        mesh, np::tangential_iterations(iterations).bilateral_iterations(0).flow_iterations(0));
  };
  const Vector3d normal = Vector3d(0.3, -0.2, 1).normalized();
  Mesh plane = height_field([](double x, double y) { return -0.3 * x + 0.2 * y; }, 30);
  const double before = spread(plane);
  EXPECT_EQ(relax(plane, 3).tangential_iterations, 3);
  for (Vertex v : plane.vertices()) EXPECT_NEAR(to_eigen(plane.point(v)).dot(normal), 0., 1e-12);
  EXPECT_LT(spread(plane), 0.8 * before) << before << " -> " << spread(plane);

  const double radius = 2;
  const auto sphere = [&](double x, double y) { return std::sqrt(radius * radius - x * x - y * y); };
  Mesh cap = height_field(sphere, 30);
  const double l = prominent::internal::median_edge_length(cap, cap.points());
  relax(cap, 3);
  for (Vertex v : cap.vertices()) EXPECT_NEAR(to_eigen(cap.point(v)).norm(), radius, 0.02 * l);
}

TEST(EnhanceRelief, TangentialRelaxationMovesFeatureVerticesAlongTheFeatureOnly) {
  // a roof crease along y: with the prominent direction across it (x) and the feature weight 1, the
  // relaxation moves no vertex across the crease (its x is kept exactly) and still evens the sampling
  // along it; with the weight 0 it moves vertices across as well
  const auto roof = [](double x, double) { return -std::abs(x); };
  const auto relax = [&](double beta) {
    Mesh mesh = height_field(roof, 30);
    prominent::enhance_relief(mesh, np::prominent_direction_map(Constant_vector_map{Vector_3(1, 0, 0)})
                                        .beta_map(Constant_scalar_map{beta})
                                        .tangential_iterations(3)
                                        .bilateral_iterations(0)
                                        .flow_iterations(0));
    return mesh;
  };
  const Mesh input = height_field(roof, 30), along = relax(1), free = relax(0);
  double largest_along = 0, largest_across = 0, largest_free = 0;
  for (Vertex v : input.vertices()) {
    const Vector3d p = to_eigen(input.point(v)), a = to_eigen(along.point(v)), f = to_eigen(free.point(v));
    largest_across = std::max(largest_across, std::abs(a.x() - p.x()));
    largest_along = std::max(largest_along, std::abs(a.y() - p.y()));
    largest_free = std::max(largest_free, std::abs(f.x() - p.x()));
  }
  const double l = prominent::internal::median_edge_length(input, input.points());
  EXPECT_EQ(largest_across, 0.);
  EXPECT_GT(largest_along, 0.05 * l);
  EXPECT_GT(largest_free, 0.05 * l);
}

TEST(EnhanceRelief, TangentialRelaxationRunsWithTheAutomaticFilterOnly) {
  const auto relief =
      prominent::synthetic::generate_preset_relief("plane_rosette_letters", 6000, 0.2, false, 3);
  Mesh mesh = relief_mesh(relief, relief.input_positions);
  Mesh flow_only = mesh;
  EXPECT_EQ(prominent::enhance_relief(mesh).tangential_iterations,
            prominent::automatic_tangential_iterations);
  // the flow alone (step 1 off) is not relaxed
  EXPECT_EQ(prominent::enhance_relief(flow_only, np::bilateral_iterations(0)).tangential_iterations, 0);
}

TEST(EnhanceRelief, NoisyReliefGetsLowerNormalErrorThanInputAndFleishman) {
  for (const char* family : {"plane_rosette_letters", "sphere_meander_rings"}) {
    const auto relief = prominent::synthetic::generate_preset_relief(family, 15000, 0.3, false, 2);
    const Mesh input = relief_mesh(relief, relief.input_positions);
    Mesh prominent_filtered = input, fleishman = input, enhanced = input;
    // the same sigma_c and iterations for both
    prominent::enhance_relief(prominent_filtered, np::filter_kind(prominent::Bilateral_filter_kind::prominent)
                                                      .filter_scale(prominent::edge_lengths(1.5))
                                                      .bilateral_iterations(3)
                                                      .flow_iterations(0));
    prominent::enhance_relief(fleishman, np::filter_kind(prominent::Bilateral_filter_kind::fleishman)
                                             .filter_scale(prominent::edge_lengths(1.5))
                                             .bilateral_iterations(3)
                                             .flow_iterations(0));
    Mesh defaults = input;
    prominent::enhance_relief(enhanced, np::filter_kind(prominent::Bilateral_filter_kind::prominent)
                                            .flow_iterations(prominent::default_flow_iterations));
    prominent::enhance_relief(defaults);
    const double input_error = mean_normal_error(input, relief.clean_positions);
    const double prominent_error = mean_normal_error(prominent_filtered, relief.clean_positions);
    const double fleishman_error = mean_normal_error(fleishman, relief.clean_positions);
    const double enhanced_error = mean_normal_error(enhanced, relief.clean_positions);
    const double defaults_error = mean_normal_error(defaults, relief.clean_positions);
    SCOPED_TRACE(family);
    EXPECT_LT(prominent_error, 0.6 * input_error);
    EXPECT_LT(prominent_error, fleishman_error);
    EXPECT_LT(enhanced_error, 0.6 * input_error);
    EXPECT_LT(enhanced_error, fleishman_error);
    // the default (the guided normal filter) on the plane; on the sphere it trails this Fleishman filter
    // (7.75 against 7.55 degrees): benchmark/RESULTS-enhance.md, "The default first stage"
    EXPECT_LT(defaults_error, 0.6 * input_error);
    if (std::string(family) == "plane_rosette_letters") {
      EXPECT_LT(defaults_error, fleishman_error);
    }
    std::printf("%s: defaults %.2f, fleishman %.2f, prominent + flow %.2f\n", family, defaults_error,
                fleishman_error, enhanced_error);
  }
}

TEST(NormalFilter, OutliersDoNotEndTheFilterEarly) {
  // the discrepancy principle on a noisy plane (0.3 l) with and without 0.3 % of the vertices 3 l off it:
  // the winsorised distance lets the filter run about as long with the outliers (a plain root mean square
  // counts each outlier, moved ~3 l by the filter, as 100 vertices moved 0.3 l, and stops early)
  const auto run = [](bool has_outliers) {
    Mesh mesh = height_field([](double, double) { return 0.; }, 60);
    const double l = prominent::internal::median_edge_length(mesh, mesh.points());
    std::mt19937 random(5);
    std::normal_distribution<double> noise(0, 0.3 * l);
    std::uniform_real_distribution<double> uniform(0, 1);
    for (Vertex v : mesh.vertices()) {
      Point p = mesh.point(v);
      const double outlier = has_outliers && uniform(random) < 0.003 ? 3 * l : 0;
      mesh.point(v) = Point(p.x(), p.y(), noise(random) + outlier);
    }
    return prominent::enhance_relief(mesh, np::normal_along_factor(1).number_of_threads(2))
        .bilateral.iterations;
  };
  const int clean = run(false), with_outliers = run(true);
  EXPECT_GE(clean, 3);
  // measured: 18 and 15 iterations; with a plain root mean square the outliers stop it at 4
  EXPECT_GE(with_outliers, 0.7 * clean) << clean << " iterations without the outliers";
}

TEST(NormalFilter, ANarrowRidgeIsGuidedByItsOwnNormals) {
  // a ridge 1.5 edges wide on a plane, noise 0.15 l: no vertex-ring patch lies on one side of it, so the
  // guidance (a patch's mean) would blur it; the faces whose best patch strays far more than the median
  // one compare their own normals, and the ridge comes out closer to the truth. At the fixed range factor
  // of 4: at the factor this ridge's feature scale gives (about 2) both reach about 6 degrees, every face
  // guided slightly better; on the validation set's ridge and valley families the rule still wins there
  // (benchmark/RESULTS-enhance.md, "The range factor from the feature scale")
  const double h = 2.0 / 60;
  const auto ridge = [&](double x, double) { return 1.5 * std::max(0.0, 1.5 * h - std::abs(x)); };
  const Mesh clean = height_field(ridge, 60);
  const std::vector<Vector3d> truth = positions(clean);
  std::mt19937 random(4);
  std::normal_distribution<double> noise(0, 0.15 * h);
  Mesh input = clean;
  for (Vertex v : input.vertices()) {
    const Point p = input.point(v);
    input.point(v) = Point(p.x(), p.y(), p.z() + noise(random));
  }
  const auto ridge_error = [&](double factor) {
    Mesh mesh = input;
    prominent::enhance_relief(
        mesh, np::normal_unguided_spread_factor(factor).normal_range_factor(4).number_of_threads(2));
    double error = 0;
    std::size_t count = 0;
    for (auto f : mesh.faces()) {
      const Vector3d m = face_normal(clean, f, [&](Vertex v) { return truth[std::size_t(v)]; });
      if (std::abs(m.z()) > 0.999) continue;  // the plane
      const Vector3d n = face_normal(mesh, f, [&](Vertex v) { return to_eigen(mesh.point(v)); });
      error += std::acos(std::clamp(n.dot(m), -1., 1.)) * degrees_per_radian, ++count;
    }
    return error / double(count);
  };
  const double guided = ridge_error(0),
               defaults = ridge_error(prominent::Enhance_settings{}.normal_unguided_spread_factor);
  EXPECT_LT(defaults, 0.95 * guided) << guided << " degrees with every face guided";  // 9.04 against 9.95
}

TEST(NormalFilter, DenoisesACreaseAndKeepsItSharp) {
  // a roof: two planes meeting at a right angle along x = 0, with Gaussian noise of 0.25 l along z
  const auto roof = [](double x, double) { return -std::abs(x); };
  const Mesh clean = height_field(roof, 50);
  std::vector<Vector3d> noisy_positions = positions(clean);
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0, 0.25 * 2.0 / 50);
  for (Vector3d& p : noisy_positions) p.z() += noise(random);
  Mesh input = clean;
  for (Vertex v : input.vertices()) {
    const Vector3d& p = noisy_positions[std::size_t(v)];
    input.point(v) = Point(p.x(), p.y(), p.z());
  }
  Mesh filtered = input, fleishman = input;
  const prominent::Enhancement_result result = prominent::enhance_relief(
      filtered,
      np::filter_kind(prominent::Bilateral_filter_kind::normals).normal_along_factor(1).flow_iterations(0));
  prominent::enhance_relief(fleishman,
                            np::filter_kind(prominent::Bilateral_filter_kind::fleishman).flow_iterations(0));
  const std::vector<Vector3d> truth = positions(clean);
  const double input_error = mean_normal_error(input, truth);
  const double filtered_error = mean_normal_error(filtered, truth);
  EXPECT_FALSE(result.is_field_computed);     // isotropic: no field needed
  EXPECT_GT(result.bilateral.iterations, 0);  // chosen by the discrepancy principle
  // the noise along the normals of the 45-degree planes: its z part times cos 45
  EXPECT_NEAR(result.scan.noise * result.median_edge_length, 0.25 * 2.0 / 50 * M_SQRT1_2, 0.001);
  EXPECT_LT(filtered_error, 0.25 * input_error);
  EXPECT_LT(filtered_error, 0.5 * mean_normal_error(fleishman, truth));
  // the faces along the crease keep the normal of their own plane
  double crease_error = 0;
  std::size_t crease_faces = 0;
  for (auto f : filtered.faces()) {
    const Vector3d n = face_normal(filtered, f, [&](Vertex v) { return to_eigen(filtered.point(v)); });
    const Vector3d m = face_normal(clean, f, [&](Vertex v) { return truth[std::size_t(v)]; });
    Vector3d centroid = Vector3d::Zero();
    for (Vertex v : vertices_around_face(filtered.halfedge(f), filtered))
      centroid += truth[std::size_t(v)] / 3;
    if (std::abs(centroid.x()) > 0.1 || std::abs(m.x()) < 0.5) continue;  // near the crease, on one plane
    crease_error += std::acos(std::clamp(n.dot(m), -1., 1.)) * degrees_per_radian;
    ++crease_faces;
  }
  ASSERT_GT(crease_faces, 50u);
  EXPECT_LT(crease_error / double(crease_faces), 0.35 * input_error);
}

TEST(NormalFilter, TheAutomaticRangeSigmaFollowsTheScan) {
  // the same noise (0.25 l along z) on a roof of two planes and on a surface of organic bumps: the
  // guidance normals of neighbouring faces differ more among the bumps, so the automatic range sigma is
  // wider there; it shrinks as the iterations remove the noise; a given sigma is used as given
  const auto noisy = [](const std::function<double(double, double)>& height) {
    return noisy_height_field(height, 50, 0.25, 3);
  };
  const auto roof = [](double x, double) { return -std::abs(x); };
  const auto bumps = [](double x, double y) { return 0.06 * std::sin(9 * x) * std::cos(11 * y); };
  // (without the plane step, which would put the roof's two planes onto their planes whatever the sigma)
  const auto isotropic =
      np::filter_kind(prominent::Bilateral_filter_kind::normals).normal_along_factor(1).plane_flatness(0);
  Mesh roof_auto = noisy(roof), roof_fixed = noisy(roof), bumpy = noisy(bumps);
  const auto on_roof = prominent::enhance_relief(roof_auto, isotropic);
  const auto fixed = prominent::enhance_relief(roof_fixed, isotropic.normal_range_sigma(0.35));
  const auto on_bumps = prominent::enhance_relief(bumpy, isotropic);
  EXPECT_GT(on_bumps.bilateral.first_range_sigma, 2 * on_roof.bilateral.first_range_sigma);  // 0.97, 0.32
  EXPECT_LT(on_roof.bilateral.last_range_sigma, 0.5 * on_roof.bilateral.first_range_sigma);  // 0.026
  EXPECT_EQ(fixed.bilateral.first_range_sigma, 0.35);
  EXPECT_EQ(fixed.bilateral.last_range_sigma, 0.35);
  const std::vector<Vector3d> truth = positions(height_field(roof, 50));
  EXPECT_LT(mean_normal_error(roof_auto, truth), mean_normal_error(roof_fixed, truth));  // 0.90, 0.92
}

TEST(NormalFilter, TheRangeFactorFollowsTheFeatureScale) {
  using F = prominent::Feature_adapted_range_factor;
  EXPECT_EQ(prominent::feature_adapted_range_factor(0), F::wide_factor);  // not measured
  EXPECT_EQ(prominent::feature_adapted_range_factor(1.0), F::narrow_factor);
  EXPECT_EQ(prominent::feature_adapted_range_factor(F::wide_feature_scale + 5), F::wide_factor);
  EXPECT_DOUBLE_EQ(
      prominent::feature_adapted_range_factor(0.5 * (F::narrow_feature_scale + F::wide_feature_scale)),
      0.5 * (F::narrow_factor + F::wide_factor));
  // at 0.3 l of noise: narrow ridges (crest radius 0.3 l) read a small feature scale and get a narrow range
  // weight, which keeps them (the fixed factor of 4 of before averaged them away in the first iterations:
  // 9.45 against 6.70 degrees on the validation set's 20 000-vertex case); broad rounded steps read a large
  // one and keep the wide weight of before
  const auto run = [](const std::string& family, std::size_t vertices, double factor, double& error) {
    const auto relief = prominent::synthetic::generate_relief(
        prominent::synthetic::validation_family(family, vertices, 0.3, 1));
    Mesh mesh = relief_mesh(relief, relief.input_positions);
    const auto result = prominent::enhance_relief(mesh, np::number_of_threads(2).normal_range_factor(factor));
    error = mean_normal_error(mesh, relief.clean_positions);
    return result;
  };
  double ridges_error = 0, ridges_fixed_error = 0, wide_error = 0;
  const auto ridges = run("plane_raised_ridges", 8000, 0, ridges_error);
  const auto ridges_fixed = run("plane_raised_ridges", 8000, 4, ridges_fixed_error);
  // (steps 8 l wide need more vertices than the strokes of the motif at 8000, which they would round)
  const auto wide = run("plane_raised_rounded_wide", 20000, 0, wide_error);
  ASSERT_GT(ridges.scan.feature_scale, 0.);
  ASSERT_GT(wide.scan.feature_scale, ridges.scan.feature_scale);
  EXPECT_EQ(ridges.bilateral.range_factor,
            prominent::feature_adapted_range_factor(ridges.scan.feature_scale));
  EXPECT_LT(ridges.bilateral.range_factor, 3.);
  EXPECT_GT(wide.bilateral.range_factor, 3.5);
  EXPECT_LT(ridges_error, 0.9 * ridges_fixed_error) << ridges_error << " against " << ridges_fixed_error;
  // a given factor is used as given, and the feature scale is then not measured
  EXPECT_EQ(ridges_fixed.bilateral.range_factor, 4.);
  EXPECT_EQ(ridges_fixed.scan.feature_scale, 0.);
  EXPECT_EQ(ridges_fixed.scan.number_of_feature_samples, 0u);
}

TEST(NormalFilter, KeepsAPlanePlanar) {
  const Vector3d normal = Vector3d(0.3, -0.2, 1).normalized();
  Mesh mesh = height_field([](double x, double y) { return -0.3 * x + 0.2 * y; }, 30);
  prominent::enhance_relief(mesh, np::filter_kind(prominent::Bilateral_filter_kind::normals));
  for (Vertex v : mesh.vertices()) EXPECT_NEAR(to_eigen(mesh.point(v)).dot(normal), 0., 1e-12);
}

/// An eroded straight step z = H s(x / w) across the x axis, and its maximum slope.
struct Eroded_step {
  static constexpr int cells = 60;
  static constexpr double h = 2.0 / cells;  // grid spacing
  static constexpr double height = 3 * h, half_width = 3 * h;
  static double z(double x) { return height * 0.5 * (1 - std::tanh(x / half_width)); }
  /// the largest slope |grad z| of a face of `mesh`
  static double max_slope(const Mesh& mesh) {
    double slope = 0;
    for (auto f : mesh.faces()) {
      const Vector3d n = face_normal(mesh, f, [&](Vertex v) { return to_eigen(mesh.point(v)); });
      slope = std::max(slope, std::hypot(n.x(), n.y()) / std::abs(n.z()));
    }
    return slope;
  }
};

/// the lowest and highest z of the vertices within Euclidean `radius` of each vertex (a superset of the
/// neighbourhood the flow gathers by connectivity: a looser bound than the flow's own).
void height_ranges(const std::vector<Vector3d>& points, double radius, std::vector<double>& low,
                   std::vector<double>& high) {
  low.assign(points.size(), 0);
  high.assign(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    low[i] = high[i] = points[i].z();
    for (const Vector3d& q : points)
      if ((q - points[i]).squaredNorm() <= radius * radius)
        low[i] = std::min(low[i], q.z()), high[i] = std::max(high[i], q.z());
  }
}

TEST(InverseCurvatureFlow, SteepensAnErodedStepWithinTheHeightRanges) {
  Mesh mesh = height_field([](double x, double) { return Eroded_step::z(x); }, Eroded_step::cells);
  const std::vector<Vector3d> before = positions(mesh);
  const double l = prominent::internal::median_edge_length(mesh, mesh.points());
  const double radius = 3 * l;
  std::vector<double> low, high;
  height_ranges(before, radius, low, high);
  const double slope_before = Eroded_step::max_slope(mesh);
  const prominent::Curvature_flow_result result =
      prominent::enhance_relief(mesh, np::prominent_direction_map(Constant_vector_map{Vector_3(1, 0, 0)})
                                          .base_normal_map(Constant_vector_map{Vector_3(0, 0, 1)})
                                          .height_range_radius(prominent::absolute_length(radius))
                                          .flow_step(prominent::edge_lengths(0.2))
                                          .bilateral_iterations(0)
                                          .flow_iterations(30))
          .flow;
  EXPECT_GT(result.iterations, 1);
  EXPECT_GT(result.number_of_frozen, 0u);
  // the slope across the step grows by at least a quarter
  EXPECT_GT(Eroded_step::max_slope(mesh), 1.25 * slope_before);
  constexpr double range_tolerance = 1e-12;
  for (Vertex v : mesh.vertices()) {
    const double z = mesh.point(v).z();
    EXPECT_GE(z, low[std::size_t(v)] - range_tolerance);
    EXPECT_LE(z, high[std::size_t(v)] + range_tolerance);
  }
  EXPECT_EQ(count_flipped(mesh, before), 0u);
}

TEST(InverseCurvatureFlow, LeavesAFlatNoisyRegionInsideItsHeightRange) {
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0, 0.3 * 2.0 / 40);
  Mesh mesh = height_field([&](double, double) { return noise(random); }, 40);
  prominent::enhance_relief(mesh,
                            np::filter_kind(prominent::Bilateral_filter_kind::fleishman).flow_iterations(0));
  const std::vector<Vector3d> before = positions(mesh);
  const double l = prominent::internal::median_edge_length(mesh, mesh.points());
  std::vector<double> low, high;
  height_ranges(before, 3 * l, low, high);
  double global_low = 0, global_high = 0;
  for (const Vector3d& p : before)
    global_low = std::min(global_low, p.z()), global_high = std::max(global_high, p.z());
  // field and base normals computed by the flow itself, on the mesh as it is
  const auto result =
      prominent::enhance_relief(mesh, np::height_range_radius(prominent::absolute_length(3 * l))
                                          .bilateral_iterations(0)
                                          .flow_iterations(prominent::default_flow_iterations)
                                          .pre_smoothing_iterations(0))
          .flow;
  EXPECT_NE(result.stop_reason, prominent::Flow_stop_reason::not_run);
  // the base normals of a noisy plane are within a degree or so of z: allow that tilt over the radius
  const double tilt_tolerance = 3 * l * std::sin(2. / degrees_per_radian);
  for (Vertex v : mesh.vertices()) {
    const double z = mesh.point(v).z();
    EXPECT_GE(z, low[std::size_t(v)] - tilt_tolerance);
    EXPECT_LE(z, high[std::size_t(v)] + tilt_tolerance);
    EXPECT_GE(z, global_low - tilt_tolerance);
    EXPECT_LE(z, global_high + tilt_tolerance);
  }
}

TEST(EnhanceRelief, DoesNotMoveConstrainedVertices) {
  const auto relief =
      prominent::synthetic::generate_preset_relief("plane_rosette_letters", 8000, 0.3, true, 4);
  Mesh mesh = relief_mesh(relief, relief.input_positions);
  auto constrained = get(CGAL::dynamic_vertex_property_t<bool>(), mesh);
  std::size_t count = 0;
  for (Vertex v : mesh.vertices()) {
    put(constrained, v, mesh.point(v).x() < 0);
    count += mesh.point(v).x() < 0;
  }
  ASSERT_GT(count, 1000u);
  const std::vector<Vector3d> before = positions(mesh);
  const auto result =
      prominent::enhance_relief(mesh, CGAL::parameters::vertex_is_constrained_map(constrained));
  EXPECT_GT(result.largest_move, 0.);
  std::size_t moved_free = 0;
  for (Vertex v : mesh.vertices()) {
    if (get(constrained, v)) {
      EXPECT_EQ(to_eigen(mesh.point(v)), before[std::size_t(v)]);
    } else {
      moved_free += to_eigen(mesh.point(v)) != before[std::size_t(v)];
    }
  }
  EXPECT_GT(moved_free, 1000u);
}

/// the pairs of faces (by index) of `mesh` that intersect, by CGAL's self_intersections.
std::set<std::pair<std::size_t, std::size_t>> intersecting_pairs(const Mesh& mesh) {
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(mesh, std::back_inserter(pairs));
  std::set<std::pair<std::size_t, std::size_t>> out;
  for (const auto& [f, g] : pairs) out.insert(std::minmax(std::size_t(f), std::size_t(g)));
  return out;
}

TEST(EnhanceRelief, FlipsNoFaceAndCreatesNoSelfIntersection) {
  // (at 0.5 l, ~37 of 30k faces end more than 90 degrees from the clean normal although neither the input
  // nor any iteration turned them over: their noisy input normal was already tens of degrees off)
  // the defaults and the prominent filter with the flow, the steps that move vertices farthest
  for (const bool is_default : {true, false})
    for (double noise : {0.15, 0.3}) {
      SCOPED_TRACE(is_default ? "defaults" : "prominent filter and flow");
      const auto relief =
          prominent::synthetic::generate_preset_relief("cylinder_rings_strokes", 15000, noise, true, 5);
      Mesh mesh = relief_mesh(relief, relief.input_positions);
      const auto intersecting_before = intersecting_pairs(mesh);  // strong noise can fold the input already
      const std::vector<Vector3d> before = positions(mesh);
      if (is_default)
        prominent::enhance_relief(mesh);
      else
        prominent::enhance_relief(mesh, np::filter_kind(prominent::Bilateral_filter_kind::prominent)
                                            .flow_iterations(prominent::default_flow_iterations));
      // no face turns over against the clean surface unless the noise had already turned it over (the
      // safety check bounds each iteration's rotation; faces folded by strong noise are unfolded)
      std::size_t flipped = 0;
      for (auto f : mesh.faces()) {
        const Vector3d truth =
            face_normal(mesh, f, [&](Vertex v) { return relief.clean_positions[std::size_t(v)]; });
        const Vector3d input = face_normal(mesh, f, [&](Vertex v) { return before[std::size_t(v)]; });
        const Vector3d output = face_normal(mesh, f, [&](Vertex v) { return to_eigen(mesh.point(v)); });
        flipped += input.dot(truth) > 0 && !(output.dot(truth) > 0);
      }
      EXPECT_EQ(flipped, 0u);
      std::size_t created = 0;
      for (const auto& pair : intersecting_pairs(mesh)) created += intersecting_before.count(pair) == 0;
      EXPECT_EQ(created, 0u);
      EXPECT_EQ(mesh.number_of_vertices(), before.size());
    }
}

/// a plane z = 0 over a grid of `cells` x `cells`, its interior vertices moved by Gaussian noise of `sigma`
/// l along each axis, along the plane as much as across it.
Mesh plane_with_noise_along_and_across(int cells, double sigma, unsigned seed) {
  Mesh mesh = height_field([](double, double) { return 0.; }, cells);
  const double l = prominent::internal::median_edge_length(mesh, mesh.points());
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, sigma * l);
  for (Vertex v : mesh.vertices()) {
    if (mesh.is_border(v)) continue;
    const Vector3d p = to_eigen(mesh.point(v));
    mesh.point(v) = Point(p.x() + noise(random), p.y() + noise(random), noise(random));
  }
  return mesh;
}

TEST(EnhanceRelief, UnfoldsFacesThatNoiseAlongTheSurfaceFolded) {
  // a plane whose vertices the noise pushed along it as far as along its normal (0.4 l each way): many
  // faces face downwards. The safety check lets a folded face unfold, never an unfolded one fold, so the
  // enhancement at its defaults leaves hardly any face folded and creates no self-intersection (with the
  // rule of earlier versions, that no face may turn against its own input normal, most stayed folded)
  Mesh mesh = plane_with_noise_along_and_across(50, 0.4, 11);
  const auto folded = [](const Mesh& m) {
    std::size_t count = 0;
    for (auto f : m.faces())
      count += face_normal(m, f, [&](Vertex v) { return to_eigen(m.point(v)); }).z() < 0;
    return count;
  };
  const std::size_t folded_before = folded(mesh);
  const auto intersecting_before = intersecting_pairs(mesh);
  ASSERT_GT(folded_before, 100u);
  prominent::enhance_relief(mesh, np::number_of_threads(2));
  EXPECT_LT(folded(mesh), folded_before / 20) << folded_before << " folded faces before";
  std::size_t created = 0;
  for (const auto& pair : intersecting_pairs(mesh)) created += intersecting_before.count(pair) == 0;
  EXPECT_EQ(created, 0u);
}

TEST(EnhanceRelief, FewerVerticesStayBehindUnderStrongNoiseAlongTheSurface) {
  // noise along a plane as strong as along its normal (0.5 l each way) folds many faces over. The safety
  // check of the normal filter's move keeps the faces facing along the filtered normals (here the plane's),
  // not along the input's mollified normals, which the folded faces turn; a vertex it holds back tries a
  // part of its move again once the others have moved; a move may create a defect where it removes as
  // many. With the mollified normals, no second try and no trading (and the fixed range sigma of then,
  // 0.35), 397 of the 3721 vertices stayed behind and the mean normal error was 8.96 degrees; with the
  // first two, 332 and 6.55; at today's automatic range sigma 350 and 6.86; with the trading, 33 and 3.50,
  // and no pair of faces intersects any more
  Mesh mesh = plane_with_noise_along_and_across(60, 0.5, 5);
  const auto intersecting_before = intersecting_pairs(mesh);
  const auto result = prominent::enhance_relief(mesh, np::number_of_threads(2));
  double error = 0;
  for (auto f : mesh.faces())
    error += std::acos(
        std::clamp(face_normal(mesh, f, [&](Vertex v) { return to_eigen(mesh.point(v)); }).z(), -1., 1.));
  error *= 180 / M_PI / double(mesh.number_of_faces());
  EXPECT_LT(error, 4.5);
  // (the filter's move; the plane step's own move, after it, holds back the vertices whose way onto the
  // plane would tangle the faces again: 75 in all here)
  EXPECT_LT(result.bilateral.number_of_held_back, 100u);
  ASSERT_GT(intersecting_before.size(), 0u);
  EXPECT_LT(intersecting_pairs(mesh).size(), intersecting_before.size() / 4);
}

/// the faces of `mesh` facing against `surface` (one unit normal per face) and its pairs of intersecting
/// faces, at `points`.
std::size_t tangle_count(Mesh mesh, const std::vector<Vector3d>& points,
                         const std::vector<Vector3d>& surface) {
  for (Vertex v : mesh.vertices()) {
    const Vector3d& p = points[std::size_t(v)];
    mesh.point(v) = Point(p.x(), p.y(), p.z());
  }
  std::size_t folded = 0;
  for (auto f : mesh.faces())
    folded += face_normal(mesh, f, [&](Vertex v) {
                return to_eigen(mesh.point(v));
              }).dot(surface[std::size_t(f)]) < 0;
  return folded + intersecting_pairs(mesh).size();
}

/// `mesh` as the core's array mesh (same vertex and face order).
prominent::Array_mesh array_mesh(const Mesh& mesh) {
  std::vector<std::array<prominent::Index, 3>> triangles;
  for (auto f : mesh.faces()) {
    std::array<prominent::Index, 3> t{};
    int k = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = prominent::Index(v);
    triangles.push_back(t);
  }
  return prominent::make_array_mesh(positions(mesh), std::move(triangles));
}

TEST(MoveSafety, UntanglesATangledMeshAndNeverTanglesAnUntangledOne) {
  // A plane that noise along and across it (0.5 l) has folded and made to intersect itself. Random moves
  // (0.6 l each way) are let through where they remove at least as many defects around their vertex as
  // they create: the mesh ends less tangled, although some pairs that did not intersect do now (here 948
  // defects, then 735, 99 pairs new). The rule of earlier versions, no new defect at all, held back 813
  // vertices and left 909 defects, none new. One batch of moves to the 1-ring centroids untangles the plane
  // under either rule (948 defects, then 5). On a plane with noise across it only, and on a sphere with
  // radial noise (which, unlike a height field, can intersect itself without a face folding), the same
  // random moves fold no face and make no pair intersect
  enum class Case { tangled_centroid, tangled_random, untangled_plane, untangled_sphere };
  for (const Case kind :
       {Case::tangled_centroid, Case::tangled_random, Case::untangled_plane, Case::untangled_sphere}) {
    SCOPED_TRACE(int(kind));
    Mesh mesh;
    if (kind == Case::untangled_plane) {
      mesh = noisy_height_field([](double, double) { return 0.; }, 30, 0.3, 3);
    } else if (kind == Case::untangled_sphere) {
      mesh = prominent::test::build_mesh<Mesh>(prominent::test::make_sphere(1, 4));
      const double l = prominent::internal::median_edge_length(mesh, mesh.points());
      std::mt19937 random(5);
      std::normal_distribution<double> noise(0, 0.3 * l);
      for (Vertex v : mesh.vertices()) {
        const Vector3d p = to_eigen(mesh.point(v));
        const Vector3d q = p * (1 + noise(random) / p.norm());
        mesh.point(v) = Point(q.x(), q.y(), q.z());
      }
    } else {
      mesh = plane_with_noise_along_and_across(30, 0.5, 3);
    }
    const double l = prominent::internal::median_edge_length(mesh, mesh.points());
    const prominent::Array_mesh flat = array_mesh(mesh);
    std::vector<Vector3d> surface(flat.triangles.size(), Vector3d::UnitZ());
    if (kind == Case::untangled_sphere)
      for (std::size_t f = 0; f < surface.size(); ++f) {
        const auto& t = flat.triangles[f];
        surface[f] = (flat.points[t[0]] + flat.points[t[1]] + flat.points[t[2]]).normalized();
      }
    std::vector<Vector3d> points = flat.points, proposed = points;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(-0.6 * l, 0.6 * l);
    for (Vertex v : mesh.vertices()) {
      if (mesh.is_border(v)) continue;
      const std::size_t i = std::size_t(v);
      if (kind == Case::tangled_centroid) {
        Vector3d centroid = Vector3d::Zero();
        for (prominent::Index k = flat.neighbor_offsets[i]; k < flat.neighbor_offsets[i + 1]; ++k)
          centroid += points[flat.neighbors[k]];
        proposed[i] = centroid / double(flat.neighbor_offsets[i + 1] - flat.neighbor_offsets[i]);
      } else {
        proposed[i] += Vector3d(uniform(random), uniform(random), uniform(random));
      }
    }
    const std::size_t before = tangle_count(mesh, points, surface);
    const auto pairs_before = intersecting_pairs(mesh);
    const std::size_t held = prominent::internal::apply_checked_moves(flat, points, proposed, surface, 2);
    const std::size_t after = tangle_count(mesh, points, surface);
    Mesh moved = mesh;
    for (Vertex v : moved.vertices()) {
      const Vector3d& p = points[std::size_t(v)];
      moved.point(v) = Point(p.x(), p.y(), p.z());
    }
    std::size_t created = 0;
    for (const auto& pair : intersecting_pairs(moved)) created += pairs_before.count(pair) == 0;
    switch (kind) {
      case Case::tangled_centroid:
        ASSERT_GT(before, 100u);
        EXPECT_LT(after, before / 2) << before;
        break;
      case Case::tangled_random:
        EXPECT_GT(held, 0u);
        EXPECT_LT(double(after), 0.85 * double(before));  // the rule of earlier versions: 0.96
        EXPECT_GT(created, 0u);                           // trades were made
        break;
      case Case::untangled_plane:
      case Case::untangled_sphere:
        EXPECT_GT(held, 0u);
        EXPECT_EQ(before, 0u);
        EXPECT_EQ(after, 0u);
        break;
    }
  }
}

/// What the outlier step did on the validation set's plane_outliers (0.2 % of the vertices 2-4 l off) at
/// `noise`, 8000 vertices: the enhancement's result, the outliers it was given, and the normal error with
/// and without the step.
struct Outlier_run {
  prominent::Enhancement_result result;
  std::ptrdiff_t outliers = 0;
  double error = 0, error_without = 0;
};

Outlier_run run_outliers(double noise) {
  const auto relief = prominent::synthetic::generate_relief(
      prominent::synthetic::validation_family("plane_outliers", 8000, noise, 1));
  Outlier_run run;
  run.outliers = std::count(relief.is_outlier.begin(), relief.is_outlier.end(), 1);
  Mesh with = relief_mesh(relief, relief.input_positions), without = with;
  run.result = prominent::enhance_relief(with, np::number_of_threads(2));
  const auto off = prominent::enhance_relief(without, np::number_of_threads(2).outlier_threshold(0));
  EXPECT_EQ(off.number_of_outliers, 0u);
  run.error = mean_normal_error(with, relief.clean_positions);
  run.error_without = mean_normal_error(without, relief.clean_positions);
  return run;
}

TEST(EnhanceRelief, SparseOutliersAreMovedOntoTheSurfaceBeforeTheFilter) {
  // with 0.15 l of noise the outlier step finds about as many outliers as there are and moves them onto the
  // quadric through their 2-ring, which brings the filtered result closer to the truth (here 3.39 against
  // 3.74 degrees; at 20 000 vertices 2.79 against 3.25); a crease or a corner with the same noise has none
  const Outlier_run run = run_outliers(0.15);
  ASSERT_GT(run.outliers, 8);
  EXPECT_GE(double(run.result.number_of_outliers), 0.7 * double(run.outliers));
  EXPECT_LE(double(run.result.number_of_outliers), 1.3 * double(run.outliers));
  EXPECT_LT(run.error, 0.95 * run.error_without) << run.error << " against " << run.error_without;
  // a crease is not an outlier: its vertices lie off their quadrics together
  for (const auto& height : std::vector<std::function<double(double, double)>>{
           [](double x, double) { return -std::abs(x); },
           [](double x, double y) { return -std::abs(x) - std::abs(y); }}) {
    Mesh roof = noisy_height_field(height, 50, 0.15, 5);
    EXPECT_EQ(prominent::enhance_relief(roof, np::number_of_threads(2)).number_of_outliers, 0u);
  }
}

TEST(EnhanceRelief, SpikesOnACleanScanAreMovedAndTheReliefIsNot) {
  // a scan without measurable noise is not filtered, but its spikes are moved, measured against
  // `quiet_outlier_noise` instead of the noise estimate (which reads about 0): here 0.21 against 0.68
  // degrees. At 0.05 l (the quiet level itself) a vertex of a clean relief moved by 0.35 l
  const Outlier_run run = run_outliers(0);
  ASSERT_GT(run.outliers, 8);
  EXPECT_LT(run.result.scan.noise, prominent::Noise_adapted_scales::quiet_noise);
  EXPECT_EQ(run.result.bilateral.iterations, 0);
  EXPECT_GE(double(run.result.number_of_outliers), 0.7 * double(run.outliers));
  EXPECT_LE(double(run.result.number_of_outliers), 1.3 * double(run.outliers));
  EXPECT_LT(run.error, 0.4 * run.error_without) << run.error << " against " << run.error_without;
  // clean reliefs without spikes, of the step and ridge profiles: nothing moves
  for (const char* family : {"plane_raised_tanh", "plane_incised_ramp", "plane_raised_ridges"}) {
    SCOPED_TRACE(family);
    const auto relief =
        prominent::synthetic::generate_relief(prominent::synthetic::validation_family(family, 8000, 0, 1));
    Mesh mesh = relief_mesh(relief, relief.input_positions);
    const Mesh input = mesh;
    EXPECT_EQ(prominent::enhance_relief(mesh, np::number_of_threads(2)).number_of_outliers, 0u);
    for (Vertex v : mesh.vertices()) EXPECT_EQ(mesh.point(v), input.point(v));
  }
}

/// the mean angle (degrees) between the normals of neighbouring faces of `mesh` over the edges whose two
/// faces' vertices all lie more than `margin` from the relief's motif (the flat ground).
double ground_roughness(const Mesh& mesh, const prominent::synthetic::Relief& relief, double margin) {
  double sum = 0;
  std::size_t count = 0;
  const auto is_ground = [&](Mesh::Face_index f) {
    for (Vertex v : mesh.vertices_around_face(mesh.halfedge(f)))
      if (std::abs(relief.signed_distances[std::size_t(v)]) < margin) return false;
    return true;
  };
  const auto point_of = [&](Vertex v) { return to_eigen(mesh.point(v)); };
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e)) continue;
    const auto f = mesh.face(mesh.halfedge(e)), g = mesh.face(mesh.opposite(mesh.halfedge(e)));
    if (!is_ground(f) || !is_ground(g)) continue;
    sum +=
        std::acos(std::clamp(face_normal(mesh, f, point_of).dot(face_normal(mesh, g, point_of)), -1., 1.)) *
        degrees_per_radian;
    ++count;
  }
  return count > 0 ? sum / double(count) : 0;
}

TEST(EnhanceRelief, PlanarRegionsArePutOntoTheirPlane) {
  // a raised relief on a plane with 0.3 l of noise: the flat ground, which the normal filter leaves wavy,
  // is put onto its plane (at 20 000 vertices 3.66 -> 2.82 degrees of normal error)
  const auto relief = prominent::synthetic::generate_relief(
      prominent::synthetic::validation_family("plane_raised_tanh", 8000, 0.3, 1));
  Mesh with = relief_mesh(relief, relief.input_positions), without = with;
  const auto result = prominent::enhance_relief(with, np::number_of_threads(2));
  const auto off = prominent::enhance_relief(without, np::number_of_threads(2).plane_flatness(0));
  EXPECT_GE(result.number_of_planes, 1u);
  EXPECT_GT(double(result.number_of_plane_vertices), 0.3 * double(relief.number_of_vertices()));
  EXPECT_EQ(off.number_of_planes, 0u);
  EXPECT_EQ(off.number_of_plane_vertices, 0u);
  const double error = mean_normal_error(with, relief.clean_positions),
               error_without = mean_normal_error(without, relief.clean_positions);
  EXPECT_LT(error, 0.9 * error_without) << error << " against " << error_without << " degrees";
  const double margin = 8 * relief.grid_spacing;
  const double roughness = ground_roughness(with, relief, margin),
               roughness_without = ground_roughness(without, relief, margin);
  EXPECT_LT(roughness, 0.25 * roughness_without) << roughness << " against " << roughness_without;
  // no more faces face against the truth than in the scan (3 there and 0 after here; 1 and 1 in the
  // sanitizer build, whose rounding changes the relief: the safety check keeps the faces facing along the
  // filtered normals, not along the truth's)
  EXPECT_LE(count_flipped(with, relief.clean_positions),
            count_flipped(relief_mesh(relief, relief.input_positions), relief.clean_positions));
}

TEST(EnhanceRelief, ACurvedBaseIsNotFaceted) {
  // on a cylinder and a sphere the regions grown on the filtered surface are curved in the input, and the
  // test on the input leaves them: nothing moves
  for (const char* family : {"cylinder_raised_rounded", "sphere_incised_tanh"}) {
    const auto relief =
        prominent::synthetic::generate_relief(prominent::synthetic::validation_family(family, 8000, 0.3, 1));
    Mesh mesh = relief_mesh(relief, relief.input_positions), off = mesh;
    const auto result = prominent::enhance_relief(mesh, np::number_of_threads(2));
    EXPECT_EQ(result.number_of_planes, 0u) << family;
    EXPECT_EQ(result.number_of_plane_vertices, 0u) << family;
    prominent::enhance_relief(off, np::number_of_threads(2).plane_flatness(0));
    EXPECT_EQ(positions(mesh), positions(off)) << family;
  }
}

/// A clean patch of `surface` over [-1, 1]^2 (`cells` x `cells`, jittered, `seed`) as an `Array_mesh`, and
/// its vertices moved along their normals by Gaussian noise of `noise` edge lengths: the plane step's input.
struct Noisy_patch {
  prominent::Array_mesh clean;
  std::vector<Vector3d> input;
};

Noisy_patch noisy_patch(const std::function<Vector3d(double, double)>& surface, int cells, double noise,
                        unsigned seed, unsigned noise_seed) {
  const auto patch = prominent::test::make_patch(surface, -1, 1, -1, 1, cells, 0.2, seed);
  std::vector<std::array<prominent::Index, 3>> triangles;
  for (const auto& t : patch.triangles)
    triangles.push_back({prominent::Index(t[0]), prominent::Index(t[1]), prominent::Index(t[2])});
  Noisy_patch result{prominent::make_array_mesh(patch.points, triangles), {}};
  result.input = result.clean.points;
  std::mt19937 random(noise_seed);
  std::normal_distribution<double> deviate(0, noise * result.clean.median_edge_length);
  for (std::size_t i = 0; i < result.input.size(); ++i)
    result.input[i] +=
        deviate(random) * prominent::area_weighted_vertex_normal(result.clean, prominent::Index(i));
  return result;
}

TEST(PlanarRegions, APlaneIsFlattenedAndAStripOfACylinderIsNot) {
  // the plane step alone, given a perfect filter (the clean surface) and the noisy input (0.5 l). On a
  // plane the region covers the grid and its inside lands on the plane. On a cylinder of radius 40 l the
  // regions grow as strips along the axis, whose input departs from a plane by less than the noise in
  // height (a strip 5 l wide: 0.08 l), but the plane would turn the normals at its sides by up to 4
  // degrees where the filtered ones stray 1-2 on average: the angle test leaves them.
  constexpr int cells = 60;
  constexpr double h = 2.0 / cells, noise = 0.5;
  for (const double radius : {0.0, 40 * h}) {
    const auto surface = [&](double u, double v) {
      return radius > 0 ? Vector3d(radius * std::sin(u / radius), v, radius * std::cos(u / radius) - radius)
                        : Vector3d(u, v, 0);
    };
    const Noisy_patch patch = noisy_patch(surface, cells, noise, 11, 5);
    const prominent::Array_mesh& clean = patch.clean;
    const std::vector<Vector3d>& input = patch.input;
    std::vector<Vector3d> points = clean.points;
    // the filtered surface: the clean one with a waviness of up to 2 degrees, as a filter leaves it
    for (auto& p : points) p.z() += 0.1 * h * std::sin(p.x() / (3 * h)) * std::cos(p.y() / (4 * h));
    prominent::internal::Plane_snap_parameters parameters;
    parameters.noise = noise * clean.median_edge_length;
    const std::vector<std::uint8_t> free(clean.size(), 0);
    const auto result = prominent::internal::snap_planar_regions(clean, points, input, free, parameters);
    if (radius == 0) {
      EXPECT_EQ(result.number_of_regions, 1u);
      EXPECT_GT(double(result.number_of_snapped), 0.8 * double(clean.size()));
      // one region without a border inside the mesh: every vertex lands on its plane
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& p : points) mean += p / double(points.size());
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
      const Eigen::Vector3d normal =
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);
      double largest = 0;
      for (const auto& p : points) largest = std::max(largest, std::abs((p - mean).dot(normal)));
      EXPECT_LT(largest, 1e-9 * h);
      EXPECT_GT(std::abs(normal.z()), std::cos(0.1 * M_PI / 180));
    } else {
      EXPECT_GT(result.number_of_rejected, 0u);
      EXPECT_EQ(result.number_of_regions, 0u);
      EXPECT_EQ(result.number_of_snapped, 0u);
    }
  }
}

TEST(PlanarRegions, TheWavinessRemovedInsideIsRemovedBesideTheRegionToo) {
  // flat ground on either side of a ridge, the filtered surface wavy everywhere (as a filter leaves it):
  // the ground goes onto its plane, and the vertices of the ridge's foot, which share the waviness, take
  // the moves of their neighbours inside, fading over 3 rings. Without that the border is a kink between
  // the flattened ground and the wavy foot, and the faces beside the ground are further from the truth.
  constexpr int cells = 60;
  constexpr double h = 2.0 / cells, noise = 0.3;
  const auto height = [&](double x) {
    return std::abs(x) < 4 * h ? 1.5 * h * (1 + std::cos(M_PI * x / (4 * h))) : 0.0;
  };
  const Noisy_patch patch =
      noisy_patch([&](double u, double v) { return Vector3d(u, v, height(u)); }, cells, noise, 13, 3);
  const prominent::Array_mesh& clean = patch.clean;
  const std::vector<Vector3d>& input = patch.input;
  std::vector<Vector3d> wavy = clean.points;
  for (auto& p : wavy) p.z() += 0.1 * h * std::sin(p.x() / (3 * h) + 1) * std::cos(p.y() / (4 * h));
  const std::vector<std::uint8_t> free(clean.size(), 0);
  const auto error = [&](const std::vector<Vector3d>& points) {
    double sum = 0;
    for (prominent::Index f = 0; f < clean.triangles.size(); ++f)
      sum += std::acos(std::clamp(prominent::unit_or_zero(prominent::face_area_normal(clean, points, f))
                                      .dot(prominent::unit_or_zero(prominent::face_area_normal(clean, f))),
                                  -1., 1.));
    return sum / double(clean.triangles.size()) * degrees_per_radian;
  };
  prominent::internal::Plane_snap_parameters parameters;
  parameters.noise = noise * clean.median_edge_length;
  std::vector<Vector3d> extended = wavy, cut = wavy;
  const auto with = prominent::internal::snap_planar_regions(clean, extended, input, free, parameters);
  parameters.extension_rings = 0;
  const auto without = prominent::internal::snap_planar_regions(clean, cut, input, free, parameters);
  EXPECT_GE(with.number_of_regions, 1u);
  EXPECT_EQ(with.number_of_regions, without.number_of_regions);
  EXPECT_GT(with.number_of_snapped, without.number_of_snapped);
  EXPECT_LT(error(extended), error(cut)) << error(wavy);
  EXPECT_LT(error(cut), error(wavy));
}

TEST(PlanarRegions, FacesFoldedOverInAPlaneAreUnfoldedInIt) {
  // noise along the surface folds faces over, and a filter moving vertices along normals leaves them so:
  // here a wavy filtered plane with 12 interior vertices pushed 1.3 edge lengths along it, past their
  // neighbours. The plane step takes the folded faces into the region (they face against the plane, or
  // are holes in it) and, once the region is on its plane, moves the vertices around them to their
  // neighbours' centroid in it until none faces against the plane; with no unfolding pass they stay folded.
  constexpr int cells = 60;
  constexpr double h = 2.0 / cells, noise = 0.3;
  const Noisy_patch patch =
      noisy_patch([](double u, double v) { return Vector3d(u, v, 0); }, cells, noise, 7, 2);
  const prominent::Array_mesh& clean = patch.clean;
  std::vector<Vector3d> folded = clean.points;
  for (auto& p : folded) p.z() += 0.1 * h * std::sin(p.x() / (3 * h)) * std::cos(p.y() / (4 * h));
  std::size_t pushed = 0;
  for (prominent::Index v = 0; v < clean.size() && pushed < 12; ++v) {
    const Vector3d& p = clean.points[v];
    if (std::abs(p.x()) > 0.7 || std::abs(p.y()) > 0.7 || std::fmod(double(v), 173.) != 0) continue;
    folded[v].x() += 1.3 * clean.median_edge_length;
    ++pushed;
  }
  const auto count_folded = [&](const std::vector<Vector3d>& points) {
    std::size_t count = 0;
    for (prominent::Index f = 0; f < clean.triangles.size(); ++f)
      count += prominent::face_area_normal(clean, points, f).z() <= 0;
    return count;
  };
  ASSERT_GE(pushed, 8u);
  ASSERT_GT(count_folded(folded), pushed);
  prominent::internal::Plane_snap_parameters parameters;
  parameters.noise = noise * clean.median_edge_length;
  const std::vector<std::uint8_t> free(clean.size(), 0);
  std::vector<Vector3d> unfolded = folded, kept = folded;
  const auto result =
      prominent::internal::snap_planar_regions(clean, unfolded, patch.input, free, parameters);
  parameters.unfold_passes = 0;
  const auto without = prominent::internal::snap_planar_regions(clean, kept, patch.input, free, parameters);
  EXPECT_EQ(result.number_of_regions, 1u);
  EXPECT_GE(result.number_of_folded, count_folded(folded) / 2);
  EXPECT_EQ(result.number_of_still_folded, 0u);
  EXPECT_EQ(count_folded(unfolded), 0u) << count_folded(folded) << " folded before";
  EXPECT_GT(count_folded(kept), pushed);
  // the region's normal for the safety check, on the faces of the region
  ASSERT_EQ(result.plane_normals.size(), clean.triangles.size());
  EXPECT_GT(std::count_if(result.plane_normals.begin(), result.plane_normals.end(),
                          [](const Vector3d& n) { return n.z() > 0.99; }),
            std::ptrdiff_t(clean.triangles.size() * 8 / 10));
}

TEST(EnhanceRelief, SafetyCheckHoldsBackMovesThatWouldFlipFaces) {
  // a flow with a huge step along a tilted base normal (vertical moves could not fold a height field) folds
  // the eroded step over itself unless the safety check holds it back
  const auto run = [](bool is_safe, prominent::Curvature_flow_result& result) {
    Mesh mesh = height_field([](double x, double) { return Eroded_step::z(x); }, Eroded_step::cells);
    const std::vector<Vector3d> before = positions(mesh);
    result =
        prominent::enhance_relief(mesh, np::prominent_direction_map(Constant_vector_map{Vector_3(1, 0, 0)})
                                            .base_normal_map(Constant_vector_map{Vector_3(0.9, 0, 0.436)})
                                            .flow_step(prominent::edge_lengths(40))
                                            .flow_step_cap(prominent::edge_lengths(4))
                                            .height_range_radius(prominent::edge_lengths(30))
                                            .do_safety_check(is_safe)
                                            .bilateral_iterations(0)
                                            .flow_iterations(1))
            .flow;
    return std::make_pair(count_flipped(mesh, before),
                          CGAL::Polygon_mesh_processing::does_self_intersect(mesh));
  };
  prominent::Curvature_flow_result unsafe_result, safe_result;
  const auto unsafe = run(false, unsafe_result);
  const auto safe = run(true, safe_result);
  EXPECT_GT(unsafe.first + std::size_t(unsafe.second),
            0u);  // the test can fail: the unsafe flow breaks the mesh
  EXPECT_EQ(safe.first, 0u);
  EXPECT_FALSE(safe.second);
  EXPECT_GT(safe_result.number_of_held_back, 0u);
  EXPECT_EQ(unsafe_result.number_of_held_back, 0u);
}

TEST(EnhanceRelief, DoesNotDependOnTheNumberOfThreads) {
  const auto relief =
      prominent::synthetic::generate_preset_relief("sphere_meander_rings", 8000, 0.3, false, 6);
  Mesh one = relief_mesh(relief, relief.input_positions), two = one;
  Mesh flow_one = one, flow_two = one;
  prominent::enhance_relief(one, np::number_of_threads(1));
  prominent::enhance_relief(two, np::number_of_threads(2));
  for (Vertex v : one.vertices()) ASSERT_EQ(to_eigen(one.point(v)), to_eigen(two.point(v)));
  const auto with_flow = np::filter_kind(prominent::Bilateral_filter_kind::prominent)
                             .flow_iterations(prominent::default_flow_iterations);
  prominent::enhance_relief(flow_one, with_flow.number_of_threads(1));
  prominent::enhance_relief(flow_two, with_flow.number_of_threads(2));
  for (Vertex v : flow_one.vertices()) ASSERT_EQ(to_eigen(flow_one.point(v)), to_eigen(flow_two.point(v)));
}

TEST(ProminentBilateralFilter, FleishmanKindIgnoresTheField) {
  // with the Fleishman kind a given direction map makes no difference
  const auto relief =
      prominent::synthetic::generate_preset_relief("plane_rosette_letters", 5000, 0.3, false, 7);
  Mesh a = relief_mesh(relief, relief.input_positions), b = a;
  const auto fleishman = np::filter_kind(prominent::Bilateral_filter_kind::fleishman).flow_iterations(0);
  prominent::enhance_relief(a, fleishman);
  prominent::enhance_relief(b, fleishman.prominent_direction_map(Constant_vector_map{Vector_3(1, 0, 0)}));
  for (Vertex v : a.vertices()) ASSERT_EQ(to_eigen(a.point(v)), to_eigen(b.point(v)));
}

using Polyhedron = CGAL::Polyhedron_3<Epick>;

/// a vertex map of a Polyhedron_3 returning the x axis for every vertex.
struct Polyhedron_direction_map {
  using key_type = boost::graph_traits<Polyhedron>::vertex_descriptor;
  using value_type = Vector_3;
  using reference = Vector_3;
  using category = boost::readable_property_map_tag;
  friend Vector_3 get(const Polyhedron_direction_map&, key_type) { return Vector_3(1, 0, 0); }
};

// The same filter on a Polyhedron_3 gives the same positions as on a Surface_mesh.
TEST(ProminentBilateralFilter, InflatingPassKeepsARoundedBumpFromSinking) {
  // a smooth Gaussian bump (no noise): the filter's average of heights lowers its convex top at every
  // iteration; the inflating pass (Taubin's lambda|mu, mu = 1) cancels that to first order
  const double amplitude = 0.15, width = 0.2;
  const auto bump = [&](double x, double y) {
    return amplitude * std::exp(-(x * x + y * y) / (2 * width * width));
  };
  const Mesh input = height_field(bump, 40);
  auto top_sinking = [&](double inflation) {
    Mesh mesh = input;
    prominent::enhance_relief(mesh, np::filter_kind(prominent::Bilateral_filter_kind::fleishman)
                                        .filter_scale(prominent::edge_lengths(1.75))
                                        .bilateral_iterations(4)
                                        .inflation_factor(inflation)
                                        .flow_iterations(0));
    double sum = 0;
    int count = 0;
    for (Vertex v : mesh.vertices()) {
      const Vector3d p = to_eigen(mesh.point(v));
      if (p.head<2>().norm() > 0.5 * width) continue;
      sum += bump(p.x(), p.y()) - p.z();
      ++count;
    }
    return sum / count;
  };
  const double plain = top_sinking(0), inflated = top_sinking(1);
  SCOPED_TRACE(testing::Message() << "top sinks by " << plain << " without, " << inflated << " with");
  EXPECT_GT(plain, 0.05 * amplitude);
  EXPECT_LT(std::abs(inflated), 0.25 * plain);
}

TEST(ProminentBilateralFilter, InflatingPassDoesNotRaiseAKnifeEdge) {
  // a noise-free ridge of slope 2 (a crest of 127 degrees) with the field along it: the inflating pass,
  // uncapped, lifts the crest 0.39 l above its true height (the pair amplifies the kink); each inflating
  // move is cut to the length of the smoothing move before it, so the crest stays where it was
  const double h = 2.0 / 40, slope = 2;
  const auto tent = [&](double x, double) { return slope * std::max(0.0, 3 * h - std::abs(x)); };
  Mesh mesh = height_field(tent, 40);
  const Mesh input = mesh;
  const prominent::Bilateral_filter_result result =
      prominent::enhance_relief(
          mesh, np::prominent_direction_map(Constant_vector_map{Vector_3(0, 1, 0)})
                    .filter_kind(prominent::Bilateral_filter_kind::prominent)
                    .bilateral_iterations(prominent::automatic_bilateral_iterations)  // a clean scan
                    .flow_iterations(0))
          .bilateral;
  const double l = result.median_edge_length;
  double rise = 0;
  int count = 0;
  for (Vertex v : mesh.vertices()) {
    const Vector3d p = to_eigen(input.point(v));
    if (std::abs(p.x()) > 0.5 * l || std::abs(p.y()) > 0.8) continue;
    rise += to_eigen(mesh.point(v)).z() - p.z();
    ++count;
  }
  ASSERT_GT(count, 10);
  EXPECT_LT(rise / count, 0.1 * l);
  EXPECT_GT(rise / count, -0.1 * l);
}

TEST(ProminentBilateralFilter, GivesTheSameResultOnPolyhedron) {
  std::mt19937 random(9);
  std::normal_distribution<double> noise(0, 0.01);
  const auto soup = prominent::test::make_patch(
      [&](double u, double v) { return Vector3d(u, v, 0.1 * std::sin(3 * u) + noise(random)); }, -1, 1, -1, 1,
      30);
  Mesh mesh = prominent::test::build_mesh<Mesh>(soup);
  Polyhedron polyhedron = prominent::test::build_mesh<Polyhedron>(soup);
  const auto parameters =
      np::prominent_direction_map(Constant_vector_map{Vector_3(1, 0, 0)}).flow_iterations(0);
  prominent::enhance_relief(mesh, parameters);
  prominent::enhance_relief(polyhedron,
                            np::prominent_direction_map(Polyhedron_direction_map{}).flow_iterations(0));
  std::size_t i = 0;
  double largest_difference = 0, largest_move = 0;
  const std::vector<Vector3d> moved = positions(mesh);
  for (auto v : vertices(polyhedron)) {
    const Vector3d p(v->point().x(), v->point().y(), v->point().z());
    largest_difference = std::max(largest_difference, (p - moved[i]).norm());
    largest_move = std::max(largest_move, (soup.points[i] - moved[i]).norm());
    ++i;
  }
  EXPECT_GT(largest_move, 1e-4);
  EXPECT_LT(largest_difference, 1e-12);
}

}  // namespace

namespace {

/// the vertex of `mesh` nearest to (x, y, 0).
Vertex nearest_vertex(const Mesh& mesh, double x, double y) {
  Vertex best = *mesh.vertices().begin();
  for (Vertex v : mesh.vertices())
    if ((to_eigen(mesh.point(v)) - Vector3d(x, y, 0)).squaredNorm() <
        (to_eigen(mesh.point(best)) - Vector3d(x, y, 0)).squaredNorm())
      best = v;
  return best;
}

}  // namespace

// The paper's N(p) (Filter_neighborhood::one_ring) averages over the 1-ring only: a spike four rings away,
// well inside the 2 sigma_c ball, moves a vertex of a plane with the ball and leaves it where it is with
// the ring.
TEST(ProminentBilateralFilter, OneRingNeighborhoodIgnoresVerticesBeyondTheRing) {
  Mesh mesh = height_field([](double, double) { return 0.; }, 20);
  const Vertex spike = nearest_vertex(mesh, 0, 0), probe = nearest_vertex(mesh, 0.4, 0);
  mesh.point(spike) = Point(mesh.point(spike).x(), mesh.point(spike).y(), 0.05);
  const auto filter = np::filter_kind(prominent::Bilateral_filter_kind::fleishman)
                          .filter_scale(prominent::edge_lengths(3))
                          .bilateral_iterations(1)
                          .inflation_factor(0)
                          .flow_iterations(0);
  Mesh ball = mesh, ring = mesh;
  const auto ball_result = prominent::enhance_relief(ball, filter);
  const auto ring_result =
      prominent::enhance_relief(ring, filter.filter_neighborhood(prominent::Filter_neighborhood::one_ring));
  EXPECT_GT(std::abs(ball.point(probe).z()), 1e-6);
  EXPECT_EQ(ring.point(probe).z(), 0.);
  EXPECT_TRUE(ring_result.bilateral.is_one_ring);
  EXPECT_FALSE(ball_result.bilateral.is_one_ring);
  EXPECT_LT(ring_result.bilateral.mean_neighbors, 7.);
  EXPECT_GT(ball_result.bilateral.mean_neighbors, 30.);
}
