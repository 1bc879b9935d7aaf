// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The bilateral normal filtering baseline of the enhancement benchmarks (issue 11): the local iterative
// scheme of Zheng, Fu, Au, Tai, "Bilateral normal filtering for mesh denoising" (IEEE TVCG 2011), written
// here after the paper, then the vertex update of Sun, Rosin, Martin, Langbein, "Fast and effective
// feature-preserving mesh denoising" (IEEE TVCG 2007).
//
// Normal stage: the face normals are filtered on the input's geometry (its face centroids c and areas A
// stay those of the input), each iteration replacing every normal by the normalised sum over the other
// faces j sharing a vertex with face i (the face's own normal is not in the sum) of
//     A_j exp(-|c_i - c_j|^2 / (2 sigma_s^2)) exp(-|n_i - n_j|^2 / (2 sigma_r^2)) n_j,
// with the previous iteration's normals; sigma_s is the mean distance between the centroids of faces
// sharing an edge. Vertex stage: each free vertex x moves by the mean over its faces f of
// n_f (n_f . (c_f - x)), c_f the current centroid, so that every face turns towards its filtered normal.
// Border vertices stay where they are (as the benchmark's Taubin baseline keeps them).
#ifndef PROMINENT_BENCHMARK_TOOLS_BILATERAL_NORMAL_FILTER_H
#define PROMINENT_BENCHMARK_TOOLS_BILATERAL_NORMAL_FILTER_H

#include "prominent/io/mesh_io.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace prominent::benchmark {

/// A triangle mesh as index arrays, with the input geometry the normal stage works on.
class Bilateral_normal_filter {
 public:
  explicit Bilateral_normal_filter(const io::Mesh& mesh) {
    const std::size_t n = mesh.number_of_vertices();
    input_.resize(n);
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      input_[std::size_t(v)] = Eigen::Vector3d(p.x(), p.y(), p.z());
    }
    is_border_.assign(n, 0);
    for (auto v : mesh.vertices()) is_border_[std::size_t(v)] = mesh.is_border(v) ? 1 : 0;
    for (auto f : mesh.faces()) {
      std::array<std::size_t, 3> t{};
      int k = 0;
      for (auto v : vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = std::size_t(v);
      triangles_.push_back(t);
    }
    const std::size_t m = triangles_.size();
    // the faces around each vertex, then each face's neighbours: the faces sharing a vertex with it
    vertex_faces_.assign(n, {});
    for (std::size_t f = 0; f < m; ++f)
      for (std::size_t v : triangles_[f]) vertex_faces_[v].push_back(f);
    neighbours_.assign(m, {});
    for (std::size_t f = 0; f < m; ++f) {
      auto& list = neighbours_[f];
      for (std::size_t v : triangles_[f])
        list.insert(list.end(), vertex_faces_[v].begin(), vertex_faces_[v].end());
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      list.erase(std::find(list.begin(), list.end(), f));  // N_i: the others
    }
    centroids_.resize(m);
    areas_.resize(m);
    input_normals_.resize(m);
    for (std::size_t f = 0; f < m; ++f) {
      centroids_[f] = centroid(input_, f);
      const Eigen::Vector3d cross = cross_product(input_, f);
      areas_[f] = 0.5 * cross.norm();
      input_normals_[f] = cross.norm() > 0 ? Eigen::Vector3d(cross.normalized()) : Eigen::Vector3d::UnitZ();
    }
    // sigma_s: the mean centroid distance over the face pairs sharing an edge
    double sum = 0;
    std::size_t count = 0;
    for (auto e : mesh.edges()) {
      if (mesh.is_border(e)) continue;
      const auto h = mesh.halfedge(e);
      sum += (centroids_[std::size_t(mesh.face(h))] - centroids_[std::size_t(mesh.face(mesh.opposite(h)))])
                 .norm();
      ++count;
    }
    centroid_spacing_ = count > 0 ? sum / double(count) : 1.0;
  }

  /// the mean distance between the centroids of faces sharing an edge (the default sigma_s).
  double centroid_spacing() const { return centroid_spacing_; }
  /// the input's unit face normals, in face order.
  const std::vector<Eigen::Vector3d>& input_normals() const { return input_normals_; }
  /// the input's vertex positions, in vertex order.
  const std::vector<Eigen::Vector3d>& input_positions() const { return input_; }

  /// filters `normals` (one per face) once in place: one iteration of the normal stage.
  void filter_normals(std::vector<Eigen::Vector3d>& normals, double sigma_s, double sigma_r) const {
    const double spatial = 1 / (2 * sigma_s * sigma_s), range = 1 / (2 * sigma_r * sigma_r);
    std::vector<Eigen::Vector3d> next(normals.size());
    for (std::size_t i = 0; i < normals.size(); ++i) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t j : neighbours_[i]) {
        const double w = areas_[j] * std::exp(-(centroids_[i] - centroids_[j]).squaredNorm() * spatial -
                                              (normals[i] - normals[j]).squaredNorm() * range);
        sum += w * normals[j];
      }
      next[i] = sum.norm() > 0 ? Eigen::Vector3d(sum.normalized()) : normals[i];
    }
    normals.swap(next);
  }

  /// moves the free vertices of `positions` `iterations` times so that the faces fit `normals`.
  void fit_vertices(std::vector<Eigen::Vector3d>& positions, const std::vector<Eigen::Vector3d>& normals,
                    int iterations) const {
    std::vector<Eigen::Vector3d> current(triangles_.size());
    for (int k = 0; k < iterations; ++k) {
      for (std::size_t f = 0; f < triangles_.size(); ++f) current[f] = centroid(positions, f);
      for (std::size_t v = 0; v < positions.size(); ++v) {
        if (is_border_[v] || vertex_faces_[v].empty()) continue;
        Eigen::Vector3d move = Eigen::Vector3d::Zero();
        for (std::size_t f : vertex_faces_[v]) move += normals[f] * normals[f].dot(current[f] - positions[v]);
        positions[v] += move / double(vertex_faces_[v].size());
      }
    }
  }

 private:
  Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& x, std::size_t f) const {
    const auto& t = triangles_[f];
    return (x[t[0]] + x[t[1]] + x[t[2]]) / 3;
  }
  Eigen::Vector3d cross_product(const std::vector<Eigen::Vector3d>& x, std::size_t f) const {
    const auto& t = triangles_[f];
    return (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
  }

  std::vector<Eigen::Vector3d> input_;
  std::vector<std::uint8_t> is_border_;
  std::vector<std::array<std::size_t, 3>> triangles_;
  std::vector<std::vector<std::size_t>> vertex_faces_, neighbours_;
  std::vector<Eigen::Vector3d> centroids_, input_normals_;
  std::vector<double> areas_;
  double centroid_spacing_ = 1;
};

}  // namespace prominent::benchmark

#endif  // PROMINENT_BENCHMARK_TOOLS_BILATERAL_NORMAL_FILTER_H
