/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// One Fincham leap-frog rotation step (Rubio-Largo et al. 2016, Eqs. 6-15; Fincham,
// Mol. Simul. 8 (1992) 165) on the body-frame angular velocity, as a header kernel for the
// CPU fix and the Kokkos fix.
//
// State: body-frame angular velocity at half steps, w(t - dt/2), quaternion at full steps,
// q(t) (w, i, j, k; body -> space). Euler equations in the body frame (Eq. 6):
//   I_x dw_x/dt = (I_y - I_z) w_y w_z + M_x   (and cyclic),
// with M the body-frame torque in units where I dw/dt = M (mass length^2 / time^2, i.e. the
// LAMMPS torque times force->ftm2v).
//
// Gyroscopic term of the full-step kick (Eqs. 13-15): the paper prints it at w(t - dt/2);
// that is a forward-Euler step of length dt, first order (tests/unit/test_fincham.cpp,
// FinchamOrder.PrintedVariantIsFirstOrder). Fincham's scheme evaluates it at the full-step
// w(t) of Eqs. 10-12: a midpoint step, second order (FinchamOrder.TorqueFreeTopIsSecondOrder).
// fincham_step() uses w(t); fincham_step_as_printed() keeps the printed form for that test.

#ifndef LMP_SPHEROCYL_FINCHAM_H
#define LMP_SPHEROCYL_FINCHAM_H

#include "spherocyl_inline.h"
#include "spherocyl_math.h"

namespace SpherocylKernel {

// dq/dt = 1/2 Q(q) w (Eq. 7): the Hamilton product q * (0, w) / 2, w in the body frame.
SPHEROCYL_INLINE void quat_derivative(const double q[4], const double w[3], double qdot[4])
{
  qdot[0] = 0.5 * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]);
  qdot[1] = 0.5 * (q[0] * w[0] - q[3] * w[1] + q[2] * w[2]);
  qdot[2] = 0.5 * (q[3] * w[0] + q[0] * w[1] - q[1] * w[2]);
  qdot[3] = 0.5 * (-q[2] * w[0] + q[1] * w[1] + q[0] * w[2]);
}

// Right-hand side of the Euler equations, gyroscopic term evaluated at wg.
SPHEROCYL_INLINE void euler_rhs(const double inertia[3], const double wg[3],
                                const double torque_b[3], double rhs[3])
{
  rhs[0] = ((inertia[1] - inertia[2]) * wg[1] * wg[2] + torque_b[0]) / inertia[0];
  rhs[1] = ((inertia[2] - inertia[0]) * wg[2] * wg[0] + torque_b[1]) / inertia[1];
  rhs[2] = ((inertia[0] - inertia[1]) * wg[0] * wg[1] + torque_b[2]) / inertia[2];
}

// Eqs. 10-12: w(t) = w(t - dt/2) + dt/2 rhs(w(t - dt/2), M(t)). The fix also uses it after
// the force call of a step, with w(t + dt/2) and M(t + dt), for the full-step w(t + dt).
SPHEROCYL_INLINE void fincham_half_kick(const double w_half[3], const double inertia[3],
                                        const double torque_b[3], double dt, double w_full[3])
{
  double rhs[3];
  euler_rhs(inertia, w_half, torque_b, rhs);
  for (int k = 0; k < 3; k++) w_full[k] = w_half[k] + 0.5 * dt * rhs[k];
}

// Inverse of fincham_half_kick: the staggered w(t - dt/2) whose half kick gives w_full.
// Used to start the leap-frog from a full-step w(t) (first run, new atoms, a timestep change)
// without a first-order start error. Fixed-point iteration; it contracts by about
// dt |w| (I_max - I_min) / (2 I_min) per sweep and is exact after one sweep for spheres.
SPHEROCYL_INLINE void fincham_start(const double w_full[3], const double inertia[3],
                                    const double torque_b[3], double dt, double w_half[3])
{
  for (int k = 0; k < 3; k++) w_half[k] = w_full[k];
  for (int iter = 0; iter < 50; iter++) {
    double rhs[3], next[3];
    euler_rhs(inertia, w_half, torque_b, rhs);
    bool same = true;
    for (int k = 0; k < 3; k++) {
      next[k] = w_full[k] - 0.5 * dt * rhs[k];
      if (next[k] != w_half[k]) same = false;
      w_half[k] = next[k];
    }
    if (same) break;
  }
}

// The step, with the gyroscopic term of the full kick at w(t) (gyro_at_full) or as printed.
SPHEROCYL_INLINE void fincham_step_impl(const double w_half[3], const double q[4],
                                        const double inertia[3], const double torque_b[3],
                                        double dt, double w_half_new[3], double q_new[4],
                                        double w_full[3], bool gyro_at_full)
{
  double wt[3], rhs[3], wn[3], qdot[4], qmid[4], qn[4];

  fincham_half_kick(w_half, inertia, torque_b, dt, wt);    // Eqs. 10-12: w(t)
  quat_derivative(q, wt, qdot);                            // Eq. 7 at t
  for (int k = 0; k < 4; k++) qmid[k] = q[k] + 0.5 * dt * qdot[k];    // Eq. 9

  euler_rhs(inertia, gyro_at_full ? wt : w_half, torque_b, rhs);     // Eqs. 13-15
  for (int k = 0; k < 3; k++) wn[k] = w_half[k] + dt * rhs[k];

  quat_derivative(qmid, wn, qdot);                         // Eq. 7 at t + dt/2
  for (int k = 0; k < 4; k++) qn[k] = q[k] + dt * qdot[k];    // Eq. 8
  quat_normalize(qn);

  // outputs last, so that they may alias the inputs
  for (int k = 0; k < 3; k++) {
    w_full[k] = wt[k];
    w_half_new[k] = wn[k];
  }
  for (int k = 0; k < 4; k++) q_new[k] = qn[k];
}

// One step: inputs w_b(t - dt/2), q(t), principal moments, body-frame torque M(t), dt;
// outputs w_b(t + dt/2), q(t + dt) (unit norm) and the full-step w_b(t). Outputs may alias
// inputs (e.g. w_half_new == w_half, q_new == q).
SPHEROCYL_INLINE void fincham_step(const double w_half[3], const double q[4],
                                   const double inertia[3], const double torque_b[3], double dt,
                                   double w_half_new[3], double q_new[4], double w_full[3])
{
  fincham_step_impl(w_half, q, inertia, torque_b, dt, w_half_new, q_new, w_full, true);
}

// The paper's Eqs. 13-15 exactly as printed (gyroscopic term at w(t - dt/2)): first order.
// Kept only to show the difference in the tests.
SPHEROCYL_INLINE void fincham_step_as_printed(const double w_half[3], const double q[4],
                                              const double inertia[3], const double torque_b[3],
                                              double dt, double w_half_new[3], double q_new[4],
                                              double w_full[3])
{
  fincham_step_impl(w_half, q, inertia, torque_b, dt, w_half_new, q_new, w_full, false);
}

}    // namespace SpherocylKernel

#endif
