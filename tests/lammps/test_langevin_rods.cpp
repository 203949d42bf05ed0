// ctest-label: physics
// fix langevin ... omega yes on rods with fix nve/fincham (doc/howto_dem.rst). Its rotational
// friction is isotropic, gamma = (10/3) I_s / damp with I_s = 2/5 m r^2 (sphere of the cap
// radius), and its noise matches that gamma. So rods reach the right rotational equipartition
// (k T per rod in tumbling, k T / 2 in spin, with the rod inertia), but tumbling relaxes with
// the time I_perp / gamma, not the sphere's 0.3 damp.
#include "lammps_fixture.h"

#include "spherocyl_inertia.h"

#include <cmath>
#include <iostream>
#include <string>

using namespace SpherocylTest;

namespace {

constexpr double R = 0.5, LEN = 2.0, RHO = 1.0, DAMP = 1.0, DT = 0.005;

// free rods (no pair style), random orientations, at rest
void free_rods(Lammps &l, int n)
{
  l.cmds({"units lj", "atom_style spherocyl", "atom_modify map array", "boundary p p p",
          "region b block 0 60 0 60 0 60", "create_box 1 b",
          "create_atoms 1 random " + std::to_string(n) + " 4711 NULL",
          "spherocyl/set all diameter 1 length 2 density 1 quat/random 99",
          "fix 1 all nve/fincham", "fix t all langevin 1.0 1.0 1.0 12345 omega yes",
          "compute rot all erotate/spherocyl", "compute k all ke",
          "timestep " + std::to_string(DT)});
}

// rotational friction of fix langevin and the tumbling time of the rod
double gamma_rot()
{
  const double m = RHO * SpherocylKernel::volume(R, LEN);
  return 10.0 / 3.0 * 0.4 * m * R * R / DAMP;
}
double tau_perp()
{
  return SpherocylKernel::inertia_perpendicular(RHO, R, LEN) / gamma_rot();
}

}    // namespace

TEST(LangevinRods, RotationalEquipartitionWithRodInertia)
{
  const int n = 1000;
  Lammps l;
  free_rods(l, n);
  // 10 tumbling times to equilibrate, then the average over 20 more (200 samples)
  const int nequil = static_cast<int>(10.0 * tau_perp() / DT);
  const int every = static_cast<int>(0.1 * tau_perp() / DT);
  l.cmd("run " + std::to_string(nequil));
  l.cmds({"reset_timestep 0", "fix av all ave/time " + std::to_string(every) + " 200 " + std::to_string(200 * every) +
              " c_rot[1] c_rot[2] c_k",
          "run " + std::to_string(200 * every)});
  const double tumble = l.thermo("f_av[1]") / n, spin = l.thermo("f_av[2]") / n,
               ke = l.thermo("f_av[3]") / n;
  std::cout << "  per rod, in units of kT: tumbling " << tumble << " (1), spin " << spin
            << " (0.5), translation " << ke << " (1.5); tau_perp = " << tau_perp() << "\n";
  EXPECT_NEAR(tumble, 1.0, 0.03);
  EXPECT_NEAR(spin, 0.5, 0.015);
  EXPECT_NEAR(ke, 1.5, 0.045);
}

// from rest, E_tumble / (N kT) = 1 - exp(-2 gamma t / I_perp): at t = tau_perp / 2 it is
// 1 - 1/e = 0.632; with the sphere's relaxation time 0.3 damp it would be 1 - exp(-tau_perp/0.3)
TEST(LangevinRods, TumblingRelaxesWithRodInertia)
{
  const int n = 8000;
  Lammps l;
  free_rods(l, n);
  const int nsteps = static_cast<int>(std::lround(0.5 * tau_perp() / DT));
  l.cmd("run " + std::to_string(nsteps));
  const double t = nsteps * DT;
  const double expect = 1.0 - std::exp(-2.0 * t / tau_perp());
  const double sphere = 1.0 - std::exp(-2.0 * t / (0.3 * DAMP));
  const double got = l.thermo("c_rot[1]") / n;
  std::cout << "  E_tumble / (N kT) at t = " << t << ": " << got << " (rod inertia " << expect
            << ", sphere inertia " << sphere << ")\n";
  // statistical spread of one sample: about expect / sqrt(n) = 0.007
  EXPECT_NEAR(got, expect, 0.035);
}
