/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(spherocyl,AtomVecSpherocyl);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_SPHEROCYL_H
#define LMP_ATOM_VEC_SPHEROCYL_H

#include "atom_vec.h"

namespace LAMMPS_NS {

// Spherocylinder (rod) particles: cap radius (atom->radius), cylinder length and density (own
// per-atom fields "length", "density"), per-atom mass (from both), orientation quaternion
// (atom->quat; body z = rod axis), space-frame angular velocity (atom->omega) and torque, and
// the leap-frog state of fix nve/fincham (own fields "fincham_half", "fincham_full"; see
// doc/fix_nve_fincham.rst): it migrates, sorts and is restarted with the atom.
class AtomVecSpherocyl : virtual public AtomVec {
 public:
  AtomVecSpherocyl(class LAMMPS *);

  void process_args(int, char **) override;
  void init() override;
  void grow_pointers() override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  void pack_data_pre(int) override;
  void pack_data_post(int) override;
  int property_atom(const std::string &) override;
  // the per-step communication (comm_modify vel yes, which the pair style requires) in one
  // pass per atom: the same values as the generic field-by-field AtomVec code, interleaved
  int pack_comm_vel(int, int *, double *, int, int *) override;
  void unpack_comm_vel(int, int, double *) override;
  int pack_reverse(int, int, double *) override;
  void unpack_reverse(int, int *, double *) override;
  void pack_property_atom(int, double *, int, int) override;

  // per-atom cylinder length (0 = sphere) and density; registered with Atom
  double *length, *rho;

  // leap-frog state of fix nve/fincham besides omega: the half-step omega(t + dt/2) (space
  // frame) saved when the integrator last wrote the full-step value into omega, and the
  // timestep the state belongs to (HALF_DT; 0: none, the leap-frog starts from omega); the
  // body-frame full-step w that the integrator last wrote into omega (continuation check at
  // the start of a run)
  static constexpr int HALF_DT = 3;
  double **fincham_half, **fincham_full;

  // the spherocyl AtomVec of this simulation (also /kk or a hybrid sub-style), or nullptr
  static AtomVecSpherocyl *of(class Atom *atom);

  // set diameter, length and density of atom i together (mass from the spherocylinder volume);
  // a new shape (moments of inertia) restarts the atom's leap-frog
  void set_shape(int i, double diameter, double len, double density);
  double density(int i) const { return rho[i]; }
  // mass from the stored shape and density; differs from rmass if a stock command (set mass,
  // set density, set diameter, fix pour, fix adapt) changed one without the other
  double shape_mass(int i) const;

 protected:
  double *radius, *rmass;
  double **omega, **quat;
  double radius_one;

  void register_field(const char *name, void *address, int datatype, int cols);
};

}    // namespace LAMMPS_NS

#endif
#endif
