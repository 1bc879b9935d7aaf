// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the command line of `prominent`. The input is split at newlines into arguments, parsed
// by every subcommand's CLI11 definitions (`run_command_line`, as main does) and, when it parses, run from
// an empty scratch directory, where
// no input mesh exists: the option checks done after parsing (lengths, output paths, ranges) run, and the
// command stops at reading its input. Every outcome must be an exit code; output goes nowhere.

#include "common.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

/// An empty directory the target works in, so that no argument names an existing mesh.
struct Scratch_directory {
  Scratch_directory() {
    char name[] = "/tmp/prominent-fuzz-cli-XXXXXX";
    if (!::mkdtemp(name) || ::chdir(name) != 0) std::abort();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scratch_directory directory;
  static std::ostringstream sink;  // help, version and error messages are not looked at
  std::vector<std::string> arguments;
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      arguments.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[i]);
    }
  }
  if (!current.empty()) arguments.push_back(current);
  std::streambuf* out = std::cout.rdbuf(sink.rdbuf());
  std::streambuf* err = std::cerr.rdbuf(sink.rdbuf());
  prominent::cli::run_command_line(arguments);
  std::cout.rdbuf(out);
  std::cerr.rdbuf(err);
  sink.str({});
  // A command that somehow got past reading must not leave files behind in the scratch directory.
  for (const auto& entry : std::filesystem::directory_iterator("."))
    std::filesystem::remove_all(entry.path());
  return 0;
}
