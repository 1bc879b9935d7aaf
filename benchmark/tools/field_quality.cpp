// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// field_quality: the field-quality benchmark of issue 3 (BENCHMARKS.md, "Metrics: Field"). On synthetic
// reliefs with ground truth it scores, as lines (v and -v are the same; errors in [0, 90] degrees) and on
// feature vertices only, the prominent field (line and vector modes), the principal direction t1 of the same
// jets and the relief direction g alone, and prints Markdown tables.
//   default mode: every family x noise {0, 0.15, 0.3}, at the library defaults (or the values given);
//   --sweep:      a coordinate sweep of the field's parameters at noise 0.3, then a second pass around the
//                 best point, and the paper's literal mode for reference.
// A computed direction is projected on the clean surface's tangent plane before it is compared with the
// truth: the field is scored as a direction on the surface; normal errors are the enhancement benchmark's.
// Exit codes: 0 done, 1 a computation failed, 2 bad arguments.

#include <CLI/CLI.hpp>

#include "prominent/compute_base_normals.h"
#include "prominent/compute_prominent_field.h"
#include "prominent/compute_relief_directions.h"
#include "prominent/io/mesh_io.h"
#include "prominent/parameters.h"
#include "relief_mesh.h"
#include "synthetic/synthetic_relief.h"
#include "tool_support.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <exception>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace {

namespace synthetic = prominent::synthetic;
namespace io = prominent::io;
namespace np = prominent::parameters;
using Vector_3 = io::Kernel::Vector_3;
using Vertex = io::Mesh::Vertex_index;
using prominent::edge_lengths;
using prominent::Field_representation;

/// the three relief families of the benchmark: different bases and motifs.
const std::array<std::string, 3> family_names = {"plane_rosette_letters", "cylinder_rings_strokes",
                                                 "sphere_meander_rings"};
/// noise sigma of the default table, in mean edge lengths (BENCHMARKS.md).
constexpr std::array<double, 3> noise_levels = {0.0, 0.15, 0.3};
/// the noise of the sweep: the must-show level of issue 3.
constexpr double sweep_noise = 0.3;
constexpr std::size_t default_vertex_count = 60000;
constexpr std::uint64_t default_seed = 1;
constexpr double upper_percentile = 0.9;
constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;
/// below this length a projected direction has no direction on the surface: scored as the worst, 90 degrees.
constexpr double minimal_projected_length = 1e-12;
/// the paper's literal feature tests (doc/method.md §6): c_kappa = 3 and theta = 2 on the absolute residual,
/// without the strength threshold.
constexpr double literal_curvature_threshold = 3.0;
constexpr double literal_edge_threshold = 2.0;

/// The field's tunable parameters; lengths in units of the median edge length l.
struct Settings {
  // the library's defaults (relative lengths as their multiple of l)
  double curvature_threshold = prominent::Field_settings{}.curvature_threshold;
  double residual_threshold = prominent::Field_settings{}.residual_threshold;
  double strength_threshold = prominent::Field_settings{}.strength_threshold.value;
  double base_scale = prominent::Field_settings{}.base_scale.value;
  double fit_radius = prominent::Field_settings{}.fit_radius.value;
  double constraint_weight = prominent::Field_settings{}.smooth.constraint_weight;
  double literal_edge_threshold = 0;  ///< 0: the relative residual test; > 0: the paper's theta
  double strength_noise_factor = prominent::Field_settings{}.strength_noise_factor;
  double bend_noise_factor = prominent::Field_settings{}.bend_noise_factor;

  /// returns the settings as a tuple, for ordering and comparison.
  auto key() const {
    return std::make_tuple(curvature_threshold, residual_threshold, strength_threshold, base_scale,
                           fit_radius, constraint_weight, literal_edge_threshold, strength_noise_factor,
                           bend_noise_factor);
  }
  bool operator<(const Settings& other) const { return key() < other.key(); }
};

