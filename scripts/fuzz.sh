#!/usr/bin/env bash
# Fuzzes the parsers and decoders (fuzz/): configures a Clang libFuzzer build in build-fuzz/, builds
# the harnesses, runs each (or one) for N minutes, one process at a time, on a scratch copy of its
# seed corpus, and copies every crash, timeout or out-of-memory input into fuzz/regressions/<target>/
# (replayed from then on by ctest's fuzz_replay_<target>). Prints per target the executions, the
# coverage (cov: edges, ft: features, from libFuzzer's last stats line) and the findings.
#
#   scripts/fuzz.sh [--minutes N] [--jobs J] [TARGET...]
#     N: minutes per target (default 2; decimals allowed); J: build jobs (default 1); TARGET: the
#     <target> of fuzz/fuzz_<target>.cpp (default: all built). Exit status 1 if anything was found.
#
# Limits on every input (docs/reliability.md, "Fuzzing"): at most 64 KiB (-max_len), 1 s each
# (-timeout), no single allocation above 16 MB, 256 times the largest input (-malloc_limit_mb), and
# 1 GB for the whole process (-rss_limit_mb). Environment: CXX / CC (default clang++-14 / clang-14),
# FUZZ_ARGS (more libFuzzer flags), TMPDIR (scratch files; default /dev/shm).
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=2
jobs=1
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    -h|--help) sed -n '/^set -euo/q;2,$p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
CXX=${CXX:-clang++-14}
CC=${CC:-clang-14}
command -v "$CXX" >/dev/null || { echo "fuzz.sh: $CXX not found (apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 2; }

if [ ${#targets[@]} -eq 0 ]; then
  for f in fuzz/fuzz_*.cpp; do
    t=$(basename "$f" .cpp); t=${t#fuzz_}
    targets+=("$t")
  done
fi

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S . -B build-fuzz "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_C_COMPILER="$CC" -DPAMOR_BUILD_FUZZERS=ON \
  -DPAMOR_BUILD_TESTS=OFF -DPAMOR_BUILD_TOOLS=OFF -DPAMOR_BUILD_EXAMPLES=OFF -DPAMOR_BUILD_BENCHMARKS=OFF \
  -DPAMOR_BUILD_PRESETS=OFF -DPAMOR_WITH_MUJOCO=OFF >build-fuzz.configure.log 2>&1 || { cat build-fuzz.configure.log; exit 1; }
rm -f build-fuzz.configure.log
built=()
for t in "${targets[@]}"; do
  if [ -d "build-fuzz/fuzz/CMakeFiles/fuzz_$t.dir" ]; then
    built+=("$t")
  else
    echo "fuzz.sh: no target fuzz_$t in this build (its plugin is not built?): skipped" >&2
  fi
done
[ ${#built[@]} -gt 0 ] || { echo "fuzz.sh: nothing to fuzz" >&2; exit 1; }
cmake --build build-fuzz -j"$jobs" --target "${built[@]/#/fuzz_}"

work=build-fuzz/runs
mkdir -p "$work"
# Scratch files of the harnesses in a folder of this run's own (a harness that crashes cannot
# remove its own), removed at the end.
scratch=$(mktemp -d "${TMPDIR:-$( [ -d /dev/shm ] && echo /dev/shm || echo /tmp )}/pamor-fuzz.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
export TMPDIR="$scratch"
seconds=$(awk "BEGIN { printf \"%d\", $minutes * 60 }")
summary=()
status=0
for t in "${built[@]}"; do
  run="$work/$t"
  rm -rf "$run"
  mkdir -p "$run/corpus" "$run/artifacts"
  [ -d "fuzz/corpus/$t" ] && cp -r "fuzz/corpus/$t/." "$run/corpus/"
  [ -d "fuzz/regressions/$t" ] && cp -r "fuzz/regressions/$t/." "$run/corpus/"
  echo "== fuzz_$t: ${seconds} s" >&2
  start=$(date +%s)
  # -fork=0, one process: this is meant to share a small machine. A crash ends the run early.
  set +e
  "build-fuzz/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -timeout=1 -rss_limit_mb=1024 -malloc_limit_mb=16 \
    -print_final_stats=1 -artifact_prefix="$run/artifacts/" ${FUZZ_ARGS:-} "$run/corpus" >"$run/log" 2>&1
  rc=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$run/log" | grep -o '[0-9]*$' | tail -1)
  last=$(grep -E '^#[0-9]+' "$run/log" | tail -1)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*' || true)
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | grep -o '[0-9]*' || true)
  findings=0
  for a in "$run"/artifacts/*; do
    [ -e "$a" ] || continue
    mkdir -p "fuzz/regressions/$t"
    cp "$a" "fuzz/regressions/$t/"
    findings=$((findings + 1))
    echo "fuzz_$t: finding $(basename "$a") -> fuzz/regressions/$t/ (log: $run/log)" >&2
  done
  if [ "$rc" -ne 0 ] && [ "$findings" -eq 0 ]; then
    echo "fuzz_$t: exited $rc without an artifact; see $run/log" >&2
    tail -20 "$run/log" >&2
    status=1
  fi
  [ "$findings" -gt 0 ] && status=1
  summary+=("$(printf '%-16s %12s execs  cov %6s  ft %7s  %4d s  findings %d' "$t" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$elapsed" "$findings")")
done
echo
echo "target           executions        coverage       features   time   findings"
printf '%s\n' "${summary[@]}"
exit $status
