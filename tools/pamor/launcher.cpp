// pamor, as built with PAMOR_CPU_DISPATCH=ON (x86-64): a launcher that picks, at start-up, the
// fastest variant of the tool this CPU runs, loads it and hands it the command line.
//
// Each variant (pamor-cli-<name>.so: the whole tool, compiled with that variant's flags from
// cmake/PamorCpuVariants.cmake) keeps every symbol it defines to itself (pamor/module.map), so the
// header-only core, Eigen and the standard library's inline code compiled for AVX-512 in one
// variant can never stand in for another variant's copy. This file is compiled for the x86-64
// baseline and uses nothing else, so it runs on any x86-64 CPU.
//
//   PAMOR_CPU=<variant>   run that variant (refused, exit 2, if the CPU lacks what it needs)
//
// The modules are looked for beside this program (the build tree) and in PAMOR_MODULE_RELDIR from
// it (an install: ../lib/pamor). A variant whose file is missing is skipped with a warning.
#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cpu_variants.hpp"

#ifndef PAMOR_CPU_VARIANT_LIST
#error "PAMOR_CPU_VARIANT_LIST (the compiled variants, comma-separated) is set by tools/CMakeLists.txt"
#endif
#ifndef PAMOR_MODULE_RELDIR
#define PAMOR_MODULE_RELDIR "../lib/pamor"
#endif

namespace {

using pamor::cli::CpuVariant;

using Entry = int (*)(int, char**, const char*);

std::vector<const CpuVariant*> compiled_variants() {
  const std::string list = PAMOR_CPU_VARIANT_LIST;
  std::vector<const CpuVariant*> out;
  for (const CpuVariant& v : pamor::cli::kCpuVariants)  // fastest first, whatever the list's order
    if (("," + list + ",").find("," + std::string(v.name) + ",") != std::string::npos) out.push_back(&v);
  return out;
}

std::string program_dir() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string path(buf, std::size_t(n));
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

/// The module file of variant v, or "" when neither place has it.
std::string module_path(const std::string& dir, const CpuVariant& v) {
  const std::string file = std::string("pamor-cli-") + v.name + ".so";
  for (const std::string& p : {dir + "/" + file, dir + "/" PAMOR_MODULE_RELDIR "/" + file})
    if (access(p.c_str(), R_OK) == 0) return p;
  return "";
}

std::string names(const std::vector<const CpuVariant*>& vs) {
  std::string out;
  for (const CpuVariant* v : vs) out += (out.empty() ? "" : ", ") + std::string(v->name);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const pamor::cli::CpuFeatures cpu = pamor::cli::detect_cpu();
  const std::vector<const CpuVariant*> compiled = compiled_variants();
  const std::string dir = program_dir();

  const CpuVariant* chosen = nullptr;
  std::string path, note;
  if (const char* forced = std::getenv("PAMOR_CPU"); forced && *forced) {
    chosen = pamor::cli::find_cpu_variant(forced);
    bool in_build = false;
    for (const CpuVariant* v : compiled) in_build = in_build || v == chosen;
    if (!chosen || !in_build) {
      std::fprintf(stderr, "pamor: PAMOR_CPU=%s is not a variant of this build (it has %s)\n", forced, names(compiled).c_str());
      return 2;
    }
    if (const std::string missing = pamor::cli::missing_features(*chosen, cpu); !missing.empty()) {
      std::fprintf(stderr, "pamor: PAMOR_CPU=%s needs %s, which this CPU lacks (it has: %s)\n", forced, missing.c_str(),
                   pamor::cli::feature_names(cpu).c_str());
      return 2;
    }
    path = module_path(dir, *chosen);
    if (path.empty()) {
      std::fprintf(stderr, "pamor: PAMOR_CPU=%s: pamor-cli-%s.so is in neither %s nor %s/%s\n", forced, forced, dir.c_str(), dir.c_str(),
                   PAMOR_MODULE_RELDIR);
      return 2;
    }
    note = std::string(chosen->name) + " (" + chosen->isa + "), set by PAMOR_CPU";
  } else {
    std::string passed_over;  // faster variants this CPU lacks features for
    for (const CpuVariant* v : compiled) {
      if (const std::string missing = pamor::cli::missing_features(*v, cpu); !missing.empty()) {
        passed_over += std::string(passed_over.empty() ? "" : "; ") + v->name + " needs " + missing;
        continue;
      }
      path = module_path(dir, *v);
      if (path.empty()) {
        std::fprintf(stderr, "pamor: warning: pamor-cli-%s.so is missing from %s (and %s/%s); trying a slower variant\n", v->name,
                     dir.c_str(), dir.c_str(), PAMOR_MODULE_RELDIR);
        continue;
      }
      chosen = v;
      break;
    }
    if (!chosen) {
      std::fprintf(stderr, "pamor: no variant of this build runs here (compiled: %s; this CPU has: %s)\n", names(compiled).c_str(),
                   pamor::cli::feature_names(cpu).c_str());
      return 2;
    }
    note = std::string(chosen->name) + " (" + chosen->isa + "), chosen at start-up from the CPU";
    if (!passed_over.empty()) note += " (" + passed_over + ")";
  }

  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!module) {
    std::fprintf(stderr, "pamor: cannot load %s: %s\n", path.c_str(), dlerror());
    return 1;
  }
  const auto entry = reinterpret_cast<Entry>(dlsym(module, "pamor_cli_main"));
  if (!entry) {
    std::fprintf(stderr, "pamor: %s is not a pamor module (no pamor_cli_main)\n", path.c_str());
    return 1;
  }
  return entry(argc, argv, note.c_str());  // the module stays loaded until the process exits
}
