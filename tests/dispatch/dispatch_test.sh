#!/usr/bin/env bash
# The dispatching pamor (PAMOR_CPU_DISPATCH=ON): the launcher picks the variant this CPU runs, every
# variant the CPU runs passes the model's self-test, a variant the CPU lacks is refused before it
# is loaded, and the same holds on CPUs emulated by qemu without AVX-512 (Haswell: AVX2 + FMA) and
# without AVX (Nehalem), where an instruction of a higher variant would be a SIGILL.
#
#   dispatch_test.sh PAMOR VARIANTS(comma-separated) MODEL_DIR AVX512_PROBE QEMU_X86_64 BUILD_DIR
set -uo pipefail
pamor=$1 variants=$2 model=$3 probe=$4 qemu=$5 build=$6
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
pass() { echo "ok:   $*"; }
has_variant() { [[ ",$variants," == *",$1,"* ]]; }

# What /proc/cpuinfo (the kernel's view, independent of the launcher's CPUID code) says this CPU runs.
flags=" $(grep -m1 '^flags' /proc/cpuinfo | cut -d: -f2) "
cpu_has() { for f in "$@"; do [[ "$flags" == *" $f "* ]] || return 1; done; }
cpu_runs() {
  case $1 in
    avx512-bf16) cpu_has avx2 fma avx512f avx512bw avx512cd avx512dq avx512vl avx512_vnni avx512_bf16 ;;
    avx512-vnni) cpu_has avx2 fma avx512f avx512bw avx512cd avx512dq avx512vl avx512_vnni ;;
    avx512) cpu_has avx2 fma avx512f avx512bw avx512cd avx512dq avx512vl ;;
    avx2-vnni) cpu_has avx2 fma avx_vnni ;;
    avx2) cpu_has avx2 fma ;;
    x86-64) true ;;
  esac
}
kernel_of() {
  case $1 in
    avx512-bf16) echo "panels32 avx512 (fp32 fma, bf16 vdpbf16ps, int8 vpdpbusd)" ;;
    avx512-vnni) echo "panels32 avx512 (fp32 fma, bf16 widened to fp32, int8 vpdpbusd)" ;;
    avx512) echo "panels32 avx512 (fp32 fma, bf16 widened to fp32, int8 vpmaddubsw)" ;;
    avx2-vnni) echo "panels16 avx2+fma (fp32 fma, bf16 widened to fp32, int8 avx-vnni vpdpbusd)" ;;
    avx2) echo "panels16 avx2+fma (fp32 fma, bf16 widened to fp32, int8 vpmaddubsw)" ;;
    x86-64) echo "rows (no panel kernel for this target)" ;;
  esac
}
best=""
for v in avx512-bf16 avx512-vnni avx512 avx2-vnni avx2 x86-64; do
  if has_variant $v && cpu_runs $v; then best=$v; break; fi
done

# run NAME EXPECTED_VARIANT [env/qemu prefix...]: pamor info --selftest through the launcher.
check_info() {
  local name=$1 expect=$2; shift 2
  local out rc
  out=$("$@" "$pamor" info --model "$model" --selftest 2>&1); rc=$?
  out=$(grep -v '^qemu-x86_64: warning' <<<"$out")
  if [ $rc -ne 0 ]; then fail "$name: exit $rc"; echo "$out" | tail -5; return; fi
  grep -q "^cpu        $expect (" <<<"$out" || { fail "$name: expected cpu variant $expect, got: $(grep '^cpu ' <<<"$out")"; return; }
  grep -qF "kernel     $(kernel_of "$expect")" <<<"$out" || { fail "$name: expected kernel $(kernel_of "$expect"), got: $(grep '^kernel' <<<"$out")"; return; }
  grep -q "^self-test  PASSED" <<<"$out" || { fail "$name: self-test did not pass: $(grep '^self-test' <<<"$out")"; return; }
  pass "$name: $(grep '^cpu ' <<<"$out" | cut -c12-); $(grep '^self-test' <<<"$out" | cut -c12-)"
}
# refuse NAME PATTERN [prefix...] (with PAMOR_CPU set by the caller): exit 2 and the message.
check_refused() {
  local name=$1 pattern=$2; shift 2
  local out rc
  out=$("$@" "$pamor" info --model "$model" 2>&1); rc=$?
  out=$(grep -v '^qemu-x86_64: warning' <<<"$out")
  if [ $rc -eq 2 ] && grep -q "$pattern" <<<"$out"; then pass "$name: refused: $out"; else fail "$name: exit $rc, output: $out"; fi
}

echo "variants compiled: $variants; this CPU (by /proc/cpuinfo) runs up to: $best"

