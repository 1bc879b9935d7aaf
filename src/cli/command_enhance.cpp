// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `prominent enhance MESH -o OUT.{ply,off,obj,stl}`: relief enhancement (paper §4, doc/method.md §8): step 1
// filters the scan (by default the guided normal filter steered by the prominent field; the paper's
// prominent bilateral filter with --filter prominent), step 2, when --steps asks for it, is the
// inverse-curvature flow with its stopping rule. The output keeps the vertex order and the faces of the mesh
// read.

#include "field_chain.h"

#include <prominent/core/enhancement.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

namespace prominent::cli {

namespace {

/// returns `iterations` as an option's text: "auto" for `automatic_iterations`.
std::string iterations_text(int iterations) {
  return iterations == automatic_iterations ? std::string("auto") : std::to_string(iterations);
}

/// returns `value` as an option's text: "auto" for 0 (automatic), as `parse_automatic_or_number` reads it.
std::string automatic_or_number_text(double value) {
  return value > 0 ? text(value) : std::string("auto");
}

struct Enhance_options {
  std::string input;
  std::string output;
  Field_chain_options field;
  Enhance_settings settings;  ///< the library's defaults; lengths and names set from the text
  std::string filter_scale, flow_step, flow_step_cap, height_range_radius, normal_scale;
  std::string flow_iterations = std::to_string(default_flow_iterations);  ///< when --steps asks for it
  std::string tangential_iterations = iterations_text(settings.tangential_iterations);
  std::string bilateral_iterations = iterations_text(settings.bilateral_iterations);
  std::string normal_iterations = iterations_text(settings.normal_iterations);
  std::string normal_range = automatic_or_number_text(settings.normal_range_sigma);  ///< --normal-range
  std::string normal_range_factor = automatic_or_number_text(settings.normal_range_factor);
  std::string steps = "bilateral";  ///< the flow is off by default (`Enhance_settings::flow_iterations`)
  std::string filter;               ///< a key of `filter_names`
  std::string filter_neighborhood;  ///< a key of `neighborhood_names`
  Common_options common;
};

const std::map<std::string, Bilateral_filter_kind> filter_names{
    {"prominent", Bilateral_filter_kind::prominent},
    {"fleishman", Bilateral_filter_kind::fleishman},
    {"normals", Bilateral_filter_kind::normals}};
const std::map<std::string, Filter_neighborhood> neighborhood_names{{"ball", Filter_neighborhood::ball},
                                                                    {"ring", Filter_neighborhood::one_ring}};

const std::map<Flow_stop_reason, std::string> stop_reason_texts{
    {Flow_stop_reason::not_run, "not run"},
    {Flow_stop_reason::all_frozen, "every vertex frozen at its height bound"},
    {Flow_stop_reason::negligible_steps, "negligible steps"},
    {Flow_stop_reason::iteration_limit, "iteration limit"}};

/// returns the iteration count of `option` from "auto" or an integer from 0 to `maximum`; throws
/// `Usage_error`.
int parse_iterations(const std::string& text, const std::string& option,
                     int maximum = std::numeric_limits<int>::max()) {
  if (text == "auto") return automatic_iterations;
  int value = -1;
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(text.data(), last, value);
  if (text.empty() || error != std::errc() || end != last || value < 0)
    throw Usage_error("invalid " + option + " '" + text + "': expected auto or a non-negative integer");
  if (value > maximum)
    throw Usage_error("invalid " + option + " '" + text + "': at most " + std::to_string(maximum));
  return value;
}

/// returns the number `given` for `option` ("auto": 0), which must lie in [low, high]; throws `Usage_error`.
double parse_automatic_or_number(const std::string& given, const std::string& option, double low,
                                 double high) {
  if (given == "auto") return 0;
  char* end = nullptr;
  const double value = std::strtod(given.c_str(), &end);
  if (given.empty() || end != given.c_str() + given.size() || !(value >= low && value <= high))
    throw Usage_error("invalid " + option + " '" + given + "': expected auto or a number from " + text(low) +
                      " to " + text(high));
  return value;
}

/// returns which steps "bilateral,flow" (any non-empty subset, any order) asks for; throws `Usage_error`.
std::pair<bool, bool> parse_steps(const std::string& text) {
  bool bilateral = false, flow = false;
  std::stringstream list(text);
  std::string step;
  while (std::getline(list, step, ',')) {
    if (step.empty()) continue;
    if (step == "bilateral")
      bilateral = true;
    else if (step == "flow")
      flow = true;
    else
      throw Usage_error("invalid --steps '" + text + "': expected a comma-separated list of bilateral, flow");
  }
  if (!bilateral && !flow) throw Usage_error("invalid --steps '" + text + "': no step given");
  return {bilateral, flow};
}

/// prints the resolved parameters of the enhancement.
void print_parameters(const Messages& messages, const Enhance_settings& settings, double l,
                      const Enhancement_result& result) {
  std::ostringstream line;
  line.precision(6);
  line << "median edge length l = " << l;
  messages.print(line.str());
  if (settings.outlier_threshold > 0 && settings.bilateral_iterations != 0)
    messages.print(text("step 0: outliers: ", result.number_of_outliers, " vertices more than ",
                        settings.outlier_threshold,
                        result.scan.noise < Noise_adapted_scales::quiet_noise
                            ? text(" x ", quiet_outlier_noise, " l (the noise is below ",
                                   Noise_adapted_scales::quiet_noise, " l)")
                            : std::string(" x the estimated noise"),
                        " off the quadric through their 2-ring moved onto it"));
  if (result.tangential_iterations > 0)
    messages.print(text("step 0: tangential relaxation, ", result.tangential_iterations, " iteration",
                        result.tangential_iterations == 1 ? "" : "s",
                        settings.tangential_iterations == automatic_iterations ? " (auto)" : "",
                        ", each vertex moved ", tangential_step,
                        " of the way to its 1-ring's centroid in its tangent plane"));
  const bool is_automatic = settings.bilateral_iterations == automatic_iterations;
  const int bilateral_iterations = is_automatic ? result.bilateral.iterations : settings.bilateral_iterations;
  const bool is_normal_filter = settings.filter_kind == Bilateral_filter_kind::normals;
  if (is_normal_filter && settings.bilateral_iterations != 0 &&
      settings.normal_iterations == automatic_iterations &&
      result.scan.noise < Noise_adapted_scales::quiet_noise) {
    messages.print(text("step 1: normal filter skipped (auto: the estimated noise, ", result.scan.noise,
                        " l, is below ", Noise_adapted_scales::quiet_noise,
                        " l; --normal-iterations N filters anyway)"));
  } else if (is_normal_filter && settings.bilateral_iterations != 0) {
    line.str("");
    line << "step 1: guided normal filter, sigma_s = " << describe_length(settings.normal_scale, l)
         << ", sigma_r = "
         << (settings.normal_range_sigma > 0 ? text(settings.normal_range_sigma)
             : settings.normal_range_factor > 0
                 ? text("auto (", settings.normal_range_factor,
                        " x the typical difference of neighbouring guidance normals)")
                 : std::string("auto (a multiple of the typical difference of neighbouring guidance normals, "
                               "from the feature scale)"))
         << ", ";
    if (settings.normal_iterations == automatic_iterations)
      line << "iterations until the fitted surface is " << settings.normal_discrepancy
           << " x the estimated noise from the input (at most " << automatic_normal_iteration_limit << ")";
    else
      line << settings.normal_iterations << " iterations";
    if (settings.normal_along_factor > 1)
      line << ", " << settings.normal_along_factor << " times wider along the features";
    line << "; " << settings.vertex_iterations << " vertex iterations";
    if (settings.plane_flatness > 0)
      line << "; then planar regions onto their plane where the input departs from it by under "
           << settings.plane_flatness << " x the estimated noise";
    messages.print(line.str());
  } else if (bilateral_iterations > 0) {
    line.str("");
    line << "step 1: " << name_of(filter_names, settings.filter_kind)
         << " bilateral filter, sigma_c = " << describe_length(settings.filter_scale, l) << ", "
         << bilateral_iterations << " iterations" << (is_automatic ? " (auto)" : "") << ", over "
         << (settings.filter_neighborhood == Filter_neighborhood::one_ring ? "each vertex's 1-ring"
                                                                           : "a ball of 2 sigma_c");
    if (settings.inflation_factor > 0)
      line << ", each followed by an inflating pass (mu = " << settings.inflation_factor << ")";
    messages.print(line.str());
  } else if (is_automatic && settings.bilateral_iterations != 0) {
    messages.print(text("step 1: bilateral filter skipped (auto: the estimated noise, ", result.scan.noise,
                        " l, is below ", Noise_adapted_scales::quiet_noise,
                        " l; --bilateral-iterations N filters anyway)"));
  } else
    messages.print("step 1: bilateral filter skipped");
  if (settings.flow_iterations != 0) {
    line.str("");
    line << "step 2: inverse-curvature flow, tau = " << settings.flow_step.resolve(l) * l << " ("
         << settings.flow_step.resolve(l) / l << " l^2), step cap "
         << describe_length(settings.flow_step_cap, l) << ", height ranges within "
         << describe_length(settings.height_range_radius, l) << ", ";
    if (settings.flow_iterations == automatic_iterations)
      line << "iterations until the stopping rule (at most " << automatic_flow_iteration_limit << ")";
    else
      line << "at most " << settings.flow_iterations << " iterations";
    messages.print(line.str());
  } else {
    messages.print("step 2: flow off (--steps bilateral,flow runs it, on a relief known to be eroded)");
  }
}

/// prints what the steps did.
void print_summary(const Messages& messages, const Enhancement_result& result) {
  const double l = result.median_edge_length;
  const Bilateral_filter_result& bilateral = result.bilateral;
  if (result.scan.number_of_samples > 0)
    messages.print(
        text("noise (estimated from ", result.scan.number_of_samples, " vertices): ", result.scan.noise,
             " l (", result.scan.noise * l, ")",
             result.scan.is_noise_anisotropic
                 ? ": " + noise_anisotropy_note(result.scan.isotropic_noise, result.scan.noise_anisotropy)
                 : std::string()));
  if (result.scan.number_of_feature_samples > 0 || result.scan.feature_scale > 0)
    messages.print(result.scan.feature_scale > 0
                       ? text("feature scale (estimated): ", result.scan.feature_scale, " l (",
                              result.scan.feature_scale * l, ")")
                       : std::string("feature scale: not measured (no sign change of the curvature across "
                                     "the features)"));
  if (result.normal_discrepancy > 0)
    messages.print(text(
        "normal filter: ", bilateral.iterations, " iterations, the fitted surface ",
        result.normal_discrepancy, " l from the input (RMS along the normals, winsorised), largest move ",
        bilateral.largest_move / l, " l, ", bilateral.number_of_held_back, " vertices held back; sigma_r ",
        bilateral.first_range_sigma,
        bilateral.last_range_sigma != bilateral.first_range_sigma ? text(" to ", bilateral.last_range_sigma)
                                                                  : std::string(),
        bilateral.range_factor > 0 ? text(" (", bilateral.range_factor, " x the typical difference)")
                                   : std::string()));
  else if (bilateral.iterations > 0)
    messages.print(text("bilateral: ", bilateral.iterations, " iterations, ", bilateral.mean_neighbors,
                        " neighbours per vertex, largest move ", bilateral.largest_move / l, " l, ",
                        bilateral.number_of_held_back, " vertices held back"));
  if (result.number_of_planes > 0 || result.number_of_curved_regions > 0)
    messages.print(
        text("planar regions: ", result.number_of_planes, " put onto their plane (",
             result.number_of_plane_vertices, " vertices moved), ", result.number_of_curved_regions,
             " found curved by the input and left",
             result.number_of_plane_folds > 0
                 ? text("; ", result.number_of_plane_folds, " faces folded over in them unfolded in ",
                        "their plane, ", result.number_of_plane_folds_left, " left")
                 : std::string()));
  const Curvature_flow_result& flow = result.flow;
  if (flow.stop_reason != Flow_stop_reason::not_run)
    messages.print(text("flow: ", flow.iterations,
                        " iterations (stopped: ", stop_reason_texts.at(flow.stop_reason), "), frozen ",
                        percent(flow.number_of_frozen, flow.number_of_free),
                        " of the free vertices, largest step ", flow.largest_step / l, " l, largest move ",
                        flow.largest_move / l, " l, ", flow.number_of_held_back, " vertices held back"));
  messages.print(text(
      "safety check: ", result.number_of_held_back,
      " vertices held back (a move would have folded faces or made faces intersect, more than it undid)"));
  messages.print(
      text("largest move of a vertex: ", result.largest_move / l, " l (", result.largest_move, ")"));
}

/// runs the subcommand.
void run_enhance(const Enhance_options& options) {
  Mesh_job job(options.input, options.output, {".ply", ".glb", ".off", ".obj", ".stl"}, options.common);
  const Messages& messages = job.messages;
  Enhance_settings settings = options.settings;
  settings.field = resolve_field_settings(options.field, options.common.threads);
  settings.field.is_scale_adaptive =
      false;  // the enhancement's field keeps the fixed scale (Enhance_settings)
  if (!options.filter_scale.empty()) settings.filter_scale = parse_length(options.filter_scale);
  if (!options.flow_step.empty()) settings.flow_step = parse_length(options.flow_step);
  if (!options.flow_step_cap.empty()) settings.flow_step_cap = parse_length(options.flow_step_cap);
  if (!options.height_range_radius.empty())
    settings.height_range_radius = parse_length(options.height_range_radius);
  if (!options.filter.empty()) settings.filter_kind = filter_names.at(options.filter);
  if (!options.filter_neighborhood.empty())
    settings.filter_neighborhood = neighborhood_names.at(options.filter_neighborhood);
  if (!options.normal_scale.empty()) settings.normal_scale = parse_length(options.normal_scale);
  settings.flow_iterations = parse_iterations(options.flow_iterations, "--flow-iterations");
  settings.normal_iterations = parse_iterations(options.normal_iterations, "--normal-iterations");
  settings.normal_range_sigma = parse_automatic_or_number(options.normal_range, "--normal-range", 0.01, 2);
  settings.normal_range_factor =
      parse_automatic_or_number(options.normal_range_factor, "--normal-range-factor", 0.5, 20);
  settings.bilateral_iterations =
      parse_iterations(options.bilateral_iterations, "--bilateral-iterations", 1000);
  settings.tangential_iterations =
      parse_iterations(options.tangential_iterations, "--tangential-iterations", 1000);
  const auto [has_bilateral, has_flow] = parse_steps(options.steps);
  if (!has_bilateral) settings.bilateral_iterations = 0;
  if (!has_flow) settings.flow_iterations = 0;
  settings.threads = options.common.threads;

  Loaded_mesh loaded = job.load();
  if (loaded.mesh.number_of_faces() == 0) throw std::runtime_error(options.input + ": the mesh has no faces");

  Enhancement_result result;
  const Stopwatch clock;
  {
    const Progress progress("enhancing", messages.shows_progress());
    Array_mesh mesh = io::to_array_mesh(loaded.mesh);
    result = core::enhance_relief(mesh, settings);
    io::set_points(loaded.mesh, mesh.points);
  }
  const double seconds = clock.seconds();
  if (!(result.median_edge_length > 0))
    throw std::runtime_error(options.input + ": the median edge length is zero");

  print_parameters(messages, settings, result.median_edge_length, result);
  if (result.is_field_computed) {
    messages.print("field (computed once on a copy pre-smoothed by " +
                   std::to_string(settings.pre_smoothing_iterations) +
                   " iterations of the filter without its field term):");
    print_field_parameters(messages, settings.field, result.field);
    print_field_summary(messages, result.field);
    check_field_solved(options.input, settings.field, result.field);
  }
  print_summary(messages, result);

  const Stopwatch write_clock;
  io::write_mesh(options.output, loaded.mesh, {}, io::Write_options{options.input});
  job.print_timings({{"field", result.field_seconds},
                     {"bilateral", result.bilateral_seconds},
                     {"flow", result.flow_seconds}},
                    write_clock.seconds());
  job.note_dropped_properties(loaded);
  messages.print(
      text("enhance: ", result.number_of_vertices, " vertices in ", seconds, " s; wrote ", options.output));
}

}  // namespace

Command add_enhance_command(CLI::App& app) {
  return add_mesh_command<Enhance_options>(
      app, "enhance",
      "enhance a relief: the face normals filtered along the prominent field and the surface fitted to them "
      "(or the prominent bilateral filter), then, if asked, the inverse-curvature flow (mesh output)",
      "output mesh (.ply, .glb, .off, .obj, .stl), same vertices and faces", run_enhance,
      [](CLI::App& command, Enhance_options& options) {
        Enhance_settings& settings = options.settings;
        add_length_option(command, "--sigma-c", options.filter_scale,
                          "spatial scale sigma_c of the bilateral filter: a length or a multiple of l",
                          settings.filter_scale);
        command
            .add_option("--bilateral-iterations", options.bilateral_iterations,
                        "iterations of the bilateral filter, or auto: " +
                            std::to_string(automatic_bilateral_iterations) +
                            ", none on a scan whose estimated noise is below 0.05 l")
            ->capture_default_str();
        add_number_option(
            command, "--inflation", settings.inflation_factor,
            "mu of the inflating pass after each filter iteration (Taubin's lambda|mu; 0: the paper's "
            "filter, which sinks plateaus and ridges a little at every iteration)",
            0.0, 2.0);
        command
            .add_option("--flow-iterations", options.flow_iterations,
                        "iteration limit of the flow, or auto: until every vertex is frozen or the steps "
                        "are negligible")
            ->capture_default_str();
        command
            .add_option(
                "--steps", options.steps,
                "the steps to run: bilateral (step 1, whichever --filter), flow (the inverse-curvature "
                "flow, for a relief known to be eroded: the scan cannot tell an eroded step from a "
                "rounded one) or both")
            ->capture_default_str();
        command
            .add_option(
                "--filter", options.filter,
                "prominent: the field-guided filter (Eq. 7-8); fleishman: the same without the field term; "
                "normals: the face normals filtered (guided bilateral normal filter), then the vertices "
                "fitted to them")
            ->check(CLI::IsMember(filter_names))
            ->default_str(name_of(filter_names, settings.filter_kind));
        command
            .add_option("--filter-neighborhood", options.filter_neighborhood,
                        "the vertices the bilateral filter averages over: ball (those reached within 2 "
                        "sigma_c) or ring (the 1-ring, the paper's N(p))")
            ->check(CLI::IsMember(neighborhood_names))
            ->default_str(name_of(neighborhood_names, settings.filter_neighborhood));
        command
            .add_option("--normal-iterations", options.normal_iterations,
                        "with --filter normals: iterations of the face-normal filter, or auto: until the "
                        "fitted surface lies --normal-discrepancy times the estimated noise from the input")
            ->capture_default_str();
        command
            .add_option("--tangential-iterations", options.tangential_iterations,
                        "iterations of a tangential relaxation before step 1 (each vertex moved half-way "
                        "to its 1-ring's centroid in its tangent plane: unfolds faces folded by noise), or "
                        "auto: " +
                            std::to_string(automatic_tangential_iterations) +
                            ", none on a scan whose estimated noise is below 0.05 l")
            ->capture_default_str();
        add_number_option(command, "--outlier-threshold", settings.outlier_threshold,
                          "before step 1, on a scan with measurable noise: a vertex this many estimated "
                          "noise deviations off the quadric through its 2-ring (itself left out), which "
                          "the quadric fits, is an outlier moved onto it; 0: none",
                          0.0, 1000.0);
        add_number_option(command, "--plane-flatness", settings.plane_flatness,
                          "with --filter normals: regions of the filtered surface within 8 degrees of a "
                          "plane, whose input departs from it by less than this many estimated noise "
                          "deviations, are put onto it; 0: none",
                          0.0, 100.0);
        command.add_flag("--flow-on-features", settings.is_flow_on_features_only,
                         "the flow moves only the vertices the field finds on a feature (beta > 1/2)");
        add_number_option(
            command, "--normal-discrepancy", settings.normal_discrepancy,
            "with --normal-iterations auto: where the filter stops, in noise standard deviations", 0.1, 10.0);
        add_number_option(command, "--vertex-iterations", settings.vertex_iterations,
                          "with --filter normals: iterations of the vertex update", 0, 1000);
        add_length_option(command, "--normal-scale", options.normal_scale,
                          "with --filter normals: sigma of the spatial Gaussian over face centroids",
                          settings.normal_scale);
        command
            .add_option("--normal-range", options.normal_range,
                        "with --filter normals: sigma of the range Gaussian of normal differences (0.01 to "
                        "2), or auto: each iteration --normal-range-factor times how much the guidance "
                        "normals of neighbouring faces typically differ")
            ->capture_default_str();
        command
            .add_option("--normal-range-factor", options.normal_range_factor,
                        "with --normal-range auto: the multiple of the typical difference (0.5 to 20), or "
                        "auto: from the scan's feature scale, 2 for features narrower than 1.75 l to 4 for "
                        "features wider than 3 l or when the feature scale is not measured")
            ->capture_default_str();
        add_number_option(command, "--normal-along", settings.normal_along_factor,
                          "with --filter normals: how much wider the spatial Gaussian is along the feature "
                          "curves (1: isotropic, no field needed)",
                          1.0, 10.0);
        add_number_option(
            command, "--pre-smoothing", settings.pre_smoothing_iterations,
            "iterations of the filter without its field term on the copy the field is computed on", 0, 100);
        add_length_option(command, "--flow-step", options.flow_step,
                          "tau of the flow as a length per unit curvature times l: 0.05l is tau = 0.05 l^2",
                          settings.flow_step);
        add_length_option(command, "--flow-cap", options.flow_step_cap,
                          "largest move of one flow iteration: a length or a multiple of l",
                          settings.flow_step_cap);
        add_length_option(command, "--height-radius", options.height_range_radius,
                          "radius of the neighbourhood whose heights bound each vertex in the flow",
                          settings.height_range_radius);
        add_field_chain_options(command, options.field);
        add_common_options(command, options.common);
      });
}

}  // namespace prominent::cli