/// returns the settings as the named parameters of `compute_prominent_field`.
auto field_parameters(const Settings& settings) {
  return np::curvature_threshold(settings.curvature_threshold)
      .residual_threshold(settings.residual_threshold)
      .strength_threshold(edge_lengths(settings.strength_threshold))
      .base_scale(edge_lengths(settings.base_scale))
      .fit_radius(edge_lengths(settings.fit_radius))
      .constraint_weight(settings.constraint_weight)
      .literal_edge_threshold(settings.literal_edge_threshold)
      .strength_noise_factor(settings.strength_noise_factor)
      .bend_noise_factor(settings.bend_noise_factor);
}

/// returns the settings in one line, e.g. "c_kappa 1, residual 0.5, ...".
std::string describe(const Settings& s) {
  char text[256];
  const int length = std::snprintf(
      text, sizeof text,
      "c_kappa %g, residual %g, strength %gl (and %g noise), bend %g noise, base scale %gl, fit radius %gl, "
      "constraint weight %g",
      s.curvature_threshold, s.residual_threshold, s.strength_threshold, s.strength_noise_factor,
      s.bend_noise_factor, s.base_scale, s.fit_radius, s.constraint_weight);
  if (s.literal_edge_threshold > 0 && length > 0 && std::size_t(length) < sizeof text)
    std::snprintf(text + length, sizeof text - std::size_t(length),
                  ", literal theta %g (replaces the residual and strength tests)", s.literal_edge_threshold);
  return text;
}

/// Mean, median and 90th percentile of a set of angle errors (degrees).
struct Error_statistics {
  double mean = 0, median = 0, upper = 0;
};

/// returns the value at fraction `q` of `sorted` (ascending; linear interpolation). \pre not empty
double quantile(const std::vector<double>& sorted, double q) {
  const double position = q * double(sorted.size() - 1);
  const std::size_t below = std::size_t(position);
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - double(below)) * (sorted[above] - sorted[below]);
}

/// returns the statistics of `errors`. \pre not empty
Error_statistics summarize(std::vector<double> errors) {
  std::sort(errors.begin(), errors.end());
  Error_statistics s;
  for (double e : errors) s.mean += e;
  s.mean /= double(errors.size());
  s.median = quantile(errors, 0.5);
  s.upper = quantile(errors, upper_percentile);
  return s;
}

/// returns the angle in degrees, as lines, between `truth` and `computed` projected on the plane
/// orthogonal to `normal` (all unit but `computed`).
double line_angle(const Eigen::Vector3d& computed, const Eigen::Vector3d& truth,
                  const Eigen::Vector3d& normal) {
  const Eigen::Vector3d tangent = computed - computed.dot(normal) * normal;
  const double length = tangent.norm();
  if (length < minimal_projected_length) return 90.0;
  return std::acos(std::min(1.0, std::abs(tangent.dot(truth)) / length)) * degrees_per_radian;
}

/// returns the Eigen copy of a kernel vector.
Eigen::Vector3d to_eigen(const Vector_3& v) {
  return {v.x(), v.y(), v.z()};
}

/// One benchmark mesh: the relief with its ground truth and the input mesh built from it.
struct Relief_case {
  std::string family;
  double noise = 0;
  synthetic::Relief relief;
  io::Mesh mesh;
  std::vector<std::size_t> feature_vertices;
  /// vertices far from every feature and from the boundary (see `far_feature_distance_in_edges`): flat
  /// base or plateau, where beta = 1 is a false alarm
  std::vector<std::size_t> far_vertices;
  /// feature vertices where the truth bends faster than 1 / l across the feature (its resolved curvature,
  /// `bending_curvature_in_edges`): ridge and valley crests, step shoulders; where the ridge branch of Eq. 2
  /// and 4 can fire
  std::vector<std::size_t> bending_vertices;
};

/// the curvature (times the median edge length) above which a feature vertex counts as bending.
constexpr double bending_curvature_in_edges = 1.0;

