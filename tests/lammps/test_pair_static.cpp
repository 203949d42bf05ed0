// ctest-label: physics
// pair spherocyl/hooke on fixed configurations (run 0): exact forces, torques and energy of
// named overlaps, finite differences of the energy, momentum and angular momentum balance of
// many contacts, and the sphere limit against LAMMPS pair granular.
#include "test_pair_helpers.h"

#include "atom.h"
#include "spherocyl_math.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace SpherocylTest;

namespace {

constexpr double KN = 2.8e6;
constexpr double D = 0.02;         // diameter: cap radius 0.01
constexpr double L = 0.04;         // cylinder length
constexpr double RHO = 2600.0;
constexpr double DELTA = 0.001;    // overlap of the static cases
constexpr double F0 = KN * DELTA;
constexpr double E0 = 0.5 * KN * DELTA * DELTA;

RodSpec R(double x, double y, double z, double ax, double ay, double az, double len = L)
{
  return RodSpec{1, D, len, RHO, {x, y, z}, {ax, ay, az}, {0, 0, 0}, {0, 0, 0}};
}

struct Expect {
  double fi[3], ti[3], tj[3];
};

// two rods, run 0: force on 1 (on 2: minus), torques of both, energy
void check_pair(const RodSpec &a, const RodSpec &b, const Expect &e)
{
  Lammps l;
  setup_rods(l, {a, b}, "spherocyl/hooke", {"* * kn 2.8e6 en 0.9"});
  l.cmds({"thermo_style custom step pe", "run 0"});
  const int i = l.index_of(1), j = l.index_of(2);
  double **f = l.atom()->f, **t = l.atom()->torque;
  const double ft = 1e-9 * F0, tt = 1e-9 * F0 * L;
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(f[i][k], e.fi[k], ft) << "force k=" << k;
    EXPECT_NEAR(f[j][k], -e.fi[k], ft) << "force k=" << k;
    EXPECT_NEAR(t[i][k], e.ti[k], tt) << "torque i k=" << k;
    EXPECT_NEAR(t[j][k], e.tj[k], tt) << "torque j k=" << k;
  }
  EXPECT_NEAR(l.thermo("pe"), E0, 1e-9 * E0);
}

}    // namespace

