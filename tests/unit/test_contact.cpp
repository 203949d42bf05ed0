// Contact kernels (spherocyl_contact.h): geometry of named configurations, damping from
// restitution against a numerically integrated oscillator, effective mass against an impulse
// computed with the full inertia tensor, force = -grad U and torque = -dU/dtheta by finite
// differences, momentum and angular momentum balance, tangential spring and Coulomb limit.
#include "spherocyl_contact.h"
#include "spherocyl_inertia.h"

#include "random_unit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace SpherocylKernel;
using SpherocylTest::random_unit;

namespace {

struct Rod {
  double x[3], a[3], h, r;
};

Rod rod(double x, double y, double z, double ax, double ay, double az, double l, double r)
{
  const double n = std::sqrt(ax * ax + ay * ay + az * az);
  return Rod{{x, y, z}, {ax / n, ay / n, az / n}, 0.5 * l, r};
}

bool geom(const Rod &i, const Rod &j, ContactGeom &g)
{
  return contact_geometry(i.x, i.a, i.h, i.r, j.x, j.a, j.h, j.r, g);
}

double energy(const Rod &i, const Rod &j, double kn)
{
  ContactGeom g;
  if (!geom(i, j, g)) return 0.0;
  return 0.5 * kn * g.delta * g.delta;
}

ContactParams elastic(double kn)
{
  ContactParams p{};
  p.kn = kn;
  p.update_history = 1;
  return p;
}

// rotate unit vector a by angle th about unit axis e (Rodrigues)
void rotate(const double a[3], const double e[3], double th, double out[3])
{
  double c[3];
  cross3(e, a, c);
  const double ea = dot3(e, a);
  for (int k = 0; k < 3; k++)
    out[k] = a[k] * std::cos(th) + c[k] * std::sin(th) + e[k] * ea * (1.0 - std::cos(th));
}

const double ZERO[3] = {0.0, 0.0, 0.0};

}    // namespace

TEST(ContactGeometry, SpheresOverlapping)
{
  const Rod i = rod(0, 0, 0, 0, 0, 1, 0.0, 0.5), j = rod(0.36, 0.48, 0, 1, 0, 0, 0.0, 0.3);
  ContactGeom g;
  ASSERT_TRUE(geom(i, j, g));
  EXPECT_NEAR(g.dist, 0.6, 1e-15);
  EXPECT_NEAR(g.delta, 0.2, 1e-15);
  EXPECT_NEAR(g.n[0], -0.6, 1e-15);    // from j to i
  EXPECT_NEAR(g.n[1], -0.8, 1e-15);
  // surfaces at 0.5 from i (towards j) and 0.3 from j: midway at 0.4 along j - i
  EXPECT_NEAR(g.c[0], 0.4 * 0.6, 1e-15);
  EXPECT_NEAR(g.c[1], 0.4 * 0.8, 1e-15);
  ContactGeom h;
  EXPECT_FALSE(geom(i, rod(0.6, 0.8, 0, 1, 0, 0, 0.0, 0.3), h));
}

TEST(ContactGeometry, ParallelAlignedAndOffset)
{
  // two rods along x, side by side: contact in the middle, normal along y
  ContactGeom g;
  ASSERT_TRUE(geom(rod(0, 0, 0, 1, 0, 0, 2.0, 0.1), rod(0, 0.15, 0, 1, 0, 0, 2.0, 0.1), g));
  EXPECT_NEAR(g.delta, 0.05, 1e-15);
  EXPECT_NEAR(g.n[1], -1.0, 1e-15);
  EXPECT_NEAR(g.c[0], 0.0, 1e-15);
  EXPECT_NEAR(g.c[1], 0.075, 1e-15);
  // offset by 1.2 along the axis: overlap x in [0.2, 1], contact at x = 0.6
  ASSERT_TRUE(geom(rod(0, 0, 0, 1, 0, 0, 2.0, 0.1), rod(1.2, 0.15, 0, -1, 0, 0, 2.0, 0.1), g));
  EXPECT_NEAR(g.c[0], 0.6, 1e-15);
  EXPECT_NEAR(g.arm_j[0], -0.6, 1e-15);
}

