// Rod-wall kernels (spherocyl_wall.h): closest axis points to planes and to the inside of a z
// cylinder against brute-force sampling of the segment, the contact geometry, the force as
// -grad U of U = 1/2 k_n delta^2 (translation and rotation, finite differences), damping with
// the rod mass and with the effective mass (against the full inertia tensor), the wall
// velocity in the relative velocity, the Coulomb limit, and the golden-section search of the
// region walls.
#include "spherocyl_wall.h"

#include "random_unit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace SpherocylKernel;
using SpherocylTest::random_unit;

namespace {

constexpr double KN = 1.0e4;

// smallest of f over the segment by sampling (the reference)
template <class F> double sampled_min(const double x[3], const double a[3], double h, F f)
{
  constexpr int N = 20000;
  double best = 1e300;
  for (int k = 0; k <= N; k++) {
    const double s = -h + 2.0 * h * k / N;
    const double p[3] = {x[0] + s * a[0], x[1] + s * a[1], x[2] + s * a[2]};
    best = std::min(best, f(p));
  }
  return best;
}

ContactRod make_rod(const double x[3], const double a[3], double l, double r, double m)
{
  ContactRod ri{};
  for (int k = 0; k < 3; k++) {
    ri.x[k] = x[k];
    ri.axis[k] = a[k];
  }
  ri.half_length = 0.5 * l;
  ri.radius = r;
  ri.mass = m;
  return ri;
}

ContactSettings settings(int effective = 0)
{
  return {effective, 0, 1, 1.0e-5, 0.0};
}

// potential energy of a rod against the floor z = 0 (and its force) from the kernels
double floor_energy(const double x[3], const double a[3], double h, double r)
{
  WallPoint wp;
  axis_plane_closest(x, a, h, 2, 0.0, 1.0, wp);
  ContactGeom g;
  if (!wall_geometry(x, a, r, wp, g)) return 0.0;
  return 0.5 * KN * g.delta * g.delta;
}

}    // namespace

TEST(Wall, PlaneClosestPointIsTheSampledMinimum)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; trial++) {
    double x[3] = {u(rng), u(rng), u(rng)}, a[3], n[3];
    random_unit(rng, a);
    random_unit(rng, n);
    const double h = 0.5 * (1.0 + u(rng)), off = 0.3 * u(rng);
    WallPoint wp;
    plane_closest(x, a, h, n, off, wp);
    const double ref = sampled_min(x, a, h, [&](const double p[3]) { return dot3(n, p) - off; });
    // a linear function: the sampled minimum is an end, exactly the kernel's
    EXPECT_NEAR(wp.d, ref, 1e-14);
    EXPECT_EQ(std::fabs(wp.s), h);
    const double p[3] = {x[0] + wp.s * a[0], x[1] + wp.s * a[1], x[2] + wp.s * a[2]};
    EXPECT_NEAR(dot3(n, p) - off, wp.d, 1e-15);
    for (int k = 0; k < 3; k++) EXPECT_EQ(wp.n[k], n[k]);
  }
}

TEST(Wall, PlaneParallelRodTouchesAtItsMiddle)
{
  const double x[3] = {0.1, 0.2, 0.004}, a[3] = {0.6, 0.8, 0.0};
  WallPoint wp;
  axis_plane_closest(x, a, 0.008, 2, 0.0, 1.0, wp);
  EXPECT_EQ(wp.s, 0.0);
  EXPECT_EQ(wp.d, 0.004);
  // upper wall: normal -z, distance hi - z of the highest point
  const double b[3] = {0.0, 0.6, 0.8};
  axis_plane_closest(x, b, 0.01, 2, 0.02, -1.0, wp);
  EXPECT_DOUBLE_EQ(wp.s, 0.01);
  EXPECT_DOUBLE_EQ(wp.d, 0.02 - (0.004 + 0.008));
  EXPECT_EQ(wp.n[2], -1.0);
}

