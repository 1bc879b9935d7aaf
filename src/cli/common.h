// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CLI_COMMON_H
#define PROMINENT_SRC_CLI_COMMON_H

// What the subcommands of `prominent` share: exit codes, error reporting, length arguments, thread
// limits, progress on stderr and mesh loading with its messages. Each subcommand lives in its own
// command_<name>.cpp and registers itself through an `add_<name>_command` function declared here.

#include <prominent/io/mesh_io.h>
#include <prominent/length.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace prominent::cli {

inline constexpr int exit_success = 0;
inline constexpr int exit_data_error = 1;   ///< unreadable or malformed input, failed output
inline constexpr int exit_usage_error = 2;  ///< bad command-line arguments

/// A bad argument found after parsing (exit code 2); the message is one line.
class Usage_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A registered subcommand: its CLI11 app and what runs when it was chosen (returns the exit code).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// registers `prominent info`.
Command add_info_command(CLI::App& app);
/// registers `prominent curvature`.
Command add_curvature_command(CLI::App& app);
/// registers `prominent field`.
Command add_field_command(CLI::App& app);
/// registers `prominent color`.
Command add_color_command(CLI::App& app);
/// registers `prominent render`.
Command add_render_command(CLI::App& app);
/// registers `prominent compare`.
Command add_compare_command(CLI::App& app);
/// registers `prominent sheet`.
Command add_sheet_command(CLI::App& app);
/// registers `prominent plate`.
Command add_plate_command(CLI::App& app);
/// registers `prominent curves`.
Command add_curves_command(CLI::App& app);
/// registers `prominent enhance`.
Command add_enhance_command(CLI::App& app);
/// registers `prominent batch`.
Command add_batch_command(CLI::App& app);
/// registers `prominent view`.
Command add_view_command(CLI::App& app);

/// runs the `prominent` command line `arguments` (without the program name) as the executable does:
/// parses, runs the chosen subcommand, prints errors on stderr; returns the exit code.
int run_command_line(std::vector<std::string> arguments);
/// throws `Usage_error` (with CLI11's message) unless `arguments` parse as a `prominent` command line.
void check_command_line(std::vector<std::string> arguments);

/// adds the subcommand `name` reading the mesh file given as its argument into `input` and writing the
/// file given by its required `-o,--output` option (described by `output_help`) into `output`.
CLI::App* add_mesh_subcommand(CLI::App& app, const std::string& name, const std::string& description,
                              std::string& input, std::string& output, const std::string& output_help);

/// registers the mesh subcommand `name` (as `add_mesh_subcommand`) whose options, an `Options` with the
/// strings `input` and `output`, are added by `add_options(app, options)` and read by `run(options)`;
/// the subcommand exits with `exit_success` when `run` returns (errors are exceptions).
template <typename Options, typename AddOptions>
Command add_mesh_command(CLI::App& app, const std::string& name, const std::string& description,
                         const std::string& output_help, void (*run)(const Options&),
                         AddOptions add_options) {
  auto options = std::make_shared<Options>();
  CLI::App* command =
      add_mesh_subcommand(app, name, description, options->input, options->output, output_help);
  add_options(*command, *options);
  return Command{command, [options, run] {
                   run(*options);
                   return exit_success;
                 }};
}

/// Options every mesh-processing subcommand takes.
struct Common_options {
  std::string command;  ///< the subcommand's name, which the memory estimate depends on
  int threads = 0;      ///< 0: TBB's choice
  bool is_quiet = false;
  std::string max_memory;  ///< `--max-memory`: empty for the memory available now, "0" for no check
};

/// adds `--threads`, `--quiet` and `--max-memory` to `command`.
void add_common_options(CLI::App& command, Common_options& options);

/// parses a memory size: bytes, or a number with a suffix K, M, G or T (powers of 1024; "GB", "GiB" too);
/// throws `Usage_error` otherwise.
std::uint64_t parse_memory_size(const std::string& text);
/// returns a CLI11 validator accepting what `parse_memory_size` parses.
CLI::Validator memory_size_validator();
/// returns `bytes` as "1.4 GB" (powers of 1024).
std::string memory_text(double bytes);

/// The memory a run may use, and where that figure comes from.
struct Memory_limit {
  std::uint64_t bytes = 0;  ///< 0: unknown (no check)
  std::string source;       ///< "MemAvailable", "the cgroup limit", "--max-memory"
};
/// returns the memory this process may still grow to: what it uses now plus the least of MemAvailable
/// (/proc/meminfo) and what its cgroup's limit leaves (v2 or v1; reclaimable page cache not counted as
/// used); unknown where neither can be read.
Memory_limit available_memory();
/// returns the estimated peak memory (bytes) of `prominent command` on a mesh of `vertices` vertices,
/// from the per-vertex figures measured at default options (benchmark/RESULTS.md, "Memory"); 0 for a
/// command without a figure.
/// `extra_per_vertex` bytes are added to the command's figure per vertex (with the same margin).
double estimate_memory(const std::string& command, std::size_t vertices, double extra_per_vertex = 0);
/// returns the largest vertex count whose estimate for `prominent command` (plus `extra_per_vertex`) fits in
/// `bytes` (the largest count of all for a command without a figure).
std::size_t largest_fitting_mesh(const std::string& command, double bytes, double extra_per_vertex = 0);
/// returns the refusal of a run on `input`: what would run and its verb (`what_needs`, e.g. "`prominent
/// field` on 642 vertices needs"), the estimate `needed`, the limit, and the ways out (at most `fitting`
/// vertices).
std::string memory_refusal(const std::string& input, const std::string& what_needs, double needed,
                           const Memory_limit& limit, std::size_t fitting);
