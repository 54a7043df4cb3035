// The dispatching launcher's view of the CPU (tools/pamor/cpu_variants.hpp): CPUID and XGETBV
// against what the Linux kernel reports in /proc/cpuinfo, and the variant table's rules on
// hand-made feature sets.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "cpu_variants.hpp"

namespace cli = pamor::cli;

namespace {

std::set<std::string> proc_cpuinfo_flags() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("flags", 0) == 0) {
      std::istringstream words(line.substr(line.find(':') + 1));
      std::set<std::string> out;
      for (std::string w; words >> w;) out.insert(w);
      return out;
    }
  return {};
}

}  // namespace

TEST(CpuVariants, DetectionAgreesWithTheKernelsFlags) {
  const std::set<std::string> flags = proc_cpuinfo_flags();
  if (flags.empty()) GTEST_SKIP() << "no flags line in /proc/cpuinfo";
  // The kernel lists a feature only where the OS enables its registers, as detect_cpu() does.
  const struct {
    cli::CpuFeature feature;
    const char* flag;
  } names[] = {{cli::kSse2, "sse2"},         {cli::kAvx2, "avx2"},         {cli::kFma, "fma"},
               {cli::kAvx512f, "avx512f"},   {cli::kAvx512bw, "avx512bw"}, {cli::kAvx512cd, "avx512cd"},
               {cli::kAvx512dq, "avx512dq"}, {cli::kAvx512vl, "avx512vl"}, {cli::kAvx512vnni, "avx512_vnni"},
               {cli::kAvx512bf16, "avx512_bf16"}, {cli::kAvxvnni, "avx_vnni"}};
  const cli::CpuFeatures cpu = cli::detect_cpu();
  for (const auto& n : names) EXPECT_EQ((cpu & n.feature) != 0, flags.count(n.flag) == 1) << n.flag;
  std::printf("this CPU: %s\n", cli::feature_names(cpu).c_str());
}

TEST(CpuVariants, AVariantComesBeforeEveryOneItIncludes) {
  // Fastest first: a variant whose requirements include another's comes before it, so the launcher
  // never takes a lesser variant when a greater one runs; avx512 and avx2-vnni need different
  // things. Every variant runs the x86-64 one, which is last.
  const std::size_t n = sizeof cli::kCpuVariants / sizeof cli::kCpuVariants[0];
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const cli::CpuFeatures a = cli::kCpuVariants[i].requires, b = cli::kCpuVariants[j].requires;
      EXPECT_FALSE((a & b) == a && a != b) << cli::kCpuVariants[j].name << " needs more than " << cli::kCpuVariants[i].name;
      EXPECT_EQ(b & cli::kSse2, cli::CpuFeatures(cli::kSse2)) << cli::kCpuVariants[j].name;
    }
  EXPECT_STREQ(cli::kCpuVariants[n - 1].name, "x86-64");
  EXPECT_EQ(cli::kCpuVariants[n - 1].requires, cli::CpuFeatures(cli::kSse2));
}

/// The launcher's rule: the first variant of the table whose every feature the CPU has.
static const char* first_runnable(cli::CpuFeatures cpu) {
  for (const cli::CpuVariant& v : cli::kCpuVariants)
    if (cli::missing_features(v, cpu).empty()) return v.name;
  return "none";
}

TEST(CpuVariants, EachKnownCpuGetsItsBestVariant) {
  const cli::CpuFeatures haswell = cli::kSse2 | cli::kAvx2 | cli::kFma;
  const cli::CpuFeatures alder_lake = haswell | cli::kAvxvnni;
  const cli::CpuFeatures skylake_x = haswell | cli::kAvx512f | cli::kAvx512bw | cli::kAvx512cd | cli::kAvx512dq | cli::kAvx512vl;
  const cli::CpuFeatures zen4 = skylake_x | cli::kAvx512vnni | cli::kAvx512bf16;  // no AVX-VNNI
  const cli::CpuFeatures zen5 = zen4 | cli::kAvxvnni;
  EXPECT_STREQ(first_runnable(cli::kSse2), "x86-64");
  EXPECT_STREQ(first_runnable(haswell), "avx2");
  EXPECT_STREQ(first_runnable(alder_lake), "avx2-vnni");
  EXPECT_STREQ(first_runnable(skylake_x), "avx512");
  EXPECT_STREQ(first_runnable(skylake_x | cli::kAvxvnni), "avx512");
  const cli::CpuFeatures icelake = skylake_x | cli::kAvx512vnni;  // and Cascade Lake, Tiger Lake
  EXPECT_STREQ(first_runnable(icelake), "avx512-vnni");
  EXPECT_STREQ(first_runnable(zen4), "avx512-bf16");
  EXPECT_STREQ(first_runnable(zen5), "avx512-bf16");
  EXPECT_EQ(cli::missing_features(*cli::find_cpu_variant("avx2-vnni"), haswell), "avxvnni");
}

TEST(CpuVariants, MissingFeaturesAreNamed) {
  const cli::CpuVariant* avx2 = cli::find_cpu_variant("avx2");
  const cli::CpuVariant* bf16 = cli::find_cpu_variant("avx512-bf16");
  ASSERT_NE(avx2, nullptr);
  ASSERT_NE(bf16, nullptr);
  EXPECT_EQ(cli::find_cpu_variant("avx3"), nullptr);
  const cli::CpuFeatures haswell = cli::kSse2 | cli::kAvx2 | cli::kFma;
  EXPECT_EQ(cli::missing_features(*avx2, haswell), "");
  EXPECT_EQ(cli::missing_features(*avx2, cli::kSse2 | cli::kAvx2), "fma");  // AVX2 without FMA: not enough
  EXPECT_EQ(cli::missing_features(*bf16, haswell), "avx512f avx512bw avx512cd avx512dq avx512vl avx512vnni avx512bf16");
  const cli::CpuFeatures icelake = haswell | cli::kAvx512f | cli::kAvx512bw | cli::kAvx512cd | cli::kAvx512dq |
                                   cli::kAvx512vl | cli::kAvx512vnni;  // VNNI, no BF16
  EXPECT_EQ(cli::missing_features(*bf16, icelake), "avx512bf16");
  EXPECT_EQ(cli::missing_features(*cli::find_cpu_variant("avx512"), icelake), "");
  EXPECT_EQ(cli::feature_names(haswell), "sse2 avx2 fma");
}
