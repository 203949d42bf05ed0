// ctest-label: physics
// compute hcs/modes: density structure factor and momentum-mode energies on known fields
// (lattice: no density fluctuation; uniform random positions: S = 1; a shear wave
// v_x = A sin(2 pi y / L): all kinetic energy in the |n| = 1 transverse modes), bad input,
// and the CIC / mode-split kernels alone.
#include "lammps_fixture.h"

#include "compute.h"
#include "modify.h"
#include "spherocyl_modes.h"

#include <cmath>

using namespace SpherocylTest;
using namespace SpherocylKernel;

namespace {

// 32^3 atoms of mass 2 on a simple cubic lattice in a periodic unit-free cube of edge 8
void lattice_gas(Lammps &l, int ngrid)
{
  l.cmds({"units lj", "atom_style atomic", "atom_modify map array", "boundary p p p",
          "lattice sc 0.25 origin 0.1 0.1 0.1", "region box block 0 32 0 32 0 32",
          "create_box 1 box", "create_atoms 1 box", "mass 1 2.0",
          "compute modes all hcs/modes " + std::to_string(ngrid)});
}

double *vec(Lammps &l)
{
  auto c = l.lmp()->modify->get_compute_by_id("modes");
  c->compute_vector();
  return c->vector;
}

double **arr(Lammps &l)
{
  auto c = l.lmp()->modify->get_compute_by_id("modes");
  c->compute_array();
  return c->array;
}

}    // namespace

TEST(ModesKernel, CicWeightsWrapPeriodically)
{
  int j0, j1;
  double f;
  cic_1d(2.25, 8, j0, j1, f);
  EXPECT_EQ(j0, 2);
  EXPECT_EQ(j1, 3);
  EXPECT_DOUBLE_EQ(f, 0.25);
  cic_1d(7.5, 8, j0, j1, f);
  EXPECT_EQ(j0, 7);
  EXPECT_EQ(j1, 0);
  cic_1d(-0.25, 8, j0, j1, f);    // slightly outside the box before reneighbouring
  EXPECT_EQ(j0, 7);
  EXPECT_EQ(j1, 0);
  EXPECT_DOUBLE_EQ(f, 0.75);
  EXPECT_EQ(signed_index(5, 8), -3);
  EXPECT_EQ(signed_index(4, 8), 4);
}

TEST(ModesKernel, CicNodesAndChargesOfOneParticle)
{
  // grid 8^3 of spacing 0.5 from -1: x = (0.25, 2.9, -1.0) sits at s = (2.5, 7.8, 0)
  const double x[3] = {0.25, 2.9, -1.0}, lo[3] = {-1.0, -1.0, -1.0}, h[3] = {0.5, 0.5, 0.5};
  int cell[8];
  double w[8];
  cic_nodes(x, lo, h, 8, cell, w);
  double sum = 0.0;
  for (double wn : w) sum += wn;
  EXPECT_NEAR(sum, 1.0, 1e-15);
  EXPECT_EQ(cell[0], (2 * 8 + 7) * 8 + 0);
  EXPECT_NEAR(w[0], 0.5 * 0.2 * 1.0, 1e-15);
  EXPECT_EQ(cell[7], (3 * 8 + 0) * 8 + 1);    // y wraps to node 0
  EXPECT_NEAR(w[7], 0.5 * 0.8 * 0.0, 1e-15);
  EXPECT_NEAR(w[2], 0.5 * 0.8 * 1.0, 1e-15);
  const double v[3] = {1.0, 2.0, 3.0}, vcm[3] = {1.0, 0.0, 1.0};
  double q[4], m2v2, ke;
  mode_charges(2.0, v, vcm, q, m2v2, ke);
  EXPECT_DOUBLE_EQ(q[0], 2.0);
  EXPECT_DOUBLE_EQ(q[1], 0.0);
  EXPECT_DOUBLE_EQ(q[2], 4.0);
  EXPECT_DOUBLE_EQ(q[3], 4.0);
  EXPECT_DOUBLE_EQ(m2v2, 4.0 * 8.0);
  EXPECT_DOUBLE_EQ(ke, 8.0);
}

TEST(ModesKernel, SplitIntoLongitudinalAndTransverse)
{
  const int n[3] = {0, 2, 0};
  const double re[3] = {3.0, 4.0, 0.0}, im[3] = {0.0, -1.0, 2.0};
  double par2, perp2;
  split_mode(n, re, im, par2, perp2);
  EXPECT_DOUBLE_EQ(par2, 16.0 + 1.0);
  EXPECT_DOUBLE_EQ(perp2, 9.0 + 4.0);
  const int m[3] = {1, 0, 0};
  EXPECT_NEAR(cic_window(m, 16), std::pow(std::sin(M_PI / 16) / (M_PI / 16), 2), 1e-15);
}

