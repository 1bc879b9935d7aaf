#!/usr/bin/env bash
# The speed benchmark of the prominent field (issue 3): the whole `prominent field` run — read, compute,
# write, as a user runs it — at ~100k and ~1M vertices with 1 and 2 threads, wall time and peak memory
# (GNU time), next to plain CGAL jet fitting of the same meshes (CGAL::Monge_via_jet_fitting with its
# default Eigen_svd traits, one thread, from prominent_benchmark) measured in the same run.
# Prints a Markdown table on stdout. Usage: benchmark/field_speed.sh [build-dir] [work-dir]
# Needs the targets prominent_cli, make_relief and prominent_benchmark, and /usr/bin/time.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
work="${2:-$(mktemp -d)}"
bin="$build/bin"
repetitions="${REPETITIONS:-3}"

for tool in prominent make_relief prominent_benchmark; do
  [[ -x "$bin/$tool" ]] || { echo "field_speed: $bin/$tool is missing: build it first" >&2; exit 2; }
done
[[ -x /usr/bin/time ]] || { echo "field_speed: /usr/bin/time is missing (apt install time)" >&2; exit 2; }

# the meshes of prominent_benchmark's relief_mesh(): the same preset, noise and seed
declare -A meshes=([100000]="$work/relief_100k.ply" [1000000]="$work/relief_1m.ply")
for vertices in 100000 1000000; do
  [[ -s "${meshes[$vertices]}" ]] ||
    "$bin/make_relief" --preset plane_rosette_letters --vertices "$vertices" --noise 0.3 --seed 1 \
      -o "${meshes[$vertices]}" > /dev/null
done

# plain CGAL jet fitting, one thread, per size: median of the repetitions, in seconds
declare -A plain
json="$work/plain_cgal.json"
"$bin/prominent_benchmark" --benchmark_filter='plain_cgal_jet_fitting' --benchmark_format=json \
  --benchmark_out="$json" --benchmark_out_format=json > /dev/null
for vertices in 100000 1000000; do
  plain[$vertices]="$(python3 - "$json" "$vertices" <<'EOF'
import json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
for run in runs:
    parts = run["name"].split("/")
    if parts[0] == "plain_cgal_jet_fitting" and parts[1] == sys.argv[2] and run.get("aggregate_name") == "median":
        print("%.2f" % (run["real_time"] / 1000.0))  # milliseconds to seconds
EOF
)"
done

# the CLI runs: median wall time and the largest peak RSS over the repetitions
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo "| vertices | threads | whole \`prominent field\` run (s, median of $repetitions) | fastest / slowest run (s) | read / compute / write (s) | peak memory (MB) | plain CGAL jet fitting, 1 thread (s) | ratio |"
echo "|---|---|---|---|---|---|---|---|"
for vertices in 100000 1000000; do
  input="${meshes[$vertices]}"
  for threads in 1 2; do
    walls=() ; peak=0 ; stages=""
    for ((r = 0; r < repetitions; ++r)); do
      log="$work/run.log"
      /usr/bin/time -f "wall %e rss %M" "$bin/prominent" field "$input" -o "$work/field.ply" \
        --threads "$threads" 2> "$log"
      walls+=("$(awk '/^wall/ {print $2}' "$log")")
      rss="$(awk '/^wall/ {print $4}' "$log")"
      (( rss > peak )) && peak=$rss
      stages="$(sed -n 's/^timings: //p' "$log")"
    done
    wall="$(printf '%s\n' "${walls[@]}" | median)"
    range="$(printf '%s\n' "${walls[@]}" | sort -g | sed -n '1p;$p' | paste -sd/ | sed 's#/# / #')"
    read_s="$(sed -E 's/.*read ([0-9.e-]+) s.*/\1/' <<< "$stages")"
    write_s="$(sed -E 's/.*write ([0-9.e-]+) s.*/\1/' <<< "$stages")"
    compute_s="$(awk -v w="$wall" -v r="$read_s" -v o="$write_s" 'BEGIN {printf "%.2f", w - r - o}')"
    ratio="$(awk -v w="$wall" -v p="${plain[$vertices]}" 'BEGIN {printf "%.2f", w / p}')"
    printf '| %s | %s | %.2f | %s | %.2f / %s / %.2f | %d | %s | %s |\n' \
      "$(awk -v v="$(grep -m1 -o '[0-9]* vertices' "$log" | cut -d' ' -f1)" 'BEGIN {print v}')" "$threads" \
      "$wall" "$range" "$read_s" "$compute_s" "$write_s" "$((peak / 1024))" "${plain[$vertices]}" "$ratio"
  done
done
echo
echo "ratio: the whole run over plain CGAL jet fitting alone (the target at 1M: at most 0.5)."
echo "Last run's stages: $stages"
