// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Reading and writing binary PLY at ~100k and ~1M vertices (a synthetic relief with curvature columns).
#include <prominent/io/mesh_io.h>

#include "relief_mesh.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

namespace {

using prominent::io::Mesh;

/// a scratch PLY of the relief with ~`vertices` vertices and ten float columns, written once.
const std::string& relief_file(std::size_t vertices) {
  static std::map<std::size_t, std::string> files;
  auto it = files.find(vertices);
  if (it != files.end()) return it->second;
  const Mesh mesh = prominent::benchmark::make_relief_mesh(
      prominent::synthetic::generate_preset_relief("plane_rosette_letters", vertices, 0.3, false, 1));
  prominent::io::Vertex_table table;
  for (const char* name :
       {"nx", "ny", "nz", "k1", "k2", "t1_x", "t1_y", "t1_z", "mean_curvature", "gaussian_curvature"})
    table.add(name, std::vector<float>(mesh.number_of_vertices(), 0.5f));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("prominent_bench_" + std::to_string(vertices) + ".ply"))
          .string();
  prominent::io::write_mesh(path, mesh, table);
  return files.emplace(vertices, path).first->second;
}

void read_ply(benchmark::State& state) {
  const std::string& path = relief_file(std::size_t(state.range(0)));
  std::size_t vertices = 0;
  for (auto _ : state) {
    Mesh mesh;
    prominent::io::Vertex_table table;
    prominent::io::read_mesh(path, mesh, &table);
    vertices = mesh.number_of_vertices();
  }
  state.counters["vertices"] = double(vertices);
  state.counters["MB"] = double(std::filesystem::file_size(path)) / 1e6;
}

void write_ply(benchmark::State& state) {
  const std::string& path = relief_file(std::size_t(state.range(0)));
  Mesh mesh;
  prominent::io::Vertex_table table;
  prominent::io::read_mesh(path, mesh, &table);
  const std::string out = path + ".out.ply";
  for (auto _ : state) prominent::io::write_mesh(out, mesh, table);
  std::remove(out.c_str());
  state.counters["vertices"] = double(mesh.number_of_vertices());
}

BENCHMARK(read_ply)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(write_ply)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