TEST(ContactGeometry, CrossedAndTShaped)
{
  ContactGeom g;
  // crossed at right angles, one above the other
  ASSERT_TRUE(geom(rod(0, 0, 0.15, 1, 0, 0, 2.0, 0.1), rod(0, 0, 0, 0, 1, 0, 2.0, 0.1), g));
  EXPECT_NEAR(g.delta, 0.05, 1e-15);
  EXPECT_NEAR(g.n[2], 1.0, 1e-15);
  EXPECT_NEAR(g.c[2], 0.075, 1e-15);
  // axes intersecting exactly: normal perpendicular to both axes, delta = r_i + r_j
  ASSERT_TRUE(geom(rod(0.3, 0, 0, 1, 0, 0, 2.0, 0.1), rod(0, 0, 0, 0, 1, 0, 2.0, 0.1), g));
  EXPECT_NEAR(g.delta, 0.2, 1e-15);
  EXPECT_NEAR(std::fabs(g.n[2]), 1.0, 1e-15);
  // T-shape, off centre: the end cap of j (along y, centre at y = 1.15) touches i at x = 0.4
  ASSERT_TRUE(geom(rod(0, 0, 0, 1, 0, 0, 2.0, 0.1), rod(0.4, 1.15, 0, 0, 1, 0, 2.0, 0.1), g));
  EXPECT_NEAR(g.delta, 0.05, 1e-15);
  EXPECT_NEAR(g.n[1], -1.0, 1e-15);
  EXPECT_NEAR(g.c[0], 0.4, 1e-15);
  EXPECT_NEAR(g.c[1], 0.075, 1e-15);
  EXPECT_NEAR(g.arm_i[0], 0.4, 1e-15);
  EXPECT_NEAR(g.arm_j[1], -1.075, 1e-14);
}

TEST(ContactGeometry, EndToEndAndRodSphere)
{
  ContactGeom g;
  ASSERT_TRUE(geom(rod(0, 0, 0, 1, 0, 0, 2.0, 0.1), rod(2.15, 0, 0, 1, 0, 0, 2.0, 0.1), g));
  EXPECT_NEAR(g.delta, 0.05, 1e-14);
  EXPECT_NEAR(g.n[0], -1.0, 1e-15);
  EXPECT_NEAR(g.c[0], 1.075, 1e-14);
  // sphere against the cylinder side
  ASSERT_TRUE(geom(rod(0, 0, 0, 0, 0, 1, 2.0, 0.1), rod(0.25, 0, 0.7, 1, 0, 0, 0.0, 0.2), g));
  EXPECT_NEAR(g.delta, 0.05, 1e-15);
  EXPECT_NEAR(g.c[2], 0.7, 1e-15);
  // the bounding-sphere test rejects far pairs
  EXPECT_FALSE(geom(rod(0, 0, 0, 1, 0, 0, 2.0, 0.1), rod(0, 5, 0, 1, 0, 0, 2.0, 0.1), g));
}

// gamma from e: integrate m x'' + gamma x' + k x = 0 (x = overlap) by RK4 and measure.
TEST(Damping, RestitutionAndCollisionTimeOfOscillator)
{
  const double k = 2.8e6, m = 1.428e-2;
  for (double e : {0.5, 0.88, 0.9, 0.96, 1.0}) {
    const double gamma = damping_prefactor(e) * std::sqrt(k * m);
    // the paper's form sqrt(4 k m / ((pi / ln(1/e))^2 + 1))
    if (e < 1.0) {
      const double paper = std::sqrt(4.0 * k * m / (std::pow(PI / std::log(1.0 / e), 2) + 1.0));
      EXPECT_NEAR(gamma, paper, 1e-12 * paper);
    } else {
      EXPECT_EQ(gamma, 0.0);
    }
    const double tc = collision_time(k, m, e);
    const double dt = tc / 20000.0, v0 = 1.0;
    double x = 0.0, v = v0, t = 0.0;
    auto acc = [&](double xx, double vv) { return -(k * xx + gamma * vv) / m; };
    while (true) {
      const double k1x = v, k1v = acc(x, v);
      const double k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
      const double k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
      const double k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
      const double xn = x + dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
      const double vn = v + dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
      if (xn < 0.0) {
        // linear interpolation to x = 0
        const double f = x / (x - xn);
        t += f * dt;
        v = v + f * (vn - v);
        break;
      }
      x = xn;
      v = vn;
      t += dt;
    }
    EXPECT_NEAR(-v / v0, e, 1e-6) << e;
    EXPECT_NEAR(t, tc, 1e-4 * tc) << e;
  }
  // the paper's collision time pi sqrt(m_12 / k_n) for e -> 1
  EXPECT_NEAR(collision_time(2.8e6, 2.856445e-2 / 2, 1.0), 2.243721e-4, 1e-9);
}

