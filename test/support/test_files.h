// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_TEST_SUPPORT_TEST_FILES_H
#define PROMINENT_TEST_SUPPORT_TEST_FILES_H

// Files for the tests: a scratch directory removed at the end of a test, whole-file reads and writes, and
// runs of the `prominent` executable with their exit code and output.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace prominent::testing {

namespace fs = std::filesystem;

/// What running the CLI gave.
struct Cli_run {
  int exit_code = -1;
  std::string out, err;
};

/// returns `text` quoted for the shell.
inline std::string quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// returns the bytes of `path`.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// writes `bytes` to `path`.
inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

/// A fresh directory under the system temporary directory, removed at the end of the test.
class Temporary_directory {
 public:
  Temporary_directory() {
    std::random_device device;
    path_ = fs::temp_directory_path() / ("prominent_test_" + std::to_string(device()));
    fs::create_directories(path_);
  }
  ~Temporary_directory() { fs::remove_all(path_); }
  Temporary_directory(const Temporary_directory&) = delete;
  Temporary_directory& operator=(const Temporary_directory&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }

  /// returns the names of the files in the directory, sorted.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  /// runs the executable `program` with `arguments` (already quoted), capturing stdout and stderr.
  Cli_run run_program(const std::string& program, const std::string& arguments) const {
    const std::string out = file("stdout.txt"), err = file("stderr.txt");
    const std::string command =
        quote(program) + " " + arguments + " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
    const int status = std::system(command.c_str());
    Cli_run result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_file(out);
    result.err = read_file(err);
    fs::remove(out);
    fs::remove(err);
    return result;
  }

#ifdef PROMINENT_CLI_PATH
  /// runs `prominent` with `arguments` (already quoted).
  Cli_run run(const std::string& arguments) const {
    return run_program(PROMINENT_CLI_PATH, arguments);
  }
#endif

 private:
  fs::path path_;
};

}  // namespace prominent::testing

#endif  // PROMINENT_TEST_SUPPORT_TEST_FILES_H
