/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// CPU loops over atoms that GCC on x86-64 also compiles for AVX2 and AVX-512, picked at load
// time (build flags stay as they are), and inlined loop bodies. No FMA in the clones (-ffp-contract=off for the
// package): every clone gives the results of the scalar code bit for bit.

#ifndef LMP_SPHEROCYL_CLONES_H
#define LMP_SPHEROCYL_CLONES_H

#if defined(__GNUC__) && !defined(__clang__) && !defined(__INTEL_COMPILER) && \
    defined(__x86_64__) && !defined(__CUDACC__)
#define SPHEROCYL_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SPHEROCYL_CLONES
#endif

// the body of a hot loop written as a lambda (the pair loop): inlined into each loop that
// calls it, so that its captures live in registers
#if defined(__GNUC__)
#define SPHEROCYL_ALWAYS_INLINE __attribute__((always_inline))
#else
#define SPHEROCYL_ALWAYS_INLINE
#endif

#endif
