#!/usr/bin/env bash
# Builds the neural core's tests (tests/nn: every Linear kernel at SSE2, AVX2 + FMA and this
# machine's ISA, against PyTorch and a double-precision reference) and the examples with Clang,
# warnings as errors, and runs them: the header-only core must compile and agree under both GCC
# and Clang (integrators' toolchains differ; the kernels' inline asm and unroll pragmas are
# compiler-specific).
#   scripts/clang-check.sh      (installs clang if it is missing; build-clang/)
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang++ >/dev/null; then
  SUDO=(); [ "$(id -u)" -eq 0 ] || SUDO=(sudo)
  "${SUDO[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y -qq --no-install-recommends clang >/dev/null
fi
cmake -S . -B build-clang -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DPAMOR_WARNINGS_AS_ERRORS=ON \
  -DPAMOR_TEST_TOPICS=nn -DPAMOR_BUILD_TOOLS=OFF -DPAMOR_BUILD_PRESETS=OFF -DPAMOR_BUILD_BENCHMARKS=OFF \
  -DPAMOR_WITH_MUJOCO=OFF -DPAMOR_WITH_LCM=OFF -DPAMOR_WITH_DDS=OFF -DPAMOR_WITH_WEB=OFF >/dev/null
cmake --build build-clang -j"$(nproc)"
ctest --test-dir build-clang --output-on-failure -j"$(nproc)"
echo "clang-check: $(clang++ --version | head -1): the neural-core tests and the examples pass"
