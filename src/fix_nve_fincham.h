/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(nve/fincham,FixNVEFincham);
// clang-format on
#else

#ifndef LMP_FIX_NVE_FINCHAM_H
#define LMP_FIX_NVE_FINCHAM_H

#include "fix.h"

namespace LAMMPS_NS {

// NVE for spherocylinders: velocity Verlet for translation, Fincham's leap-frog on the
// body-frame angular velocity (src/spherocyl_fincham.h) for rotation. The staggered body-frame
// angular velocity is per-atom state of the fix (exchanged, sorted, in restart files).
class FixNVEFincham : public Fix {
 public:
  FixNVEFincham(class LAMMPS *, int, char **);
  ~FixNVEFincham() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  // per-atom state columns: full-step body-frame w (also f_ID[1-3]), staggered body-frame
  // w at the half step (f_ID[4-6]), and the timestep the staggered value belongs to
  static constexpr int WFULL = 0, WHALF = 3, DTSTATE = 6, NSTATE = 7;

 protected:
  class AtomVecSpherocyl *avec;
  double **state;
  int nmax_state;    // rows of state allocated

  void principal_moments(int, double *) const;
  void body_torque(int, const double R[3][3], double *) const;
  bool state_matches_atom(int, const double R[3][3]) const;
  void start_state(int, bool from_atom_omega);
};

}    // namespace LAMMPS_NS

#endif
#endif
