#!/usr/bin/env bash
# Runs the PyTorch and ONNX Runtime baselines for one preset and thread count and prints their JSON
# lines on stdout (progress and errors on stderr). `pamor bench --baselines` calls this.
#
#   bench/baselines/run.sh [--preset small|paper] [--threads N] [--reps K] [--warmup W]
#                          [--torch-variants eager,inference,trace[,bf16]] [--only torch|ort]
#                          [--blas openblas|openblas-pthread|reference|system] [--ort-spin 0|1]
#                          [--openblas-coretype auto|env|NAME] [--no-install]
#
# Setup, done here when missing (unless --no-install):
#   - OpenBLAS (OpenMP build, shares torch's libgomp): apt-get install libopenblas0-openmp (root or sudo -n)
#   - onnxruntime-node: npm install into bench/baselines/node_modules (git-ignored), with its CUDA
#     download step skipped (ONNXRUNTIME_NODE_INSTALL=skip; the CPU library is in the package)
#   - the ONNX models: export_onnx.py into $PAMOR_BASELINE_CACHE (default ~/.cache/pamor/baselines),
#     re-exported when export_onnx.py or the training modules change
# Exit status: 0 ok, 2 bad arguments, 3 something missing that could not be set up, 4 a baseline failed.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../.." && pwd)"
PY=/usr/bin/python3

preset=small threads=1 reps=20 warmup=3 variants=eager,inference,trace only="" blas=openblas spin=0 install=1
coretype=auto
usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --preset) preset="${2:?}"; shift 2 ;;
    --threads) threads="${2:?}"; shift 2 ;;
    --reps) reps="${2:?}"; shift 2 ;;
    --warmup) warmup="${2:?}"; shift 2 ;;
    --torch-variants) variants="${2:?}"; shift 2 ;;
    --only) only="${2:?}"; shift 2 ;;
    --blas) blas="${2:?}"; shift 2 ;;
    --ort-spin) spin="${2:?}"; shift 2 ;;
    --openblas-coretype) coretype="${2:?}"; shift 2 ;;
    --no-install) install=0; shift ;;
    -h|--help) usage ;;
    *) echo "run.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
case "$preset" in small|paper|tiny) ;; *) echo "run.sh: --preset small|paper|tiny" >&2; exit 2 ;; esac
case "$only" in ""|torch|ort) ;; *) echo "run.sh: --only torch|ort" >&2; exit 2 ;; esac
[[ "$threads" =~ ^[1-9][0-9]*$ && "$reps" =~ ^[1-9][0-9]*$ && "$warmup" =~ ^[0-9]+$ ]] \
  || { echo "run.sh: --threads and --reps must be positive integers, --warmup >= 0" >&2; exit 2; }

say() { echo "run.sh: $*" >&2; }
missing() { say "MISSING: $*"; exit 3; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then sudo -n "$@"
  else return 1; fi
}

# --- Python + torch ---------------------------------------------------------------------------
[ -x "$PY" ] || missing "$PY (Debian's python3; apt-get install python3-torch python3-numpy)"
"$PY" -c "import torch, numpy" 2>/dev/null \
  || missing "torch/numpy for $PY (apt-get install python3-torch python3-numpy)"

