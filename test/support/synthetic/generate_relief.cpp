// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Irregular triangulation of the domain (jittered grid, random diagonals), ground truth and seeded noise.

#include "synthetic/synthetic_relief.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace prominent::synthetic {

namespace {

// Fewest vertices of a relief: a 10 x 10 grid.
constexpr std::size_t minimal_vertices = 100;
// Largest grid jitter (fraction of the spacing) for which every jittered quad stays simple, so that one of
// its diagonals always gives two positively oriented triangles.
constexpr double maximal_jitter = 0.3;
// A diagonal whose worse triangle has less than this fraction of the other diagonal's worse triangle area
// is replaced by the other diagonal (avoids needle triangles without biasing the choice elsewhere).
constexpr double diagonal_area_ratio = 0.5;
// The cylinder patch spans less than this angle around the axis, the sphere patch less than this polar angle
// (both in units of pi), keeping the patch a graph over its base's tangent plane.
constexpr double maximal_cylinder_angle = 0.9;
constexpr double maximal_sphere_angle = 0.9;
// Singular distances are computed up to this many grid spacings (or twice the margin): enough to select
// feature vertices with any reasonable margin, and it lets the search skip far pieces.
constexpr double singular_distance_cap = 8.0;
// Streams derived from the seed.
constexpr std::uint64_t triangulation_stream = 0;
constexpr std::uint64_t noise_stream = 1;
constexpr std::uint64_t outlier_stream = 2;

void validate(const Relief_parameters& p) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("synthetic relief: " + what); };
  if (p.motif.pieces().empty()) fail("the motif is empty");
  if (!(p.domain_max.x() > p.domain_min.x()) || !(p.domain_max.y() > p.domain_min.y())) fail("empty domain");
  if (p.target_vertices < minimal_vertices)
    fail("at least " + std::to_string(minimal_vertices) + " vertices");
  if (p.target_vertices > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 4))
    fail("too many vertices for int32 indices");
  if (!(p.height_in_edges >= 0.0) || !(p.half_width_in_edges > 0.0))
    fail("height >= 0 and half-width > 0 needed");
  if (!(p.noise >= 0.0) || !(p.tangential_noise_ratio >= 0.0)) fail("noise levels must be non-negative");
  if (!(p.scan_line_correlation_in_edges >= 0.0)) fail("the scan-line correlation must be non-negative");
  if (!(p.outlier_fraction >= 0.0 && p.outlier_fraction <= 1.0) || !(p.outlier_size_in_edges >= 0.0))
    fail("the outlier fraction must be in [0, 1] and their size non-negative");
  if (p.is_eroded && !(p.eroded_width_factor > 1.0)) fail("the eroded width factor must exceed 1");
  if (p.is_eroded && !(p.eroded_height_factor > 0.0 && p.eroded_height_factor <= 1.0))
    fail("the eroded height factor must be in (0, 1]");
  if (!(p.jitter >= 0.0 && p.jitter < maximal_jitter)) fail("the jitter must be in [0, 0.3)");
  if (!(p.resolution_in_edges >= 0.0)) fail("the resolution must be non-negative");
  if (!(p.feature_band > 0.0) || !(p.singular_margin_in_edges >= 0.0) || !(p.boundary_margin_in_edges >= 0.0))
    fail("feature band and margins must be non-negative");
  if (p.base.kind != Base_kind::plane && !(p.base.radius > 0.0)) fail("the base radius must be positive");
  const double reach_u = std::max(std::abs(p.domain_min.x()), std::abs(p.domain_max.x()));
  const double reach_v = std::max(std::abs(p.domain_min.y()), std::abs(p.domain_max.y()));
  if (p.base.kind == Base_kind::cylinder && reach_u / p.base.radius >= maximal_cylinder_angle * pi)
    fail("the domain wraps too far around the cylinder");
  if (p.base.kind == Base_kind::sphere &&
      std::hypot(reach_u, reach_v) / p.base.radius >= maximal_sphere_angle * pi)
    fail("the domain reaches too far around the sphere");
}

// Both triangles of a quad split along one diagonal, counter-clockwise in the domain.
using Quad_split = std::array<std::array<std::int32_t, 3>, 2>;

