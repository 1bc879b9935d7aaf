// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Feature curves for the CLI (see curve_lines.h).

#include "curve_lines.h"

#include "io/atomic_file.h"

#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace prominent::cli {

namespace {

/// the ridge and valley threshold by default, |k1| >= this / l, and the demarcating one, C(g_d) >= this
/// / l^2 (C has units of 1 / length^2). Their own constants, not the field's c_kappa: at the paper's
/// c_kappa = 3 (a radius of a third of an edge) hardly any ridge would be drawn (doc/method.md §6, §10).
constexpr double ridge_threshold_in_edges = 1.0, demarcating_threshold_in_edges = 0.5;
/// stroke widths in pixels, from strength 0 to the 90th percentile and above.
constexpr double thinnest_stroke = 0.75, widest_stroke = 3.0;
/// a curve point is hidden when the surface lies in front of it by more than this many pixels' worth.
constexpr double hidden_tolerance_pixels = 2.5;

/// writes `text` to `path` atomically.
void write_atomically(const std::string& path, const std::string& text) {
  io::Atomic_file file(path);
  file.write(text);
  file.commit();
}

}  // namespace

const std::map<std::string, Curve_type>& curve_type_names() {
  static const std::map<std::string, Curve_type> names{{"relief", Curve_type::relief_edge},
                                                       {"ridge", Curve_type::ridge},
                                                       {"valley", Curve_type::valley},
                                                       {"demarcating", Curve_type::demarcating}};
  return names;
}

void add_curve_line_options(CLI::App& command, Curve_line_options& options) {
  command
      .add_option("--threshold", options.threshold,
                  "curve strength threshold, 0: the type's default (relief: the field's step strength "
                  "threshold; ridge, valley: |k1| >= 1 / l; demarcating: C(g_d) >= 0.5 / l^2)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--min-segments", options.minimal_segments, "drop curves with fewer segments")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
}

Curve_lines extract_curve_lines(const io::Mesh& mesh, const Field_values& values, const std::string& type,
                                const Curve_line_options& options, const Messages& messages) {
  const Curve_type kind = curve_type_names().at(type);
  const Prominent_field_result& r = values.result;
  Curve_lines lines;
  lines.threshold = options.threshold;
  if (!(lines.threshold > 0)) {
    switch (kind) {
      case Curve_type::relief_edge:
        lines.threshold = r.strength_threshold;
        break;
      case Curve_type::ridge:
      case Curve_type::valley:
        lines.threshold = ridge_threshold_in_edges / r.median_edge_length;
        break;
      case Curve_type::demarcating:
        lines.threshold = demarcating_threshold_in_edges / (r.median_edge_length * r.median_edge_length);
        break;
    }
  }
  if ((kind == Curve_type::ridge || kind == Curve_type::demarcating) &&
      r.differential_quantities.jet_degree < 3)
    throw Usage_error(type + " curves need jets of degree 3 or more (--degree)");
  const Curves_result result =
      extract_curves(mesh, lines.polylines,
                     parameters::curve_type(kind)
                         .curve_strength_threshold(lines.threshold)
                         .minimal_curve_segments(std::size_t(options.minimal_segments))
                         .differential_quantities_map(CGAL::make_property_map(values.differential_quantities))
                         .relief_curvature_map(CGAL::make_property_map(values.relief_curvatures))
                         .relief_strength_map(CGAL::make_property_map(values.relief_strengths)));
  std::vector<double> strengths;
  for (const auto& line : lines.polylines)
    strengths.insert(strengths.end(), line.strengths.begin(), line.strengths.end());
  if (!strengths.empty()) {
    const std::size_t rank = std::size_t(0.9 * double(strengths.size() - 1));
    std::nth_element(strengths.begin(), strengths.begin() + std::ptrdiff_t(rank), strengths.end());
    lines.strong = strengths[rank] > 0 ? strengths[rank] : 1;
  }
  std::ostringstream line;
  line.precision(4);
  line << type << " curves: threshold " << lines.threshold << ", " << result.number_of_crossing_faces
       << " crossing faces, " << result.number_of_kept_segments << " kept segments, "
       << lines.polylines.size() << " polylines of at least " << options.minimal_segments << " segments";
  messages.print(line.str());
  return lines;
}

