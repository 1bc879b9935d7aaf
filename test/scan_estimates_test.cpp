// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Tests of core/scan_estimates.h: the noise level a scan tells about itself.
#include <prominent/core/along_field.h>
#include <prominent/core/differential_quantities.h>
#include <prominent/core/prominent_field.h>
#include <prominent/core/scan_estimates.h>

#include "support/test_meshes.h"
#include "synthetic/synthetic_relief.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using prominent::test::Soup;

prominent::Array_mesh array_mesh_of(const Soup& soup) {
  std::vector<std::array<prominent::Index, 3>> triangles;
  for (const auto& t : soup.triangles)
    triangles.push_back({prominent::Index(t[0]), prominent::Index(t[1]), prominent::Index(t[2])});
  return prominent::make_array_mesh(soup.points, triangles);
}

/// a gently curved height field of spacing 1 with Gaussian noise of `sigma` along z.
Soup noisy_height_field(double sigma, unsigned seed) {
  Soup soup = prominent::test::make_height_field(
      80, 0.2, seed, [](double x, double y) { return 4 * std::sin(x / 9) * std::cos(y / 11); });
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, sigma);
  for (auto& p : soup.points) p.z() += noise(random);
  return soup;
}

TEST(ScanEstimates, MeasureTheNoiseOfACurvedSurface) {
  for (double sigma : {0.05, 0.1, 0.2, 0.4}) {
    SCOPED_TRACE(sigma);
    const prominent::Array_mesh mesh = array_mesh_of(noisy_height_field(sigma, 7));
    const prominent::Scan_estimates estimates = prominent::core::estimate_scan(mesh);
    EXPECT_GT(estimates.number_of_samples, 6000u);
    EXPECT_NEAR(estimates.noise * estimates.median_edge_length, sigma, 0.15 * sigma);
    EXPECT_GE(estimates.noise_p90, estimates.noise);
  }
}

TEST(ScanEstimates, FindNoNoiseOnCleanCurvedSurfaces) {
  const prominent::Array_mesh sphere = array_mesh_of(prominent::test::make_sphere(10, 4));
  EXPECT_LT(prominent::core::estimate_scan(sphere).noise, 0.01);
  const prominent::Array_mesh field = array_mesh_of(noisy_height_field(0, 3));
  EXPECT_LT(prominent::core::estimate_scan(field).noise, 0.01);
}

TEST(ScanEstimates, IgnoreSparseOutliers) {
  Soup soup = noisy_height_field(0.1, 5);
  std::mt19937 random(11);
  std::uniform_int_distribution<std::size_t> pick(0, soup.points.size() - 1);
  for (int k = 0; k < 100; ++k) soup.points[pick(random)].z() += 3;  // 1.6 % of the vertices
  const prominent::Scan_estimates estimates = prominent::core::estimate_scan(array_mesh_of(soup));
  EXPECT_NEAR(estimates.noise * estimates.median_edge_length, 0.1, 0.03);
}

TEST(ScanEstimates, SampleLargeMeshesAndAgreeAcrossThreads) {
  const prominent::Array_mesh mesh = array_mesh_of(noisy_height_field(0.2, 9));
  prominent::Scan_estimate_settings settings;
  settings.samples = 1000;
  settings.threads = 1;
  const prominent::Scan_estimates one = prominent::core::estimate_scan(mesh, settings);
  settings.threads = 2;
  const prominent::Scan_estimates two = prominent::core::estimate_scan(mesh, settings);
  EXPECT_GT(one.number_of_samples, 950u);  // a few border vertices have too small a 2-ring
  EXPECT_LE(one.number_of_samples, 1000u);
  EXPECT_EQ(one.noise, two.noise);
  EXPECT_NEAR(one.noise * one.median_edge_length, 0.2, 0.04);
}

