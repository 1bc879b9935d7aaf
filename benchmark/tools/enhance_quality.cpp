// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// enhance_quality: the enhancement-quality benchmark of issue 4 (BENCHMARKS.md, "Metrics: Enhancement").
// Scores, against the clean surface, the mean angle between corresponding face normals (degrees) and the
// mean distance from the result's vertices to the clean surface (in mean edge lengths of the clean mesh)
// of: the input, Taubin lambda|mu smoothing, CGAL's smooth_shape, Fleishman's bilateral filter (each at
// its best swept parameters for that mesh: an oracle), the prominent bilateral filter alone (step 1) and
// the full enhancement (steps 1 + 2), both at the library defaults. Eroded reliefs are scored against the
// sharp original. Prints Markdown tables.
//   default mode: synthetic families x noise {0.15, 0.3, 0.5}, eroded families at noise {0.15, 0.3}, and the
//                 denoising pairs found in --pairs (a directory with NAME_original.obj, NAME_noisy_*.obj);
//   --sweep:      a coordinate sweep of the enhancement's parameters at noise 0.3 (plain and eroded);
//   --set validation --seeds S1,S2 [--noise 0,0.15,0.3,0.5] (issue 11, item 5): the generator's validation
//                 families (20k vertices unless --vertices) x noise x seeds; Taubin, Fleishman and bilateral
//                 normal filtering (bilateral_normal_filter.h) tuned against the truth case by case, ours at
//                 the defaults, the normal filter without and with the flow; also the flat roughness
//                 (`Reference::flat_roughness`) of each and of the truth, the margins of ours over the best
//                 tuned baseline, and a summary line per seed (the sweeps: --taubin-iterations,
//                 --normal-filter-sigmas, --normal-filter-iterations, --normal-filter-vertex-iterations);
//   --check-normal-filter --pairs DIR: the bilateral normal filtering baseline on the pairs, at the peer
//                 code's defaults and at its best of the validation sweep.
// Exit codes: 0 done, 1 a computation failed, 2 bad arguments.

#include <CLI/CLI.hpp>

#include "bilateral_normal_filter.h"
#include "denoise_reference.h"
#include "prominent/enhance_relief.h"
#include "prominent/internal/mesh_scale.h"
#include "prominent/io/mesh_io.h"
#include "prominent/parameters.h"
#include "relief_mesh.h"
#include "synthetic/synthetic_relief.h"
#include "tool_support.h"

#include <CGAL/Polygon_mesh_processing/smooth_shape.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

using prominent::benchmark::Reference;
using prominent::benchmark::Roughness_bands;
using prominent::benchmark::to_eigen;
namespace synthetic = prominent::synthetic;
namespace io = prominent::io;
namespace np = prominent::parameters;
namespace pmp = CGAL::Polygon_mesh_processing;
using Mesh = io::Mesh;
using Point = io::Kernel::Point_3;
using Vertex = Mesh::Vertex_index;
using prominent::absolute_length;
using prominent::Bilateral_filter_kind;

const std::array<std::string, 3> family_names = {"plane_rosette_letters", "cylinder_rings_strokes",
                                                 "sphere_meander_rings"};
constexpr std::array<double, 3> noise_levels = {0.15, 0.3, 0.5};
constexpr std::array<double, 2> eroded_noise_levels = {0.15, 0.3};
constexpr double sweep_noise = 0.3;

// the baselines' sweeps (lengths and times relative to the median edge length l of the input)
const std::vector<int> taubin_iterations = {1, 2, 3, 5, 8, 12, 20, 30, 50};
constexpr double taubin_lambda = 0.5, taubin_mu = -0.53;
const std::vector<double> smooth_shape_times = {0.03, 0.1, 0.3, 1, 3};  // x l^2
const std::vector<int> smooth_shape_iterations = {1, 2, 4};
const std::vector<double> fleishman_scales = {0.75, 1, 1.5, 2, 3};  // x l
const std::vector<int> fleishman_iterations = {1, 2, 3, 5, 8, 12, 20};

/// One benchmark mesh: its noisy input and its clean reference.
struct Case {
  std::string name;
  Mesh input;
  std::unique_ptr<Reference> reference;
  double l = 0;  ///< median edge length of the input
};

Mesh with_positions(const synthetic::Relief& relief, const std::vector<Eigen::Vector3d>& positions) {
  Mesh mesh = prominent::benchmark::make_relief_mesh(relief);
  for (auto v : mesh.vertices()) {
    const auto& p = positions[std::size_t(v)];
    mesh.point(v) = Point(p.x(), p.y(), p.z());
  }
  return mesh;
}

/// returns the case `name` of a generated relief: its noisy input against its clean truth.
Case case_of(const synthetic::Relief& relief, std::string name) {
  Case c;
  c.name = std::move(name);
  c.input = with_positions(relief, relief.input_positions);
  c.reference = std::make_unique<Reference>(with_positions(relief, relief.clean_positions));
  c.l = prominent::internal::median_edge_length(c.input, c.input.points());
  return c;
}

Case relief_case(const std::string& family, double noise, bool is_eroded, std::size_t vertices) {
  char name[128];
  std::snprintf(name, sizeof name, "%s%s, noise %.2f", family.c_str(), is_eroded ? " eroded" : "", noise);
  return case_of(synthetic::generate_preset_relief(family, vertices, noise, is_eroded, 1), name);
}

/// A score and the parameters it was reached with.
struct Score {
  double normal = 0, distance = 0;
  std::string parameters;
  double seconds = 0;
  double roughness = 0;  ///< flat roughness (degrees; `Reference::flat_roughness`)
};

