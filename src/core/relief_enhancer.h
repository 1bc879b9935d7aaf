// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_RELIEF_ENHANCER_H
#define PROMINENT_SRC_CORE_RELIEF_ENHANCER_H

// The two enhancement steps of Kolomenkin et al. (IJCV 2011, §4; doc/method.md §8) on an `Array_mesh`.
//
// Step 1, the prominent bilateral filter (Eq. 7-8): p' = p + delta_p n_p with
//   delta_p = sum_j W_j h_j / sum_j W_j,  W_j = exp(-d_j^2/2 sc^2) exp(-h_j^2/2 ss^2) exp(-r_j^2/2 sp^2),
//   d_j = |p_j - p|, h_j = <n_p, p_j - p> (signed: the paper's |.| would inflate the surface at every
//   step), r_j = <s_p, p_j - p>, over the vertices j != p reached from p through vertices within 2 sc.
//   Without the r_j factor it is the filter of Fleishman et al. (2003), the baseline.
//   [ours] Shrinkage compensation: any positive-weight average of heights lowers convex parts and raises
//   concave ones (a rounded plateau sinks by ~0.1 l per iteration on our reliefs). With an inflation factor
//   mu > 0, each iteration is followed by a second pass of the same filter whose move is -mu delta_p n_p:
//   Taubin's lambda|mu scheme (SIGGRAPH 1995) with lambda = 1. For a component the filter damps by a factor
//   1 - k, the pair damps it by (1 - k)(1 + mu k): noise (k near 1) is still removed, while smooth shapes
//   (k small) shrink by (1 - mu) k instead of k -- not at all to first order when mu = 1. Each vertex's
//   inflating move is cut to the length of its smoothing move, which keeps the modes with k > 1 from growing.
// Step 2, the inverse-curvature flow: the surface moves along its normal n_p with speed tau kappa(s_p),
//   where kappa(s_p) is the normal curvature in the prominent direction (convex rises, concave sinks: the
//   slope between them steepens). [ours] A flow is defined by its normal speed; its tangential part only
//   reparametrises the surface. Each vertex therefore moves along its fixed base normal nbar_p, by
//   tau kappa(s_p) / <n_p, nbar_p> (the same normal speed), capped at `cap`: vertices do not slide along
//   the surface, and the stopping rule bounds the whole displacement. Stopping rule [paper, Fig. 11]:
//   before the flow each vertex records the lowest and highest height <nbar_p, q - p> of the vertices q
//   within a radius; a vertex whose height would leave that range is clamped to the bound and frozen, and
//   so is a vertex whose normal is nearly perpendicular to its base (a wall: no height to steer).
// Both are Jacobi iterations: every new position is computed from the old ones, then all are applied
// through `Move_safety`, so the result does not depend on the number of threads. Normals (area-weighted)
// and kappa(s) are recomputed at every iteration; s and nbar stay fixed. kappa(s) [ours]: the coefficient
// of a quadric height fit h = g1 x + g2 y + (A x^2 + 2 B xy + C y^2) / 2 over the 2-ring in the frame
// (s, n x s, n) of the current normal: kappa(s) = -A, a few flops per neighbour instead of a jet fit; it is
// then averaged along the feature lines (`average_along_directions`, sigma_along 1.5 l, sigma_across 1 l).
// The flow is an anti-diffusion across the features: on the 2-ring estimate alone it amplifies the
// residual noise as fast as it steepens the relief; the cross-section of a relief changes little along a
// feature, so the average keeps the steepening and removes most of the noise.

#include "core/move_safety.h"

#include <prominent/core/along_field.h>
#include <prominent/core/array_mesh.h>
#include <prominent/core/enhancement.h>
#include "core/neighborhood.h"
#include "core/parallel.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace prominent::internal {