/// a vertex is far from the features when its domain distance to the motif exceeds the feature band by
/// this many nominal edges (more than the step fit's radius) and the boundary is twice as far.
constexpr double far_feature_distance_in_edges = 4.0;

/// the noise levels of the default table: `noise_levels`, or those of --noise.
std::vector<double> table_noises(noise_levels.begin(), noise_levels.end());

/// the families the default table runs: the presets, or those of --families.
std::vector<std::string> table_families(family_names.begin(), family_names.end());

/// generates family `family` at `noise` (mean edge lengths).
Relief_case make_case(const std::string& family, double noise, std::size_t vertex_count, std::uint64_t seed) {
  Relief_case c;
  c.family = family;
  c.noise = noise;
  const auto& validation = synthetic::validation_family_names();
  c.relief = std::find(validation.begin(), validation.end(), family) != validation.end()
                 ? synthetic::generate_relief(synthetic::validation_family(family, vertex_count, noise, seed))
                 : synthetic::generate_preset_relief(family, vertex_count, noise, false, seed);
  c.mesh = prominent::benchmark::make_relief_mesh(c.relief);
  const double band = c.relief.parameters.feature_band * c.relief.half_width;
  const double far = band + far_feature_distance_in_edges * c.relief.grid_spacing;
  for (std::size_t v = 0; v < c.relief.number_of_vertices(); ++v) {
    if (c.relief.is_feature[v]) c.feature_vertices.push_back(v);
    if (c.relief.is_feature[v] &&
        std::abs(c.relief.resolved_curvatures[v]) * c.relief.median_edge_length > bending_curvature_in_edges)
      c.bending_vertices.push_back(v);
    if (std::abs(c.relief.signed_distances[v]) > far && c.relief.boundary_distances[v] > 2 * far)
      c.far_vertices.push_back(v);
  }
  if (c.feature_vertices.empty()) throw std::runtime_error(family + " has no feature vertex");
  return c;
}

/// returns the errors of `direction_of(vertex)` on the feature vertices of `c`.
template <typename DirectionOf>
Error_statistics feature_errors(const Relief_case& c, DirectionOf direction_of,
                                const std::vector<std::size_t>* subset = nullptr) {
  const std::vector<std::size_t>& vertices = subset ? *subset : c.feature_vertices;
  std::vector<double> errors;
  errors.reserve(vertices.size());
  for (std::size_t v : vertices)
    errors.push_back(line_angle(direction_of(Vertex(std::uint32_t(v))), c.relief.directions[v],
                                c.relief.clean_normals[v]));
  return summarize(std::move(errors));
}

/// What one run of the chain gave on one mesh.
struct Field_scores {
  Error_statistics prominent, principal, relief;
  Error_statistics bending;  ///< the prominent field on `Relief_case::bending_vertices`
  double smoothness = 0;  ///< mean line angle (degrees) between the directions at the ends of interior edges
  double beta_fraction = 0;          ///< fraction of vertices with beta = 1
  double feature_beta_fraction = 0;  ///< ... of the feature vertices
  double far_beta_fraction = 0;      ///< ... of the vertices far from the features (false alarms)
  double bending_beta_fraction = 0;  ///< ... of the bending vertices
  double ridge_fraction = 0;         ///< fraction of vertices whose beta = 1 comes from the ridge branch
  double ridge_only_fraction = 0;    ///< ... from the ridge branch alone (the step test failed)
  double seconds = 0;                ///< wall time of compute_prominent_field
};

