// ctest-label: physics
// Elastic gas of rods (xi = 3, e_n = 1, the paper's k_n, mass and dt = t_c/50) integrated with
// fix nve/fincham and pair spherocyl/hooke: the total energy (translational + rotational + pair)
// is conserved, and collisions bring translation and tumbling to equipartition per degree of
// freedom (the gas starts with no rotation at all). Skipped if the pair style is not built.
#include "lammps_fixture.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

using namespace SpherocylTest;

namespace {

// paper parameters (doc/physics_reference.rst): V_p = 1.098633e-5 m^3, xi = 3: r = 8.687630e-3 m,
// l = 3.475052e-2 m; m = 2.856445e-2 kg; t_c = pi sqrt(m/2 / k_n) = 2.243721e-4 s
constexpr double DT = 2.243721e-4 / 50.0;
constexpr int NSIDE = 7;    // 343 rods on a cubic lattice, eta = 0.045 as in the paper

// full precision (std::to_string would round to 6 decimals)
std::string num(double x)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

std::string setup_error(Lammps &l)
{
  const double vp = 1.098633e-5, eta = 0.045, natoms = NSIDE * NSIDE * NSIDE;
  const double box = std::cbrt(natoms * vp / eta);    // 0.4375 m; lattice spacing 6.25 cm
  const double a = box / NSIDE;                       // > rod length 5.21 cm: no overlaps
  return l.error_of(
      {"units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
       "lattice sc " + num(a) + " origin 0.5 0.5 0.5",
       "region b block 0 " + std::to_string(NSIDE) + " 0 " + std::to_string(NSIDE) + " 0 " +
           std::to_string(NSIDE),
       "create_box 1 b", "create_atoms 1 box",
       "spherocyl/set all diameter 1.737526e-2 length 3.475052e-2 density 2600 quat/random 4711",
       "pair_style spherocyl/hooke", "pair_coeff * * kn 2.8e6 en 1.0",
       "neighbor 0.005 bin", "neigh_modify every 1 delay 0 check yes",
       "compute ttr all temp/spherocyl dof translate",
       // v_th = sqrt(k_B T/m) = 5 m/s: overlaps stay below ~10 % of r, a few collisions per rod
       "velocity all create 5.172e22 8765 dist gaussian mom yes temp ttr",
       "set group all omega 0 0 0", "fix integ all nve/fincham",
       "timestep " + num(DT),
       "compute erot all erotate/spherocyl", "compute ke all ke",
       "variable etot equal c_ke+c_erot+pe",
       "variable Ttr equal 2*c_ke/(3*atoms)", "variable Trot equal c_erot[1]/atoms",
       "thermo_style custom step pe v_etot v_Ttr v_Trot", "thermo 1000"});
}

}    // namespace

TEST(ElasticRodGas, EnergyConservedAndEquipartition)
{
  Lammps l;
  const std::string err = setup_error(l);
  if (err.find("Unrecognized pair style") != std::string::npos)
    GTEST_SKIP() << "pair_style spherocyl/hooke not built: " << err;
  ASSERT_EQ(err, "");
  l.cmd("run 0");
  const double e0 = l.variable("etot"), ttr0 = l.variable("Ttr");
  EXPECT_EQ(l.variable("Trot"), 0.0);

  const auto start = std::chrono::steady_clock::now();
  double max_drift = 0.0, ratio_sum = 0.0;
  int nratio = 0;
  const int nchunks = 20;
  for (int c = 1; c <= nchunks; c++) {
    l.cmd("run 1000 post no");
    max_drift = std::fmax(max_drift, std::fabs(l.variable("etot") / e0 - 1.0));
    if (c > 3 * nchunks / 4) {    // the last quarter, ~ 5000 steps
      ratio_sum += l.variable("Trot") / l.variable("Ttr");
      nratio++;
    }
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double ratio = ratio_sum / nratio;
  std::printf("343 rods, 20000 steps at t_c/50 (%.1f s): max |E/E0 - 1| = %.3e, "
              "T_rot/T_tr (last quarter) = %.3f, T_tr/T_tr(0) = %.3f\n",
              secs, max_drift, ratio, l.variable("Ttr") / ttr0);
  EXPECT_LT(max_drift, 5e-4);
  // from T_rot = 0: tumbling reaches equipartition with translation
  EXPECT_NEAR(ratio, 1.0, 0.15);
  // energy went from translation into the two tumbling dof: T_tr -> 3/5 T_tr(0) at equilibrium
  EXPECT_NEAR(l.variable("Ttr") / ttr0, 0.6, 0.1);
}
