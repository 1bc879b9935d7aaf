#!/usr/bin/env bash
# Installs what is needed, builds, and runs the main job on a sample relief that the project generates
# itself (a synthetic stamped relief with scanner-like noise). Outputs go to out/ (or the given folder).
# Usage: scripts/demo.sh [output-dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$here/out}"
build="$here/build"
jobs="$(nproc 2>/dev/null || echo 2)"

"$here/scripts/install-deps.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs" --target prominent_cli make_relief
mkdir -p "$out"

sample="$out/sample_relief.ply"
"$build/bin/make_relief" --preset plane_rosette_letters --vertices 100000 --noise 0.3 --seed 1 -o "$sample"
"$build/bin/prominent" info "$sample"
"$build/bin/prominent" curvature "$sample" -o "$out/sample_curvature.ply"
"$build/bin/prominent" field "$sample" -o "$out/sample_field.ply"
echo "demo: wrote $sample, $out/sample_curvature.ply and $out/sample_field.ply"
