// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_EXTRACT_CURVES_H
#define PROMINENT_EXTRACT_CURVES_H

// Feature curves as polylines (METHOD.md §3 and §8): zero crossings of a per-vertex scalar found on mesh
// edges by linear interpolation, joined face by face, kept where a strength is high enough.
//  - relief edges: zeros of kappa(g), the normal curvature of the height image along the relief direction
//    (the inflection of the step profile), strength the step's height variation;
//  - ridges / valleys: zeros of e = d k1 / d t1 (the derivative of the first principal curvature along its
//    own direction: the Monge coefficient b0) where k1 is a maximum of a positive (ridge) or a minimum of a
//    negative (valley) k1, strength |k1|. e is odd in t1, so within a face t1 is first oriented like the
//    face's first vertex's;
//  - demarcating curves: zeros of kappa(g_d), g_d the unit tangent maximising
//    C(v,v,v) = b0 v1^3 + 3 b1 v1^2 v2 + 3 b2 v1 v2^2 + b3 v2^3 in the principal frame, strength C(g_d).

#include <prominent/differential_quantities.h>

#include <CGAL/Origin.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <vector>

namespace prominent {

/// One extracted curve: points along it (on mesh edges) with the strength interpolated there.
template <typename Point>
struct Feature_polyline {
  std::vector<Point> points;
  std::vector<double> strengths;  ///< one per point
  bool is_closed = false;         ///< the last point joins the first
};

/// What an extraction did.
struct Curves_result {
  std::size_t number_of_crossing_faces = 0;  ///< faces where the scalar changes sign across two edges
  std::size_t number_of_kept_segments = 0;   ///< ... whose strength passed the threshold
  std::size_t number_of_polylines = 0;       ///< after dropping those shorter than the minimum
};

/// The scalar of one face's corners, made consistent within the face, with the strengths there; `is_valid`
/// false skips the face.
struct Face_samples {
  std::array<double, 3> values{};
  std::array<double, 3> strengths{};
  bool is_valid = true;
};

namespace internal {

/// curves with fewer segments than this are dropped by default: isolated noise crossings.
constexpr std::size_t default_minimal_curve_segments = 3;

/// returns the unit tangent angle (principal frame) maximising C(v,v,v) and the maximum, sampled at 1
/// degree and refined by golden-section search on the best sample's neighbourhood.
inline std::pair<double, double> demarcating_direction(const std::array<double, 4>& b) {
  const auto cubic = [&](double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return b[0] * c * c * c + 3 * b[1] * c * c * s + 3 * b[2] * c * s * s + b[3] * s * s * s;
  };
  constexpr double pi = 3.14159265358979323846, step = pi / 180;
  double best = 0, best_value = cubic(0);
  for (int k = 1; k < 360; ++k)
    if (cubic(k * step) > best_value) best = k * step, best_value = cubic(k * step);
  double low = best - step, high = best + step;
  constexpr double golden = 0.6180339887498949;
  for (int i = 0; i < 30; ++i) {
    const double a = high - golden * (high - low), c = low + golden * (high - low);
    (cubic(a) > cubic(c) ? high : low) = (cubic(a) > cubic(c) ? c : a);
  }
  const double angle = 0.5 * (low + high);
  return {angle, std::max(best_value, cubic(angle))};
}

}  // namespace internal

/// extracts the zero crossings of a per-face-consistent scalar: `samples_of(f)` returns the scalar and the
/// strength at the three corners of face `f` (in the order of `vertices_around_face`). A face whose values
/// change sign across exactly two edges gives a segment between the interpolated crossings; a segment is
/// kept when the mean strength at its ends is at least `strength_threshold`. Segments sharing an edge are
/// joined into polylines; polylines of fewer than `minimal_segments` segments are dropped.
/// \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \tparam VertexPointMap a readable vertex property map of points
template <typename TriangleMesh, typename VertexPointMap, typename SamplesOf>
Curves_result extract_zero_crossing_curves(
    const TriangleMesh& tmesh, VertexPointMap vpm, const SamplesOf& samples_of, double strength_threshold,
    std::vector<Feature_polyline<typename boost::property_traits<VertexPointMap>::value_type>>& polylines,
    std::size_t minimal_segments = internal::default_minimal_curve_segments) {
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  using edge_descriptor = typename boost::graph_traits<TriangleMesh>::edge_descriptor;
  Curves_result result;
  struct Crossing {
    Point point;
    double strength;
  };
  // Crossings by edge, and the kept segments as pairs of crossing indices.
  std::map<edge_descriptor, std::size_t> crossing_of_edge;
  std::vector<Crossing> crossings;
  std::vector<std::array<std::size_t, 2>> segments;
  for (auto f : faces(tmesh)) {
    const Face_samples s = samples_of(f);
    if (!s.is_valid) continue;
    std::array<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor, 3> h{};
    int k = 0;
    for (auto he : halfedges_around_face(halfedge(f, tmesh), tmesh))
      if (k < 3) h[k++] = he;
    if (k != 3) continue;
    // corner i is target(h_i), the i-th vertex of vertices_around_face; edge i joins corners i and i + 1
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
      const auto va = target(h[i], tmesh), vb = target(h[j], tmesh);
      const Point& pa = get(vpm, va);
      const Point& pb = get(vpm, vb);
      const Point p(pa.x() + t * (pb.x() - pa.x()), pa.y() + t * (pb.y() - pa.y()),
                    pa.z() + t * (pb.z() - pa.z()));
      const double strength = (1 - t) * s.strengths[i] + t * s.strengths[j];
      const edge_descriptor e = edge(halfedge(va, vb, tmesh).first, tmesh);
      auto inserted = crossing_of_edge.emplace(e, crossings.size());
      if (inserted.second) crossings.push_back({p, strength});
      ends[found] = inserted.first->second;
      end_strengths[found] = strength;
      ++found;
    }
    if (found != 2) continue;
    ++result.number_of_crossing_faces;
    if (0.5 * (end_strengths[0] + end_strengths[1]) < strength_threshold) continue;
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
    Feature_polyline<Point> line;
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
  const auto keep = [&](Feature_polyline<Point>&& line) {
    const std::size_t count = line.points.size() - (line.is_closed ? 0 : 1);
    if (count >= minimal_segments) polylines.push_back(std::move(line));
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

/// The curve families of `extract_curves`.
enum class Curve_type { relief_edge, ridge, valley, demarcating };

/// extracts curves of `type` from per-vertex quantities (indexed like `vertex_index`: the vertex's
/// position 0..n-1): `quantities` (jets, degree 3 for ridges and demarcating curves), and for relief edges
/// `relief_curvatures` (kappa(g)) and `relief_strengths`. Thresholds: relief edges on the step height
/// (mesh units), ridges and valleys on |k1|, demarcating curves on C(g_d).
template <typename TriangleMesh, typename VertexPointMap, typename Kernel>
Curves_result extract_curves(
    const TriangleMesh& tmesh, VertexPointMap vpm, Curve_type type,
    const std::vector<Differential_quantities<Kernel>>& quantities,
    const std::vector<double>& relief_curvatures, const std::vector<double>& relief_strengths,
    double strength_threshold,
    std::vector<Feature_polyline<typename boost::property_traits<VertexPointMap>::value_type>>& polylines,
    std::size_t minimal_segments = internal::default_minimal_curve_segments) {
  const auto index_map = get(boost::vertex_index, tmesh);
  const auto corners = [&](auto f) {
    std::array<std::size_t, 3> c{};
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, tmesh), tmesh))
      if (k < 3) c[k++] = std::size_t(get(index_map, v));
    return c;
  };
  if (type == Curve_type::relief_edge) {
    const auto samples = [&](auto f) {
      Face_samples s;
      const auto c = corners(f);
      for (int i = 0; i < 3; ++i)
        s.values[i] = relief_curvatures[c[i]], s.strengths[i] = relief_strengths[c[i]];
      return s;
    };
    return extract_zero_crossing_curves(tmesh, vpm, samples, strength_threshold, polylines, minimal_segments);
  }
  if (type == Curve_type::demarcating) {
    std::vector<double> kappa(quantities.size()), strength(quantities.size());
    for (std::size_t v = 0; v < quantities.size(); ++v) {
      const auto& q = quantities[v];
      const auto [angle, maximum] = internal::demarcating_direction({q.b[0], q.b[1], q.b[2], q.b[3]});
      const double c = std::cos(angle), s = std::sin(angle);
      kappa[v] = q.k1 * c * c + q.k2 * s * s;
      strength[v] = maximum;
    }
    const auto samples = [&](auto f) {
      Face_samples s;
      const auto c = corners(f);
      for (int i = 0; i < 3; ++i) s.values[i] = kappa[c[i]], s.strengths[i] = strength[c[i]];
      return s;
    };
    return extract_zero_crossing_curves(tmesh, vpm, samples, strength_threshold, polylines, minimal_segments);
  }
  const bool is_ridge = type == Curve_type::ridge;
  const auto samples = [&](auto f) {
    Face_samples s;
    std::array<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, 3> v{};
    int k = 0;
    for (auto w : vertices_around_face(halfedge(f, tmesh), tmesh))
      if (k < 3) v[k++] = w;
    const auto& t0 = quantities[std::size_t(get(index_map, v[0]))].t1;
    typename Kernel::Vector_3 t = CGAL::NULL_VECTOR;
    for (int i = 0; i < 3; ++i) {
      const auto& q = quantities[std::size_t(get(index_map, v[i]))];
      const double sign = (q.t1 * t0) >= 0 ? 1.0 : -1.0;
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
    typename Kernel::Vector_3 negative = CGAL::NULL_VECTOR, positive = CGAL::NULL_VECTOR;
    int negatives = 0;
    for (int i = 0; i < 3; ++i) {
      const auto& p = get(vpm, v[i]);
      const typename Kernel::Vector_3 position(p.x(), p.y(), p.z());
      if (s.values[i] < 0)
        negative = negative + position, ++negatives;
      else
        positive = positive + position;
    }
    if (negatives == 0 || negatives == 3) return s;  // no crossing: the extraction skips the face
    const double along = (negative / negatives - positive / (3 - negatives)) * t;
    if (is_ridge ? along <= 0 : along >= 0) s.is_valid = false;
    return s;
  };
  return extract_zero_crossing_curves(tmesh, vpm, samples, strength_threshold, polylines, minimal_segments);
}

}  // namespace prominent

#endif  // PROMINENT_EXTRACT_CURVES_H
