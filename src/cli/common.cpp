// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The pieces every subcommand shares (see common.h).

#include "common.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <unistd.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace prominent::cli {

void add_common_options(CLI::App& command, Common_options& options) {
  command.add_option("--threads", options.threads, "number of threads (0: all available)")
      ->check(CLI::Range(0, 4096))
      ->default_val(0);
  command.add_flag("--quiet,-q", options.is_quiet, "print nothing on stderr but errors");
}

Length parse_length(const std::string& text) {
  const bool is_relative = !text.empty() && (text.back() == 'l' || text.back() == 'L');
  const std::string number = is_relative ? text.substr(0, text.size() - 1) : text;
  double value = 0;
  const char* last = number.data() + number.size();
  const auto [end, error] = std::from_chars(number.data(), last, value);
  if (number.empty() || error != std::errc() || end != last || !std::isfinite(value) || value <= 0)
    throw Usage_error("invalid length '" + text +
                      "': expected a positive number, or a multiple of the median " +
                      "edge length such as 2.5l");
  return Length{value, is_relative};
}

CLI::Validator length_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          parse_length(text);
          return {};
        } catch (const Usage_error& error) {
          return error.what();
        }
      },
      "LENGTH", "length");
}

std::string describe_length(const Length& length, double l) {
  std::ostringstream out;
  out.precision(6);
  out << length.resolve(l);
  if (length.is_relative) out << " (" << length.value << " l)";
  return out.str();
}

void check_output_path(const std::string& output, const std::string& input,
                       const std::vector<std::string>& extensions) {
  std::string extension = std::filesystem::path(output).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end()) {
    std::string expected;
    for (const std::string& e : extensions) expected += (expected.empty() ? "" : ", ") + e;
    throw Usage_error(output + ": output must be a " + expected + " file");
  }
  std::error_code error;
  const bool is_same_path =
      std::filesystem::weakly_canonical(output, error) == std::filesystem::weakly_canonical(input, error) &&
      !error;
  const bool is_same_file = std::filesystem::equivalent(output, input, error) && !error;
  if (is_same_path || is_same_file) throw Usage_error(output + ": refusing to overwrite the input file");
}

Thread_limit::Thread_limit(int threads) {
#ifdef CGAL_LINKED_WITH_TBB
  if (threads > 0)
    control_ = std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                     static_cast<std::size_t>(threads));
#else
  (void)threads;
#endif
}

Thread_limit::~Thread_limit() = default;

void Messages::print(const std::string& line) const {
  if (!is_quiet_) std::cerr << line << '\n';
}

bool Messages::shows_progress() const {
  return !is_quiet_ && ::isatty(STDERR_FILENO);
}

Progress::Progress(std::string label, bool is_enabled) : label_(std::move(label)), is_enabled_(is_enabled) {
  if (is_enabled_) std::cerr << label_ << " ..." << std::flush;
}

Progress::~Progress() {
  if (is_enabled_) std::cerr << "\r\033[K" << std::flush;
}

void Progress::update(double fraction) {
  if (!is_enabled_) return;
  const int percent = static_cast<int>(std::clamp(fraction, 0., 1.) * 100);
  if (percent == shown_percent_) return;
  shown_percent_ = percent;
  std::cerr << "\r\033[K" << label_ << " " << percent << "%" << std::flush;
}

Loaded_mesh load_mesh(const std::string& path, const Messages& messages) {
  Loaded_mesh loaded;
  const auto start = std::chrono::steady_clock::now();
  {
    const Progress progress("reading " + path, messages.shows_progress());
    loaded.report = io::read_mesh(path, loaded.mesh, &loaded.attributes);
  }
  const io::Read_report& report = loaded.report;
  std::ostringstream line;
  line.precision(3);
  line << "read " << path << " (" << report.format << "): " << loaded.mesh.number_of_vertices()
       << " vertices, " << loaded.mesh.number_of_faces() << " triangles in " << seconds_since(start) << " s";
  messages.print(line.str());
  if (report.triangulated_polygons > 0)
    messages.print("  triangulated " + std::to_string(report.triangulated_polygons) + " polygons");
  if (report.repaired) {
    messages.print("  repaired: the file is not a manifold, consistently oriented mesh");
    for (const std::string& repair : report.repairs) messages.print("    " + repair);
  }
  if (!report.vertex_order_preserved)
    messages.print("  warning: the repair changed the vertices (" + std::to_string(report.input_points) +
                   " in the file, " + std::to_string(loaded.mesh.number_of_vertices()) +
                   " in the output): output vertices do not correspond to input vertices by index");
  return loaded;
}

