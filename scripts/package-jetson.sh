#!/usr/bin/env bash
# Packs the aarch64 build (scripts/cross-check.sh leaves it in build-arm/) as a release tarball for
# the G1's Jetson: the static `pamor` tool, the headers and CMake package (with the cross toolchain
# file, for integrators' own cross builds), the robot assets and the shipped model with its licences.
#   scripts/package-jetson.sh [BUILD_DIR]      -> dist/pamor-<version>-aarch64-linux.tar.gz
# Unpack anywhere on the Jetson; `bin/pamor info --model share/pamor/weights/pamor-small --selftest`
# checks the unpacked model on the Jetson's own CPU.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-arm}"
[ -f "$build/CMakeCache.txt" ] || { echo "package-jetson: no build in $build (run scripts/cross-check.sh first)" >&2; exit 2; }
grep -q '^CMAKE_SYSTEM_PROCESSOR:.*aarch64\|CMAKE_TOOLCHAIN_FILE:.*aarch64' "$build/CMakeCache.txt" ||
  { echo "package-jetson: $build is not an aarch64 build" >&2; exit 2; }
version=$(sed -n 's/^project(pamor VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
name="pamor-$version-aarch64-linux"
rm -rf "dist/$name" "dist/$name.tar.gz.partial"
mkdir -p dist
cmake --install "$build" --prefix "dist/$name" >/dev/null
mkdir -p "dist/$name/share/pamor/weights"
cp -r weights/pamor-small "dist/$name/share/pamor/weights/"
cp LICENSE "dist/$name/"
readelf -h "dist/$name/bin/pamor" | grep -q "AArch64" || { echo "package-jetson: dist/$name/bin/pamor is not an aarch64 program" >&2; exit 1; }
# Written under another name and renamed, so an interrupted run leaves no truncated tarball.
tar -C dist -czf "dist/$name.tar.gz.partial" "$name"
mv "dist/$name.tar.gz.partial" "dist/$name.tar.gz"
echo "package-jetson: dist/$name.tar.gz ($(du -h "dist/$name.tar.gz" | cut -f1)); unpacked tree in dist/$name"
