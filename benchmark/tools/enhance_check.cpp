// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// enhance_check: an independent check of an enhanced mesh against its input (issue 4, "Must show"): the
// faces whose normal turned by more than 90 degrees (flipped), and the self-intersecting face pairs before
// and after, by CGAL's Polygon_mesh_processing::self_intersections (the new ones: pairs that intersect after
// but not before). Both files are read with prominent's reader, so a repaired input gets the same vertices
// as the enhanced output written from it. Prints one Markdown table row.
// Usage: enhance_check INPUT ENHANCED [--name NAME]. Exit codes: 0 checked, 1 unreadable or different meshes.

#include <CLI/CLI.hpp>

#include "prominent/io/mesh_io.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iterator>
#include <set>
#include <utility>
#include <vector>

namespace {

using Mesh = prominent::io::Mesh;
using Face = Mesh::Face_index;

Eigen::Vector3d normal(const Mesh& mesh, Face f) {
  auto h = mesh.halfedge(f);
  auto point = [&](Mesh::Vertex_index v) {
    const auto& p = mesh.point(v);
    return Eigen::Vector3d(p.x(), p.y(), p.z());
  };
  const Eigen::Vector3d a = point(mesh.source(h)), b = point(mesh.target(h)),
                        c = point(mesh.target(mesh.next(h)));
  return (b - a).cross(c - a);
}

std::set<std::pair<std::size_t, std::size_t>> intersecting_pairs(const Mesh& mesh) {
  std::vector<std::pair<Face, Face>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(mesh, std::back_inserter(pairs));
  std::set<std::pair<std::size_t, std::size_t>> out;
  for (const auto& [f, g] : pairs) out.insert(std::minmax(std::size_t(f), std::size_t(g)));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"enhance_check: flipped faces and new self-intersections of an enhanced mesh"};
  std::string input_path, output_path, name;
  app.add_option("input", input_path, "the mesh before enhancement")->required();
  app.add_option("enhanced", output_path, "the enhanced mesh")->required();
  app.add_option("--name", name, "row label (default: the input file)");
  CLI11_PARSE(app, argc, argv);
  try {
    Mesh input, output;
    prominent::io::read_mesh(input_path, input);
    prominent::io::read_mesh(output_path, output);
    if (input.number_of_vertices() != output.number_of_vertices() ||
        input.number_of_faces() != output.number_of_faces())
      throw std::runtime_error("the meshes differ in size");
    std::size_t flipped = 0, degenerate = 0;
    double largest_move = 0;
    for (Face f : output.faces()) {
      const Eigen::Vector3d before = normal(input, f), after = normal(output, f);
      if (after.squaredNorm() == 0) ++degenerate;
      if (before.squaredNorm() > 0 && !(before.dot(after) > 0)) ++flipped;
    }
    for (auto v : output.vertices())
      largest_move =
          std::max(largest_move, std::sqrt(CGAL::squared_distance(input.point(v), output.point(v))));
    const auto start = std::chrono::steady_clock::now();
    const auto before = intersecting_pairs(input), after = intersecting_pairs(output);
    std::size_t created = 0;
    for (const auto& pair : after) created += before.count(pair) == 0;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("| %s | %zu | %zu | %zu | %zu | %zu | %zu | %.4g | %.1f s |\n",
                (name.empty() ? input_path : name).c_str(), std::size_t(output.number_of_vertices()), flipped,
                degenerate, before.size(), after.size(), created, largest_move, seconds);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "enhance_check: %s\n", error.what());
    return 1;
  }
  return 0;
}
