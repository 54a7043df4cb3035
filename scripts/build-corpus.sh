#!/usr/bin/env bash
# Builds the training corpus from the datasets (docs/corpus.md). Does its own set-up.
#   scripts/build-corpus.sh --data DIR [--out DIR] [more options of python3 -m pamor_train.corpus]
# --data: the folder with the downloaded datasets (docs/corpus.md says where to get them);
# --out defaults to corpus (intermediate files, reused by later runs, in corpus-work/).
set -euo pipefail
cd "$(dirname "$0")/.."
data=
out=corpus
rest=()
while [ $# -gt 0 ]; do
  case "$1" in
    --data) data=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) rest+=("$1"); shift ;;
  esac
done
[ -n "$data" ] || { echo "build-corpus: give --data DIR, the folder holding the datasets (docs/corpus.md: where to get them)" >&2; exit 2; }
[ -d "$data" ] || { echo "build-corpus: no dataset folder '$data' (docs/corpus.md: where to get the data)" >&2; exit 1; }
data=$(cd "$data" && pwd)
mkdir -p "$(dirname "$out")"
out=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")

scripts/setup-debian.sh build mujoco python
[ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --target pamor -j"$(nproc)"
cd training
exec /usr/bin/python3 -m pamor_train.corpus --data "$data" --out "$out" --pamor ../build/tools/pamor \
  --threads "$(nproc)" --figure "$out/styles.png" "${rest[@]}"
