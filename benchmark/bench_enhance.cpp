// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Relief enhancement at ~100k and ~1M vertices (synthetic relief, noise 0.3 l), 1 and 2 threads: the whole
// `enhance_relief` at its defaults (field on the pre-smoothed copy, bilateral filter, flow, safety check),
// next to Fleishman's filter with the same number of filter iterations (with and without the safety check).
#include <prominent/enhance_relief.h>

#include "relief_mesh.h"

#include <benchmark/benchmark.h>

#include <map>

namespace {

using prominent::io::Mesh;

/// the benchmark relief with about `vertices` vertices, generated once per size.
const Mesh& relief_mesh(std::size_t vertices) {
  static std::map<std::size_t, Mesh> cache;
  auto it = cache.find(vertices);
  if (it == cache.end())
    it = cache
             .emplace(vertices,
                      prominent::benchmark::make_relief_mesh(prominent::synthetic::generate_preset_relief(
                          "plane_rosette_letters", vertices, 0.3, false, 1)))
             .first;
  return it->second;
}

void set_counters(benchmark::State& state, const Mesh& mesh) {
  state.counters["vertices"] = double(mesh.number_of_vertices());
  state.counters["time_per_vertex"] =
      benchmark::Counter(double(mesh.number_of_vertices()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void enhance_relief(benchmark::State& state) {
  const Mesh& input = relief_mesh(std::size_t(state.range(0)));
  prominent::Enhancement_result result;
  for (auto _ : state) {
    state.PauseTiming();
    Mesh mesh = input;
    state.ResumeTiming();
    result = prominent::enhance_relief(mesh, prominent::parameters::number_of_threads(int(state.range(1))));
    benchmark::DoNotOptimize(result);
  }
  set_counters(state, input);
  state.counters["field_s"] = result.field_seconds;
  state.counters["bilateral_s"] = result.bilateral_seconds;
  state.counters["flow_s"] = result.flow_seconds;
  state.counters["flow_iterations"] = result.flow.iterations;
  state.counters["held_back"] = double(result.number_of_held_back);
}

void fleishman_filter(benchmark::State& state) {
  const Mesh& input = relief_mesh(std::size_t(state.range(0)));
  const bool is_safe = state.range(2) != 0;
  for (auto _ : state) {
    state.PauseTiming();
    Mesh mesh = input;
    state.ResumeTiming();
    auto result = prominent::enhance_relief(
        mesh, prominent::parameters::filter_kind(prominent::Bilateral_filter_kind::fleishman)
                  .inflation_factor(0.)  // the published filter, one pass per iteration
                  .do_safety_check(is_safe)
                  .number_of_threads(int(state.range(1)))
                  .flow_iterations(0));  // the default number of filter iterations, no flow
    benchmark::DoNotOptimize(result);
  }
  set_counters(state, input);
}

}  // namespace

BENCHMARK(enhance_relief)
    ->ArgNames({"vertices", "threads"})
    ->Args({100000, 1})
    ->Args({100000, 2})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(fleishman_filter)
    ->ArgNames({"vertices", "threads", "safe"})
    ->Args({100000, 1, 1})
    ->Args({100000, 2, 1})
    ->Args({100000, 2, 0})
    ->Args({1000000, 1, 1})
    ->Args({1000000, 2, 1})
    ->Args({1000000, 2, 0})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