// 1/m* from the impulse response: a unit impulse along n at c changes the normal relative
// velocity by 1/m*. Computed here with full 3x3 inertia tensors R diag(I) R^T inverted.
TEST(Damping, EffectiveMassAgainstImpulse)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int m = 0; m < 200; m++) {
    double q[2][4], R[2][3][3], axis[2][3], Ib[2][3];
    const double mass[2] = {1.0 + u(rng) * 0.5, 2.0 + u(rng) * 0.5};
    for (int b = 0; b < 2; b++) {
      for (int k = 0; k < 4; k++) q[b][k] = u(rng);
      quat_normalize(q[b]);
      quat_to_mat(q[b], R[b]);
      quat_to_axis(q[b], axis[b]);
      principal_inertia(mass[b], 0.1 + 0.05 * b, 0.4 * (1.0 + u(rng)), Ib[b]);
    }
    ContactGeom g{};
    random_unit(rng, g.n);
    for (int k = 0; k < 3; k++) {
      g.arm_i[k] = 0.3 * u(rng);
      g.arm_j[k] = 0.3 * u(rng);
    }
    // impulse +n on i at arm_i, -n on j at arm_j: dv, dw of each
    double dvn = 0.0;
    for (int b = 0; b < 2; b++) {
      const double sign = b == 0 ? 1.0 : -1.0;
      const double *arm = b == 0 ? g.arm_i : g.arm_j;
      double J[3] = {sign * g.n[0], sign * g.n[1], sign * g.n[2]}, L[3], Lb[3], wb[3], w[3],
             wxa[3];
      cross3(arm, J, L);
      space_to_body(R[b], L, Lb);
      for (int k = 0; k < 3; k++) wb[k] = Lb[k] / Ib[b][k];
      body_to_space(R[b], wb, w);
      cross3(w, arm, wxa);
      for (int k = 0; k < 3; k++) dvn += sign * (J[k] / mass[b] + wxa[k]) * g.n[k];
    }
    const double ii[2] = {Ib[0][0], Ib[0][2]}, ij[2] = {Ib[1][0], Ib[1][2]};
    const double mstar = effective_mass(g, mass[0], axis[0], ii, mass[1], axis[1], ij);
    EXPECT_NEAR(1.0 / mstar, dvn, 1e-12 * dvn);
  }
  // central contact of spheres: m* is the reduced mass
  ContactGeom g{};
  g.n[0] = 1.0;
  g.arm_i[0] = -0.5;
  g.arm_j[0] = 0.5;
  const double ax[3] = {0, 0, 1}, in[2] = {0.1, 0.1};
  EXPECT_NEAR(effective_mass(g, 2.0, ax, in, 3.0, ax, in), 1.2, 1e-15);
}

