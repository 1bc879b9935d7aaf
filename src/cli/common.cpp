// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The pieces every subcommand shares (see common.h).

#include "common.h"

#include <prominent/io/mesh_report.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include <unistd.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace prominent::cli {

CLI::App* add_mesh_subcommand(CLI::App& app, const std::string& name, const std::string& description,
                              std::string& input, std::string& output, const std::string& output_help) {
  CLI::App* command = app.add_subcommand(name, description);
  command->add_option("mesh", input, "input mesh (.ply, .off, .obj, .stl)")->required();
  command->add_option("-o,--output", output, output_help)->required();
  return command;
}

std::string length_text(const Length& length) {
  std::ostringstream out;
  out << length.value << (length.is_relative ? "l" : "");
  return out.str();
}

CLI::Option* add_length_option(CLI::App& command, const std::string& name, std::string& text,
                               const std::string& help, const Length& default_length) {
  return command.add_option(name, text, help)
      ->check(length_validator())
      ->default_str(length_text(default_length));
}

void add_common_options(CLI::App& command, Common_options& options) {
  command.add_option("--threads", options.threads, "number of threads (0: all available)")
      ->check(CLI::Range(0, 4096))
      ->default_val(0);
  command.add_flag("--quiet,-q", options.is_quiet, "print nothing on stderr but errors");
}

Length parse_length(const std::string& text) {
  if (const std::optional<Length> length = prominent::parse_length(text)) return *length;
  throw Usage_error(invalid_length_message(text));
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
  if (loaded.mesh.number_of_faces() > 0 &&
      io::count_degenerate_faces(loaded.mesh) == loaded.mesh.number_of_faces())
    throw std::runtime_error(
        path + ": every face is degenerate (collinear or repeated vertices): the mesh has no area");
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

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Mesh_job::Mesh_job(const std::string& input, const std::string& output,
                   const std::vector<std::string>& extensions, const Common_options& common)
    : input(input), output(output), messages(common.is_quiet), thread_limit_(common.threads) {
  check_output_path(output, input, extensions);
}

Loaded_mesh Mesh_job::load() {
  const Stopwatch clock;
  Loaded_mesh loaded = load_mesh(input, messages);
  read_seconds_ = clock.seconds();
  return loaded;
}

void Mesh_job::print_timings(const std::vector<std::pair<std::string, double>>& stages,
                             double write_seconds) const {
  std::string line = text("timings: read ", read_seconds_, " s");
  for (const auto& [stage, seconds] : stages) line += text(", ", stage, " ", seconds, " s");
  messages.print(line + text(", write ", write_seconds, " s"));
}

void Mesh_job::note_dropped_properties(const Loaded_mesh& loaded) const {
  if (!loaded.attributes.columns.empty() || !loaded.attributes.colors.empty())
    messages.print("note: the input's own vertex properties are not carried over");
}

}  // namespace prominent::cli
