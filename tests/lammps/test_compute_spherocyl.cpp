// ctest-label: physics
// compute erotate/spherocyl and compute temp/spherocyl against sums done here: energies,
// degrees of freedom (dof all|translate|rotate, spin yes|no), the KE tensor, thermo_modify temp,
// velocity ... temp, and the paper's T_tr, T_rot, T_tot through equal-style variables.
#include "lammps_fixture.h"

#include "compute.h"
#include "force.h"
#include "modify.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"

#include <cmath>
#include <string>

using namespace SpherocylTest;
using namespace SpherocylKernel;

namespace {

constexpr int NRODS = 30, NSPHERES = 10, NATOMS = NRODS + NSPHERES;

// 30 rods (type 1) and 10 spheres (type 2), random orientation, velocity, angular velocity
void mixture(Lammps &l)
{
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array",
          "region b block 0 0.5 0 0.5 0 0.5", "create_box 2 b",
          "create_atoms 1 random 30 4711 NULL", "create_atoms 2 random 10 4712 NULL",
          "group rods type 1", "group spheres type 2",
          "spherocyl/set rods diameter 0.02 length 0.04 density 2600 quat/random 99",
          "spherocyl/set spheres diameter 0.03 length 0 density 2600 quat/random 98",
          "variable vx atom normal(0,0.5,11)", "variable vy atom normal(0,0.5,12)",
          "variable vz atom normal(0,0.5,13)", "velocity all set v_vx v_vy v_vz",
          "variable wx atom normal(0,40,21)", "variable wy atom normal(0,40,22)",
          "variable wz atom normal(0,40,23)", "set group all omega v_wx v_wy v_wz"});
}

struct Sums {
  double ktr = 0.0, ktumble = 0.0, kspin = 0.0;    // 1/2 m v^2, 1/2 I w^2 (tumbling, axial)
  double tensor[6] = {0, 0, 0, 0, 0, 0};          // translational m v_a v_b
};

Sums sums(Lammps &l)
{
  Sums s;
  auto *a = l.atom();
  double *len = l.length();
  for (int i = 0; i < a->nlocal; i++) {
    const double m = a->rmass[i], *v = a->v[i];
    s.ktr += 0.5 * m * dot3(v, v);
    s.tensor[0] += m * v[0] * v[0];
    s.tensor[1] += m * v[1] * v[1];
    s.tensor[2] += m * v[2] * v[2];
    s.tensor[3] += m * v[0] * v[1];
    double I[3], R[3][3], wb[3];
    principal_inertia(m, a->radius[i], len[i], I);
    quat_to_mat(a->quat[i], R);
    space_to_body(R, a->omega[i], wb);
    if (len[i] > 0.0) {
      // I_perp |w - (w.a) a|^2 for the tumbling part, I_par (w.a)^2 for the spin
      double ax[3];
      quat_to_axis(a->quat[i], ax);
      const double wa = dot3(a->omega[i], ax), w2 = dot3(a->omega[i], a->omega[i]);
      s.ktumble += 0.5 * I[0] * (w2 - wa * wa);
      s.kspin += 0.5 * I[2] * wa * wa;
    } else {
      EXPECT_DOUBLE_EQ(I[0], I[2]);
      s.ktumble += 0.5 * I[0] * dot3(a->omega[i], a->omega[i]);
    }
  }
  return s;
}

double kB(Lammps &l)
{
  return l.lmp()->force->boltz;
}

double dof_of(Lammps &l, const std::string &id)
{
  return l.lmp()->modify->get_compute_by_id(id)->dof;
}

}    // namespace

