// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_TEST_SUPPORT_TEST_MESHES_H
#define PROMINENT_TEST_SUPPORT_TEST_MESHES_H

// Analytic test surfaces built in code: subdivided spheres and jittered, irregularly triangulated
// parametric patches, as polygon soups that any mesh model can be built from.

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace prominent::test {

struct Soup {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<Eigen::Vector2d> parameters;  ///< (u, v) of each point for parametric patches
};

/// adds the quad a b c d (counter-clockwise) as two triangles, split along a-c if `is_split_at_a`, or b-d.
inline void add_quad(Soup& soup, std::size_t a, std::size_t b, std::size_t c, std::size_t d,
                     bool is_split_at_a) {
  if (is_split_at_a) {
    soup.triangles.push_back({a, b, c});
    soup.triangles.push_back({a, c, d});
  } else {
    soup.triangles.push_back({a, b, d});
    soup.triangles.push_back({b, c, d});
  }
}

/// returns a sphere of `radius` (outward orientation): an icosahedron subdivided `levels` times.
inline Soup make_sphere(double radius, int levels) {
  const double t = (1 + std::sqrt(5.)) / 2;
  Soup soup;
  soup.points = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  soup.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& p : soup.points) p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoints;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      soup.points.push_back((soup.points[a] + soup.points[b]).normalized());
      return midpoints[key] = soup.points.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> finer;
    for (const auto& tr : soup.triangles) {
      const std::size_t ab = midpoint(tr[0], tr[1]), bc = midpoint(tr[1], tr[2]), ca = midpoint(tr[2], tr[0]);
      finer.push_back({tr[0], ab, ca});
      finer.push_back({tr[1], bc, ab});
      finer.push_back({tr[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    soup.triangles = std::move(finer);
  }
  for (auto& p : soup.points) p *= radius;
  return soup;
}

/// returns the patch `surface(u, v)` over [u0,u1]x[v0,v1] sampled on an n x n grid jittered by `jitter`
/// cells, each cell split along a random diagonal (seeded); orientation follows du x dv.
inline Soup make_patch(const std::function<Eigen::Vector3d(double, double)>& surface, double u0, double u1,
                       double v0, double v1, int n, double jitter = 0.2, unsigned seed = 7) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  std::bernoulli_distribution diagonal(0.5);
  Soup soup;
  const double du = (u1 - u0) / n, dv = (v1 - v0) / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && i < n && j > 0 && j < n;
      const double u = u0 + (i + (inner ? offset(random) : 0.)) * du;
      const double v = v0 + (j + (inner ? offset(random) : 0.)) * dv;
      soup.points.push_back(surface(u, v));
      soup.parameters.emplace_back(u, v);
    }
  auto id = [n](int i, int j) { return std::size_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      add_quad(soup, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1), diagonal(random));
    }
  return soup;
}

/// returns an (n x n)-vertex grid of spacing 1 centred at the origin, in-plane jitter of +-`jitter`,
/// random diagonals (seeded), counter-clockwise seen from +z, lifted to z = height(x, y).
inline Soup make_height_field(int n, double jitter, unsigned seed,
                              const std::function<double(double, double)>& height) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  std::bernoulli_distribution flip(0.5);
  Soup soup;
  const double half = 0.5 * (n - 1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = i - half + offset(rng), y = j - half + offset(rng);
      soup.points.emplace_back(x, y, height(x, y));
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const std::size_t a = std::size_t(j * n + i);
      add_quad(soup, a, a + 1, a + std::size_t(n) + 1, a + std::size_t(n), flip(rng));
    }
  return soup;
}

/// adds to the heights of an (n x n) `make_height_field` noise of `sigma` correlated along its rows (x)
/// over `correlation` vertices, as a line scanner's (AR(1)), and independent across them.
inline void add_scan_line_noise(Soup& soup, int n, double sigma, double correlation, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal(0, 1);
  const double rho = std::exp(-1 / correlation);
  for (int j = 0; j < n; ++j) {
    double deviate = normal(random);
    for (int i = 0; i < n; ++i) {
      if (i > 0) deviate = rho * deviate + std::sqrt(1 - rho * rho) * normal(random);
      soup.points[std::size_t(j * n + i)].z() += sigma * deviate;
    }
  }
}

/// writes `soup` as an OFF file at `path`.
inline void write_off(const Soup& soup, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << soup.points.size() << ' ' << soup.triangles.size() << " 0\n";
  for (const auto& p : soup.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& t : soup.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

/// the kernel of the points of `Mesh`.
template <typename Mesh>
using Kernel_of = typename CGAL::Kernel_traits<typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type>::Kernel;

/// builds a mesh of type Mesh (Surface_mesh, Polyhedron_3, any kernel) from `soup`, keeping the point
/// order; `transform`, when given, moves every point first.
template <typename Mesh>
Mesh build_mesh(const Soup& soup,
                const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& transform = {}) {
  using Point = typename boost::property_traits<
      typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  for (const Eigen::Vector3d& p : soup.points) {
    const Eigen::Vector3d q = transform ? transform(p) : p;
    points.emplace_back(q.x(), q.y(), q.z());
  }
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : soup.triangles) polygons.push_back({t[0], t[1], t[2]});
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

}  // namespace prominent::test

#endif  // PROMINENT_TEST_SUPPORT_TEST_MESHES_H