/// a gently curved height field of spacing 1 whose noise of `sigma` along z is correlated along its rows
/// (x) over `correlation` vertices and independent across them.
Soup scan_line_height_field(double sigma, double correlation, unsigned seed) {
  Soup soup = prominent::test::make_height_field(
      80, 0.2, seed, [](double x, double y) { return 4 * std::sin(x / 9) * std::cos(y / 11); });
  prominent::test::add_scan_line_noise(soup, 80, sigma, correlation, seed);
  return soup;
}

// The 2-ring quadric absorbs part of noise correlated along rows and reads it low; the profiles across
// the rows read it, and their anisotropy brings the estimate back. Noise independent from vertex to
// vertex keeps the quadric's reading exactly.
TEST(ScanEstimates, NoiseCorrelatedAlongScanLinesIsReadAcrossThem) {
  for (double sigma : {0.15, 0.3}) {
    SCOPED_TRACE(sigma);
    const prominent::Array_mesh mesh = array_mesh_of(scan_line_height_field(sigma, 25, 4));
    const prominent::Scan_estimates estimates = prominent::core::estimate_scan(mesh);
    const double l = estimates.median_edge_length;
    EXPECT_LT(estimates.isotropic_noise * l, 0.8 * sigma);
    EXPECT_TRUE(estimates.is_noise_anisotropic);
    EXPECT_GT(estimates.noise_anisotropy, 1.15);
    EXPECT_GT(estimates.number_of_anisotropy_samples, 1800u);
    EXPECT_NEAR(estimates.noise * l, sigma, 0.15 * sigma);
    EXPECT_NEAR(estimates.noise / estimates.isotropic_noise, estimates.noise_anisotropy, 1e-12);
  }
  const prominent::Array_mesh white = array_mesh_of(noisy_height_field(0.3, 4));
  const prominent::Scan_estimates estimates = prominent::core::estimate_scan(white);
  EXPECT_FALSE(estimates.is_noise_anisotropic);
  EXPECT_NEAR(estimates.noise_anisotropy, 1, 0.03);
  EXPECT_GT(estimates.noise_anisotropy_error, 0);
  EXPECT_EQ(estimates.noise, estimates.isotropic_noise);
}

// The anisotropy is a property of the surface: the partners are chosen by their angle, not by the order
// the mesh stores its neighbours in, so flipping every face (which reverses each vertex's neighbours)
// changes nothing but the rounding. A mesh too small for its standard error, or a scan below the quiet
// level (where relief would read as anisotropy), is not measured.
TEST(ScanEstimates, TheAnisotropyIsAPropertyOfTheSurfaceAndNeedsNoiseAndVertices) {
  Soup soup = scan_line_height_field(0.3, 25, 8);
  const prominent::Scan_estimates stored = prominent::core::estimate_scan(array_mesh_of(soup));
  for (auto& t : soup.triangles) std::swap(t[1], t[2]);
  const prominent::Scan_estimates flipped = prominent::core::estimate_scan(array_mesh_of(soup));
  EXPECT_TRUE(stored.is_noise_anisotropic);
  EXPECT_NEAR(flipped.noise_anisotropy, stored.noise_anisotropy, 1e-9);
  EXPECT_EQ(flipped.is_noise_anisotropic, stored.is_noise_anisotropic);

  Soup small = prominent::test::make_height_field(12, 0.2, 3, [](double, double) { return 0.0; });
  prominent::test::add_scan_line_noise(small, 12, 0.3, 25, 3);
  const prominent::Scan_estimates too_few = prominent::core::estimate_scan(array_mesh_of(small));
  EXPECT_GT(too_few.isotropic_noise, 0.05);
  EXPECT_LT(too_few.number_of_anisotropy_samples, 200u);
  EXPECT_EQ(too_few.noise_anisotropy, 1);
  EXPECT_EQ(too_few.noise_anisotropy_error, 0);
  EXPECT_EQ(too_few.noise, too_few.isotropic_noise);

  const prominent::Scan_estimates quiet =
      prominent::core::estimate_scan(array_mesh_of(scan_line_height_field(0.02, 25, 8)));
  EXPECT_LT(quiet.isotropic_noise, prominent::Noise_adapted_scales::quiet_noise);
  EXPECT_EQ(quiet.number_of_anisotropy_samples, 0u);
  EXPECT_EQ(quiet.noise, quiet.isotropic_noise);
}