// Elastic part: F_i = -dU/dx_i, tau_i . e = -dU/dtheta_i(e), and the same for j.
TEST(HookeForce, FiniteDifferencesOnRandomPairs)
{
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  const double kn = 1.0e4;
  int tested = 0;
  while (tested < 500) {
    Rod i = rod(0, 0, 0, u(rng), u(rng), u(rng), 2.0 * u01(rng), 0.1 + 0.1 * u01(rng));
    Rod j = rod(u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), 2.0 * u01(rng),
                0.1 + 0.1 * u01(rng));
    if (tested % 5 == 0) j.h = 0.0;    // some spheres
    ContactGeom g;
    if (!geom(i, j, g) || g.delta < 1e-3 || g.dist < 1e-3) continue;
    tested++;
    ContactForce f;
    hooke_force(g, ZERO, ZERO, ZERO, ZERO, elastic(kn), nullptr, f);
    EXPECT_NEAR(f.energy, 0.5 * kn * g.delta * g.delta, 1e-15 * f.energy);
    const double eps = 1e-7;
    const double fscale = kn * g.delta;
    for (int k = 0; k < 3; k++) {
      Rod ip = i, im = i;
      ip.x[k] += eps;
      im.x[k] -= eps;
      const double fd = -(energy(ip, j, kn) - energy(im, j, kn)) / (2 * eps);
      EXPECT_NEAR(f.f[k], fd, 1e-5 * fscale) << "force " << k << " pair " << tested;
      // rotation about the coordinate axis e_k through each rod's centre
      double e[3] = {0, 0, 0};
      e[k] = 1.0;
      Rod ir = i, il = i, jr = j, jl = j;
      rotate(i.a, e, eps, ir.a);
      rotate(i.a, e, -eps, il.a);
      rotate(j.a, e, eps, jr.a);
      rotate(j.a, e, -eps, jl.a);
      const double ti = -(energy(ir, j, kn) - energy(il, j, kn)) / (2 * eps);
      const double tj = -(energy(i, jr, kn) - energy(i, jl, kn)) / (2 * eps);
      const double tscale = fscale * (i.h + j.h + i.r + j.r);
      EXPECT_NEAR(f.torque_i[k], ti, 1e-5 * tscale) << "torque i " << k << " pair " << tested;
      EXPECT_NEAR(f.torque_j[k], tj, 1e-5 * tscale) << "torque j " << k << " pair " << tested;
    }
  }
}

// One contact: total force zero, total torque about the origin zero, no spin torque
// about either rod's own axis (frictionless), with damping and arbitrary velocities.
TEST(HookeForce, MomentumAndAngularMomentumBalance)
{
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  int tested = 0;
  double shear[3] = {0, 0, 0};
  while (tested < 1000) {
    Rod i = rod(10 + u(rng), -3 + u(rng), 7 + u(rng), u(rng), u(rng), u(rng), 2 * u01(rng), 0.2);
    Rod j = rod(10 + u(rng), -3 + u(rng), 7 + u(rng), u(rng), u(rng), u(rng), 2 * u01(rng), 0.2);
    ContactGeom g;
    if (!geom(i, j, g)) continue;
    const bool friction = tested % 2;
    tested++;
    double vi[3], wi[3], vj[3], wj[3];
    for (int k = 0; k < 3; k++) {
      vi[k] = u(rng);
      wi[k] = u(rng);
      vj[k] = u(rng);
      wj[k] = u(rng);
    }
    ContactParams p = elastic(1.0e4);
    p.gamman = 30.0;
    if (friction) {
      p.kt = 5.0e3;
      p.gammat = 10.0;
      p.mu = 0.5;
      p.dt = 1e-3;
      for (int k = 0; k < 3; k++) shear[k] = 1e-3 * u(rng);
    }
    ContactForce f;
    hooke_force(g, vi, wi, vj, wj, p, friction ? shear : nullptr, f);
    double li[3], lj[3];
    cross3(i.x, f.f, li);
    const double fj[3] = {-f.f[0], -f.f[1], -f.f[2]};
    cross3(j.x, fj, lj);
    const double scale = std::sqrt(dot3(f.f, f.f)) * 12.0;
    for (int k = 0; k < 3; k++) {
      const double total = f.torque_i[k] + f.torque_j[k] + li[k] + lj[k];
      EXPECT_NEAR(total, 0.0, 1e-14 * scale);
    }
    if (!friction && g.dist > 1e-9) {
      EXPECT_NEAR(dot3(f.torque_i, i.a), 0.0, 1e-13 * scale);
      EXPECT_NEAR(dot3(f.torque_j, j.a), 0.0, 1e-13 * scale);
    }
  }
}