/// runs `compute_prominent_field` on `c` with `settings` and `representation`, and scores its outputs.
Field_scores score_field(const Relief_case& c, const Settings& settings, Field_representation representation,
                         int threads) {
  auto prominent_map = get(CGAL::dynamic_vertex_property_t<Vector_3>(), c.mesh);
  auto quantities_map =
      get(CGAL::dynamic_vertex_property_t<prominent::Differential_quantities<io::Kernel>>(), c.mesh);
  auto relief_map = get(CGAL::dynamic_vertex_property_t<Vector_3>(), c.mesh);
  auto beta_map = get(CGAL::dynamic_vertex_property_t<double>(), c.mesh);
  const auto start = std::chrono::steady_clock::now();
  const prominent::Prominent_field_result result =
      prominent::compute_prominent_field(c.mesh, prominent_map,
                                         field_parameters(settings)
                                             .field_representation(representation)
                                             .number_of_threads(threads)
                                             .differential_quantities_map(quantities_map)
                                             .relief_direction_map(relief_map)
                                             .beta_map(beta_map));
  Field_scores scores;
  scores.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!result.is_solved) throw std::runtime_error("the field solve failed on " + c.family);

  scores.prominent = feature_errors(c, [&](Vertex v) { return to_eigen(get(prominent_map, v)); });
  scores.principal = feature_errors(c, [&](Vertex v) { return to_eigen(get(quantities_map, v).t1); });
  scores.relief = feature_errors(c, [&](Vertex v) { return to_eigen(get(relief_map, v)); });
  if (!c.bending_vertices.empty())
    scores.bending = feature_errors(
        c, [&](Vertex v) { return to_eigen(get(prominent_map, v)); }, &c.bending_vertices);

  std::size_t interior_edges = 0;
  for (auto e : edges(c.mesh)) {
    if (c.mesh.is_border(e)) continue;
    const Eigen::Vector3d a = to_eigen(get(prominent_map, c.mesh.vertex(e, 0)));
    const Eigen::Vector3d b = to_eigen(get(prominent_map, c.mesh.vertex(e, 1)));
    scores.smoothness +=
        std::acos(std::min(1.0, std::abs(a.dot(b)) / (a.norm() * b.norm()))) * degrees_per_radian;
    ++interior_edges;
  }
  scores.smoothness /= double(std::max<std::size_t>(interior_edges, 1));
  scores.beta_fraction = 1.0 - double(result.beta_branches[0]) / double(result.number_of_vertices);
  const auto fraction_on = [&](const std::vector<std::size_t>& subset) {
    std::size_t on = 0;
    for (std::size_t v : subset) on += get(beta_map, Vertex(std::uint32_t(v))) > 0.5 ? 1 : 0;
    return subset.empty() ? 0.0 : double(on) / double(subset.size());
  };
  scores.feature_beta_fraction = fraction_on(c.feature_vertices);
  scores.far_beta_fraction = fraction_on(c.far_vertices);
  scores.bending_beta_fraction = fraction_on(c.bending_vertices);
  const auto& branches = result.beta_branches;  // none, ridge, step, ridge and step
  scores.ridge_fraction = double(branches[1] + branches[3]) / double(result.number_of_vertices);
  scores.ridge_only_fraction = double(branches[1]) / double(result.number_of_vertices);
  return scores;
}

using prominent::tools::cpu_model;

/// prints the command line, the machine and the date as the header lines of the output.
void print_header(int argc, char** argv, const std::string& title) {
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::printf("### %s\n\n", title.c_str());
  std::printf("- command: `%s`\n", command.c_str());
  std::printf("- machine: %u logical CPUs (nproc), %s; date %s\n", std::thread::hardware_concurrency(),
              cpu_model().c_str(), date);
}