TEST(Wall, CylinderClosestPointIsTheSampledMinimum)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double R = 2.0;
  for (int trial = 0; trial < 200; trial++) {
    double x[3] = {u(rng), u(rng), u(rng)}, a[3];
    random_unit(rng, a);
    const double h = 0.5 * (1.0 + u(rng));
    WallPoint wp;
    zcylinder_closest(x, a, h, R, wp);
    const double ref =
        sampled_min(x, a, h, [&](const double p[3]) { return R - std::hypot(p[0], p[1]); });
    EXPECT_NEAR(wp.d, ref, 1e-14);    // concave along the axis: the minimum is an end
    const double p[3] = {x[0] + wp.s * a[0], x[1] + wp.s * a[1], x[2] + wp.s * a[2]};
    const double rho = std::hypot(p[0], p[1]);
    EXPECT_NEAR(wp.n[0], -p[0] / rho, 1e-15);
    EXPECT_NEAR(wp.n[1], -p[1] / rho, 1e-15);
    EXPECT_EQ(wp.n[2], 0.0);
  }
  // a rod along z touches at its middle
  const double x[3] = {1.5, 0.0, 0.3}, z[3] = {0.0, 0.0, 1.0};
  WallPoint wp;
  zcylinder_closest(x, z, 0.4, R, wp);
  EXPECT_EQ(wp.s, 0.0);
  EXPECT_DOUBLE_EQ(wp.d, 0.5);
}

TEST(Wall, GeometryOverlapAndContactPoint)
{
  // rod at 30 degrees to the floor, lower end 0.3 r below the cap radius
  const double r = 0.004, l = 0.016, th = M_PI / 6.0;
  const double a[3] = {std::cos(th), 0.0, std::sin(th)};
  const double x[3] = {0.05, 0.02, 0.7 * r + 0.5 * l * std::sin(th)};
  WallPoint wp;
  axis_plane_closest(x, a, 0.5 * l, 2, 0.0, 1.0, wp);
  ContactGeom g;
  ASSERT_TRUE(wall_geometry(x, a, r, wp, g));
  EXPECT_NEAR(g.delta, 0.3 * r, 1e-15);
  EXPECT_NEAR(wp.s, -0.5 * l, 0.0);
  // contact point midway between the rod surface (z = -0.3 r) and the floor (z = 0)
  EXPECT_NEAR(g.c[2], -0.15 * r, 1e-15);
  EXPECT_NEAR(g.c[0], x[0] - 0.5 * l * std::cos(th), 1e-15);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(g.arm_i[k], g.c[k] - x[k], 1e-17);
  // no contact at d = r
  wp.d = r;
  EXPECT_FALSE(wall_geometry(x, a, r, wp, g));
}

TEST(Wall, ForceAndTorqueAreMinusGradientOfTheSpringEnergy)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r = 0.004, l = 0.016, m = 2.8e-3;
  for (int trial = 0; trial < 50; trial++) {
    double a[3];
    random_unit(rng, a);
    const double zlow = std::fabs(a[2]) * 0.5 * l;
    const double x[3] = {u(rng), u(rng), zlow + r * (0.5 + 0.4 * u(rng))};
    const ContactRod ri = make_rod(x, a, l, r, m);
    WallPoint wp;
    axis_plane_closest(x, a, ri.half_length, 2, 0.0, 1.0, wp);
    ContactResult res;
    const ContactCoeffs c = contact_coeffs(KN, 1.0, 0.0, 0.0, 0.0);
    const double v0[3] = {0.0, 0.0, 0.0};
    ASSERT_TRUE(wall_contact(ri, wp, v0, c, settings(), nullptr, res));
    EXPECT_NEAR(res.cf.energy, floor_energy(x, a, ri.half_length, r), 1e-18);
    const double eps = 1e-8;
    for (int k = 0; k < 3; k++) {
      double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
      xp[k] += eps;
      xm[k] -= eps;
      const double fd = -(floor_energy(xp, a, ri.half_length, r) -
                          floor_energy(xm, a, ri.half_length, r)) / (2 * eps);
      EXPECT_NEAR(res.cf.f[k], fd, 1e-6 * KN * r) << "trial " << trial << " k " << k;
    }
    // torque about e: -dU/dtheta for a rotation of the axis about e through the centre
    for (int k = 0; k < 3; k++) {
      double e[3] = {0.0, 0.0, 0.0}, ap[3], am[3];
      e[k] = 1.0;
      double ex[3];
      cross3(e, a, ex);
      for (int j = 0; j < 3; j++) {
        ap[j] = a[j] + eps * ex[j];
        am[j] = a[j] - eps * ex[j];
      }
      const double np = std::sqrt(dot3(ap, ap)), nm = std::sqrt(dot3(am, am));
      for (int j = 0; j < 3; j++) {
        ap[j] /= np;
        am[j] /= nm;
      }
      const double fd = -(floor_energy(x, ap, ri.half_length, r) -
                          floor_energy(x, am, ri.half_length, r)) / (2 * eps);
      EXPECT_NEAR(res.cf.torque_i[k], fd, 1e-6 * KN * r * l) << "trial " << trial;
    }
    // the wall gets no torque and the frictionless force is along the normal
    EXPECT_EQ(res.cf.f[0], 0.0);
    EXPECT_EQ(res.cf.f[1], 0.0);
  }
}

