// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `prominent field MESH -o OUT.ply`: the prominent field (paper §3, METHOD.md §1-5) and every quantity it
// is built from, written as float vertex properties of a binary PLY.

#include "field_chain.h"

#include <memory>
#include <sstream>

namespace prominent::cli {

namespace {

struct Field_options {
  std::string input;
  std::string output;
  Field_chain_options chain;
  Common_options common;
};

/// runs the subcommand.
int run_field(const Field_options& options) {
  check_output_path(options.output, options.input, {".ply"});
  const Messages messages(options.common.is_quiet);
  const Thread_limit thread_limit(options.common.threads);
  const Field_settings settings = resolve_field_settings(options.chain, options.common.threads);

  const auto read_start = std::chrono::steady_clock::now();
  Loaded_mesh loaded = load_mesh(options.input, messages);
  const double read_seconds = seconds_since(read_start);

  const auto start = std::chrono::steady_clock::now();
  const Field_values values = run_field_chain(loaded.mesh, options.input, settings, messages);
  const double seconds = seconds_since(start);

  const auto write_start = std::chrono::steady_clock::now();
  io::write_mesh(options.output, loaded.mesh, make_field_table(values), io::Write_options{options.input});
  const double write_seconds = seconds_since(write_start);

  std::ostringstream timings;
  timings.precision(3);
  timings << "timings: read " << read_seconds << " s";
  for (const auto& [stage, stage_seconds] : values.stage_seconds)
    timings << ", " << stage << " " << stage_seconds << " s";
  timings << ", write " << write_seconds << " s";
  messages.print(timings.str());
  if (!loaded.attributes.columns.empty() || !loaded.attributes.colors.empty())
    messages.print("note: the input's own vertex properties are not carried over");
  std::ostringstream summary;
  summary.precision(3);
  summary << "field: " << values.result.number_of_vertices << " vertices in " << seconds << " s; wrote "
          << options.output;
  messages.print(summary.str());
  return exit_success;
}

}  // namespace

Command add_field_command(CLI::App& app) {
  auto options = std::make_shared<Field_options>();
  CLI::App* command = add_mesh_subcommand(
      app, "field", "compute the prominent field and the quantities it is built from (binary PLY output)",
      options->input, options->output, "output .ply with the quantities as float vertex properties");
  add_field_chain_options(*command, options->chain);
  add_common_options(*command, options->common);
  return Command{command, [options] { return run_field(*options); }};
}

}  // namespace prominent::cli
