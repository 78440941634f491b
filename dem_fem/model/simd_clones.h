// Kernels marked VOIDSPAN_SIMD_CLONES are compiled for AVX-512, AVX2 and baseline x86-64
// and the CPU picks one once, at load time (GNU ifunc): the binary stays portable while
// the packed contact loops use the widest vectors the machine has. Every clone gives
// bitwise the same result: the loops use only +, -, *, /, sqrt and selects, which are
// correctly rounded in every ISA, and FMA contraction is off for dem_fem
// (-ffp-contract=off in dem_fem/CMakeLists.txt).
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && defined(__ELF__) && !defined(VOIDSPAN_NO_SIMD_CLONES)
#define VOIDSPAN_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define VOIDSPAN_SIMD_CLONES
#endif
