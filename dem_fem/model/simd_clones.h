// Kernels marked VOIDSPAN_SIMD_CLONES are compiled for AVX-512, AVX2 and baseline x86-64
// and the CPU picks one once, at load time (GNU ifunc): the binary stays portable while
// the packed contact loops use the widest vectors the machine has. Every clone gives
// bitwise the same result: the loops use only +, -, *, /, sqrt and selects, which are
// correctly rounded in every ISA, and FMA contraction is off for dem_fem
// (-ffp-contract=off in dem_fem/CMakeLists.txt).
//
// Only on x86-64 (with an ELF toolchain, for ifunc): on other CPUs, or with
// VOIDSPAN_NO_SIMD_CLONES (CMake option VOIDSPAN_SIMD_CLONES=OFF), the kernels are the
// baseline code, which the compiler vectorises for the target's own vectors (NEON on
// aarch64). cpu_target.h reports which case a build is.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && defined(__ELF__) && !defined(VOIDSPAN_NO_SIMD_CLONES)
#define VOIDSPAN_HAS_SIMD_CLONES 1
// The two lists name the same clones: the attribute needs separate literals.
#define VOIDSPAN_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#define VOIDSPAN_SIMD_CLONE_NAMES "avx512f, avx2, default"
#else
#define VOIDSPAN_HAS_SIMD_CLONES 0
#define VOIDSPAN_SIMD_CLONES
#define VOIDSPAN_SIMD_CLONE_NAMES ""
#endif
