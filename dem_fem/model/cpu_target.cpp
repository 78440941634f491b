#include "dem_fem/model/cpu_target.h"

#include "dem_fem/model/simd_clones.h"

namespace voidspan::dem {

namespace {

#if VOIDSPAN_HAS_SIMD_CLONES
// Function multiversions resolved by the same load-time dispatcher (ifunc) and priority
// rules as the kernels' target_clones: asking it is cheaper and surer than repeating
// its CPU tests.
__attribute__((target("default"))) const char* clone_in_use() { return "default"; }
__attribute__((target("avx2"))) const char* clone_in_use() { return "avx2"; }
__attribute__((target("avx512f"))) const char* clone_in_use() { return "avx512f"; }
#endif

const char* architecture() {
#if defined(__x86_64__)
  return "x86_64";
#elif defined(__aarch64__)
  return "aarch64";
#elif defined(__arm__)
  return "arm";
#elif defined(__powerpc64__)
  return "ppc64";
#elif defined(__riscv)
  return "riscv";
#else
  return "unknown architecture";
#endif
}

/// The widest vector extensions the baseline code was compiled for (a list, widest last).
std::string baseline_features() {
  std::string f;
  const auto add = [&f](const char* name) { f += f.empty() ? name : std::string(" ") + name; };
#if defined(__SSE2__)
  add("sse2");
#endif
#if defined(__AVX2__)
  add("avx2");
#endif
#if defined(__FMA__)
  add("fma");
#endif
#if defined(__AVX512F__)
  add("avx512f");
#endif
#if defined(__ARM_NEON)
  add("neon");
#endif
#if defined(__ARM_FEATURE_SVE)
  add("sve");
#endif
  return f.empty() ? "scalar" : f;
}

}  // namespace

std::string cpu_target_summary() {
  std::string s = std::string(architecture()) + ", baseline " + baseline_features() + "; ";
#if VOIDSPAN_HAS_SIMD_CLONES
  s += std::string("SIMD clones ") + VOIDSPAN_SIMD_CLONE_NAMES + "; this CPU runs " + clone_in_use();
#else
  s += "no SIMD clones";
#endif
  return s;
}

}  // namespace voidspan::dem
