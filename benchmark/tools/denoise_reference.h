// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The denoising metric of the benchmarks (BENCHMARKS.md, "Metrics: Enhancement"; the definitions of the
// peer scorer of ../shared/tools/peer-denoise): the mean angle between corresponding face normals of a
// result and of the clean mesh (faces matched by index, degrees), and the mean distance from the result's
// vertices to the clean surface, in mean edge lengths of the clean mesh.
#ifndef PROMINENT_BENCHMARK_TOOLS_DENOISE_REFERENCE_H
#define PROMINENT_BENCHMARK_TOOLS_DENOISE_REFERENCE_H

#include "prominent/io/mesh_io.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace prominent::benchmark {

using Mesh = io::Mesh;
using Point = io::Kernel::Point_3;
constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;

Eigen::Vector3d to_eigen(const Point& p) {
  return {p.x(), p.y(), p.z()};
}

/// The flat roughness split by where the flat edges lie: beside the relief (a face touches a vertex of an
/// edge that is not flat in the truth) or away from it (4 face rings or more from such a face).
struct Roughness_bands {
  double share_beside = 0, truth_beside = 0, beside = 0;  ///< share of the flat edges, truth's and the mesh's
  double share_away = 0, truth_away = 0, away = 0;        ///< the same, away from the relief
};

/// The clean surface a result is scored against: its mesh (same faces as the input) and a distance tree.
class Reference {
 public:
  explicit Reference(Mesh clean)
      : clean_(std::move(clean)), tree_(faces(clean_).first, faces(clean_).second, clean_) {
    tree_.accelerate_distance_queries();
    double sum = 0;
    for (auto e : clean_.edges())
      sum += std::sqrt(
          CGAL::squared_distance(clean_.point(clean_.vertex(e, 0)), clean_.point(clean_.vertex(e, 1))));
    mean_edge_length_ = sum / double(clean_.number_of_edges());
    for (auto f : clean_.faces()) normals_.push_back(face_normal(clean_, f));
    std::vector<std::size_t> relief_vertices;  // the vertices of the edges that are not flat
    for (auto e : clean_.edges()) {
      if (clean_.is_border(e)) continue;
      const auto h = clean_.halfedge(e);
      const std::size_t a = std::size_t(clean_.face(h)), b = std::size_t(clean_.face(clean_.opposite(h)));
      if (angle(normals_[a], normals_[b]) < flat_angle) {
        flat_pairs_.emplace_back(a, b);
      } else {
        relief_vertices.push_back(std::size_t(clean_.source(h)));
        relief_vertices.push_back(std::size_t(clean_.target(h)));
      }
    }
    // the faces touching the relief, and each face's rings from them
    std::vector<std::uint8_t> is_relief_vertex(clean_.number_of_vertices(), 0);
    for (std::size_t v : relief_vertices) is_relief_vertex[v] = 1;
    face_rings_.assign(clean_.number_of_faces(), std::numeric_limits<int>::max());
    std::vector<std::size_t> front;
    for (auto f : clean_.faces())
      for (auto v : clean_.vertices_around_face(clean_.halfedge(f)))
        if (is_relief_vertex[std::size_t(v)] && face_rings_[std::size_t(f)] != 0) {
          face_rings_[std::size_t(f)] = 0;
          front.push_back(std::size_t(f));
        }
    for (int ring = 1; !front.empty(); ++ring) {
      std::vector<std::size_t> next;
      for (std::size_t f : front)
        for (auto g : clean_.faces_around_face(clean_.halfedge(Mesh::Face_index(Mesh::size_type(f)))))
          if (g != Mesh::null_face() && face_rings_[std::size_t(g)] > ring) {
            face_rings_[std::size_t(g)] = ring;
            next.push_back(std::size_t(g));
          }
      front.swap(next);
    }
  }

  /// the mean angle (degrees) between the normals of neighbouring faces of `mesh` where the clean
  /// surface is flat (its faces meet at less than `flat_angle` degrees): the roughness left on flat parts.
  double flat_roughness(const Mesh& mesh) const {
    std::vector<Eigen::Vector3d> normals;
    for (auto f : mesh.faces()) normals.push_back(face_normal(mesh, f));
    return mean_angle(normals);
  }
  /// the same of the clean surface.
  double clean_flat_roughness() const { return mean_angle(normals_); }

  /// the flat roughness of `mesh` and of the truth beside the relief and away from it (`Roughness_bands`).
  Roughness_bands flat_roughness_bands(const Mesh& mesh) const {
    std::vector<Eigen::Vector3d> normals;
    for (auto f : mesh.faces()) normals.push_back(face_normal(mesh, f));
    Roughness_bands bands;
    std::size_t beside = 0, away = 0;
    for (const auto& [a, b] : flat_pairs_) {
      const int rings = std::min(face_rings_[a], face_rings_[b]);
      const double ours = angle(normals[a], normals[b]), truth = angle(normals_[a], normals_[b]);
      if (rings == 0) {
        ++beside, bands.beside += ours, bands.truth_beside += truth;
      } else if (rings >= 4) {
        ++away, bands.away += ours, bands.truth_away += truth;
      }
    }
    const double all = double(std::max<std::size_t>(flat_pairs_.size(), 1));
    bands.share_beside = double(beside) / all;
    bands.share_away = double(away) / all;
    if (beside > 0) bands.beside /= double(beside), bands.truth_beside /= double(beside);
    if (away > 0) bands.away /= double(away), bands.truth_away /= double(away);
    return bands;
  }

  /// mean angle (degrees) between the face normals of `mesh` and the clean ones.
  double normal_error(const Mesh& mesh) const {
    double sum = 0;
    std::size_t k = 0;
    for (auto f : mesh.faces()) {
      const Eigen::Vector3d n = face_normal(mesh, f);
      sum += std::acos(std::clamp(n.dot(normals_[k++]), -1.0, 1.0)) * degrees_per_radian;
    }
    return sum / double(mesh.number_of_faces());
  }

  /// mean distance from the vertices of `mesh` to the clean surface, in mean edge lengths.
  double distance_error(const Mesh& mesh) const {
    double sum = 0;
    for (auto v : mesh.vertices()) sum += std::sqrt(tree_.squared_distance(mesh.point(v)));
    return sum / double(mesh.number_of_vertices()) / mean_edge_length_;
  }

 private:
  static constexpr double flat_angle = 1;  ///< degrees

  static double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * degrees_per_radian;
  }

  double mean_angle(const std::vector<Eigen::Vector3d>& normals) const {
    double sum = 0;
    for (const auto& [a, b] : flat_pairs_) sum += angle(normals[a], normals[b]);
    return flat_pairs_.empty() ? 0. : sum / double(flat_pairs_.size());
  }

  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<io::Kernel, Primitive>>;

  static Eigen::Vector3d face_normal(const Mesh& mesh, Mesh::Face_index f) {
    auto h = mesh.halfedge(f);
    const Eigen::Vector3d a = to_eigen(mesh.point(mesh.source(h))), b = to_eigen(mesh.point(mesh.target(h))),
                          c = to_eigen(mesh.point(mesh.target(mesh.next(h))));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    return n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
  }

  Mesh clean_;
  Tree tree_;
  double mean_edge_length_ = 1;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<std::pair<std::size_t, std::size_t>> flat_pairs_;  ///< neighbouring faces, flat when clean
  std::vector<int> face_rings_;  ///< per face: face rings from a face touching the relief (0: touching)
};

}  // namespace prominent::benchmark

#endif  // PROMINENT_BENCHMARK_TOOLS_DENOISE_REFERENCE_H
