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

// Spherocylinder (rod) particles: cap radius (atom->radius), cylinder length (own per-atom
// field "length"), per-atom mass, orientation quaternion (atom->quat; body z = rod axis),
// space-frame angular velocity (atom->omega) and torque.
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
  void pack_property_atom(int, double *, int, int) override;

  // per-atom cylinder length (0 = sphere); registered with Atom as "length"
  double *length;

  // the spherocyl AtomVec of this simulation (also /kk or a hybrid sub-style), or nullptr
  static AtomVecSpherocyl *of(class Atom *atom);

  // set diameter, length and density of atom i together (mass from the spherocylinder volume)
  void set_shape(int i, double diameter, double len, double density);
  double density(int i) const;

 protected:
  double *radius, *rmass;
  double **omega, **quat;
  double radius_one, rmass_one;

  void register_length_field();
};

}    // namespace LAMMPS_NS

#endif
#endif
