// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `prominent`: the command-line front end. Exit codes: 0 success, 1 data or I/O error, 2 bad arguments.

#include "common.h"

#include <iostream>

int main(int argc, char** argv) {
  using namespace prominent::cli;
  CLI::App app{"prominent: prominent field, relief enhancement and colouring of 3D scans of reliefs"};
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", "prominent 0.1.0");
  const std::vector<Command> commands{add_info_command(app), add_curvature_command(app),
                                      add_field_command(app), add_enhance_command(app)};
  try {
    app.parse(argc, argv);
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
