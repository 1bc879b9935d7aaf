// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Topology of a soup from the corners around each vertex: the fan test, and a linear-time equivalent
// of CGAL's is_polygon_soup_a_polygon_mesh (which fills a std::set with every edge and takes seconds
// on a million-vertex scan).

#include "polygon_soup.h"

#include <algorithm>
#include <numeric>

namespace prominent::io::internal {

namespace {

/// A polygon corner at a vertex: the polygon's vertices before and after it.
struct Corner {
  std::uint32_t previous, next;  // validated soups have fewer than 2^31 points
};

/// The corners of a soup grouped by vertex: those of vertex v are corners[start[v], start[v + 1]).
struct Vertex_corners {
  std::vector<std::size_t> start;
  std::vector<Corner> corners;
};

/// groups the corners of `soup` by vertex (a counting sort).
Vertex_corners group_corners(const Polygon_soup& soup) {
  Vertex_corners grouped;
  grouped.start.assign(soup.points.size() + 1, 0);
  for (std::int64_t index : soup.indices) ++grouped.start[std::size_t(index) + 1];
  std::partial_sum(grouped.start.begin(), grouped.start.end(), grouped.start.begin());
  grouped.corners.resize(soup.indices.size());
  std::vector<std::size_t> filled(grouped.start.begin(), grouped.start.end() - 1);
  for (std::size_t f = 0; f < soup.number_of_polygons(); ++f) {
    const std::size_t n = soup.polygon_size(f), offset = soup.offsets[f];
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t v = std::size_t(soup.indices[offset + k]);
      grouped.corners[filled[v]++] = Corner{std::uint32_t(soup.indices[offset + (k + n - 1) % n]),
                                            std::uint32_t(soup.indices[offset + (k + 1) % n])};
    }
  }
  return grouped;
}

/// Scratch space of `is_single_fan`, reused from one vertex to the next.
struct Fan_scratch {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> uses;  ///< (neighbour, corner) for both sides
  std::vector<std::size_t> roots;
};

/// returns true if `corners` (around one vertex) form one fan: every neighbour is in at most two corners
/// and the corners chain through shared neighbours. O(k log k) in the number k of corners: a vertex of a
/// hostile file can have millions.
bool is_single_fan(const Corner* corners, std::size_t size, Fan_scratch& scratch) {
  auto& uses = scratch.uses;
  uses.clear();
  for (std::size_t a = 0; a < size; ++a) {
    uses.emplace_back(corners[a].previous, std::uint32_t(a));
    uses.emplace_back(corners[a].next, std::uint32_t(a));
  }
  std::sort(uses.begin(), uses.end());
  auto& roots = scratch.roots;
  roots.resize(size);
  std::iota(roots.begin(), roots.end(), std::size_t(0));
  const auto root = [&](std::size_t i) {
    while (roots[i] != i) i = roots[i] = roots[roots[i]];
    return i;
  };
  for (std::size_t first = 0; first < uses.size();) {
    std::size_t last = first + 1;
    while (last < uses.size() && uses[last].first == uses[first].first) ++last;
    if (last - first > 2) return false;  // an edge of more than two polygons
    if (last - first == 2) roots[root(uses[first].second)] = root(uses[first + 1].second);
    first = last;
  }
  const std::size_t first = root(0);
  for (std::size_t a = 1; a < size; ++a)
    if (root(a) != first) return false;
  return true;
}

/// returns true if `values` holds a value twice; sorts it.
template <typename T>
bool has_repeated_value(std::vector<T>& values) {
  std::sort(values.begin(), values.end());
  return std::adjacent_find(values.begin(), values.end()) != values.end();
}

}  // namespace

std::size_t count_non_manifold_vertices(const Polygon_soup& soup) {
  const Vertex_corners grouped = group_corners(soup);
  std::vector<Corner> fan;
  Fan_scratch scratch;
  std::size_t count = 0;
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    // Corners of polygons that repeat v are degenerate, not a sign of non-manifoldness: left out.
    fan.clear();
    for (std::size_t c = grouped.start[v]; c < grouped.start[v + 1]; ++c) {
      const Corner& corner = grouped.corners[c];
      if (corner.previous != v && corner.next != v) fan.push_back(corner);
    }
    if (!fan.empty() && !is_single_fan(fan.data(), fan.size(), scratch)) ++count;
  }
  return count;
}

bool is_polygon_mesh(const Polygon_soup& soup) {
  // The conditions of PMP::is_polygon_soup_a_polygon_mesh: polygons of at least 3 distinct vertices, no
  // directed edge twice (so at most two polygons per edge, traversing it in opposite directions), and a
  // single fan of polygons around every vertex.
  std::vector<std::int64_t> polygon;
  for (std::size_t f = 0; f < soup.number_of_polygons(); ++f) {
    const std::size_t n = soup.polygon_size(f), offset = soup.offsets[f];
    if (n < 3) return false;
    const auto first = soup.indices.begin() + static_cast<std::ptrdiff_t>(offset);
    polygon.assign(first, first + static_cast<std::ptrdiff_t>(n));
    if (has_repeated_value(polygon)) return false;
  }
  const Vertex_corners grouped = group_corners(soup);
  Fan_scratch scratch;
  std::vector<std::uint32_t> nexts;
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const Corner* corners = grouped.corners.data() + grouped.start[v];
    const std::size_t size = grouped.start[v + 1] - grouped.start[v];
    nexts.clear();
    for (std::size_t a = 0; a < size; ++a) nexts.push_back(corners[a].next);
    if (has_repeated_value(nexts)) return false;  // the directed edge v -> next twice
    if (size > 0 && !is_single_fan(corners, size, scratch)) return false;
  }
  return true;
}

}  // namespace prominent::io::internal
