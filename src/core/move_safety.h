// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_MOVE_SAFETY_H
#define PROMINENT_SRC_CORE_MOVE_SAFETY_H

// The safety check of the enhancement steps (doc/method.md §8): a batch of vertex moves (computed all from
// the old positions, Jacobi style) is applied except where a move would tangle the mesh further around its
// vertex, decided with CGAL's exact predicates. The defects are folded faces and intersecting pairs of faces.
// A vertex whose move adds more defects around it than it removes is held back (keeps its old position), and
// the check is repeated around it until no moving vertex adds any; the all-old configuration adds none, so
// this terminates. The decisions do not depend on the order of the work, hence not on the number of threads.
// Connectivity is never touched.
//
// [ours] On noisy scans a face's own normal can be tens of degrees off the surface and, with noise along
// the surface, faces are folded over. A face is folded when it faces against the surface, the surface
// being its mollified input normal (the mean of the input normals of the faces around its vertices) or
// the filtered normals given by `set_surface_normals`. Two stricter rules of earlier versions (no face may
// turn against its own input normal, none may tilt beyond 60 degrees from the mollified normal) kept folded
// faces folded and held back most vertices at noise along the surface (benchmark/RESULTS-enhance.md,
// "Folded faces").
//
// The score of a moving vertex is the sum, over its faces and over the candidate pairs with a face of its
// own, of +1 for a defect the moves create and -1 for one they remove. [ours] Where the mesh is not tangled,
// nothing can be removed, so this is the rule of earlier versions: no face may fold and no new pair may
// intersect. Where noise along the surface has tangled it, the rule of earlier versions, that no pair may
// newly intersect, held back the untangling moves themselves, since the moves that separate overlapping
// faces touch others on the way (benchmark/RESULTS-enhance.md, "Trading defects"). The score is a
// vertex's own: a pair counts for each of its moving vertices, so the mesh's total count of defects is not
// bound to fall, though it did in every measured case. A move that makes a face degenerate (or turns it by
// exactly a right angle, which the same exact test cannot tell apart) is always refused.
//
// Self-intersections are searched between a face and the faces of its 2-ring that share at most a vertex:
// the moves of one step are a fraction of an edge length, so a new contact can only arise between faces
// that are that close.

#include <prominent/core/array_mesh.h>
#include "core/parallel.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace prominent::internal {

/// Applies batches of vertex moves to a mesh without tangling it further (folded faces, self-intersections).
class Move_safety {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_3;
  using Triangle = Kernel::Triangle_3;
  using Segment = Kernel::Segment_3;

