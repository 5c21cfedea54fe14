#!/usr/bin/env bash
# Are a build's outputs of the paper scenes byte-identical to a reference set? For restructuring that must not
# change a result: make the reference once with the program before the change, then check after it.
#
#   tests/tools/same_outputs.sh make  REF_DIR [BUILD]    run the five paper scenes into REF_DIR
#   tests/tools/same_outputs.sh check REF_DIR [BUILD]    run them again into a scratch folder and compare
#
# BUILD defaults to build. Every file is compared byte for byte, frames, video and plots included, except
# summary.json's `process` block (wall time, rate: it describes the process) and its video path. Exits 1 and
# lists the files that differ.
set -euo pipefail
mode=${1:?make or check} ref=${2:?REF_DIR} build=${3:-build}
root=$(cd "$(dirname "$0")/../.." && pwd)
exe=$(realpath "$build/debrisbox")
scenes=(dry_avalanche debris_flow wall_impact deposition)  # compaction runs as their prerequisite

run_all() {  # OUT_DIR
  mkdir -p "$1"
  for s in "${scenes[@]}"; do
    "$exe" "$root/scenes/$s.json" -o "$1/$s" --cache "$1/.cache" -q
  done
  "$exe" compare "$1/dry_avalanche" "$1/debris_flow" > "$1/compare.txt"
}

case $mode in
  make) rm -rf "$ref"; run_all "$ref"; echo "reference written to $ref" ;;
  check)
    out=$(mktemp -d "${TMPDIR:-/tmp}/debrisbox-same.XXXXXX")
    run_all "$out"
    bad=0
    while IFS= read -r f; do
      case $f in
        */.debrisbox.lock) continue ;;
        */summary.json)
          python3 - "$ref/$f" "$out/$f" <<'PY' || { echo "differs: $f"; bad=1; }
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for d in (a, b):
    d.pop("process", None)
    d.get("frames", {}).pop("video", None)
sys.exit(a != b)
PY
          ;;
        ./compare.txt) sed "s|$ref|X|g" "$ref/$f" | cmp -s - <(sed "s|$out|X|g" "$out/$f") || { echo "differs: $f"; bad=1; } ;;
        *) cmp -s "$ref/$f" "$out/$f" || { echo "differs: $f"; bad=1; } ;;
      esac
    done < <( (cd "$ref" && find . -type f; cd "$out" && find . -type f) | sort -u)
    if ((bad)); then echo "outputs differ (kept in $out)"; exit 1; fi
    rm -rf "$out"
    echo "every output of the paper scenes is identical to $ref"
    ;;
  *) echo "usage: $0 make|check REF_DIR [BUILD]" >&2; exit 2 ;;
esac