TEST(HookeForce, NormalDampingAndClipping)
{
  ContactGeom g;
  ASSERT_TRUE(geom(rod(0, 0, 0, 1, 0, 0, 0.0, 0.5), rod(-0.9, 0, 0, 1, 0, 0, 0.0, 0.5), g));
  ContactParams p = elastic(100.0);
  p.gamman = 40.0;
  const double vi[3] = {2.0, 0, 0};    // separating fast: v_n = +2
  ContactForce f;
  hooke_force(g, vi, ZERO, ZERO, ZERO, p, nullptr, f);
  EXPECT_NEAR(f.fnormal, 100.0 * 0.1 - 40.0 * 2.0, 1e-12);    // attractive, not clipped
  EXPECT_NEAR(f.f[0], f.fnormal, 1e-12);
  p.limit_damping = 1;
  hooke_force(g, vi, ZERO, ZERO, ZERO, p, nullptr, f);
  EXPECT_EQ(f.fnormal, 0.0);
  // the contact-point velocity includes rotation: w_j x arm_j moving j towards i
  p.limit_damping = 0;
  const double wj[3] = {0, 0, 1.0};
  ContactGeom h;
  ASSERT_TRUE(geom(rod(0, 0.3, 0, 1, 0, 0, 0.0, 0.2), rod(0, 0, 0, 1, 0, 0, 2.0, 0.15), h));
  // contact at x = 0 on j's axis: w x arm = 0 there; shift i to x = 0.5: arm_j = (0.5, .., 0)
  ASSERT_TRUE(geom(rod(0.5, 0.3, 0, 1, 0, 0, 0.0, 0.2), rod(0, 0, 0, 1, 0, 0, 2.0, 0.15), h));
  hooke_force(h, ZERO, ZERO, ZERO, wj, p, nullptr, f);
  // v_cj = w x (0.5, y, 0) = (-y, 0.5, 0): v_n = -(0.5) along n = +y
  EXPECT_NEAR(f.fnormal, 100.0 * 0.05 + 40.0 * 0.5, 1e-12);
}

TEST(HookeForce, TangentialStickSlipAndEnergy)
{
  // sphere i resting on rod j with overlap 0.01, sliding along x
  ContactGeom g;
  ASSERT_TRUE(geom(rod(0, 0.34, 0, 1, 0, 0, 0.0, 0.2), rod(0, 0, 0, 1, 0, 0, 2.0, 0.15), g));
  ContactParams p = elastic(1.0e4);
  p.kt = 2.0e3;
  p.mu = 0.3;
  p.dt = 1e-4;
  const double fn = 1.0e4 * 0.01;
  double shear[3] = {0, 0, 0};
  const double vi[3] = {0.05, 0, 0};
  ContactForce f;
  // stick: spring force grows by kt v dt per step
  hooke_force(g, vi, ZERO, ZERO, ZERO, p, shear, f);
  EXPECT_NEAR(shear[0], 0.05 * 1e-4, 1e-18);
  EXPECT_NEAR(f.f[0], -2.0e3 * 0.05e-4, 1e-12);
  EXPECT_NEAR(f.energy, 0.5e4 * 1e-4 + 0.5 * 2.0e3 * 0.25e-10, 1e-13);
  // torque on the rod from the tangential force at c = (0, 0.145, 0), midway between the surfaces
  EXPECT_NEAR(f.torque_j[2], 0.145 * f.f[0], 1e-15);
  int steps = 0;
  while (f.ftang < p.mu * fn - 1e-12 && steps < 100000) {
    hooke_force(g, vi, ZERO, ZERO, ZERO, p, shear, f);
    steps++;
  }
  // slip starts when kt * shear reaches mu Fn, after mu Fn / (kt v dt) steps
  EXPECT_NEAR(steps + 1, p.mu * fn / (p.kt * 0.05 * p.dt), 1.0);
  for (int s = 0; s < 100; s++) hooke_force(g, vi, ZERO, ZERO, ZERO, p, shear, f);
  EXPECT_NEAR(std::fabs(f.f[0]), p.mu * fn, 1e-12);
  EXPECT_NEAR(f.ftang, p.mu * fn, 1e-12);
  EXPECT_NEAR(shear[0], p.mu * fn / p.kt, 1e-15);    // spring saturated
  // history is rotated into the new tangent plane with its length kept
  double tilted[3] = {1e-3, 1e-3, 0};
  const double len = std::sqrt(dot3(tilted, tilted));
  hooke_force(g, ZERO, ZERO, ZERO, ZERO, p, tilted, f);
  EXPECT_NEAR(tilted[1], 0.0, 1e-18);
  EXPECT_NEAR(std::sqrt(dot3(tilted, tilted)), std::min(len, p.mu * fn / p.kt), 1e-15);
}

