/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Fincham's leap-frog for the rotation of an axisymmetric body (Rubio-Largo et al. 2016,
// Eqs. 6-15; Fincham, Mol. Simul. 8 (1992) 165), as header kernels for the CPU fix and the
// Kokkos fix: one per-atom step, the half kick that gives the full-step angular velocity,
// and the start of the leap-frog from a full-step value.
//
// State: angular velocity at half steps, w(t - dt/2), quaternion at full steps, q(t) (w, i, j,
// k; body -> space). The step works on the body-frame w; between steps it is kept in space
// (fincham_rotate). Euler equations in the body frame (Eq. 6), for moments
// {I_perp, I_perp, I_par} (RotorInertia, spherocyl_inertia.h); the torque M is body-frame
// and in units where I dw/dt = M (the LAMMPS torque times force->ftm2v).
//
// Gyroscopic term of the full-step kick (Eqs. 13-15): the paper prints it at w(t - dt/2);
// that is a forward-Euler step of length dt, first order (tests/unit/test_fincham.cpp,
// FinchamOrder.PrintedVariantIsFirstOrder). Fincham's scheme evaluates it at the full-step
// w(t) of Eqs. 10-12: a midpoint step, second order (FinchamOrder.TorqueFreeTopIsSecondOrder).
// The spin about the axis changes only by the axial torque: gyro multiplies nothing in its
// equation (bit for bit within a step; across steps the space-frame storage adds roundoff).

#ifndef LMP_SPHEROCYL_FINCHAM_H
#define LMP_SPHEROCYL_FINCHAM_H

#include "spherocyl_inertia.h"
#include "spherocyl_inline.h"
#include "spherocyl_math.h"

