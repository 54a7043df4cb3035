#!/usr/bin/env bash
# Builds everything and runs every test (the Quick start's second command). Does its own set-up.
#   scripts/test.sh              all targets and plugins, warnings as errors, build/
#   scripts/test.sh --sanitize   the core and DDS tests under AddressSanitizer + UBSan, build-sanitize/
#     (at -O1 with line tables only, as the sanitizers' documentation suggests: the same checks,
#     a cheaper compile than -O2 -g; the tool without the paper preset, which no test runs; not the
#     pure-Python training tests, which run no C++, nor the evaluation protocol's end-to-end test,
#     which scores Python code through the same pamor commands other tests check, nor the study page's
#     browser test, whose page under an ASan server did not get through its first trial in 2 minutes
#     (the server's own test, test_web_server, does run here): all are run by the first form)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

if [ "${1:-}" = --sanitize ]; then
  scripts/setup-debian.sh build dds web
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DPAMOR_WARNINGS_AS_ERRORS=ON -DPAMOR_TOOL_PRESETS="small;tiny" -DPAMOR_BUILD_PRESETS=OFF -DPAMOR_SANITIZE=address,undefined -DPAMOR_WITH_MUJOCO=OFF -DPAMOR_WITH_LCM=OFF -DPAMOR_BUILD_BENCHMARKS=OFF
  cmake --build build-sanitize -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -E '^(install_and_find_package|training_unittests|metrics_command|web_study_chromium)$'
  exit 0
fi

scripts/setup-debian.sh all
# playwright-core for the web view's Chromium test, at the version package-lock.json pins (npm registry).
if command -v npm >/dev/null; then
  npm ci --prefix plugins/web/ui --no-audit --no-fund --loglevel=error >/dev/null || echo "test.sh: npm ci failed: the web view's browser test will be skipped"
else
  echo "test.sh: npm not found: the web view's browser test will be skipped"
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPAMOR_WARNINGS_AS_ERRORS=ON
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