/// throws `std::runtime_error` (naming `input`, with the estimate, the limit and the ways out) if
/// `prominent command` on `vertices` vertices is estimated to need more than `limit`.
void check_memory(const std::string& input, const std::string& command, std::size_t vertices,
                  const Memory_limit& limit);
/// returns the limit `--max-memory` sets: `available_memory()` when `max_memory` is empty, none (0
/// bytes) for "0", else the size given.
Memory_limit memory_limit(const std::string& max_memory);
/// before `input` is read: `check_memory` of `common.command` on the vertex count the file declares,
/// against `memory_limit(common.max_memory)`; returns that limit.
Memory_limit check_memory_before_reading(const std::string& input, const Common_options& common);

/// returns a CLI11 validator accepting a positive length: a number, or a multiple of l as `2.5l`.
CLI::Validator length_validator();
/// parses a length accepted by `length_validator`; throws `Usage_error` otherwise.
Length parse_length(const std::string& text);
/// returns `length` as the command line writes it: "8l" or "0.25".
std::string length_text(const Length& length);
/// adds the option `name` taking a length (as `length_validator`) into `text`, shown with its default.
CLI::Option* add_length_option(CLI::App& command, const std::string& name, std::string& text,
                               const std::string& help, const Length& default_length);
/// adds the option `name` into `value`, checked to lie in [`low`, `high`] and shown with its default.
template <typename T, typename Bound>
CLI::Option* add_number_option(CLI::App& command, const std::string& name, T& value, const std::string& help,
                               Bound low, Bound high) {
  return command.add_option(name, value, help)->check(CLI::Range(low, high))->capture_default_str();
}
/// returns `length` resolved against the mesh scale `l`, written as "0.0123 (2.5 l)".
std::string describe_length(const Length& length, double l);

/// throws `Usage_error` unless `output` has one of `extensions` and is not the file `input`.
void check_output_path(const std::string& output, const std::string& input,
                       const std::vector<std::string>& extensions);

/// Limits TBB to `threads` threads while alive (no limit for 0).
class Thread_limit {
 public:
  explicit Thread_limit(int threads);
  ~Thread_limit();
  Thread_limit(const Thread_limit&) = delete;
  Thread_limit& operator=(const Thread_limit&) = delete;

 private:
  std::shared_ptr<void> control_;
};

/// Messages on stderr for a human: nothing with `--quiet`.
class Messages {
 public:
  explicit Messages(bool is_quiet) : is_quiet_(is_quiet) {}
  /// prints `line` and a newline on stderr.
  void print(const std::string& line) const;
  /// returns true if a progress indicator should be shown (stderr is a terminal and not quiet).
  bool shows_progress() const;

 private:
  bool is_quiet_;
};

/// A one-line progress indicator on stderr ("label  42%"), erased when done; inactive if not enabled.
class Progress {
 public:
  Progress(std::string label, bool is_enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// shows the fraction done, in [0, 1].
  void update(double fraction);

 private:
  std::string label_;
  bool is_enabled_;
  int shown_percent_ = -1;
};

/// A mesh read for a subcommand, with its vertex properties and what reading did.
struct Loaded_mesh {
  io::Mesh mesh;
  io::Vertex_table attributes;
  io::Read_report report;
};

/// reads `path`, telling on stderr what was read and repaired (and that vertex order changed, if it did).
Loaded_mesh load_mesh(const std::string& path, const Messages& messages);

/// returns the seconds elapsed since `start`.
double seconds_since(std::chrono::steady_clock::time_point start);

/// Wall-clock time since its construction.
class Stopwatch {
 public:
  /// returns the seconds elapsed since the construction.
  double seconds() const { return seconds_since(start_); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// returns `values` written one after the other, floating-point numbers with 3 significant digits.
template <class... Values>
std::string text(const Values&... values) {
  std::ostringstream out;
  out.precision(3);
  (out << ... << values);
  return out.str();
}

/// returns the words saying that an estimated noise is the 2-ring fits' `isotropic_noise` (in l) times
/// `anisotropy`, that of noise correlated along one direction (`Scan_estimates`).
std::string noise_anisotropy_note(double isotropic_noise, double anisotropy);

/// What every mesh subcommand starts with: its output path checked against its input (one of
/// `extensions`, not the input itself), its messages on stderr and its thread limit.
class Mesh_job {
 public:
  Mesh_job(const std::string& input, const std::string& output, const std::vector<std::string>& extensions,
           const Common_options& common);

  /// reads the input with `load_mesh`, remembering how long it took; first refuses, with `check_memory`,
  /// a mesh whose declared size would not fit in memory.
  Loaded_mesh load();
  /// prints "timings: read ... s, <stage> ... s, ..., write ... s" with the reading time of `load`.
  void print_timings(const std::vector<std::pair<std::string, double>>& stages, double write_seconds) const;
  /// notes on stderr that the input's own vertex properties of `loaded` (if any) are not written.
  void note_dropped_properties(const Loaded_mesh& loaded) const;

  const std::string& input;
  const std::string& output;
  const Messages messages;

 private:
  const Common_options& common_;
  Thread_limit thread_limit_;
  double read_seconds_ = 0;
};

}  // namespace prominent::cli

#endif  // PROMINENT_SRC_CLI_COMMON_H
