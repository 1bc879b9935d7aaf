// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_TEST_FUZZ_FUZZ_SUPPORT_H
#define PROMINENT_TEST_FUZZ_FUZZ_SUPPORT_H

// What the fuzz targets share: the readers take a path, so every input goes through a scratch file in
// memory (/dev/shm when there is one), named after the process so parallel fuzzers do not collide.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace prominent::fuzz {

/// returns a scratch path ending in `extension`, private to this process.
inline std::string scratch_path(const std::string& extension) {
  const char* directory = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return std::string(directory) + "/prominent-fuzz-" + std::to_string(::getpid()) + extension;
}

/// writes `size` bytes of `data` to `path`; aborts if it cannot (the fuzzer would test nothing).
inline void write_file(const std::string& path, const void* data, std::size_t size) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file || std::fwrite(data, 1, size, file) != size || std::fclose(file) != 0) std::abort();
}

}  // namespace prominent::fuzz

#endif  // PROMINENT_TEST_FUZZ_FUZZ_SUPPORT_H
