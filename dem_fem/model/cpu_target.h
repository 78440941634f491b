// What the engine's build assumed about the CPU (issue 14, "Portability"), for
// `voidspan --version`: the target architecture, the vector extensions the baseline
// code may use (the compiler's predefined macros under the flags dem_fem was built
// with: none beyond the architecture's baseline unless a -march says so), the SIMD
// clones compiled in (simd_clones.h), and the clone this CPU runs.
#pragma once

#include <string>

namespace voidspan::dem {

/// For example "x86_64, baseline sse2; SIMD clones avx512f, avx2, default; this CPU runs
/// avx512f" or "aarch64, baseline neon; no SIMD clones".
std::string cpu_target_summary();

}  // namespace voidspan::dem
