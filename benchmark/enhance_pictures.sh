#!/usr/bin/env bash
# The pictures of benchmark/RESULTS.md, "Enhancement" (issue 11): Julius, Block and the cherub, each as the
# clean original (the two pairs of the denoising benchmark only), the noisy input, the enhancement before
# issue 11 (`--filter prominent --steps bilateral,flow`), ours at the defaults, and the best peer baseline
# (the peer's public code, ../shared/tools/peer-denoise: its setting tuned against the truth on the pairs,
# guided normal filtering at its defaults on the cherub, which has no truth). Each result is scored by
# denoise_score where there is a truth. Usage:
#   benchmark/enhance_pictures.sh BUILD_DIR DATA_DIR PEER_OUT_DIR OUT_DIR
# PEER_OUT_DIR holds julius_best.obj, block_best.obj and cherub_gnf_defaults.obj, written by the peer's
# denoise_cli (bnf with "Normal Iteration Num.=5" "sigma_s=0.7"; gmnf with "(Local)Normal Iteration
# Num.=80" "Vertex Iteration Num.=20"; gmnf at its defaults).
set -euo pipefail
build="$1"
data="$2"
peer="$3"
out="$4"
prominent="$build/bin/prominent"
mkdir -p "$out"

render() {  # render MESH PNG OPTIONS...
  local mesh="$1" png="$2"
  shift 2
  nice -n 19 "$prominent" render "$mesh" -o "$png" --color-by none --supersample 2 -q "$@"
}

for name in julius block cherub; do
  case "$name" in
    julius)
      noisy="$data/denoise-benchmark/julius_noisy_0.2.obj" original="$data/denoise-benchmark/julius_original.obj"
      baseline="$peer/julius_best.obj" view=(--size 450x510) ;;
    block)
      noisy="$data/denoise-benchmark/block_noisy_0.4.obj" original="$data/denoise-benchmark/block_original.obj"
      baseline="$peer/block_best.obj" view=(--size 450x450 --azimuth 35 --elevation 35 --tight 8) ;;
    cherub)
      noisy="$data/relief/angel_cherub_relief_guideddenoising.obj" original=""
      baseline="$peer/cherub_gnf_defaults.obj" view=(--size 450x450 --roll 180 --tight 8) ;;
  esac
  "$prominent" enhance "$noisy" -o "$out/${name}_ours.obj" --threads 2 -q
  "$prominent" enhance "$noisy" -o "$out/${name}_before.obj" --threads 2 -q --filter prominent \
    --steps bilateral,flow
  [[ -n "$original" ]] && render "$original" "$out/${name}_enhance_original.png" "${view[@]}"
  render "$noisy" "$out/${name}_enhance_noisy.png" "${view[@]}"
  render "$out/${name}_before.obj" "$out/${name}_enhance_previous.png" "${view[@]}"
  render "$out/${name}_ours.obj" "$out/${name}_enhance_ours.png" "${view[@]}"
  render "$baseline" "$out/${name}_enhance_baseline.png" "${view[@]}"
  if [[ -n "$original" ]]; then
    for result in "$noisy" "$out/${name}_before.obj" "$out/${name}_ours.obj" "$baseline"; do
      "$build/bin/denoise_score" "$original" "$result" | tail -1
    done
  fi
done