TEST(Modes, LatticeAtRestHasNoFluctuations)
{
  Lammps l;
  lattice_gas(l, 8);
  l.cmd("velocity all create 1.0 4928459 dist gaussian");
  const double *v = vec(l);
  // a perfect lattice has no density mode at |n| = 1 (only multiples of the lattice)
  EXPECT_LT(v[0], 1e-12);
  // random velocities on the lattice: momentum modes at the thermal level
  EXPECT_GT(v[1], 0.2);
  EXPECT_LT(v[1], 3.0);
  EXPECT_LT(v[3], 1e-2);    // flow energy ~ 4/N of the total
}

TEST(Modes, ShearWaveIsTransverseAndHoldsAllEnergy)
{
  Lammps l;
  lattice_gas(l, 8);
  l.cmds({"variable vx atom 0.5*sin(2.0*PI*y/ly)", "velocity all set v_vx 0.0 0.0"});
  const double natoms = 32.0 * 32.0 * 32.0;
  const double *v = vec(l);
  // |j_perp|^2 = (m A N / 2)^2 at n = (0, +-1, 0), thermal level (2/3) m^2 A^2 N / 2:
  // 3N/4 on 2 of the 6 fundamental vectors, 0 on the others
  EXPECT_NEAR(v[1] / (natoms / 4.0), 1.0, 0.02);
  EXPECT_LT(v[2], 1e-6 * v[1]);
  EXPECT_NEAR(v[3], 1.0, 0.02);    // all kinetic energy in the fundamental shear mode
  // same along x: a longitudinal wave v_x = A sin(2 pi x / L)
  l.cmds({"variable wx atom 0.5*sin(2.0*PI*x/lx)", "velocity all set v_wx 0.0 0.0"});
  v = vec(l);
  EXPECT_NEAR(v[2] / (natoms / 2.0), 1.0, 0.02);    // 3N/2 on 2 of 6 vectors
  EXPECT_LT(v[1], 1e-6 * v[2]);
  EXPECT_LT(v[3], 1e-6);
}

TEST(Modes, RandomGasHasUnitStructureFactor)
{
  Lammps l;
  l.cmds({"units lj", "atom_style atomic", "boundary p p p", "region box block 0 10 0 10 0 10",
          "create_box 1 box", "create_atoms 1 random 20000 38764 NULL", "mass 1 1.0",
          "velocity all create 1.0 8273 dist gaussian", "compute modes all hcs/modes 16"});
  double **a = arr(l);
  // shells 2..5 hold ~400 independent modes: mean 1 with ~5 % noise (exponential |rho_k|^2)
  double s = 0.0, p = 0.0, q = 0.0, w = 0.0;
  for (int k = 1; k < 5; k++) {
    s += a[k][1] * a[k][4];
    p += a[k][2] * a[k][4];
    q += a[k][3] * a[k][4];
    w += a[k][4];
  }
  EXPECT_NEAR(s / w, 1.0, 0.2);
  EXPECT_NEAR(p / w, 1.0, 0.2);
  EXPECT_NEAR(q / w, 1.0, 0.2);
  EXPECT_NEAR(a[0][0], 2.0 * M_PI / 10.0 * (6 * 1.0 + 12 * std::sqrt(2.0)) / 18.0, 1e-9);
  EXPECT_DOUBLE_EQ(a[0][4], 18.0);    // |n| = 1 and sqrt 2 round to shell 1
}

TEST(Modes, BadInput)
{
  Lammps l;
  l.cmds({"units lj", "atom_style atomic", "region box block 0 1 0 1 0 1", "create_box 1 box"});
  EXPECT_NE(l.error_of("compute m all hcs/modes 2").find("Ngrid must be between 4 and 256"),
            std::string::npos);
  EXPECT_NE(l.error_of("compute m all hcs/modes").find("expected Ngrid"), std::string::npos);
  Lammps f;
  f.cmds({"units lj", "atom_style atomic", "boundary p f p", "region box block 0 1 0 1 0 1",
          "create_box 1 box", "mass 1 1.0", "compute m all hcs/modes 8",
          "thermo_style custom step c_m[1]"});
  EXPECT_NE(f.error_of("run 0").find("periodic in x, y and z"), std::string::npos);
}
