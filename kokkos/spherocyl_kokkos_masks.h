/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

// Data masks for the per-atom fields that LAMMPS's AtomKokkos does not have (the quaternion
// and the rod length live in AtomVecSpherocylKokkos). Bits unused by atom_masks.h's standard
// and granular sets (DPD-REACT's 0x04000000 and below are avoided too).

#ifndef LMP_SPHEROCYL_KOKKOS_MASKS_H
#define LMP_SPHEROCYL_KOKKOS_MASKS_H

#include "atom_masks.h"

#define SPHEROCYL_QUAT_MASK    0x08000000
#define SPHEROCYL_LENGTH_MASK  0x10000000

// shape data that travel with ghosts at borders, never per step
#define SPHEROCYL_SHAPE_MASK   (RADIUS_MASK | RMASS_MASK | SPHEROCYL_LENGTH_MASK)

#endif
