// ctest-label: restart
// pair spherocyl/hooke through write_restart / read_restart: coefficients and settings, and
// the tangential spring history of a sliding contact (fix neigh/history).
#include "test_pair_helpers.h"

#include "atom.h"

#include <cmath>

using namespace SpherocylTest;

namespace {

RodSpec R(double x, double y, double z, double ax, double ay, double az, double len, int type)
{
  return RodSpec{type, 0.02, len, 2600.0, {x, y, z}, {ax, ay, az}, {0, 0, 0}, {0, 0, 0}};
}

// tangential part of the force on the sphere (atom 2) resting on the rod along x (atom 1)
void tangential_force(Lammps &l, double ft[3])
{
  const double *xs = l.atom()->x[l.index_of(2)], *xr = l.atom()->x[l.index_of(1)];
  const double *f = l.atom()->f[l.index_of(2)];
  double n[3] = {0.0, xs[1] - xr[1], xs[2] - xr[2]};
  const double d = std::sqrt(n[1] * n[1] + n[2] * n[2]);
  n[1] /= d;
  n[2] /= d;
  const double fn = f[1] * n[1] + f[2] * n[2];
  for (int k = 0; k < 3; k++) ft[k] = f[k] - fn * n[k];
}

}    // namespace

TEST(PairRestart, CoefficientsAndSettings)
{
  // two types, crossed and T contacts, random-ish velocities: damping effective matters
  std::vector<RodSpec> rods = {R(0, 0, 0, 1, 0, 0, 0.04, 1), R(0.01, 0.005, 0.019, 0, 1, 0, 0.03, 2),
                               R(0.012, 0, -0.038, 0, 0.3, 1, 0.04, 2)};
  rods[0].v[0] = 0.3;
  rods[1].w[2] = 20.0;
  rods[2].v[2] = 0.4;
  rods[2].w[0] = -10.0;
  Lammps a;
  setup_rods(a, rods, "spherocyl/hooke damping effective limit_damping",
             {"1 1 kn 1e6 en 0.9", "2 2 kn 3e6 en 0.7 kt 1e6 gammat 3 mu 0.3",
              "1 2 kn 2e6 en 0.5"},
             -1, 1, "f f f", 2);
  a.cmds({"thermo_style custom step pe", "run 0"});
  auto f0 = std::vector<double>();
  for (int t = 1; t <= 3; t++)
    for (int k = 0; k < 3; k++) {
      f0.push_back(a.atom()->f[a.index_of(t)][k]);
      f0.push_back(a.atom()->torque[a.index_of(t)][k]);
    }
  const double pe0 = a.thermo("pe");
  ASSERT_GT(pe0, 0.0);
  const std::string file = temp_path("coeff.restart");
  a.cmd("write_restart " + file);

  Lammps b;
  b.cmds({"read_restart " + file, "comm_modify vel yes", "thermo_style custom step pe", "run 0"});
  std::size_t n = 0;
  for (int t = 1; t <= 3; t++)
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(b.atom()->f[b.index_of(t)][k], f0[n++]) << t << " " << k;
      EXPECT_EQ(b.atom()->torque[b.index_of(t)][k], f0[n++]) << t << " " << k;
    }
  EXPECT_EQ(b.thermo("pe"), pe0);

  // without the settings the forces differ: the restart really carried them
  Lammps c;
  c.cmds({"read_restart " + file, "comm_modify vel yes", "pair_style spherocyl/hooke",
          "pair_coeff 1 1 kn 1e6 en 0.9", "pair_coeff 2 2 kn 3e6 en 0.7 kt 1e6 gammat 3 mu 0.3",
          "pair_coeff 1 2 kn 2e6 en 0.5", "run 0"});
  double diff = 0.0;
  for (int t = 1; t <= 3; t++)
    diff += std::fabs(c.atom()->f[c.index_of(t)][2] - b.atom()->f[b.index_of(t)][2]);
  EXPECT_GT(diff, 1e-3);
}

// A sphere sliding on a rod under a constant load, stopped and restarted mid-slide:
// the continued run equals the uninterrupted one, and the first force after reading the
// restart already carries the stored tangential spring.
TEST(PairRestart, FrictionHistory)
{
  const double fn = 5.0, kn = 2.8e6;
  RodSpec rod = R(0, 0, 0, 1, 0, 0, 0.2, 1);
  RodSpec sph = R(0.01, 0, 0.02 - fn / kn, 0, 0, 1, 0.0, 1);
  sph.v[0] = 0.5;
  sph.v[1] = 0.2;
  const std::vector<std::string> run_setup = {
      "group ball id 2", "fix 1 ball nve", "fix 2 ball addforce 0 0 -5", "timestep 1e-6"};

  Lammps a;
  setup_rods(a, {rod, sph}, "spherocyl/hooke", {"* * kn 2.8e6 en 0.5 kt 8e5 mu 0.5"}, -0.2, 0.2);
  a.cmds(run_setup);
  a.cmd("run 400");
  double ft_before[3];
  tangential_force(a, ft_before);
  ASSERT_LT(ft_before[0], -0.1);    // friction acts
  const std::string file = temp_path("slide.restart");
  a.cmd("write_restart " + file);
  a.cmd("run 1500");    // slips to rest and sticks

  Lammps b;
  b.cmds({"read_restart " + file, "comm_modify vel yes", "neighbor 0.005 bin",
          "neigh_modify delay 0 every 1 check yes"});
  b.cmds(run_setup);
  b.cmd("run 0");
  // no tangential damping here: the spring alone gives the tangential force of the last step
  // (the normal force differs: its dashpot sees the full-step velocity now)
  double ft_after[3];
  tangential_force(b, ft_after);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(ft_after[k], ft_before[k], 1e-12 * fn) << k;
  b.cmd("run 1500");
  for (int t = 1; t <= 2; t++)
    for (int k = 0; k < 3; k++) {
      EXPECT_NEAR(b.atom()->x[b.index_of(t)][k], a.atom()->x[a.index_of(t)][k], 1e-14);
      EXPECT_NEAR(b.atom()->v[b.index_of(t)][k], a.atom()->v[a.index_of(t)][k], 1e-12);
    }
}

