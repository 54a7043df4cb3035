// The CPU variants a dispatching pamor can be built in (CMake: PAMOR_CPU_DISPATCH, PAMOR_CPU_VARIANTS;
// docs/performance.md "One x86-64 binary for every CPU"), and which of them this CPU runs.
//
//   const CpuFeatures cpu = detect_cpu();          // CPUID and XGETBV, nothing else
//   const CpuVariant* v = find_cpu_variant("avx2");
//   std::string missing = missing_features(*v, cpu);   // empty: this CPU runs it
//
// The flags each variant is compiled with live in cmake/PamorCpuVariants.cmake; the features here
// are what those flags let the compiler use, so a variant is only ever loaded where every one of
// them is present (and the operating system saves the registers they need). The dispatch tests run
// the variants under qemu on CPUs that lack the higher ones, where an instruction missing from this
// list would be a SIGILL.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace pamor::cli {

enum CpuFeature : std::uint32_t {
  kSse2 = 1u << 0,
  kAvx2 = 1u << 1,
  kFma = 1u << 2,
  kAvx512f = 1u << 3,
  kAvx512bw = 1u << 4,
  kAvx512cd = 1u << 5,
  kAvx512dq = 1u << 6,
  kAvx512vl = 1u << 7,
  kAvx512vnni = 1u << 8,
  kAvx512bf16 = 1u << 9,
  kAvxvnni = 1u << 10,  ///< AVX-VNNI: the VEX-encoded (256-bit) vpdpbusd, without AVX-512
};

struct CpuFeatureName {
  CpuFeature feature;
  const char* name;
};
inline constexpr CpuFeatureName kCpuFeatureNames[] = {
    {kSse2, "sse2"},         {kAvx2, "avx2"},         {kFma, "fma"},
    {kAvx512f, "avx512f"},   {kAvx512bw, "avx512bw"}, {kAvx512cd, "avx512cd"},
    {kAvx512dq, "avx512dq"}, {kAvx512vl, "avx512vl"}, {kAvx512vnni, "avx512vnni"},
    {kAvx512bf16, "avx512bf16"}, {kAvxvnni, "avxvnni"},
};

using CpuFeatures = std::uint32_t;

struct CpuVariant {
  const char* name;      ///< as in PAMOR_CPU_VARIANTS and the module's file name
  const char* isa;       ///< in words, for messages
  CpuFeatures requires;  ///< every feature its compile flags allow the compiler to use
};

/// Every variant, fastest first: the launcher takes the first one compiled that the CPU runs. A
/// variant whose requirements include another's always comes before it; avx512 and avx2-vnni need
/// different things (Ice Lake and Zen 4 have AVX-512 without AVX-VNNI, Alder Lake the reverse), and
/// a CPU with both runs avx512's wider panels. avx512-vnni is Cascade Lake, Ice Lake and Tiger Lake:
/// AVX-512 VNNI (int8 panels on vpdpbusd) without BF16.
inline constexpr CpuVariant kCpuVariants[] = {
    {"avx512-bf16", "AVX-512 F/BW/CD/DQ/VL with VNNI and BF16",
     kSse2 | kAvx2 | kFma | kAvx512f | kAvx512bw | kAvx512cd | kAvx512dq | kAvx512vl | kAvx512vnni | kAvx512bf16},
    {"avx512-vnni", "AVX-512 F/BW/CD/DQ/VL with VNNI",
     kSse2 | kAvx2 | kFma | kAvx512f | kAvx512bw | kAvx512cd | kAvx512dq | kAvx512vl | kAvx512vnni},
    {"avx512", "AVX-512 F/BW/CD/DQ/VL", kSse2 | kAvx2 | kFma | kAvx512f | kAvx512bw | kAvx512cd | kAvx512dq | kAvx512vl},
    {"avx2-vnni", "AVX2, FMA and AVX-VNNI", kSse2 | kAvx2 | kFma | kAvxvnni},
    {"avx2", "AVX2 and FMA", kSse2 | kAvx2 | kFma},
    {"x86-64", "SSE2, the x86-64 baseline", kSse2},
};

inline const CpuVariant* find_cpu_variant(const char* name) noexcept {
  for (const CpuVariant& v : kCpuVariants)
    if (!std::strcmp(v.name, name)) return &v;
  return nullptr;
}

/// The features of the CPU this runs on that the operating system also enables (AVX and AVX-512
/// need the OS to save their registers: XCR0, read with XGETBV).
inline CpuFeatures detect_cpu() noexcept {
  CpuFeatures f = 0;
#if defined(__x86_64__) || defined(__i386__)
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (!__get_cpuid(1, &a, &b, &c, &d)) return f;
  if (d & (1u << 26)) f |= kSse2;
  const bool osxsave = c & (1u << 27), avx = c & (1u << 28), fma = c & (1u << 12);
  std::uint64_t xcr0 = 0;
  if (osxsave) {
    unsigned lo = 0, hi = 0;
    __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
    xcr0 = (std::uint64_t(hi) << 32) | lo;
  }
  const bool os_avx = (xcr0 & 0x6) == 0x6;             // XMM and YMM state
  const bool os_avx512 = os_avx && (xcr0 & 0xE0) == 0xE0;  // opmask, ZMM_Hi256, Hi16_ZMM
  if (!avx || !os_avx) return f;
  if (fma) f |= kFma;
  if (__get_cpuid_count(7, 0, &a, &b, &c, &d)) {
    if (b & (1u << 5)) f |= kAvx2;
    const std::uint32_t max_sub = a;  // leaf 7's highest sub-leaf
    unsigned a1 = 0, b1 = 0, c1 = 0, d1 = 0;
    const bool leaf71 = max_sub >= 1 && __get_cpuid_count(7, 1, &a1, &b1, &c1, &d1);
    if (leaf71 && (a1 & (1u << 4))) f |= kAvxvnni;
    if (os_avx512) {
      if (b & (1u << 16)) f |= kAvx512f;
      if (b & (1u << 17)) f |= kAvx512dq;
      if (b & (1u << 28)) f |= kAvx512cd;
      if (b & (1u << 30)) f |= kAvx512bw;
      if (b & (1u << 31)) f |= kAvx512vl;
      if (c & (1u << 11)) f |= kAvx512vnni;
      if (leaf71 && (a1 & (1u << 5))) f |= kAvx512bf16;
    }
  }
#endif
  return f;
}

/// The features variant v needs that cpu lacks, space-separated (empty: cpu runs v).
inline std::string missing_features(const CpuVariant& v, CpuFeatures cpu) {
  std::string out;
  for (const CpuFeatureName& n : kCpuFeatureNames)
    if ((v.requires & n.feature) && !(cpu & n.feature)) out += (out.empty() ? "" : " ") + std::string(n.name);
  return out;
}

/// cpu's features by name, space-separated.
inline std::string feature_names(CpuFeatures cpu) {
  std::string out;
  for (const CpuFeatureName& n : kCpuFeatureNames)
    if (cpu & n.feature) out += (out.empty() ? "" : " ") + std::string(n.name);
  return out;
}

}  // namespace pamor::cli
