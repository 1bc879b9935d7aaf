// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Jet fitting per vertex at ~100k and ~1M vertices: CGAL's default Eigen_svd traits against
// prominent's normal-equation traits, 1 and 2 threads, on a synthetic relief with noise 0.3 l.
#include <prominent/estimate_differential_quantities.h>

#include "relief_mesh.h"

#include <CGAL/Eigen_svd.h>

#include <benchmark/benchmark.h>

#include <map>

namespace {

using prominent::io::Kernel;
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

template <typename SvdTraits>
void jet_fitting(benchmark::State& state) {
  const Mesh& mesh = relief_mesh(std::size_t(state.range(0)));
  const int threads = int(state.range(1));
  std::vector<prominent::Differential_quantities<Kernel>> out(mesh.number_of_vertices());
  for (auto _ : state) {
    auto result = prominent::estimate_differential_quantities(
        mesh, CGAL::make_property_map(out),
        prominent::parameters::number_of_threads(threads).jet_degree(3).neighborhood_rings(2).svd_traits(
            SvdTraits()));
    benchmark::DoNotOptimize(result);
  }
  state.counters["vertices"] = double(mesh.number_of_vertices());
  state.counters["time_per_vertex"] =
      benchmark::Counter(double(mesh.number_of_vertices()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long vertices : {100000L, 1000000L})
    for (long threads : {1L, 2L}) b->Args({vertices, threads});
  b->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
}

BENCHMARK_TEMPLATE(jet_fitting, prominent::Normal_equations_svd_traits)->Apply(sizes);
BENCHMARK_TEMPLATE(jet_fitting, CGAL::Eigen_svd)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
