/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Marks the small physics kernels so that the same code runs on the host (CPU styles)
// and inside Kokkos kernels (/kk styles). Without Kokkos it is a plain inline.

#ifndef LMP_SPHEROCYL_INLINE_H
#define LMP_SPHEROCYL_INLINE_H

// (code that sees LMP_KOKKOS but not the Kokkos headers, e.g. the tests, gets plain inline)
#if (defined(SPHEROCYL_KOKKOS) || defined(LMP_KOKKOS)) && __has_include(<Kokkos_Macros.hpp>)
#include <Kokkos_Macros.hpp>
#define SPHEROCYL_INLINE KOKKOS_INLINE_FUNCTION
#else
#define SPHEROCYL_INLINE inline
#endif

#endif