Score score(const Case& c, const Mesh& mesh, std::string parameters) {
  return Score{c.reference->normal_error(mesh), c.reference->distance_error(mesh), std::move(parameters), 0,
               c.reference->flat_roughness(mesh)};
}

/// keeps the better of two scores by normal error.
void keep_best(Score& best, const Score& candidate) {
  if (best.parameters.empty() || candidate.normal < best.normal) best = candidate;
}

std::string format(const char* pattern, double a, double b = 0) {
  char text[128];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

/// Taubin lambda|mu smoothing with uniform weights; border vertices fixed.
Score best_taubin(const Case& c, const std::vector<int>& sweep = taubin_iterations) {
  Mesh mesh = c.input;
  const std::size_t n = mesh.number_of_vertices();
  std::vector<Eigen::Vector3d> x(n), delta(n);
  for (auto v : mesh.vertices()) x[std::size_t(v)] = to_eigen(mesh.point(v));
  std::vector<std::uint8_t> is_border(n, 0);
  for (auto v : mesh.vertices()) is_border[std::size_t(v)] = mesh.is_border(v) ? 1 : 0;
  auto step = [&](double factor) {
    for (auto v : mesh.vertices()) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int count = 0;
      for (auto w : vertices_around_target(mesh.halfedge(v), mesh)) sum += x[std::size_t(w)], ++count;
      delta[std::size_t(v)] = count > 0 && !is_border[std::size_t(v)]
                                  ? Eigen::Vector3d(sum / count - x[std::size_t(v)])
                                  : Eigen::Vector3d::Zero();
    }
    for (std::size_t i = 0; i < n; ++i) x[i] += factor * delta[i];
  };
  Score best;
  int done = 0;
  for (int iterations : sweep) {
    for (; done < iterations; ++done) step(taubin_lambda), step(taubin_mu);
    for (auto v : mesh.vertices())
      mesh.point(v) = Point(x[std::size_t(v)].x(), x[std::size_t(v)].y(), x[std::size_t(v)].z());
    keep_best(best, score(c, mesh, format("%g iterations", iterations)));
  }
  return best;
}

/// CGAL's smooth_shape (implicit mean curvature flow), swept over the time step and the iterations.
Score best_smooth_shape(const Case& c) {
  Score best;
  for (double time : smooth_shape_times)
    for (int iterations : smooth_shape_iterations) {
      Mesh mesh = c.input;
      pmp::smooth_shape(mesh, time * c.l * c.l, CGAL::parameters::number_of_iterations(iterations));
      keep_best(best,
                score(c, mesh, format("time %g l^2, ", time) + std::to_string(iterations) + " iterations"));
    }
  return best;
}

/// Fleishman's filter (the prominent filter without its field term), swept over sigma_c and iterations.
Score best_fleishman(const Case& c, int threads) {
  Score best;
  for (double scale : fleishman_scales) {
    Mesh mesh = c.input;
    int done = 0;
    for (int iterations : fleishman_iterations) {
      prominent::enhance_relief(mesh, np::filter_kind(Bilateral_filter_kind::fleishman)
                                          .inflation_factor(0.)  // the published filter
                                          .filter_scale(absolute_length(scale * c.l))
                                          .number_of_threads(threads)
                                          .bilateral_iterations(iterations - done)
                                          .flow_iterations(0));
      done = iterations;
      keep_best(best, score(c, mesh, format("sigma_c %g l, %g iterations", scale, iterations)));
    }
  }
  return best;
}

/// The enhancement's own parameters (lengths in l), at the library's defaults.
struct Enhance_parameters {
  double filter_scale = prominent::Enhance_settings{}.filter_scale.value;
  int bilateral_iterations = prominent::Enhance_settings{}.bilateral_iterations;
  double inflation = prominent::Enhance_settings{}.inflation_factor;
  int flow_iterations = prominent::default_flow_iterations;
  double flow_step = prominent::Enhance_settings{}.flow_step.value;
  double flow_step_cap = prominent::Enhance_settings{}.flow_step_cap.value;
  double height_range_radius = prominent::Enhance_settings{}.height_range_radius.value;

  std::string describe() const {
    char text[256];
    std::snprintf(text, sizeof text,
                  "sigma_c %gl, %d bilateral it., mu %g, flow %s it., tau %g l^2, cap %gl, radius %gl",
                  filter_scale, bilateral_iterations, inflation,
                  flow_iterations < 0 ? "auto" : std::to_string(flow_iterations).c_str(), flow_step,
                  flow_step_cap, height_range_radius);
    return text;
  }
};

/// runs `enhance_relief` on a copy of `c`'s input; `is_full`: both steps, else the filter alone.
Score run_enhancement(const Case& c, const Enhance_parameters& p, bool is_full, int threads,
                      std::string* summary = nullptr) {
  Mesh mesh = c.input;
  const auto start = std::chrono::steady_clock::now();
  const prominent::Enhancement_result result =
      prominent::enhance_relief(mesh, np::filter_kind(Bilateral_filter_kind::prominent)
                                          .filter_scale(prominent::edge_lengths(p.filter_scale))
                                          .bilateral_iterations(p.bilateral_iterations)
                                          .inflation_factor(p.inflation)
                                          .flow_iterations(is_full ? p.flow_iterations : 0)
                                          .flow_step(prominent::edge_lengths(p.flow_step))
                                          .flow_step_cap(prominent::edge_lengths(p.flow_step_cap))
                                          .height_range_radius(prominent::edge_lengths(p.height_range_radius))
                                          .number_of_threads(threads));
  Score s = score(c, mesh, is_full ? "defaults" : "defaults, flow off");
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (summary) {
    char text[256];
    std::snprintf(text, sizeof text, "flow %d it., frozen %.1f%%, held back %zu, largest move %.2f l",
                  result.flow.iterations, 100 * result.flow.frozen_fraction, result.number_of_held_back,
                  result.largest_move / result.median_edge_length);
    *summary = text;
  }
  return s;
}