TEST(Wall, DampingWithTheRodMassAndWithTheEffectiveMass)
{
  const double r = 0.004, l = 0.016, m = 2.8e-3, en = 0.5;
  const double th = 0.4;
  const double a[3] = {std::cos(th), 0.0, std::sin(th)};
  const double x[3] = {0.0, 0.0, 0.5 * l * std::sin(th) + 0.9 * r};
  WallPoint wp;
  axis_plane_closest(x, a, 0.5 * l, 2, 0.0, 1.0, wp);
  ContactGeom g;
  ASSERT_TRUE(wall_geometry(x, a, r, wp, g));
  const double pre = damping_prefactor(en);
  EXPECT_DOUBLE_EQ(wall_damping(0, pre, KN, g, m, r, l, a), pre * std::sqrt(KN * m));

  // effective mass from the full space-frame inertia tensor I = R diag(Ip, Ip, Ia) R^T
  double I[3];
  principal_inertia(m, r, l, I);
  double Iinv[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      Iinv[i][j] = (i == j ? 1.0 / I[0] : 0.0) + a[i] * a[j] * (1.0 / I[2] - 1.0 / I[0]);
  double u[3];
  cross3(g.arm_i, g.n, u);
  double q = 0.0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) q += u[i] * Iinv[i][j] * u[j];
  const double mstar = 1.0 / (1.0 / m + q);
  EXPECT_NEAR(wall_damping(1, pre, KN, g, m, r, l, a), pre * std::sqrt(KN * mstar),
              1e-12 * pre * std::sqrt(KN * m));
  EXPECT_LT(mstar, m);
  // end-on (vertical rod): the lever arm is along n, m* = m
  const double z[3] = {0.0, 0.0, 1.0}, xz[3] = {0.0, 0.0, 0.5 * l + 0.9 * r};
  axis_plane_closest(xz, z, 0.5 * l, 2, 0.0, 1.0, wp);
  ASSERT_TRUE(wall_geometry(xz, z, r, wp, g));
  EXPECT_NEAR(wall_damping(1, pre, KN, g, m, r, l, z), pre * std::sqrt(KN * m), 1e-12);
  EXPECT_EQ(wall_damping(1, 0.0, KN, g, m, r, l, z), 0.0);
}

TEST(Wall, WallVelocityEntersTheRelativeVelocity)
{
  // a rod at rest on a floor moving with +x: friction drags it along +x, capped at mu F_n;
  // a rod moving with the floor feels no tangential force
  const double r = 0.004, l = 0.016, m = 2.8e-3;
  const double a[3] = {1.0, 0.0, 0.0}, x[3] = {0.0, 0.0, 0.99 * r};
  ContactRod ri = make_rod(x, a, l, r, m);
  const ContactCoeffs c = contact_coeffs(KN, 0.9, 3.0e3, 0.0, 0.5);
  WallPoint wp;
  axis_plane_closest(x, a, 0.5 * l, 2, 0.0, 1.0, wp);
  EXPECT_EQ(wp.s, 0.0);
  const double vwall[3] = {1.0, 0.0, 0.0};
  double shear[3] = {0.0, 0.0, 0.0};
  ContactResult res;
  ContactSettings s = settings();
  s.dt = 1.0;    // one large step: the spring alone would exceed the Coulomb limit
  ASSERT_TRUE(wall_contact(ri, wp, vwall, c, s, shear, res));
  const double fn = KN * 0.01 * r;
  EXPECT_NEAR(res.cf.fnormal, fn, 1e-12);
  EXPECT_NEAR(res.cf.f[0], 0.5 * fn, 1e-12);    // along the wall's motion, at mu F_n
  EXPECT_NEAR(res.cf.ftang, 0.5 * fn, 1e-12);
  EXPECT_LT(shear[0], 0.0);    // the spring of the rod relative to the wall points back
  // moving with the wall: no slip, no new spring
  for (int k = 0; k < 3; k++) ri.v[k] = vwall[k];
  double shear0[3] = {0.0, 0.0, 0.0};
  ASSERT_TRUE(wall_contact(ri, wp, vwall, c, s, shear0, res));
  EXPECT_EQ(res.cf.ftang, 0.0);
  // off the wall: the spring is forgotten
  wp.d = 2.0 * r;
  EXPECT_FALSE(wall_contact(ri, wp, vwall, c, s, shear, res));
  EXPECT_EQ(shear[0], 0.0);
}

