// ctest-label: physics
// spherocyl/create: no overlapping pair (segment kernel over all pairs and periodic images),
// exactly the rods of a brute-force O(N^2) insertion from the same random stream (so the bins
// neither miss nor invent an overlap), whole rods inside convex and non-convex regions and the
// box, masses and moments of inertia, no NaN, fixed orientations, the too-dense error, bad input.
#include "test_dem_helpers.h"

#include "domain.h"
#include "random_mars.h"
#include "spherocyl_inertia.h"
#include "spherocyl_orient.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

using namespace SpherocylTest;
using namespace SpherocylKernel;

namespace {

constexpr double D = 0.01, L = 0.03, RHO = 2600.0;

// periodic box with nsph spheres (diameter 0.02; they may overlap each other) and nlong rods
// of another size made first, so that the new rods meet two other extents
void periodic_start(Lammps &l, double box = 0.2, int nsph = 30, int nlong = 100)
{
  const std::string b = std::to_string(box);
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "boundary p p p",
          "region b block 0 " + b + " 0 " + b + " 0 " + b, "create_box 3 b",
          "create_atoms 3 random " + std::to_string(nsph) + " 777 NULL", "group sph type 3",
          "spherocyl/set sph diameter 0.02 length 0 density 1000",
          "spherocyl/create " + std::to_string(nlong) +
              " type 2 region NULL seed 11 diameter 0.006 length 0.05 density 1500"});
}

// smallest gap of pairs with at least one atom of tag > first_new - 1
double min_gap_new(Lammps &l, int first_new, int *worst = nullptr)
{
  auto rods = rods_of(l);
  const double *prd = l.lmp()->domain->prd;
  const int *per = l.lmp()->domain->periodicity;
  double g = 1e300;
  for (std::size_t i = 0; i < rods.size(); i++)
    for (std::size_t j = i + 1; j < rods.size(); j++) {
      if (rods[i].tag < first_new && rods[j].tag < first_new) continue;
      const double gij = pair_gap(rods[i], rods[j], prd, per);
      if (gij < g) {
        g = gij;
        if (worst) {
          worst[0] = rods[i].tag;
          worst[1] = rods[j].tag;
        }
      }
    }
  return g;
}

}    // namespace

TEST(SpherocylCreate, NoOverlappingPairPeriodic)
{
  Lammps l;
  periodic_start(l);
  l.cmd("spherocyl/create 450 type 1 region NULL seed 4711 diameter 0.01 length 0.03 density 2600");
  ASSERT_EQ(l.atom()->natoms, 580);
  int worst[2] = {0, 0};
  const double g = min_gap_new(l, 31, worst);
  std::cout << "  smallest surface gap of 550 rods (" << worst[0] << ", " << worst[1]
            << ") = " << g << " m = " << g / (0.5 * D) << " r\n";
  EXPECT_GE(g, 0.0) << "rods " << worst[0] << " and " << worst[1] << " overlap";
  // a random packing has near contacts: the test would see an overlap if there were one
  EXPECT_LT(g, 0.01 * 0.5 * D);
}

// The same random sequential insertion written here with an O(N^2) overlap test and the
// minimum over all 27 images: identical rods, bit for bit. Box 0.2 has 4 bins per dimension,
// box 0.09 one (every image comes from the same bin).
class BruteForce : public ::testing::TestWithParam<std::tuple<double, int, int, int>> {};