// Friction never adds energy: over any path of tangential motion the work put in against the
// tangential force is at least the change of stored spring energy.
TEST(HookeForce, FrictionDissipates)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ContactGeom g;
  ASSERT_TRUE(geom(rod(0, 0.34, 0, 1, 0, 0, 0.0, 0.2), rod(0, 0, 0, 1, 0, 0, 2.0, 0.15), g));
  ContactParams p = elastic(1.0e4);
  p.kt = 2.0e3;
  p.gammat = 0.5;
  p.mu = 0.3;
  p.dt = 1e-4;
  double shear[3] = {0, 0, 0};
  double work_in = 0.0;
  const double e0 = 0.5 * 1.0e4 * g.delta * g.delta;
  ContactForce f;
  double v[3] = {0, 0, 0};
  for (int s = 0; s < 20000; s++) {
    if (s % 500 == 0) {
      v[0] = u(rng);
      v[2] = u(rng);
    }
    hooke_force(g, v, ZERO, ZERO, ZERO, p, shear, f);
    work_in += -(f.f[0] * v[0] + f.f[2] * v[2]) * p.dt;
    ASSERT_GE(work_in, f.energy - e0 - 1e-15) << s;
  }
  EXPECT_GT(work_in - (f.energy - e0), 1e-3);    // it did dissipate
}

// contact_damping: reduced mass (paper) or effective mass; both agree for central contacts
TEST(Damping, ContactDampingModes)
{
  const double pref = damping_prefactor(0.88), kn = 2.8e6;
  const double ax[3] = {1, 0, 0}, ay[3] = {0, 1, 0};
  ContactGeom g;
  // crossed rods, contact off the centre of rod i (x = 0.02)
  const double xoff[3] = {0.02, 0, 0.019}, xmid[3] = {0, 0, 0.019};
  ASSERT_TRUE(contact_geometry(ZERO, ax, 0.03, 0.01, xoff, ay, 0.02, 0.01, g));
  const double mi = 0.03, mj = 0.02;
  const double red = contact_damping(0, pref, kn, g, mi, 0.01, 0.06, ax, mj, 0.01, 0.04, ay);
  EXPECT_NEAR(red, pref * std::sqrt(kn * mi * mj / (mi + mj)), 1e-12 * red);
  double Ii[3], Ij[3];
  principal_inertia(mi, 0.01, 0.06, Ii);
  principal_inertia(mj, 0.01, 0.04, Ij);
  const double ii[2] = {Ii[0], Ii[2]}, ij[2] = {Ij[0], Ij[2]};
  const double mstar = effective_mass(g, mi, ax, ii, mj, ay, ij);
  const double eff = contact_damping(1, pref, kn, g, mi, 0.01, 0.06, ax, mj, 0.01, 0.04, ay);
  EXPECT_NEAR(eff, pref * std::sqrt(kn * mstar), 1e-12 * eff);
  EXPECT_LT(eff, 0.9 * red);    // rotation softens an off-centre contact
  // at the centres: no lever arm across the normal, m* = m_r
  ASSERT_TRUE(contact_geometry(ZERO, ax, 0.03, 0.01, xmid, ay, 0.02, 0.01, g));
  EXPECT_NEAR(contact_damping(1, pref, kn, g, mi, 0.01, 0.06, ax, mj, 0.01, 0.04, ay),
              contact_damping(0, pref, kn, g, mi, 0.01, 0.06, ax, mj, 0.01, 0.04, ay), 1e-12);
  EXPECT_EQ(contact_damping(1, damping_prefactor(1.0), kn, g, mi, 0.01, 0.06, ax, mj, 0.01,
                            0.04, ay),
            0.0);
}
