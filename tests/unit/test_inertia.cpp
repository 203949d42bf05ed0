// Volume, mass and principal moments of a spherocylinder against the check values of
// doc/physics_reference.rst (Spherocylinder geometry and inertia)
// and an independent Monte-Carlo-free numerical integration over slices.
#include "spherocyl_inertia.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace SpherocylKernel;

namespace {
constexpr double RHO = 2600.0;
constexpr double VP = 1.098633e-5;    // paper's particle volume

double radius_for(double xi) { return std::cbrt(VP / (PI * (2.0 * xi - 2.0 / 3.0))); }

// Independent check: integrate I_perp and I_par over thin slices along the axis (midpoint rule).
void slice_inertia(double r, double l, double &iperp, double &ipar, double &vol)
{
  const int n = 200000;
  const double zmax = 0.5 * l + r;
  const double dz = 2.0 * zmax / n;
  iperp = ipar = vol = 0.0;
  for (int k = 0; k < n; k++) {
    const double z = -zmax + (k + 0.5) * dz;
    const double zc = std::fabs(z) - 0.5 * l;
    const double a2 = zc > 0.0 ? r * r - zc * zc : r * r;    // slice radius squared
    if (a2 <= 0.0) continue;
    const double dm = RHO * PI * a2 * dz;
    vol += PI * a2 * dz;
    ipar += 0.5 * dm * a2;
    iperp += dm * (0.25 * a2 + z * z);
  }
}
}    // namespace

TEST(Inertia, SphereLimit)
{
  const double r = radius_for(1.0);
  EXPECT_NEAR(r, 1.379075e-2, 1e-8);
  const double m = RHO * volume(r, 0.0);
  EXPECT_NEAR(m, 2.856445e-2, 1e-7);
  const double sphere = 0.4 * m * r * r;
  EXPECT_NEAR(inertia_parallel(RHO, r, 0.0), sphere, 1e-15);
  EXPECT_NEAR(inertia_perpendicular(RHO, r, 0.0), sphere, 1e-15);
  EXPECT_NEAR(sphere, 2.173011e-6, 1e-12);
}

TEST(Inertia, PaperCheckValuesXi3)
{
  const double r = radius_for(3.0);
  const double l = 2.0 * r * (3.0 - 1.0);
  EXPECT_NEAR(r, 8.687630e-3, 1e-9);
  EXPECT_NEAR(l, 3.475052e-2, 1e-8);
  EXPECT_NEAR(volume(r, l), VP, 1e-12);
  // doc/physics_reference.rst's moments hold for the rounded r and l (7 significant digits)
  const double rq = 8.687630e-3, lq = 3.475052e-2;
  EXPECT_NEAR(inertia_parallel(RHO, rq, lq), 1.024052e-6, 1e-12);
  EXPECT_NEAR(inertia_perpendicular(RHO, rq, lq), 5.740083e-6, 1e-12);
}

TEST(Inertia, AgreesWithSliceIntegration)
{
  for (double xi : {1.0, 1.5, 2.0, 3.0, 4.0, 10.0}) {
    const double r = radius_for(xi);
    const double l = 2.0 * r * (xi - 1.0);
    double iperp, ipar, vol;
    slice_inertia(r, l, iperp, ipar, vol);
    EXPECT_NEAR(volume(r, l) / vol, 1.0, 1e-8) << "xi=" << xi;
    EXPECT_NEAR(inertia_parallel(RHO, r, l) / ipar, 1.0, 1e-8) << "xi=" << xi;
    EXPECT_NEAR(inertia_perpendicular(RHO, r, l) / iperp, 1.0, 1e-8) << "xi=" << xi;
  }
}

TEST(Inertia, PrincipalFromMass)
{
  const double r = 0.01, l = 0.05;
  const double m = RHO * volume(r, l);
  double in[3];
  principal_inertia(m, r, l, in);
  EXPECT_DOUBLE_EQ(in[0], in[1]);
  EXPECT_NEAR(in[0] / inertia_perpendicular(RHO, r, l), 1.0, 1e-14);
  EXPECT_NEAR(in[2] / inertia_parallel(RHO, r, l), 1.0, 1e-14);
  EXPECT_GT(in[0], in[2]);
}
