// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Feature curves in the compiled core (see prominent/core/curves.h).

#include <prominent/core/constants.h>
#include <prominent/core/curves.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace prominent::core {

namespace {

/// golden-section steps of the demarcating direction's refinement (0.618^30 of 2 degrees).
constexpr int golden_section_steps = 30;
constexpr double golden_ratio_conjugate = 0.6180339887498949;

/// returns the key of the edge {a, b}.
std::uint64_t edge_key(Index a, Index b) {
  return (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
}

}  // namespace

std::pair<double, double> demarcating_direction(const std::array<double, 4>& b) {
  const auto cubic = [&](double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return b[0] * c * c * c + 3 * b[1] * c * c * s + 3 * b[2] * c * s * s + b[3] * s * s * s;
  };
  constexpr double step = pi / 180;
  double best = 0, best_value = cubic(0);
  for (int k = 1; k < 360; ++k)
    if (cubic(k * step) > best_value) best = k * step, best_value = cubic(k * step);
  double low = best - step, high = best + step;
  for (int i = 0; i < golden_section_steps; ++i) {
    const double a = high - golden_ratio_conjugate * (high - low),
                 c = low + golden_ratio_conjugate * (high - low);
    (cubic(a) > cubic(c) ? high : low) = (cubic(a) > cubic(c) ? c : a);
  }
  const double angle = 0.5 * (low + high);
  return {angle, std::max(best_value, cubic(angle))};
}

Curves_result extract_zero_crossing_curves(const Array_mesh& mesh,
                                           const std::function<Face_samples(Index)>& samples_of,
                                           const Curves_settings& settings,
                                           std::vector<Feature_polyline<>>& polylines) {
  Curves_result result;
  struct Crossing {
    Eigen::Vector3d point;
    double strength;
  };
  // Crossings by edge, and the kept segments as pairs of crossing indices.
  std::unordered_map<std::uint64_t, std::size_t> crossing_of_edge;
  std::vector<Crossing> crossings;
  std::vector<std::array<std::size_t, 2>> segments;
  for (Index f = 0; f < mesh.triangles.size(); ++f) {
    const Face_samples s = samples_of(f);
    if (!s.is_valid) continue;
    const auto& corners = mesh.triangles[f];
    // edge i joins corners i and i + 1
    std::array<std::size_t, 2> ends{};
    std::array<double, 2> end_strengths{};
    int found = 0;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      const double a = s.values[i], b = s.values[j];
      if ((a >= 0) == (b >= 0) || !std::isfinite(a) || !std::isfinite(b)) continue;
      if (found == 2) {
        found = 3;
        break;
      }
      const double t = a / (a - b);
      const Eigen::Vector3d& pa = mesh.points[corners[i]];
      const Eigen::Vector3d& pb = mesh.points[corners[j]];
      const double strength = (1 - t) * s.strengths[i] + t * s.strengths[j];
      auto inserted = crossing_of_edge.emplace(edge_key(corners[i], corners[j]), crossings.size());
      if (inserted.second) crossings.push_back({pa + t * (pb - pa), strength});
      ends[found] = inserted.first->second;
      end_strengths[found] = strength;
      ++found;
    }
    if (found != 2) continue;
    ++result.number_of_crossing_faces;
    if (0.5 * (end_strengths[0] + end_strengths[1]) < settings.strength_threshold) continue;
    ++result.number_of_kept_segments;
    segments.push_back(ends);
  }

  // Join segments through their shared crossings (each crossing is on one edge: at most two segments).
  std::vector<std::array<std::ptrdiff_t, 2>> incident(crossings.size(), {-1, -1});
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (std::size_t c : segments[s])
      (incident[c][0] < 0 ? incident[c][0] : incident[c][1]) = std::ptrdiff_t(s);
  std::vector<bool> is_used(segments.size(), false);
  const auto other_segment = [&](std::size_t c, std::size_t s) {
    return incident[c][0] == std::ptrdiff_t(s) ? incident[c][1] : incident[c][0];
  };
  const auto walk = [&](std::size_t start_crossing, std::size_t first_segment) {
    Feature_polyline<> line;
    std::size_t c = start_crossing;
    std::ptrdiff_t s = std::ptrdiff_t(first_segment);
    line.points.push_back(crossings[c].point);
    line.strengths.push_back(crossings[c].strength);
    while (s >= 0 && !is_used[std::size_t(s)]) {
      is_used[std::size_t(s)] = true;
      const auto& seg = segments[std::size_t(s)];
      c = seg[0] == c ? seg[1] : seg[0];
      if (c == start_crossing) {
        line.is_closed = true;
        break;
      }
      line.points.push_back(crossings[c].point);
      line.strengths.push_back(crossings[c].strength);
      s = other_segment(c, std::size_t(s));
    }
    return line;
  };
  const auto keep = [&](Feature_polyline<>&& line) {
    const std::size_t count = line.points.size() - (line.is_closed ? 0 : 1);
    if (count >= settings.minimal_segments) polylines.push_back(std::move(line));
  };
  // Open curves first, from their ends, then the closed loops that remain.
  for (std::size_t c = 0; c < crossings.size(); ++c)
    if ((incident[c][0] >= 0) != (incident[c][1] >= 0)) {
      const std::ptrdiff_t s = incident[c][0] >= 0 ? incident[c][0] : incident[c][1];
      if (!is_used[std::size_t(s)]) keep(walk(c, std::size_t(s)));
    }
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!is_used[s]) keep(walk(segments[s][0], s));
  result.number_of_polylines = polylines.size();
  return result;
}

