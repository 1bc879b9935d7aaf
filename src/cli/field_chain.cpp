// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The prominent field chain as the subcommands run it: options, messages and output columns.

#include "field_chain.h"

#include <cmath>
#include <sstream>

namespace prominent::cli {

namespace {

const std::map<std::string, Field_representation> representation_names{
    {"line", Field_representation::line}, {"vector", Field_representation::vector}};
const std::map<std::string, Field_solver> solver_names{{"cg", Field_solver::conjugate_gradient},
                                                       {"direct", Field_solver::direct}};

}  // namespace

// NaN and infinities slip through CLI11's own range checks, hence this validator.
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
/// returns `count` as a percentage of `total`, e.g. "12.5%".
std::string percent(std::size_t count, std::size_t total) {
  std::ostringstream out;
  out.precision(3);
  out << (total > 0 ? 100. * double(count) / double(total) : 0.) << "%";
  return out.str();
}

/// returns the output columns, exactly the documented properties of `prominent field`, in their order.

io::Vertex_table make_field_table(const Field_values& values) {
  const std::size_t n = values.differential_quantities.size();
  io::Vertex_table table;
  auto add = [&](const std::string& name, const auto& value_of) {
    std::vector<float> column(n);
    for (std::size_t v = 0; v < n; ++v) column[v] = static_cast<float>(value_of(v));
    table.add(name, std::move(column));
  };
  auto add_vector = [&](const std::string& prefix, const std::vector<Eigen::Vector3d>& vectors) {
    add(prefix + "x", [&](std::size_t v) { return vectors[v].x(); });
    add(prefix + "y", [&](std::size_t v) { return vectors[v].y(); });
    add(prefix + "z", [&](std::size_t v) { return vectors[v].z(); });
  };
  const auto& dq = values.differential_quantities;
  add("nx", [&](std::size_t v) { return dq[v].normal.x(); });
  add("ny", [&](std::size_t v) { return dq[v].normal.y(); });
  add("nz", [&](std::size_t v) { return dq[v].normal.z(); });
  add("k1", [&](std::size_t v) { return dq[v].k1; });
  add("k2", [&](std::size_t v) { return dq[v].k2; });
  add("t1_x", [&](std::size_t v) { return dq[v].t1.x(); });
  add("t1_y", [&](std::size_t v) { return dq[v].t1.y(); });
  add("t1_z", [&](std::size_t v) { return dq[v].t1.z(); });
  add_vector("base_n", values.base_normals);
  add_vector("relief_", values.relief_directions);
  add("relief_residual", [&](std::size_t v) { return values.relief_residuals[v]; });
  add("relief_strength", [&](std::size_t v) { return values.relief_strengths[v]; });
  add("relief_bend", [&](std::size_t v) { return values.relief_bends[v]; });
  add("alpha", [&](std::size_t v) { return values.alphas[v]; });
  add("beta", [&](std::size_t v) { return values.betas[v]; });
  add_vector("prominent_", values.prominent_directions);
  add("prominent_curvature", [&](std::size_t v) { return values.prominent_curvatures[v]; });
  return table;
}

/// prints the resolved parameters of the chain.
void print_field_parameters(const Messages& messages, const Field_settings& settings,
                            const Prominent_field_result& result) {
  const double l = result.median_edge_length;
  std::ostringstream line;
  line.precision(6);
  line << "median edge length l = " << l;
  messages.print(line.str());
  const Differential_quantities_result& jets = result.differential_quantities;
  line.str("");
  line << "jets: degree " << jets.jet_degree << ", ";
  if (jets.neighborhood_radius > 0)
    line << "radius " << describe_length(edge_lengths(jets.neighborhood_radius / l), l);
  else
    line << jets.neighborhood_rings << " rings";
  if (result.is_fine_relief) {
    line.precision(3);
    line << " (the scale test's choice); the field's jets: radius "
         << describe_length(edge_lengths(result.adaptive_jet_radius), l) << ", chosen by the scan's noise "
         << result.estimated_noise << " l";
  } else if (result.estimated_noise >= 0) {
    line.precision(3);
    line << (result.adaptive_jet_radius > 0 ? ", chosen by the scan's noise " : "; the scan's noise ")
         << result.estimated_noise << " l";
  }
  if (result.estimated_noise >= 0 && result.noise_anisotropy > 1)
    line << " ("
         << noise_anisotropy_note(result.estimated_noise / result.noise_anisotropy, result.noise_anisotropy)
         << ")";
  messages.print(line.str());
  if (result.scale_agreement >= 0) {
    line.str("");
    line.precision(3);
    line << "scale test: the relief at that radius and at 2 rings agree at " << result.scale_agreement
         << " (threshold " << settings.scale_agreement_threshold << "): "
         << (result.is_fine_relief ? "finer than the radius, curvatures from 2-ring jets along its field"
                                   : "the radius stands");
    messages.print(line.str());
  }
  messages.print("base scale sigma_b = " + describe_length(settings.base_scale, l));
  messages.print("fit radius R = " + describe_length(settings.fit_radius, l));
  line.str("");
  line << "curvature threshold c_kappa / l = " << result.curvature_threshold << " (c_kappa "
       << settings.curvature_threshold << ")";
  messages.print(line.str());
  if (settings.literal_edge_threshold > 0) {
    line.str("");
    line << "step test: absolute residual below theta / l = " << settings.literal_edge_threshold / l
         << " (theta " << settings.literal_edge_threshold
         << ", the paper's literal test: no strength threshold)";
    messages.print(line.str());
  } else {
    line.str("");
    line << "step test: relative residual below " << result.residual_threshold;
    messages.print(line.str());
    line.str("");
    line << "  and step strength above " << result.strength_threshold << " (" << result.strength_threshold / l
         << " l";
    if (settings.strength_noise_factor > 0)
      line << ": the larger of " << describe_length(settings.strength_threshold, l) << " and "
           << settings.strength_noise_factor << " times the noise";
    line << ")";
    messages.print(line.str());
    if (result.bend_threshold > 0) {
      line.str("");
      line << "  and step bend above " << result.bend_threshold << " (" << result.bend_threshold / l
           << " l: the larger of " << describe_length(settings.bend_threshold, l) << " and "
           << settings.bend_noise_factor << " times the noise)";
      messages.print(line.str());
    }
  }
  line.str("");
  const Smooth_field_settings& smooth = settings.smooth;
  line << "field: " << name_of(representation_names, smooth.representation)
       << (smooth.representation == Field_representation::line ? " field (doubled angle)"
                                                               : " field (single angle)")
       << ", solver " << name_of(solver_names, smooth.solver) << ", ";
  if (smooth.constraint_weight > 0)
    line << "soft constraints, weight " << smooth.constraint_weight;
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

void add_field_chain_options(CLI::App& command, Field_chain_options& options) {
  command
      .add_option(
          "--rings", options.rings,
          "k-ring neighbourhood of the jet fit (default: 2 rings, or the radius the scan's noise asks "
          "for)")
      ->check(CLI::Range(1, 64));
  command
      .add_option("--radius", options.jet_radius,
                  "radius of the jet fit's neighbourhood instead of rings: a length or a multiple of l "
                  "(default: chosen from the scan's noise)")
      ->check(length_validator());
  command.add_flag("--fixed-scale", options.is_fixed_scale,
                   "jets of 2 rings whatever the noise (the scale the paper uses; off: the noise chooses)");
  command
      .add_option("--scale-agreement", options.settings.scale_agreement_threshold,
                  "where the noise chose the jets' radius: the least agreement of the relief at that radius "
                  "with the relief at 2 rings at which the radius stands (below: curvatures from 2 rings; "
                  "0: no test)")
      ->check(finite_number_in(0, unbounded))
      ->capture_default_str();
  command.add_option("--degree", options.settings.jets.degree, "degree of the fitted jet")
      ->check(CLI::Range(2, 4))
      ->capture_default_str();
  add_length_option(command, "--base-scale", options.base_scale,
                    "Gaussian scale sigma_b of the base normals: a length, or a multiple of the median edge "
                    "length (e.g. 8l)",
                    options.settings.base_scale);
  add_length_option(command, "--fit-radius", options.fit_radius,
                    "radius R of the local height image and step-edge fit: a length or a multiple of l",
                    options.settings.fit_radius);
  command
      .add_option("--curvature-threshold", options.settings.curvature_threshold,
                  "c_kappa: principal curvatures below c_kappa / l count as flat (Eq. 2, 4)")
      ->check(finite_number_in(0, unbounded))
      ->capture_default_str();
  command
      .add_option("--residual-threshold", options.settings.residual_threshold,
                  "the step-edge test passes below this relative residual, in [0, 1] (Eq. 4)")
      ->check(finite_number_in(0, 1))
      ->capture_default_str();
  add_length_option(
      command, "--strength-threshold", options.strength_threshold,
      "the step-edge test also needs a step strength (height variation of the fitted step) above "
      "this: a length or a multiple of l",
      options.settings.strength_threshold);
  command
      .add_option("--strength-noise-factor", options.settings.strength_noise_factor,
                  "... and above this many times the scan's estimated noise (0: no noise share)")
      ->check(finite_number_in(0, unbounded))
      ->capture_default_str();
  add_length_option(command, "--bend-threshold", options.bend_threshold,
                    "the step-edge test also needs the fitted step to bend (its profile's largest distance "
                    "from the line between its ends) by more than this: a length or a multiple of l",
                    options.settings.bend_threshold);
  command
      .add_option("--bend-noise-factor", options.settings.bend_noise_factor,
                  "... and by more than this many times the scan's estimated noise (0: no noise share)")
      ->check(finite_number_in(0, unbounded))
      ->capture_default_str();
  command
      .add_option("--literal-edge-threshold", options.settings.literal_edge_threshold,
                  "the paper's step test instead: absolute residual (a curvature) below theta / l with "
                  "theta this value, and no strength threshold (0: off)")
      ->check(finite_number_in(0, unbounded))
      ->capture_default_str();
  command
      .add_option("--constraint-weight", options.settings.smooth.constraint_weight,
                  "0: features keep their direction exactly; > 0: soft constraints of this weight")
      ->check(finite_number_in(0, unbounded))
      ->capture_default_str();
  command
      .add_option("--representation", options.representation,
                  "line: doubled-angle line field; vector: the paper's single-angle field")
      ->check(CLI::IsMember(representation_names))
      ->default_str(name_of(representation_names, options.settings.smooth.representation));
  command
      .add_option("--solver", options.solver,
                  "cg: multigrid-preconditioned conjugate gradient; direct: sparse LDLT factorisation")
      ->check(CLI::IsMember(solver_names))
      ->default_str(name_of(solver_names, options.settings.smooth.solver));
}

Field_settings resolve_field_settings(const Field_chain_options& options, int threads) {
  Field_settings settings = options.settings;
  if (options.rings) settings.jets.rings = *options.rings;
  if (!options.jet_radius.empty()) settings.jets.radius = parse_length(options.jet_radius);
  settings.is_scale_adaptive = !options.rings && options.jet_radius.empty() && !options.is_fixed_scale;
  if (!options.base_scale.empty()) settings.base_scale = parse_length(options.base_scale);
  if (!options.fit_radius.empty()) settings.fit_radius = parse_length(options.fit_radius);
  if (!options.strength_threshold.empty())
    settings.strength_threshold = parse_length(options.strength_threshold);
  if (!options.bend_threshold.empty()) settings.bend_threshold = parse_length(options.bend_threshold);
  if (!options.representation.empty())
    settings.smooth.representation = representation_names.at(options.representation);
  if (!options.solver.empty()) settings.smooth.solver = solver_names.at(options.solver);
  settings.threads = threads;
  return settings;
}

Field_values run_field_chain(const io::Mesh& mesh, const std::string& input, const Field_settings& settings,
                             const Messages& messages) {
  Field_values values;
  {
    Progress progress("field", messages.shows_progress());
    Field_settings with_progress = settings;
    with_progress.progress = [&progress](double fraction) { progress.update(fraction); };
    values = core::compute_prominent_field(io::to_array_mesh(mesh), with_progress);
  }
  const Prominent_field_result& result = values.result;
  if (values.prominent_directions.size() != mesh.number_of_vertices())
    throw std::runtime_error("the field has " + std::to_string(values.prominent_directions.size()) +
                             " values for " + std::to_string(mesh.number_of_vertices()) + " vertices");
  print_field_parameters(messages, settings, result);
  print_field_summary(messages, result);
  check_field_solved(input, settings, result);
  return values;
}

void check_field_solved(const std::string& input, const Field_settings& settings,
                        const Prominent_field_result& result) {
  if (result.is_solved) return;
  std::ostringstream error;
  error.precision(3);
  error << input << ": the field solve failed (relative residual " << result.field.relative_residual
        << " after " << result.field.iterations << " iterations)";
  if (settings.smooth.solver == Field_solver::conjugate_gradient) error << "; try --solver direct";
  throw std::runtime_error(error.str());
}

}  // namespace prominent::cli
