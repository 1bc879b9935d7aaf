// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_BENCHMARK_TOOLS_TOOL_SUPPORT_H
#define PROMINENT_BENCHMARK_TOOLS_TOOL_SUPPORT_H

// What the benchmark tools share: argument parsing with the CLI's exit codes, and the machine's name for
// the headers of their reports.

#include <CLI/CLI.hpp>

#include <fstream>
#include <optional>
#include <string>

namespace prominent::tools {

/// parses the arguments into `app`; returns the exit code to end with now (0 after --help, 2 after a bad
/// argument, the message printed), or nothing when the program goes on.
inline std::optional<int> parse_arguments(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  return std::nullopt;
}

/// returns the first "model name" of /proc/cpuinfo, or "unknown".
inline std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
  }
  return "unknown";
}

}  // namespace prominent::tools

#endif  // PROMINENT_BENCHMARK_TOOLS_TOOL_SUPPORT_H