 public:
  /// prepares the candidate face pairs of `flat` (its connectivity; positions are passed to `apply`).
  Move_safety(const Array_mesh& flat, int threads) : flat_(flat), threads_(threads) {
    build_pairs();
    const std::size_t m = flat.triangles.size();
    reference_normals_.resize(m);
    reference_orientations_.resize(m);
    for (Index f = 0; f < m; ++f) {
      reference_normals_[f] = unit_normal(flat.points, f);
      reference_orientations_[f] = orientation_against(flat.points, f, reference_normals_[f]);
    }
    // the mollified reference: the mean of the input unit normals of the faces around the face's vertices
    surface_normals_.resize(m);
    surface_orientations_.resize(m);
    parallel_for_each_index(m, threads, {}, [&](std::size_t f) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (Index i : flat.triangles[f])
        for (Index k = flat.face_offsets[i]; k < flat.face_offsets[i + 1]; ++k)
          sum += reference_normals_[flat.vertex_faces[k]];
      const double length = sum.norm();
      surface_normals_[f] =
          length > 0 && std::isfinite(length) ? Eigen::Vector3d(sum / length) : Eigen::Vector3d::Zero();
      surface_orientations_[f] = orientation_against(flat.points, Index(f), surface_normals_[f]);
    });
  }

  /// makes `normals` (one unit normal per face, zero for none) the surface the faces must keep facing along,
  /// in place of the mollified input normals: a better estimate of the surface where one is known, as the
  /// filtered normals of the normal filter, which noise along the surface does not turn as it turns the
  /// input's faces. The orientations are those of the faces of the input.
  void set_surface_normals(const std::vector<Eigen::Vector3d>& normals) {
    const std::size_t m = flat_.triangles.size();
    parallel_for_each_index(m, threads_, {}, [&](std::size_t f) {
      surface_normals_[f] = normals[f];
      surface_orientations_[f] = orientation_against(flat_.points, Index(f), surface_normals_[f]);
    });
  }

  /// applies the moves `proposed` (new positions, equal to `points` where a vertex does not move) to
  /// `points`, holding back the vertices whose move would add defects around them (more folded faces and
  /// intersecting pairs created than removed) or make a face degenerate; sets `is_held_back[i]` for those
  /// and returns how many there were.
  std::size_t apply(std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& proposed,
                    std::vector<std::uint8_t>& is_held_back) {
    const std::size_t n = flat_.size(), m = flat_.triangles.size();
    // the working arrays are kept from one call to the next: at 1M vertices the per-pair ones take 40 MB
    // each, which a fresh allocation would have the kernel map and zero at every call
    std::vector<std::uint8_t>& is_dirty = assigned(scratch_.is_dirty, m);
    for (Index f = 0; f < m; ++f)
      for (Index i : flat_.triangles[f])
        if (proposed[i] != points[i]) is_dirty[f] = 1;
    // per face and per candidate pair, the change of its defect from `points` to `proposed`. A pair that
    // does not intersect after the moves changes by -1 or 0, depending on whether it did before: that is
    // only decided (`is_undecided`) for the pairs around a vertex that would otherwise be held back.
    std::vector<std::int8_t>& fold_change = assigned(scratch_.fold_change, m);
    std::vector<std::int8_t>& pair_change = assigned(scratch_.pair_change, pairs_.size());
    std::vector<std::uint8_t>& is_refused = assigned(scratch_.is_refused, m);
    std::vector<std::uint8_t>& is_undecided = assigned(scratch_.is_undecided, pairs_.size());
    std::vector<std::uint8_t>& is_candidate_face = assigned(scratch_.is_candidate_face, m);
    std::vector<int>& score = assigned(scratch_.score, n);
    const auto is_moving = [&](Index i) { return proposed[i] != points[i]; };
    const auto update_scores = [&] {
      std::fill(score.begin(), score.end(), 0);
      for (Index f = 0; f < m; ++f) {
        const auto& s = flat_.triangles[f];
        if (fold_change[f] != 0)
          for (Index i : s)
            if (is_moving(i)) score[i] += fold_change[f];
        for (Index k = pair_offsets_[f]; k < pair_offsets_[f + 1]; ++k) {
          if (pair_change[k] == 0) continue;
          for (Index i : s)
            if (is_moving(i)) score[i] += pair_change[k];
          for (Index i : flat_.triangles[pairs_[k]])
            if (is_moving(i) && i != s[0] && i != s[1] && i != s[2]) score[i] += pair_change[k];
        }
      }
    };
    std::size_t held = 0;
    for (;;) {
      parallel_for_each_index(m, threads_, {}, [&](std::size_t f) {
        if (is_dirty[f]) {
          const Fold_change change = fold_change_of(points, proposed, Index(f));
          fold_change[f] = change.change;
          is_refused[f] = change.is_refused;
        }
        for (Index k = pair_offsets_[f]; k < pair_offsets_[f + 1]; ++k) {
          const Index g = pairs_[k];
          if (!is_dirty[f] && !is_dirty[g]) continue;
          const bool is_after = do_intersect(proposed, flat_.triangles[f], flat_.triangles[g]);
          pair_change[k] =
              std::int8_t(is_after && !do_intersect(points, flat_.triangles[f], flat_.triangles[g]));
          is_undecided[k] = !is_after;
        }
      });
      update_scores();
      // the removals around the vertices that would be held back on the creations alone
      std::fill(is_candidate_face.begin(), is_candidate_face.end(), 0);
      bool is_any_candidate = false;
      for (std::size_t i = 0; i < n; ++i)
        if (score[i] > 0) {
          is_any_candidate = true;
          for (Index k = flat_.face_offsets[i]; k < flat_.face_offsets[i + 1]; ++k)
            is_candidate_face[flat_.vertex_faces[k]] = 1;
        }
      if (is_any_candidate) {
        parallel_for_each_index(m, threads_, {}, [&](std::size_t f) {
          for (Index k = pair_offsets_[f]; k < pair_offsets_[f + 1]; ++k) {
            const Index g = pairs_[k];
            if (!is_undecided[k] || (!is_candidate_face[f] && !is_candidate_face[g])) continue;
            is_undecided[k] = 0;
            pair_change[k] = -std::int8_t(do_intersect(points, flat_.triangles[f], flat_.triangles[g]));
          }
        });
        update_scores();
      }
      std::vector<Index> held_now;
      for (Index f = 0; f < m; ++f)
        if (is_refused[f])
          for (Index i : flat_.triangles[f])
            if (is_moving(i)) held_now.push_back(i);
      for (std::size_t i = 0; i < n; ++i)
        if (score[i] > 0) held_now.push_back(Index(i));
      if (held_now.empty()) break;
      std::fill(is_dirty.begin(), is_dirty.end(), 0);
      for (Index i : held_now) {
        if (!is_moving(i)) continue;
        proposed[i] = points[i];
        if (!is_held_back[i]) ++held;
        is_held_back[i] = 1;
        for (Index k = flat_.face_offsets[i]; k < flat_.face_offsets[i + 1]; ++k)
          is_dirty[flat_.vertex_faces[k]] = 1;
      }
    }
    for (std::size_t i = 0; i < n; ++i) points[i] = proposed[i];
    return held;
  }

  /// returns the number of candidate face pairs searched for self-intersections.
  std::size_t number_of_pairs() const { return pairs_.size(); }

 private:
  static Point point(const Eigen::Vector3d& p) { return Point(p.x(), p.y(), p.z()); }

  // the unit normal of face f at `points`, zero when it is degenerate
  Eigen::Vector3d unit_normal(const std::vector<Eigen::Vector3d>& points, Index f) const {
    const auto& t = flat_.triangles[f];
    const Eigen::Vector3d normal = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    const double length = normal.norm();
    return length > 0 && std::isfinite(length) ? Eigen::Vector3d(normal / length) : Eigen::Vector3d::Zero();
  }

  // the orientation of face f at `points` against the direction `unit` (exact)
  CGAL::Orientation orientation_against(const std::vector<Eigen::Vector3d>& points, Index f,
                                        const Eigen::Vector3d& unit) const {
    if (unit.isZero()) return CGAL::COPLANAR;
    const auto& t = flat_.triangles[f];
    return CGAL::orientation(point(points[t[0]]), point(points[t[1]]), point(points[t[2]]),
                             point(points[t[0]] + unit));
  }

  struct Fold_change {
    std::int8_t change = 0;   // +1: the face turns against the surface; -1: it turns back; 0: neither
    bool is_refused = false;  // the move makes the face degenerate, or turns it where no surface is known
  };

  // the change of face f's fold (facing against the surface) from `old_points` to `points`
  Fold_change fold_change_of(const std::vector<Eigen::Vector3d>& old_points,
                             const std::vector<Eigen::Vector3d>& points, Index f) const {
    Fold_change result;
    const Eigen::Vector3d unit = unit_normal(old_points, f);
    const CGAL::Orientation before = orientation_against(old_points, f, unit);
    if (before == CGAL::COPLANAR) return result;
    if (orientation_against(points, f, unit) == CGAL::COPLANAR) {
      result.is_refused = true;
      return result;
    }
    const CGAL::Orientation reference = reference_orientations_[f];
    if (reference == CGAL::COPLANAR) {
      result.is_refused = orientation_against(points, f, unit) != before;
      return result;
    }
    if (surface_orientations_[f] != CGAL::COPLANAR) {
      const bool was_folded = orientation_against(old_points, f, surface_normals_[f]) != reference;
      const bool is_folded = orientation_against(points, f, surface_normals_[f]) != reference;
      result.change = std::int8_t(int(is_folded) - int(was_folded));
      return result;
    }
    result.is_refused = orientation_against(points, f, unit) != before ||
                        orientation_against(points, f, reference_normals_[f]) != reference;
    return result;
  }

  static bool boxes_overlap(const std::vector<Eigen::Vector3d>& points, const std::array<Index, 3>& s,
                            const std::array<Index, 3>& t) {
    for (int axis = 0; axis < 3; ++axis) {
      const double s_low = std::min({points[s[0]][axis], points[s[1]][axis], points[s[2]][axis]});
      const double s_high = std::max({points[s[0]][axis], points[s[1]][axis], points[s[2]][axis]});
      const double t_low = std::min({points[t[0]][axis], points[t[1]][axis], points[t[2]][axis]});
      const double t_high = std::max({points[t[0]][axis], points[t[1]][axis], points[t[2]][axis]});
      if (s_high < t_low || t_high < s_low) return false;
    }
    return true;
  }

  // whether faces s and t intersect beyond what they share: faces sharing one vertex intersect when an
  // edge of one opposite the shared vertex meets the other (exact predicates)
  static bool do_intersect(const std::vector<Eigen::Vector3d>& points, const std::array<Index, 3>& s,
                           const std::array<Index, 3>& t) {
    if (!boxes_overlap(points, s, t)) return false;
    const Triangle first(point(points[s[0]]), point(points[s[1]]), point(points[s[2]]));
    const Triangle second(point(points[t[0]]), point(points[t[1]]), point(points[t[2]]));
    if (first.is_degenerate() || second.is_degenerate()) return false;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (s[i] == t[j]) {
          const Segment opposite_first(point(points[s[(i + 1) % 3]]), point(points[s[(i + 2) % 3]]));
          const Segment opposite_second(point(points[t[(j + 1) % 3]]), point(points[t[(j + 2) % 3]]));
          return CGAL::do_intersect(opposite_first, second) || CGAL::do_intersect(opposite_second, first);
        }
    return CGAL::do_intersect(first, second);
  }

  // for every face f, the faces g > f of its 2-ring (incident to a neighbour of a vertex of f) that share
  // at most one vertex with f (edge-adjacent faces cannot cross without one of them turning over)
  void build_pairs() {
    const std::size_t m = flat_.triangles.size();
    std::vector<std::vector<Index>> blocks((m + block_size - 1) / block_size);
    std::vector<std::vector<Index>> block_counts(blocks.size());
    Thread_local<std::vector<Index>> scratch([] { return std::vector<Index>(); });
    parallel_for_each_index(blocks.size(), threads_, {}, [&](std::size_t b) {
      std::vector<Index>& candidates = scratch.local();
      const Index begin = Index(b * block_size), end = Index(std::min(m, (b + 1) * block_size));
      for (Index f = begin; f < end; ++f) {
        candidates.clear();
        const auto& t = flat_.triangles[f];
        for (Index i : t)
          for (Index k = flat_.neighbor_offsets[i]; k < flat_.neighbor_offsets[i + 1]; ++k) {
            const Index w = flat_.neighbors[k];
            for (Index q = flat_.face_offsets[w]; q < flat_.face_offsets[w + 1]; ++q) {
              const Index g = flat_.vertex_faces[q];
              if (g <= f) continue;
              const auto& u = flat_.triangles[g];
              int shared = 0;
              for (Index x : u) shared += x == t[0] || x == t[1] || x == t[2];
              if (shared < 2) candidates.push_back(g);
            }
          }
        std::sort(candidates.begin(), candidates.end());
        candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
        blocks[b].insert(blocks[b].end(), candidates.begin(), candidates.end());
        block_counts[b].push_back(Index(candidates.size()));
      }
    });
    pair_offsets_.assign(1, 0);
    pair_offsets_.reserve(m + 1);
    std::size_t total = 0;
    for (const auto& block : blocks) total += block.size();
    pairs_.reserve(total);
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      for (Index count : block_counts[b]) pair_offsets_.push_back(pair_offsets_.back() + count);
      pairs_.insert(pairs_.end(), blocks[b].begin(), blocks[b].end());
      std::vector<Index>().swap(blocks[b]);
    }
  }

  static constexpr std::size_t block_size = 4096;

  const Array_mesh& flat_;
  int threads_;
  // the working arrays of `apply`, per face, per candidate pair or per vertex
  struct Scratch {
    std::vector<std::uint8_t> is_dirty, is_refused, is_undecided, is_candidate_face;
    std::vector<std::int8_t> fold_change, pair_change;
    std::vector<int> score;
  };
  template <typename T>
  static std::vector<T>& assigned(std::vector<T>& values, std::size_t size) {
    values.assign(size, T(0));
    return values;
  }

  std::vector<Index> pair_offsets_, pairs_;
  Scratch scratch_;
  std::vector<Eigen::Vector3d> reference_normals_;  ///< unit face normals of the input of the run
  std::vector<CGAL::Orientation> reference_orientations_;
  std::vector<Eigen::Vector3d> surface_normals_;  // per face: the mollified input normal
  std::vector<CGAL::Orientation> surface_orientations_;
};

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_MOVE_SAFETY_H
