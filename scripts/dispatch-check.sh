#!/usr/bin/env bash
# Builds the dispatching pamor (PAMOR_CPU_DISPATCH=ON, no -march=native: one x86-64 program whose
# launcher loads the fastest of its CPU variants at start-up) and runs tests/dispatch: every
# variant this CPU runs passes the shipped model's self-test, a variant the CPU lacks is refused
# before it is loaded, and under qemu, on CPUs without AVX-512 (Haswell) and without AVX
# (Nehalem), the launcher picks AVX2 and SSE2 and those pass too; the int8 kernels with and without
# AVX-VNNI (avx2 / avx2-vnni) must give byte-identical rollouts. Only the small preset and no
# plugins, to keep CI short (the plugins are linked into the variants the same way); for the same
# reason neither avx512 nor avx512-vnni: add them to PAMOR_CPU_VARIANTS below to check them too
# (tests/nn's test_nn_avx512 covers the avx512 variant's kernels in every CI run).
#   scripts/dispatch-check.sh      (installs qemu-user if it is missing; build-dispatch/)
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v qemu-x86_64 >/dev/null; then
  SUDO=(); [ "$(id -u)" -eq 0 ] || SUDO=(sudo)
  "${SUDO[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y -qq --no-install-recommends qemu-user >/dev/null
fi
cmake -S . -B build-dispatch -G Ninja -DCMAKE_BUILD_TYPE=Release -DPAMOR_WARNINGS_AS_ERRORS=ON \
  -DPAMOR_CPU_DISPATCH=ON -DPAMOR_NATIVE=OFF -DPAMOR_CPU_VARIANTS="x86-64;avx2;avx2-vnni;avx512-bf16" -DPAMOR_TOOL_PRESETS=small \
  -DPAMOR_TEST_TOPICS=dispatch -DPAMOR_BUILD_PRESETS=OFF -DPAMOR_BUILD_EXAMPLES=OFF -DPAMOR_BUILD_BENCHMARKS=OFF \
  -DPAMOR_WITH_MUJOCO=OFF -DPAMOR_WITH_LCM=OFF -DPAMOR_WITH_DDS=OFF -DPAMOR_WITH_WEB=OFF >/dev/null
cmake --build build-dispatch -j"$(nproc)"
ctest --test-dir build-dispatch --output-on-failure -V  # -V: every check's line
echo "dispatch-check: one x86-64 pamor, its variants chosen at start-up, checked natively and under qemu"