const std::map<std::string, Field_representation> representation_names{
    {"line", Field_representation::line}, {"vector", Field_representation::vector}};
const std::map<std::string, Field_solver> solver_names{{"cg", Field_solver::conjugate_gradient},
                                                       {"direct", Field_solver::direct}};

/// returns a CLI11 validator accepting a finite number in [low, high] (NaN and infinities slip through
/// CLI11's own range checks).
CLI::Validator finite_number_in(double low, double high) {
  std::ostringstream text;
  text << "[" << low << ", ";
  if (std::isinf(high))
    text << "inf)";
  else
    text << high << "]";
  const std::string range = text.str();
  return CLI::Validator(
      [low, high, range](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value < low || value > high)
          return "expected a finite number in " + range + ", got '" + text + "'";
        return {};
      },
      "NUMBER in " + range, "finite number");
}

/// returns `length` as the command line writes it: "6l" or "0.25".
std::string length_text(const Length& length) {
  std::ostringstream out;
  out << length.value << (length.is_relative ? "l" : "");
  return out.str();
}

/// returns `count` as a percentage of `total`, e.g. "12.5%".
std::string percent(std::size_t count, std::size_t total) {
  std::ostringstream out;
  out.precision(3);
  out << (total > 0 ? 100. * double(count) / double(total) : 0.) << "%";
  return out.str();
}

/// prints the resolved parameters of the chain.
void print_field_parameters(const Messages& messages, const surface_mesh::Field_settings& settings,
                            const Prominent_field_result& result) {
  const double l = result.median_edge_length;
  std::ostringstream line;
  line.precision(6);
  line << "median edge length l = " << l;
  messages.print(line.str());
  messages.print("jets: degree " + std::to_string(result.differential_quantities.jet_degree) + ", " +
                 std::to_string(result.differential_quantities.neighborhood_rings) + " rings");
  messages.print("base scale sigma_b = " + describe_length(settings.base_scale, l));
  messages.print("fit radius R = " + describe_length(settings.fit_radius, l));
  line.str("");
  line << "curvature threshold c_kappa / l = " << result.curvature_threshold << " (c_kappa "
       << settings.curvature_threshold << ")";
  messages.print(line.str());
  if (settings.literal_edge_threshold > 0) {
    line.str("");
    line << "step test: absolute residual below theta / l = " << settings.literal_edge_threshold / l
         << " (theta " << settings.literal_edge_threshold << ", the paper's literal test)";
    messages.print(line.str());
  } else {
    line.str("");
    line << "step test: relative residual below " << result.residual_threshold;
    messages.print(line.str());
  }
  messages.print("  and step strength above " + describe_length(settings.strength_threshold, l));
  line.str("");
  line << "field: " << name_of(representation_names, settings.representation)
       << (settings.representation == Field_representation::line ? " field (doubled angle)"
                                                                 : " field (single angle)")
       << ", solver " << name_of(solver_names, settings.solver) << ", ";
  if (settings.constraint_weight > 0)
    line << "soft constraints, weight " << settings.constraint_weight;
  else
    line << "hard constraints";
  messages.print(line.str());
}