/// prints the default table: every family and noise level, four fields each.
void run_default_mode(const Settings& settings, std::size_t vertex_count, std::uint64_t seed, int threads) {
  std::printf(
      "- %zu target vertices per mesh, seed %llu; errors in degrees on feature vertices (mean / median "
      "/ p90); smoothness in degrees; %s\n\n",
      vertex_count, static_cast<unsigned long long>(seed), describe(settings).c_str());
  std::printf(
      "| family | noise | vertices | features | prominent line | prominent vector | principal t1 | "
      "relief g | smoothness | beta = 1 | on features | far from them | prominent / principal median | "
      "bending > 1/l: vertices | prominent line there | beta = 1 there | ridge branch (alone) | time (s) "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const auto cell = [](const Error_statistics& s) {
    char text[64];
    std::snprintf(text, sizeof text, "%.2f / %.2f / %.2f", s.mean, s.median, s.upper);
    return std::string(text);
  };
  for (const std::string& family : table_families) {
    for (double noise : table_noises) {
      std::fprintf(stderr, "field_quality: %s, noise %g\n", family.c_str(), noise);
      const Relief_case c = make_case(family, noise, vertex_count, seed);
      const Field_scores line = score_field(c, settings, Field_representation::line, threads);
      const Field_scores vector = score_field(c, settings, Field_representation::vector, threads);
      const std::string bending = c.bending_vertices.empty() ? "-" : cell(line.bending);
      std::printf(
          "| %s | %.2f | %zu | %zu | %s | %s | %s | %s | %.2f | %.3f | %.3f | %.3f | %.2f | %zu | %s | %.3f "
          "| "
          "%.3f (%.3f) | %.2f |\n",
          family.c_str(), noise, c.relief.number_of_vertices(), c.feature_vertices.size(),
          cell(line.prominent).c_str(), cell(vector.prominent).c_str(), cell(line.principal).c_str(),
          cell(line.relief).c_str(), line.smoothness, line.beta_fraction, line.feature_beta_fraction,
          line.far_beta_fraction, line.prominent.median / line.principal.median, c.bending_vertices.size(),
          bending.c_str(), line.bending_beta_fraction, line.ridge_fraction, line.ridge_only_fraction,
          line.seconds);
      std::fflush(stdout);
    }
  }
}

/// The prominent line field's scores on every family for one point of the sweep (means over families).
struct Sweep_point {
  std::vector<Field_scores> per_family;
  double mean_median = 0, mean_upper = 0, worst_median = 0, mean_smoothness = 0, mean_beta_fraction = 0,
         mean_seconds = 0;

  /// returns the sweep's score: the mean over families of (median + p90) / 2, the typical error and the
  /// tail weighted alike (degrees; lower is better).
  double score() const { return 0.5 * (mean_median + mean_upper); }
};

/// The sweep at noise 0.3: the meshes, and every point evaluated so far (a point is run once).
class Parameter_sweep {
 public:
  Parameter_sweep(std::size_t vertex_count, std::uint64_t seed, int threads) : threads_(threads) {
    for (const std::string& family : family_names)
      cases_.push_back(make_case(family, sweep_noise, vertex_count, seed));
  }

  /// returns the scores of `settings`, running the chain on every family the first time.
  const Sweep_point& evaluate(const Settings& settings) {
    const auto found = points_.find(settings);
    if (found != points_.end()) return found->second;
    std::fprintf(stderr, "field_quality: sweep point %zu: %s\n", points_.size() + 1,
                 describe(settings).c_str());
    Sweep_point point;
    const double share = 1.0 / double(cases_.size());
    for (const Relief_case& c : cases_) {
      point.per_family.push_back(score_field(c, settings, Field_representation::line, threads_));
      const Field_scores& s = point.per_family.back();
      point.mean_median += share * s.prominent.median;
      point.mean_upper += share * s.prominent.upper;
      point.worst_median = std::max(point.worst_median, s.prominent.median);
      point.mean_smoothness += share * s.smoothness;
      point.mean_beta_fraction += share * s.beta_fraction;
      point.mean_seconds += share * s.seconds;
    }
    return points_.emplace(settings, point).first->second;
  }

  /// prints the table header of the sweep tables, whose first column is `label`.
  void print_table_header(const std::string& label) const {
    std::printf("| %s |", label.c_str());
    for (const Relief_case& c : cases_) std::printf(" %s median | p90 |", c.family.c_str());
    std::printf(
        " mean median | mean p90 | score | worst median | smoothness | beta = 1 | time per mesh (s) "
        "|\n|---|");
    for (std::size_t i = 0; i < cases_.size(); ++i) std::printf("---|---|");
    std::printf("---|---|---|---|---|---|---|\n");
  }

  /// prints one row of a sweep table, marked when it is the best of its table.
  void print_row(const std::string& label, const Sweep_point& point, bool is_best) const {
    std::printf("| %s%s |", label.c_str(), is_best ? " **(best)**" : "");
    for (const Field_scores& s : point.per_family)
      std::printf(" %.2f | %.2f |", s.prominent.median, s.prominent.upper);
    std::printf(" %.2f | %.2f | %.2f | %.2f | %.2f | %.3f | %.2f |\n", point.mean_median, point.mean_upper,
                point.score(), point.worst_median, point.mean_smoothness, point.mean_beta_fraction,
                point.mean_seconds);
  }

 private:
  int threads_;
  std::vector<Relief_case> cases_;
  std::map<Settings, Sweep_point> points_;
};

/// One swept parameter: its name, the member it sets and the values tried.
struct Swept_parameter {
  std::string name;
  double Settings::*member;
  std::vector<double> values;
};

/// returns the parameters of the sweep: issue 3's values, widened where a first run found the best at an
/// end, except the base scale, whose cost grows as its square (12 l costs ~3x the chain time of 6 l).
std::vector<Swept_parameter> swept_parameters() {
  return {{"curvature_threshold c_kappa", &Settings::curvature_threshold, {0.2, 0.5, 1, 2, 3}},
          {"residual_threshold", &Settings::residual_threshold, {0.2, 0.35, 0.5, 0.7}},
          {"strength_threshold (x l)", &Settings::strength_threshold, {0.5, 1, 1.5, 2}},
          {"base_scale (x l)", &Settings::base_scale, {3, 4, 6, 8}},
          {"fit_radius (x l)", &Settings::fit_radius, {2.5, 3, 3.5, 4, 4.5, 5, 6}},
          {"constraint_weight (0 = hard)", &Settings::constraint_weight, {0, 0.03, 0.1, 0.3, 1, 3}}};
}

/// a value replaces the centre's only if it lowers the score by more than this (degrees): a default does
/// not move for a gain of the order of the rounding of the tables.
constexpr double minimal_score_gain = 0.05;

/// sweeps `parameter` around `centre`, prints its table and returns the best value.
double sweep_parameter(Parameter_sweep& sweep, const Settings& centre, const Swept_parameter& parameter) {
  const Sweep_point& centre_point = sweep.evaluate(centre);
  std::vector<const Sweep_point*> points;
  std::size_t best = parameter.values.size();  // the centre until a value beats it clearly
  double best_score = centre_point.score() - minimal_score_gain;
  for (double value : parameter.values) {
    Settings s = centre;
    s.*parameter.member = value;
    points.push_back(&sweep.evaluate(s));
    if (points.back()->score() < best_score) best = points.size() - 1, best_score = points.back()->score();
  }
  std::printf("\n#### %s\n\n", parameter.name.c_str());
  sweep.print_table_header(parameter.name);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool is_centre = parameter.values[i] == centre.*parameter.member;
    char label[32];
    std::snprintf(label, sizeof label, "%g%s", parameter.values[i], is_centre ? " (centre)" : "");
    sweep.print_row(label, *points[i], i == best || (best == points.size() && is_centre));
  }
  std::fflush(stdout);
  return best < points.size() ? parameter.values[best] : centre.*parameter.member;
}

