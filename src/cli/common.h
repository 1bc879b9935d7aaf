// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CLI_COMMON_H
#define PROMINENT_SRC_CLI_COMMON_H

// What the subcommands of `prominent` share: exit codes, error reporting, length arguments, thread
// limits, progress on stderr and mesh loading with its messages. Each subcommand lives in its own
// command_<name>.cpp and registers itself through an `add_<name>_command` function declared here.

#include <prominent/io/mesh_io.h>
#include <prominent/length.h>
#include <prominent/surface_mesh/compute_field.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <limits>
#include <map>
#include <memory>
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
/// registers `prominent enhance`.
Command add_enhance_command(CLI::App& app);

/// Options every mesh-processing subcommand takes.
struct Common_options {
  int threads = 0;  ///< 0: TBB's choice
  bool is_quiet = false;
};

/// adds `--threads` and `--quiet` to `command`.
void add_common_options(CLI::App& command, Common_options& options);

/// returns a CLI11 validator accepting a positive length: a number, or a multiple of l as `2.5l`.
CLI::Validator length_validator();
/// parses a length accepted by `length_validator`; throws `Usage_error` otherwise.
Length parse_length(const std::string& text);
/// returns `length` resolved against the mesh scale `l`, written as "0.0123 (2.5 l)".
std::string describe_length(const Length& length, double l);

/// returns a CLI11 validator accepting a finite number in [low, high] (NaN and infinities slip through
/// CLI11's own range checks).
CLI::Validator finite_number_in(double low, double high);
inline constexpr double unbounded = std::numeric_limits<double>::infinity();

/// returns the name of `value` in `names`.
template <typename Value>
std::string name_of(const std::map<std::string, Value>& names, Value value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  return "?";
}

/// returns `length` as the command line writes it: "6l" or "0.25".
std::string length_text(const Length& length);
/// returns `count` as a percentage of `total`, e.g. "12.5%".
std::string percent(std::size_t count, std::size_t total);

/// The options of the prominent field chain, shared by the subcommands that compute the field.
struct Field_options {
  surface_mesh::Field_settings settings;  ///< the library's defaults; the lengths are set from the text below
  std::string base_scale, fit_radius, strength_threshold;
  std::string representation, solver;  ///< names, keys of `representation_names` and `solver_names`
};
extern const std::map<std::string, Field_representation> representation_names;
extern const std::map<std::string, Field_solver> solver_names;

/// adds the field chain's options (--rings ... --solver) to `command`.
void add_field_options(CLI::App& command, Field_options& options);
/// returns the field settings with the lengths and names of `options` resolved.
surface_mesh::Field_settings resolve_field_options(const Field_options& options);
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

/// prints the resolved parameters of the field chain.
void print_field_parameters(const Messages& messages, const surface_mesh::Field_settings& settings,
                            const Prominent_field_result& result);
/// prints what the field chain did: the branches of Eq. 2 and Eq. 4, the solve, and what went wrong where.
void print_field_summary(const Messages& messages, const Prominent_field_result& result);

/// returns the seconds elapsed since `start`.
double seconds_since(std::chrono::steady_clock::time_point start);

}  // namespace prominent::cli

#endif  // PROMINENT_SRC_CLI_COMMON_H
