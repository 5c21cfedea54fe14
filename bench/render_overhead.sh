#!/usr/bin/env bash
# What rendering costs a run: the scene run with its frames, video, snapshots and plots, and with
# --no-render, interleaved ROUNDS times (wall time on a shared machine drifts; pairs side by side compare
# like with like). Prints every pair, the medians and the overhead, and the frame worker's own timings
# from the last rendered run's summary.json.
#   bench/render_overhead.sh [SCENE] [ROUNDS] [OPTIONS...]   (default scenes/debris_flow.json, 5)
#   OPTIONS go to both runs, e.g. --set /output/frames/width=1280 --set /output/frames/height=720
#   DEBRISBOX=path/to/debrisbox to measure another build.
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-scenes/debris_flow.json}
rounds=${2:-5}
shift $(($# < 2 ? $# : 2))
extra=("$@")
bin=${DEBRISBOX:-build/debrisbox}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

seconds() {  # wall seconds of one run
  local t0 t1
  t0=$(date +%s.%N)
  "$bin" "$scene" -q -o "$out/run" ${extra[@]+"${extra[@]}"} "$@" >/dev/null
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}'
}

# The simulation loop's own time, from summary.json (the rest is setup, analyses, drain and plots).
loop_seconds() { grep -o '"wall_time_s": [0-9.e+-]*' "$out/run/summary.json" | awk '{print $2}'; }

"$bin" "$scene" -q --no-render -o "$out/run" ${extra[@]+"${extra[@]}"} >/dev/null  # fills the prerequisite cache
echo "# $("$bin" --version 2>/dev/null || echo debrisbox) $scene ${extra[*]+${extra[*]}}, $rounds rounds, $(nproc) cores"
printf '%-6s %12s %12s %14s %14s\n' round rendered no-render "loop rendered" "loop no-rend."
with=() without=()
for ((i = 1; i <= rounds; i++)); do
  rm -rf "$out/run"; a=$(seconds)
  cp "$out/run/summary.json" "$out/rendered.json"
  la=$(loop_seconds)
  rm -rf "$out/run"; b=$(seconds --no-render)
  lb=$(loop_seconds)
  with+=("$a") without+=("$b")
  printf '%-6s %12.2f %12.2f %14.2f %14.2f\n' "$i" "$a" "$b" "$la" "$lb"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
mw=$(median "${with[@]}")
mo=$(median "${without[@]}")
printf 'median %12.2f %12.2f   overhead %.1f %%\n' "$mw" "$mo" "$(awk -v w="$mw" -v o="$mo" 'BEGIN {print 100 * (w - o) / o}')"
echo "# last rendered run (s): $(grep -o '"\(frames\|render_seconds\|png_seconds\|video_seconds\|simulation_blocked_seconds\|drain_seconds\)": [0-9][0-9.e+-]*' "$out/rendered.json" | tr '\n' ' ')"