double signed_area(const std::vector<Eigen::Vector2d>& points, const std::array<std::int32_t, 3>& t) {
  const Eigen::Vector2d a = points[t[1]] - points[t[0]], b = points[t[2]] - points[t[0]];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

double smaller_area(const std::vector<Eigen::Vector2d>& points, const Quad_split& split) {
  return std::min(signed_area(points, split[0]), signed_area(points, split[1]));
}

}  // namespace

Relief_surface Relief::clean_surface() const {
  return Relief_surface(parameters.base, parameters.motif, height, half_width, parameters.profile);
}

Relief_surface Relief::input_surface() const {
  return Relief_surface(parameters.base, parameters.motif, input_height, input_half_width,
                        parameters.profile);
}

Relief generate_relief(const Relief_parameters& parameters) {
  validate(parameters);
  Relief relief;
  relief.parameters = parameters;
  const Relief_parameters& p = relief.parameters;

  // Grid: columns x rows close to the target count with near-square cells.
  const Eigen::Vector2d extent = p.domain_max - p.domain_min;
  const double aspect = extent.x() / extent.y();
  const double target = static_cast<double>(p.target_vertices);
  const std::size_t columns =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::llround(std::sqrt(target * aspect))));
  const std::size_t rows = std::max<std::size_t>(2, static_cast<std::size_t>(std::llround(target / columns)));
  const double spacing_u = extent.x() / (columns - 1), spacing_v = extent.y() / (rows - 1);
  relief.grid_columns = columns;
  relief.grid_rows = rows;
  relief.grid_spacing = std::sqrt(spacing_u * spacing_v);
  relief.height = (p.is_incised ? -1.0 : 1.0) * p.height_in_edges * relief.grid_spacing;
  relief.half_width = p.half_width_in_edges * relief.grid_spacing;
  relief.input_height = p.is_eroded ? p.eroded_height_factor * relief.height : relief.height;
  relief.input_half_width = p.is_eroded ? p.eroded_width_factor * relief.half_width : relief.half_width;

  // Jittered samples: interior points move in both directions, boundary points along the boundary only,
  // corners stay, so that the boundary is the domain's rectangle.
  Random_stream mesh_random(derive_seed(p.seed, triangulation_stream));
  const std::size_t n = columns * rows;
  relief.domain_points.resize(n);
  for (std::size_t j = 0; j < rows; ++j) {
    for (std::size_t i = 0; i < columns; ++i) {
      const double du = mesh_random.uniform(-p.jitter, p.jitter) * spacing_u;
      const double dv = mesh_random.uniform(-p.jitter, p.jitter) * spacing_v;
      const bool is_u_boundary = i == 0 || i + 1 == columns, is_v_boundary = j == 0 || j + 1 == rows;
      relief.domain_points[j * columns + i] =
          Eigen::Vector2d(p.domain_min.x() + i * spacing_u + (is_u_boundary ? 0.0 : du),
                          p.domain_min.y() + j * spacing_v + (is_v_boundary ? 0.0 : dv));
    }
  }
  // (The last row and column are set from domain_max exactly, avoiding rounding drift.)
  for (std::size_t j = 0; j < rows; ++j)
    relief.domain_points[j * columns + columns - 1].x() = p.domain_max.x();
  for (std::size_t i = 0; i < columns; ++i)
    relief.domain_points[(rows - 1) * columns + i].y() = p.domain_max.y();

  // Random diagonals.
  relief.triangles.reserve(2 * (columns - 1) * (rows - 1));
  for (std::size_t j = 0; j + 1 < rows; ++j) {
    for (std::size_t i = 0; i + 1 < columns; ++i) {
      const auto v00 = static_cast<std::int32_t>(j * columns + i), v10 = v00 + 1;
      const auto v01 = static_cast<std::int32_t>(v00 + columns), v11 = v01 + 1;
      const Quad_split main_diagonal = {{{v00, v10, v11}, {v00, v11, v01}}};
      const Quad_split other_diagonal = {{{v00, v10, v01}, {v10, v11, v01}}};
      const bool is_main = mesh_random.coin();
      const Quad_split& chosen = is_main ? main_diagonal : other_diagonal;
      const Quad_split& alternative = is_main ? other_diagonal : main_diagonal;
      const bool keep = smaller_area(relief.domain_points, chosen) >=
                        diagonal_area_ratio * smaller_area(relief.domain_points, alternative);
      const Quad_split& split = keep ? chosen : alternative;
      relief.triangles.push_back(split[0]);
      relief.triangles.push_back(split[1]);
    }
  }

  // Ground truth and the noise-free input.
  const Relief_surface clean = relief.clean_surface();
  const Relief_surface input = relief.input_surface();
  const double band = p.feature_band * relief.half_width;
  const double singular_margin = p.singular_margin_in_edges * relief.grid_spacing;
  const double boundary_margin = p.boundary_margin_in_edges * relief.grid_spacing;
  relief.clean_positions.resize(n);
  relief.clean_normals.resize(n);
  relief.directions.resize(n);
  relief.curvatures.resize(n);
  relief.signed_distances.resize(n);
  relief.singular_distances.resize(n);
  relief.boundary_distances.resize(n);
  relief.is_feature.resize(n);
  relief.smooth_input_positions.resize(n);
  relief.smooth_input_normals.resize(n);
  std::vector<Eigen::Vector3d> input_tangents(n);
  std::vector<Eigen::Vector2d> domain_directions(n);  // of the truth's direction, for the resolved curvature
  const double singular_cap = std::max(singular_distance_cap * relief.grid_spacing, 2.0 * singular_margin);
  int hint = -1;
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Vector2d& uv = relief.domain_points[v];
    const auto [distance, singular_distance] = p.motif.evaluate(uv, singular_cap, hint);
    hint = distance.piece;
    const Surface_sample s = clean.sample(uv, distance);
    domain_directions[v] = s.domain_direction;
    relief.clean_positions[v] = s.position;
    relief.clean_normals[v] = s.normal;
    relief.directions[v] = s.direction;
    relief.curvatures[v] = s.normal_curvature;
    relief.signed_distances[v] = s.signed_distance;
    relief.singular_distances[v] = singular_distance;
    const Eigen::Vector2d below = uv - p.domain_min, above = p.domain_max - uv;
    relief.boundary_distances[v] = std::min(below.minCoeff(), above.minCoeff());
    relief.is_feature[v] = std::abs(s.signed_distance) < band &&
                           relief.singular_distances[v] > singular_margin &&
                           relief.boundary_distances[v] > boundary_margin;
    if (p.is_eroded) {
      std::tie(relief.smooth_input_positions[v], relief.smooth_input_normals[v]) =
          input.position_and_normal(uv, distance);
    } else {
      relief.smooth_input_positions[v] = s.position;
      relief.smooth_input_normals[v] = s.normal;
    }
    // A deterministic tangent for the tangential noise: the base's u direction projected on the tangent
    // plane.
    const Eigen::Vector3d& normal = relief.smooth_input_normals[v];
    const Eigen::Vector3d u_direction = p.base.frame(uv).position_u;
    input_tangents[v] = (u_direction - u_direction.dot(normal) * normal).normalized();
  }

  // The curvature at the mesh's resolution: a Gaussian average along the domain direction, by the rule of
  // nine points over +-2 sigma.
  relief.resolved_curvatures = relief.curvatures;
  const double resolution = p.resolution_in_edges * relief.grid_spacing;
  if (resolution > 0.0) {
    for (std::size_t v = 0; v < n; ++v) {
      if (!relief.is_feature[v]) continue;
      const Eigen::Vector2d& uv = relief.domain_points[v];
      const Eigen::Vector2d& along = domain_directions[v];
      double sum = 0.0, weights = 0.0;
      for (int k = -4; k <= 4; ++k) {
        const double offset = 0.5 * k * resolution, weight = std::exp(-0.125 * k * k);
        sum += weight * (k == 0 ? relief.curvatures[v] : clean.sample(uv + offset * along).normal_curvature);
        weights += weight;
      }
      relief.resolved_curvatures[v] = sum / weights;
    }
  }

  // Edge lengths of the noise-free input: grid rows, grid columns and one diagonal per quad.
  std::vector<double> lengths;
  lengths.reserve(3 * n);
  const auto& x = relief.smooth_input_positions;
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i + 1 < columns; ++i)
      lengths.push_back((x[j * columns + i + 1] - x[j * columns + i]).norm());
  for (std::size_t j = 0; j + 1 < rows; ++j)
    for (std::size_t i = 0; i < columns; ++i)
      lengths.push_back((x[(j + 1) * columns + i] - x[j * columns + i]).norm());
  for (std::size_t q = 0; q < relief.triangles.size(); q += 2) {
    // The diagonal is the edge the quad's two triangles share: the first triangle's edge (2, 0) for the main
    // diagonal (v11, v00), its edge (1, 2) for the other one (v10, v01).
    const auto& t = relief.triangles[q];
    const bool is_main = relief.triangles[q + 1][0] == t[0];
    lengths.push_back(is_main ? (x[t[2]] - x[t[0]]).norm() : (x[t[2]] - x[t[1]]).norm());
  }
  double sum = 0.0;
  for (double length : lengths) sum += length;
  relief.mean_edge_length = sum / lengths.size();
  const std::size_t middle = lengths.size() / 2;
  std::nth_element(lengths.begin(), lengths.begin() + middle, lengths.end());
  relief.median_edge_length = lengths[middle];
  if (lengths.size() % 2 == 0)
    relief.median_edge_length =
        0.5 * (relief.median_edge_length + *std::max_element(lengths.begin(), lengths.begin() + middle));

  // Noise: Gaussian along the input normal, plus a smaller Gaussian in the tangent plane. With a scan-line
  // correlation the normal deviates of each grid row are filtered into an AR(1) series of unit variance.
  relief.noise_sigma = p.noise * relief.mean_edge_length;
  relief.input_positions = relief.smooth_input_positions;
  if (relief.noise_sigma > 0.0) {
    Random_stream noise_random(derive_seed(p.seed, noise_stream));
    std::vector<Eigen::Vector3d> deviates(n);
    for (std::size_t v = 0; v < n; ++v) {
      const double along_normal = noise_random.normal(), along_tangent = noise_random.normal(),
                   along_bitangent = noise_random.normal();
      deviates[v] = Eigen::Vector3d(along_normal, along_tangent, along_bitangent);
    }
    if (p.scan_line_correlation_in_edges > 0.0) {
      const double rho = std::exp(-1.0 / p.scan_line_correlation_in_edges);
      const double innovation = std::sqrt(1.0 - rho * rho);
      for (std::size_t j = 0; j < rows; ++j)
        for (std::size_t i = 1; i < columns; ++i) {
          const std::size_t v = j * columns + i;
          deviates[v].x() = rho * deviates[v - 1].x() + innovation * deviates[v].x();
        }
    }
    const double tangential_sigma = p.tangential_noise_ratio * relief.noise_sigma;
    for (std::size_t v = 0; v < n; ++v) {
      const Eigen::Vector3d& normal = relief.smooth_input_normals[v];
      const Eigen::Vector3d& tangent = input_tangents[v];
      const Eigen::Vector3d bitangent = normal.cross(tangent);
      relief.input_positions[v] +=
          relief.noise_sigma * deviates[v].x() * normal +
          tangential_sigma * (deviates[v].y() * tangent + deviates[v].z() * bitangent);
    }
  }
  // Sparse outliers along the normal, from their own stream (the Gaussian noise does not depend on them).
  relief.is_outlier.assign(n, 0);
  if (p.outlier_fraction > 0.0) {
    Random_stream outlier_random(derive_seed(p.seed, outlier_stream));
    const double size = p.outlier_size_in_edges * relief.mean_edge_length;
    for (std::size_t v = 0; v < n; ++v) {
      const bool is_outlier = outlier_random.uniform() < p.outlier_fraction;
      const double magnitude = outlier_random.uniform(0.5, 1.0) * size;
      const bool is_up = outlier_random.coin();
      if (!is_outlier) continue;
      relief.is_outlier[v] = 1;
      relief.input_positions[v] += (is_up ? magnitude : -magnitude) * relief.smooth_input_normals[v];
    }
  }
  return relief;
}

}  // namespace prominent::synthetic