# --- OpenBLAS ---------------------------------------------------------------------------------
declare -A BLAS_PKG=([openblas]=libopenblas0-openmp [openblas-pthread]=libopenblas0-pthread [reference]=libblas3)
declare -A BLAS_DIR=([openblas]=openblas-openmp [openblas-pthread]=openblas-pthread [reference]=blas)
if [ "$only" != ort ] && [ "$blas" != system ]; then
  [ -n "${BLAS_PKG[$blas]+x}" ] || { say "--blas openblas|openblas-pthread|reference|system"; exit 2; }
  lib="/usr/lib/x86_64-linux-gnu/${BLAS_DIR[$blas]}/libblas.so.3"
  if [ ! -e "$lib" ]; then
    [ "$install" = 1 ] || missing "$lib (apt-get install ${BLAS_PKG[$blas]})"
    say "installing ${BLAS_PKG[$blas]} with apt-get"
    export DEBIAN_FRONTEND=noninteractive
    { as_root apt-get install -y -qq --no-install-recommends "${BLAS_PKG[$blas]}" >&2 \
      || { as_root apt-get update -qq >&2 && as_root apt-get install -y -qq --no-install-recommends "${BLAS_PKG[$blas]}" >&2; }; } \
      || missing "$lib: could not apt-get install ${BLAS_PKG[$blas]} (needs root or passwordless sudo)"
    [ -e "$lib" ] || missing "$lib after installing ${BLAS_PKG[$blas]}"
  fi
fi

# --- Node + onnxruntime-node ------------------------------------------------------------------
if [ "$only" != torch ]; then
  command -v node >/dev/null || missing "node (Node.js >= 18; apt-get install nodejs npm)"
  if ! (cd "$HERE" && node -e "require('onnxruntime-node')" 2>/dev/null); then
    [ "$install" = 1 ] || missing "onnxruntime-node in $HERE/node_modules (cd $HERE && ONNXRUNTIME_NODE_INSTALL=skip npm install)"
    command -v npm >/dev/null || missing "npm (to install onnxruntime-node)"
    say "installing onnxruntime-node into $HERE/node_modules"
    (cd "$HERE" && ONNXRUNTIME_NODE_INSTALL=skip npm install --no-audit --no-fund --loglevel=error >&2) \
      || missing "onnxruntime-node: npm install failed in $HERE (is the npm registry reachable?)"
    (cd "$HERE" && node -e "require('onnxruntime-node')" 2>/dev/null) \
      || missing "onnxruntime-node installed but does not load (cd $HERE && node -e \"require('onnxruntime-node')\")"
  fi
fi

export OMP_NUM_THREADS="$threads" OPENBLAS_NUM_THREADS="$threads" MKL_NUM_THREADS="$threads"

# --- ONNX export (cached outside the repository) ----------------------------------------------
if [ "$only" != torch ]; then
  cache="${PAMOR_BASELINE_CACHE:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/pamor/baselines}"
  models="$cache/onnx-$preset-seed7"
  stamp=$(cd "$REPO" && cat bench/baselines/export_onnx.py training/pamor_train/{config,prior,mvae,transformer,diffusion,generate,randomize}.py \
          | sha256sum | cut -c1-16)
  if [ ! -f "$models/meta.json" ] || [ "$(cat "$models/stamp" 2>/dev/null)" != "$stamp" ]; then
    say "exporting the $preset models to $models"
    rm -rf "$models" && mkdir -p "$models"
    "$PY" -W ignore "$HERE/export_onnx.py" --preset "$preset" --seed 7 --out "$models" >&2 \
      || { say "FAILED: export_onnx.py"; exit 4; }
    echo "$stamp" > "$models/stamp"
  fi
fi

# --- run, one after the other (the cores are what is measured) --------------------------------
status=0
if [ "$only" != ort ]; then
  say "torch: preset $preset, $threads thread(s), variants $variants, $reps reps"
  "$PY" -W ignore "$HERE/torch_baseline.py" --preset "$preset" --threads "$threads" --reps "$reps" \
    --warmup "$warmup" --variants "$variants" --blas "$blas" --openblas-coretype "$coretype" --seed 7 || { say "FAILED: torch_baseline.py"; status=4; }
fi
if [ "$only" != torch ]; then
  say "onnxruntime: preset $preset, $threads thread(s), spinning $spin, $reps reps"
  (cd "$HERE" && node ort_baseline.js --model "$models" --threads "$threads" --reps "$reps" \
    --warmup "$warmup" --spin "$spin") || { say "FAILED: ort_baseline.js"; status=4; }
fi
exit $status
