// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `prominent`: the command-line front end. Exit codes: 0 success, 1 data or I/O error, 2 bad arguments.

#include "common.h"

#include "malloc_tunables.h"

#include <string>
#include <vector>

int main(int argc, char** argv) {
  prominent::cli::request_malloc_tunables(argv);
  return prominent::cli::run_command_line(std::vector<std::string>(argv + 1, argv + argc));
}
