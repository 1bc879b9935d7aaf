// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "core/planar_regions.h"

#include "core/parallel.h"
#include "core/quadric_fit.h"

#include <prominent/core/constants.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace prominent::internal {

namespace {

constexpr Index no_face = std::numeric_limits<Index>::max();
// labels of the faces: a region's index, or one of these
constexpr std::int64_t unassigned = -1;
constexpr std::int64_t left_over = -2;  // grown into a region too small: joinable, but no seed
// the plane of a growing region is refitted each time the region doubles, from this size on
constexpr std::size_t first_refit = 16;

/// returns, per face, the faces across its three edges (`no_face` on a border).
std::vector<std::array<Index, 3>> edge_adjacent_faces(const Array_mesh& mesh, int threads) {
  std::vector<std::array<Index, 3>> adjacent(mesh.triangles.size(), {no_face, no_face, no_face});
  parallel_for_each_index(mesh.triangles.size(), threads, {}, [&](std::size_t face) {
    const Index f = Index(face);
    const auto& t = mesh.triangles[f];
    for (int e = 0; e < 3; ++e) {
      const Index u = t[e], v = t[(e + 1) % 3];
      for (Index k = mesh.face_offsets[u]; k < mesh.face_offsets[u + 1]; ++k) {
        const Index g = mesh.vertex_faces[k];
        if (g == f) continue;
        const auto& s = mesh.triangles[g];
        if (s[0] == v || s[1] == v || s[2] == v) {
          adjacent[f][e] = g;
          break;
        }
      }
    }
  });
  return adjacent;
}

/// The first and second moments of a set of points about `origin` (a point near them, so that the
/// covariance does not cancel digits on a scan far from the coordinates' origin), and the plane through them.
struct Moments {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  double count = 0;

  void add(const Eigen::Vector3d& point) {
    const Eigen::Vector3d p = point - origin;
    sum += p;
    outer += p * p.transpose();
    ++count;
  }
  /// sets `centre` and `normal` (turned to the side of `normal`'s old value) to the least-squares plane.
  void plane(Eigen::Vector3d& centre, Eigen::Vector3d& normal) const {
    const Eigen::Vector3d mean = sum / count;
    const Eigen::Matrix3d covariance = outer / count - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    if (eigen.info() != Eigen::Success || !eigen.eigenvectors().allFinite()) return;
    Eigen::Vector3d fitted = eigen.eigenvectors().col(0);
    if (fitted.dot(normal) < 0) fitted = -fitted;
    centre = origin + mean;
    normal = fitted;
  }
};

/// How far the quadric fitted to a region's input departs from a plane, two standard errors included.
struct Departure {
  double height = std::numeric_limits<double>::infinity();  ///< largest offset, mesh units
  double slope = std::numeric_limits<double>::infinity();   ///< largest angle between the normals, radians
};

/// returns how far the quadric fitted to the heights of `input` at `vertices` over the plane (`centre`,
/// `normal`) departs from its own best plane over them: what putting them onto a plane takes away.
Departure quadric_departure(const std::vector<Index>& vertices, const std::vector<Eigen::Vector3d>& input,
                            const Eigen::Vector3d& centre, const Eigen::Vector3d& normal) {
  Departure departure;
  const std::size_t n = vertices.size();
  if (n < 2 * minimal_quadric_points) return departure;
  const Eigen::Vector3d seed =
      std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d a = normal.cross(seed).normalized(), b = normal.cross(a);
  double scale = 0;
  for (Index v : vertices) scale = std::max(scale, (input[v] - centre).norm());
  if (!(scale > 0) || !std::isfinite(scale)) return departure;
  using Row = Eigen::Matrix<double, 6, 1>;
  std::vector<Row> rows(n);
  std::vector<double> heights(n);
  Eigen::Matrix<double, 6, 6> normal_matrix = Eigen::Matrix<double, 6, 6>::Zero();
  Row right = Row::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d d = (input[vertices[k]] - centre) / scale;
    const double x = d.dot(a), y = d.dot(b);
    rows[k] = quadric_monomials(x, y);
    heights[k] = d.dot(normal);
    normal_matrix += rows[k] * rows[k].transpose();
    right += rows[k] * heights[k];
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(normal_matrix);
  if (solver.info() != Eigen::Success) return departure;
  const Row coefficients = solver.solve(right);
  double squares = 0;
  for (std::size_t k = 0; k < n; ++k) squares += std::pow(heights[k] - rows[k].dot(coefficients), 2);
  const Eigen::Matrix3d covariance =
      squares / double(n - 6) *
      solver.solve(Eigen::Matrix<double, 6, 6>::Identity()).bottomRightCorner<3, 3>();
  const Eigen::Vector3d curvature = coefficients.tail<3>();
  // the quadric's second-order part less its best plane over the region, Q c - [1 x y] P c, with P the
  // least-squares plane of each second-order monomial: linear in c, so its standard error follows from c's
  Eigen::Matrix3d plane_matrix = Eigen::Matrix3d::Zero(), plane_right = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    plane_matrix += rows[k].head<3>() * rows[k].head<3>().transpose();
    plane_right += rows[k].head<3>() * rows[k].tail<3>().transpose();
  }
  const Eigen::Matrix3d planes = plane_matrix.ldlt().solve(plane_right);
  double height = 0, slope = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = rows[k](1), y = rows[k](2);
    const Eigen::RowVector3d offset = rows[k].tail<3>().transpose() - rows[k].head<3>().transpose() * planes;
    height =
        std::max(height, std::abs(offset.dot(curvature)) +
                             2 * std::sqrt(std::max(0.0, double(offset * covariance * offset.transpose()))));
    Eigen::Matrix<double, 2, 3> gradient;
    gradient << 2 * x, y, 0, 0, x, 2 * y;
    gradient -= planes.bottomRows<2>();
    const Eigen::Matrix2d spread = gradient * covariance * gradient.transpose();
    const double largest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(spread, Eigen::EigenvaluesOnly)
                               .eigenvalues()
                               .maxCoeff();
    slope = std::max(slope, (gradient * curvature).norm() + 2 * std::sqrt(std::max(0.0, largest)));
  }
  if (std::isfinite(height) && std::isfinite(slope)) {
    departure.height = height * scale;
    departure.slope = std::atan(slope);
  }
  return departure;
}

}  // namespace