# 1. Natively: the launcher's own choice, then every variant this CPU runs, forced.
check_info "native, chosen" "$best"
for v in ${variants//,/ }; do
  if cpu_runs $v; then check_info "native, PAMOR_CPU=$v" $v env PAMOR_CPU=$v
  else check_refused "native, PAMOR_CPU=$v (the CPU lacks it)" "which this CPU lacks" env PAMOR_CPU=$v; fi
done
check_refused "PAMOR_CPU=bogus" "is not a variant of this build" env PAMOR_CPU=bogus

# 2. Each module exports its entry and nothing else (module.map): no variant's code can stand in
#    for another's.
for so in "$(dirname "$pamor")"/pamor-cli-*.so; do
  exported=$(nm -D --defined-only "$so" | awk '{print $NF}' | sort | tr '\n' ' ')
  if [ "$exported" = "pamor_cli_main " ]; then pass "$(basename "$so") exports only pamor_cli_main"
  else fail "$(basename "$so") exports: $exported"; fi
done

# 3. A variant whose file is missing: the next one down, with a warning.
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp "$pamor" "$tmp/pamor"
cp "$(dirname "$pamor")/pamor-cli-x86-64.so" "$tmp/"
out=$("$tmp/pamor" info --model "$model" 2>&1); rc=$?
if [ "$best" != x86-64 ]; then
  if [ $rc -eq 0 ] && grep -q "pamor-cli-$best.so is missing" <<<"$out" && grep -q "^cpu        x86-64 (" <<<"$out"; then
    pass "only pamor-cli-x86-64.so present: warned about $best, ran x86-64"
  else fail "missing module: exit $rc: $(head -3 <<<"$out")"; fi
fi
rm "$tmp/pamor-cli-x86-64.so"
out=$("$tmp/pamor" info --model "$model" 2>&1); rc=$?
if [ $rc -eq 2 ] && grep -q "no variant of this build runs here" <<<"$out"; then pass "no module at all: refused"; else fail "no module: exit $rc: $out"; fi

# 4. Installed: bin/pamor finds its modules in lib/pamor.
if cmake --install "$build" --prefix "$tmp/prefix" >/dev/null 2>&1; then
  out=$("$tmp/prefix/bin/pamor" info --model "$model" --selftest 2>&1); rc=$?
  if [ $rc -eq 0 ] && grep -q "^cpu        $best (" <<<"$out" && grep -q "^self-test  PASSED" <<<"$out"; then
    pass "installed: $(ls "$tmp"/prefix/lib*/pamor | tr '\n' ' ')ran $best"
  else fail "installed: exit $rc: $(tail -3 <<<"$out")"; fi
else
  fail "cmake --install $build failed"
fi

# 5. int8 with and without VNNI, at each vector width: vpmaddubsw and vpdpbusd make the same exact
#    integer sums from the same panels and quantised inputs, and everything else is the same code,
#    so the two variants' int8 rollouts are byte for byte the same (and differ from fp32's: the int8
#    kernels really ran). AVX2: avx2 against avx2-vnni; AVX-512: avx512 against avx512-vnni and
#    avx512-bf16 (an int8 model has no bf16 weights), each pair where the build has both.
int8_model=""
gen() { env PAMOR_CPU=$1 "$pamor" generate --model "$2" --prompt "wave right hand" --valence 0.5 --arousal 0.5 \
          --seconds 1.2 --seed 7 --out "$3" >/dev/null 2>&1; }
same_int8() {
  local plain=$1 vnni=$2
  if ! has_variant $plain || ! has_variant $vnni || ! cpu_runs $vnni; then
    echo "SKIPPED: int8 $plain against $vnni (needs both variants and a CPU that runs $vnni)"
    return
  fi
  if [ -z "$int8_model" ]; then
    "$pamor" quantize --model "$model" --precision int8 --out "$tmp/int8" >/dev/null 2>&1 || { fail "pamor quantize --precision int8 failed"; return; }
    int8_model=$tmp/int8
  fi
  if gen $plain "$int8_model" "$tmp/$plain.csv" && gen $vnni "$int8_model" "$tmp/$vnni.csv" && gen $plain "$model" "$tmp/$plain-fp32.csv"; then
    if cmp -s "$tmp/$plain.csv" "$tmp/$vnni.csv" && ! cmp -s "$tmp/$plain.csv" "$tmp/$plain-fp32.csv"; then
      pass "int8 rollout: $plain (vpmaddubsw) and $vnni (vpdpbusd) byte-identical ($(wc -l < "$tmp/$plain.csv") lines), unlike fp32's"
    else fail "int8 rollout: $plain and $vnni differ ($(cmp "$tmp/$plain.csv" "$tmp/$vnni.csv" | head -1)), or equal fp32's"; fi
  else fail "int8 rollout: pamor generate failed ($plain / $vnni)"; fi
}
same_int8 avx2 avx2-vnni
same_int8 avx512 avx512-vnni
same_int8 avx512 avx512-bf16

# 6. Under qemu, on CPUs with fewer instructions than this one.
if [ -z "$qemu" ] || [ ! -x "$qemu" ]; then
  echo "SKIPPED: no qemu-x86_64 (apt-get install qemu-user): the variants were not run on a CPU without AVX-512 or AVX2"
  [ $fails -eq 0 ] && exit 77
  exit 1
fi
if "$qemu" -cpu Haswell "$probe" >/dev/null 2>&1; then
  fail "the AVX-512 probe ran under qemu -cpu Haswell: the emulated CPU does not lack AVX-512, so the checks below prove nothing"
else
  pass "the AVX-512 probe dies under qemu -cpu Haswell (exit $?): the emulated CPU really lacks AVX-512"
fi
for model_cpu in Haswell Nehalem; do
  case $model_cpu in Haswell) expect=avx2 ;; Nehalem) expect=x86-64 ;; esac
  has_variant $expect || continue
  q=("$qemu" -cpu $model_cpu)
  check_info "qemu -cpu $model_cpu, chosen" $expect "${q[@]}"
  for v in avx512-bf16 avx512-vnni avx512 avx2-vnni avx2; do
    [ $v = $expect ] && break
    has_variant $v && check_refused "qemu -cpu $model_cpu, PAMOR_CPU=$v" "which this CPU lacks" env PAMOR_CPU=$v "${q[@]}"
  done
done

echo "$fails failure(s)"
[ $fails -eq 0 ]
