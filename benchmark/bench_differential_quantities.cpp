// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Jet fitting per vertex at ~100k and ~1M vertices on a synthetic relief with noise 0.3 l (degree 3,
// 2-ring): prominent's estimator with its default normal-equation traits and with CGAL's default
// Eigen_svd traits, 1 and 2 threads, and the plain CGAL baseline — CGAL::Monge_via_jet_fitting's own
// operator() with Eigen_svd in a sequential loop over the same neighbourhoods.
#include <prominent/Normal_equations_svd_traits.h>
#include <prominent/estimate_differential_quantities.h>

#include "relief_mesh.h"

#include "cli/malloc_tunables.h"
#include "core/neighborhood.h"

#include <CGAL/Eigen_svd.h>
#include <CGAL/Monge_via_jet_fitting.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>

namespace {

using prominent::io::Kernel;
using prominent::io::Mesh;

using prominent::benchmark::relief_mesh;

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

void plain_cgal_jet_fitting(benchmark::State& state) {
  const Mesh& mesh = relief_mesh(std::size_t(state.range(0)));
  using Local_kernel = CGAL::Simple_cartesian<double>;
  const prominent::Array_mesh flat = prominent::io::to_array_mesh(mesh);
  prominent::internal::Neighborhood_gatherer gatherer(flat.size());
  std::vector<prominent::Index> ring;
  std::vector<Local_kernel::Point_3> points;
  for (auto _ : state) {
    double checksum = 0;
    for (prominent::Index i = 0; i < flat.size(); ++i) {
      gatherer.gather_rings(flat, i, 2, ring);
      if (ring.size() < 11) continue;
      points.clear();
      for (auto j : ring) points.emplace_back(flat.points[j].x(), flat.points[j].y(), flat.points[j].z());
      CGAL::Monge_via_jet_fitting<Local_kernel> fitting;
      checksum += fitting(points.begin(), points.end(), 3, 3).principal_curvatures(0);
    }
    benchmark::DoNotOptimize(checksum);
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
BENCHMARK(plain_cgal_jet_fitting)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

}  // namespace

// the benchmarks run with the command line's malloc settings (src/cli/malloc_tunables.h), so that their
// timings are those of `prominent`; GLIBC_TUNABLES= (empty) measures glibc's defaults instead
int main(int argc, char** argv) {
  prominent::cli::request_malloc_tunables(argv);
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  benchmark::AddCustomContext("GLIBC_TUNABLES",
                              tunables != nullptr && *tunables != 0 ? tunables : "(none: glibc's defaults)");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