/// runs `enhance_relief` with the filter `kind` at its defaults (the normal filter: automatic iterations)
/// on a copy of `c`'s input; `is_full`: then the flow, `default_flow_iterations`.
Score run_filter(const Case& c, Bilateral_filter_kind kind, bool is_full, int threads) {
  Mesh mesh = c.input;
  const auto start = std::chrono::steady_clock::now();
  const prominent::Enhancement_result result =
      prominent::enhance_relief(mesh, np::filter_kind(kind).number_of_threads(threads).flow_iterations(
                                          is_full ? prominent::default_flow_iterations : 0));
  Score s = score(c, mesh, std::to_string(result.bilateral.iterations) + " it.");
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

struct Row {
  std::string name;
  Score input, taubin, smooth_shape, fleishman, bilateral, full, normals, normals_full;
  std::string full_summary;
};

Row evaluate(const Case& c, int threads, bool has_baselines) {
  Row row;
  row.name = c.name;
  row.input = score(c, c.input, "-");
  if (has_baselines) {
    row.taubin = best_taubin(c);
    row.smooth_shape = best_smooth_shape(c);
    row.fleishman = best_fleishman(c, threads);
  } else {  // printed as nan: not measured
    for (Score* baseline : {&row.taubin, &row.smooth_shape, &row.fleishman})
      baseline->normal = baseline->distance = std::numeric_limits<double>::quiet_NaN();
  }
  row.bilateral = run_enhancement(c, Enhance_parameters{}, false, threads);
  row.full = run_enhancement(c, Enhance_parameters{}, true, threads, &row.full_summary);
  row.normals = run_filter(c, Bilateral_filter_kind::normals, false, threads);
  row.normals_full = run_filter(c, Bilateral_filter_kind::normals, true, threads);
  return row;
}

void print_tables(const std::vector<Row>& rows) {
  const auto print_table = [&](const char* title, const char* format, double Score::*member) {
    std::printf("\n#### %s\n\n", title);
    std::printf(
        "| mesh | input | Taubin | smooth_shape | Fleishman | prominent bilateral | full enhancement | "
        "normal "
        "filter | normal filter + flow |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows)
      std::printf(format, r.name.c_str(), r.input.*member, r.taubin.*member, r.smooth_shape.*member,
                  r.fleishman.*member, r.bilateral.*member, r.full.*member, r.normals.*member,
                  r.normals_full.*member);
  };
  print_table("Mean face-normal error (degrees)",
              "| %s | %.2f | %.2f | %.2f | %.2f | %.2f | **%.2f** | %.2f | %.2f |\n", &Score::normal);
  print_table("Mean vertex distance to the clean surface (mean edge lengths)",
              "| %s | %.3f | %.3f | %.3f | %.3f | %.3f | **%.3f** | %.3f | %.3f |\n", &Score::distance);
  std::printf("\n#### Best baseline parameters and what the enhancement did\n\n");
  std::printf(
      "| mesh | Taubin | smooth_shape | Fleishman | full enhancement (time incl. field) "
      "|\n|---|---|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| %s | %s | %s | %s | %s, %.1f s |\n", r.name.c_str(), r.taubin.parameters.c_str(),
                r.smooth_shape.parameters.c_str(), r.fleishman.parameters.c_str(), r.full_summary.c_str(),
                r.full.seconds);
  std::fflush(stdout);
}

/// the coordinate sweep of the enhancement's parameters: mean normal error over the noise-0.3 cases.
void sweep(const std::vector<Case>& cases, int threads) {
  auto evaluate_mean = [&](const Enhance_parameters& p) {
    double normal = 0, distance = 0;
    for (const Case& c : cases) {
      const Score s = run_enhancement(c, p, true, threads);
      normal += s.normal / double(cases.size());
      distance += s.distance / double(cases.size());
    }
    std::printf("| %s | %.3f | %.4f |\n", p.describe().c_str(), normal, distance);
    std::fflush(stdout);
    return normal;
  };
  std::printf("| parameters | mean normal error (deg) | mean distance (edges) |\n|---|---|---|\n");
  Enhance_parameters best;
  double best_error = evaluate_mean(best);
  auto try_values = [&](auto member, const auto& values) {
    for (auto value : values) {
      Enhance_parameters p = best;
      p.*member = value;
      if (p.*member == best.*member) continue;
      const double error = evaluate_mean(p);
      if (error < best_error) best_error = error, best = p;
    }
  };
  for (int pass = 0; pass < 2; ++pass) {
    try_values(&Enhance_parameters::filter_scale, std::vector<double>{1.25, 1.5, 1.75, 2.0, 2.5});
    try_values(&Enhance_parameters::bilateral_iterations, std::vector<int>{2, 3, 4, 5, 8});
    try_values(&Enhance_parameters::inflation, std::vector<double>{0, 0.5, 1});
    try_values(&Enhance_parameters::flow_step, std::vector<double>{0.02, 0.05, 0.08, 0.1, 0.2});
    try_values(&Enhance_parameters::flow_step_cap, std::vector<double>{0.05, 0.1, 0.2});
    try_values(&Enhance_parameters::flow_iterations, std::vector<int>{3, 5, 10, 20, 40});
    try_values(&Enhance_parameters::height_range_radius, std::vector<double>{2, 3, 4});
  }
  std::printf("\nbest: %s, mean normal error %.3f\n", best.describe().c_str(), best_error);
}

// The validation set (issue 11, item 5): the validation families of the generator x noise levels x seeds,
// each scored against its clean truth. The baselines are tuned against the truth case by case (an oracle:
// the parameters of their sweep with the lowest normal error; its distance and roughness are those of the
// same parameters); ours run at the library's defaults.

/// The sweeps of the validation set's tuned baselines (Fleishman's is the presets' own).
struct Validation_sweeps {
  /// Taubin's iterations: the presets' sweep and longer, since its best on the presets was often its last
  std::vector<int> taubin_iterations = {1, 2, 3, 5, 8, 12, 20, 30, 50, 80, 120, 200};
  /// bilateral normal filtering (bilateral_normal_filter.h): range sigmas, the normal iterations
  /// (checkpoints of one run per sigma) and the vertex iterations (checkpoints of one fit); sigma_s is the
  /// mean centroid spacing
  std::vector<double> normal_filter_range_sigmas = {0.2, 0.35, 0.5};
  std::vector<int> normal_filter_iterations = {2, 5, 10, 20};
  std::vector<int> normal_filter_vertex_iterations = {10, 20};
};

/// returns "a / b / c" of `values`.
template <typename T>
std::string join(const std::vector<T>& values) {
  std::string text;
  for (const T& value : values) {
    char item[32];
    std::snprintf(item, sizeof item, "%g", double(value));
    text += (text.empty() ? "" : " / ") + std::string(item);
  }
  return text;
}
/// the flat roughness the issue accepts: at most this many times the truth's.
constexpr double roughness_tolerance = 1.5;

/// bilateral normal filtering (Zheng et al. 2011, local scheme, then Sun et al.'s vertex update), swept.
Score best_bilateral_normal_filter(const Case& c, const Validation_sweeps& sweeps) {
  const prominent::benchmark::Bilateral_normal_filter filter(c.input);
  const double sigma_s = filter.centroid_spacing();
  Mesh mesh = c.input;
  Score best;
  for (double sigma_r : sweeps.normal_filter_range_sigmas) {
    std::vector<Eigen::Vector3d> normals = filter.input_normals();
    int done = 0;
    for (int iterations : sweeps.normal_filter_iterations) {
      for (; done < iterations; ++done) filter.filter_normals(normals, sigma_s, sigma_r);
      std::vector<Eigen::Vector3d> x = filter.input_positions();
      int fitted = 0;
      for (int vertex_iterations : sweeps.normal_filter_vertex_iterations) {
        filter.fit_vertices(x, normals, vertex_iterations - fitted);
        fitted = vertex_iterations;
        for (auto v : mesh.vertices()) {
          const Eigen::Vector3d& p = x[std::size_t(v)];
          mesh.point(v) = Point(p.x(), p.y(), p.z());
        }
        char text[128];
        std::snprintf(text, sizeof text, "sigma_r %g, %d normal it., %d vertex it.", sigma_r, iterations,
                      vertex_iterations);
        keep_best(best, score(c, mesh, text));
      }
    }
  }
  return best;
}

/// The settings of "ours, defaults" the command line changed (to choose a default: --ours-...).
struct Ours_overrides {
  int bilateral_iterations = prominent::Enhance_settings{}.bilateral_iterations;
  int flow_iterations = prominent::Enhance_settings{}.flow_iterations;
  int tangential_iterations = prominent::Enhance_settings{}.tangential_iterations;
  double normal_range_sigma = prominent::Enhance_settings{}.normal_range_sigma;
  double normal_range_factor = prominent::Enhance_settings{}.normal_range_factor;
  double normal_along_factor = prominent::Enhance_settings{}.normal_along_factor;
  double normal_unguided_spread_factor = prominent::Enhance_settings{}.normal_unguided_spread_factor;
};
Ours_overrides ours_overrides;

/// runs `enhance_relief` at the library's defaults (the full pipeline) on a copy of `c`'s input.
/// ... and sets `bands`, if given, to the flat roughness of the result beside the relief and away from it.
Score run_defaults(const Case& c, int threads, Roughness_bands* bands = nullptr) {
  Mesh mesh = c.input;
  const auto start = std::chrono::steady_clock::now();
  const prominent::Enhancement_result result = prominent::enhance_relief(
      mesh, np::number_of_threads(threads)
                .bilateral_iterations(ours_overrides.bilateral_iterations)
                .flow_iterations(ours_overrides.flow_iterations)
                .tangential_iterations(ours_overrides.tangential_iterations)
                .normal_range_sigma(ours_overrides.normal_range_sigma)
                .normal_range_factor(ours_overrides.normal_range_factor)
                .normal_along_factor(ours_overrides.normal_along_factor)
                .normal_unguided_spread_factor(ours_overrides.normal_unguided_spread_factor));
  Score s = score(c, mesh, std::to_string(result.bilateral.iterations) + " it.");
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (bands != nullptr) *bands = c.reference->flat_roughness_bands(mesh);
  return s;
}

Case validation_case(const std::string& family, double noise, std::uint64_t seed, std::size_t vertices) {
  return case_of(synthetic::generate_relief(synthetic::validation_family(family, vertices, noise, seed)),
                 family);
}

struct Validation_row {
  std::string family;
  std::uint64_t seed = 0;
  double noise = 0;
  double clean_roughness = 0;  ///< the flat roughness of the truth itself
  Score input, taubin, fleishman, normal_filter, defaults, prominent, prominent_flow;
  Roughness_bands bands;  ///< of ours, defaults (and of the truth)
  double seconds = 0;     ///< the whole case, baselines included
};

/// the baselines and ours, in column order.
const std::array<std::pair<const char*, Score Validation_row::*>, 3> validation_baselines = {
    {{"Taubin*", &Validation_row::taubin},
     {"Fleishman*", &Validation_row::fleishman},
     {"bilateral normal*", &Validation_row::normal_filter}}};
const std::array<std::pair<const char*, Score Validation_row::*>, 3> validation_ours = {
    {{"ours, defaults", &Validation_row::defaults},
     {"prominent filter", &Validation_row::prominent},
     {"prominent + flow (the defaults before)", &Validation_row::prominent_flow}}};

/// the best tuned baseline's value of `metric` on `r` (each baseline at its oracle parameters).
double best_baseline(const Validation_row& r, double Score::*metric) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [name, member] : validation_baselines) best = std::min(best, (r.*member).*metric);
  return best;
}