TEST(ScanEstimates, TheAnisotropyDoesNotDependOnTheThreadsAndCanBeLeftOut) {
  const prominent::Array_mesh mesh = array_mesh_of(scan_line_height_field(0.3, 25, 6));
  prominent::Scan_estimate_settings settings;
  settings.threads = 1;
  const prominent::Scan_estimates one = prominent::core::estimate_scan(mesh, settings);
  settings.threads = 2;
  const prominent::Scan_estimates two = prominent::core::estimate_scan(mesh, settings);
  EXPECT_EQ(one.noise_anisotropy, two.noise_anisotropy);
  EXPECT_EQ(one.noise_anisotropy_error, two.noise_anisotropy_error);
  EXPECT_EQ(one.noise, two.noise);
  settings.anisotropy_samples = 0;
  const prominent::Scan_estimates left_out = prominent::core::estimate_scan(mesh, settings);
  EXPECT_EQ(left_out.noise, one.isotropic_noise);
  EXPECT_EQ(left_out.noise_anisotropy, 1);
  EXPECT_FALSE(left_out.is_noise_anisotropic);
}

/// a corrugation of wavelength `wavelength` and slope at most 0.4 over a grid of spacing 1, with Gaussian
/// noise of `sigma` along z.
Soup corrugation(double wavelength, double sigma, unsigned seed) {
  const double amplitude = 0.4 * wavelength / (2 * M_PI);
  Soup soup = prominent::test::make_height_field(
      90, 0.2, seed, [&](double x, double) { return amplitude * std::sin(2 * M_PI * x / wavelength); });
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, sigma);
  for (auto& p : soup.points) p.z() += noise(random);
  return soup;
}

prominent::Scan_estimates estimates_with_feature_scale(const Soup& soup, int threads = 0) {
  prominent::Scan_estimate_settings settings;
  settings.is_feature_scale_wanted = true;
  settings.threads = threads;
  return prominent::core::estimate_scan(array_mesh_of(soup), settings);
}

// The mean curvature of a corrugation is a sine of its wavelength: its autocorrelation is the cosine,
// whose first zero is a quarter of the wavelength, with clean jets (2 rings) and with the noise's (radius
// 3 l, whose own correlation lengthens a quarter wavelength of 2 l: by 0.37 l, so 8 l is tested clean).
TEST(ScanEstimates, TheFeatureScaleReadsAQuarterOfACorrugationsWavelength) {
  for (double sigma : {0.0, 0.2})
    for (double wavelength : {8.0, 16.0, 24.0}) {
      if (sigma > 0 && wavelength < 10) continue;
      SCOPED_TRACE(testing::Message() << "noise " << sigma << ", wavelength " << wavelength);
      const prominent::Scan_estimates estimates =
          estimates_with_feature_scale(corrugation(wavelength, sigma, 3));
      EXPECT_GT(estimates.number_of_feature_samples, 2900u);
      EXPECT_EQ(estimates.feature_jet_radius, prominent::noise_adapted_scales(estimates.noise).jet_radius);
      EXPECT_EQ(estimates.feature_jet_radius > 0, sigma > 0);
      EXPECT_NEAR(estimates.feature_scale * estimates.median_edge_length, wavelength / 4,
                  0.15 * wavelength / 4);
    }
}