namespace {

/// returns the samples of the per-vertex `values` and `strengths` at the corners of `f`.
Face_samples vertex_samples(const Array_mesh& mesh, Index f, const std::vector<double>& values,
                            const std::vector<double>& strengths) {
  Face_samples s;
  const auto& c = mesh.triangles[f];
  for (int i = 0; i < 3; ++i) s.values[i] = values[c[i]], s.strengths[i] = strengths[c[i]];
  return s;
}

/// returns the samples of e = d k1 / d t1 at the corners of `f`, valid where `f` crosses a ridge (a
/// maximum of a positive k1) or, with `is_ridge` false, a valley (a minimum of a negative k1).
Face_samples ridge_samples(const Array_mesh& mesh, Index f, const std::vector<Jet_quantities>& quantities,
                           bool is_ridge) {
  Face_samples s;
  const auto& v = mesh.triangles[f];
  const Eigen::Vector3d& t0 = quantities[v[0]].t1;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const Jet_quantities& q = quantities[v[i]];
    const double sign = q.t1.dot(t0) >= 0 ? 1.0 : -1.0;
    t = t + sign * q.t1;
    s.values[i] = sign * q.b[0];
    s.strengths[i] = std::abs(q.k1);
    // a ridge needs a dominant positive k1 at every corner, a valley a dominant negative one
    if ((is_ridge ? q.k1 <= 0 : q.k1 >= 0) || std::abs(q.k1) <= std::abs(q.k2)) s.is_valid = false;
  }
  if (!s.is_valid) return s;
  // The extremum's kind: through a maximum of k1, e = d k1 / d t1 goes from + to - along t1, so the
  // negative corners lie ahead (along t) of the positive ones: a ridge (maximum of a positive k1). A
  // valley is a minimum of a negative k1: the positive corners lie ahead.
  Eigen::Vector3d negative = Eigen::Vector3d::Zero(), positive = Eigen::Vector3d::Zero();
  int negatives = 0;
  for (int i = 0; i < 3; ++i) {
    if (s.values[i] < 0)
      negative = negative + mesh.points[v[i]], ++negatives;
    else
      positive = positive + mesh.points[v[i]];
  }
  if (negatives == 0 || negatives == 3) return s;  // no crossing: the extraction skips the face
  const double along = (negative / double(negatives) - positive / double(3 - negatives)).dot(t);
  if (is_ridge ? along <= 0 : along >= 0) s.is_valid = false;
  return s;
}

}  // namespace

Curves_result extract_curves(const Array_mesh& mesh, const std::vector<Jet_quantities>& quantities,
                             const std::vector<double>& relief_curvatures,
                             const std::vector<double>& relief_strengths, const Curves_settings& settings,
                             std::vector<Feature_polyline<>>& polylines) {
  switch (settings.type) {
    case Curve_type::relief_edge: {
      const auto samples = [&](Index f) {
        return vertex_samples(mesh, f, relief_curvatures, relief_strengths);
      };
      return extract_zero_crossing_curves(mesh, samples, settings, polylines);
    }
    case Curve_type::demarcating: {
      std::vector<double> kappa(quantities.size()), strength(quantities.size());
      for (std::size_t v = 0; v < quantities.size(); ++v) {
        const Jet_quantities& q = quantities[v];
        const auto [angle, maximum] = demarcating_direction(q.b);
        const double c = std::cos(angle), s = std::sin(angle);
        kappa[v] = q.k1 * c * c + q.k2 * s * s;
        strength[v] = maximum;
      }
      const auto samples = [&](Index f) { return vertex_samples(mesh, f, kappa, strength); };
      return extract_zero_crossing_curves(mesh, samples, settings, polylines);
    }
    case Curve_type::ridge:
    case Curve_type::valley:
      break;
  }
  const bool is_ridge = settings.type == Curve_type::ridge;
  const auto samples = [&](Index f) { return ridge_samples(mesh, f, quantities, is_ridge); };
  return extract_zero_crossing_curves(mesh, samples, settings, polylines);
}

}  // namespace prominent::core
