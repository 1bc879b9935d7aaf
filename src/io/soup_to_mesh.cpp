// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// A valid polygon soup into a Surface_mesh in linear time: the mesh CGAL's polygon_soup_to_polygon_mesh
// makes, index for index. That function adds the polygons one by one with Euler::add_face, which looks
// for each edge of a new polygon among the halfedges around its vertex: around a vertex of degree d it
// pays d per polygon, d^2 in all (a disk of 200,000 triangles around one vertex: 93 s to read, 0.14 s here).
// Here the edges are found in a hash table, and the links CGAL's incremental construction leaves are
// set from the finished polygons.

#include "polygon_soup.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <vector>

namespace prominent::io::internal {

namespace {

using Halfedge_index = Mesh::Halfedge_index;
using Vertex_index = Mesh::Vertex_index;

/// The edges of a mesh under construction whose second polygon is still to come, keyed by their two
/// vertices: an open-addressing table (linear probing) of halfedge indices, the vertices read from the
/// mesh itself. An edge leaves the table when its second polygon takes it, so the table holds about the
/// border of the polygons added so far.
class Open_edges {
 public:
  explicit Open_edges(const Mesh& mesh) : mesh_(mesh), slots_(1024, empty) {}

  /// returns the halfedge from `a` to `b` of the edge between them and removes the edge, or a null
  /// halfedge if there is none.
  Halfedge_index take(Vertex_index a, Vertex_index b) {
    for (std::size_t slot = home(a, b);; slot = (slot + 1) & mask()) {
      const std::uint32_t value = slots_[slot];
      if (value == empty) return Halfedge_index();
      const Halfedge_index h(value);
      const Vertex_index to = mesh_.target(h), from = mesh_.target(mesh_.opposite(h));
      if ((from == a && to == b) || (from == b && to == a)) {
        remove(slot);
        return from == a ? h : mesh_.opposite(h);
      }
    }
  }

  /// adds the edge of halfedge `h`, which is not in the table.
  void add(Halfedge_index h) {
    if (2 * (count_ + 1) > slots_.size()) grow();
    place(std::uint32_t(h));
    ++count_;
  }

 private:
  static constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();

  std::size_t mask() const { return slots_.size() - 1; }

  /// returns the first slot of the edge between `a` and `b` (either order).
  std::size_t home(Vertex_index a, Vertex_index b) const {
    std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
    // a 64-bit mix (the finaliser of splitmix64)
    key = (key ^ (key >> 30)) * 0xBF58476D1CE4E5B9ull;
    key = (key ^ (key >> 27)) * 0x94D049BB133111EBull;
    key ^= key >> 31;
    return std::size_t(key) & mask();
  }

  std::size_t home_of(std::uint32_t value) const {
    const Halfedge_index h(value);
    return home(mesh_.target(h), mesh_.target(mesh_.opposite(h)));
  }

  void place(std::uint32_t value) {
    std::size_t slot = home_of(value);
    while (slots_[slot] != empty) slot = (slot + 1) & mask();
    slots_[slot] = value;
  }

  /// empties `slot` and moves back the entries after it that would no longer be found.
  void remove(std::size_t slot) {
    --count_;
    std::size_t hole = slot;
    for (std::size_t next = (hole + 1) & mask(); slots_[next] != empty; next = (next + 1) & mask()) {
      const std::size_t wanted = home_of(slots_[next]);
      // the entry at `next` may fill the hole if its home does not lie cyclically in (hole, next]
      const bool is_between =
          hole <= next ? (hole < wanted && wanted <= next) : (hole < wanted || wanted <= next);
      if (is_between) continue;
      slots_[hole] = slots_[next];
      hole = next;
    }
    slots_[hole] = empty;
  }

  void grow() {
    std::vector<std::uint32_t> entries(2 * slots_.size(), empty);
    entries.swap(slots_);
    for (const std::uint32_t value : entries)
      if (value != empty) place(value);
  }

  const Mesh& mesh_;
  std::vector<std::uint32_t> slots_;
  std::size_t count_ = 0;
};

template <typename PolygonRange>
void make_mesh(const std::vector<Point_3>& points, const PolygonRange& polygons, Mesh& mesh) {
  mesh.clear();
  // the reservation of polygon_soup_to_polygon_mesh, for the same memory
  mesh.reserve(Mesh::size_type(points.size()), Mesh::size_type(2 * polygons.size()),
               Mesh::size_type(polygons.size()));
  for (const Point_3& p : points) mesh.add_vertex(p);
  Open_edges open(mesh);
  std::vector<Halfedge_index> halfedges;  // of one polygon, halfedges[i] from corner i to corner i + 1
  for (const auto& polygon : polygons) {
    const std::size_t n = polygon.size();
    halfedges.resize(n);
    // Edges are numbered as add_face creates them: by polygon, then by corner; the halfedge of a new
    // edge that goes along the polygon is the edge's first.
    for (std::size_t i = 0; i < n; ++i) {
      const Vertex_index a{Mesh::size_type(polygon[i])}, b{Mesh::size_type(polygon[(i + 1) % n])};
      Halfedge_index h = open.take(a, b);
      if (h == Halfedge_index()) {
        h = mesh.add_edge(a, b);
        open.add(h);
      } else if (mesh.face(h) != Mesh::null_face()) {
        throw std::logic_error("make_polygon_mesh: a directed edge in two polygons (not a valid soup)");
      }
      halfedges[i] = h;
    }
    const Mesh::Face_index f = mesh.add_face();
    mesh.set_halfedge(f, halfedges[n - 1]);
    for (std::size_t i = 0; i < n; ++i) {
      mesh.set_face(halfedges[i], f);
      mesh.set_next(halfedges[i], halfedges[(i + 1) % n]);
      // a vertex that ends inside the surface keeps the halfedge into it of its last polygon, as with
      // add_face (which leaves a vertex's halfedge alone once the vertex is closed); border vertices below
      mesh.set_halfedge(mesh.target(halfedges[i]), halfedges[i]);
    }
  }
  // Border halfedges: every vertex of a valid soup has at most one border halfedge into it and one out
  // of it, linked to each other; the vertex's halfedge is the one into it (add_face leaves it so).
  for (const Halfedge_index h : mesh.halfedges())
    if (mesh.is_border(h)) mesh.set_halfedge(mesh.target(h), h);
  for (const Halfedge_index h : mesh.halfedges())
    if (mesh.is_border(h)) mesh.set_next(mesh.halfedge(mesh.source(h)), h);
}

}  // namespace

void make_polygon_mesh(const std::vector<Point_3>& points,
                       const std::vector<std::array<std::size_t, 3>>& triangles, Mesh& mesh) {
  make_mesh(points, triangles, mesh);
}

void make_polygon_mesh(const std::vector<Point_3>& points,
                       const std::vector<std::vector<std::size_t>>& polygons, Mesh& mesh) {
  make_mesh(points, polygons, mesh);
}

}  // namespace prominent::io::internal
