/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Guards against stock LAMMPS styles that would silently treat rods as spheres.
//
// Called from AtomVecSpherocyl::init(), i.e. at the start of every run (and by write_data,
// run 0, minimize). It stops with an error naming the rod-correct alternative when
//  - a fix or compute from the table in spherocyl_guards.cpp (nve/sphere, erotate/sphere,
//    wall/gran, contact/atom, ...; also their /kk, /omp, ... variants) acts on a group that
//    holds a rod (length > 0) or can receive one during the run, or
//  - a rod's mass is not density * V(r, l) (set density, set diameter, set mass, fix adapt).

#ifndef LMP_SPHEROCYL_GUARDS_H
#define LMP_SPHEROCYL_GUARDS_H

#include <string>

namespace LAMMPS_NS {

class LAMMPS;
class AtomVecSpherocyl;
class Fix;

namespace SpherocylGuards {

  // all checks; errors are collective (error->all)
  void check(LAMMPS *lmp, AtomVecSpherocyl *avec);

  // a style name without its accelerator suffix: "nve/sphere/kk/device" -> "nve/sphere"
  std::string base_style(const std::string &style);

  // the first fix that can change sizes and masses at any step, not only where atoms
  // migrate (fix adapt), or nullptr: the integrator then reads the shapes per atom and the
  // pair style does not trim its neighbor list
  Fix *size_changing_fix(LAMMPS *lmp);

  // relative tolerance of the mass check m = density * V(r, l)
  static constexpr double MASS_TOL = 1.0e-12;

}    // namespace SpherocylGuards
}    // namespace LAMMPS_NS

#endif
