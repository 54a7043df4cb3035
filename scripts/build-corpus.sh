#!/usr/bin/env bash
# Builds the training corpus from the datasets (docs/corpus.md). Does its own set-up.
#   scripts/build-corpus.sh [--data DIR] [--out DIR] [more options of python3 -m pamor_train.corpus]
# DIR defaults: --data ../shared/data (the team's copy; users point it at their downloads),
# --out corpus (intermediate files, reused by later runs, in corpus-work/).
set -euo pipefail
cd "$(dirname "$0")/.."
data=../shared/data
out=corpus
rest=()
while [ $# -gt 0 ]; do
  case "$1" in
    --data) data=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) rest+=("$1"); shift ;;
  esac
done
[ -d "$data" ] || { echo "build-corpus: no dataset folder '$data' (see docs/corpus.md: where to get the data)" >&2; exit 1; }
data=$(cd "$data" && pwd)
mkdir -p "$(dirname "$out")"
out=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")

scripts/setup-debian.sh build mujoco python
[ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --target pamor -j"$(nproc)"
cd training
exec /usr/bin/python3 -m pamor_train.corpus --data "$data" --out "$out" --pamor ../build/tools/pamor \
  --threads "$(nproc)" --figure "$out/styles.png" "${rest[@]}"
