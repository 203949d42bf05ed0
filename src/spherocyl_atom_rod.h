/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Rod j of the CPU per-atom arrays, read on demand in the interface of
// SpherocylKernel::spherocyl_contact: the CPU pair style and wall fix read rods through it
// (the /kk styles through SpherocylContactViews::Rod). The axis comes from the quaternion,
// only for the pairs that ask for it. Its members carry the kernels' host/device mark only so
// that CUDA builds instantiate the shared kernels for it without warnings; it is host data
// and never used on a device.

#ifndef LMP_SPHEROCYL_ATOM_ROD_H
#define LMP_SPHEROCYL_ATOM_ROD_H

#include "atom.h"
#include "spherocyl_inline.h"
#include "spherocyl_math.h"

namespace LAMMPS_NS {

struct AtomRod {
  double *const *px, *const *pquat, *const *pv, *const *pomega;
  const double *pradius, *plength, *pmass;
  int j;
  SPHEROCYL_INLINE double x(int k) const { return px[j][k]; }
  SPHEROCYL_INLINE double half_length() const { return 0.5 * plength[j]; }
  SPHEROCYL_INLINE double radius() const { return pradius[j]; }
  SPHEROCYL_INLINE void axis(double a[3]) const { SpherocylKernel::quat_to_axis(pquat[j], a); }
  SPHEROCYL_INLINE double v(int k) const { return pv[j][k]; }
  SPHEROCYL_INLINE double omega(int k) const { return pomega[j][k]; }
  SPHEROCYL_INLINE double mass() const { return pmass[j]; }
};

// rod j of the atom arrays (length: the atom style's cylinder lengths)
inline AtomRod atom_rod(const Atom *atom, const double *length, int j)
{
  return {atom->x, atom->quat, atom->v, atom->omega, atom->radius, length, atom->rmass, j};
}

}    // namespace LAMMPS_NS

#endif