TEST_P(BruteForce, SameRodsAsBruteForceInsertion)
{
  const auto [box, nsph, nlong, n] = GetParam();
  Lammps l;
  periodic_start(l, box, nsph, nlong);
  const auto before = rods_of(l);
  const int seed = 4711, maxtries = 1000;
  l.cmd("spherocyl/create " + std::to_string(n) +
        " type 1 region NULL seed 4711 diameter 0.01 length 0.03 density 2600");
  const auto after = rods_of(l);
  ASSERT_EQ(after.size(), before.size() + n);

  const double *lo = l.lmp()->domain->boxlo, *hi = l.lmp()->domain->boxhi;
  const double *prd = l.lmp()->domain->prd;
  const int *per = l.lmp()->domain->periodicity;
  std::vector<RodRec> all = before;
  LAMMPS_NS::RanMars random(l.lmp(), seed);
  long tries = 0;
  for (int k = 0; k < n; k++) {
    RodRec c{};
    c.h = 0.5 * L;
    c.r = 0.5 * D;
    bool placed = false;
    for (int t = 0; t < maxtries && !placed; t++) {
      tries++;
      for (int d = 0; d < 3; d++) {
        c.x[d] = lo[d] + random.uniform() * (hi[d] - lo[d]);
        if (c.x[d] >= hi[d]) c.x[d] = lo[d];
      }
      const double u1 = random.uniform(), u2 = random.uniform(), u3 = random.uniform();
      uniform_quat(u1, u2, u3, c.q);
      quat_to_axis(c.q, c.a);
      bool free = true;
      for (const auto &o : all)
        if (pair_gap(c, o, prd, per) < 0.0) {
          free = false;
          break;
        }
      placed = free;
    }
    ASSERT_TRUE(placed) << "brute force could not place rod " << k;
    c.tag = static_cast<int>(before.size()) + k + 1;
    all.push_back(c);
  }
  std::cout << "  box " << box << ": " << n << " rods in " << tries << " tries\n";
  int differ = 0;
  for (int k = 0; k < n; k++) {
    const RodRec &a = after[before.size() + k], &b = all[before.size() + k];
    ASSERT_EQ(a.tag, b.tag);
    for (int d = 0; d < 3; d++)
      if (a.x[d] != b.x[d]) differ++;
    for (int m = 0; m < 4; m++)
      if (a.q[m] != b.q[m]) differ++;
  }
  EXPECT_EQ(differ, 0) << "spherocyl/create and the brute-force insertion differ";
}

INSTANTIATE_TEST_SUITE_P(SpherocylCreate, BruteForce,
                         ::testing::Values(std::make_tuple(0.2, 30, 100, 450),
                                           std::make_tuple(0.09, 4, 10, 40)));

TEST(SpherocylCreate, MassInertiaNoNan)
{
  Lammps l;
  periodic_start(l);
  l.cmds({"spherocyl/create 300 type 1 region NULL seed 5 diameter 0.01 length 0.03 density 2600",
          "group new type 1", "set group new omega 3 -4 12",
          "compute erot new erotate/spherocyl"});
  l.cmd("run 0");
  const double r = 0.5 * D, pi = M_PI;
  const double m_expect = RHO * (pi * r * r * L + 4.0 / 3.0 * pi * r * r * r);
  // closed forms of the doc page (atom_style spherocyl)
  const double ipar = RHO * pi * std::pow(r, 4) * (0.5 * L + 8.0 / 15.0 * r);
  const double iperp = RHO * pi *
      (L * L * L * r * r / 12.0 + L * L * r * r * r / 3.0 + 0.75 * L * std::pow(r, 4) +
       8.0 / 15.0 * std::pow(r, 5));
  const double w[3] = {3.0, -4.0, 12.0}, w2 = 169.0;
  double erot = 0.0;
  int n = 0;
  for (const auto &rod : rods_of(l)) {
    if (rod.type != 1) continue;
    n++;
    for (int d = 0; d < 3; d++) {
      ASSERT_TRUE(std::isfinite(rod.x[d]));
      ASSERT_TRUE(std::isfinite(rod.a[d]));
    }
    EXPECT_NEAR(rod.q[0] * rod.q[0] + rod.q[1] * rod.q[1] + rod.q[2] * rod.q[2] +
                    rod.q[3] * rod.q[3], 1.0, 1e-14);
    EXPECT_NEAR(rod.m / m_expect, 1.0, 1e-14) << "atom " << rod.tag;
    EXPECT_EQ(rod.r, r);
    EXPECT_EQ(2.0 * rod.h, L);
    const double wa = dot3(w, rod.a);
    erot += 0.5 * (iperp * (w2 - wa * wa) + ipar * wa * wa);
  }
  EXPECT_EQ(n, 300);
  EXPECT_NEAR(l.compute_scalar("erot") / erot, 1.0, 1e-12);
}

