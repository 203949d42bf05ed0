/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(erotate/spherocyl,ComputeERotateSpherocyl);
// clang-format on
#else

#ifndef LMP_COMPUTE_EROTATE_SPHEROCYL_H
#define LMP_COMPUTE_EROTATE_SPHEROCYL_H

#include "compute.h"

namespace LAMMPS_NS {

// Rotational kinetic energy 1/2 w.I.w of spherocylinders (scalar); vector: tumbling part and
// the part of the spin about the rod axis (rods with length > 0 only).
class ComputeERotateSpherocyl : public Compute {
 public:
  ComputeERotateSpherocyl(class LAMMPS *, int, char **);
  ~ComputeERotateSpherocyl() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 protected:
  class AtomVecSpherocyl *avec;
  void sum_energies(double &tumble, double &spin);
};

}    // namespace LAMMPS_NS

#endif
#endif
