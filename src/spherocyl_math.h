/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Small vector and quaternion helpers on plain double[3] / double[4] arrays, usable from
// host code and Kokkos kernels. Quaternions are (w, i, j, k) and rotate body to space frame;
// the rod axis is the body z axis.

#ifndef LMP_SPHEROCYL_MATH_H
#define LMP_SPHEROCYL_MATH_H

#include "spherocyl_inline.h"

#include <cmath>

namespace SpherocylKernel {

SPHEROCYL_INLINE double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

SPHEROCYL_INLINE void cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// Rotation matrix (body -> space) of a unit quaternion, row-major R[3][3].
SPHEROCYL_INLINE void quat_to_mat(const double q[4], double R[3][3])
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  R[0][0] = w * w + x * x - y * y - z * z;
  R[0][1] = 2.0 * (x * y - w * z);
  R[0][2] = 2.0 * (x * z + w * y);
  R[1][0] = 2.0 * (x * y + w * z);
  R[1][1] = w * w - x * x + y * y - z * z;
  R[1][2] = 2.0 * (y * z - w * x);
  R[2][0] = 2.0 * (x * z - w * y);
  R[2][1] = 2.0 * (y * z + w * x);
  R[2][2] = w * w - x * x - y * y + z * z;
}

// Space-frame rod axis: third column of the rotation matrix.
SPHEROCYL_INLINE void quat_to_axis(const double q[4], double a[3])
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  a[0] = 2.0 * (x * z + w * y);
  a[1] = 2.0 * (y * z - w * x);
  a[2] = w * w - x * x - y * y + z * z;
}

// space = R body
SPHEROCYL_INLINE void body_to_space(const double R[3][3], const double b[3], double s[3])
{
  s[0] = R[0][0] * b[0] + R[0][1] * b[1] + R[0][2] * b[2];
  s[1] = R[1][0] * b[0] + R[1][1] * b[1] + R[1][2] * b[2];
  s[2] = R[2][0] * b[0] + R[2][1] * b[1] + R[2][2] * b[2];
}

// body = R^T space
SPHEROCYL_INLINE void space_to_body(const double R[3][3], const double s[3], double b[3])
{
  b[0] = R[0][0] * s[0] + R[1][0] * s[1] + R[2][0] * s[2];
  b[1] = R[0][1] * s[0] + R[1][1] * s[1] + R[2][1] * s[2];
  b[2] = R[0][2] * s[0] + R[1][2] * s[1] + R[2][2] * s[2];
}

// space = R(q) body for a unit quaternion, without building R: with t = 2 v x b,
// R b = b + w t + v x t (v the vector part of q)
SPHEROCYL_INLINE void quat_rotate(const double q[4], const double b[3], double s[3])
{
  const double t0 = 2.0 * (q[2] * b[2] - q[3] * b[1]);
  const double t1 = 2.0 * (q[3] * b[0] - q[1] * b[2]);
  const double t2 = 2.0 * (q[1] * b[1] - q[2] * b[0]);
  s[0] = b[0] + q[0] * t0 + (q[2] * t2 - q[3] * t1);
  s[1] = b[1] + q[0] * t1 + (q[3] * t0 - q[1] * t2);
  s[2] = b[2] + q[0] * t2 + (q[1] * t1 - q[2] * t0);
}

// body = R(q)^T space: the rotation by the conjugate quaternion (w, -v)
SPHEROCYL_INLINE void quat_rotate_inverse(const double q[4], const double s[3], double b[3])
{
  const double t0 = 2.0 * (q[2] * s[2] - q[3] * s[1]);
  const double t1 = 2.0 * (q[3] * s[0] - q[1] * s[2]);
  const double t2 = 2.0 * (q[1] * s[1] - q[2] * s[0]);
  b[0] = s[0] - q[0] * t0 + (q[2] * t2 - q[3] * t1);
  b[1] = s[1] - q[0] * t1 + (q[3] * t0 - q[1] * t2);
  b[2] = s[2] - q[0] * t2 + (q[1] * t1 - q[2] * t0);
}

SPHEROCYL_INLINE void quat_normalize(double q[4])
{
  const double n = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  q[0] *= n;
  q[1] *= n;
  q[2] *= n;
  q[3] *= n;
}

}    // namespace SpherocylKernel

#endif