TEST(SpherocylCreate, WholeRodInsideConvexRegionAndBox)
{
  Lammps l;
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "boundary f f f",
          "region b block 0 0.3 0 0.3 0 0.3", "create_box 1 b",
          "region ball sphere 0.15 0.15 0.15 0.08 side in",
          "spherocyl/create 120 type 1 region ball seed 7 diameter 0.01 length 0.03 density 2600"});
  const double c[3] = {0.15, 0.15, 0.15}, R = 0.08;
  double slack = 1e300;
  for (const auto &rod : rods_of(l))
    for (int e = -1; e <= 1; e += 2) {
      double p[3];
      for (int d = 0; d < 3; d++) p[d] = rod.x[d] + e * rod.h * rod.a[d] - c[d];
      slack = std::min(slack, R - rod.r - std::sqrt(dot3(p, p)));
    }
  std::cout << "  sphere region: smallest clearance of a cap = " << slack << " m\n";
  EXPECT_GE(slack, -1e-15);
  EXPECT_LT(slack, 0.05 * 0.005);    // some rods touch the wall: the test can see one poke out

  // region NULL, fixed box: the caps stay inside the box
  l.cmd("spherocyl/create 300 type 1 region NULL seed 8 diameter 0.01 length 0.03 density 2600");
  slack = 1e300;
  for (const auto &rod : rods_of(l))
    for (int e = -1; e <= 1; e += 2)
      for (int d = 0; d < 3; d++) {
        const double p = rod.x[d] + e * rod.h * rod.a[d];
        slack = std::min({slack, p - rod.r, 0.3 - p - rod.r});
      }
  std::cout << "  box walls: smallest clearance of a cap = " << slack << " m\n";
  EXPECT_GE(slack, -1e-15);
  EXPECT_LT(min_gap_new(l, 1), 1e300);
  EXPECT_GE(min_gap_new(l, 1), 0.0);
}

// a sphere cut out of a periodic box (side out) is not convex from the rods' side: the axis is
// tested at points r/10 apart, so a rod may come closer than r to the sphere between two
// points by at most (r/10)^2 / (8 (R + r)).
TEST(SpherocylCreate, WholeRodOutsideSphereCavity)
{
  Lammps l;
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "boundary p p p",
          "region b block 0 0.2 0 0.2 0 0.2", "create_box 1 b",
          "region hole sphere 0.1 0.1 0.1 0.06 side out",
          "spherocyl/create 200 type 1 region hole seed 9 diameter 0.01 length 0.05 density 2600"});
  const double c[3] = {0.1, 0.1, 0.1}, R = 0.06, r = 0.005;
  const double zero[3] = {0.0, 0.0, 1.0};
  double slack = 1e300;
  for (const auto &rod : rods_of(l)) {
    double pi[3], pj[3], dp[3];
    const double d2 = segment_closest_points(rod.x, rod.a, rod.h, c, zero, 0.0, pi, pj, dp);
    slack = std::min(slack, std::sqrt(d2) - R - rod.r);
  }
  const double bound = (0.1 * r) * (0.1 * r) / (8.0 * (R + r));
  std::cout << "  sphere cavity: smallest clearance = " << slack << " m (bound -" << bound
            << ")\n";
  EXPECT_GE(slack, -bound - 1e-15);
  EXPECT_LT(slack, 0.05 * r);
  EXPECT_GE(min_gap_new(l, 1), 0.0);
}

TEST(SpherocylCreate, OrientAxis)
{
  Lammps l;
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "boundary p p p",
          "region b block 0 0.2 0 0.2 0 0.2", "create_box 1 b",
          "spherocyl/create 100 type 1 region NULL seed 3 diameter 0.01 length 0.03 density 2600 "
          "orient axis 1 2 -2"});
  for (const auto &rod : rods_of(l)) {
    EXPECT_NEAR(rod.a[0], 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(rod.a[1], 2.0 / 3.0, 1e-15);
    EXPECT_NEAR(rod.a[2], -2.0 / 3.0, 1e-15);
  }
  EXPECT_GE(min_gap_new(l, 1), 0.0);
}