double stroke_width(const Curve_lines& lines, double strength) {
  return thinnest_stroke + (widest_stroke - thinnest_stroke) * std::clamp(strength / lines.strong, 0.0, 1.0);
}

std::vector<render::Segment> curve_segments(const Curve_lines& lines) {
  std::vector<render::Segment> segments;
  for (const auto& line : lines.polylines) {
    const std::size_t n = line.points.size();
    for (std::size_t i = 0; i + 1 < n + (line.is_closed ? 1 : 0); ++i) {
      const auto& a = line.points[i];
      const auto& b = line.points[(i + 1) % n];
      render::Segment s;
      s.a = {a.x(), a.y(), a.z()};
      s.b = {b.x(), b.y(), b.z()};
      s.color = {0, 0, 0};
      s.width_pixels = stroke_width(lines, 0.5 * (line.strengths[i] + line.strengths[(i + 1) % n]));
      segments.push_back(s);
    }
  }
  return segments;
}

std::vector<Curve_run> visible_curve_runs(const Curve_lines& lines, const render::Rendering& rendering) {
  const double tolerance = hidden_tolerance_pixels / rendering.camera.pixels_per_unit();
  std::vector<Curve_run> runs;
  Curve_run run;
  double run_strength = 0;
  const auto flush = [&] {
    if (run.points.size() >= 2) {
      run.strength = run_strength / double(run.points.size());
      runs.push_back(std::move(run));
    }
    run = Curve_run{};
    run_strength = 0;
  };
  for (const auto& line : lines.polylines) {
    const std::size_t n = line.points.size();
    for (std::size_t k = 0; k < n + (line.is_closed ? 1 : 0); ++k) {
      const auto& p = line.points[k % n];
      const std::array<double, 3> point{p.x(), p.y(), p.z()};
      if (!rendering.is_visible(point, tolerance)) {
        flush();
        continue;
      }
      run.points.push_back(rendering.camera.project(point));
      run_strength += line.strengths[k % n];
    }
    flush();
  }
  return runs;
}

std::size_t write_curves_svg(const std::string& path, const Curve_lines& lines,
                             const render::Rendering& rendering) {
  const int W = rendering.image.width, H = rendering.image.height;
  std::ostringstream svg;
  svg.precision(6);
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" viewBox=\"0 0 " << W << " " << H << "\">\n"
      << "<g fill=\"none\" stroke=\"black\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  // A visible run of points becomes one polyline, its width from its mean strength.
  const std::vector<Curve_run> runs = visible_curve_runs(lines, rendering);
  for (const Curve_run& run : runs) {
    svg << "<polyline stroke-width=\"" << stroke_width(lines, run.strength) << "\" points=\"";
    for (std::size_t i = 0; i < run.points.size(); ++i)
      svg << (i ? " " : "") << run.points[i][0] << "," << run.points[i][1];
    svg << "\"/>\n";
  }
  svg << "</g>\n</svg>\n";
  write_atomically(path, svg.str());
  return runs.size();
}

void write_curves_ply(const std::string& path, const Curve_lines& lines) {
  std::size_t vertices = 0, edges = 0;
  for (const auto& line : lines.polylines) {
    vertices += line.points.size();
    edges += line.points.size() - 1 + (line.is_closed ? 1 : 0);
  }
  std::ostringstream out(std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\ncomment prominent curves\nelement vertex " << vertices
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty float strength\nproperty int "
         "curve\n"
      << "element edge " << edges << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const auto put = [&out](auto value) { out.write(reinterpret_cast<const char*>(&value), sizeof value); };
  std::int32_t curve = 0;
  for (const auto& line : lines.polylines) {
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      put(float(line.points[i].x())), put(float(line.points[i].y())), put(float(line.points[i].z()));
      put(float(line.strengths[i])), put(curve);
    }
    ++curve;
  }
  std::int32_t first = 0;
  for (const auto& line : lines.polylines) {
    const auto n = std::int32_t(line.points.size());
    for (std::int32_t i = 0; i + 1 < n; ++i) put(first + i), put(first + i + 1);
    if (line.is_closed) put(first + n - 1), put(first);
    first += n;
  }
  write_atomically(path, out.str());
}

}  // namespace prominent::cli
