// Fincham leap-frog rotation kernel (src/spherocyl_fincham.h) against the exact torque-free
// symmetric top, constant torque about a principal axis, and its order of convergence.
#include "free_top_reference.h"
#include "spherocyl_fincham.h"
#include "spherocyl_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace SpherocylKernel;
using namespace SpherocylTest;

namespace {

using StepFn = void (*)(double *, double *, const double *, const RotorInertia &, double);

RotorInertia rotor_of(const double inertia[3])
{
  return rotor_from_moments(inertia[0], inertia[2]);
}

// Integrates the free top to time T from the full-step w(0) as the fix does (fincham_start),
// returns the orientation error at T and the body angular velocity error at the last full step.
void run_free_top(const FreeTop &top, double T, int nsteps, StepFn step, double &err_q,
                  double &err_w)
{
  const double dt = T / nsteps, zero[3] = {0.0, 0.0, 0.0};
  const RotorInertia I = rotor_of(top.inertia);
  double q[4], wh[3], wf[3];
  for (int k = 0; k < 4; k++) q[k] = top.q0[k];
  fincham_start(top.w0, zero, I, dt, wh);
  for (int n = 0; n < nsteps; n++) step(q, wh, zero, I, dt);
  fincham_half_kick(wh, zero, I, dt, wf);    // w(T), as the fix's final_integrate
  double qe[4], we[3];
  top.quat(T, qe);
  top.omega_body(T, we);
  err_q = rotation_error(q, qe);
  err_w = std::sqrt((wf[0] - we[0]) * (wf[0] - we[0]) + (wf[1] - we[1]) * (wf[1] - we[1]) +
                    (wf[2] - we[2]) * (wf[2] - we[2]));
}

const double Q0[4] = {0.8, 0.3, -0.4, 0.33};
const double W0[3] = {1.0, 0.5, 2.0};
// xi = 3 rod moments (doc/physics_reference.rst), scaled: Ia / Ip = 0.178 sets the precession
const double IP = 5.740083, IA = 1.024052;

}    // namespace

TEST(FinchamKernel, QuatDerivativeIsHalfQTimesOmega)
{
  double q[4] = {0.8, 0.3, -0.4, 0.33}, w[3] = {0.7, -1.1, 0.4}, qd[4], pw[4] = {0, 0, 0, 0};
  quat_normalize(q);
  for (int k = 0; k < 3; k++) pw[k + 1] = w[k];
  quat_derivative(q, w, qd);
  double ref[4];
  quat_mult(q, pw, ref);
  for (int k = 0; k < 4; k++) EXPECT_NEAR(qd[k], 0.5 * ref[k], 1e-15);
  // body-frame w: dR/dt = R [w]x, so the derivative keeps |q| and d/dt(R e) = R (w x e)
  EXPECT_NEAR(q[0] * qd[0] + q[1] * qd[1] + q[2] * qd[2] + q[3] * qd[3], 0.0, 1e-15);
}

TEST(FinchamKernel, StartInvertsHalfKick)
{
  const RotorInertia I = rotor_from_moments(2.0, 0.5);
  const double torque[3] = {0.3, -0.2, 0.7}, wf[3] = {1.5, -2.0, 4.0};
  double wh[3], back[3];
  fincham_start(wf, torque, I, 0.01, wh);
  fincham_half_kick(wh, torque, I, 0.01, back);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(back[k], wf[k], 1e-14);
  for (int k = 0; k < 3; k++) EXPECT_GT(std::fabs(wh[k] - wf[k]), 1e-4);    // it did move
}

