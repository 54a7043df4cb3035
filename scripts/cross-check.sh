#!/usr/bin/env bash
# Cross-compiles for the G1's Jetson (aarch64, fully static) with Debian's cross toolchain and runs
# the results under qemu: the examples and the neural-core tests (tests/nn: the NEON panel and row
# kernels against PyTorch and a double-precision reference), as ctest runs them, and the pamor
# tool, whose labels, benchmark and model self-test go through the NEON code paths; the labels must
# match the native build's. Then packs the Jetson tarball (scripts/package-jetson.sh) and cross-builds
# a consumer project against the unpacked package, as an integrator would.
#   scripts/cross-check.sh      (after scripts/test.sh, which leaves the native build in build/)
set -euo pipefail
cd "$(dirname "$0")/.."
need=()
for pkg in g++-aarch64-linux-gnu qemu-user googletest; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
  SUDO=(); [ "$(id -u)" -eq 0 ] || SUDO=(sudo)
  "${SUDO[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi
cmake -S . -B build-arm -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-toolchain.cmake -DPAMOR_STATIC=ON -DPAMOR_TOOL_PRESETS="small;tiny" -DPAMOR_BUILD_PRESETS=OFF \
  -DPAMOR_WARNINGS_AS_ERRORS=ON -DPAMOR_BUILD_TESTS=ON -DPAMOR_TEST_TOPICS=nn -DPAMOR_BUILD_BENCHMARKS=OFF -DPAMOR_WITH_MUJOCO=OFF -DPAMOR_WITH_LCM=OFF -DPAMOR_WITH_DDS=OFF -DPAMOR_WITH_WEB=OFF >/dev/null
cmake --build build-arm -j"$(nproc)"
ctest --test-dir build-arm --output-on-failure

emu=(qemu-aarch64 -L /usr/aarch64-linux-gnu)
clip=assets/motions/g1-moves/B_HandsUp.csv
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"${emu[@]}" build-arm/tools/pamor label --in $clip --fps 60 --out "$tmp/arm.csv" >/dev/null
build/tools/pamor label --in $clip --fps 60 --out "$tmp/x86.csv" >/dev/null
paste -d, "$tmp/arm.csv" "$tmp/x86.csv" | awk -F, 'NR > 1 { n = NF / 2; for (i = 1; i <= n; i++) { d = $i - $(i + n); if (d < 0) d = -d; if (d > m) m = d } }
  END { printf "cross-check: aarch64 labels vs x86-64: max difference %.3g\n", m; exit (m > 1e-9) }'
"${emu[@]}" build-arm/tools/pamor bench --preset small --primitives 2 | head -2
# The release tarball, and from it: the packaged tool's self-test of the packaged model (the NEON
# panel kernels against the PyTorch reference's stored vectors), then an integrator's own cross
# build against the unpacked package (find_package with the installed toolchain file, a Generator
# compiled from the headers, dynamically linked), run under qemu.
scripts/package-jetson.sh build-arm
pkg=$(ls -d "$PWD"/dist/pamor-*-aarch64-linux | head -1)
"${emu[@]}" "$pkg/bin/pamor" info --model "$pkg/share/pamor/weights/pamor-small" --selftest | grep -E "^kernel|^self-test"
toolchain=$(find "$pkg" -name aarch64-toolchain.cmake | head -1)
cmake -S tests/install/consumer -B build-arm-consumer -G Ninja -DCMAKE_TOOLCHAIN_FILE="$toolchain" -DCMAKE_PREFIX_PATH="$pkg" \
  -DWITH_GENERATOR=ON >/dev/null
cmake --build build-arm-consumer
"${emu[@]}" build-arm-consumer/consumer_kernel | grep "^kernel: panels8"
"${emu[@]}" build-arm-consumer/consumer_generator "$pkg/share/pamor/weights/pamor-small" | grep "finite, pelvis z plausible"
echo "cross-check: aarch64 build runs under qemu"