/// sigma_s / sigma_c and sigma_p / sigma_c of Eq. 7 [paper].
constexpr double range_scale_ratio = 0.5;
constexpr double direction_scale_ratio = 0.4;
/// the filter's neighbours are within this many sigma_c.
constexpr double filter_support_in_sigmas = 2;
/// rings of the quadric fit of kappa(s) in the flow.
constexpr int curvature_fit_rings = 2;
/// the flow's kappa(s) is averaged along the feature lines (sigma_along, sigma_across in l; neighbours within
/// `reach` sigma_along) before it moves the vertices: the sweep of benchmark/RESULTS-enhance.md.
constexpr double flow_curvature_smoothing_along = 1.5;
constexpr double flow_curvature_smoothing_across = 1;
constexpr double flow_curvature_smoothing_reach = 2;
/// the quadric fit is ill-conditioned below this reciprocal condition number (coordinates in units of l).
constexpr double curvature_fit_minimal_rcond = 1e-10;
/// the flow stops when no vertex moved more than this many l in an iteration.
constexpr double negligible_flow_step = 1e-3;
/// a vertex whose normal makes a larger angle than acos(this) (~84 degrees) with its base normal is on a wall
/// (or folded over its base): it is frozen where it is.
constexpr double minimal_normal_base_cosine = 0.1;
/// a direction shorter than this after projection on the tangent plane gives no field term.
constexpr double minimal_direction_length = 1e-6;

/// computes the unit area-weighted normal of every vertex of `flat` (zero where the faces have no area).
inline void compute_vertex_normals(const Array_mesh& flat, int threads,
                                   std::vector<Eigen::Vector3d>& normals) {
  normals.resize(flat.size());
  parallel_for_each_index(flat.size(), threads, {},
                          [&](std::size_t i) { normals[i] = area_weighted_vertex_normal(flat, Index(i)); });
}

/// computes the normals the steps move along [ours]: the sum of the unit area-weighted normals of each
/// vertex and its 1-ring, normalised. On a noisy scan the 1-ring normal alone is off by tens of degrees, and
/// moving along it drags vertices sideways; the one-ring average (a 2-ring support) is the mollified
/// normal Fleishman et al. recommend, used by both filters alike.
inline void compute_smoothed_normals(const Array_mesh& flat, int threads,
                                     std::vector<Eigen::Vector3d>& normals,
                                     std::vector<Eigen::Vector3d>& scratch) {
  compute_vertex_normals(flat, threads, scratch);
  normals.resize(flat.size());
  parallel_for_each_index(flat.size(), threads, {}, [&](std::size_t i) {
    Eigen::Vector3d sum = scratch[i];
    for (Index k = flat.neighbor_offsets[i]; k < flat.neighbor_offsets[i + 1]; ++k)
      sum += scratch[flat.neighbors[k]];
    normals[i] = unit_or_zero(sum);
  });
}

/// returns the unit projection of `direction` on the plane of unit normal `normal`, or zero.
inline Eigen::Vector3d tangent_direction(const Eigen::Vector3d& direction, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d tangent = direction - direction.dot(normal) * normal;
  const double length = tangent.norm();
  return length > minimal_direction_length && std::isfinite(length) ? Eigen::Vector3d(tangent / length)
                                                                    : Eigen::Vector3d::Zero();
}

/// Runs the enhancement steps on `flat.points` (the current positions) with the safety check.
class Relief_enhancer {
 public:
  /// `is_constrained[i]`: vertex i never moves. `is_safe`: hold back moves that flip or self-intersect.
  Relief_enhancer(Array_mesh& flat, std::vector<std::uint8_t> is_constrained, int threads, bool is_safe,
                  double median_edge_length)
      : flat_(flat),
        is_constrained_(std::move(is_constrained)),
        threads_(threads),
        is_safe_(is_safe),
        l_(median_edge_length),
        gatherers_([&flat] { return Neighborhood_gatherer(flat.size()); }),
        neighbors_([] { return std::vector<Index>(); }) {
    is_constrained_.resize(flat.size(), 0);
  }

  /// runs `iterations` iterations of the bilateral filter of scale `sigma_c` (mesh units), with the
  /// field term when `directions` (a line field per vertex) is given, Fleishman's filter otherwise. With
  /// `inflation` mu > 0 each iteration is followed by an inflating pass [ours, after Taubin 1995]: the same
  /// filter on the smoothed mesh, each vertex moved by -mu times its displacement (see `filter_pass`).
  /// `is_one_ring`: average over each vertex's 1-ring (the paper's N(p)) instead of the 2 sigma_c ball.
  Bilateral_filter_result filter(int iterations, double sigma_c,
                                 const std::vector<Eigen::Vector3d>* directions, double inflation = 0,
                                 bool is_one_ring = false) {
    Bilateral_filter_result result;
    result.number_of_vertices = flat_.size();
    result.median_edge_length = l_;
    result.filter_scale = sigma_c;
    result.inflation_factor = inflation;
    result.is_one_ring = is_one_ring;
    is_one_ring_ = is_one_ring;
    const std::vector<Eigen::Vector3d> start = flat_.points;
    std::vector<std::uint8_t> is_held(flat_.size(), 0);
    std::vector<std::size_t> neighbor_counts(flat_.size(), 0);
    for (int iteration = 0; iteration < iterations; ++iteration) {
      if (inflation > 0) smoothing_moves_ = flat_.points;
      filter_pass(sigma_c, directions, 1, neighbor_counts, is_held, nullptr);
      if (inflation > 0) {
        for (std::size_t i = 0; i < flat_.size(); ++i)
          smoothing_moves_[i] = flat_.points[i] - smoothing_moves_[i];
        filter_pass(sigma_c, directions, -inflation, neighbor_counts, is_held, &smoothing_moves_);
      }
      result.iterations = iteration + 1;
    }
    std::size_t total_neighbors = 0;
    for (std::size_t count : neighbor_counts) total_neighbors += count;
    result.mean_neighbors = flat_.size() > 0 ? double(total_neighbors) / double(flat_.size()) : 0.;
    summarize(start, is_held, result.number_of_moved, result.number_of_held_back, result.largest_move);
    return result;
  }