namespace SpherocylKernel {

// S = Q(q) w = 2 dq/dt (Eq. 7): the Hamilton product q * (0, w), w in the body frame
SPHEROCYL_INLINE void quat_rate2(const double q[4], const double w[3], double s[4])
{
  s[0] = -q[1] * w[0] - q[2] * w[1] - q[3] * w[2];
  s[1] = q[0] * w[0] - q[3] * w[1] + q[2] * w[2];
  s[2] = q[3] * w[0] + q[0] * w[1] - q[1] * w[2];
  s[3] = -q[2] * w[0] + q[1] * w[1] + q[0] * w[2];
}

// dq/dt = 1/2 Q(q) w (Eq. 7); the step itself uses quat_advance, which the tests check
// against this
SPHEROCYL_INLINE void quat_derivative(const double q[4], const double w[3], double qdot[4])
{
  quat_rate2(q, w, qdot);
  for (int k = 0; k < 4; k++) qdot[k] *= 0.5;
}

// q_out = q_from + h dq/dt(q, w) = q_from + (h/2) Q(q) w. The factor 1/2 goes into h/2, which
// is exact: the same bits as h * (0.5 * S), one multiplication fewer per component.
SPHEROCYL_INLINE void quat_advance(const double q_from[4], const double q[4], const double w[3],
                                   double h, double q_out[4])
{
  double s[4];
  quat_rate2(q, w, s);
  const double hh = 0.5 * h;
  for (int k = 0; k < 4; k++) q_out[k] = q_from[k] + hh * s[k];
}

// w_out = w + c dw/dt, dw/dt the Euler right-hand side with the gyroscopic term at wg.
SPHEROCYL_INLINE void euler_kick(const double w[3], const double wg[3], const double tb[3],
                                 const RotorInertia &I, double c, double w_out[3])
{
  const double r0 = I.gyro * wg[1] * wg[2] + tb[0] * I.inv_perp;
  const double r1 = -I.gyro * wg[2] * wg[0] + tb[1] * I.inv_perp;
  const double r2 = tb[2] * I.inv_par;
  w_out[0] = w[0] + c * r0;
  w_out[1] = w[1] + c * r1;
  w_out[2] = w[2] + c * r2;
}

// Eqs. 10-12: w(t) = w(t - dt/2) + dt/2 dw/dt(w(t - dt/2), M(t)). After the force call of a
// step it gives the full-step w(t + dt) from w(t + dt/2) and M(t + dt); the next step's
// Eqs. 10-12 give the same value again.
SPHEROCYL_INLINE void fincham_half_kick(const double w_half[3], const double tb[3],
                                        const RotorInertia &I, double dt, double w_full[3])
{
  euler_kick(w_half, w_half, tb, I, 0.5 * dt, w_full);
}

// One step, q(t), w(t - dt/2) -> q(t + dt), w(t + dt/2) in place, with the body-frame torque
// M(t). GYRO_AT_FULL = false is the paper's printed Eqs. 13-15 (first order, tests only).
template <bool GYRO_AT_FULL>
SPHEROCYL_INLINE void fincham_step_variant(double q[4], double w[3], const double tb[3],
                                           const RotorInertia &I, double dt)
{
  double wt[3], qmid[4];
  euler_kick(w, w, tb, I, 0.5 * dt, wt);                       // Eqs. 10-12: w(t)
  quat_advance(q, q, wt, 0.5 * dt, qmid);                      // Eqs. 7, 9 at t
  euler_kick(w, GYRO_AT_FULL ? wt : w, tb, I, dt, w);          // Eqs. 13-15: w(t + dt/2)
  quat_advance(q, qmid, w, dt, q);                             // Eqs. 7, 8 at t + dt/2
  quat_normalize(q);
}

SPHEROCYL_INLINE void fincham_step(double q[4], double w[3], const double tb[3],
                                   const RotorInertia &I, double dt)
{
  fincham_step_variant<true>(q, w, tb, I, dt);
}

// The rotation part of one time step of an atom from the body-frame w(t - dt/2): space-frame
// torque ts (already times ftm2v) -> body frame, one step, and the space-frame angular
// velocity of the half step R(q(t + dt)) w(t + dt/2) that the contact forces of t + dt see.
SPHEROCYL_INLINE void fincham_rotate_body(double q[4], double w[3], const double ts[3],
                                          const RotorInertia &I, double dt, double omega[3])
{
  double tb[3];
  quat_rotate_inverse(q, ts, tb);
  fincham_step(q, w, tb, I, dt);
  quat_rotate(q, w, omega);
}

// What the integrators call each step. The leap-frog state between steps is the space-frame
// half-step angular velocity itself, omega(t - dt/2) = R(q(t)) w(t - dt/2): it is read in,
// turned into the body frame, stepped, and written back as omega(t + dt/2). Storing it once,
// in space (what the contact forces need), instead of a body-frame copy beside omega saves
// a read and a write per atom and step; the round trip through R(q) costs roundoff only.
SPHEROCYL_INLINE void fincham_rotate(double q[4], double omega[3], const double ts[3],
                                     const RotorInertia &I, double dt)
{
  double w[3];
  quat_rotate_inverse(q, omega, w);
  fincham_rotate_body(q, w, ts, I, dt, omega);
}

// The full-step part after the force call: from the half-step omega(t + dt/2) (space) and
// the space-frame torque M(t + dt), the body-frame w(t + dt) and omega = R(q) w(t + dt) in
// space, what computes and dumps see.
SPHEROCYL_INLINE void fincham_full_step(const double q[4], const double omega_half[3],
                                        const double ts[3], const RotorInertia &I, double dt,
                                        double w_full[3], double omega[3])
{
  double tb[3], w_half[3];
  quat_rotate_inverse(q, omega_half, w_half);
  quat_rotate_inverse(q, ts, tb);
  fincham_half_kick(w_half, tb, I, dt, w_full);
  quat_rotate(q, w_full, omega);
}

// Inverse of fincham_half_kick: the staggered w(t - dt/2) whose half kick with M(t) gives
// w_full = w(t). Starts the leap-frog from a full-step value (first run, new atoms, a changed
// omega or timestep) without a first-order start error. Fixed-point iteration; it contracts
// by about dt |w| |gyro| / 2 per sweep and is exact after one sweep for spheres.
SPHEROCYL_INLINE void fincham_start(const double w_full[3], const double tb[3],
                                    const RotorInertia &I, double dt, double w_half[3])
{
  for (int k = 0; k < 3; k++) w_half[k] = w_full[k];
  for (int iter = 0; iter < 50; iter++) {
    double next[3];
    euler_kick(w_full, w_half, tb, I, -0.5 * dt, next);
    const bool same = next[0] == w_half[0] && next[1] == w_half[1] && next[2] == w_half[2];
    for (int k = 0; k < 3; k++) w_half[k] = next[k];
    if (same) break;
  }
}

// The start as the integrators keep it: from the body-frame full-step w(t) and the
// space-frame torque ts (times ftm2v) of time t, the half-step omega(t - dt/2) in space
// (R(q) of fincham_start's w(t - dt/2)), where the next fincham_rotate reads it.
SPHEROCYL_INLINE void fincham_start_omega(const double q[4], const double w_full[3],
                                          const double ts[3], const RotorInertia &I, double dt,
                                          double omega[3])
{
  double tb[3], w_half[3];
  quat_rotate_inverse(q, ts, tb);
  fincham_start(w_full, tb, I, dt, w_half);
  quat_rotate(q, w_half, omega);
}

}    // namespace SpherocylKernel

#endif