// fincham_start_omega is the start in space: the torque into the body frame, fincham_start,
// the half-step w back into space; its half kick gives back w(t)
TEST(FinchamKernel, StartInSpaceIsStartBetweenRotations)
{
  const RotorInertia I = rotor_from_moments(2.0, 0.5);
  const double ts[3] = {0.3, -0.2, 0.7}, wf[3] = {1.5, -2.0, 4.0}, dt = 0.01;
  double q[4] = {0.8, 0.3, -0.4, 0.33};
  quat_normalize(q);
  double tb[3], wh[3], expect[3], om[3];
  quat_rotate_inverse(q, ts, tb);
  fincham_start(wf, tb, I, dt, wh);
  quat_rotate(q, wh, expect);
  fincham_start_omega(q, wf, ts, I, dt, om);
  for (int k = 0; k < 3; k++) EXPECT_EQ(om[k], expect[k]);
  double wb[3], back[3];
  quat_rotate_inverse(q, om, wb);
  fincham_half_kick(wb, tb, I, dt, back);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(back[k], wf[k], 1e-13);
}

// The one-division RotorInertia of a spherocylinder equals 1 / I of the principal moments, and
// its gyroscopic factor is exactly 0 for a sphere.
TEST(FinchamKernel, RotorInertiaOfSpherocylinder)
{
  for (double l : {0.0, 0.01, 0.0347505, 0.3}) {
    const double m = 0.0286, r = 0.0087;
    double I[3];
    principal_inertia(m, r, l, I);
    const RotorInertia ri = rotor_inertia(m, r, l);
    EXPECT_NEAR(ri.inv_perp * I[0], 1.0, 1e-14) << l;
    EXPECT_NEAR(ri.inv_par * I[2], 1.0, 1e-14) << l;
    EXPECT_NEAR(ri.gyro, (I[0] - I[2]) / I[0], 1e-14) << l;
  }
  EXPECT_EQ(rotor_inertia(0.0286, 0.0087, 0.0).gyro, 0.0);
}

// The quaternion rotations equal the rotation matrix and its transpose.
TEST(FinchamKernel, QuatRotateEqualsMatrix)
{
  double q[4] = {0.8, 0.3, -0.4, 0.33}, R[3][3], a[3], b[3], back[3];
  const double v[3] = {0.7, -1.1, 0.4};
  quat_normalize(q);
  quat_to_mat(q, R);
  body_to_space(R, v, a);
  quat_rotate(q, v, b);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(a[k], b[k], 1e-15);
  space_to_body(R, v, a);
  quat_rotate_inverse(q, v, b);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(a[k], b[k], 1e-15);
  quat_rotate(q, b, back);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(back[k], v[k], 1e-15);
}

// fincham_rotate_body is the body-frame step between the two rotations of the torque and
// omega; fincham_rotate the same from and to the space-frame half-step omega;
// fincham_full_step is the half kick that the next step's Eqs. 10-12 repeat.
TEST(FinchamKernel, RotateAndFullStepAreTheStepInSpace)
{
  const RotorInertia I = rotor_from_moments(2.0, 0.5);
  const double ts[3] = {0.3, -0.2, 0.7}, dt = 0.01;
  double q[4] = {0.8, 0.3, -0.4, 0.33}, wh[3] = {1.5, -2.0, 4.0};
  quat_normalize(q);
  double q2[4], wh2[3], tb[3], om[3], om2[3], wf[3];
  for (int k = 0; k < 4; k++) q2[k] = q[k];
  for (int k = 0; k < 3; k++) wh2[k] = wh[k];
  quat_rotate_inverse(q2, ts, tb);
  fincham_step(q2, wh2, tb, I, dt);
  quat_rotate(q2, wh2, om2);
  double q3[4] = {q[0], q[1], q[2], q[3]}, om3[3];
  quat_rotate(q, wh, om3);    // the state in space, as the integrators keep it
  fincham_rotate_body(q, wh, ts, I, dt, om);
  for (int k = 0; k < 4; k++) EXPECT_EQ(q[k], q2[k]);
  for (int k = 0; k < 3; k++) {
    EXPECT_EQ(wh[k], wh2[k]);
    EXPECT_EQ(om[k], om2[k]);
  }
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-15);
  fincham_rotate(q3, om3, ts, I, dt);    // the same step, to roundoff of the round trip
  for (int k = 0; k < 4; k++) EXPECT_NEAR(q3[k], q[k], 1e-15);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(om3[k], om[k], 1e-14);
  fincham_full_step(q, om, ts, I, dt, wf, om2);
  quat_rotate_inverse(q, ts, tb);
  double wt[3], wb[3], om4[3];
  quat_rotate_inverse(q, om, wb);
  fincham_half_kick(wb, tb, I, dt, wt);
  for (int k = 0; k < 3; k++) EXPECT_EQ(wf[k], wt[k]);
  quat_rotate(q, wf, om4);
  for (int k = 0; k < 3; k++) EXPECT_EQ(om2[k], om4[k]);
}

