#!/usr/bin/env bash
# Builds the test suite and the CLI under sanitizers, in their own build directories, and runs the tests.
# Usage: scripts/sanitize.sh [address|thread|all] [ctest arguments...]
#   address (default): clang, AddressSanitizer + LeakSanitizer + UndefinedBehaviorSanitizer, every report
#            fatal, in build-asan/ (the same configuration scripts/fuzz.sh uses: one build for both);
#            runs the whole suite.
#   thread:  clang, ThreadSanitizer, in build-tsan/, without TBB: the parallel loops run on std::thread
#            (src/core/parallel.h), whose synchronisation TSan sees; runs the whole suite too: every
#            algorithm runs in parallel by default, and the thread-count tests run one thread against two.
#   all:     both.
# The examples (each a test of the normal build) and the install test are not built or run here: the
# examples make the same library calls as the tests. Nor are the Python tests: the extension module is not
# built with the sanitizers (a sanitized module would need the sanitizer runtime preloaded into python3).
# Environment: JOBS (default 1), BUILD_ROOT (default: the source tree).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-address}"
[ $# -gt 0 ] && shift
jobs="${JOBS:-1}"
root="${BUILD_ROOT:-$here}"

"$here/scripts/install-deps.sh" --sanitize

build_and_test() {
  local build="$1" sanitizers="$2" fuzzers="$3"
  shift 3
  CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPROMINENT_SANITIZE="$sanitizers" \
    -DPROMINENT_BUILD_FUZZERS="$fuzzers" -DPROMINENT_BUILD_BENCHMARKS=OFF -DPROMINENT_BUILD_EXAMPLES=OFF
  nice -n 19 cmake --build "$build" -j "$jobs" --target prominent_tests prominent_cli
  ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"
}

# Reports are fatal (-fno-sanitize-recover=all at compile time, halt_on_error here), so a test passes only
# without one. The tests run the CLI as a child process: it inherits these settings.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$here/test/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$here/test/tsan.supp"
# The malloc tunables the CLI re-executes itself with mean nothing to a sanitizer's allocator.
export GLIBC_TUNABLES=""

case "$mode" in
  address | all)
    build_and_test "$root/build-asan" "address,undefined" ON -E "downstream_find_package|^example_|^python_tests$" "$@"
    ;;&
  thread | all)
    build_and_test "$root/build-tsan" "thread" OFF -E "downstream_find_package|^example_|^python_tests$" "$@"
    ;;
  address) ;;
  *)
    echo "usage: scripts/sanitize.sh [address|thread|all] [ctest arguments...]" >&2
    exit 2
    ;;
esac
