#!/usr/bin/env bash
# Kill-and-resume check on whole scenes: each scene is run once uninterrupted, then TRIALS times killed with
# SIGKILL at a random moment (seeded) and continued with `--resume auto`; every output file of the resumed
# run must be byte-identical to the uninterrupted run's (summary.json without its `process` block, which
# describes the process: wall time, rate, where it resumed).
#
#   tests/tools/kill_resume.sh [-b BUILD] [-t TRIALS] [-s SEED] [-w DIR] SCENE.json...
#
# Every run writes rolling checkpoints every 0.5 s of wall time; each killed one starts from an empty cache, so a
# kill can land in a prerequisite as well (the resumed run then continues the prerequisite from its own
# checkpoint in the cache). Prints one line per trial and exits 1 if any output differed.
set -euo pipefail
build=build trials=3 seed=1 work=${TMPDIR:-/tmp}/debrisbox-kill-resume
while getopts "b:t:s:w:" opt; do
  case $opt in
    b) build=$OPTARG ;; t) trials=$OPTARG ;; s) seed=$OPTARG ;; w) work=$OPTARG ;;
    *) sed -n '2,12p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -gt 0 ] || { sed -n '2,12p' "$0"; exit 2; }
exe=$(realpath "$build/debrisbox")
RANDOM=$seed
rm -rf "$work" && mkdir -p "$work"

# Every file of run A and run B the same (summary.json without "process"); prints what differs.
compare() {
  local a=$1 b=$2 bad=0
  while IFS= read -r f; do
    case $f in
      ./.debrisbox.lock) continue ;;
      ./summary.json)
        python3 - "$a/$f" "$b/$f" <<'PY' || { echo "  differs: summary.json"; bad=1; }
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for d in (a, b):
    d.pop("process", None)
    d.get("frames", {}).pop("video", None)
sys.exit(a != b)
PY
        ;;
      *) cmp -s "$a/$f" "$b/$f" || { echo "  differs: $f"; bad=1; } ;;
    esac
  done < <( (cd "$a" && find . -type f; cd "$b" && find . -type f) | sort -u)
  return $bad
}

status=0
for scene in "$@"; do
  scene=$(realpath "$scene")
  name=$(basename "$scene" .json)
  ref=$work/$name/ref
  start=$(date +%s.%N)
  "$exe" "$scene" -o "$ref" --cache "$work/$name/ref-cache" -q --set /output/checkpoint_every=0.5
  seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  for trial in $(seq 1 "$trials"); do
    run=$work/$name/kill$trial cache=$work/$name/cache$trial
    # A moment between 5 % and 95 % of the uninterrupted run's wall time.
    at=$(awk -v s="$seconds" -v p=$((5 + RANDOM % 91)) 'BEGIN { printf "%.2f", s * p / 100 }')
    set +e
    "$exe" "$scene" -o "$run" --cache "$cache" -q --set /output/checkpoint_every=0.5 &
    pid=$!
    sleep "$at"
    kill -KILL $pid 2>/dev/null
    wait $pid 2>/dev/null
    set -e
    left=$( (cd "$work/$name" && ls -d kill$trial/checkpoints/*.ckpt cache$trial/*/checkpoints/*.ckpt) 2>/dev/null |
      sed "s|kill$trial/||; s|cache$trial/|cache/|" | tr '\n' ' ' || true)
    "$exe" "$scene" -o "$run" --cache "$cache" -q --set /output/checkpoint_every=0.5 --resume auto 2>"$run.resume.log" ||
      { echo "$name trial $trial: the resumed run failed: $(cat "$run.resume.log")"; status=1; continue; }
    if compare "$ref" "$run"; then
      echo "$name trial $trial: killed at ${at} s of ${seconds%.*} s (checkpoints: ${left:-none}), resumed: identical"
    else
      echo "$name trial $trial: killed at ${at} s (checkpoints: ${left:-none}), resumed: DIFFERENT"
      status=1
    fi
  done
done
exit $status