TEST(ScanEstimates, TheFeatureScaleIsMeasuredOnlyWhenAskedAndWhereThereIsCurvature) {
  const Soup wavy = corrugation(16, 0, 5);
  EXPECT_EQ(prominent::core::estimate_scan(array_mesh_of(wavy)).feature_scale, 0.0);  // not asked
  // a plane has no curvature to correlate
  const Soup plane = prominent::test::make_height_field(40, 0.2, 5, [](double, double) { return 0.0; });
  EXPECT_EQ(estimates_with_feature_scale(plane).feature_scale, 0.0);
  EXPECT_EQ(estimates_with_feature_scale(Soup{}).feature_scale, 0.0);
  // curvature of one sign everywhere (a sphere) has no zero within the window
  EXPECT_EQ(estimates_with_feature_scale(prominent::test::make_sphere(10, 4)).feature_scale, 0.0);
}

TEST(ScanEstimates, TheFeatureScaleDoesNotDependOnTheThreads) {
  const Soup soup = corrugation(12, 0.2, 7);
  const prominent::Scan_estimates one = estimates_with_feature_scale(soup, 1);
  const prominent::Scan_estimates two = estimates_with_feature_scale(soup, 2);
  EXPECT_GT(one.feature_scale, 0.0);
  EXPECT_EQ(one.feature_scale, two.feature_scale);
  EXPECT_EQ(one.number_of_feature_samples, two.number_of_feature_samples);
}

TEST(ScanEstimates, AreZeroOnAnEmptyMesh) {
  const prominent::Scan_estimates estimates = prominent::core::estimate_scan(prominent::Array_mesh{});
  EXPECT_EQ(estimates.noise, 0.);
  EXPECT_EQ(estimates.number_of_samples, 0u);
}

TEST(ScanEstimates, NoiseAdaptedScalesGrowFromTheDefaultsToTheLoudScales) {
  using S = prominent::Noise_adapted_scales;
  for (double quiet : {0.0, 0.02, S::quiet_noise}) {
    EXPECT_EQ(prominent::noise_adapted_scales(quiet).jet_radius, 0.0);
    EXPECT_EQ(prominent::noise_adapted_scales(quiet).smoothing_along, 0.0);
  }
  EXPECT_EQ(prominent::noise_adapted_scales(std::nan("")).jet_radius, 0.0);
  double previous_radius = S::quiet_jet_radius, previous_smoothing = 0;
  for (double noise = 0.06; noise <= 0.6; noise += 0.02) {
    const S scales = prominent::noise_adapted_scales(noise);
    EXPECT_GE(scales.jet_radius, previous_radius);
    EXPECT_GE(scales.smoothing_along, previous_smoothing);
    EXPECT_LE(scales.jet_radius, S::loud_jet_radius);
    previous_radius = scales.jet_radius;
    previous_smoothing = scales.smoothing_along;
  }
  EXPECT_EQ(prominent::noise_adapted_scales(0.3).jet_radius, S::loud_jet_radius);
  EXPECT_EQ(prominent::noise_adapted_scales(0.3).smoothing_along, S::loud_smoothing);
}