  /// runs the inverse-curvature flow with step `tau` (mesh units^2), cap `cap` and the height ranges
  /// over `radius` (mesh units), for `iterations` iterations (`automatic_iterations`: until the stopping
  /// rule ends it, at most `automatic_flow_iteration_limit`). `features` (optional, per vertex): the flow
  /// moves only the vertices where it is above 1/2 (beta of Eq. 4: the features).
  Curvature_flow_result flow(int iterations, double tau, double cap, double radius,
                             const std::vector<Eigen::Vector3d>& directions,
                             const std::vector<Eigen::Vector3d>& base_normals,
                             const std::vector<double>* features) {
    const std::size_t n = flat_.size();
    Curvature_flow_result result;
    result.number_of_vertices = n;
    result.median_edge_length = l_;
    result.flow_step = tau;
    result.flow_step_cap = cap;
    result.height_range_radius = radius;
    std::vector<std::uint8_t> is_moving(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      is_moving[i] = !is_constrained_[i] && (!features || (*features)[i] > 0.5);
      result.number_of_free += is_moving[i];
    }
    const int limit = iterations == automatic_iterations ? automatic_flow_iteration_limit : iterations;
    if (limit <= 0) return result;

    const std::vector<Eigen::Vector3d> start = flat_.points;
    std::vector<double> lowest(n, 0), highest(n, 0);
    record_height_ranges(radius, base_normals, lowest, highest);
    std::vector<std::uint8_t> is_frozen(n, 0), is_clamped(n, 0), is_held(n, 0), is_held_now(n, 0);
    std::vector<Eigen::Vector3d> normals, scratch, proposed(n), across(n);
    std::vector<double> curvatures(n, 0), smoothed_curvatures(n, 0);
    while (result.iterations < limit) {
      compute_smoothed_normals(flat_, threads_, normals, scratch);
      parallel_for_each_index(n, threads_, {}, [&](std::size_t i) {
        across[i] = normals[i].isZero() ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                                        : tangent_direction(directions[i], normals[i]);
        curvatures[i] = across[i].isZero() ? 0. : prominent_curvature(Index(i), normals[i], across[i]);
      });
      core::average_along_directions(flat_, curvatures, across, normals, flow_curvature_smoothing_along * l_,
                                     flow_curvature_smoothing_across * l_, flow_curvature_smoothing_reach,
                                     threads_, smoothed_curvatures);
      parallel_for_each_index(n, threads_, {}, [&](std::size_t i) {
        proposed[i] = flat_.points[i];
        is_clamped[i] = 0;
        if (!is_moving[i] || is_frozen[i] || normals[i].isZero()) return;
        const Eigen::Vector3d& normal = normals[i];
        const Eigen::Vector3d& base = base_normals[i];
        const double cosine = base.dot(normal);
        if (!(cosine > minimal_normal_base_cosine)) {  // a wall or a fold over the base: no height to clamp
          is_clamped[i] = 1;
          return;
        }
        // the normal speed tau kappa(s), realised by a move along the base normal (see the header comment)
        const double rise = std::clamp(tau * smoothed_curvatures[i] / cosine, -cap, cap);
        const double height = base.dot(flat_.points[i] - start[i]);
        double new_height = height + rise;
        if (new_height > highest[i] || new_height < lowest[i]) {
          is_clamped[i] = 1;
          new_height = new_height > highest[i] ? highest[i] : lowest[i];
        }
        proposed[i] = flat_.points[i] + (new_height - height) * base;
      });
      const std::vector<Eigen::Vector3d> before = flat_.points;
      std::fill(is_held_now.begin(), is_held_now.end(), 0);
      apply(proposed, is_held_now);
      ++result.iterations;
      double largest = 0;
      std::size_t frozen = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (is_held_now[i]) is_held[i] = 1;
        if (is_clamped[i] && !is_held_now[i]) is_frozen[i] = 1;
        frozen += is_frozen[i] && is_moving[i];
        largest = std::max(largest, (flat_.points[i] - before[i]).norm());
      }
      result.number_of_frozen = frozen;
      result.largest_step = std::max(result.largest_step, largest);
      if (frozen == result.number_of_free) {
        result.stop_reason = Flow_stop_reason::all_frozen;
        break;
      }
      if (largest < negligible_flow_step * l_) {
        result.stop_reason = Flow_stop_reason::negligible_steps;
        break;
      }
      result.stop_reason = Flow_stop_reason::iteration_limit;
    }
    result.frozen_fraction =
        result.number_of_free > 0 ? double(result.number_of_frozen) / double(result.number_of_free) : 0.;
    std::size_t moved = 0;
    summarize(start, is_held, moved, result.number_of_held_back, result.largest_move);
    return result;
  }

  /// moves every interior vertex `step` of the way to the centroid of its 1-ring, in the tangent plane of
  /// its mollified normal only, `iterations` times: a tangential relaxation that evens out the sampling
  /// (faces folded by noise along the surface unfold) without moving the surface to first order. Border
  /// vertices (fewer faces than neighbours) and constrained vertices stay. With the prominent `directions`
  /// s and the feature weights `betas`, a vertex on a feature moves along it only (the part of its move
  /// along s is scaled by 1 - beta), so that the relaxation does not round a crease.
  void relax_tangentially(int iterations, double step,
                          const std::vector<Eigen::Vector3d>* directions = nullptr,
                          const std::vector<double>* betas = nullptr) {
    const std::size_t n = flat_.size();
    std::vector<Eigen::Vector3d> normals, scratch, proposed(n);
    std::vector<std::uint8_t> is_held(n, 0);
    for (int iteration = 0; iteration < iterations; ++iteration) {
      compute_smoothed_normals(flat_, threads_, normals, scratch);
      parallel_for_each_index(n, threads_, {}, [&](std::size_t i) {
        const Index first = flat_.neighbor_offsets[i], last = flat_.neighbor_offsets[i + 1];
        const bool is_border = flat_.face_offsets[i + 1] - flat_.face_offsets[i] < last - first;
        proposed[i] = flat_.points[i];
        if (is_constrained_[i] || is_border || last == first || normals[i].isZero()) return;
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        for (Index k = first; k < last; ++k) centroid += flat_.points[flat_.neighbors[k]];
        const Eigen::Vector3d d = centroid / double(last - first) - flat_.points[i];
        Eigen::Vector3d tangent = d - d.dot(normals[i]) * normals[i];
        const auto has_folded_face = [&] {  // a face around the vertex faces against its mollified normal
          for (Index k = flat_.face_offsets[i]; k < flat_.face_offsets[i + 1]; ++k)
            if (face_area_normal(flat_, flat_.vertex_faces[k]).dot(normals[i]) < 0) return true;
          return false;
        };
        if (directions && betas && !(*directions)[i].isZero() && !has_folded_face()) {
          // on a feature, only along it: the part across (along s) goes with the feature weight; a
          // vertex with a folded face around it moves freely, to unfold it
          const Eigen::Vector3d s = (*directions)[i].normalized();
          tangent -= std::clamp((*betas)[i], 0., 1.) * tangent.dot(s) * s;
        }
        if (tangent.allFinite()) proposed[i] += step * tangent;
      });
      apply(proposed, is_held);
    }
  }

  /// moves the vertices to `proposed` (one position per vertex; constrained vertices stay) through the
  /// safety check when it is on, and returns what moved as a filter result. A vertex the check holds back
  /// tries again once the others have moved: the whole of its remaining move, then half, a quarter and an
  /// eighth of it, so that it takes the largest of these parts that is safe (`retry_fractions`); it counts
  /// as held back when it stops short of `proposed`.
  Bilateral_filter_result move_to(std::vector<Eigen::Vector3d> proposed) {
    Bilateral_filter_result result;
    result.number_of_vertices = flat_.size();
    result.median_edge_length = l_;
    const std::size_t n = flat_.size();
    const std::vector<Eigen::Vector3d> start = flat_.points;
    for (std::size_t i = 0; i < n; ++i)
      if (is_constrained_[i]) proposed[i] = flat_.points[i];
    const std::vector<Eigen::Vector3d> target = proposed;
    std::vector<std::uint8_t> is_held(n, 0);
    apply(proposed, is_held);
    for (double fraction : retry_fractions) {
      std::vector<Eigen::Vector3d> retry = flat_.points;
      bool is_any_short = false;
      for (std::size_t i = 0; i < n; ++i)
        if (flat_.points[i] != target[i]) {
          retry[i] = flat_.points[i] + fraction * (target[i] - flat_.points[i]);
          is_any_short = true;
        }
      if (!is_any_short) break;
      std::vector<std::uint8_t> is_held_again(n, 0);
      apply(retry, is_held_again);
    }
    for (std::size_t i = 0; i < n; ++i) is_held[i] = flat_.points[i] != target[i];
    summarize(start, is_held, result.number_of_moved, result.number_of_held_back, result.largest_move);
    return result;
  }

  /// makes `normals` (one unit normal per face) the surface the safety check keeps the faces facing along
  /// (`Move_safety::set_surface_normals`); without the check, nothing.
  void set_surface_normals(const std::vector<Eigen::Vector3d>& normals) {
    if (!is_safe_) return;
    if (!safety_) safety_.emplace(flat_, threads_);
    safety_->set_surface_normals(normals);
  }

  /// the parts of its remaining move a vertex held back by `move_to` tries again, in turn.
  static constexpr std::array<double, 4> retry_fractions = {1.0, 0.5, 0.25, 0.125};

  /// returns the number of vertices held back by the safety check so far, in any step.
  std::size_t number_of_held_back() const {
    std::size_t count = 0;
    for (std::uint8_t held : ever_held_) count += held;
    return count;
  }

 private:
  // applies the proposed positions, through the safety check when it is on
  void apply(std::vector<Eigen::Vector3d>& proposed, std::vector<std::uint8_t>& is_held) {
    if (!is_safe_) {
      flat_.points.swap(proposed);
      proposed = flat_.points;
      return;
    }
    if (!safety_) safety_.emplace(flat_, threads_);
    safety_->apply(flat_.points, proposed, is_held);
    ever_held_.resize(flat_.size(), 0);
    for (std::size_t i = 0; i < flat_.size(); ++i) ever_held_[i] |= is_held[i];
  }

  void summarize(const std::vector<Eigen::Vector3d>& start, const std::vector<std::uint8_t>& is_held,
                 std::size_t& moved, std::size_t& held, double& largest_move) const {
    moved = held = 0;
    largest_move = 0;
    for (std::size_t i = 0; i < flat_.size(); ++i) {
      const double distance = (flat_.points[i] - start[i]).norm();
      moved += distance > 0 ? 1 : 0;
      held += is_held[i];
      largest_move = std::max(largest_move, distance);
    }
  }

  // the heights <nbar_p, q - p> of the vertices q reached through vertices within `radius` of p
  void record_height_ranges(double radius, const std::vector<Eigen::Vector3d>& base_normals,
                            std::vector<double>& lowest, std::vector<double>& highest) {
    parallel_for_each_index(flat_.size(), threads_, {}, [&](std::size_t i) {
      std::vector<Index>& neighbors = neighbors_.local();
      gatherers_.local().gather_ball(flat_, Index(i), radius, neighbors);
      double low = 0, high = 0;
      for (Index j : neighbors) {
        const double h = base_normals[i].dot(flat_.points[j] - flat_.points[i]);
        low = std::min(low, h);
        high = std::max(high, h);
      }
      lowest[i] = low;
      highest[i] = high;
    });
  }

  // one pass of the bilateral filter: every vertex moves by `factor` times its displacement delta_p n_p.
  // An inflating pass (`undo`: the moves of the smoothing pass before it) moves no vertex farther than its
  // smoothing move: where a vertex has few, uneven neighbours the pair (1 - k)(1 + mu k) would otherwise
  // amplify the modes with k > 1 (without the cap a vertex of the Nicolò scan rose 3 l off the surface, and
  // a knife-edge crest 0.4 l above its height).
  void filter_pass(double sigma_c, const std::vector<Eigen::Vector3d>* directions, double factor,
                   std::vector<std::size_t>& neighbor_counts, std::vector<std::uint8_t>& is_held,
                   const std::vector<Eigen::Vector3d>* undo) {
    const double radius = filter_support_in_sigmas * sigma_c;
    const double spatial = 1 / (2 * sigma_c * sigma_c);
    const double sigma_s = range_scale_ratio * sigma_c, sigma_p = direction_scale_ratio * sigma_c;
    const double range = 1 / (2 * sigma_s * sigma_s), across = 1 / (2 * sigma_p * sigma_p);
    compute_smoothed_normals(flat_, threads_, normals_, scratch_);
    proposed_.resize(flat_.size());
    parallel_for_each_index(flat_.size(), threads_, {}, [&](std::size_t i) {
      const Eigen::Vector3d& p = flat_.points[i];
      const Eigen::Vector3d& n = normals_[i];
      proposed_[i] = p;
      if (is_constrained_[i] || n.isZero()) return;
      const Eigen::Vector3d s =
          directions ? tangent_direction((*directions)[i], n) : Eigen::Vector3d(Eigen::Vector3d::Zero());
      std::vector<Index>& neighbors = neighbors_.local();
      if (is_one_ring_)
        gatherers_.local().gather_rings(flat_, Index(i), 1, neighbors);
      else
        gatherers_.local().gather_ball(flat_, Index(i), radius, neighbors);
      neighbor_counts[i] = neighbors.size() - 1;
      double weights = 0, weighted_heights = 0;
      for (std::size_t k = 1; k < neighbors.size(); ++k) {
        const Eigen::Vector3d d = flat_.points[neighbors[k]] - p;
        const double h = n.dot(d), r = s.dot(d);
        const double w = std::exp(-(d.squaredNorm() * spatial + h * h * range + r * r * across));
        weights += w;
        weighted_heights += w * h;
      }
      if (!(weights > 0) || !std::isfinite(weighted_heights)) return;
      Eigen::Vector3d move = (factor * weighted_heights / weights) * n;
      if (undo) {
        const double length = move.norm(), limit = (*undo)[i].norm();
        if (length > limit) move *= limit / length;
      }
      proposed_[i] = p + move;
    });
    apply(proposed_, is_held);
  }

  // kappa(s) of vertex i by the quadric fit over its 2-ring in the frame (s, n x s, n) of the unit tangent
  // direction s (see the header comment); 0 if the fit fails
  double prominent_curvature(Index i, const Eigen::Vector3d& normal, const Eigen::Vector3d& s) {
    const Eigen::Vector3d t = normal.cross(s);
    std::vector<Index>& ring = neighbors_.local();
    gatherers_.local().gather_rings(flat_, i, curvature_fit_rings, ring);
    if (ring.size() < 6) return 0;
    Eigen::Matrix<double, 5, 5> normal_matrix = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> right = Eigen::Matrix<double, 5, 1>::Zero();
    const double scale = 1 / l_;
    for (std::size_t k = 1; k < ring.size(); ++k) {
      const Eigen::Vector3d d = (flat_.points[ring[k]] - flat_.points[i]) * scale;
      const double x = d.dot(s), y = d.dot(t), h = d.dot(normal);
      Eigen::Matrix<double, 5, 1> row;
      row << x, y, 0.5 * x * x, x * y, 0.5 * y * y;
      normal_matrix.selfadjointView<Eigen::Lower>().rankUpdate(row);
      right += h * row;
    }
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>, Eigen::Lower> solver(normal_matrix);
    if (solver.info() != Eigen::Success || !(solver.rcond() > curvature_fit_minimal_rcond)) return 0;
    const Eigen::Matrix<double, 5, 1> coefficients = solver.solve(right);
    const double curvature = -coefficients[2] * scale;
    return std::isfinite(curvature) ? curvature : 0.;
  }

  Array_mesh& flat_;
  std::vector<std::uint8_t> is_constrained_;
  int threads_;
  bool is_safe_;
  double l_;
  Thread_local<Neighborhood_gatherer> gatherers_;
  Thread_local<std::vector<Index>> neighbors_;
  bool is_one_ring_ = false;  ///< the neighbourhood of the current `filter`
  std::optional<Move_safety> safety_;
  std::vector<Eigen::Vector3d> normals_, scratch_, proposed_, smoothing_moves_;  // the filter's work arrays
  std::vector<std::uint8_t> ever_held_;
};

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_RELIEF_ENHANCER_H
