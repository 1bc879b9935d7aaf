// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// make_relief: writes a synthetic relief (benchmark/synthetic) as a mesh, the noisy input as geometry and,
// for PLY, the ground truth as vertex properties:
//   gt_x gt_y gt_z            clean position (the sharp relief)
//   gt_dir_x gt_dir_y gt_dir_z unit tangent perpendicular to the nearest feature curve (a line field)
//   gt_feature                1 on feature vertices, 0 elsewhere
//   gt_nx gt_ny gt_nz         outward unit normal of the clean surface
//   gt_curvature              normal curvature of the clean surface along gt_dir (convex positive)
//   gt_resolved_curvature     the same averaged across the feature over the mesh's resolution (h / 2)
// Deterministic: the same arguments give the same file on every machine.
// Exit codes: 0 written, 1 generation or output failed, 2 bad arguments.

#include <CLI/CLI.hpp>

#include "../relief_mesh.h"
#include "tool_support.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace synthetic = prominent::synthetic;
namespace io = prominent::io;
namespace tools = prominent::tools;

// The ground-truth columns.
io::Vertex_table ground_truth(const synthetic::Relief& relief) {
  const std::size_t n = relief.number_of_vertices();
  io::Vertex_table table;
  const auto add_vector = [&](const std::string& prefix, const std::vector<Eigen::Vector3d>& values,
                              const std::array<const char*, 3>& suffixes) {
    for (int k = 0; k < 3; ++k) {
      std::vector<float> column(n);
      for (std::size_t v = 0; v < n; ++v) column[v] = static_cast<float>(values[v][k]);
      table.add(prefix + suffixes[k], std::move(column));
    }
  };
  add_vector("gt_", relief.clean_positions, {"x", "y", "z"});
  add_vector("gt_dir_", relief.directions, {"x", "y", "z"});
  std::vector<float> feature(n), curvature(n), resolved(n);
  for (std::size_t v = 0; v < n; ++v) {
    feature[v] = relief.is_feature[v] ? 1.0f : 0.0f;
    curvature[v] = static_cast<float>(relief.curvatures[v]);
    resolved[v] = static_cast<float>(relief.resolved_curvatures[v]);
  }
  table.add("gt_feature", std::move(feature));
  add_vector("gt_", relief.clean_normals, {"nx", "ny", "nz"});
  table.add("gt_curvature", std::move(curvature));
  table.add("gt_resolved_curvature", std::move(resolved));
  return table;
}

bool has_ply_extension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string extension = path.substr(path.size() - 4);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".ply";
}

}  // namespace

int main(int argc, char** argv) {
  std::string preset, output;
  std::size_t vertices = 100000;
  double noise = 0.0;
  bool is_eroded = false;
  std::uint64_t seed = 1;

  std::string names;
  for (const std::string& name : synthetic::relief_preset_names())
    names += (names.empty() ? "" : ", ") + name;
  names += "; validation families (motif drawn from the seed): ";
  const std::vector<std::string> families = synthetic::validation_family_names();
  for (std::size_t i = 0; i < families.size(); ++i) names += (i ? ", " : "") + families[i];
  CLI::App app{
      "Writes a synthetic relief with ground truth (noisy input mesh; PLY adds gt_* vertex properties)."};
  app.add_option("--preset", preset, "relief preset or validation family: " + names)->required();
  app.add_option("--vertices", vertices, "target number of vertices (>= 100)")->capture_default_str();
  app.add_option("--noise", noise, "normal noise sigma in mean edge lengths (e.g. 0, 0.15, 0.3, 0.5)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_flag("--eroded", is_eroded, "input with a wider, shallower step than the ground truth");
  app.add_option("--seed", seed, "random seed (triangulation and noise)")->capture_default_str();
  app.add_option("-o,--output", output, "output mesh: .ply (with ground truth), .off, .obj or .stl")
      ->required();
  if (const auto exit_code = tools::parse_arguments(app, argc, argv)) return *exit_code;

  synthetic::Relief relief;
  try {
    if (std::find(families.begin(), families.end(), preset) != families.end()) {
      synthetic::Relief_parameters parameters = synthetic::validation_family(preset, vertices, noise, seed);
      parameters.is_eroded = is_eroded;
      relief = synthetic::generate_relief(parameters);
    } else {
      relief = synthetic::generate_preset_relief(preset, vertices, noise, is_eroded, seed);
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "make_relief: %s\n", e.what());
    return 2;
  }
  try {
    const io::Mesh mesh = prominent::benchmark::make_relief_mesh(relief);
    io::write_mesh(output, mesh, has_ply_extension(output) ? ground_truth(relief) : io::Vertex_table{});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_relief: %s\n", e.what());
    return 1;
  }
  std::size_t features = 0;
  for (std::uint8_t f : relief.is_feature) features += f;
  std::printf(
      "make_relief: wrote %s: %s, %zu vertices, %zu triangles, mean edge %.6g, noise sigma %.6g%s, "
      "%zu feature vertices\n",
      output.c_str(), preset.c_str(), relief.number_of_vertices(), relief.triangles.size(),
      relief.mean_edge_length, relief.noise_sigma, is_eroded ? ", eroded" : "", features);
  return 0;
}
