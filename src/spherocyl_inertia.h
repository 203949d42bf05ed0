/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Volume, mass and principal moments of inertia of a solid spherocylinder:
// a cylinder of radius r and length l along the body z axis with two hemispherical caps.

#ifndef LMP_SPHEROCYL_INERTIA_H
#define LMP_SPHEROCYL_INERTIA_H

#include "spherocyl_inline.h"

namespace SpherocylKernel {

static constexpr double PI = 3.14159265358979323846;

// How far the surface reaches from the centre: l/2 + r (the bounding sphere's radius).
SPHEROCYL_INLINE double rod_extent(double r, double l)
{
  return 0.5 * l + r;
}

SPHEROCYL_INLINE double volume(double r, double l)
{
  return PI * r * r * l + 4.0 / 3.0 * PI * r * r * r;
}

// Moment about the symmetry (body z) axis, for density rho.
SPHEROCYL_INLINE double inertia_parallel(double rho, double r, double l)
{
  const double r4 = r * r * r * r;
  return rho * PI * r4 * (0.5 * l + 8.0 / 15.0 * r);
}

// Moment about an axis through the centre perpendicular to the rod.
// Cylinder: m_c (r^2/4 + l^2/12); each cap: centre of mass 3r/8 from its flat face,
// I_cm = 83/320 m_h r^2, shifted by (l/2 + 3r/8)^2.
SPHEROCYL_INLINE double inertia_perpendicular(double rho, double r, double l)
{
  const double r2 = r * r, r3 = r2 * r, r4 = r3 * r, r5 = r4 * r;
  return rho * PI * (l * l * l * r2 / 12.0 + l * l * r3 / 3.0 + 0.75 * l * r4 + 8.0 / 15.0 * r5);
}

// Principal moments {I_perp, I_perp, I_par} for mass m (density from m and the volume).
SPHEROCYL_INLINE void principal_inertia(double m, double r, double l, double inertia[3])
{
  const double rho = m / volume(r, l);
  inertia[0] = inertia[1] = inertia_perpendicular(rho, r, l);
  inertia[2] = inertia_parallel(rho, r, l);
}

// What the Euler equations of an axisymmetric body (moments I_perp, I_perp, I_par) need:
//   dw_x/dt = gyro w_y w_z + M_x / I_perp,  dw_y/dt = -gyro w_z w_x + M_y / I_perp,
//   dw_z/dt = M_z / I_par,                  gyro = (I_perp - I_par) / I_perp.
struct RotorInertia {
  double inv_perp;    // 1 / I_perp
  double inv_par;     // 1 / I_par
  double gyro;        // (I_perp - I_par) / I_perp; exactly 0 for a sphere (l = 0)
};

// RotorInertia of a spherocylinder of mass m, cap radius r, cylinder length l, with one
// division: with I_perp = rho pi P, I_par = rho pi Q and rho pi = m / (r^2 (l + 4r/3)),
// 1 / I_perp = c Q d, 1 / I_par = c P d, gyro = (P - Q) Q m d, c = r^2 (l + 4r/3),
// d = 1 / (m P Q); P - Q = l (l^2 r^2 / 12 + l r^3 / 3 + r^4 / 4) vanishes exactly at l = 0.
SPHEROCYL_INLINE RotorInertia rotor_inertia(double m, double r, double l)
{
  // reciprocal constants: a division by 12 or 3 costs as much as the rest of the function
  constexpr double C12 = 1.0 / 12.0, C3 = 1.0 / 3.0, C815 = 8.0 / 15.0, C43 = 4.0 / 3.0;
  const double r2 = r * r, r3 = r2 * r, r4 = r3 * r;
  const double pmq = l * (l * l * r2 * C12 + l * r3 * C3 + 0.25 * r4);
  const double q = r4 * (0.5 * l + C815 * r);
  const double p = pmq + q;
  const double c = r2 * (l + C43 * r);
  const double d = 1.0 / (m * p * q);
  RotorInertia ri;
  ri.inv_perp = c * q * d;
  ri.inv_par = c * p * d;
  ri.gyro = pmq * q * m * d;
  return ri;
}

// RotorInertia from the principal moments (tests, other bodies)
SPHEROCYL_INLINE RotorInertia rotor_from_moments(double iperp, double ipar)
{
  RotorInertia ri;
  ri.inv_perp = 1.0 / iperp;
  ri.inv_par = 1.0 / ipar;
  ri.gyro = (iperp - ipar) / iperp;
  return ri;
}

}    // namespace SpherocylKernel

#endif