// The axis precesses about L at |L| / I_perp; the error falls 4x when dt halves.
TEST(FinchamOrder, TorqueFreeTopIsSecondOrder)
{
  FreeTop top(IP, IA, Q0, W0);
  const double T = 10.0;
  double eq[3], ew[3];
  for (int r = 0; r < 3; r++) run_free_top(top, T, 1000 << r, fincham_step_variant<true>, eq[r], ew[r]);
  for (int r = 0; r < 2; r++) {
    const double oq = std::log2(eq[r] / eq[r + 1]), ow = std::log2(ew[r] / ew[r + 1]);
    std::printf("dt %g -> %g: orientation error %.3e -> %.3e (order %.3f), "
                "w error %.3e -> %.3e (order %.3f)\n", T / (1000 << r), T / (2000 << r), eq[r],
                eq[r + 1], oq, ew[r], ew[r + 1], ow);
    EXPECT_NEAR(oq, 2.0, 0.1) << "dt = " << T / (1000 << r) << " eq " << eq[r] << " " << eq[r + 1];
    EXPECT_NEAR(ow, 2.0, 0.1) << "dt = " << T / (1000 << r) << " ew " << ew[r] << " " << ew[r + 1];
  }
  EXPECT_LT(eq[2], 1e-4);
}

// The same top with the paper's Eqs. 13-15 as printed: error only halves, first order.
TEST(FinchamOrder, PrintedVariantIsFirstOrder)
{
  FreeTop top(IP, IA, Q0, W0);
  const double T = 10.0;
  double eq[3], ew[3];
  for (int r = 0; r < 3; r++)
    run_free_top(top, T, 1000 << r, fincham_step_variant<false>, eq[r], ew[r]);
  for (int r = 0; r < 2; r++) {
    std::printf("as printed, dt %g -> %g: order %.3f (orientation), %.3f (w)\n", T / (1000 << r),
                T / (2000 << r), std::log2(eq[r] / eq[r + 1]), std::log2(ew[r] / ew[r + 1]));
    EXPECT_NEAR(std::log2(eq[r] / eq[r + 1]), 1.0, 0.15);
    EXPECT_NEAR(std::log2(ew[r] / ew[r + 1]), 1.0, 0.15);
  }
}

