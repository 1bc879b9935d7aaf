// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the repair of polygon soups. The input bytes are decoded into a small soup whose
// points lie on a 4x4x4 grid (so duplicate points, collinear corners, repeated and flipped polygons,
// non-manifold edges and vertices are frequent, as the fuzzer would rarely find them in raw text), written
// as OFF and read: validation, CGAL's repair steps and the orientation of `read_mesh`, the report of
// `prominent info` and a write of the result, which must read back (with the same size, unless it has
// duplicate faces).

#include "fuzz_support.h"

#include <prominent/io/mesh_io.h>
#include <prominent/io/mesh_report.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

constexpr std::size_t grid_side = 4;

/// decodes `data` into OFF text: a point count, the points (one byte each, a grid cell), then polygons
/// (a byte for the size, 3 to 6, then one byte per index, modulo the point count).
std::string soup_as_off(const std::uint8_t* data, std::size_t size) {
  std::size_t at = 0;
  const auto next = [&]() -> unsigned { return at < size ? data[at++] : 0; };
  const std::size_t points = 1 + next() % 48;
  std::string vertices;
  for (std::size_t p = 0; p < points; ++p) {
    const unsigned cell = next();
    vertices += std::to_string(cell % grid_side) + " " + std::to_string(cell / grid_side % grid_side) + " " +
                std::to_string(cell / (grid_side * grid_side) % grid_side) + "\n";
  }
  std::string faces;
  std::size_t face_count = 0;
  while (at < size) {
    const std::size_t corners = 3 + next() % 4;
    faces += std::to_string(corners);
    for (std::size_t k = 0; k < corners; ++k) faces += " " + std::to_string(next() % points);
    faces += "\n";
    ++face_count;
  }
  return "OFF\n" + std::to_string(points) + " " + std::to_string(face_count) + " 0\n" + vertices + faces;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string input = prominent::fuzz::scratch_path(".off");
  static const std::string output = prominent::fuzz::scratch_path("-out.ply");
  const std::string off = soup_as_off(data, size);
  prominent::fuzz::write_file(input, off.data(), off.size());
  prominent::io::Mesh mesh;
  try {
    prominent::io::read_mesh(input, mesh);
  } catch (const prominent::io::Mesh_io_error&) {
    return 0;  // no faces, or a soup the repair cannot make manifold: refused with a message
  }
  prominent::io::count_degenerate_faces(mesh);
  prominent::io::compute_mesh_report(input);
  prominent::io::write_mesh(output, mesh);
  prominent::io::Mesh again;
  prominent::io::read_mesh(output, again);  // our own output must read (a Mesh_io_error here is a bug)
  // It reads back as written unless it has two faces on the same corners (a Surface_mesh may, through
  // multi-edges, when the triangulation of a degenerate polygon makes them; as a soup that needs repair).
  const bool is_same = again.number_of_vertices() == mesh.number_of_vertices() &&
                       again.number_of_faces() == mesh.number_of_faces();
  if (!is_same && prominent::io::compute_mesh_report(output).soup.duplicate_polygons == 0) std::abort();
  return 0;
}
