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
#include "spherocyl_inertia.h"

#include <vector>

namespace LAMMPS_NS {

// NVE for spherocylinders: velocity Verlet for translation, Fincham's leap-frog on the
// body-frame angular velocity (src/spherocyl_fincham.h) for rotation. The leap-frog state is
// per-atom data: omega, and atom_style spherocyl's fincham_half and fincham_full; the fix
// keeps none.
class FixNVEFincham : public Fix {
 public:
  FixNVEFincham(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;

 protected:
  class AtomVecSpherocyl *avec;
  bool check_starts;      // setup() ran: look for atoms without a started leap-frog
  bool omega_full;        // omega is the full-step value; the half-step one is in fincham_half
  double started_dt;      // the timestep of the last initial_integrate
  bool shapes_change_any_step;    // a fix (adapt) may change radius or mass at any step
  // the rotor inertia of each type where all atoms of a type have one shape and mass; empty
  // if some do not
  std::vector<SpherocylKernel::RotorInertia> type_inertia;

  // what an initial_integrate does besides the step: take the half-step omega back from
  // fincham_half (restore), look for atoms without a state of this timestep (check)
  struct StepFlags {
    bool check, restore;
  };
  StepFlags take_step_flags();

  void check_atom_style();
  int local_count() const;
  bool full_step_seen() const;
  void start_leapfrog(int nlocal);
  void restore_half_step(int nlocal);
  void update_type_inertia(int nlocal);
  bool starts_possible() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
