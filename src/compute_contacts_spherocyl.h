/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(contacts/spherocyl,ComputeContactsSpherocyl);
// clang-format on
#else

#ifndef LMP_COMPUTE_CONTACTS_SPHEROCYL_H
#define LMP_COMPUTE_CONTACTS_SPHEROCYL_H

#include "compute.h"

namespace LAMMPS_NS {

// Contact statistics of pair_style spherocyl/hooke, counted by the pair style in every force
// call (on the device for /kk): pairs in contact, contact onsets (collisions) since this
// compute was created, mean overlap, coordination; per atom the contacts of each rod.
class ComputeContactsSpherocyl : public Compute {
 public:
  ComputeContactsSpherocyl(class LAMMPS *, int, char **);
  ~ComputeContactsSpherocyl() override;
  void init() override;
  void compute_vector() override;
  void compute_peratom() override;
  double memory_usage() override;

  static constexpr int NVALUES = 5;

 private:
  class PairSpherocylHooke *pair;
  double onsets_start;    // the pair's onsets (summed over procs) when this compute began
  int peratom;
  double *counts;
  int nmax;

  class PairSpherocylHooke *find_pair();
  double global_onsets();
  void check_current();    // error unless the pair summed the contacts at this step
};

}    // namespace LAMMPS_NS

#endif
#endif