/// The tuned baselines of the validation cases already run, kept in a file between runs (--baseline-cache):
/// they depend only on the case and the sweeps, and take most of a run's time.
class Baseline_cache {
 public:
  Baseline_cache() = default;
  explicit Baseline_cache(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string key, name, parameters;
      Score s;
      if (std::getline(fields, key, '\t') && std::getline(fields, name, '\t') &&
          (fields >> s.normal >> s.distance >> s.roughness) && fields.ignore() &&
          std::getline(fields, parameters))
        s.parameters = parameters, scores_[key + '\t' + name] = s;
    }
  }

  /// returns the cached score of `name` for `key`, or computes it with `compute` and keeps it.
  template <typename Compute>
  Score get(const std::string& key, const std::string& name, Compute&& compute) {
    const auto found = scores_.find(key + '\t' + name);
    if (found != scores_.end()) return found->second;
    const Score s = compute();
    scores_[key + '\t' + name] = s;
    if (!path_.empty()) {
      std::ofstream out(path_, std::ios::app);
      char numbers[128];
      std::snprintf(numbers, sizeof numbers, "%.17g %.17g %.17g", s.normal, s.distance, s.roughness);
      out << key << '\t' << name << '\t' << numbers << '\t' << s.parameters << '\n';
    }
    return s;
  }

 private:
  std::string path_;
  std::map<std::string, Score> scores_;
};