TEST(ComputeERotateSpherocyl, MatchesDirectSum)
{
  Lammps l;
  mixture(l);
  l.cmds({"compute erot all erotate/spherocyl", "compute erods rods erotate/spherocyl",
          "thermo_style custom step c_erot c_erot[1] c_erot[2]", "run 0"});
  const Sums s = sums(l);
  EXPECT_GT(s.kspin, 0.0);
  EXPECT_NEAR(l.compute_scalar("erot"), s.ktumble + s.kspin, 1e-12 * (s.ktumble + s.kspin));
  EXPECT_NEAR(l.thermo("c_erot[1]"), s.ktumble, 1e-12 * s.ktumble);
  EXPECT_NEAR(l.thermo("c_erot[2]"), s.kspin, 1e-12 * s.kspin);
  EXPECT_LT(l.compute_scalar("erods"), l.compute_scalar("erot"));
}

TEST(ComputeERotateSpherocyl, NeedsSpherocylAtoms)
{
  Lammps l;
  l.cmds({"atom_style sphere", "region b block 0 1 0 1 0 1", "create_box 1 b",
          "create_atoms 1 single 0.5 0.5 0.5", "compute e all erotate/spherocyl"});
  const std::string err = l.error_of("run 0");
  EXPECT_NE(err.find("requires atom style spherocyl"), std::string::npos) << err;
}

TEST(ComputeTempSpherocyl, DegreesOfFreedomAndValues)
{
  Lammps l;
  mixture(l);
  l.cmds({"compute tall all temp/spherocyl", "compute ttr all temp/spherocyl dof translate",
          "compute trot all temp/spherocyl dof rotate",
          "compute tall2 all temp/spherocyl spin no",
          "compute trot2 all temp/spherocyl dof rotate spin no",
          "thermo_style custom step c_tall c_ttr c_trot c_tall2 c_trot2", "run 0"});
  const Sums s = sums(l);
  const double kb = kB(l);
  EXPECT_EQ(dof_of(l, "tall"), 6 * NATOMS - 3);
  EXPECT_EQ(dof_of(l, "ttr"), 3 * NATOMS - 3);
  EXPECT_EQ(dof_of(l, "trot"), 3 * NATOMS);
  EXPECT_EQ(dof_of(l, "tall2"), 6 * NATOMS - NRODS - 3);
  EXPECT_EQ(dof_of(l, "trot2"), 3 * NATOMS - NRODS);
  auto T = [&](double ke, double dof) { return 2.0 * ke / (dof * kb); };
  const double tol = 1e-12;
  EXPECT_NEAR(l.compute_scalar("tall") / T(s.ktr + s.ktumble + s.kspin, 6 * NATOMS - 3), 1.0, tol);
  EXPECT_NEAR(l.compute_scalar("ttr") / T(s.ktr, 3 * NATOMS - 3), 1.0, tol);
  EXPECT_NEAR(l.compute_scalar("trot") / T(s.ktumble + s.kspin, 3 * NATOMS), 1.0, tol);
  EXPECT_NEAR(l.compute_scalar("tall2") / T(s.ktr + s.ktumble, 6 * NATOMS - NRODS - 3), 1.0, tol);
  EXPECT_NEAR(l.compute_scalar("trot2") / T(s.ktumble, 3 * NATOMS - NRODS), 1.0, tol);

  // KE tensor: translational part as summed here; trace = 2 KE counted
  auto *c = l.lmp()->modify->get_compute_by_id("ttr");
  c->compute_vector();
  for (int k = 0; k < 4; k++) EXPECT_NEAR(c->vector[k], s.tensor[k], 1e-12 * s.ktr);
  auto *c2 = l.lmp()->modify->get_compute_by_id("tall2");
  c2->compute_vector();
  EXPECT_NEAR(c2->vector[0] + c2->vector[1] + c2->vector[2], 2.0 * (s.ktr + s.ktumble),
              1e-12 * s.ktr);
}

