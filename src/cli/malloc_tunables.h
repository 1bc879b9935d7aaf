// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CLI_MALLOC_TUNABLES_H
#define PROMINENT_SRC_CLI_MALLOC_TUNABLES_H

// The glibc malloc settings the programs of the project run with: the command line, and the benchmark
// program, so that its timings are those a user of the command line gets (benchmark/RESULTS.md, "Speed").

#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace prominent::cli {

/// the tunables `request_malloc_tunables` sets:
/// - `hugetlb=1`: a million-vertex run first-touches ~1 GB of arrays; on kernels whose transparent huge
///   pages are in `madvise` mode (Debian's default) glibc asks for huge pages only with this tunable.
///   100k-vertex field run: 44k page faults become 5k, ~10 % faster.
/// - `mmap_threshold` 32 MiB and `trim_threshold` 4 GiB: the stages' arrays of a few MiB are recycled
///   from the heap instead of being mapped, zeroed by the kernel and unmapped one stage after another.
/// - `tcache_count=1000`: CGAL's jet fitting allocates and frees a few small matrices per vertex; a
///   longer per-thread cache keeps those off the shared arenas (jets: 0.28 -> 0.24 s at 100k).
/// Together, the 100k-vertex field run on 2 threads: 1.03 -> 0.89 s; the 1M enhancement benchmark on 2
/// threads: 33.6 -> 27.0 s (benchmark/RESULTS.md).
inline constexpr const char* malloc_tunables =
    "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:"
    "glibc.malloc.trim_threshold=4294967296:glibc.malloc.tcache_count=1000";

/// re-executes the program once with `malloc_tunables` in GLIBC_TUNABLES, unless GLIBC_TUNABLES is already
/// set (an empty GLIBC_TUNABLES turns this off: glibc's defaults); glibc reads tunables only at start-up.
inline void request_malloc_tunables(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("GLIBC_TUNABLES") != nullptr) return;
  if (::setenv("GLIBC_TUNABLES", malloc_tunables, 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES");  // exec failed: run as we are
#else
  (void)argv;
#endif
}

}  // namespace prominent::cli

#endif  // PROMINENT_SRC_CLI_MALLOC_TUNABLES_H
