// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Tests of smooth_along_field.h: constants stay, a profile across the field keeps its shape, and noise along
// the feature lines is averaged out, along straight and along bent feature lines.

#include <prominent/smooth_along_field.h>

#include "support/test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

struct Plane_case {
  Mesh mesh = prominent::test::build_mesh<Mesh>(prominent::test::make_patch(
      [](double u, double v) { return Eigen::Vector3d(u, v, 0); }, -10, 10, -10, 10, 40));
  std::vector<Kernel::Vector_3> across = std::vector<Kernel::Vector_3>(mesh.number_of_vertices(), {1, 0, 0});
  std::vector<Kernel::Vector_3> normals = std::vector<Kernel::Vector_3>(mesh.number_of_vertices(), {0, 0, 1});

  /// returns `values` (by vertex index) smoothed with the sigmas `along` and `across` (mesh units).
  std::vector<double> smooth(const std::vector<double>& values, double along, double across) const {
    std::vector<double> out(values.size());
    prominent::smooth_along_field(
        mesh, CGAL::make_property_map(values), CGAL::make_property_map(this->across),
        CGAL::make_property_map(out),
        prominent::parameters::sigma_along(along).sigma_across(across).vertex_normal_map(
            CGAL::make_property_map(normals)));
    return out;
  }
};

TEST(SmoothAlongField, KeepsConstants) {
  const Plane_case c;
  const std::vector<double> values(c.mesh.number_of_vertices(), 3.25);
  for (double v : c.smooth(values, 1.0, 0.25)) EXPECT_NEAR(v, 3.25, 1e-12);
}

TEST(SmoothAlongField, KeepsTheProfileAcrossAndAveragesNoiseAlong) {
  const Plane_case c;
  // a sharp profile across the field (along x) plus noise
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0, 0.2);
  std::vector<double> clean, noisy;
  for (auto v : c.mesh.vertices()) {
    const double x = c.mesh.point(v).x();
    clean.push_back(std::tanh(x));
    noisy.push_back(clean.back() + noise(random));
  }
  const auto smoothed = c.smooth(noisy, 2.0, 0.25);
  double before = 0, after = 0;
  std::size_t count = 0;
  for (auto v : c.mesh.vertices()) {
    const auto& p = c.mesh.point(v);
    if (std::abs(p.y()) > 6) continue;  // away from the ends of the feature lines
    before += std::pow(noisy[v.idx()] - clean[v.idx()], 2);
    after += std::pow(smoothed[v.idx()] - clean[v.idx()], 2);
    ++count;
  }
  EXPECT_LT(std::sqrt(after / count), 0.5 * std::sqrt(before / count)) << "noise along the lines averaged";
  EXPECT_LT(std::sqrt(after / count), 0.1) << "the profile across is not blurred";
}

TEST(SmoothAlongField, FollowsFeatureLinesThatBend) {
  // circular feature lines of radius 3 to 7 (the field radial), a sharp profile across them: a window that
  // went straight along the tangent would reach 1.3 units across at 4 units along, and blur the profile
  Plane_case c;
  std::vector<double> clean;
  for (auto v : c.mesh.vertices()) {
    const auto& p = c.mesh.point(v);
    const double r = std::hypot(p.x(), p.y());
    c.across[v.idx()] = r > 1e-9 ? Kernel::Vector_3(p.x() / r, p.y() / r, 0) : Kernel::Vector_3(0, 0, 0);
    clean.push_back(std::tanh((r - 5) / 0.5));
  }
  const auto smoothed = c.smooth(clean, 2.0, 0.25);
  double error = 0, largest = 0;
  std::size_t count = 0;
  for (auto v : c.mesh.vertices()) {
    const auto& p = c.mesh.point(v);
    const double r = std::hypot(p.x(), p.y());
    if (r < 3 || r > 7) continue;
    const double e = smoothed[v.idx()] - clean[v.idx()];
    error += e * e, largest = std::max(largest, std::abs(e));
    ++count;
  }
  EXPECT_LT(std::sqrt(error / count), 0.05) << "the profile across bent lines is not blurred";
  EXPECT_LT(largest, 0.15);
}

}  // namespace
