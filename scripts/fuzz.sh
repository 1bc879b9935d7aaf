#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined; build-asan/, shared with
# scripts/sanitize.sh) and runs each for the given time, one after the other.
# Usage: scripts/fuzz.sh [seconds-per-target] [target...]
#   targets (default: all): fuzz_read_ply fuzz_read_off fuzz_read_obj fuzz_read_stl fuzz_repair_mesh
#   fuzz_cli_options
# Each target's corpus grows in fuzz-corpus/<target>/ (seeded from test/data, kept between runs); a crash,
# hang (over 10 s), leak, sanitizer report or allocation over 2 GB is written to fuzz-artifacts/<target>/
# and fails the script. Rerun one input with: build-asan/bin/fuzz/<target> fuzz-artifacts/<target>/crash-...
# Environment: JOBS (build jobs, default 1), BUILD_ROOT (default: the source tree), SKIP_BUILD=1 (run the
# targets as built).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
[ $# -gt 0 ] && shift
all_targets=(fuzz_read_ply fuzz_read_off fuzz_read_obj fuzz_read_stl fuzz_repair_mesh fuzz_cli_options)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
jobs="${JOBS:-1}"
root="${BUILD_ROOT:-$here}"
build="$root/build-asan"

if [ -z "${SKIP_BUILD:-}" ]; then  # SKIP_BUILD=1: run the targets already built
  "$here/scripts/install-deps.sh" --sanitize
  CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPROMINENT_SANITIZE=address,undefined \
    -DPROMINENT_BUILD_FUZZERS=ON -DPROMINENT_BUILD_BENCHMARKS=OFF -DPROMINENT_BUILD_EXAMPLES=OFF
  nice -n 19 cmake --build "$build" -j "$jobs" --target "${targets[@]}"
fi

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:allocator_may_return_null=0"
export LSAN_OPTIONS="suppressions=$here/test/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

# seeds: the test meshes of each target's format; the CLI gets command lines, the repair target bytes
seed() {
  local target="$1" corpus="$2"
  case "$target" in
    fuzz_read_*) cp -n "$here"/test/data/*."${target#fuzz_read_}" "$corpus"/ 2>/dev/null || true ;;
    fuzz_repair_mesh)
      # 6 points, then triangles of the octahedron and a repeated, a flipped and a degenerate one
      printf '\x06\x00\x03\x0c\x30\x15\x2a\x00\x00\x01\x02\x00\x00\x02\x01\x00\x00\x01\x01\x01\x03\x04\x05' \
        > "$corpus/soup" ;;
    fuzz_cli_options)
      local data="$here/test/data"
      printf 'info\n%s/octahedron.off\n--json' "$data" > "$corpus/info"
      printf 'field\nmissing.ply\n-o\nout.ply\n--base-scale\n8l\n--fit-radius\n0.25\n--threads\n2' > "$corpus/field"
      printf 'enhance\nmissing.ply\n-o\nout.off\n--flow-iterations\nauto\n--steps\nbilateral,flow\n--filter\nnormals' \
        > "$corpus/enhance"
      printf 'color\nmissing.ply\n-o\nout.ply\n--max-memory\n2G' > "$corpus/color"
      printf 'render\nmissing.ply\n-o\nout.png' > "$corpus/render"
      printf 'curves\nmissing.ply\n-o\nout.svg' > "$corpus/curves"
      printf 'compare\nmissing.ply\n-o\nout.png' > "$corpus/compare"
      printf 'curvature\nmissing.ply\n-o\nout.ply\n--radius\n3l\n--degree\n4' > "$corpus/curvature" ;;
  esac
}

status=0
for target in "${targets[@]}"; do
  corpus="$root/fuzz-corpus/$target"
  artifacts="$root/fuzz-artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  seed "$target" "$corpus"
  echo "fuzz: $target for $seconds s (corpus $(ls "$corpus" | wc -l) files)"
  log="$artifacts/last-run.log"
  if nice -n 19 "$build/bin/fuzz/$target" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -malloc_limit_mb=2048 -max_len=65536 -artifact_prefix="$artifacts/" -print_final_stats=1 > "$log" 2>&1; then
    echo "fuzz: $target: $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') executions," \
      "corpus $(ls "$corpus" | wc -l) files, no crash"
  else
    echo "fuzz: $target FAILED (see $log):"
    grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5
    status=1
  fi
done
rm -rf /tmp/prominent-fuzz-cli-* /dev/shm/prominent-fuzz-* /tmp/prominent-fuzz-* 2>/dev/null || true
exit "$status"