// The paper's granular temperatures (energies per dof, doc/physics_reference.rst) for the rods, two ways:
// from energies, T_tr = 2 KE_tr / (3 N), T_rot = E_tumble / N (compute erotate/spherocyl [1]);
// or as k_B x temp/spherocyl: T_tr = dof translate with extra/dof 0, T_rot = dof rotate spin no,
// T_tot = 3/5 T_tr + 2/5 T_rot = dof all spin no with extra/dof 0 (k_B of units si in LAMMPS
// is 1.3806504e-23).
TEST(ComputeTempSpherocyl, PaperTemperaturesThroughVariables)
{
  Lammps l;
  mixture(l);
  l.cmds({"compute ke rods ke", "compute erot rods erotate/spherocyl",
          "variable Ttr equal 2*c_ke/(3*count(rods))", "variable Trot equal c_erot[1]/count(rods)",
          "variable Ttot equal 0.6*v_Ttr+0.4*v_Trot",
          "compute Ttr rods temp/spherocyl dof translate", "compute_modify Ttr extra/dof 0",
          "compute Trot rods temp/spherocyl dof rotate spin no",
          "compute Ttot rods temp/spherocyl spin no", "compute_modify Ttot extra/dof 0",
          "variable kB equal 1.3806504e-23", "variable Ttr2 equal c_Ttr*v_kB",
          "variable Trot2 equal c_Trot*v_kB", "variable Ttot2 equal c_Ttot*v_kB",
          "thermo_style custom step v_Ttr v_Trot v_Ttot v_Ttr2 v_Trot2 v_Ttot2", "run 0"});
  EXPECT_EQ(kB(l), 1.3806504e-23);
  double ktr = 0.0, ktumble = 0.0;
  auto *a = l.atom();
  double *len = l.length();
  for (int i = 0; i < a->nlocal; i++) {
    if (a->type[i] != 1) continue;
    double I[3], R[3][3], wb[3];
    principal_inertia(a->rmass[i], a->radius[i], len[i], I);
    quat_to_mat(a->quat[i], R);
    space_to_body(R, a->omega[i], wb);
    ktr += 0.5 * a->rmass[i] * dot3(a->v[i], a->v[i]);
    ktumble += 0.5 * (I[0] * wb[0] * wb[0] + I[1] * wb[1] * wb[1]);
  }
  const double Ttr = 2.0 / (3.0 * NRODS) * ktr, Trot = ktumble / NRODS;
  for (const std::string suffix : {"", "2"}) {
    EXPECT_NEAR(l.variable("Ttr" + suffix) / Ttr, 1.0, 1e-12);
    EXPECT_NEAR(l.variable("Trot" + suffix) / Trot, 1.0, 1e-12);
    EXPECT_NEAR(l.variable("Ttot" + suffix) / (0.6 * Ttr + 0.4 * Trot), 1.0, 1e-12);
  }
}

TEST(ComputeTempSpherocyl, ThermoModifyTempAndVelocity)
{
  Lammps l;
  mixture(l);
  l.cmds({"compute ttr all temp/spherocyl dof translate", "compute tall all temp/spherocyl",
          "velocity all create 300 4711 temp ttr", "thermo_style custom step temp c_ttr",
          "thermo_modify temp tall", "fix integ all nve/fincham", "run 0"});
  EXPECT_NEAR(l.compute_scalar("ttr"), 300.0, 1e-9);
  EXPECT_NEAR(l.thermo("temp"), l.compute_scalar("tall"), 1e-12 * l.compute_scalar("tall"));
  // a free gas with nve/fincham: the total temperature is constant
  const double t0 = l.compute_scalar("tall");
  l.cmd("run 200");
  EXPECT_NEAR(l.compute_scalar("tall") / t0, 1.0, 1e-6);
}

TEST(ComputeTempSpherocyl, BadInput)
{
  Lammps l;
  mixture(l);
  EXPECT_NE(l.error_of("compute t all temp/spherocyl dof half").find("Unknown compute "
                                                                     "temp/spherocyl dof value"),
            std::string::npos);
  EXPECT_NE(l.error_of("compute t all temp/spherocyl colour red").find("Unknown compute "
                                                                       "temp/spherocyl keyword"),
            std::string::npos);
}
