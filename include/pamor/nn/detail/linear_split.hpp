// How a Linear's output rows are shared out over a ThreadPool (every kernel in linear_kernel*.hpp).
//
//   run_output_rows<WeightBytes, Out, Block>([&](std::size_t begin, std::size_t end) noexcept { ... }, pool);
//
// A W of at least kParallelMinBytes is cut into chunks of consecutive output rows (a multiple of
// the kernel's Block of weight rows), claimed by the pool's threads, the caller included; each
// streams its own rows of W against the shared, already prepared inputs. Every output element is
// still one thread's dot product in the same order, so results are bit-identical to one thread.
// Without a pool (or with a pool of 1) the rows are simply run on the caller.
#pragma once

#include <algorithm>
#include <cstddef>
#include <type_traits>

#include "pamor/nn/thread_pool.hpp"

namespace pamor::nn::simd {

/// Below this many weight bytes a Linear runs on the calling thread alone: handing work over and
/// waiting for it costs about a microsecond, a 128 KiB matrix takes ~10 us to stream.
inline constexpr std::size_t kParallelMinBytes = 128 * 1024;

#if defined(__GNUC__) || defined(__clang__)
#define PAMOR_NN_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define PAMOR_NN_NOINLINE __declspec(noinline)
#else
#define PAMOR_NN_NOINLINE
#endif

// The row loops of the panel kernels must be unrolled for their accumulators to stay in
// registers; GCC does not do it on its own for 10 rows.
#if defined(__GNUC__) && !defined(__clang__)
#define PAMOR_NN_UNROLL _Pragma("GCC unroll 16")
#elif defined(__clang__)
#define PAMOR_NN_UNROLL _Pragma("unroll")
#else
#define PAMOR_NN_UNROLL
#endif

/// Rows split into blocks of at most Block that differ by at most one row (11 = 6 + 5, not 10 + 1:
/// a lone row would be one dependency chain, latency-bound): f(rows_in_block, first_row).
template <std::size_t Rows, std::size_t Block, class F> inline void for_row_blocks_of(F&& f) noexcept {
  constexpr std::size_t kBlocks = (Rows + Block - 1) / Block;
  constexpr std::size_t kSmall = Rows / kBlocks, kLarge = Rows % kBlocks;
  std::size_t first = 0;
  for (std::size_t b = 0; b < kLarge; ++b, first += kSmall + 1) f(std::integral_constant<std::size_t, kSmall + 1>{}, first);
  for (std::size_t b = kLarge; b < kBlocks; ++b, first += kSmall) f(std::integral_constant<std::size_t, kSmall>{}, first);
}

/// The one compiled copy of rows(begin, end) that the caller and the workers all run. Inlined at
/// two call sites (serial and pooled), the compiler is free to compile the copies differently
/// (contracting a * b + c into an FMA in one and not the other, say): ThreadsGiveTheSameBits
/// caught outputs 1 ulp apart that way, so both paths call this.
template <class Rows> PAMOR_NN_NOINLINE void run_rows(const Rows& rows, std::size_t begin, std::size_t end) noexcept {
  rows(begin, end);
}

template <class Rows> struct SplitJob {
  const Rows* rows;
  std::size_t chunk_rows;
  std::size_t out;
  static void task(void* self, std::size_t item) noexcept {
    const auto& job = *static_cast<const SplitJob*>(self);
    const std::size_t begin = item * job.chunk_rows;
    run_rows(*job.rows, begin, std::min(job.out, begin + job.chunk_rows));
  }
};

/// rows(begin, end) over [0, Out), split over the pool when W (WeightBytes) is worth it.
template <std::size_t WeightBytes, std::size_t Out, std::size_t Block, class Rows>
inline void run_output_rows(const Rows& rows, ThreadPool* pool) noexcept {
  constexpr bool kWorthIt = WeightBytes >= kParallelMinBytes && Out >= 4 * Block;
  if constexpr (kWorthIt) {
    if (pool && pool->threads() > 1) {
      // About four chunks per thread, so a thread that starts late is made up for by the others.
      const std::size_t chunks = 4 * pool->threads();
      const std::size_t per = std::max<std::size_t>(Block, ((Out + chunks - 1) / chunks + Block - 1) / Block * Block);
      SplitJob<Rows> job{&rows, per, Out};
      pool->run((Out + per - 1) / per, &SplitJob<Rows>::task, &job);
      return;
    }
  } else {
    (void)pool;
  }
  run_rows(rows, 0, Out);
}

}  // namespace pamor::nn::simd
