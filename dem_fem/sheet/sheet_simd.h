// SIMD clones of the sheet's element kernel: compiled for AVX-512, AVX2 and baseline
// x86-64, the CPU picks one at load time (GNU ifunc). The same mechanism as the contact
// kernels' VOIDSPAN_SIMD_CLONES (contacts/simd_clones.h), repeated here only because
// dem_fem/sheet/ may not include other engine folders while they are re-layered: unify
// then. Every clone gives the same bits: the kernel uses only +, -, *, /, sqrt and
// selects (correctly rounded in every ISA) and dem_fem builds with -ffp-contract=off.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && defined(__ELF__) && !defined(VOIDSPAN_NO_SIMD_CLONES)
#define VOIDSPAN_SHEET_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define VOIDSPAN_SHEET_SIMD_CLONES
#endif
