#!/usr/bin/env bash
# Builds everything and runs every test (the Quick start's second command). Does its own set-up.
#   scripts/test.sh              all targets and plugins, warnings as errors, build/
#   scripts/test.sh --sanitize   the core tests under AddressSanitizer + UBSan, build-sanitize/
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

if [ "${1:-}" = --sanitize ]; then
  scripts/setup-debian.sh build
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPAMOR_WARNINGS_AS_ERRORS=ON \
    -DPAMOR_SANITIZE=address,undefined -DPAMOR_WITH_MUJOCO=OFF -DPAMOR_WITH_LCM=OFF -DPAMOR_WITH_DDS=OFF -DPAMOR_BUILD_BENCHMARKS=OFF
  cmake --build build-sanitize -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -E install_and_find_package
  exit 0
fi

scripts/setup-debian.sh all
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPAMOR_WARNINGS_AS_ERRORS=ON
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
