// ctest-label: physics
// compute spherocyl/order: parallel rods give S = 1 and their axis as director; two
// perpendicular families the exact tensor (1/4, 1/4, -1/2); spheres and atoms outside the
// group are left out; the mean per-atom P2 equals S; isotropic axes (spherocyl/set quat/random
// and spherocyl/create orient random) give S inside the Monte-Carlo distribution of S for that
// many isotropic unit vectors; empty groups and bad input.
#include "test_dem_helpers.h"

#include "compute.h"
#include "modify.h"

#include <cmath>
#include <iostream>
#include <string>

using namespace SpherocylTest;

namespace {

void box(Lammps &l, int ntypes = 2)
{
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "boundary p p p",
          "region b block 0 1 0 1 0 1", "create_box " + std::to_string(ntypes) + " b"});
}

double vec(Lammps &l, int k)
{
  return l.thermo("c_o[" + std::to_string(k) + "]");
}

}    // namespace

TEST(ComputeSpherocylOrder, ParallelRodsGiveSOneAndTheirAxis)
{
  Lammps l;
  box(l);
  l.cmds({"create_atoms 1 random 200 11 NULL", "create_atoms 2 random 50 12 NULL",
          "group rods type 1", "group sph type 2",
          "spherocyl/set rods diameter 0.01 length 0.03 density 1000 axis 1 -2 3",
          // spheres along z: they must not count
          "spherocyl/set sph diameter 0.02 length 0 density 1000 axis 0 0 1",
          "compute o all spherocyl/order", "run 0"});
  const double n = std::sqrt(14.0), a[3] = {1.0 / n, -2.0 / n, 3.0 / n};
  EXPECT_NEAR(l.thermo("c_o"), 1.0, 1e-12);
  EXPECT_NEAR(vec(l, 1), 1.0, 1e-12);
  // director sign: largest component positive
  for (int k = 0; k < 3; k++) EXPECT_NEAR(vec(l, 2 + k), a[k], 1e-12) << k;
  const double q[6] = {1.5 * a[0] * a[0] - 0.5, 1.5 * a[1] * a[1] - 0.5, 1.5 * a[2] * a[2] - 0.5,
                       1.5 * a[0] * a[1],       1.5 * a[0] * a[2],       1.5 * a[1] * a[2]};
  for (int k = 0; k < 6; k++) EXPECT_NEAR(vec(l, 5 + k), q[k], 1e-13) << k;
  EXPECT_EQ(vec(l, 11), 200.0);
}

TEST(ComputeSpherocylOrder, TwoPerpendicularFamilies)
{
  Lammps l;
  box(l);
  l.cmds({"create_atoms 1 random 100 11 NULL", "create_atoms 2 random 100 12 NULL",
          "group t1 type 1", "group t2 type 2",
          "spherocyl/set t1 diameter 0.01 length 0.03 density 1000 axis 1 0 0",
          "spherocyl/set t2 diameter 0.01 length 0.03 density 1000 axis 0 1 0",
          "compute o all spherocyl/order", "run 0"});
  // Q = diag(1/4, 1/4, -1/2): S = 1/4, director in the xy plane
  EXPECT_NEAR(vec(l, 1), 0.25, 1e-13);
  EXPECT_NEAR(vec(l, 4), 0.0, 1e-12);
  EXPECT_NEAR(vec(l, 5), 0.25, 1e-13);
  EXPECT_NEAR(vec(l, 6), 0.25, 1e-13);
  EXPECT_NEAR(vec(l, 7), -0.5, 1e-13);
  for (int k = 8; k <= 10; k++) EXPECT_NEAR(vec(l, k), 0.0, 1e-13);
  // only type 1: S = 1 along x
  l.cmds({"compute o1 t1 spherocyl/order", "run 0"});
  EXPECT_NEAR(l.thermo("c_o1"), 1.0, 1e-13);
  EXPECT_NEAR(l.thermo("c_o1[2]"), 1.0, 1e-13);
  EXPECT_EQ(l.thermo("c_o1[11]"), 100.0);
}