TEST(Wall, CylinderSurfaceVelocityFollowsFixWallGran)
{
  // fix wall/gran: v = vshear (y, -x) / rho at the contact; normal n = -(x, y) / rho
  const double n[3] = {-0.6, -0.8, 0.0};    // contact at (0.6, 0.8) R
  double v[3];
  zcylinder_surface_velocity(n, 2.0, v);
  EXPECT_DOUBLE_EQ(v[0], 2.0 * 0.8);
  EXPECT_DOUBLE_EQ(v[1], -2.0 * 0.6);
  EXPECT_EQ(v[2], 0.0);
}

TEST(Wall, GoldenSectionFindsTheMinimum)
{
  double fmin;
  int calls = 0;
  auto f = [&](double s) {
    calls++;
    return (s - 0.3) * (s - 0.3) + 1.0;
  };
  const double s = golden_section_min(f, -1.0, 1.0, 1e-6, fmin);
  EXPECT_NEAR(s, 0.3, 1e-6);
  EXPECT_NEAR(fmin, 1.0, 1e-12);
  EXPECT_LT(calls, 35);
  // distance to the outside of a sphere of radius 1 along a chord at distance 1.2: convex
  auto d = [](double s) { return std::sqrt(1.44 + (s - 0.1) * (s - 0.1)) - 1.0; };
  golden_section_min(d, -0.5, 0.5, 1e-3 * 0.1, fmin);
  EXPECT_NEAR(fmin, 0.2, 0.5 * 1.0 / 1.2 * 1e-8 + 1e-15);    // 1/2 kappa tol^2
}

TEST(Wall, FixedWallsOfBothPlanesAndTheCylinder)
{
  // a vertical rod in a slit a little narrower than it: both planes push, with opposite forces
  const double r = 0.004, l = 0.016, m = 2.8e-3;
  const double z[3] = {0.0, 0.0, 1.0}, x[3] = {0.0, 0.0, 0.01};
  const ContactRod ri = make_rod(x, z, l, r, m);
  FixedWalls w{2, 1, 1, 0.01 - 0.5 * l - r + 1e-4, 0.01 + 0.5 * l + r - 2e-4, 0.0,
               {0.0, 0.0, 0.0}, 0.0};
  const ContactCoeffs c = contact_coeffs(KN, 1.0, 0.0, 0.0, 0.0);
  ContactResult res[2];
  int which[2];
  ASSERT_EQ(fixed_wall_contacts(ri, w, c, settings(), nullptr, res, which), 2);
  EXPECT_EQ(which[0], 0);
  EXPECT_EQ(which[1], 1);
  EXPECT_NEAR(res[0].cf.f[2], KN * 1e-4, 1e-9);
  EXPECT_NEAR(res[1].cf.f[2], -KN * 2e-4, 1e-9);
  // only the upper plane
  w.has_lo = 0;
  ASSERT_EQ(fixed_wall_contacts(ri, w, c, settings(), nullptr, res, which), 1);
  EXPECT_EQ(which[0], 1);
  // the z cylinder: the rod at x = R - r + 1e-4 touches it with 1e-4, pushed towards -x
  FixedWalls cyl{WALL_ZCYLINDER, 0, 0, 0.0, 0.0, 0.05, {0.0, 0.0, 0.0}, 0.0};
  const double xc[3] = {0.05 - r + 1e-4, 0.0, 0.0};
  double shear[3] = {0.0, 0.0, 0.0};
  ASSERT_EQ(fixed_wall_contacts(make_rod(xc, z, l, r, m), cyl, c, settings(), shear, res, which),
            1);
  EXPECT_NEAR(res[0].cf.f[0], -KN * 1e-4, 1e-9);
}