// Precession of the rod axis about L: the angle of the axis component normal to L advances at
// |L| / I_perp (the body-frame spin only turns the body about its own axis).
TEST(FinchamTop, AxisPrecessesAtLOverIperp)
{
  FreeTop top(IP, IA, Q0, W0);
  const double dt = 1e-3, zero[3] = {0.0, 0.0, 0.0};
  const RotorInertia I = rotor_of(top.inertia);
  const int nsteps = 5000;
  double q[4], wh[3], Lhat[3];
  for (int k = 0; k < 3; k++) Lhat[k] = top.L[k] / std::sqrt(dot3(top.L, top.L));
  for (int k = 0; k < 4; k++) q[k] = top.q0[k];
  fincham_start(top.w0, zero, I, dt, wh);
  auto normal_part = [&](const double qq[4], double p[3]) {
    double a[3];
    quat_to_axis(qq, a);
    const double c = dot3(a, Lhat);
    for (int k = 0; k < 3; k++) p[k] = a[k] - c * Lhat[k];
  };
  double p_prev[3], angle = 0.0, cone0 = 0.0, a0[3];
  quat_to_axis(q, a0);
  cone0 = dot3(a0, Lhat);
  normal_part(q, p_prev);
  double max_cone_dev = 0.0;
  for (int n = 0; n < nsteps; n++) {
    fincham_step(q, wh, zero, I, dt);
    double p[3], c[3], a[3];
    normal_part(q, p);
    cross3(p_prev, p, c);
    angle += std::atan2(dot3(c, Lhat), dot3(p_prev, p));
    for (int k = 0; k < 3; k++) p_prev[k] = p[k];
    quat_to_axis(q, a);
    max_cone_dev = std::fmax(max_cone_dev, std::fabs(dot3(a, Lhat) - cone0));
  }
  const double rate = angle / (nsteps * dt);
  EXPECT_NEAR(rate / top.precession_rate(), 1.0, 1e-6);
  EXPECT_LT(max_cone_dev, 1e-6);    // the axis stays on its cone about L
}

// Body-frame spin of a symmetric top is constant (bit for bit: its Euler rhs is exactly 0),
// |L| and the kinetic energy stay bounded over a long run. The explicit midpoint kick rotates
// the transverse w by a factor of modulus 1 + (dt Omega)^4 / 8 per step (Omega = body precession
// rate), so their relative drift over n steps is about n (dt Omega)^4 / 4 at most.
TEST(FinchamTop, LongRunSpinConstantEnergyAndMomentumBounded)
{
  FreeTop top(IP, IA, Q0, W0);
  const double dt = 1e-3, zero[3] = {0.0, 0.0, 0.0};
  const int nsteps = 1000000;
  const double Omega = std::fabs(top.phidot()), x = dt * Omega;
  const RotorInertia I = rotor_of(top.inertia);
  double q[4], wh[3], wf[3];
  for (int k = 0; k < 4; k++) q[k] = top.q0[k];
  fincham_start(top.w0, zero, I, dt, wh);
  const double wz = wh[2], E0 = top.energy(top.w0), L0 = std::sqrt(dot3(top.L, top.L));
  double max_dE = 0.0, max_dL = 0.0, max_dir = 0.0;
  for (int n = 0; n < nsteps; n++) {
    fincham_step(q, wh, zero, I, dt);
    ASSERT_EQ(wh[2], wz);
    if (n % 1000 == 0) {
      fincham_half_kick(wh, zero, I, dt, wf);    // w at the time of q
      double R[3][3], Lb[3], Ls[3];
      for (int k = 0; k < 3; k++) Lb[k] = top.inertia[k] * wf[k];
      quat_to_mat(q, R);
      body_to_space(R, Lb, Ls);
      max_dE = std::fmax(max_dE, std::fabs(top.energy(wf) / E0 - 1.0));
      max_dL = std::fmax(max_dL, std::fabs(std::sqrt(dot3(Ls, Ls)) / L0 - 1.0));
      double c[3];
      cross3(Ls, top.L, c);
      max_dir = std::fmax(max_dir, std::sqrt(dot3(c, c)) / (L0 * L0));
    }
  }
  const double bound = nsteps * x * x * x * x / 4.0 + 1e-7;    // + the O(dt^2) oscillation
  std::printf("dt Omega = %g, n = %d: max |dE/E| = %.3g, max |d|L|/|L|| = %.3g, "
              "max angle(L, L0) = %.3g, bound n x^4/4 = %.3g\n",
              x, nsteps, max_dE, max_dL, max_dir, nsteps * x * x * x * x / 4.0);
  EXPECT_LT(max_dE, bound);
  EXPECT_LT(max_dL, bound);
  EXPECT_LT(max_dir, 1e-5);    // L keeps its direction in space (an O(dt^2) error, no drift)
}

