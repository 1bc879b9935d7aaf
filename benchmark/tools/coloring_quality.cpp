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
// Exit codes: 0 done, 1 a computation failed, 2 bad arguments.

#include <CLI/CLI.hpp>

#include "tool_support.h"

#include "prominent/compute_coloring.h"
#include "prominent/core/differential_quantities.h"
#include "prominent/core/prominent_field.h"
#include "prominent/smooth_along_field.h"
#include "relief_mesh.h"
#include "synthetic/synthetic_relief.h"

#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace synthetic = prominent::synthetic;
using prominent::Curvature_scalar;

const std::array<std::string, 3> family_names = {"plane_rosette_letters", "cylinder_rings_strokes",
                                                 "sphere_meander_rings"};
constexpr std::array<double, 3> noise_levels = {0.0, 0.15, 0.3};
/// the must-show level and margin of issue 5.
constexpr double must_show_noise = 0.3, must_show_margin = 0.1;
constexpr std::size_t default_vertex_count = 60000;
constexpr std::array<int, 4> baseline_rings = {2, 3, 4, 5};
/// the along-field smoothing of kappa(s) [ours]: Gaussian scales along and across the features, in l.
constexpr double along_sigma = 2.0, across_sigma = 0.5;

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

using prominent::tools::cpu_model;

}  // namespace