/// prints what the chain did: the branches of Eq. 2 and Eq. 4, the solve, and what went wrong where.
void print_field_summary(const Messages& messages, const Prominent_field_result& result) {
  const std::size_t n = result.number_of_vertices;
  const auto& a = result.alpha_branches;
  const auto& b = result.beta_branches;
  messages.print("Eq. 2 (alpha): low curvature " + percent(a[0], n) + ", ratio |k| < 2 " + percent(a[1], n) +
                 ", ratio |k| > 4 " + percent(a[2], n) + ", blend " + percent(a[3], n));
  messages.print("Eq. 4 (beta): beta = 1 on " + percent(n - b[0], n) + " (ridge or valley " +
                 percent(b[1], n) + ", step edge " + percent(b[2], n) + ", both " + percent(b[3], n) + ")");
  const Smooth_field_result& field = result.field;
  std::ostringstream line;
  line.precision(3);
  line << "field solve: " << (field.is_solved ? "converged" : "FAILED") << ", relative residual "
       << field.relative_residual << ", " << field.iterations << " iterations, "
       << field.number_of_constrained << " constrained and " << field.number_of_free << " free vertices";
  messages.print(line.str());

  std::vector<std::string> warnings;
  auto warn = [&](std::size_t count, const std::string& what) {
    if (count > 0) warnings.push_back(std::to_string(count) + " " + what);
  };
  const auto& dq = result.differential_quantities;
  warn(dq.number_of_fallbacks, "vertices without a jet fit (1-ring normal, zero curvature)");
  warn(dq.number_of_ill_conditioned, "ill-conditioned jet fits");
  warn(result.base_normals.number_of_degenerate, "vertices whose base normal is their vertex normal");
  warn(result.relief_directions.number_of_failures, "vertices without a height image fit");
  warn(result.relief_directions.number_of_projected,
       "vertices at ~90 degrees from their base (relief direction projected)");
  warn(field.number_of_unconstrained_components,
       "connected components without any feature (field pulled towards r)");
  warn(field.number_of_vanishing, "free vertices where the field vanishes (r kept)");
  warn(field.number_of_degenerate_corners, "degenerate triangle corners (cotangent dropped)");
  for (const std::string& warning : warnings) messages.print("  warning: " + warning);
}

void add_field_options(CLI::App& app, Field_options& options) {
  CLI::App* command = &app;
  surface_mesh::Field_settings& settings = options.settings;
  command->add_option("--rings", settings.rings, "k-ring neighbourhood of the jet fit")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command->add_option("--degree", settings.degree, "degree of the fitted jet")
      ->check(CLI::Range(2, 4))
      ->capture_default_str();
  command
      ->add_option("--base-scale", options.base_scale,
                   "Gaussian scale sigma_b of the base normals: a length, or a multiple of the median edge "
                   "length (6l)")
      ->check(length_validator())
      ->default_str(length_text(settings.base_scale));
  command
      ->add_option("--fit-radius", options.fit_radius,
                   "radius R of the local height image and step-edge fit: a length or a multiple of l")
      ->check(length_validator())
      ->default_str(length_text(settings.fit_radius));
  command
      ->add_option("--curvature-threshold", settings.curvature_threshold,
                   "c_kappa: principal curvatures below c_kappa / l count as flat (Eq. 2, 4)")
      ->check(finite_number_in(0, unbounded))
      ->capture_default_str();
  command
      ->add_option("--residual-threshold", settings.residual_threshold,
                   "the step-edge test passes below this relative residual, in [0, 1] (Eq. 4)")
      ->check(finite_number_in(0, 1))
      ->capture_default_str();
  command
      ->add_option(
          "--strength-threshold", options.strength_threshold,
          "the step-edge test also needs a step strength (height variation of the fitted step) above "
          "this: a length or a multiple of l")
      ->check(length_validator())
      ->default_str(length_text(settings.strength_threshold));
  command
      ->add_option("--literal-edge-threshold", settings.literal_edge_threshold,
                   "the paper's step test instead: absolute residual below theta / l with theta this value "
                   "(0: off)")
      ->check(finite_number_in(0, unbounded))
      ->capture_default_str();
  command
      ->add_option("--constraint-weight", settings.constraint_weight,
                   "0: features keep their direction exactly; > 0: soft constraints of this weight")
      ->check(finite_number_in(0, unbounded))
      ->capture_default_str();
  command
      ->add_option("--representation", options.representation,
                   "line: doubled-angle line field; vector: the paper's single-angle field")
      ->check(CLI::IsMember(representation_names))
      ->default_str(name_of(representation_names, settings.representation));
  command
      ->add_option("--solver", options.solver,
                   "cg: multigrid-preconditioned conjugate gradient; direct: sparse LDLT factorisation")
      ->check(CLI::IsMember(solver_names))
      ->default_str(name_of(solver_names, settings.solver));
}

surface_mesh::Field_settings resolve_field_options(const Field_options& options) {
  surface_mesh::Field_settings settings = options.settings;
  if (!options.base_scale.empty()) settings.base_scale = parse_length(options.base_scale);
  if (!options.fit_radius.empty()) settings.fit_radius = parse_length(options.fit_radius);
  if (!options.strength_threshold.empty())
    settings.strength_threshold = parse_length(options.strength_threshold);
  if (!options.representation.empty())
    settings.representation = representation_names.at(options.representation);
  if (!options.solver.empty()) settings.solver = solver_names.at(options.solver);
  return settings;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace prominent::cli
