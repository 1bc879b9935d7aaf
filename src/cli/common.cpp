// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The pieces every subcommand shares (see common.h).

#include "common.h"

#include <prominent/io/mesh_report.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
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
  options.command = command.get_name();
  command.add_option("--threads", options.threads, "number of threads (0: all available)")
      ->check(CLI::Range(0, 4096))
      ->default_val(0);
  command.add_flag("--quiet,-q", options.is_quiet, "print nothing on stderr but errors");
  command
      .add_option("--max-memory", options.max_memory,
                  "refuse to start when the run is estimated to need more memory than SIZE (e.g. 8G; "
                  "default: what is available now, MemAvailable or the cgroup limit; 0: no check)")
      ->type_name("SIZE")
      ->check(memory_size_validator());
}

CLI::Validator memory_size_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          parse_memory_size(text);
          return {};
        } catch (const Usage_error& error) {
          return error.what();
        }
      },
      "SIZE", "memory size");
}

std::uint64_t parse_memory_size(const std::string& text) {
  double value = 0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, error] = std::from_chars(first, last, value);
  std::string unit(end, last);
  std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return std::toupper(c); });
  if (unit.size() > 1 && unit.back() == 'B') unit.pop_back();
  if (unit.size() > 1 && unit.back() == 'I') unit.pop_back();
  const std::string units = "KMGT";
  const std::size_t unit_index = unit.size() == 1 ? units.find(unit) : std::string::npos;
  const bool is_unit_valid = unit.empty() || unit_index != std::string::npos;
  const double power = unit.empty() ? 0 : double(unit_index + 1);
  constexpr double largest = double(1ull << 62);  // 4 EiB
  const double bytes = is_unit_valid ? value * std::pow(1024., power) : 0;
  if (error != std::errc() || end == first || !is_unit_valid || !std::isfinite(value) || value < 0 ||
      bytes > largest)
    throw Usage_error("invalid memory size '" + text +
                      "': expected bytes or a number with K, M, G or T, such as 8G");
  return static_cast<std::uint64_t>(bytes);
}

std::string memory_text(double bytes) {
  const char* units[] = {"B", "KB", "MB", "GB", "TB"};
  int unit = 0;
  while (bytes >= 1024 && unit < 4) {
    bytes /= 1024;
    ++unit;
  }
  return text(bytes, " ", units[unit]);
}

