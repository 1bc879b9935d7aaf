// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `prominent info MESH [--json]`: what a mesh file holds and what is wrong with it.

#include "common.h"

#include <prominent/io/mesh_report.h>

#include <cstdio>
#include <iostream>
#include <memory>

namespace prominent::cli {

namespace {

struct Info_options {
  std::string input;
  bool is_json = false;
  Common_options common;  ///< --threads is accepted for uniformity; --quiet hides the progress; --max-memory
};

/// returns `count` as text, or "-" when the count does not apply (`is_counted` false).
std::string cell(std::size_t count, bool is_counted = true) {
  return is_counted ? std::to_string(count) : "-";
}

/// prints one row of the table: a label, the soup's count and the mesh's.
void print_row(const char* label, const std::string& soup, const std::string& mesh) {
  std::printf("  %-24s %12s %12s\n", label, soup.c_str(), mesh.c_str());
}

/// returns `box` as "[x y z] .. [x y z]".
std::string describe_box(const io::Bounding_box& box) {
  char text[160];
  std::snprintf(text, sizeof(text), "[%.6g %.6g %.6g] .. [%.6g %.6g %.6g]", box.min[0], box.min[1],
                box.min[2], box.max[0], box.max[1], box.max[2]);
  return text;
}

/// prints the report for a human.
void print_text(const io::Mesh_report& report) {
  const io::Soup_statistics& s = report.soup;
  const io::Mesh_statistics& m = report.mesh;
  std::printf("%s\n  format %s\n", report.path.c_str(), report.format.c_str());
  for (const std::string& note : report.notes) std::printf("  %s\n", note.c_str());
  print_row("", "as stored", "as a mesh");
  print_row("vertices", cell(s.points), cell(m.vertices));
  print_row("faces", cell(s.polygons), cell(m.faces));
  print_row("faces of > 3 vertices", cell(s.larger_polygons), cell(0));
  print_row("edges", cell(s.edges), cell(m.edges));
  print_row("border edges", cell(s.border_edges), cell(m.border_edges));
  print_row("boundary loops", cell(0, false), cell(m.boundary_loops));
  print_row("connected components", cell(s.connected_components), cell(m.connected_components));
  print_row("non-manifold vertices", cell(s.non_manifold_vertices), cell(m.non_manifold_vertices));
  print_row("non-manifold edges", cell(s.non_manifold_edges), cell(0));
  print_row("inconsistent edges", cell(s.inconsistent_edges), cell(0));
  print_row("degenerate faces", cell(s.degenerate_polygons), cell(m.degenerate_faces));
  print_row("duplicate faces", cell(s.duplicate_polygons), cell(m.duplicate_faces));
  print_row("isolated vertices", cell(s.isolated_points), cell(m.isolated_vertices));
  print_row("duplicate points", cell(s.duplicate_points), cell(m.duplicate_points));
  std::printf("  bounding box         %s\n", describe_box(m.bounding_box).c_str());
  std::printf("  median edge length l %.6g\n", m.median_edge_length);
  std::printf("  noise (estimated)    %.3g l (%.3g)\n", m.noise, m.noise * m.median_edge_length);
  if (m.noise_anisotropy_error > 0) {
    const std::string reading = m.is_noise_anisotropic
                                    ? "correlated along one direction (scan lines): the 2-ring fits' " +
                                          text(m.isotropic_noise) + " l times it"
                                    : "no more than relief alone reads (the 2-ring fits' reading stands)";
    std::printf("  noise anisotropy     %.3g +- %.2g: %s\n", m.noise_anisotropy, m.noise_anisotropy_error,
                reading.c_str());
  }
  const std::string jets = m.feature_jet_radius > 0 ? "jets of radius " + text(m.feature_jet_radius) + " l"
                                                    : std::string("2-ring jets");
  if (m.feature_scale > 0)
    std::printf("  feature scale        %.3g l (%.3g), with %s\n", m.feature_scale,
                m.feature_scale * m.median_edge_length, jets.c_str());
  else
    std::printf(
        "  feature scale        not measured (no sign change of the curvature within 16 l, with %s)\n",
        jets.c_str());
  if (report.read.repaired) {
    std::printf("  reading repairs it%s:\n",
                report.read.vertex_order_preserved ? "" : " (vertex order and count change)");
    for (const std::string& line : report.read.repairs) std::printf("    %s\n", line.c_str());
  } else {
    std::printf("  reading keeps it as stored%s\n",
                report.read.triangulated_polygons > 0 ? " (polygons triangulated)" : "");
  }
  if (report.full_repair.empty()) {
    std::printf("  a full repair (repair_polygon_soup + orient_polygon_soup) would change nothing\n");
  } else {
    std::printf("  a full repair (repair_polygon_soup + orient_polygon_soup) would do:\n");
    for (const std::string& line : report.full_repair) std::printf("    %s\n", line.c_str());
  }
  if (report.problems.empty()) {
    std::printf("  problems: none\n");
  } else {
    std::printf("  problems:\n");
    for (const std::string& line : report.problems) std::printf("    %s\n", line.c_str());
  }
}

}  // namespace

Command add_info_command(CLI::App& app) {
  auto options = std::make_shared<Info_options>();
  CLI::App* command = app.add_subcommand("info", "print what a mesh file holds and what is wrong with it");
  command->add_option("mesh", options->input, "input mesh (.ply, .off, .obj, .stl)")->required();
  command->add_flag("--json", options->is_json, "print the report as JSON");
  add_common_options(*command, options->common);
  return Command{command, [options] {
                   // refused before reading, as every command that reads a mesh
                   check_memory_before_reading(options->input, options->common);
                   io::Mesh_report report;
                   {
                     const Progress progress("reading and checking " + options->input,
                                             Messages(options->common.is_quiet).shows_progress());
                     report = io::compute_mesh_report(options->input);
                   }
                   if (options->is_json) {
                     std::cout << io::write_mesh_report_json(report) << '\n';
                   } else {
                     print_text(report);
                   }
                   return exit_success;
                 }};
}

}  // namespace prominent::cli
