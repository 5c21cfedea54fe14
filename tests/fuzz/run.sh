#!/usr/bin/env bash
# Runs the four fuzz harnesses of a fuzzing build (cmake/fuzz.cmake), builds nothing:
#   1. each harness once over its regression inputs (tests/fuzz/regressions/<harness>/, every past crash);
#   2. each harness for SECONDS on a temporary copy of its seed corpus (tests/fuzz/corpus/<harness>/: the
#      repository's corpus is never written to).
# Exits non-zero if any harness reports a crash, an escaping exception, a sanitizer report, a leak, a timeout
# or an out-of-memory; the logs and the offending inputs are then kept and their folder is printed.
#
# Usage: tests/fuzz/run.sh [SECONDS] [BUILD_DIR]    defaults: 30 s each, build-fuzz (relative to the repository)
#
# Limits, the same for the four harnesses (each reader handles a typical input in well under a millisecond:
# about 4 000 (scenes) to 28 000 (checkpoints) inputs per second on one core under ASan and UBSan):
#   -timeout=5          s per input. Every count these readers take from the input is checked against the bytes
#                       that remain, so no input of -max_len bytes legitimately needs more than milliseconds
#                       even under ASan on a loaded CI machine; 5 s leaves room for that and still catches a
#                       super-linear path (a hang) long before libFuzzer's default of 20 minutes.
#   -rss_limit_mb=1024  ASan's quarantine alone may hold 256 MB, the harnesses use ~50-150 MB more; nothing
#                       decoded from a 16 kB input needs more (libFuzzer's default is 2048).
#   -malloc_limit_mb=256  a single allocation that large from an input of at most 16 kB can only come from a
#                       size read out of the input and not checked: an amplification bug.
#   -max_len=16384      bytes per generated input: room for scenes four times the size of the paper's, for
#                       checkpoints and snapshots files of a few dozen disks, and for nesting and repetition.
#   The scene loader runs with the working directory scenes/, so that `start.from` of the paper's scenes
#   (e.g. "compaction.json") resolves to an existing file, as it does beside them; the loader only stat()s it.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:-30}
build=${2:-build-fuzz}
[[ $build = /* ]] || { [[ -d $build ]] && build=$(cd "$build" && pwd) || build=$root/$build; }
harnesses=(fuzz_scene_loader fuzz_checkpoint fuzz_snapshots fuzz_state_files)
limits=(-timeout=5 -rss_limit_mb=1024 -malloc_limit_mb=256)

for h in "${harnesses[@]}"; do
  if [[ ! -x $build/$h ]]; then
    echo "run.sh: no $build/$h; build the harnesses first:" >&2
    echo "  cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEBRISBOX_FUZZ=ON" >&2
    echo "  cmake --build build-fuzz --target fuzz -j2" >&2
    exit 2
  fi
done
if ! [[ $seconds =~ ^[0-9]+$ ]] || ((seconds < 1)); then
  echo "run.sh: SECONDS must be a positive integer, not '$seconds'" >&2
  exit 2
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/debrisbox-fuzz.XXXXXX")
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
failed=0
summary=()

for h in "${harnesses[@]}"; do
  mkdir -p "$work/$h/artifacts"
  # 1. Regressions: each file once, whole (no -max_len: libFuzzer would cut longer files to it).
  shopt -s nullglob
  regressions=("$here/regressions/$h"/*)
  shopt -u nullglob
  if ((${#regressions[@]} > 0)); then
    if (cd "$root/scenes" && "$build/$h" "${limits[@]}" "${regressions[@]}") > "$work/$h/regressions.log" 2>&1; then
      summary+=("$h: ${#regressions[@]} regression inputs pass")
    else
      failed=1
      summary+=("$h: REGRESSION FAILED (log: $work/$h/regressions.log)")
      while IFS= read -r line; do summary+=("    $line"); done < <(grep -E "ERROR|SUMMARY|Running:" "$work/$h/regressions.log" | head -5)
    fi
  fi
  # 2. Fuzzing, on a copy of the seed corpus (new inputs go to the copy).
  cp -r "$here/corpus/$h" "$work/$h/corpus"
  (cd "$root/scenes" && "$build/$h" "${limits[@]}" -max_len=16384 -max_total_time="$seconds" -print_final_stats=1 \
     -artifact_prefix="$work/$h/artifacts/" "$work/$h/corpus") > "$work/$h/fuzz.log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$h/fuzz.log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/$h/fuzz.log")
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$work/$h/fuzz.log")
  artifacts=$(ls "$work/$h/artifacts" | wc -l)
  if ((rc != 0 || artifacts > 0)); then
    failed=1
    summary+=("$h: FAILED, exit status $rc, $artifacts artifacts in $work/$h/artifacts (log: $work/$h/fuzz.log)")
    while IFS= read -r line; do summary+=("    $line"); done < <(grep -E "ERROR|SUMMARY|Test unit written" "$work/$h/fuzz.log" | head -5)
  else
    summary+=("$h: ${execs:-?} executions in ${seconds} s (${rate:-?}/s, peak RSS ${rss:-?} MB), no failure")
  fi
done

printf '%s\n' "${summary[@]}"
if ((failed)); then
  echo "run.sh: failures above; logs and inputs kept in $work" >&2
  exit 1
fi
rm -rf "$work"
