// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The command line of `prominent`: the subcommands and the run of one command line (main.cpp calls it;
// so do `prominent batch`'s jobs and the command-line fuzz target). Exit codes: 0 success, 1 data or I/O
// error, 2 bad arguments.

#include "common.h"

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

namespace prominent::cli {

namespace {

/// returns the subcommands registered on `app`.
std::vector<Command> add_commands(CLI::App& app) {
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", "prominent 0.1.0");
  return {add_info_command(app),    add_curvature_command(app), add_field_command(app),
          add_enhance_command(app), add_color_command(app),     add_render_command(app),
          add_compare_command(app), add_sheet_command(app),     add_plate_command(app),
          add_curves_command(app),  add_batch_command(app),     add_view_command(app)};
}

constexpr const char* description =
    "prominent: prominent field, relief enhancement and colouring of 3D scans of reliefs";

}  // namespace

int run_command_line(std::vector<std::string> arguments) {
  CLI::App app{description, "prominent"};
  const std::vector<Command> commands = add_commands(app);
  std::reverse(arguments.begin(), arguments.end());  // CLI11 takes them last first
  try {
    app.parse(arguments);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);  // prints help, the version or the parse error
    return code == 0 ? exit_success : exit_usage_error;
  }
  for (const Command& command : commands) {
    if (!command.app->parsed()) continue;
    try {
      return command.run();
    } catch (const Usage_error& error) {
      std::cerr << "prominent: error: " << error.what() << '\n';
      return exit_usage_error;
    } catch (const std::exception& error) {
      std::cerr << "prominent: error: " << error.what() << '\n';
      return exit_data_error;
    }
  }
  return exit_usage_error;
}

void check_command_line(std::vector<std::string> arguments) {
  CLI::App app{description, "prominent"};
  const std::vector<Command> commands = add_commands(app);  // they own the options the parse fills
  std::reverse(arguments.begin(), arguments.end());
  try {
    app.parse(arguments);
  } catch (const CLI::ParseError& error) {
    throw Usage_error(error.what());
  }
}

}  // namespace prominent::cli
