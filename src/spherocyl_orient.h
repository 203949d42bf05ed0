/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Orientations of rods: the quaternion that turns the body z axis (the rod axis) onto a given
// direction, and a uniformly random quaternion from three uniform numbers. Used by
// spherocyl/set, spherocyl/create and fix spherocyl/shape, so that all three give the same
// orientation for the same input.

#ifndef LMP_SPHEROCYL_ORIENT_H
#define LMP_SPHEROCYL_ORIENT_H

#include "spherocyl_inline.h"

#include <cmath>

namespace SpherocylKernel {

// Shortest rotation taking the body z axis onto the unit vector a (a must be normalised):
// q = (1 + a_z, -a_y, a_x, 0) / |.|, and a half turn about x for a = -z.
SPHEROCYL_INLINE void axis_to_quat(const double a[3], double q[4])
{
  double w = 1.0 + a[2], x = -a[1], y = a[0];
  double n = std::sqrt(w * w + x * x + y * y);
  if (n < 1.0e-12) {
    w = 0.0;
    x = 1.0;
    y = 0.0;
    n = 1.0;
  }
  q[0] = w / n;
  q[1] = x / n;
  q[2] = y / n;
  q[3] = 0.0;
}

// Uniform on the unit 3-sphere (Shoemake) from three numbers uniform in [0, 1), so the rod
// axis is uniform on the 2-sphere. The same formula as LAMMPS's set ... quat/random.
SPHEROCYL_INLINE void uniform_quat(double u1, double u2, double u3, double q[4])
{
  constexpr double TWO_PI = 6.28318530717958647692;
  const double t1 = std::sqrt(1.0 - u1), t2 = std::sqrt(u1);
  const double theta1 = TWO_PI * u2;
  const double theta2 = TWO_PI * u3;
  q[0] = std::cos(theta2) * t2;
  q[1] = std::sin(theta1) * t1;
  q[2] = std::cos(theta1) * t1;
  q[3] = std::sin(theta2) * t2;
}

}    // namespace SpherocylKernel

#endif