Plane_snap_result snap_planar_regions(const Array_mesh& mesh, std::vector<Eigen::Vector3d>& points,
                                      const std::vector<Eigen::Vector3d>& input,
                                      const std::vector<std::uint8_t>& is_constrained,
                                      const Plane_snap_parameters& parameters) {
  Plane_snap_result result;
  const std::size_t faces = mesh.triangles.size();
  if (!(parameters.noise > 0) || faces == 0) return result;
  const auto adjacent = edge_adjacent_faces(mesh, parameters.threads);
  std::vector<Eigen::Vector3d> normals(faces);
  parallel_for_each_index(faces, parameters.threads, {}, [&](std::size_t f) {
    normals[f] = unit_or_zero(face_area_normal(mesh, points, Index(f)));
  });

  // seeds from the smoothest faces: the least mean difference to the normals across their edges
  std::vector<double> roughness(faces, std::numeric_limits<double>::infinity());
  parallel_for_each_index(faces, parameters.threads, {}, [&](std::size_t f) {
    if (normals[f].isZero()) return;
    double sum = 0;
    int count = 0;
    for (Index g : adjacent[f]) {
      if (g == no_face || normals[g].isZero()) continue;
      sum += 1 - normals[f].dot(normals[g]);
      ++count;
    }
    if (count > 0) roughness[f] = sum / count;
  });
  std::vector<Index> order(faces);
  std::iota(order.begin(), order.end(), Index(0));
  std::stable_sort(order.begin(), order.end(), [&](Index f, Index g) { return roughness[f] < roughness[g]; });

  const double cosine = std::cos(parameters.growth_angle * pi / 180);
  const double distance = parameters.growth_distance * parameters.noise;
  std::vector<std::int64_t> label(faces, unassigned);
  std::vector<std::int64_t> vertex_stamp(mesh.size(), -1);
  struct Region {
    std::vector<Index> faces;  // grown, then filled
    std::size_t grown = 0;     // the faces grown
    Eigen::Vector3d centre, normal;
  };
  std::vector<Region> regions;
  std::int64_t attempt = 0;
  for (Index s : order) {
    if (label[s] != unassigned || !std::isfinite(roughness[s])) continue;
    ++attempt;
    const std::int64_t id = std::int64_t(regions.size());
    Region region;
    region.centre =
        (points[mesh.triangles[s][0]] + points[mesh.triangles[s][1]] + points[mesh.triangles[s][2]]) / 3;
    region.normal = normals[s];
    Moments moments;
    moments.origin = region.centre;
    const auto add = [&](Index f) {
      label[f] = id;
      region.faces.push_back(f);
      for (Index v : mesh.triangles[f])
        if (vertex_stamp[v] != attempt) {
          vertex_stamp[v] = attempt;
          moments.add(points[v]);
        }
    };
    add(s);
    std::size_t refit = first_refit;
    for (std::size_t next = 0; next < region.faces.size(); ++next) {
      for (Index g : adjacent[region.faces[next]]) {
        // a face folded over by noise along the surface faces against the plane: it joins too, to be unfolded
        if (g == no_face || label[g] >= 0 || std::abs(normals[g].dot(region.normal)) <= cosine) continue;
        bool is_near = true;
        for (Index v : mesh.triangles[g])
          is_near = is_near && std::abs((points[v] - region.centre).dot(region.normal)) < distance;
        if (!is_near) continue;
        add(g);
        if (region.faces.size() >= refit) {
          moments.plane(region.centre, region.normal);
          refit *= 2;
        }
      }
    }
    // the faces the growth went around whose vertices are all the region's (folded over, or turned by the
    // noise) are holes in it: filled, and left out of the region's test (`grown`)
    region.grown = region.faces.size();
    for (int pass = 0; pass < parameters.fill_passes; ++pass) {
      const std::size_t size = region.faces.size();
      for (std::size_t k = 0; k < size; ++k)
        for (Index g : adjacent[region.faces[k]]) {
          if (g == no_face || label[g] >= 0) continue;
          bool is_enclosed = true;
          for (Index v : mesh.triangles[g]) is_enclosed = is_enclosed && vertex_stamp[v] == attempt;
          if (is_enclosed) add(g);
        }
      if (region.faces.size() == size) break;
    }
    if (region.grown < parameters.minimal_faces) {
      for (Index f : region.faces) label[f] = left_over;
      continue;
    }
    moments.plane(region.centre, region.normal);
    regions.push_back(std::move(region));
  }

  // the test on the input
  std::vector<std::uint8_t> is_flat(regions.size(), 0);
  std::vector<Index> vertices;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    vertices.clear();
    ++attempt;
    for (Index f : regions[r].faces)
      for (Index v : mesh.triangles[f])
        if (vertex_stamp[v] != attempt) {
          vertex_stamp[v] = attempt;
          vertices.push_back(v);
        }
    // flat: the plane takes away less height than the noise, and turns no normal by more than the
    // filtered normals already stray from it on average
    const Departure departure = quadric_departure(vertices, input, regions[r].centre, regions[r].normal);
    double stray = 0;
    for (std::size_t k = 0; k < regions[r].grown; ++k)
      stray += std::acos(std::clamp(std::abs(normals[regions[r].faces[k]].dot(regions[r].normal)), 0.0, 1.0));
    stray /= double(regions[r].grown);
    is_flat[r] = departure.height < parameters.flatness * parameters.noise && departure.slope < stray;
    ++(is_flat[r] ? result.number_of_regions : result.number_of_rejected);
  }
  if (result.number_of_regions == 0) return result;
  // the vertices whose faces all lie in one flat region go onto its plane
  const std::size_t n = mesh.size();
  std::vector<Eigen::Vector3d> moves(n, Eigen::Vector3d::Zero());
  std::vector<std::uint8_t> is_moved(n, 0);
  std::vector<std::int64_t> inside_of(n, -1);  // the flat region whose plane the vertex is put on
  std::vector<Index> front;
  for (Index v = 0; v < n; ++v) {
    constexpr std::int64_t none = -1;
    std::int64_t common = none;
    bool is_inside = mesh.face_offsets[v + 1] > mesh.face_offsets[v] && !is_constrained[v];
    for (Index k = mesh.face_offsets[v]; k < mesh.face_offsets[v + 1] && is_inside; ++k) {
      const std::int64_t l = label[mesh.vertex_faces[k]];
      if (l < 0 || !is_flat[std::size_t(l)] || (common != none && l != common)) is_inside = false;
      common = l;
    }
    if (!is_inside) continue;
    const Region& region = regions[std::size_t(common)];
    inside_of[v] = common;
    moves[v] = -(points[v] - region.centre).dot(region.normal) * region.normal;
    is_moved[v] = 1;
    front.push_back(v);
  }
  // the filter's waviness, which the plane removed inside, is shared by the vertices beside the region (the
  // foot of a step): they take the mean move of their neighbours one ring in, fading to none over
  // `extension_rings` rings, so that no kink is left at the region's border
  std::vector<Eigen::Vector3d> sums(n, Eigen::Vector3d::Zero());
  std::vector<int> counts(n, 0);
  for (int ring = 1; ring <= parameters.extension_rings && !front.empty(); ++ring) {
    std::vector<Index> next;
    for (Index v : front)
      for (Index k = mesh.neighbor_offsets[v]; k < mesh.neighbor_offsets[v + 1]; ++k) {
        const Index u = mesh.neighbors[k];
        if (is_moved[u] || is_constrained[u]) continue;
        if (counts[u] == 0) next.push_back(u);
        sums[u] += moves[v];
        ++counts[u];
      }
    // the move falls linearly, from 1 inside to 0 at `extension_rings` + 1 rings out
    const double ratio =
        double(parameters.extension_rings + 1 - ring) / double(parameters.extension_rings + 2 - ring);
    for (Index u : next) {
      moves[u] = ratio * sums[u] / double(counts[u]);
      is_moved[u] = 1;
    }
    front.swap(next);
  }
  for (Index v = 0; v < n; ++v)
    if (is_moved[v]) {
      points[v] += moves[v];
      ++result.number_of_snapped;
    }
  // faces folded over inside a flat region: noise along the surface turns some to face against the plane,
  // and no move along the normals undoes that. The region's vertices now lie on its plane, so the folds are
  // undone in it: each inside vertex of a folded face goes to the centroid of its neighbours, on the plane,
  // the vertices around the folds still left joining at the next pass
  const auto is_folded = [&](Index f) {
    const std::int64_t l = label[f];
    return l >= 0 && is_flat[std::size_t(l)] &&
           face_area_normal(mesh, points, f).dot(regions[std::size_t(l)].normal) <= 0;
  };
  std::vector<Index> work;
  std::vector<int> work_stamp(n, -1);
  const auto join = [&](Index u, int pass) {  // an inside vertex joins the work of a pass once
    if (inside_of[u] >= 0 && work_stamp[u] != pass) {
      work_stamp[u] = pass;
      work.push_back(u);
    }
  };
  for (Index f = 0; f < faces; ++f) {
    if (!is_folded(f)) continue;
    ++result.number_of_folded;
    for (Index v : mesh.triangles[f]) join(v, 0);
  }
  for (int pass = 1; pass <= parameters.unfold_passes && !work.empty(); ++pass) {
    for (Index v : work) {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (Index k = mesh.neighbor_offsets[v]; k < mesh.neighbor_offsets[v + 1]; ++k)
        centroid += points[mesh.neighbors[k]];
      centroid /= double(mesh.neighbor_offsets[v + 1] - mesh.neighbor_offsets[v]);
      const Region& region = regions[std::size_t(inside_of[v])];
      points[v] = centroid - (centroid - region.centre).dot(region.normal) * region.normal;
    }
    // the next pass: the inside vertices of the faces still folded, and their inside neighbours
    std::vector<Index> moved;
    moved.swap(work);
    for (Index v : moved)
      for (Index k = mesh.face_offsets[v]; k < mesh.face_offsets[v + 1]; ++k) {
        const Index f = mesh.vertex_faces[k];
        if (!is_folded(f)) continue;
        for (Index u : mesh.triangles[f]) {
          join(u, pass);
          for (Index j = mesh.neighbor_offsets[u]; j < mesh.neighbor_offsets[u + 1]; ++j)
            join(mesh.neighbors[j], pass);
        }
      }
  }
  for (Index f = 0; f < faces && result.number_of_folded > 0; ++f)
    if (is_folded(f)) ++result.number_of_still_folded;
  result.plane_normals.assign(faces, Eigen::Vector3d::Zero());
  for (Index f = 0; f < faces; ++f)
    if (label[f] >= 0 && is_flat[std::size_t(label[f])])
      result.plane_normals[f] = regions[std::size_t(label[f])].normal;
  return result;
}

}  // namespace prominent::internal
