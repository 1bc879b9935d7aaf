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
prominent="$build/bin/prominent"
"$build/bin/make_relief" --preset plane_rosette_letters --vertices 100000 --noise 0.3 --seed 1 -o "$sample"
"$prominent" info "$sample"
"$prominent" field "$sample" -o "$out/sample_field.ply"
"$prominent" enhance "$sample" -o "$out/sample_enhanced.ply"
"$prominent" color "$out/sample_enhanced.ply" -o "$out/sample_colored.ply"
"$prominent" compare "$out/sample_enhanced.ply" -o "$out/sample_compare.png"
"$prominent" render "$sample" -o "$out/sample_before.png" --size 1200x900 --color-by none --lighting lambert --elevation 35
"$prominent" render "$out/sample_enhanced.ply" -o "$out/sample_after.png" --size 1200x900 --color-by none --lighting lambert --elevation 35
echo "demo: wrote in $out: sample_relief.ply (the input), sample_field.ply (the prominent field),"
echo "  sample_enhanced.ply (the enhanced relief), sample_colored.ply (its prominent coloring),"
echo "  sample_compare.png (original / mean / maximal / prominent), sample_before.png and sample_after.png"