int main(int argc, char** argv) {
  std::size_t vertex_count = default_vertex_count;
  std::uint64_t seed = 1;
  int threads = 0;
  CLI::App app{"Ranks colorings against the true relief curvature of synthetic reliefs (Markdown tables)."};
  app.add_option("--vertices", vertex_count, "target vertices per mesh")->capture_default_str();
  app.add_option("--seed", seed, "random seed of the reliefs")->capture_default_str();
  app.add_option("--threads", threads, "threads (0: TBB chooses)")->capture_default_str();
  if (const auto exit_code = prominent::tools::parse_arguments(app, argc, argv)) return *exit_code;

  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::printf("### Coloring quality\n\n- command: `%s`\n", command.c_str());
  std::printf("- machine: %u logical CPUs (nproc), %s; date %s\n", std::thread::hardware_concurrency(),
              cpu_model().c_str(), date);
  std::printf(
      "- %zu target vertices per mesh, seed %llu; Spearman rank correlation over relief vertices between the "
      "scalar on the noisy mesh and the clean surface's normal curvature along the true direction; every "
      "scalar from the jets the field uses (2 rings, degree 3: the library defaults), and [in brackets] at "
      "its best ring count of 2-5, chosen against the truth\n\n",
      vertex_count, static_cast<unsigned long long>(seed));
  std::printf(
      "| family | noise | relief vertices | prominent kappa(s) [best rings] | kappa(s) smoothed along the "
      "field | "
      "mean [best] | maximal k1 [best] | max(k1, k2) [best] | margin, same jets (>= %.1f at noise %.1f?) | "
      "margin, each at its best rings | field time (s) |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
      must_show_margin, must_show_noise);
  bool is_shown = true, is_shown_tuned = true;
  try {
    for (const std::string& family : family_names)
      for (double noise : noise_levels) {
        std::fprintf(stderr, "coloring_quality: %s, noise %g\n", family.c_str(), noise);
        const synthetic::Relief relief =
            synthetic::generate_preset_relief(family, vertex_count, noise, false, seed);
        const prominent::io::Mesh mesh = prominent::benchmark::make_relief_mesh(relief);
        std::vector<std::size_t> relief_vertices;
        for (std::size_t v = 0; v < relief.number_of_vertices(); ++v)
          if (relief.is_feature[v]) relief_vertices.push_back(v);
        const std::vector<double> truth = restrict_to(relief.curvatures, relief_vertices);

        prominent::Field_settings settings;
        settings.threads = threads;
        const auto start = std::chrono::steady_clock::now();
        const prominent::Field_values values =
            prominent::core::compute_prominent_field(prominent::io::to_array_mesh(mesh), settings);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!values.result.is_solved) throw std::runtime_error("the field solve failed on " + family);
        const double prominent_score =
            spearman(restrict_to(values.prominent_curvatures, relief_vertices), truth);
        std::vector<Eigen::Vector3d> normals;
        for (const auto& q : values.differential_quantities) normals.push_back(q.normal);
        const double l = values.result.median_edge_length;
        std::vector<double> smoothed(values.prominent_curvatures.size());
        prominent::smooth_along_field(mesh, CGAL::make_property_map(values.prominent_curvatures),
                                      CGAL::make_property_map(values.prominent_directions),
                                      CGAL::make_property_map(smoothed),
                                      prominent::parameters::sigma_along(along_sigma * l)
                                          .sigma_across(across_sigma * l)
                                          .number_of_threads(threads)
                                          .vertex_normal_map(CGAL::make_property_map(normals)));
        const double smoothed_score = spearman(restrict_to(smoothed, relief_vertices), truth);
        // prominent at its own best ring count (the same oracle as the baselines')
        double best_prominent = prominent_score;
        int best_prominent_rings = settings.jets.rings;
        for (int rings : baseline_rings) {
          if (rings == settings.jets.rings) continue;
          prominent::Field_settings other_settings = settings;
          other_settings.jets.rings = rings;
          const auto other =
              prominent::core::compute_prominent_field(prominent::io::to_array_mesh(mesh), other_settings);
          if (!other.result.is_solved) continue;
          const double score = spearman(restrict_to(other.prominent_curvatures, relief_vertices), truth);
          if (score > best_prominent) best_prominent = score, best_prominent_rings = rings;
        }

        std::array<double, 3> same_jets{}, best{-2, -2, -2};
        std::array<int, 3> best_rings{};
        const std::array<Curvature_scalar, 3> kinds = {Curvature_scalar::mean, Curvature_scalar::maximal,
                                                       Curvature_scalar::maximal_signed};
        for (int rings : baseline_rings) {
          prominent::Differential_quantities_settings cs;
          cs.rings = rings;
          cs.threads = threads;
          std::vector<prominent::Jet_quantities> dq = values.differential_quantities;
          if (rings != settings.jets.rings)
            prominent::core::estimate_differential_quantities(prominent::io::to_array_mesh(mesh), cs, dq);
          for (std::size_t k = 0; k < kinds.size(); ++k) {
            const double score = spearman(restrict_to(jet_scalar(dq, kinds[k]), relief_vertices), truth);
            if (rings == settings.jets.rings) same_jets[k] = score;
            if (score > best[k]) best[k] = score, best_rings[k] = rings;
          }
        }
        const double same_jets_margin = prominent_score - std::max(same_jets[0], same_jets[1]);
        const double best_baseline = std::max({best[0], best[1]});
        const double margin = best_prominent - best_baseline;
        const bool is_checked = noise == must_show_noise;
        if (is_checked && same_jets_margin < must_show_margin) is_shown = false;
        if (is_checked && margin < must_show_margin) is_shown_tuned = false;
        const auto verdict = [&](double m) {
          return is_checked ? (m >= must_show_margin ? " yes" : " **no**") : "";
        };
        std::printf(
            "| %s | %.2f | %zu | **%.3f** [%.3f, %d rings] | %.3f | %.3f [%.3f, %d rings] | %.3f [%.3f, %d] "
            "| "
            "%.3f [%.3f, %d] | %+.3f%s | %+.3f%s | %.2f |\n",
            family.c_str(), noise, relief_vertices.size(), prominent_score, best_prominent,
            best_prominent_rings, smoothed_score, same_jets[0], best[0], best_rings[0], same_jets[1], best[1],
            best_rings[1], same_jets[2], best[2], best_rings[2], same_jets_margin, verdict(same_jets_margin),
            margin, verdict(margin), seconds);
        std::fflush(stdout);
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coloring_quality: %s\n", e.what());
    return 1;
  }
  std::printf(
      "\nMargins: prominent minus the better of mean and maximal (k1); 'same jets': all from the jets the "
      "field uses (2 rings); 'best rings': each scalar at its own best ring count of 2-5, chosen against the "
      "truth (prominent too). Smoothed: kappa(s) averaged along the field's feature lines (sigma %.1f l "
      "along, "
      "%.1f l across), not in the margins. Must show (>= %.1f at noise %.1f on every family): same jets %s; "
      "best rings %s.\n",
      along_sigma, across_sigma, must_show_margin, must_show_noise, is_shown ? "**met**" : "**not met**",
      is_shown_tuned ? "**met**" : "**not met**");
  return 0;
}
