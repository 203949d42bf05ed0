// The exact torque-free symmetric top, the reference of the Fincham kernel and fix tests.
#ifndef SPHEROCYL_FREE_TOP_REFERENCE_H
#define SPHEROCYL_FREE_TOP_REFERENCE_H

#include "spherocyl_math.h"

#include <cmath>

namespace SpherocylTest {

inline void quat_mult(const double a[4], const double b[4], double c[4])
{
  c[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  c[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  c[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  c[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

inline void quat_axis_angle(const double axis[3], double angle, double q[4])
{
  const double n = std::sqrt(SpherocylKernel::dot3(axis, axis));
  q[0] = std::cos(0.5 * angle);
  for (int k = 0; k < 3; k++) q[k + 1] = std::sin(0.5 * angle) * axis[k] / n;
}

// Free symmetric top I = {Ip, Ip, Ia}: R(t) = Rot(L, |L| t / Ip) R0 Rot(z, phidot t) with
// phidot = (Ip - Ia) / Ip * w_z (body spin constant); w_b(t) = R(t)^T L / Ip + phidot z.
struct FreeTop {
  double inertia[3];
  double q0[4];
  double w0[3];    // body frame at t = 0
  double L[3];     // space frame, constant

  FreeTop(double ip, double ia, const double q[4], const double w[3])
  {
    using namespace SpherocylKernel;
    inertia[0] = inertia[1] = ip;
    inertia[2] = ia;
    for (int k = 0; k < 4; k++) q0[k] = q[k];
    quat_normalize(q0);
    for (int k = 0; k < 3; k++) w0[k] = w[k];
    double R[3][3], Lb[3] = {ip * w[0], ip * w[1], ia * w[2]};
    quat_to_mat(q0, R);
    body_to_space(R, Lb, L);
  }
  double phidot() const { return (inertia[0] - inertia[2]) / inertia[0] * w0[2]; }
  double precession_rate() const { return std::sqrt(SpherocylKernel::dot3(L, L)) / inertia[0]; }

  void quat(double t, double q[4]) const
  {
    double qL[4], qz[4], tmp[4];
    const double z[3] = {0.0, 0.0, 1.0};
    quat_axis_angle(L, precession_rate() * t, qL);
    quat_axis_angle(z, phidot() * t, qz);
    quat_mult(qL, q0, tmp);
    quat_mult(tmp, qz, q);
  }
  void omega_body(double t, double w[3]) const
  {
    double q[4], R[3][3], Lb[3];
    quat(t, q);
    SpherocylKernel::quat_to_mat(q, R);
    SpherocylKernel::space_to_body(R, L, Lb);
    for (int k = 0; k < 3; k++) w[k] = Lb[k] / inertia[0];
    w[2] += phidot();
  }
  void omega_space(double t, double w[3]) const    // L / Ip + phidot a
  {
    double q[4], a[3];
    quat(t, q);
    SpherocylKernel::quat_to_axis(q, a);
    for (int k = 0; k < 3; k++) w[k] = L[k] / inertia[0] + phidot() * a[k];
  }
  double energy(const double w[3]) const
  {
    return 0.5 * (inertia[0] * w[0] * w[0] + inertia[1] * w[1] * w[1] + inertia[2] * w[2] * w[2]);
  }
};

// Frobenius distance of the two rotation matrices
inline double rotation_error(const double qa[4], const double qb[4])
{
  double Ra[3][3], Rb[3][3], e = 0.0;
  SpherocylKernel::quat_to_mat(qa, Ra);
  SpherocylKernel::quat_to_mat(qb, Rb);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) e += (Ra[i][j] - Rb[i][j]) * (Ra[i][j] - Rb[i][j]);
  return std::sqrt(e);
}

}    // namespace SpherocylTest

#endif