Validation_row evaluate_validation(const std::string& family, double noise, std::uint64_t seed,
                                   std::size_t vertices, int threads, const Validation_sweeps& sweeps,
                                   Baseline_cache& cache) {
  const auto start = std::chrono::steady_clock::now();
  const Case c = validation_case(family, noise, seed, vertices);
  Validation_row row;
  row.family = family;
  row.seed = seed;
  row.noise = noise;
  row.clean_roughness = c.reference->clean_flat_roughness();
  row.input = score(c, c.input, "-");
  char key[512];
  std::snprintf(key, sizeof key, "%s|%llu|%.17g|%zu|%s|%s|%s|%s", family.c_str(),
                static_cast<unsigned long long>(seed), noise, vertices,
                join(sweeps.taubin_iterations).c_str(), join(sweeps.normal_filter_range_sigmas).c_str(),
                join(sweeps.normal_filter_iterations).c_str(),
                join(sweeps.normal_filter_vertex_iterations).c_str());
  row.taubin = cache.get(key, "taubin", [&] { return best_taubin(c, sweeps.taubin_iterations); });
  row.fleishman = cache.get(key, "fleishman", [&] { return best_fleishman(c, threads); });
  row.normal_filter =
      cache.get(key, "normal_filter", [&] { return best_bilateral_normal_filter(c, sweeps); });
  row.defaults = run_defaults(c, threads, &row.bands);
  row.prominent = run_filter(c, Bilateral_filter_kind::prominent, false, threads);
  row.prominent_flow = run_filter(c, Bilateral_filter_kind::prominent, true, threads);
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(
      stderr,
      "enhance_quality: %s, seed %llu, noise %g: %.0f s; normal error best baseline %.2f, ours %.2f / "
      "%.2f / %.2f\n",
      family.c_str(), static_cast<unsigned long long>(seed), noise, row.seconds,
      best_baseline(row, &Score::normal), row.defaults.normal, row.prominent.normal,
      row.prominent_flow.normal);
  return row;
}

/// prints one metric's table of one seed: the methods, then each of ours minus the best tuned baseline.
void print_validation_metric(const std::vector<Validation_row>& rows, const char* title,
                             double Score::*metric, const char* value_format, const char* margin_format) {
  std::printf("\n#### %s\n\n| family | noise | input |", title);
  for (const auto& [name, member] : validation_baselines) std::printf(" %s |", name);
  for (const auto& [name, member] : validation_ours) std::printf(" %s |", name);
  for (const auto& [name, member] : validation_ours) std::printf(" margin: %s |", name);
  std::printf("\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Validation_row& r : rows) {
    std::printf("| %s | %.2f | ", r.family.c_str(), r.noise);
    std::printf(value_format, r.input.*metric);
    for (const auto& [name, member] : validation_baselines)
      std::printf(" | "), std::printf(value_format, (r.*member).*metric);
    for (const auto& [name, member] : validation_ours)
      std::printf(" | "), std::printf(value_format, (r.*member).*metric);
    const double best = best_baseline(r, metric);
    for (const auto& [name, member] : validation_ours) {
      const double margin = (r.*member).*metric - best;
      std::printf(" | "), std::printf(margin_format, margin);
      if (margin >= 0) std::printf(" **no**");
    }
    std::printf(" |\n");
  }
}

/// prints the tables and the summary line of one seed's rows.
void print_validation_seed(const std::vector<Validation_row>& rows, std::uint64_t seed, double seconds) {
  std::printf("\n### Seed %llu\n", static_cast<unsigned long long>(seed));
  print_validation_metric(rows, "Mean face-normal error (degrees)", &Score::normal, "%.2f", "%+.2f");
  print_validation_metric(rows, "Mean vertex distance to the clean surface (mean edge lengths)",
                          &Score::distance, "%.3f", "%+.3f");
  std::printf(
      "\n#### Flat roughness (degrees; ratio: ours over the truth's)\n\n| family | noise | truth | input |");
  for (const auto& [name, member] : validation_baselines) std::printf(" %s |", name);
  for (const auto& [name, member] : validation_ours) std::printf(" %s |", name);
  for (const auto& [name, member] : validation_ours) std::printf(" ratio: %s |", name);
  std::printf("\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Validation_row& r : rows) {
    std::printf("| %s | %.2f | %.3f | %.3f |", r.family.c_str(), r.noise, r.clean_roughness,
                r.input.roughness);
    for (const auto& [name, member] : validation_baselines) std::printf(" %.3f |", (r.*member).roughness);
    for (const auto& [name, member] : validation_ours) std::printf(" %.3f |", (r.*member).roughness);
    for (const auto& [name, member] : validation_ours) {
      const double ratio = (r.*member).roughness / r.clean_roughness;
      std::printf(" %.1f%s |", ratio, ratio <= roughness_tolerance ? "" : " **no**");
    }
    std::printf("\n");
  }
  // where ours' flat roughness is: beside the relief, the whole mean may be at most roughness_tolerance
  // times the truth's only if these edges are at most that over their share
  std::printf(
      "\n#### Flat roughness beside the relief and away from it (degrees; ours, defaults)\n\n"
      "Beside: the flat edges with a face touching a vertex of a non-flat edge of the truth; away: 4 face "
      "rings or more from those. The most beside: the mean the edges beside the relief may have if every "
      "other flat edge had none (%.1f times the truth's whole mean over their share).\n\n"
      "| family | noise | truth, all | ours, "
      "all | share beside | truth beside | ours beside | the most beside | share away | truth away | ours "
      "away |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
      roughness_tolerance);
  for (const Validation_row& r : rows) {
    const Roughness_bands& b = r.bands;
    std::printf("| %s | %.2f | %.3f | %.3f | %.0f %% | %.3f | %.3f | %.3f%s | %.0f %% | ", r.family.c_str(),
                r.noise, r.clean_roughness, r.defaults.roughness, 100 * b.share_beside, b.truth_beside,
                b.beside, b.share_beside > 0 ? roughness_tolerance * r.clean_roughness / b.share_beside : 0.,
                b.beside * b.share_beside > roughness_tolerance * r.clean_roughness ? " **over**" : "",
                100 * b.share_away);
    if (b.share_away > 0)
      std::printf("%.4f | %.4f |\n", b.truth_away, b.away);
    else
      std::printf("- | - |\n");
  }
  std::printf(
      "\n#### The tuned baselines' parameters and ours' iterations and times\n\n| family | noise | Taubin* | "
      "Fleishman* | bilateral normal* | iterations: ours, defaults / prominent + flow | time (s): defaults / "
      "prominent / prominent + flow | case time (s) |\n|---|---|---|---|---|---|---|---|\n");
  for (const Validation_row& r : rows)
    std::printf("| %s | %.2f | %s | %s | %s | %s / %s | %.1f / %.1f / %.1f | %.0f |\n", r.family.c_str(),
                r.noise, r.taubin.parameters.c_str(), r.fleishman.parameters.c_str(),
                r.normal_filter.parameters.c_str(), r.defaults.parameters.c_str(),
                r.prominent_flow.parameters.c_str(), r.defaults.seconds, r.prominent.seconds,
                r.prominent_flow.seconds, r.seconds);
  // the summary: on how many cases each of ours beats every tuned baseline
  std::size_t noisy = 0;
  for (const Validation_row& r : rows) noisy += r.noise > 0 ? 1 : 0;
  std::printf("\n**Seed %llu summary** (%zu cases, %zu with noise > 0; %.0f s):",
              static_cast<unsigned long long>(seed), rows.size(), noisy, seconds);
  for (const auto& [name, member] : validation_ours) {
    std::size_t both = 0, both_noisy = 0, normal = 0, distance = 0, smooth = 0;
    double normal_margin = 0, distance_margin = 0;
    for (const Validation_row& r : rows) {
      const Score& s = r.*member;
      const bool is_normal = s.normal < best_baseline(r, &Score::normal);
      const bool is_distance = s.distance < best_baseline(r, &Score::distance);
      normal += is_normal, distance += is_distance, both += is_normal && is_distance;
      both_noisy += is_normal && is_distance && r.noise > 0;
      smooth += s.roughness <= roughness_tolerance * r.clean_roughness;
      normal_margin += (s.normal - best_baseline(r, &Score::normal)) / double(rows.size());
      distance_margin += (s.distance - best_baseline(r, &Score::distance)) / double(rows.size());
    }
    std::printf(
        " %s beats every tuned baseline on both metrics on **%zu of %zu** (%zu of %zu with noise > 0; normal "
        "error alone %zu, distance alone %zu; mean margins %+.2f deg / %+.3f l), flat roughness within %.1fx "
        "of the truth's on %zu;",
        name, both, rows.size(), both_noisy, noisy, normal, distance, normal_margin, distance_margin,
        roughness_tolerance, smooth);
  }
  std::printf("\n");
  std::fflush(stdout);
}

/// returns the 1-minute load average (/proc/loadavg), or -1.
double load_average() {
  std::ifstream file("/proc/loadavg");
  double load = -1;
  file >> load;
  return load;
}

/// returns the noisy meshes of the pairs in `directory` (NAME_noisy_*.obj), sorted.
std::vector<std::filesystem::path> noisy_pair_files(const std::string& directory) {
  std::vector<std::filesystem::path> noisy;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    if (entry.path().filename().string().find("_noisy_") != std::string::npos) noisy.push_back(entry.path());
  std::sort(noisy.begin(), noisy.end());
  return noisy;
}

/// returns the case of the noisy mesh `path` and its NAME_original.obj beside it.
Case pair_case(const std::filesystem::path& path) {
  const std::string file = path.filename().string();
  const std::string stem = file.substr(0, file.find("_noisy_"));
  Case c;
  c.name = file;
  Mesh clean;
  const io::Read_report noisy_report = io::read_mesh(path.string(), c.input);
  const io::Read_report clean_report =
      io::read_mesh((path.parent_path() / (stem + "_original.obj")).string(), clean);
  if (!noisy_report.vertex_order_preserved || !clean_report.vertex_order_preserved ||
      clean.number_of_faces() != c.input.number_of_faces())
    throw std::runtime_error(file + ": the pair does not correspond vertex by vertex");
  c.reference = std::make_unique<Reference>(std::move(clean));
  c.l = prominent::internal::median_edge_length(c.input, c.input.points());
  return c;
}

/// the check of the bilateral normal filtering baseline: on each pair of `directory`, at the defaults of
/// the peer code the table quotes (sigma_r 0.35, 20 normal iterations, 10 vertex iterations, sigma_s
/// the mean centroid spacing), and at its best over the validation sweep.
void check_normal_filter(const std::string& directory, const Validation_sweeps& sweeps) {
  std::printf(
      "| pair | bilateral normal filtering, sigma_r 0.35, 20 normal it., 10 vertex it.: normal error (deg) / "
      "distance (l) | best of the validation sweep | its parameters |\n|---|---|---|---|\n");
  for (const auto& path : noisy_pair_files(directory)) {
    const Case c = pair_case(path);
    const prominent::benchmark::Bilateral_normal_filter filter(c.input);
    std::vector<Eigen::Vector3d> normals = filter.input_normals(), x = filter.input_positions();
    for (int k = 0; k < 20; ++k) filter.filter_normals(normals, filter.centroid_spacing(), 0.35);
    filter.fit_vertices(x, normals, 10);
    Mesh mesh = c.input;
    for (auto v : mesh.vertices())
      mesh.point(v) = Point(x[std::size_t(v)].x(), x[std::size_t(v)].y(), x[std::size_t(v)].z());
    const Score defaults = score(c, mesh, "");
    const Score best = best_bilateral_normal_filter(c, sweeps);
    std::printf("| %s | %.2f / %.4f | %.2f / %.4f | %s |\n", c.name.c_str(), defaults.normal,
                defaults.distance, best.normal, best.distance, best.parameters.c_str());
  }
}