// Constant torque along a principal axis with w along that axis: w grows linearly, exactly
// (the gyroscopic term vanishes and leap-frog integrates constant acceleration exactly).
TEST(FinchamTorque, ConstantTorqueAboutPrincipalAxisGivesLinearSpin)
{
  const double inertia[3] = {IP, IP, IA}, dt = 1e-3, M = 0.37;
  const RotorInertia I = rotor_from_moments(IP, IA);
  for (int axis = 0; axis < 3; axis++) {
    double q[4] = {1.0, 0.0, 0.0, 0.0}, w0[3] = {0.0, 0.0, 0.0}, wh[3], wf[3];
    w0[axis] = 0.5;
    // space-frame torque along the body axis; the body turns about it, so it stays there
    double Ts[3] = {0.0, 0.0, 0.0};
    Ts[axis] = M;
    double tb[3];
    quat_rotate_inverse(q, Ts, tb);
    fincham_start(w0, tb, I, dt, wh);
    const int nsteps = 4000;
    for (int n = 0; n < nsteps; n++) {
      quat_rotate_inverse(q, Ts, tb);
      fincham_half_kick(wh, tb, I, dt, wf);    // w(t) of this step's Eqs. 10-12
      fincham_step(q, wh, tb, I, dt);
      const double t = n * dt;
      EXPECT_NEAR(wf[axis], 0.5 + M / inertia[axis] * t, 1e-12 * (1.0 + M / inertia[axis] * t));
    }
    quat_rotate_inverse(q, Ts, tb);
    fincham_half_kick(wh, tb, I, dt, wf);
    const double T = nsteps * dt, wexp = 0.5 + M / inertia[axis] * T;
    EXPECT_NEAR(wf[axis], wexp, 1e-12 * wexp);
    for (int k = 0; k < 3; k++)
      if (k != axis) EXPECT_NEAR(wf[k], 0.0, 1e-12);
    // rotation angle 0.5 T + M T^2 / (2 I) about the axis (second-order accurate only)
    const double angle = 0.5 * T + 0.5 * M / inertia[axis] * T * T;
    EXPECT_NEAR(2.0 * std::atan2(q[axis + 1], q[0]), angle, 1e-5);
  }
}

// A sphere (all moments equal) without torque keeps its space-frame w.
TEST(FinchamSphere, FreeSphereKeepsOmega)
{
  const RotorInertia I = rotor_inertia(0.7, 0.5, 0.0);
  const double zero[3] = {0.0, 0.0, 0.0};
  double q[4] = {0.8, 0.3, -0.4, 0.33}, ws[3] = {3.0, -1.0, 2.0}, wb[3], wh[3];
  quat_normalize(q);
  quat_rotate_inverse(q, ws, wb);
  fincham_start(wb, zero, I, 0.01, wh);
  for (int k = 0; k < 3; k++) EXPECT_EQ(wh[k], wb[k]);
  for (int n = 0; n < 10000; n++) fincham_step(q, wh, zero, I, 0.01);
  for (int k = 0; k < 3; k++) EXPECT_EQ(wh[k], wb[k]);
  double ws2[3];
  quat_rotate(q, wh, ws2);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(ws2[k], ws[k], 1e-12);
}

// quat_advance folds the 1/2 of dq/dt into the step length: the same bits as h * dq/dt
TEST(FinchamKernel, QuatAdvanceIsStepTimesDerivativeBitForBit)
{
  const double q[4] = {0.8, 0.3, -0.4, 0.33}, from[4] = {0.1, -0.7, 0.2, 0.5};
  const double w[3] = {0.7, -1.1, 0.4};
  for (const double h : {4.487442e-06, 0.01, 1.0 / 3.0, 1e-300}) {
    double qd[4], out[4];
    quat_derivative(q, w, qd);
    quat_advance(from, q, w, h, out);
    for (int k = 0; k < 4; k++) EXPECT_EQ(out[k], from[k] + h * qd[k]) << "h " << h;
  }
}
