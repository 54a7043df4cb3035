// What the tool reports as the kernel it runs (pamor info, pamor bench, the LCM status and pamor g1):
// the Linear kernel its networks were compiled with and, in a dispatching build (launcher.cpp),
// which CPU variant of the tool the launcher chose and why.
#pragma once

#include <string>

#include "pamor/nn/kernel_hint.hpp"

namespace pamor::cli {

/// Set once by the module entry (main.cpp) before any command runs; empty in a tool built for one CPU.
inline std::string& cpu_variant_note() {
  static std::string note;
  return note;
}

/// "panels16 avx2+fma (...)", and in a dispatching build "; cpu variant avx2 (...), chosen at start-up ...".
inline std::string kernel_description() {
  std::string k = nn::linear_kernel_name();
  if (!cpu_variant_note().empty()) k += "; cpu variant " + cpu_variant_note();
  return k;
}

/// The "compile with -march=native" hint, where it applies: never in a dispatching build, whose
/// launcher already ran the fastest variant it has (or the one PAMOR_CPU asked for).
inline const char* kernel_hint() noexcept { return cpu_variant_note().empty() ? nn::faster_kernel_hint() : nullptr; }

}  // namespace pamor::cli
