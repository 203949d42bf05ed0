/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Rotational kinetic energy of one spherocylinder from its space-frame angular velocity and
// quaternion, split into tumbling (about axes normal to the rod) and spin about the rod axis.
// A sphere (length 0) has no axis: all of its energy counts as tumbling.

#ifndef LMP_SPHEROCYL_ROTATION_ENERGY_H
#define LMP_SPHEROCYL_ROTATION_ENERGY_H

#include "spherocyl_inertia.h"
#include "spherocyl_inline.h"
#include "spherocyl_math.h"

namespace SpherocylKernel {

// 2 x energy (I w^2, not 1/2 I w^2), to sum like LAMMPS temperature computes do
SPHEROCYL_INLINE void rotation_energy2(double m, double r, double l, const double q[4],
                                       const double omega[3], double &tumble2, double &spin2)
{
  double R[3][3], wb[3], inertia[3];
  quat_to_mat(q, R);
  space_to_body(R, omega, wb);
  principal_inertia(m, r, l, inertia);
  const double t = inertia[0] * wb[0] * wb[0] + inertia[1] * wb[1] * wb[1];
  const double s = inertia[2] * wb[2] * wb[2];
  if (l > 0.0) {
    tumble2 = t;
    spin2 = s;
  } else {
    tumble2 = t + s;
    spin2 = 0.0;
  }
}

}    // namespace SpherocylKernel

#endif