TEST(PairStatic, Spheres)
{
  check_pair(R(0, 0, 0, 0, 0, 1, 0.0), R(0.019, 0, 0, 0, 0, 1, 0.0),
             {{-F0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
}

TEST(PairStatic, ParallelAligned)
{
  check_pair(R(0, 0, 0, 1, 0, 0), R(0, 0.019, 0, 1, 0, 0), {{0, -F0, 0}, {0, 0, 0}, {0, 0, 0}});
}

TEST(PairStatic, ParallelOffset)
{
  // overlap of the axes x in [0.01, 0.02]: contact at x = 0.015, y = 0.0095
  check_pair(R(0, 0, 0, 1, 0, 0), R(0.03, 0.019, 0, -1, 0, 0),
             {{0, -F0, 0}, {0, 0, -0.015 * F0}, {0, 0, -0.015 * F0}});
}

TEST(PairStatic, Crossed)
{
  check_pair(R(0, 0, 0, 1, 0, 0), R(0, 0, 0.019, 0, 1, 0), {{0, 0, -F0}, {0, 0, 0}, {0, 0, 0}});
}

TEST(PairStatic, TShapedOffCentre)
{
  // rod 2 upright above x = 0.01; its lower cap centre 0.019 above rod 1's axis
  check_pair(R(0, 0, 0, 1, 0, 0), R(0.01, 0, 0.039, 0, 0, 1),
             {{0, 0, -F0}, {0, 0.01 * F0, 0}, {0, 0, 0}});
}

TEST(PairStatic, EndToEnd)
{
  check_pair(R(0, 0, 0, 1, 0, 0), R(0.059, 0, 0, 1, 0, 0), {{-F0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
}

TEST(PairStatic, NoContactBeyondOverlap)
{
  Lammps l;
  // bounding spheres overlap, capsules do not: parallel at distance 0.021
  setup_rods(l, {R(0, 0, 0, 1, 0, 0), R(0.01, 0.021, 0, 1, 0, 0)}, "spherocyl/hooke",
             {"* * kn 2.8e6 en 0.9"});
  l.cmds({"thermo_style custom step pe", "run 0"});
  EXPECT_EQ(l.thermo("pe"), 0.0);
  EXPECT_EQ(l.atom()->f[0][1], 0.0);
}

// Finite differences through LAMMPS: F = -dU/dx and torque = -dU/dtheta of pe
TEST(PairStatic, FiniteDifferencesThroughLammps)
{
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0;
  while (tested < 6) {
    RodSpec a = R(0, 0, 0, u(rng), u(rng), u(rng));
    RodSpec b = R(0.03 * u(rng), 0.03 * u(rng), 0.03 * u(rng), u(rng), u(rng), u(rng));
    Lammps l;
    setup_rods(l, {a, b}, "spherocyl/hooke", {"* * kn 2.8e6 en 1.0"});
    l.cmds({"thermo_style custom step pe", "run 0"});
    const double pe0 = l.thermo("pe");
    if (pe0 < 0.1 * E0) continue;    // need a real overlap
    tested++;
    const int i = l.index_of(1);
    const double f[3] = {l.atom()->f[i][0], l.atom()->f[i][1], l.atom()->f[i][2]};
    const double t[3] = {l.atom()->torque[i][0], l.atom()->torque[i][1], l.atom()->torque[i][2]};
    const double fscale = std::sqrt(2.0 * KN * pe0);
    const double eps = 1e-8, th = 1e-7;
    for (int k = 0; k < 3; k++) {
      double pe[2];
      for (int s = 0; s < 2; s++) {
        l.atom()->x[l.index_of(1)][k] += (s ? -2.0 : 1.0) * eps;
        l.cmd("run 0");
        pe[s] = l.thermo("pe");
      }
      l.atom()->x[l.index_of(1)][k] += eps;
      EXPECT_NEAR(f[k], -(pe[0] - pe[1]) / (2 * eps), 1e-5 * fscale) << "force " << k;
      // rotation by +-th about coordinate axis k: q' = (cos th/2, sin th/2 e_k) q
      double q0[4];
      for (int m = 0; m < 4; m++) q0[m] = l.atom()->quat[l.index_of(1)][m];
      for (int s = 0; s < 2; s++) {
        const double ang = s ? -th : th;
        double dq[4] = {std::cos(0.5 * ang), 0, 0, 0};
        dq[1 + k] = std::sin(0.5 * ang);
        double *q = l.atom()->quat[l.index_of(1)];
        q[0] = dq[0] * q0[0] - dq[1] * q0[1] - dq[2] * q0[2] - dq[3] * q0[3];
        q[1] = dq[0] * q0[1] + dq[1] * q0[0] + dq[2] * q0[3] - dq[3] * q0[2];
        q[2] = dq[0] * q0[2] - dq[1] * q0[3] + dq[2] * q0[0] + dq[3] * q0[1];
        q[3] = dq[0] * q0[3] + dq[1] * q0[2] - dq[2] * q0[1] + dq[3] * q0[0];
        l.cmd("run 0");
        pe[s] = l.thermo("pe");
      }
      for (int m = 0; m < 4; m++) l.atom()->quat[l.index_of(1)][m] = q0[m];
      EXPECT_NEAR(t[k], -(pe[0] - pe[1]) / (2 * th), 1e-5 * fscale * 0.06) << "torque " << k;
    }
  }
}

// Many overlapping rods with random velocities (damping on): total force and total torque
// about the origin (orbital plus spin) vanish to roundoff.
TEST(PairStatic, MomentumAndAngularMomentumBalance)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RodSpec> rods;
  for (int n = 0; n < 60; n++) {
    RodSpec r = R(0.06 * u(rng), 0.06 * u(rng), 0.06 * u(rng), u(rng), u(rng), u(rng),
                  0.02 + 0.02 * u(rng));
    for (int k = 0; k < 3; k++) {
      r.v[k] = u(rng);
      r.w[k] = 50 * u(rng);
    }
    rods.push_back(r);
  }
  Lammps l;
  setup_rods(l, rods, "spherocyl/hooke", {"* * kn 2.8e6 en 0.5"});
  l.cmds({"thermo_style custom step pe", "run 0"});
  ASSERT_GT(l.thermo("pe"), 0.0);
  double fsum[3] = {0, 0, 0}, lsum[3] = {0, 0, 0}, fabs_sum = 0.0;
  for (int i = 0; i < l.atom()->nlocal; i++) {
    double *x = l.atom()->x[i], *f = l.atom()->f[i], *t = l.atom()->torque[i];
    double xf[3];
    SpherocylKernel::cross3(x, f, xf);
    for (int k = 0; k < 3; k++) {
      fsum[k] += f[k];
      lsum[k] += xf[k] + t[k];
      fabs_sum += std::fabs(f[k]);
    }
  }
  ASSERT_GT(fabs_sum, 1e3);
  int contacts_with_spin = 0;
  for (int i = 0; i < l.atom()->nlocal; i++)
    if (std::fabs(l.atom()->torque[i][0]) > 1e-3) contacts_with_spin++;
  EXPECT_GT(contacts_with_spin, 5);
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(fsum[k], 0.0, 1e-13 * fabs_sum);
    EXPECT_NEAR(lsum[k], 0.0, 1e-13 * fabs_sum * 0.1);
  }
}

// l = 0 against pair granular hooke with damping coeff_restitution (frictionless).
// Both use gamma = 2 (-ln e)/sqrt(pi^2 + ln^2 e) sqrt(k m_i m_j/(m_i + m_j)); granular's
// hooke takes (k, e) as "hooke K E" when the damping model is coeff_restitution.
TEST(PairStatic, SphereLimitEqualsGranularHooke)
{
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 40;
  std::vector<RodSpec> spheres;
  for (int m = 0; m < n; m++) {
    const double d = 0.02 * (1.0 + 0.3 * u(rng));
    RodSpec s = R(0.04 * u(rng), 0.04 * u(rng), 0.04 * u(rng), 0, 0, 1, 0.0);
    s.diameter = d;
    s.density = 2600.0 * (1.0 + 0.5 * u(rng));
    for (int k = 0; k < 3; k++) {
      s.v[k] = u(rng);
      s.w[k] = 20 * u(rng);
    }
    spheres.push_back(s);
  }
  Lammps rods;
  setup_rods(rods, spheres, "spherocyl/hooke", {"* * kn 2.8e6 en 0.88"}, -0.1, 0.1);
  rods.cmds({"thermo_style custom step pe", "run 0"});

  // the same spheres in atom_style sphere: id type diameter density x y z
  std::ostringstream d;
  d.precision(17);
  d << "spheres\n\n" << n << " atoms\n1 atom types\n\n-0.1 0.1 xlo xhi\n-0.1 0.1 ylo yhi\n"
    << "-0.1 0.1 zlo zhi\n\nAtoms # sphere\n\n";
  for (int m = 0; m < n; m++)
    d << m + 1 << " 1 " << spheres[m].diameter << " " << spheres[m].density << " "
      << spheres[m].x[0] << " " << spheres[m].x[1] << " " << spheres[m].x[2] << "\n";
  d << "\nVelocities\n\n";
  for (int m = 0; m < n; m++)
    d << m + 1 << " " << spheres[m].v[0] << " " << spheres[m].v[1] << " " << spheres[m].v[2]
      << " " << spheres[m].w[0] << " " << spheres[m].w[1] << " " << spheres[m].w[2] << "\n";
  const std::string f = temp_path("spheres.data");
  write_file(f, d.str());
  Lammps gran;
  gran.cmds({"units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
             "comm_modify vel yes", "read_data " + f, "pair_style granular",
             "pair_coeff * * hooke 2.8e6 0.88 tangential linear_nohistory 0 0 "
             "damping coeff_restitution",
             "neighbor 0.005 bin", "run 0"});

  double fmax = 0.0;
  for (int m = 1; m <= n; m++)
    for (int k = 0; k < 3; k++)
      fmax = std::fmax(fmax, std::fabs(gran.atom()->f[gran.index_of(m)][k]));
  ASSERT_GT(fmax, 100.0);
  int compared = 0;
  double maxrel = 0.0;
  for (int m = 1; m <= n; m++) {
    const int a = rods.index_of(m), b = gran.index_of(m);
    ASSERT_NEAR(rods.atom()->rmass[a], gran.atom()->rmass[b], 1e-15 * gran.atom()->rmass[b]);
    for (int k = 0; k < 3; k++) {
      const double fg = gran.atom()->f[b][k], fr = rods.atom()->f[a][k];
      EXPECT_NEAR(fr, fg, 1e-12 * std::fmax(std::fabs(fg), 1e-3 * fmax)) << m << " " << k;
      // frictionless spheres: no torques in either
      EXPECT_NEAR(rods.atom()->torque[a][k], 0.0, 1e-14 * fmax);
      EXPECT_NEAR(gran.atom()->torque[b][k], 0.0, 1e-14 * fmax);
      if (fg != 0.0) compared++;
      maxrel = std::fmax(maxrel, std::fabs(fr - fg) / std::fmax(std::fabs(fg), 1e-3 * fmax));
    }
  }
  EXPECT_GT(compared, 30);
  if (std::getenv("PAIR_DEBUG"))
    std::fprintf(stderr, "sphere limit: %d force components, max relative difference %.3g\n",
                 compared, maxrel);
}

// virial of one T-shaped contact: W_ab = (x_i - x_j)_a F_b, pressure = tr W / (3 V)
TEST(PairStatic, VirialOfOffCentreContact)
{
  Lammps l;
  setup_rods(l, {R(0, 0, 0, 1, 0, 0), R(0.01, 0, 0.039, 0, 0, 1)}, "spherocyl/hooke",
             {"* * kn 2.8e6 en 0.9"});
  l.cmds({"thermo_style custom step press pxx pzz pxz", "run 0"});
  const double V = 8.0;    // box -1..1 cubed
  // F on 1 = (0, 0, -F0), x_1 - x_2 = (-0.01, 0, -0.039)
  EXPECT_NEAR(l.thermo("pzz"), 0.039 * F0 / V, 1e-9 * F0 / V);
  EXPECT_NEAR(l.thermo("pxz"), 0.01 * F0 / V, 1e-9 * F0 / V);
  EXPECT_NEAR(l.thermo("pxx"), 0.0, 1e-9 * F0 / V);
  EXPECT_NEAR(l.thermo("press"), 0.039 * F0 / (3 * V), 1e-9 * F0 / V);
}
