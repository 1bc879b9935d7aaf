// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The validation families: reliefs the presets do not make, with motifs drawn from the seed, so that a
// default chosen on some seeds is reported on others (BENCHMARKS.md, "Choose on one set, report on another").

#include "synthetic/synthetic_relief.h"

#include <cmath>
#include <functional>
#include <stdexcept>

namespace prominent::synthetic {

namespace {

// The motif's own stream (generate_relief uses streams 0 to 2 of the same seed).
constexpr std::uint64_t motif_stream = 3;
// Pieces of a random motif, and the margin of the domain (a fraction of its extent) their skeletons keep.
constexpr int number_of_pieces = 16;
constexpr double domain_margin = 0.12;

struct Family {
  const char* name;
  Base_surface base;
  Eigen::Vector2d domain_min, domain_max;
  Step_profile profile;
  bool is_incised;
  double half_width_in_edges, height_in_edges;
  std::function<void(Relief_parameters&)> noise_kind;  // sets the kind of noise; may be empty
};

const std::vector<Family>& families() {
  const Base_surface plane{Base_kind::plane, 0.0}, cylinder{Base_kind::cylinder, 0.6},
      sphere{Base_kind::sphere, 1.0};
  const Eigen::Vector2d plane_min(-1.0, -0.75), plane_max(1.0, 0.75);
  using P = Step_profile;
  // clang-format off
  static const std::vector<Family> all = {
      {"plane_raised_tanh", plane, plane_min, plane_max, P::tanh, false, 1.5, 3.0, {}},
      {"plane_incised_ramp", plane, plane_min, plane_max, P::ramp, true, 3.0, 4.0, {}},
      {"cylinder_raised_rounded", cylinder, {-0.75, -0.9}, {0.75, 0.9}, P::rounded, false, 2.0, 3.0, {}},
      {"sphere_incised_tanh", sphere, {-0.8, -0.8}, {0.8, 0.8}, P::tanh, true, 1.0, 2.5, {}},
      {"plane_raised_rounded_wide", plane, plane_min, plane_max, P::rounded, false, 8.0, 8.0, {}},
      {"plane_tangential_noise", plane, plane_min, plane_max, P::tanh, false, 2.0, 3.0,
       [](Relief_parameters& p) { p.tangential_noise_ratio = 1.0; }},
      {"plane_outliers", plane, plane_min, plane_max, P::tanh, false, 2.0, 3.0,
       [](Relief_parameters& p) { p.outlier_fraction = 0.002; p.outlier_size_in_edges = 4.0; }},
      {"plane_scan_lines", plane, plane_min, plane_max, P::ramp, false, 2.0, 3.0,
       [](Relief_parameters& p) { p.scan_line_correlation_in_edges = 25.0; }},
      // ridges and valleys along the motif's outline (crest curvatures pi^2 H / (2 w^2): 3.2, 1.5 and 2.7 / l)
      {"plane_raised_ridges", plane, plane_min, plane_max, P::ridge, false, 1.25, 2.0, {}},
      {"plane_incised_valleys", plane, plane_min, plane_max, P::ridge, true, 2.0, 2.5, {}},
      {"cylinder_raised_ridges", cylinder, {-0.75, -0.9}, {0.75, 0.9}, P::ridge, false, 1.5, 2.5, {}},
  };
  // clang-format on
  return all;
}

// A random motif of strokes, arcs, rings, zigzag polylines and discs, half-thicknesses in
// [min_thickness, max_thickness], skeletons inside the domain shrunk by the margin.
Motif random_motif(const Eigen::Vector2d& low, const Eigen::Vector2d& high, double min_thickness,
                   double max_thickness, Random_stream& random) {
  const Eigen::Vector2d extent = high - low;
  const Eigen::Vector2d inner_low = low + domain_margin * extent, inner_high = high - domain_margin * extent;
  const double size = extent.minCoeff();
  const auto point = [&] {
    return Eigen::Vector2d(random.uniform(inner_low.x(), inner_high.x()),
                           random.uniform(inner_low.y(), inner_high.y()));
  };
  const auto clamp_inside = [&](Eigen::Vector2d p) { return p.cwiseMax(inner_low).cwiseMin(inner_high); };
  Motif motif;
  for (int k = 0; k < number_of_pieces; ++k) {
    const double thickness = random.uniform(min_thickness, max_thickness);
    const double kind = random.uniform();
    const Eigen::Vector2d centre = point();
    const double angle = random.uniform(0.0, 2.0 * pi);
    if (kind < 0.3) {  // a stroke
      const double length = random.uniform(0.1, 0.4) * size;
      const Eigen::Vector2d end =
          clamp_inside(centre + length * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      if ((end - centre).norm() > thickness)
        motif.add_stroke(centre, end, thickness);
      else
        motif.add_disc(centre, 2.0 * thickness);
    } else if (kind < 0.5) {  // an arc
      const double radius = std::max(random.uniform(0.06, 0.18) * size, 2.0 * thickness);
      motif.add_arc(centre, radius, angle, random.uniform(0.4, 1.5) * pi, thickness);
    } else if (kind < 0.7) {  // a ring
      const double radius = std::max(random.uniform(0.04, 0.12) * size, 2.0 * thickness);
      motif.add_ring(centre, radius, thickness);
    } else if (kind < 0.9) {  // a zigzag
      std::vector<Eigen::Vector2d> points = {centre};
      const double length = random.uniform(0.06, 0.14) * size;
      double heading = angle;
      for (int i = 0; i < 4; ++i) {
        heading += (i % 2 == 0 ? 1.0 : -1.0) * random.uniform(0.5, 1.2);
        const Eigen::Vector2d next =
            clamp_inside(points.back() + length * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
        if ((next - points.back()).norm() > 2.0 * thickness) points.push_back(next);
      }
      if (points.size() >= 2)
        motif.add_polyline(points, thickness);
      else
        motif.add_disc(centre, 2.0 * thickness);
    } else {  // a disc
      motif.add_disc(centre, random.uniform(1.5, 3.0) * thickness);
    }
  }
  return motif;
}

}  // namespace

std::vector<std::string> validation_family_names() {
  std::vector<std::string> names;
  for (const Family& family : families()) names.push_back(family.name);
  return names;
}

Relief_parameters validation_family(const std::string& name, std::size_t target_vertices, double noise,
                                    std::uint64_t seed) {
  for (const Family& family : families()) {
    if (name != family.name) continue;
    Relief_parameters p;
    p.name = family.name;
    p.base = family.base;
    p.domain_min = family.domain_min;
    p.domain_max = family.domain_max;
    p.profile = family.profile;
    p.is_incised = family.is_incised;
    p.half_width_in_edges = family.half_width_in_edges;
    p.height_in_edges = family.height_in_edges;
    p.target_vertices = target_vertices;
    p.noise = noise;
    p.seed = seed;
    if (family.noise_kind) family.noise_kind(p);
    // the nominal spacing generate_relief will choose (near-square cells), to size the pieces in edges
    const Eigen::Vector2d extent = p.domain_max - p.domain_min;
    const double spacing = std::sqrt(extent.x() * extent.y() / static_cast<double>(target_vertices));
    const double w = family.half_width_in_edges;
    // each family its own motif: the stream depends on the family too
    Random_stream random(
        derive_seed(seed, motif_stream + static_cast<std::uint64_t>(&family - &families()[0])));
    p.motif =
        random_motif(p.domain_min, p.domain_max, (w + 2.0) * spacing, (1.5 * w + 5.0) * spacing, random);
    return p;
  }
  std::string names;
  for (const std::string& known : validation_family_names()) names += (names.empty() ? "" : ", ") + known;
  throw std::invalid_argument("unknown validation family '" + name + "' (families: " + names + ")");
}

}  // namespace prominent::synthetic