namespace {

/// returns the value (in bytes) of the line `key` of a /proc/meminfo-like file giving kB, or 0.
std::uint64_t read_meminfo_bytes(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string name;
  std::uint64_t value = 0;
  while (in >> name >> value) {
    if (name == key) return value * 1024;
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0;
}

/// returns the number in the file at `path` ("max" or anything unreadable: 0).
std::uint64_t read_number(const std::string& path) {
  std::ifstream in(path);
  std::uint64_t value = 0;
  return in >> value ? value : 0;
}

/// returns the value of `key` in a cgroup memory.stat file, in bytes, or 0.
std::uint64_t read_stat(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string name;
  std::uint64_t value = 0;
  while (in >> name >> value)
    if (name == key) return value;
  return 0;
}

/// returns what the cgroup's memory limit leaves this process's cgroup, or 0 if there is no limit.
std::uint64_t cgroup_memory_left() {
  // cgroup v2 (the unified hierarchy, as seen from inside the process's namespace), then v1
  struct Files {
    const char *limit, *usage, *stat, *inactive;
  };
  const Files versions[] = {
      {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current", "/sys/fs/cgroup/memory.stat",
       "inactive_file"},
      {"/sys/fs/cgroup/memory/memory.limit_in_bytes", "/sys/fs/cgroup/memory/memory.usage_in_bytes",
       "/sys/fs/cgroup/memory/memory.stat", "total_inactive_file"}};
  constexpr std::uint64_t unlimited = 1ull << 60;  // v1 writes "no limit" as a huge page-aligned number
  for (const Files& files : versions) {
    const std::uint64_t limit = read_number(files.limit);
    if (limit == 0 || limit >= unlimited) continue;
    const std::uint64_t usage = read_number(files.usage);
    const std::uint64_t reclaimable = std::min(usage, read_stat(files.stat, files.inactive));
    const std::uint64_t used = usage - reclaimable;
    return limit > used ? limit - used : 1;
  }
  return 0;
}

/// returns the resident memory of this process in bytes, or 0.
std::uint64_t resident_memory() {
  std::ifstream in("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  if (!(in >> size >> resident)) return 0;
  return resident * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

/// Peak memory of a command at default options: `fixed` + `per_vertex` bytes times the vertex count,
/// fitted to the peak RSS (GNU time) at 1M and 4M vertices, benchmark/RESULTS.md "Memory" (issue 16),
/// checked at 10M for most. A sheet's peak depends on its kind (those of field, or of three enhancements);
/// plate's holds for a raster of a few megapixels or less (its size follows the object's, at the plate's
/// scale and dpi).
struct Memory_figure {
  const char* command;
  double fixed, per_vertex;
};
constexpr Memory_figure memory_figures[] = {
    {"curvature", 46e6, 515},
    {"field", 60e6, 1350},
    {"color", 60e6, 1360},
    {"curves", 60e6, 1360},
    {"compare", 60e6, 1360},
    {"enhance", 60e6, 1480},
    {"render", 10e6, 276},
    {"view", 60e6, 1500},
    {"info", 10e6, 950},
    {"plate", 105e6, 1370},
    {"sheet --kind directions", 120e6, 1320},
    {"sheet --kind colorings", 120e6, 1320},
    {"sheet --kind bilateral", 110e6, 1640},
    {"sheet --kind enhancement", 20e6, 1715},
};
/// the estimate is raised by this fraction: peak RSS varies from run to run and with the mesh
constexpr double memory_margin = 0.1;

}  // namespace

Memory_limit available_memory() {
  Memory_limit limit;
  const std::uint64_t available = read_meminfo_bytes("/proc/meminfo", "MemAvailable:");
  const std::uint64_t cgroup = cgroup_memory_left();
  if (available == 0 && cgroup == 0) return limit;
  const bool is_cgroup = cgroup != 0 && (available == 0 || cgroup < available);
  limit.bytes = (is_cgroup ? cgroup : available) + resident_memory();
  limit.source = is_cgroup ? "the cgroup's memory limit" : "MemAvailable";
  return limit;
}

double estimate_memory(const std::string& command, std::size_t vertices, double extra_per_vertex) {
  for (const Memory_figure& figure : memory_figures)
    if (command == figure.command)
      return (1 + memory_margin) *
             (figure.fixed + (figure.per_vertex + extra_per_vertex) * static_cast<double>(vertices));
  return 0;
}

std::size_t largest_fitting_mesh(const std::string& command, double bytes, double extra_per_vertex) {
  for (const Memory_figure& figure : memory_figures)
    if (command == figure.command)
      return static_cast<std::size_t>(std::max(
          0., (bytes / (1 + memory_margin) - figure.fixed) / (figure.per_vertex + extra_per_vertex)));
  return std::numeric_limits<std::size_t>::max();
}

void check_memory(const std::string& input, const std::string& command, std::size_t vertices,
                  const Memory_limit& limit) {
  const double needed = estimate_memory(command, vertices);
  if (limit.bytes == 0 || needed <= static_cast<double>(limit.bytes)) return;
  throw std::runtime_error(
      memory_refusal(input, "`prominent " + command + "` on " + std::to_string(vertices) + " vertices needs",
                     needed, limit, largest_fitting_mesh(command, double(limit.bytes))));
}

std::string memory_refusal(const std::string& input, const std::string& what_needs, double needed,
                           const Memory_limit& limit, std::size_t fitting) {
  // below the command's fixed need no decimation helps
  const std::string decimation =
      fitting > 0 ? "decimate the mesh to at most " + std::to_string(fitting) + " vertices, " : "";
  return input + ": not started: " + what_needs + " about " + memory_text(needed) +
         " of memory, but the limit is " + memory_text(double(limit.bytes)) + " (" + limit.source + "); " +
         decimation +
         "free memory or use a larger machine, or set the limit with --max-memory SIZE (0: no check)";
}

Memory_limit memory_limit(const std::string& max_memory) {
  Memory_limit limit;
  if (max_memory.empty()) {
    limit = available_memory();
  } else if (max_memory != "0") {
    limit.bytes = parse_memory_size(max_memory);
    limit.source = "--max-memory";
  }
  return limit;
}

Memory_limit check_memory_before_reading(const std::string& input, const Common_options& common) {
  const Memory_limit limit = memory_limit(common.max_memory);
  if (limit.bytes > 0) check_memory(input, common.command, io::declared_vertex_count(input), limit);
  return limit;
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

std::string noise_anisotropy_note(double isotropic_noise, double anisotropy) {
  return text("the 2-ring fits' ", isotropic_noise, " l times ", anisotropy,
              ", the anisotropy of noise correlated along one direction");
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
    : input(input),
      output(output),
      messages(common.is_quiet),
      common_(common),
      thread_limit_(common.threads) {
  check_output_path(output, input, extensions);
  // Past a file-size limit (ulimit -f), a write fails with EFBIG and gets its message, instead of the
  // signal killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
}

Loaded_mesh Mesh_job::load() {
  // Before reading: the reading itself takes a good part of the peak.
  const Memory_limit limit = check_memory_before_reading(input, common_);
  const Stopwatch clock;
  Loaded_mesh loaded = load_mesh(input, messages);
  read_seconds_ = clock.seconds();
  const double estimate = estimate_memory(common_.command, loaded.mesh.number_of_vertices());
  if (estimate > 0)
    messages.print("  memory: about " + memory_text(estimate) + " at the peak (estimate)" +
                   (limit.bytes > 0
                        ? ", limit " + memory_text(double(limit.bytes)) + " (" + limit.source + ")"
                        : std::string()));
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
