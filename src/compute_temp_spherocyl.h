/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(temp/spherocyl,ComputeTempSpherocyl);
// clang-format on
#else

#ifndef LMP_COMPUTE_TEMP_SPHEROCYL_H
#define LMP_COMPUTE_TEMP_SPHEROCYL_H

#include "compute.h"

namespace LAMMPS_NS {

// Temperature of spherocylinders over translational and/or rotational degrees of freedom;
// "spin no" leaves out the spin about each rod's axis (2 rotational dof per rod, as the
// paper's T_rot), spheres keep 3.
class ComputeTempSpherocyl : public Compute {
 public:
  ComputeTempSpherocyl(class LAMMPS *, int, char **);
  ~ComputeTempSpherocyl() override;
  void init() override;
  void setup() override;
  double compute_scalar() override;
  void compute_vector() override;

 protected:
  enum { ALL, TRANSLATE, ROTATE };
  int mode;
  bool spin;
  double tfactor;
  class AtomVecSpherocyl *avec;

  void dof_compute();
  bool count_translation() const { return mode != ROTATE; }
  bool count_rotation() const { return mode != TRANSLATE; }
};

}    // namespace LAMMPS_NS

#endif
#endif
