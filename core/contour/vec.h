/* MC_VEC marks a hot, vectorisable loop's function: with GCC on x86-64 it is compiled
 * twice, for AVX2 and for the baseline, and the loader picks the one the processor
 * runs (target_clones, an ifunc). AVX2 alone, not FMA: both clones round every
 * operation as the plain C does, so the results are the same bits. Elsewhere, or with
 * MC_NO_CLONES defined, it is one plain build. Internal to core/contour. */
#ifndef MC_CONTOUR_VEC_H
#define MC_CONTOUR_VEC_H

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__) && !defined(MC_NO_CLONES)
#define MC_VEC __attribute__((target_clones("avx2", "default")))
#else
#define MC_VEC
#endif

#endif
