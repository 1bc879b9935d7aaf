// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The headless renderer on a ~1M-vertex synthetic relief: a 4000x3000 image (issue 5's target: < 10 s),
// coloured per vertex, at 1 and 2 threads, orthographic and perspective; and PNG encoding of the image.
#include <prominent/render/render.h>

#include <synthetic/synthetic_relief.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace {

namespace render = prominent::render;

/// the scene of the plane relief with ~`vertices` vertices, coloured by height, built once.
const render::Scene& relief_scene(std::size_t vertices) {
  static std::map<std::size_t, render::Scene> scenes;
  auto it = scenes.find(vertices);
  if (it != scenes.end()) return it->second;
  const auto relief =
      prominent::synthetic::generate_preset_relief("plane_rosette_letters", vertices, 0.15, false, 1);
  render::Scene scene;
  for (const auto& p : relief.input_positions) {
    scene.positions.push_back({p.x(), p.y(), p.z()});
    const auto grey = std::uint8_t(std::clamp(128 + 2000 * p.z(), 0.0, 255.0));
    scene.colors.push_back({grey, grey, grey});
  }
  for (const auto& t : relief.triangles)
    scene.triangles.push_back({std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])});
  return scenes.emplace(vertices, std::move(scene)).first->second;
}

/// range(0): vertices, range(1): threads, range(2): 1 for perspective.
void render_relief(benchmark::State& state) {
  const render::Scene& scene = relief_scene(std::size_t(state.range(0)));
  render::Render_settings settings;
  settings.width = 4000, settings.height = 3000;
  settings.threads = int(state.range(1));
  settings.view.elevation_degrees = 20;
  if (state.range(2)) settings.view.projection = render::Projection::perspective;
  std::size_t covered = 0;
  for (auto _ : state) {
    const render::Rendering r = render::render(scene, settings);
    covered = r.covered_pixels;
    benchmark::DoNotOptimize(r.image.rgba.data());
  }
  state.counters["vertices"] = double(scene.positions.size());
  state.counters["covered_pixels"] = double(covered);
}
BENCHMARK(render_relief)
    ->ArgsProduct({{1000000}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

void write_render_png(benchmark::State& state) {
  const render::Scene& scene = relief_scene(1000000);
  render::Render_settings settings;
  settings.width = 4000, settings.height = 3000;
  const render::Rendering r = render::render(scene, settings);
  const std::string path = (std::filesystem::temp_directory_path() / "prominent_bench_render.png").string();
  for (auto _ : state) render::write_png(path, r.image);
  state.counters["bytes"] = double(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(write_render_png)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace
