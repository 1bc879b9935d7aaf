// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// coloring_quality: the coloring benchmark of issue 5 (BENCHMARKS.md, "Metrics: Coloring"). On synthetic
// reliefs it ranks, over relief (feature) vertices, each coloring's scalar computed on the noisy mesh against
// the true relief curvature, and prints Markdown tables.
//
// True relief curvature: the normal curvature of the clean (noise-free, sharp) relief surface along the
// ground-truth direction perpendicular to the feature curve (`Relief::curvatures`, convex-positive), i.e.
// the curvature of the step's cross-section the coloring is meant to show. Relief vertices: the ground
// truth's feature mask (|d| < 1.5 w, away from the motif's singular set and the border).
// Score: Spearman's rank correlation (Pearson correlation of the ranks, ties sharing their mean rank); the
// arctan transfer is monotone, so the colours rank as the scalars do.
// Colorings: prominent kappa(s) at the library defaults; mean (k1 + k2) / 2 and maximal k1 (largest
// magnitude) and max(k1, k2) from the same jets, and again at their best jet neighbourhood (rings 2 to 5,
// chosen against the truth: an oracle, the baselines' best case).
// --relief-methods (issue 18): every colouring method scored the same way, the curvatures above and the
// relief visualizations (height over the base, MSII, ambient occlusion, exaggerated shading, radiance
// scaling; core/relief_visualizations.h), each at its defaults and at its best scale of a sweep (an oracle);
// the height-type methods (height, msii, ao) also against the true height over the base, H s(d / w), over
// the same relief vertices.
// Exit codes: 0 done, 1 a computation failed, 2 bad arguments.

#include <CLI/CLI.hpp>

#include "tool_support.h"

#include "prominent/compute_coloring.h"
#include "prominent/core/differential_quantities.h"
#include "prominent/core/prominent_field.h"
#include "prominent/core/relief_visualizations.h"
#include "prominent/core/scan_estimates.h"
#include "prominent/smooth_along_field.h"
#include "relief_mesh.h"
#include "scale_selection.h"
#include "synthetic/synthetic_relief.h"

#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace synthetic = prominent::synthetic;
namespace pb = prominent::benchmark;
using prominent::Curvature_scalar;

/// the must-show of issue 12: at noise >= 0.15 the defaults beat the best baseline by this margin, and
/// score at least `must_show_score` at noise 0.3.
constexpr double must_show_margin = 0.02, must_show_score = 0.9, must_show_score_noise = 0.3;
constexpr std::size_t default_vertex_count = 40000;
constexpr std::array<int, 4> baseline_rings = {2, 3, 4, 5};
/// --explore: the jet radii (in l; 0: the 2-ring default) and the along-field smoothing scales tried.
constexpr const char* explored_radii_default = "0,2.5,3,3.5,4,5,6";
constexpr const char* explored_smoothing_default = "0,1.5";

/// returns the ranks of `values` (1-based, ties get their mean rank).
std::vector<double> ranks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> rank(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double mean = 0.5 * double(i + j) + 1;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = mean;
    i = j + 1;
  }
  return rank;
}

/// returns Spearman's rank correlation of `a` and `b`. \pre same size, at least 2
double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = double(ra.size());
  const double mean = (n + 1) / 2;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

/// returns `values` at the indices `subset`.
std::vector<double> restrict_to(const std::vector<double>& values, const std::vector<std::size_t>& subset) {
  std::vector<double> out;
  out.reserve(subset.size());
  for (std::size_t i : subset) out.push_back(values[i]);
  return out;
}

/// returns the scalar `kind` (not prominent) of jets.
std::vector<double> jet_scalar(const std::vector<prominent::Jet_quantities>& dq, Curvature_scalar kind) {
  std::vector<double> out(dq.size());
  const Eigen::Vector3d unused(1, 0, 0);
  for (std::size_t v = 0; v < dq.size(); ++v) out[v] = prominent::curvature_scalar(dq[v], kind, unused);
  return out;
}

/// returns the list of numbers in `text` ("0,0.15,0.3").
template <typename T>
std::vector<T> parse_list(const std::string& text) {
  std::vector<T> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    if (!item.empty()) out.push_back(static_cast<T>(std::stod(item)));
    start = comma + 1;
  }
  return out;
}

/// One scored case: a relief and its relief vertices.
struct Case {
  synthetic::Relief relief;
  prominent::io::Mesh mesh;
  std::vector<std::size_t> relief_vertices;
  std::vector<double> truth;
  std::vector<double> true_height;  ///< H s(d / w) of the clean relief at the relief vertices
};

Case make_case(const std::string& set, const std::string& family, double noise, std::uint64_t seed,
               std::size_t vertices) {
  Case c;
  c.relief = set == "validation"
                 ? synthetic::generate_relief(synthetic::validation_family(family, vertices, noise, seed))
                 : synthetic::generate_preset_relief(family, vertices, noise, false, seed);
  c.mesh = prominent::benchmark::make_relief_mesh(c.relief);
  for (std::size_t v = 0; v < c.relief.number_of_vertices(); ++v)
    if (c.relief.is_feature[v]) c.relief_vertices.push_back(v);
  c.truth = restrict_to(c.relief.resolved_curvatures, c.relief_vertices);
  const synthetic::Relief_surface clean = c.relief.clean_surface();
  for (std::size_t v : c.relief_vertices) c.true_height.push_back(clean.height(c.relief.domain_points[v]));
  return c;
}

/// returns the field chain with jets of `rings` rings (a fixed scale), the baselines' neighbourhood.
prominent::Field_values field_at_rings(const prominent::Array_mesh& array, int rings, int threads) {
  prominent::Field_settings settings;
  settings.threads = threads;
  settings.is_scale_adaptive = false;
  settings.jets.rings = rings;
  return prominent::core::compute_prominent_field(array, settings);
}

/// calls `body(family, seed, noise, c, array)` for every case of the runner, in table order, the case's
/// mesh also as an `Array_mesh`; reports each on stderr.
template <typename Body>
void for_each_case(const std::string& set, const std::vector<std::string>& families,
                   const std::vector<std::uint64_t>& seeds, const std::vector<double>& noise_levels,
                   std::size_t vertex_count, Body&& body) {
  for (const std::string& family : families)
    for (std::uint64_t seed : seeds)
      for (double noise : noise_levels) {
        std::fprintf(stderr, "coloring_quality: %s, seed %llu, noise %g\n", family.c_str(),
                     static_cast<unsigned long long>(seed), noise);
        const Case c = make_case(set, family, noise, seed, vertex_count);
        const prominent::Array_mesh array = prominent::io::to_array_mesh(c.mesh);
        body(family, seed, noise, c, array);
      }
}

/// returns kappa(s) of `values`, smoothed along the field with sigma `along` (in l; 0: not smoothed).
std::vector<double> prominent_scalar(const Case& c, const prominent::Field_values& values, double along,
                                     int threads, double across_sigma = 0.5) {
  if (along <= 0) return values.prominent_curvatures;
  std::vector<Eigen::Vector3d> normals;
  for (const auto& q : values.differential_quantities) normals.push_back(q.normal);
  const double l = values.result.median_edge_length;
  std::vector<double> smoothed(values.prominent_curvatures.size());
  prominent::smooth_along_field(c.mesh, CGAL::make_property_map(values.prominent_curvatures),
                                CGAL::make_property_map(values.prominent_directions),
                                CGAL::make_property_map(smoothed),
                                prominent::parameters::sigma_along(along * l)
                                    .sigma_across(across_sigma * l)
                                    .number_of_threads(threads)
                                    .vertex_normal_map(CGAL::make_property_map(normals)));
  return smoothed;
}

/// returns the scale test's agreement of `result` ("-": not run), "(2 rings)" after it when it failed.
std::string agreement_text(const prominent::Prominent_field_result& result) {
  if (result.scale_agreement < 0) return "-";
  char text[48];
  std::snprintf(text, sizeof text, "%.3f%s", result.scale_agreement,
                result.is_fine_relief ? " (2 rings)" : "");
  return text;
}

/// The best score of a scalar over a set of scales, and the scale.
struct Best {
  double score = -2;
  int rings = 0;
  void offer(double s, int r) {
    if (s > score) score = s, rings = r;
  }
};

using prominent::tools::cpu_model;

/// The relief visualizations scored by --relief-methods, with the scales swept (in l; see
/// `Relief_visualization_settings::scale`).
struct Swept_method {
  prominent::Relief_visualization method;
  bool is_height_type;
  std::vector<double> scales;
};
const std::vector<Swept_method>& swept_methods() {
  using prominent::Relief_visualization;
  static const std::vector<Swept_method> methods{
      {Relief_visualization::height, true, {4, 6, 8, 12, 16}},
      {Relief_visualization::msii, true, {3, 5, 7.5, 10, 15}},
      {Relief_visualization::ambient_occlusion, true, {4, 6, 10, 15, 20}},
      {Relief_visualization::exaggerated_shading, false, {0.5, 1, 1.25, 2, 3}},
      {Relief_visualization::radiance_scaling, false, {1.5, 2.5, 4, 6}}};
  return methods;
}

/// A score at the defaults and the best over a sweep, with its scale.
struct Scored {
  double defaults = 0, best = -2, best_scale = 0;
  void offer(double s, double scale) {
    if (s > best) best = s, best_scale = scale;
  }
};

/// One case's scores of every method: against the curvature, and against the height (height types).
struct Case_scores {
  std::string family;
  double noise = 0, estimated_noise = 0;
  std::size_t relief_vertices = 0;
  std::map<std::string, Scored> curvature, height;
};

/// scores every method on `c` (see the file comment).
Case_scores score_relief_methods(const Case& c, const prominent::Array_mesh& array, double noise,
                                 int threads) {
  Case_scores out;
  out.noise = noise;
  out.relief_vertices = c.relief_vertices.size();
  const auto score = [&](const std::vector<double>& scalar, const std::vector<double>& truth) {
    return spearman(restrict_to(scalar, c.relief_vertices), truth);
  };
  // the curvatures: defaults (the adaptive chain, prominent smoothed as `prominent color`), best rings
  prominent::Field_settings settings;
  settings.threads = threads;
  const prominent::Field_values values = prominent::core::compute_prominent_field(array, settings);
  if (!values.result.is_solved)
    throw std::runtime_error("the field solve failed on " + c.relief.parameters.name);
  out.estimated_noise = values.result.estimated_noise;
  out.curvature["prominent"].defaults =
      score(prominent_scalar(c, values, values.result.adaptive_smoothing, threads), c.truth);
  out.curvature["mean"].defaults =
      score(jet_scalar(values.differential_quantities, Curvature_scalar::mean), c.truth);
  out.curvature["maximal"].defaults =
      score(jet_scalar(values.differential_quantities, Curvature_scalar::maximal), c.truth);
  for (int rings : baseline_rings) {
    const auto other = field_at_rings(array, rings, threads);
    if (other.result.is_solved)
      out.curvature["prominent"].offer(score(other.prominent_curvatures, c.truth), rings);
    out.curvature["mean"].offer(
        score(jet_scalar(other.differential_quantities, Curvature_scalar::mean), c.truth), rings);
    out.curvature["maximal"].offer(
        score(jet_scalar(other.differential_quantities, Curvature_scalar::maximal), c.truth), rings);
  }
  // the relief visualizations: defaults, then each scale of the sweep
  for (const Swept_method& m : swept_methods()) {
    const std::string name = prominent::relief_visualization_name(m.method);
    prominent::Relief_visualization_settings vs;
    vs.method = m.method;
    vs.threads = threads;
    std::vector<double> scalar;
    prominent::core::compute_relief_visualization(array, vs, scalar);
    out.curvature[name].defaults = score(scalar, c.truth);
    out.curvature[name].offer(out.curvature[name].defaults, 0);
    if (m.is_height_type) {
      out.height[name].defaults = score(scalar, c.true_height);
      out.height[name].offer(out.height[name].defaults, 0);
    }
    for (double scale : m.scales) {
      vs.scale = prominent::edge_lengths(scale);
      prominent::core::compute_relief_visualization(array, vs, scalar);
      out.curvature[name].offer(score(scalar, c.truth), scale);
      if (m.is_height_type) out.height[name].offer(score(scalar, c.true_height), scale);
    }
  }
  return out;
}

/// the methods of the --relief-methods tables, in column order.
const std::vector<std::string> curvature_columns{"prominent", "mean", "maximal",     "height",
                                                 "msii",      "ao",   "exaggerated", "radiance"};
const std::vector<std::string> height_columns{"height", "msii", "ao"};

/// prints the table of `scores` for `columns` of `which` (curvature or height), then the means per noise.
void print_relief_tables(const std::vector<Case_scores>& scores, const std::vector<std::string>& columns,
                         bool is_height, const char* unit) {
  std::printf("| family | noise | estimated noise (l) | relief vertices |");
  for (const auto& name : columns) std::printf(" %s |", name.c_str());
  std::printf("\n|---|---|---|---|");
  for (std::size_t k = 0; k < columns.size(); ++k) std::printf("---|");
  std::printf("\n");
  for (const Case_scores& c : scores) {
    std::printf("| %s | %.2f | %.3f | %zu |", c.family.c_str(), c.noise, c.estimated_noise,
                c.relief_vertices);
    const auto& table = is_height ? c.height : c.curvature;
    for (const auto& name : columns) {
      const Scored& s = table.at(name);
      if (s.best_scale == 0)
        std::printf(" %.3f / %.3f [default] |", s.defaults, s.best);
      else
        std::printf(" %.3f / %.3f [%g%s] |", s.defaults, s.best, s.best_scale, unit);
    }
    std::printf("\n");
  }
  std::printf("\nMeans over the families (defaults / best scale):\n\n| noise |");
  for (const auto& name : columns) std::printf(" %s |", name.c_str());
  std::printf("\n|---|");
  for (std::size_t k = 0; k < columns.size(); ++k) std::printf("---|");
  std::printf("\n");
  std::vector<double> levels;
  for (const Case_scores& c : scores)
    if (std::find(levels.begin(), levels.end(), c.noise) == levels.end()) levels.push_back(c.noise);
  for (double noise : levels) {
    std::printf("| %.2f |", noise);
    for (const auto& name : columns) {
      double d = 0, b = 0;
      int count = 0;
      for (const Case_scores& c : scores)
        if (c.noise == noise) {
          const Scored& s = (is_height ? c.height : c.curvature).at(name);
          d += s.defaults, b += s.best, ++count;
        }
      std::printf(" %.3f / %.3f |", d / count, b / count);
    }
    std::printf("\n");
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t vertex_count = default_vertex_count;
  std::string set = "validation", seeds_text = "101", noise_text = "0,0.15,0.3,0.5", only;
  int threads = 0;
  bool is_explore = false, is_relief_methods = false;
  double scale_agreement = prominent::Field_settings{}.scale_agreement_threshold;
  std::string radii_text = explored_radii_default, smoothing_text = explored_smoothing_default;
  double across = 0.5;
  std::string select_text, select_radii_text = "0,2.5,3,3.5,4";
  CLI::App app{"Ranks colorings against the true relief curvature of synthetic reliefs (Markdown tables)."};
  app.add_option("--set", set, "presets (the generator's three presets) or validation (its eleven families)")
      ->check(CLI::IsMember({"presets", "validation"}))
      ->capture_default_str();
  app.add_option("--seeds", seeds_text, "comma-separated seeds of the reliefs")->capture_default_str();
  app.add_option("--noise", noise_text, "comma-separated noise levels, in mean edge lengths")
      ->capture_default_str();
  app.add_option("--family", only, "only this family");
  app.add_option("--vertices", vertex_count, "target vertices per mesh")->capture_default_str();
  app.add_option("--threads", threads, "threads (0: TBB chooses)")->capture_default_str();
  app.add_option("--scale-agreement", scale_agreement,
                 "the defaults' scale test threshold (Field_settings::scale_agreement_threshold; 0: no test)")
      ->capture_default_str();
  app.add_flag("--explore", is_explore,
               "instead of the table: CSV of the prominent coloring's score at every explored jet radius "
               "and along-field smoothing, with the scan's noise estimate (to choose the scale rule)");
  app.add_flag("--relief-methods", is_relief_methods,
               "instead of the table: every method (the curvatures and the relief visualizations) at its "
               "defaults and its best scale, against the true curvature and, for height, msii and ao, the "
               "true height over the base");
  app.add_option("--radii", radii_text, "--explore: jet radii in l (0: 2 rings)")->capture_default_str();
  app.add_option("--smoothing", smoothing_text, "--explore: along-field sigmas in l (0: none)")
      ->capture_default_str();
  app.add_option("--across", across, "--explore: the along-field sigma across, in l")->capture_default_str();
  app.add_option("--select", select_text,
                 "instead of the table: CSV of the per-vertex scale selections' scores (intervals, Lepski; "
                 "unsmoothed and smoothed along the field) at these confidences, beside the defaults and "
                 "the best of mean and maximal curvature at 2-5 rings");
  app.add_option("--select-radii", select_radii_text, "--select: the jet radii in l (0: 2 rings)")
      ->capture_default_str();
  if (const auto exit_code = prominent::tools::parse_arguments(app, argc, argv)) return *exit_code;
  const std::vector<double> select_confidences = parse_list<double>(select_text);
  const std::vector<double> select_radii = parse_list<double>(select_radii_text);
  const std::vector<double> explored_radii = parse_list<double>(radii_text);
  const std::vector<double> explored_smoothing = parse_list<double>(smoothing_text);
  const std::vector<std::uint64_t> seeds = parse_list<std::uint64_t>(seeds_text);
  const std::vector<double> noise_levels = parse_list<double>(noise_text);
  std::vector<std::string> families =
      set == "validation" ? synthetic::validation_family_names() : synthetic::relief_preset_names();
  if (!only.empty()) families = {only};

  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  if (is_relief_methods) {
    std::printf("### Relief visualizations against the truth\n\n- command: `%s`\n", command.c_str());
    std::printf("- machine: %u logical CPUs (nproc), %s; date %s\n", std::thread::hardware_concurrency(),
                cpu_model().c_str(), date);
    std::printf(
        "- set %s, %zu target vertices per mesh, seeds %s; Spearman rank correlation over relief vertices. "
        "Each cell: the method at its defaults / at its best scale of the sweep [the scale: rings for the "
        "curvatures, l for the others; default: no scale of the sweep beats the defaults], chosen against "
        "the truth (an oracle)\n\n",
        set.c_str(), vertex_count, seeds_text.c_str());
    std::vector<Case_scores> scores;
    try {
      for_each_case(set, families, seeds, noise_levels, vertex_count,
                    [&](const std::string& family, std::uint64_t, double noise, const Case& c,
                        const prominent::Array_mesh& array) {
                      Case_scores cs = score_relief_methods(c, array, noise, threads);
                      cs.family = family;
                      scores.push_back(std::move(cs));
                    });
    } catch (const std::exception& e) {
      std::fprintf(stderr, "coloring_quality: %s\n", e.what());
      return 1;
    }
    std::printf("#### Against the true relief curvature\n\n");
    print_relief_tables(scores, curvature_columns, false, "");
    std::printf("#### Against the true height over the base (height-type methods)\n\n");
    print_relief_tables(scores, height_columns, true, "");
    return 0;
  }
  if (!select_confidences.empty()) {
    std::printf("family,seed,noise,estimated_noise,relief_vertices,defaults,baseline_best");
    for (double g : select_confidences)
      std::printf(",ici%g,ici%g_smoothed,lepski%g,lepski%g_smoothed", g, g, g, g);
    std::printf("\n");
  } else if (is_explore) {
    std::printf("family,seed,noise,estimated_noise,relief_vertices");
    for (double r : explored_radii)
      for (double a : explored_smoothing) std::printf(",r%g_s%g", r, a);
    std::printf("\n");
  } else {
    std::printf("### Coloring quality\n\n- command: `%s`\n", command.c_str());
    std::printf("- machine: %u logical CPUs (nproc), %s; date %s\n", std::thread::hardware_concurrency(),
                cpu_model().c_str(), date);
    std::printf(
        "- set %s, %zu target vertices per mesh, seeds %s; Spearman rank correlation over relief vertices "
        "between the scalar on the noisy mesh and the clean surface's normal curvature along the true "
        "direction. Prominent at the library's defaults (its scale chosen from the scan), and [in brackets] "
        "each coloring at its best ring count of 2-5, chosen against the truth (an oracle: the baselines' "
        "best case)\n\n",
        set.c_str(), vertex_count, seeds_text.c_str());
    std::printf(
        "| family | seed | noise | estimated noise (l) | relief vertices | prominent, defaults | prominent "
        "[best rings] | mean [best rings] | maximal k1 [best rings] | margin: defaults minus the best "
        "baseline | scale agreement | field time (s) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  }
  bool is_shown = true;
  double worst_margin = 1, worst_score_at_03 = 1;
  try {
    for_each_case(
        set, families, seeds, noise_levels, vertex_count,
        [&](const std::string& family, std::uint64_t seed, double noise, const Case& c,
            const prominent::Array_mesh& array) {
          prominent::Scan_estimate_settings scan_settings;
          scan_settings.threads = threads;
          const prominent::Scan_estimates scan = prominent::core::estimate_scan(array, scan_settings);
          const auto score = [&](const std::vector<double>& scalar) {
            return spearman(restrict_to(scalar, c.relief_vertices), c.truth);
          };
          if (!select_confidences.empty()) {
            prominent::Field_settings settings;
            settings.threads = threads;
            settings.scale_agreement_threshold = scale_agreement;
            const prominent::Field_values values = prominent::core::compute_prominent_field(array, settings);
            const double smoothing =
                values.result.adaptive_smoothing > 0 ? values.result.adaptive_smoothing : 1.5;
            std::printf("%s,%llu,%g,%.4f,%zu,%.4f", family.c_str(), static_cast<unsigned long long>(seed),
                        noise, scan.noise, c.relief_vertices.size(),
                        score(prominent_scalar(c, values, values.result.adaptive_smoothing, threads)));
            double baseline = -2;
            for (int rings : baseline_rings) {
              prominent::Differential_quantities_settings jets;
              jets.rings = rings;
              jets.threads = threads;
              std::vector<prominent::Jet_quantities> q;
              prominent::core::estimate_differential_quantities(array, jets, q);
              baseline = std::max({baseline, score(jet_scalar(q, Curvature_scalar::mean)),
                                   score(jet_scalar(q, Curvature_scalar::maximal))});
            }
            std::printf(",%.4f", baseline);
            // the scales unsmoothed, and each smoothed along the field as the defaults smooth
            const auto smoothed = [&](const std::vector<double>& curvatures) {
              prominent::Field_values v = values;
              v.prominent_curvatures = curvatures;
              return prominent_scalar(c, v, smoothing, threads);
            };
            pb::Multiscale_curvatures m =
                pb::estimate_multiscale_curvatures(array, values.prominent_directions, select_radii, threads);
            pb::Multiscale_curvatures m_smoothed = m;
            for (auto& curvatures : m_smoothed.curvatures) curvatures = smoothed(curvatures);
            for (double g : select_confidences)
              std::printf(",%.4f,%.4f,%.4f,%.4f", score(pb::select_by_intervals(m, g)),
                          score(pb::select_by_intervals(m_smoothed, g)),
                          score(pb::select_by_differences(m, g)),
                          score(pb::select_by_differences(m_smoothed, g)));
            std::printf("\n");
            std::fflush(stdout);
            return;
          }
          if (is_explore) {
            std::printf("%s,%llu,%g,%.4f,%zu", family.c_str(), static_cast<unsigned long long>(seed), noise,
                        scan.noise, c.relief_vertices.size());
            for (double r : explored_radii) {
              prominent::Field_settings settings;
              settings.threads = threads;
              settings.is_scale_adaptive = false;
              if (r > 0) settings.jets.radius = prominent::edge_lengths(r);
              const prominent::Field_values values =
                  prominent::core::compute_prominent_field(array, settings);
              for (double a : explored_smoothing)
                std::printf(",%.4f", values.result.is_solved
                                         ? score(prominent_scalar(c, values, a, threads, across))
                                         : -2.0);
            }
            std::printf("\n");
            std::fflush(stdout);
            return;
          }
          prominent::Field_settings settings;
          settings.threads = threads;
          settings.scale_agreement_threshold = scale_agreement;
          const auto start = std::chrono::steady_clock::now();
          const prominent::Field_values values = prominent::core::compute_prominent_field(array, settings);
          const double seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          if (!values.result.is_solved) throw std::runtime_error("the field solve failed on " + family);
          // the defaults of `prominent color`: the jets and the along-field smoothing the noise asks for
          const double defaults =
              score(prominent_scalar(c, values, values.result.adaptive_smoothing, threads));
          Best prominent_best, mean_best, maximal_best;
          for (int rings : baseline_rings) {
            const auto other = field_at_rings(array, rings, threads);
            if (other.result.is_solved) prominent_best.offer(score(other.prominent_curvatures), rings);
            mean_best.offer(score(jet_scalar(other.differential_quantities, Curvature_scalar::mean)), rings);
            maximal_best.offer(score(jet_scalar(other.differential_quantities, Curvature_scalar::maximal)),
                               rings);
          }
          const double margin = defaults - std::max(mean_best.score, maximal_best.score);
          const bool passes = (noise < 0.15 || margin >= must_show_margin) &&
                              (noise != must_show_score_noise || defaults >= must_show_score);
          if (noise >= 0.15) worst_margin = std::min(worst_margin, margin);
          if (noise == must_show_score_noise) worst_score_at_03 = std::min(worst_score_at_03, defaults);
          is_shown = is_shown && passes;
          std::printf(
              "| %s | %llu | %.2f | %.3f | %zu | **%.3f** | %.3f [%d] | %.3f [%d] | %.3f [%d] | %+.3f%s | %s "
              "| "
              "%.2f |\n",
              family.c_str(), static_cast<unsigned long long>(seed), noise, scan.noise,
              c.relief_vertices.size(), defaults, prominent_best.score, prominent_best.rings, mean_best.score,
              mean_best.rings, maximal_best.score, maximal_best.rings, margin, passes ? "" : " **no**",
              agreement_text(values.result).c_str(), seconds);
          std::fflush(stdout);
        });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coloring_quality: %s\n", e.what());
    return 1;
  }
  if (!is_explore)
    std::printf(
        "\nMargin: prominent at its defaults minus the better of mean and maximal curvature, each at its "
        "best ring count. Must show (issue 12): margin >= %.2f at noise >= 0.15 and a score >= %.1f at noise "
        "%.1f, on every case: **%s** (smallest margin at noise >= 0.15: %+.3f; lowest score at noise %.1f: "
        "%.3f).\n",
        must_show_margin, must_show_score, must_show_score_noise, is_shown ? "met" : "not met", worst_margin,
        must_show_score_noise, worst_score_at_03);
  return 0;
}