/// runs the validation set: every family x noise level, one seed after the other.
void run_validation(const std::vector<std::string>& families, const std::vector<std::uint64_t>& seeds,
                    const std::vector<double>& noise_levels, std::size_t vertices, int threads,
                    const Validation_sweeps& sweeps, const std::string& command, Baseline_cache& cache) {
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::printf("### Enhancement on the validation set\n\n- command: `%s`\n", command.c_str());
  std::printf("- machine: %u logical CPUs (nproc), %s; load average %.2f at the start; date %s\n",
              std::thread::hardware_concurrency(), prominent::tools::cpu_model().c_str(), load_average(),
              date);
  std::printf(
      "- %zu target vertices per mesh; scored against the clean truth: mean face-normal error (degrees), "
      "mean "
      "vertex distance to the clean surface (mean edge lengths of the clean mesh), flat roughness (mean "
      "angle "
      "between the normals of neighbouring faces over the edges whose two faces meet at under 1 degree in "
      "the "
      "truth; the truth's own in column `truth`). Baselines marked * are tuned against the truth case by "
      "case "
      "(an oracle: lowest normal error over the sweep; distance and roughness at those parameters): Taubin "
      "lambda|mu (0.5 | -0.53, uniform weights, border fixed; %s iterations), Fleishman (the published "
      "filter, "
      "safety check on; sigma_c %s l x %s iterations), bilateral normal filtering (Zheng et al. 2011, local "
      "scheme, then Sun et al. 2007's vertex update, border fixed; sigma_s the mean centroid spacing, "
      "sigma_r "
      "%s, %s normal iterations, %s vertex iterations). Ours at the library's defaults: `enhance_relief` "
      "(the guided normal filter steered by the field, no flow), `filter_kind = prominent` (the paper's "
      "filter, no flow), and `filter_kind = prominent` with `default_flow_iterations` of the flow (the "
      "defaults before issue 11's last change). Margin: ours minus the best tuned baseline of that metric "
      "(negative: ours better; **no**: "
      "not "
      "better)\n",
      vertices, join(sweeps.taubin_iterations).c_str(), join(fleishman_scales).c_str(),
      join(fleishman_iterations).c_str(), join(sweeps.normal_filter_range_sigmas).c_str(),
      join(sweeps.normal_filter_iterations).c_str(), join(sweeps.normal_filter_vertex_iterations).c_str());
  std::fflush(stdout);
  for (std::uint64_t seed : seeds) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<Validation_row> rows;
    for (const std::string& family : families)
      for (double noise : noise_levels)
        rows.push_back(evaluate_validation(family, noise, seed, vertices, threads, sweeps, cache));
    print_validation_seed(rows, seed,
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("\nload average %.2f at the end\n", load_average());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"enhance_quality: enhancement quality against clean surfaces (Markdown tables)"};
  std::size_t vertices = 60000;
  int threads = 0;
  bool is_sweep = false;
  std::string pairs_directory;
  std::vector<std::string> families(family_names.begin(), family_names.end());
  app.add_option("--vertices", vertices,
                 "vertices of each synthetic relief (--set validation: 20000 if not given)")
      ->capture_default_str();
  app.add_option("--threads", threads, "threads (0: all)")->capture_default_str();
  app.add_option("--pairs", pairs_directory,
                 "directory of denoising pairs NAME_original.obj, NAME_noisy_*.obj");
  app.add_option("--families", families, "synthetic families")->delimiter(',')->capture_default_str();
  app.add_flag("--sweep", is_sweep, "sweep the enhancement's parameters instead");
  bool has_baselines = true;
  app.add_flag("!--no-baselines", has_baselines,
               "skip the swept baselines (Taubin, smooth_shape, Fleishman)");
  std::string set = "presets";
  std::vector<std::uint64_t> seeds = {1};
  std::vector<double> validation_noise = {0, 0.15, 0.3, 0.5};
  app.add_option("--set", set,
                 "presets: the preset families, eroded variants and --pairs; validation: the generator's "
                 "validation families x --noise x --seeds against tuned baselines (issue 11)")
      ->check(CLI::IsMember({"presets", "validation"}))
      ->capture_default_str();
  app.add_option("--seeds", seeds, "--set validation: comma-separated seeds of the reliefs")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--noise", validation_noise, "--set validation: comma-separated noise levels, in l")
      ->delimiter(',')
      ->capture_default_str();
  Validation_sweeps sweeps;
  app.add_option("--taubin-iterations", sweeps.taubin_iterations, "--set validation: Taubin's sweep")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--normal-filter-sigmas", sweeps.normal_filter_range_sigmas,
                 "--set validation: bilateral normal filtering's range sigmas")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--normal-filter-iterations", sweeps.normal_filter_iterations,
                 "--set validation: bilateral normal filtering's normal iterations (increasing)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--normal-filter-vertex-iterations", sweeps.normal_filter_vertex_iterations,
                 "--set validation: its vertex iterations (increasing)")
      ->delimiter(',')
      ->capture_default_str();
  bool is_check_normal_filter = false;
  app.add_flag("--check-normal-filter", is_check_normal_filter,
               "instead: the bilateral normal filtering baseline on the --pairs, at the peer code's defaults "
               "and at its best of the validation sweep");
  app.add_option("--ours-bilateral-iterations", ours_overrides.bilateral_iterations,
                 "\"ours, defaults\" with these filter iterations (-1: automatic)")
      ->capture_default_str();
  app.add_option("--ours-flow-iterations", ours_overrides.flow_iterations,
                 "\"ours, defaults\" with these flow iterations (-1: automatic)")
      ->capture_default_str();
  app.add_option("--ours-tangential-iterations", ours_overrides.tangential_iterations,
                 "\"ours, defaults\" with this many tangential relaxation iterations first")
      ->capture_default_str();
  app.add_option("--ours-normal-range", ours_overrides.normal_range_sigma,
                 "\"ours, defaults\" with this range sigma of the normal filter (0: automatic)")
      ->capture_default_str();
  app.add_option("--ours-normal-range-factor", ours_overrides.normal_range_factor,
                 "\"ours, defaults\" with the automatic range sigma this many times the typical difference "
                 "(0: from the feature scale)")
      ->capture_default_str();
  app.add_option(
         "--ours-normal-unguided", ours_overrides.normal_unguided_spread_factor,
         "\"ours, defaults\" with this spread factor of the faces guided by their own normals (0: none)")
      ->capture_default_str();
  app.add_option("--ours-normal-along", ours_overrides.normal_along_factor,
                 "\"ours, defaults\" with the normal filter this many times wider along the features")
      ->capture_default_str();
  std::string baseline_cache;
  app.add_option("--baseline-cache", baseline_cache,
                 "--set validation: a file keeping the tuned baselines' scores of every case run (read, then "
                 "appended to): a rerun with other settings of ours skips their sweeps");
  if (const auto exit_code = prominent::tools::parse_arguments(app, argc, argv)) return *exit_code;
  try {
    const auto start = std::chrono::steady_clock::now();
    if (is_check_normal_filter) {
      if (pairs_directory.empty()) throw std::runtime_error("--check-normal-filter needs --pairs");
      check_normal_filter(pairs_directory, sweeps);
    } else if (set == "validation") {
      std::string command;
      for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
      if (app.count("--families") == 0) families = synthetic::validation_family_names();
      if (app.count("--vertices") == 0) vertices = 20000;
      Baseline_cache cache(baseline_cache);
      run_validation(families, seeds, validation_noise, vertices, threads, sweeps, command, cache);
    } else if (is_sweep) {
      std::vector<Case> cases;
      for (const std::string& family : families)
        for (bool is_eroded : {false, true})
          cases.push_back(relief_case(family, sweep_noise, is_eroded, vertices));
      sweep(cases, threads);
    } else {
      std::vector<Row> rows;
      for (const std::string& family : families) {
        for (double noise : noise_levels)
          rows.push_back(evaluate(relief_case(family, noise, false, vertices), threads, has_baselines));
        for (double noise : eroded_noise_levels)
          rows.push_back(evaluate(relief_case(family, noise, true, vertices), threads, has_baselines));
        std::fprintf(stderr, "%s done\n", family.c_str());
      }
      if (!pairs_directory.empty()) {
        for (const auto& path : noisy_pair_files(pairs_directory)) {
          rows.push_back(evaluate(pair_case(path), threads, has_baselines));
          std::fprintf(stderr, "%s done\n", path.filename().string().c_str());
        }
      }
      print_tables(rows);
    }
    std::printf("\nrun time %.0f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "enhance_quality: %s\n", error.what());
    return 1;
  }
  return 0;
}