/// runs the two passes of the coordinate sweep from `start` and prints the best combination.
void run_sweep_mode(const Settings& start, std::size_t vertex_count, std::uint64_t seed, int threads) {
  std::printf(
      "- noise %.2f x mean edge length, %zu target vertices per mesh, seed %llu; prominent line field; "
      "errors in degrees on feature vertices; score = mean over families of (median + p90) / 2; a value "
      "replaces the centre only if it lowers the score by more than %.2f degrees\n",
      sweep_noise, vertex_count, static_cast<unsigned long long>(seed), minimal_score_gain);
  Parameter_sweep sweep(vertex_count, seed, threads);
  const std::vector<Swept_parameter> parameters = swept_parameters();

  std::printf("\n### Pass 1: one parameter at a time around %s\n", describe(start).c_str());
  Settings best = start;
  for (const Swept_parameter& p : parameters) best.*p.member = sweep_parameter(sweep, start, p);
  const Settings first_pass = best;

  std::printf("\n### Pass 2: one parameter at a time from the best of pass 1, keeping each best\n");
  for (const Swept_parameter& p : parameters) best.*p.member = sweep_parameter(sweep, best, p);

  Settings literal = start;
  literal.curvature_threshold = literal_curvature_threshold;
  literal.literal_edge_threshold = literal_edge_threshold;
  std::printf("\n### Summary\n\n");
  sweep.print_table_header("point");
  sweep.print_row("start: " + describe(start), sweep.evaluate(start), false);
  sweep.print_row("paper literal: " + describe(literal), sweep.evaluate(literal), false);
  sweep.print_row("pass 1 bests combined: " + describe(first_pass), sweep.evaluate(first_pass), false);
  sweep.print_row("best: " + describe(best), sweep.evaluate(best), true);
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  bool is_sweep = false;
  std::size_t vertex_count = default_vertex_count;
  std::uint64_t seed = default_seed;
  int threads = 0;

  CLI::App app{"Scores the prominent field against the ground truth of synthetic reliefs (Markdown tables)."};
  app.add_flag("--sweep", is_sweep, "sweep the field parameters at noise 0.3 instead of the default table");
  app.add_option("--vertices", vertex_count, "target vertices per mesh")->capture_default_str();
  app.add_option("--seed", seed, "random seed of the reliefs")->capture_default_str();
  app.add_option("--threads", threads, "threads of the chain (0: TBB chooses)")->capture_default_str();
  app.add_option("--curvature-threshold", settings.curvature_threshold,
                 "c_kappa (the table's value, or the "
                 "sweep's start)")
      ->capture_default_str();
  app.add_option("--residual-threshold", settings.residual_threshold, "relative step residual")
      ->capture_default_str();
  app.add_option("--strength-threshold", settings.strength_threshold, "step strength, x l")
      ->capture_default_str();
  app.add_option("--base-scale", settings.base_scale, "sigma_b, x l")->capture_default_str();
  app.add_option("--fit-radius", settings.fit_radius, "R, x l")->capture_default_str();
  app.add_option("--constraint-weight", settings.constraint_weight, "0: hard constraints")
      ->capture_default_str();
  app.add_option("--literal-edge-threshold", settings.literal_edge_threshold,
                 "theta > 0: the paper's literal step test (absolute residual below theta / l, no strength "
                 "threshold) instead of the relative residual and strength tests")
      ->capture_default_str();
  app.add_option("--strength-noise-factor", settings.strength_noise_factor,
                 "the step strength must also exceed this many times the estimated noise")
      ->capture_default_str();
  app.add_option("--bend-noise-factor", settings.bend_noise_factor,
                 "the step must bend by more than this many times the estimated noise")
      ->capture_default_str();
  std::vector<std::string> families;
  std::vector<double> noises;
  app.add_option("--noise", noises, "noise levels of the default table, x l (default 0, 0.15, 0.3)")
      ->delimiter(',');
  app.add_option("--families", families,
                 "families of the default table (presets or validation families; default: the presets)")
      ->delimiter(',');
  if (const auto exit_code = prominent::tools::parse_arguments(app, argc, argv)) return *exit_code;
  if (!families.empty()) table_families = families;
  if (!noises.empty()) table_noises = noises;

  try {
    if (is_sweep) {
      print_header(argc, argv, "Field parameter sweep");
      run_sweep_mode(settings, vertex_count, seed, threads);
    } else {
      print_header(argc, argv, "Field quality");
      run_default_mode(settings, vertex_count, seed, threads);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "field_quality: %s\n", e.what());
    return 1;
  }
  return 0;
}
