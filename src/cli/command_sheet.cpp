// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `prominent sheet --kind K MESH -o SHEET.png`: the paper's figures, one command each, as labelled panels in
// one view, cropped to the object, shaded by the raking light:
//   directions   principal / relief / prominent directions as glyphs (Fig. 4, 7)
//   enhancement  original / Fleishman / first stage / final enhancement (Fig. 9, 10)
//   bilateral    given / after the bilateral step / final (Fig. 12-14)
//   colorings    original / mean / maximal / prominent curvature colourings (Fig. 16-18)

#include "field_chain.h"
#include "figure_sheet.h"
#include "figures.h"

#include <prominent/core/enhancement.h>

#include <map>
#include <memory>

namespace prominent::cli {

namespace {

enum class Sheet_kind { directions, enhancement, bilateral, colorings };

const std::map<std::string, Sheet_kind> sheet_kind_names{{"directions", Sheet_kind::directions},
                                                         {"enhancement", Sheet_kind::enhancement},
                                                         {"bilateral", Sheet_kind::bilateral},
                                                         {"colorings", Sheet_kind::colorings}};

struct Sheet_command_options {
  std::string input;
  std::string output;
  std::string kind;
  Coloring_options coloring;
  Smoothing_options smoothing;
  View_options view;
  Sheet_options sheet;
  double glyph_spacing = 14;
  bool is_shaded = false;
  bool has_labels = true;
  Field_chain_options chain;
  Common_options common;
};

/// returns `points` with the triangles of `scene` as a scene.
render::Scene scene_of_points(const render::Scene& scene, const std::vector<Eigen::Vector3d>& points) {
  render::Scene out;
  out.triangles = scene.triangles;
  out.positions.reserve(points.size());
  for (const Eigen::Vector3d& p : points) out.positions.push_back({p.x(), p.y(), p.z()});
  return out;
}

/// returns `directions` as kernel vectors.
std::vector<io::Kernel::Vector_3> kernel_vectors(const std::vector<Eigen::Vector3d>& directions) {
  std::vector<io::Kernel::Vector_3> out;
  out.reserve(directions.size());
  for (const Eigen::Vector3d& d : directions) out.emplace_back(d.x(), d.y(), d.z());
  return out;
}

/// the directions sheet: glyphs of t1, g and s over the shaded mesh.
void directions_panels(const Sheet_command_options& options, const Loaded_mesh& loaded,
                       const render::Render_settings& settings, const Messages& messages,
                       std::vector<Sheet_panel>& panels, std::vector<std::string>& labels) {
  const Field_settings field_settings = resolve_field_settings(options.chain, options.common.threads);
  const Field_values values = run_field_chain(loaded.mesh, options.input, field_settings, messages);
  std::vector<Eigen::Vector3d> principal;
  principal.reserve(values.differential_quantities.size());
  for (const Jet_quantities& q : values.differential_quantities) principal.push_back(q.t1);
  const render::Scene scene = make_scene(loaded.mesh);
  const render::Rendering plain = render::render(scene, settings);
  messages.print(describe_rendering(plain, settings));
  const double spacing = options.glyph_spacing * options.view.supersampling;
  for (const auto& [label, directions] :
       {std::pair{"principal directions", static_cast<const std::vector<Eigen::Vector3d>*>(&principal)},
        std::pair{"relief directions", &values.relief_directions},
        std::pair{"prominent field", &values.prominent_directions}}) {
    render::Rendering rendering = plain;
    const auto glyphs = field_glyphs(rendering, loaded.mesh, kernel_vectors(*directions), spacing);
    render::draw_segments(rendering, glyphs);
    messages.print(text(label, ": ", glyphs.size(), " glyphs"));
    panels.push_back(make_panel(rendering, options.view));
    labels.push_back(label);
  }
}

/// the enhancement and bilateral sheets: the mesh and its enhancements (`prominent enhance` at its
/// defaults, or the paper's prominent bilateral filter, then each with the flow), each run on a copy of the
/// input.
void enhancement_panels(const Sheet_command_options& options, Sheet_kind kind, const Loaded_mesh& loaded,
                        const render::Render_settings& settings, const Messages& messages,
                        std::vector<Sheet_panel>& panels, std::vector<std::string>& labels) {
  const render::Scene scene = make_scene(loaded.mesh);
  const render::Rendering original = render::render(scene, settings);
  messages.print(describe_rendering(original, settings));
  panels.push_back(make_panel(original, options.view));
  labels.push_back(kind == Sheet_kind::enhancement ? "original" : "given");
  const Array_mesh input = io::to_array_mesh(loaded.mesh);
  Enhance_settings defaults;
  defaults.threads = options.common.threads;
  struct Stage {
    const char* label;
    Enhance_settings settings;
  };
  std::vector<Stage> stages;
  if (kind == Sheet_kind::enhancement) {
    Enhance_settings fleishman = defaults;  // the baseline filter as published: no field term, no inflation
    fleishman.filter_kind = Bilateral_filter_kind::fleishman;
    fleishman.inflation_factor = 0;
    fleishman.flow_iterations = 0;
    stages.push_back({"fleishman", fleishman});
  }
  // the enhancement sheet: `prominent enhance` at its defaults (step 1 only), then with the flow; the
  // bilateral sheet: the paper's two steps (Fig. 12-14), its prominent bilateral filter, then the flow
  Enhance_settings first = defaults;
  if (kind == Sheet_kind::bilateral) first.filter_kind = Bilateral_filter_kind::prominent;
  first.flow_iterations = 0;
  Enhance_settings final = first;
  final.flow_iterations = default_flow_iterations;
  stages.push_back({kind == Sheet_kind::enhancement ? "defaults" : "after bilateral", first});
  stages.push_back({kind == Sheet_kind::enhancement ? "with the flow" : "final", final});
  for (const Stage& stage : stages) {
    Array_mesh mesh = input;
    const Stopwatch clock;
    const Enhancement_result result = core::enhance_relief(mesh, stage.settings);
    messages.print(text(stage.label, ": ", result.bilateral.iterations, " filter iterations, ",
                        result.flow.iterations, " flow iterations, largest move ", result.largest_move, " (",
                        result.largest_move / result.median_edge_length, " l), in ", clock.seconds(), " s"));
    panels.push_back(make_panel(render::render(scene_of_points(scene, mesh.points), settings), options.view));
    labels.push_back(stage.label);
  }
}

/// the colorings sheet, as `prominent compare` makes it.
void coloring_panels(const Sheet_command_options& options, const Loaded_mesh& loaded,
                     const render::Render_settings& settings, const Messages& messages,
                     std::vector<Sheet_panel>& panels, std::vector<std::string>& labels) {
  const Field_settings field_settings = resolve_field_settings(options.chain, options.common.threads);
  const Field_values values = run_field_chain(loaded.mesh, options.input, field_settings, messages);
  render::Scene scene = make_scene(loaded.mesh);
  const render::Rendering original = render::render(scene, settings);
  messages.print(describe_rendering(original, settings));
  panels.push_back(make_panel(original, options.view));
  labels.push_back("original");
  render::Render_settings colored = settings;
  if (!options.is_shaded) colored.lighting = render::Lighting::none;
  for (const auto& [name, kind] :
       {std::pair{"mean", Curvature_scalar::mean}, std::pair{"maximal", Curvature_scalar::maximal},
        std::pair{"prominent", Curvature_scalar::prominent}}) {
    const std::vector<double> scalars =
        coloring_scalars(loaded.mesh, values, kind, options.smoothing, options.common.threads, messages);
    scene.colors = map_colors(
        scalars, make_mapping(scalars, options.coloring, std::string(name) + " curvature", messages));
    panels.push_back(make_panel(render::render(scene, colored), options.view));
    labels.push_back(std::string(name) + (kind == Curvature_scalar::prominent ? "" : " curvature"));
  }
}

/// runs the subcommand.
void run_sheet(const Sheet_command_options& options) {
  // the kinds' peaks differ (those of field or enhance, and more): one memory figure per kind
  Common_options common = options.common;
  common.command = "sheet --kind " + options.kind;
  Mesh_job job(options.input, options.output, {".png"}, common);
  const Messages& messages = job.messages;
  const Sheet_kind kind = sheet_kind_names.at(options.kind);
  Loaded_mesh loaded = job.load();
  if (loaded.mesh.number_of_faces() == 0) throw std::runtime_error(options.input + ": the mesh has no faces");
  render::Render_settings settings =
      resolve_render_settings(options.view, loaded.mesh, options.common.threads);
  settings.has_scale_bar = false;  // one bar on the sheet
  std::vector<Sheet_panel> panels;
  std::vector<std::string> labels;
  const Stopwatch clock;
  switch (kind) {
    case Sheet_kind::directions:
      directions_panels(options, loaded, settings, messages, panels, labels);
      break;
    case Sheet_kind::enhancement:
    case Sheet_kind::bilateral:
      enhancement_panels(options, kind, loaded, settings, messages, panels, labels);
      break;
    case Sheet_kind::colorings:
      coloring_panels(options, loaded, settings, messages, panels, labels);
      break;
  }
  if (!options.has_labels) labels.assign(labels.size(), "");
  messages.print(text("sheet ", options.kind, ": ", panels.size(), " panels in ", clock.seconds(), " s"));
  write_sheet(options.output, panels, labels, options.sheet, options.view, messages);
}

}  // namespace

Command add_sheet_command(CLI::App& app) {
  return add_mesh_command<Sheet_command_options>(
      app, "sheet",
      "one PNG figure of the paper: directions, enhancement, bilateral or colorings, panels side by side",
      "output .png", run_sheet, [](CLI::App& command, Sheet_command_options& options) {
        command
            .add_option("--kind", options.kind,
                        "directions: principal / relief / prominent directions (Fig. 4, 7); enhancement: "
                        "original / Fleishman / first stage / final (Fig. 9, 10); bilateral: given / after "
                        "the bilateral step / final (Fig. 12-14); colorings: original / mean / maximal / "
                        "prominent (Fig. 16-18)")
            ->required()
            ->check(CLI::IsMember(sheet_kind_names));
        add_coloring_options(command, options.coloring);
        add_smoothing_options(command, options.smoothing);
        add_view_options(command, options.view, "800x800");
        add_sheet_options(command, options.sheet);
        command
            .add_option("--glyph-spacing", options.glyph_spacing, "directions: pixels between field glyphs")
            ->check(CLI::Range(3.0, 1000.0))
            ->capture_default_str();
        command.add_flag("--shaded", options.is_shaded, "colorings: multiply the colourings by the lighting");
        command.add_flag("!--no-labels", options.has_labels, "no label row above the panels");
        add_field_chain_options(command, options.chain);
        add_common_options(command, options.common);
      });
}

}  // namespace prominent::cli