TEST(ScanEstimates, TheFieldChainFitsItsJetsToTheNoise) {
  const prominent::Array_mesh noisy = array_mesh_of(noisy_height_field(0.3, 5));
  prominent::Field_settings settings;
  settings.scale_agreement_threshold = 0;  // the noise's rule alone (the scale test: below)
  const prominent::Field_values adaptive = prominent::core::compute_prominent_field(noisy, settings);
  EXPECT_NEAR(adaptive.result.estimated_noise, 0.3 / adaptive.result.median_edge_length, 0.1);
  EXPECT_EQ(adaptive.result.adaptive_jet_radius, prominent::Noise_adapted_scales::loud_jet_radius);
  EXPECT_EQ(adaptive.result.adaptive_smoothing, prominent::Noise_adapted_scales::loud_smoothing);
  EXPECT_NEAR(adaptive.result.differential_quantities.neighborhood_radius,
              3.0 * adaptive.result.median_edge_length, 1e-12);
  settings.is_scale_adaptive = false;
  const prominent::Field_values fixed = prominent::core::compute_prominent_field(noisy, settings);
  // the step test's noise share still reads the noise: the strength threshold is the larger of 1 l and 3
  // noise
  EXPECT_DOUBLE_EQ(fixed.result.estimated_noise, adaptive.result.estimated_noise);
  EXPECT_NEAR(fixed.result.strength_threshold,
              std::max(1.0, 3 * fixed.result.estimated_noise) * fixed.result.median_edge_length, 1e-12);
  settings.strength_noise_factor = 0;
  EXPECT_EQ(prominent::core::compute_prominent_field(noisy, settings).result.estimated_noise, -1);
  EXPECT_EQ(fixed.result.differential_quantities.neighborhood_radius, 0);
  EXPECT_EQ(fixed.result.differential_quantities.neighborhood_rings, 2);
  // a clean surface keeps the 2 rings
  const prominent::Field_values clean =
      prominent::core::compute_prominent_field(array_mesh_of(noisy_height_field(0.0, 5)), {});
  EXPECT_EQ(clean.result.adaptive_jet_radius, 0);
  EXPECT_EQ(clean.result.differential_quantities.neighborhood_rings, 2);
}

/// returns the noisy input of the validation family `name` at `noise` l as an array mesh.
prominent::Array_mesh validation_mesh(const std::string& name, double noise, std::uint64_t seed,
                                      std::size_t vertices = 20000) {
  const prominent::synthetic::Relief relief = prominent::synthetic::generate_relief(
      prominent::synthetic::validation_family(name, vertices, noise, seed));
  std::vector<std::array<prominent::Index, 3>> triangles;
  for (const auto& t : relief.triangles)
    triangles.push_back({prominent::Index(t[0]), prominent::Index(t[1]), prominent::Index(t[2])});
  return prominent::make_array_mesh(relief.input_positions, triangles);
}

TEST(ScanEstimates, TheScaleTestKeepsTheRadiusOnStepsAndNotOnValleysNarrowerThanIt) {
  // 1.5 l wide tanh steps look alike at 3 l and at 2 rings; valleys 4 l wide do not (doc/method.md §13)
  const double threshold = prominent::Field_settings{}.scale_agreement_threshold;
  const prominent::Field_values steps =
      prominent::core::compute_prominent_field(validation_mesh("plane_raised_tanh", 0.15, 7), {});
  EXPECT_GT(steps.result.adaptive_jet_radius, 0);
  EXPECT_GE(steps.result.scale_agreement, threshold);
  EXPECT_FALSE(steps.result.is_fine_relief);
  EXPECT_GT(steps.result.differential_quantities.neighborhood_radius, 0);

  const prominent::Array_mesh valleys = validation_mesh("plane_incised_valleys", 0.15, 7);
  const prominent::Field_values fine = prominent::core::compute_prominent_field(valleys, {});
  EXPECT_GT(fine.result.adaptive_jet_radius, 0);
  EXPECT_GE(fine.result.scale_agreement, 0);
  EXPECT_LT(fine.result.scale_agreement, threshold);
  ASSERT_TRUE(fine.result.is_fine_relief);
  // the jets and kappa(s) are the 2-ring ones, along the field of the radius
  EXPECT_EQ(fine.result.differential_quantities.neighborhood_radius, 0);
  EXPECT_EQ(fine.result.differential_quantities.neighborhood_rings, 2);
  prominent::Field_settings untested;
  untested.scale_agreement_threshold = 0;
  const prominent::Field_values coarse = prominent::core::compute_prominent_field(valleys, untested);
  EXPECT_EQ(coarse.result.scale_agreement, -1);
  EXPECT_FALSE(coarse.result.is_fine_relief);
  std::size_t same_directions = 0;
  for (std::size_t i = 0; i < valleys.size(); ++i) {
    same_directions += fine.prominent_directions[i] == coarse.prominent_directions[i];
    EXPECT_NEAR(fine.prominent_curvatures[i],
                prominent::normal_curvature(fine.differential_quantities[i], fine.prominent_directions[i]),
                1e-9);
  }
  EXPECT_EQ(same_directions, valleys.size());
  // a clean scan is not tested: the 2 rings are its scale anyway
  EXPECT_EQ(prominent::core::compute_prominent_field(validation_mesh("plane_incised_valleys", 0, 7), {})
                .result.scale_agreement,
            -1);
}

