// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `prominent`: the command-line front end. Exit codes: 0 success, 1 data or I/O error, 2 bad arguments.

#include "common.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace {

/// Re-executes the program once with glibc malloc tunables set, unless GLIBC_TUNABLES is already set
/// (an empty GLIBC_TUNABLES turns this off); tunables are read only at start-up.
/// - `hugetlb=1`: a million-vertex run first-touches ~1 GB of arrays; on kernels whose transparent huge
///   pages are in `madvise` mode (Debian's default) glibc asks for huge pages only with this tunable.
///   100k-vertex field run: 44k page faults become 5k, ~10 % faster.
/// - `mmap_threshold` 32 MiB and `trim_threshold` 4 GiB: the stages' arrays of a few MiB are recycled
///   from the heap instead of being mapped, zeroed by the kernel and unmapped one stage after another.
/// - `tcache_count=1000`: CGAL's jet fitting allocates and frees a few small matrices per vertex; a
///   longer per-thread cache keeps those off the shared arenas (jets: 0.28 -> 0.24 s at 100k).
/// Together, the 100k-vertex field run on 2 threads: 1.03 -> 0.89 s (benchmark/RESULTS.md).
void request_malloc_tunables(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("GLIBC_TUNABLES") != nullptr) return;
  if (::setenv("GLIBC_TUNABLES",
               "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:"
               "glibc.malloc.trim_threshold=4294967296:glibc.malloc.tcache_count=1000",
               1) != 0)
    return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES");  // exec failed: run as we are
#else
  (void)argv;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  request_malloc_tunables(argv);
  return prominent::cli::run_command_line(std::vector<std::string>(argv + 1, argv + argc));
}