// S of N isotropic unit vectors is positive, of order 1/sqrt(N) (E[S^2] <= 1/N). The LAMMPS
// value must lie within 5 standard deviations of the mean of 2000 Monte-Carlo draws of S for
// the same N (the draws give the spread; the closed-form eigenvalue is independent of LAMMPS).
TEST(ComputeSpherocylOrder, IsotropicAxesWithinStatisticalSpread)
{
  const int n = 5000;
  const SStats mc = isotropic_S(n, 2000, 12345);
  std::cout << "  isotropic S for N = " << n << ": Monte Carlo mean " << mc.mean << ", sd "
            << mc.sd << ", max of 2000 " << mc.max << "\n";
  {
    Lammps l;
    box(l, 1);
    l.cmds({"create_atoms 1 random 5000 11 NULL",
            "spherocyl/set all diameter 0.001 length 0.003 density 1000 quat/random 77",
            "compute o all spherocyl/order", "run 0"});
    const double s = l.thermo("c_o");
    std::cout << "  spherocyl/set quat/random: S = " << s << " ("
              << (s - mc.mean) / mc.sd << " sd from the mean)\n";
    EXPECT_LT(std::fabs(s - mc.mean), 5.0 * mc.sd);
    // same S from the tensor through the closed-form eigenvalue
    double q[6];
    for (int k = 0; k < 6; k++) q[k] = vec(l, 5 + k);
    EXPECT_NEAR(largest_eigenvalue(q), s, 1e-14);
  }
  {
    Lammps l;
    box(l, 1);
    l.cmds({"spherocyl/create 5000 type 1 region NULL seed 99 diameter 0.01 length 0.03 "
            "density 1000 orient random",
            "compute o all spherocyl/order", "run 0"});
    const double s = l.thermo("c_o");
    std::cout << "  spherocyl/create orient random: S = " << s << " ("
              << (s - mc.mean) / mc.sd << " sd from the mean)\n";
    EXPECT_LT(std::fabs(s - mc.mean), 5.0 * mc.sd);
  }
  // the test can fail: 10 % of the rods along z is far outside the spread
  {
    Lammps l;
    box(l, 2);
    l.cmds({"create_atoms 1 random 4500 11 NULL", "create_atoms 2 random 500 13 NULL",
            "group t2 type 2",
            "spherocyl/set all diameter 0.001 length 0.003 density 1000 quat/random 77",
            "spherocyl/set t2 axis 0 0 1", "compute o all spherocyl/order", "run 0"});
    const double s = l.thermo("c_o");
    std::cout << "  10 % aligned: S = " << s << "\n";
    EXPECT_GT(s - mc.mean, 5.0 * mc.sd);
  }
}

TEST(ComputeSpherocylOrder, PerAtomP2AveragesToS)
{
  Lammps l;
  box(l);
  l.cmds({"create_atoms 1 random 300 11 NULL", "create_atoms 2 random 20 12 NULL",
          "group rods type 1", "group sph type 2",
          "spherocyl/set rods diameter 0.01 length 0.03 density 1000 quat/random 5",
          "spherocyl/set sph diameter 0.01 length 0 density 1000",
          // partly aligned, so the director is well defined
          "group some id 1:100", "spherocyl/set some axis 0.2 0.1 1",
          "compute o all spherocyl/order atom yes", "compute sum all reduce sum c_o",
          "compute mn sph reduce min c_o", "compute mx sph reduce max c_o",
          "thermo_style custom step c_o[1] c_sum c_mn c_mx", "run 0"});
  const double s = vec(l, 1), nrods = vec(l, 11);
  EXPECT_EQ(nrods, 300.0);
  EXPECT_GT(s, 0.2);
  // <P2(a.n)> = n.Q.n = S
  EXPECT_NEAR(l.thermo("c_sum") / nrods, s, 1e-12);
  EXPECT_EQ(l.thermo("c_mn"), 0.0);
  EXPECT_EQ(l.thermo("c_mx"), 0.0);
  // each P2 in [-1/2, 1]
  auto *c = l.lmp()->modify->get_compute_by_id("o");
  ASSERT_NE(c, nullptr);
  for (int i = 0; i < l.atom()->nlocal; i++) {
    EXPECT_GE(c->vector_atom[i], -0.5 - 1e-15);
    EXPECT_LE(c->vector_atom[i], 1.0 + 1e-15);
  }
}

TEST(ComputeSpherocylOrder, EmptyGroupAndBadInput)
{
  Lammps l;
  box(l);
  l.cmds({"create_atoms 2 random 20 12 NULL", "group sph type 2",
          "spherocyl/set sph diameter 0.01 length 0 density 1000", "group none empty",
          "compute o sph spherocyl/order", "compute o2 none spherocyl/order", "run 0"});
  for (int k = 1; k <= 11; k++) EXPECT_EQ(vec(l, k), 0.0) << k;
  EXPECT_EQ(l.thermo("c_o2"), 0.0);
  EXPECT_HAS(l.error_of("compute b all spherocyl/order atom"),
             "Illegal compute spherocyl/order atom command: missing");
  EXPECT_HAS(l.error_of("compute b all spherocyl/order atom maybe"),
             "Expected boolean parameter instead of 'maybe'");
  EXPECT_HAS(l.error_of("compute b all spherocyl/order tensor yes"),
             "Unknown compute spherocyl/order keyword: tensor");
  Lammps s;
  s.cmds({"atom_style sphere", "region b block 0 1 0 1 0 1", "create_box 1 b"});
  EXPECT_HAS(s.error_of("compute o all spherocyl/order"),
             "Compute spherocyl/order requires atom_style spherocyl (atom style is sphere)");
}