TEST(ScanEstimates, TheScaleTestSamplesALargeMeshAndThenFitsEveryVertex) {
  // above 25 000 vertices the test reads patches of the mesh; a failed test then fits all vertices
  const prominent::Array_mesh valleys = validation_mesh("plane_incised_valleys", 0.15, 7, 60000);
  ASSERT_GT(valleys.size(), 25000u);
  const prominent::Field_values fine = prominent::core::compute_prominent_field(valleys, {});
  ASSERT_TRUE(fine.result.is_fine_relief);
  prominent::Differential_quantities_settings rings;
  std::vector<prominent::Jet_quantities> all;
  prominent::core::estimate_differential_quantities(valleys, rings, all);
  for (std::size_t i = 0; i < valleys.size(); ++i) {
    ASSERT_EQ(fine.differential_quantities[i].k1, all[i].k1) << i;
    ASSERT_EQ(fine.differential_quantities[i].normal, all[i].normal) << i;
  }
  const prominent::Field_values steps =
      prominent::core::compute_prominent_field(validation_mesh("plane_raised_tanh", 0.3, 7, 60000), {});
  EXPECT_GE(steps.result.scale_agreement, prominent::Field_settings{}.scale_agreement_threshold);
  EXPECT_FALSE(steps.result.is_fine_relief);
}

TEST(ScanEstimates, JetsAndAveragesAtAListOfVerticesAreThoseOfAllVerticesThere) {
  const prominent::Array_mesh mesh = array_mesh_of(noisy_height_field(0.2, 3));
  std::vector<prominent::Index> only;
  for (std::size_t i = 0; i < mesh.size(); i += 7) only.push_back(prominent::Index(i));
  prominent::Differential_quantities_settings settings;
  std::vector<prominent::Jet_quantities> all, some;
  prominent::core::estimate_differential_quantities(mesh, settings, all);
  const auto result = prominent::core::estimate_differential_quantities_at(mesh, settings, only, some);
  ASSERT_EQ(some.size(), mesh.size());
  EXPECT_EQ(result.number_of_vertices, mesh.size());
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    if (i % 7 == 0) {
      EXPECT_EQ(some[i].k1, all[i].k1);
      EXPECT_EQ(some[i].t1, all[i].t1);
    } else {
      EXPECT_TRUE(some[i].normal.isZero());
    }
  }
  // two scalars averaged at once, at the listed vertices, are each averaged as alone
  std::vector<double> first(mesh.size()), second(mesh.size());
  std::vector<Eigen::Vector3d> across(mesh.size()), normals(mesh.size());
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    first[i] = all[i].k1, second[i] = mesh.points[i].x();
    across[i] = all[i].t1, normals[i] = all[i].normal;
  }
  std::vector<double> first_alone, second_alone, first_at, second_at;
  prominent::core::average_along_directions(mesh, first, across, normals, 2.0, 0.5, 3, 0, first_alone);
  prominent::core::average_along_directions(mesh, second, across, normals, 2.0, 0.5, 3, 0, second_alone);
  prominent::core::average_along_directions(mesh, {&first, &second}, across, normals, 2.0, 0.5, 3, 0,
                                            {&first_at, &second_at}, only);
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    EXPECT_EQ(first_at[i], i % 7 == 0 ? first_alone[i] : 0.0) << i;
    EXPECT_EQ(second_at[i], i % 7 == 0 ? second_alone[i] : 0.0) << i;
  }
  EXPECT_NE(first_alone, first);  // the averaging did something
}

}  // namespace