TEST(SpherocylCreate, TooDenseStopsAndSaysHowManyWerePlaced)
{
  Lammps l;
  l.cmds({"units si", "atom_style spherocyl", "boundary p p p",
          "region b block 0 0.1 0 0.1 0 0.1", "create_box 1 b"});
  const std::string err = l.error_of(
      "spherocyl/create 2000 type 1 region NULL seed 1 diameter 0.01 length 0.03 density 2600 "
      "maxtries 50");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err, m, std::regex("placed only ([0-9]+) of 2000 rods"))) << err;
  const int placed = std::stoi(m[1]);
  std::cout << "  too dense: " << err.substr(0, 200) << "\n";
  EXPECT_GT(placed, 30);
  EXPECT_LT(placed, 2000);
  EXPECT_HAS(err, "found no free place in 50 tries");
  // nothing was created
  EXPECT_EQ(l.atom()->natoms, 0);
}

TEST(SpherocylCreate, BadInput)
{
  auto err = [](const std::string &line, const std::string &boundary = "p p p") {
    Lammps l;
    l.cmds({"units si", "atom_style spherocyl", "boundary " + boundary,
            "region b block 0 0.2 0 0.2 0 0.2", "create_box 2 b",
            "region open cylinder z 0.1 0.1 0.05 0 0.2 open 1",
            "region far block 1 2 1 2 1 2"});
    return l.error_of(line);
  };
  const std::string ok = " type 1 region NULL seed 1 diameter 0.01 length 0.03 density 2600";
  EXPECT_HAS(err("spherocyl/create"), "Illegal spherocyl/create command: missing");
  EXPECT_HAS(err("spherocyl/create 0" + ok), "number of rods 0 must be between 1 and");
  EXPECT_HAS(err("spherocyl/create 10 region NULL seed 1 diameter 0.01 length 0.03 density 1"),
             "needs the keyword type");
  EXPECT_HAS(err("spherocyl/create 10 type 1 seed 1 diameter 0.01 length 0.03 density 1"),
             "needs the keyword region");
  EXPECT_HAS(err("spherocyl/create 10 type 1 region NULL diameter 0.01 length 0.03 density 1"),
             "needs the keyword seed");
  EXPECT_HAS(err("spherocyl/create 10 type 1 region NULL seed 1 length 0.03 density 1"),
             "needs the keyword diameter");
  EXPECT_HAS(err("spherocyl/create 10 type 1 region NULL seed 1 diameter 0.01 density 1"),
             "needs the keyword length");
  EXPECT_HAS(err("spherocyl/create 10 type 1 region NULL seed 1 diameter 0.01 length 0.03"),
             "needs the keyword density");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " type 3"), "type 3 out of range 1 to 2");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " region nosuch"), "region nosuch does not exist");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " seed 0"), "seed 0 must be between 1 and");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " diameter 0"), "diameter 0 must be > 0");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " length -1"), "length -1 must be >= 0");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " density 0"), "density 0 must be > 0");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " orient axis 0 0 0"),
             "orient axis must be non-zero");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " orient axis 1 0"),
             "Illegal spherocyl/create orient axis command: missing");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " orient sideways"),
             "Unknown spherocyl/create orient style sideways");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " maxtries 0"), "maxtries 0 must be >= 1");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " colour red"), "Unknown spherocyl/create keyword: colour");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " diameter abc"), "Expected floating point");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " length 0.25"),
             "does not fit the periodic box (0.2 along dimension 1)");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " region open"), "region open has open faces");
  EXPECT_HAS(err("spherocyl/create 10" + ok + " region far", "f f f"),
             "region far does not overlap the simulation box");
  {
    Lammps l;
    EXPECT_HAS(l.error_of(std::vector<std::string>{"atom_style spherocyl", "spherocyl/create 1" + ok}),
               "spherocyl/create command before simulation box is defined");
  }
  {
    Lammps l;
    EXPECT_HAS(l.error_of({"atom_style sphere", "region b block 0 1 0 1 0 1", "create_box 1 b",
                           "spherocyl/create 1" + ok}),
               "spherocyl/create requires atom_style spherocyl");
  }
  {
    Lammps l;
    EXPECT_HAS(l.error_of({"atom_style spherocyl", "region b prism 0 1 0 1 0 1 0.1 0 0",
                           "create_box 1 b", "spherocyl/create 1" + ok}),
               "spherocyl/create does not support triclinic boxes");
  }
}
