// Runs one AVX-512 instruction and prints its result: on a CPU (or an emulated one) without
// AVX-512F it dies of SIGILL, which is what tests/dispatch/dispatch_test.sh checks it does under qemu.
#include <immintrin.h>

#include <cstdio>

int main(int argc, char**) {
  const __m512 a = _mm512_set1_ps(float(argc));
  const __m512 b = _mm512_add_ps(a, a);
  std::printf("%g\n", double(_mm512_reduce_add_ps(b)));
  return 0;
}
