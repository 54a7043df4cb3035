#!/usr/bin/env bash
# Installs the Debian 12 packages PAMoR needs, skipping any already present. Runs apt-get as root,
# or through sudo. Usage: scripts/setup-debian.sh [build] [mujoco] [lcm] [dds] [web] [python] [all]   (default: all)
set -euo pipefail

declare -A GROUP=(
  [build]="cmake ninja-build g++ libeigen3-dev libxsimd-dev libgtest-dev libgmock-dev"
  # libmujoco-dev for the plugin; EGL (or OSMesa), Mesa's software GL and libpng for its offscreen renderer;
  # ffmpeg for the user study's stimulus videos (pamor study make)
  [mujoco]="libmujoco-dev libegl-dev libegl-mesa0 libopengl-dev libgl1-mesa-dri libgles-dev libosmesa6-dev libpng-dev ffmpeg"
  # faketime for the test that steps serve's wall clock
  [lcm]="liblcm-dev liblcm-bin faketime"
  # CycloneDDS 0.10.2 (the version unitree_sdk2 uses), C API and idlc, for the G1 bridge; iproute2 for its netns tests
  [dds]="cyclonedds-dev cyclonedds-tools iproute2"
  # Boost.Beast / Asio (header-only) for the web view's server; Chromium for its browser test (which also needs
  # Node.js and npm, not installed here: the machine's own; without them that test is skipped)
  [web]="libboost-dev chromium"
  [python]="python3-numpy python3-torch python3-regex python3-matplotlib libopenblas0-openmp"
)
groups=("$@")
[ ${#groups[@]} -eq 0 ] && groups=(all)
[ "${groups[0]}" = all ] && groups=(build mujoco lcm dds web python)

wanted=()
for g in "${groups[@]}"; do
  [ -n "${GROUP[$g]+x}" ] || { echo "setup-debian: unknown group '$g' (build, mujoco, lcm, dds, web, python, all)" >&2; exit 2; }
  for pkg in ${GROUP[$g]}; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || wanted+=("$pkg")
  done
done
[ ${#wanted[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -eq 0 ]; then SUDO=(); elif command -v sudo >/dev/null; then SUDO=(sudo); else
  echo "setup-debian: need root or sudo to install: ${wanted[*]}" >&2; exit 1
fi
echo "setup-debian: installing ${wanted[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq
"${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${wanted[@]}" >/dev/null
