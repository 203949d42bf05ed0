// ctest-label: physics
// fix spherocyl/shape with fix pour: the poured atoms get the rod length, radius, mass
// (density * V) and random (or given) orientations at the step they appear, ghosts included;
// atoms present at the start are untouched; pour's bounding-sphere diameter l + 2r keeps the
// rods of one insertion apart; the whole chain with fix nve/fincham, pair spherocyl/hooke and
// fix gravity settles on a frozen floor; order and cutoff checks; bad input.
#include "test_dem_helpers.h"

#include "spherocyl_inertia.h"

#include <cmath>
#include <iostream>
#include <set>
#include <string>
#include <vector>

using namespace SpherocylTest;

namespace {

constexpr double D = 0.017, L = 0.035, RHO = 2600.0;
constexpr int NFLOOR = 225, SEED_TAG = 226, NPOUR = 60;

// 0.3 x 0.3 x 0.6 box (periodic in x, y), a floor of 225 frozen spheres (diameter 0.02) at
// z = 0, one rod of the poured size resting above it (pair spherocyl/hooke takes its cutoffs
// from the atoms present at the start), fix pour of 60 atoms into rods, then `shape`
void pour_setup(Lammps &l, const std::string &integrator, const std::string &shape,
                bool seed_rod = true, bool shape_first = false,
                const std::string &pour_diam = "0.052",
                const std::string &coeff = "kn 2.8e6 en 0.88")
{
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
          "boundary p p f", "region box block 0 0.3 0 0.3 0 0.6", "create_box 2 box",
          "lattice sc 0.02", "region floor block INF INF INF INF 0 0.005 units box",
          "create_atoms 2 region floor", "group floor type 2",
          "spherocyl/set floor diameter 0.02 length 0 density 2600",
          "region low block 0.05 0.25 0.05 0.25 0.03 0.1 units box",
          "region ins block 0.03 0.27 0.03 0.27 0.40 0.55 units box"});
  if (seed_rod)
    l.cmd("spherocyl/create 1 type 1 region low seed 5 diameter 0.017 length 0.035 density 2600");
  l.cmds({"group rods type 1", "pair_style spherocyl/hooke", "pair_coeff * * " + coeff,
          "fix g rods gravity 9.81 vector 0 0 -1"});
  const std::string pour =
      "fix pour rods pour 60 1 4711 region ins diam one " + pour_diam + " vol 0.3 100";
  if (shape_first) l.cmds({shape, pour});
  else l.cmds({pour, shape});
  l.cmds({integrator, "timestep 2e-5"});
}

const std::string SHAPE =
    "fix shape rods spherocyl/shape type 1 diameter 0.017 length 0.035 density 2600 seed 99";

bool all_finite(Lammps &l)
{
  auto *a = l.atom();
  for (int i = 0; i < a->nlocal; i++)
    for (int k = 0; k < 3; k++)
      if (!std::isfinite(a->x[i][k]) || !std::isfinite(a->v[i][k]) ||
          !std::isfinite(a->omega[i][k]) || !std::isfinite(a->quat[i][k]))
        return false;
  return true;
}

// length, radius, mass and unit quaternion of every poured rod; returns their axes
std::vector<std::array<double, 3>> check_poured(Lammps &l, int expect)
{
  std::vector<std::array<double, 3>> axes;
  const double m = RHO * SpherocylKernel::volume(0.5 * D, L);
  for (const auto &r : rods_of(l)) {
    if (r.tag <= SEED_TAG) {
      if (r.tag <= NFLOOR) {
        EXPECT_EQ(r.h, 0.0) << "floor atom " << r.tag;
        EXPECT_EQ(r.r, 0.01) << "floor atom " << r.tag;
      }
      continue;
    }
    EXPECT_EQ(r.type, 1);
    EXPECT_EQ(2.0 * r.h, L) << "atom " << r.tag;
    EXPECT_EQ(r.r, 0.5 * D) << "atom " << r.tag;
    EXPECT_NEAR(r.m / m, 1.0, 1e-14) << "atom " << r.tag;
    EXPECT_NEAR(r.q[0] * r.q[0] + r.q[1] * r.q[1] + r.q[2] * r.q[2] + r.q[3] * r.q[3], 1.0,
                1e-14);
    axes.push_back({r.a[0], r.a[1], r.a[2]});
  }
  EXPECT_EQ(static_cast<int>(axes.size()), expect);
  return axes;
}

}    // namespace

TEST(FixSpherocylShape, PouredAtomsBecomeRods)
{
  Lammps l;
  pour_setup(l, "fix 1 rods nve", SHAPE);
  const auto seed_before = rods_of(l).back();
  ASSERT_EQ(seed_before.tag, SEED_TAG);

  // step 1: the first insertion; ghosts made in that step's borders carry the rod shape
  l.cmd("run 1");
  EXPECT_EQ(l.thermo("f_shape"), 35.0);
  int nghost_new = 0;
  auto *a = l.atom();
  for (int i = a->nlocal; i < a->nlocal + a->nghost; i++) {
    if (a->tag[i] <= SEED_TAG) continue;
    nghost_new++;
    EXPECT_EQ(l.length()[i], L) << "ghost of atom " << a->tag[i];
    EXPECT_EQ(a->radius[i], 0.5 * D);
    EXPECT_NEAR(a->rmass[i], RHO * SpherocylKernel::volume(0.5 * D, L), 1e-15);
  }
  std::cout << "  step 1: " << nghost_new << " ghosts of new rods\n";
  EXPECT_GT(nghost_new, 0);
  check_poured(l, 35);
  // pour's own test with diameter l + 2r keeps the rods of one insertion apart
  int worst[2];
  std::vector<RodRec> fresh;
  for (const auto &r : rods_of(l))
    if (r.tag > SEED_TAG) fresh.push_back(r);
  const double g = min_gap_all_pairs(l, fresh, worst);
  std::cout << "  smallest gap of the 35 rods of one insertion: " << g << " m\n";
  EXPECT_GE(g, 0.0);

  // the second insertion (step 8745); pre no: a new run would restart fix pour's schedule
  l.cmd("run 8800 pre no");
  EXPECT_EQ(l.thermo("f_shape"), 60.0);
  EXPECT_EQ(l.atom()->natoms, NFLOOR + 1 + NPOUR);
  const auto axes = check_poured(l, NPOUR);
  ASSERT_TRUE(all_finite(l));

  // the rod made before the run is untouched
  const auto seed_after = rods_of(l)[SEED_TAG - 1];
  ASSERT_EQ(seed_after.tag, SEED_TAG);
  for (int k = 0; k < 4; k++) EXPECT_EQ(seed_after.q[k], seed_before.q[k]);

  // orientations: all different, S within the spread of 60 isotropic axes
  std::set<std::array<double, 3>> distinct(axes.begin(), axes.end());
  EXPECT_EQ(distinct.size(), axes.size());
  double q[6];
  order_tensor(axes, q);
  const double s = largest_eigenvalue(q);
  const SStats mc = isotropic_S(NPOUR, 4000, 321);
  std::cout << "  S of the 60 poured rods = " << s << " (isotropic: " << mc.mean << " +- "
            << mc.sd << ", max of 4000 " << mc.max << ")\n";
  EXPECT_LT(std::fabs(s - mc.mean), 5.0 * mc.sd);
  double az2 = 0.0;
  for (const auto &ax : axes) az2 += ax[2] * ax[2];
  az2 /= axes.size();
  std::cout << "  <a_z^2> = " << az2 << " (isotropic 1/3 +- " << std::sqrt(4.0 / 45.0 / NPOUR)
            << ")\n";
  EXPECT_NEAR(az2, 1.0 / 3.0, 5.0 * std::sqrt(4.0 / 45.0 / NPOUR));
}

// fix pour tests existing atoms as spheres of their cap radius: a new run inserts its next
// batch at once, into the region the last batch has not left. With the pour diameter l + 2r
// new rods overlap old ones; with 2 (l + r) they cannot.
TEST(FixSpherocylShape, PourDiameterForRodsStillInTheRegion)
{
  const double gap_of[2] = {0.052, 0.087};
  double gaps[2];
  for (int k = 0; k < 2; k++) {
    Lammps l;
    pour_setup(l, "fix 1 rods nve", SHAPE, true, false, std::to_string(gap_of[k]));
    l.cmds({"run 1", "run 1"});
    std::vector<RodRec> fresh;
    for (const auto &r : rods_of(l))
      if (r.tag > SEED_TAG) fresh.push_back(r);
    gaps[k] = min_gap_all_pairs(l, fresh);
    std::cout << "  pour diameter " << gap_of[k] << ": " << fresh.size()
              << " rods after two insertions, smallest gap " << gaps[k] << " m\n";
  }
  EXPECT_LT(gaps[0], 0.0);
  EXPECT_GE(gaps[1], 0.0);
}

TEST(FixSpherocylShape, OrientAxis)
{
  Lammps l;
  pour_setup(l, "fix 1 rods nve",
             "fix shape rods spherocyl/shape type 1 diameter 0.017 length 0.035 density 2600 "
             "orient axis 0 3 4");
  l.cmd("run 1");
  const auto axes = check_poured(l, 35);
  for (const auto &a : axes) {
    EXPECT_NEAR(a[0], 0.0, 1e-15);
    EXPECT_NEAR(a[1], 0.6, 1e-15);
    EXPECT_NEAR(a[2], 0.8, 1e-15);
  }
}

// fix pour + fix spherocyl/shape + fix nve/fincham + pair spherocyl/hooke + fix gravity;
// damped, frictional contacts (e_n = 0.3, mu = 0.5), so that the rods come to rest in 0.9 s
TEST(FixSpherocylShape, PouredRodsSettleWithFincham)
{
  Lammps l;
  pour_setup(l, "fix 1 rods nve/fincham", SHAPE, true, false, "0.052",
             "kn 2.8e6 en 0.3 kt 8.0e5 mu 0.5");
  l.cmds({"compute ke rods ke", "run 100"});
  // atoms inserted during a run reach final_integrate before any initial_integrate, and the
  // integrator's per-type inertia table must take in their type
  ASSERT_TRUE(all_finite(l)) << "NaN within 100 steps of the first fix pour insertion";
  // every rod of the first insertion started its leap-frog at the step after it (the fix
  // looks for atoms without state only after setup, a neighbor list build, which fix pour
  // triggers, or a timestep change)
  int started = 0;
  for (int i = 0; i < l.atom()->nlocal; i++)
    if (l.atom()->type[i] == 1) {
      EXPECT_EQ(l.fincham_half()[i][3], 2e-5) << "tag " << l.atom()->tag[i];
      started++;
    }
  EXPECT_GT(started, 1);
  l.cmd("run 44900 pre no");
  ASSERT_TRUE(all_finite(l));
  EXPECT_EQ(l.thermo("f_shape"), 60.0);
  check_poured(l, NPOUR);
  // at rest on the floor: low kinetic energy, all rods above the floor spheres, no deep overlap
  const auto rods = rods_of(l);
  double zmin = 1e300;
  for (const auto &r : rods)
    if (r.type == 1) zmin = std::min(zmin, r.x[2]);
  const double ke = l.compute_scalar("ke");
  const double mgh = NPOUR * RHO * SpherocylKernel::volume(0.5 * D, L) * 9.81 * 0.45;
  int worst[2];
  const double g = min_gap_all_pairs(l, rods, worst);
  std::cout << "  after 0.9 s: KE = " << ke << " J (mgh of the drop " << mgh
            << " J), lowest rod centre z = " << zmin << ", deepest overlap " << -g << " m\n";
  EXPECT_LT(ke, 1e-3 * mgh);
  EXPECT_GT(zmin, 0.01);
  EXPECT_GT(g, -0.01 * 0.5 * D);
}

TEST(FixSpherocylShape, InsertingFixAfterShapeIsAnError)
{
  Lammps l;
  pour_setup(l, "fix 1 rods nve", SHAPE, true, true);
  EXPECT_HAS(l.error_of("run 1"),
             "Fix spherocyl/shape shape must be defined after fix pour pour");
}

TEST(FixSpherocylShape, PairCutoffTooShortIsAnError)
{
  Lammps l;
  pour_setup(l, "fix 1 rods nve", SHAPE, false);
  const std::string err = l.error_of("run 1");
  EXPECT_HAS(err, "the pair cutoff of types 1 1 is 0, but the rods it inserts");
  EXPECT_HAS(err, "create a rod of this size and type first");
}

// without fix spherocyl/shape, fix pour inserts spheres of its own diameter: wider than the
// rods present at the start, whose extent set the pair cutoffs; the pair style stops at the
// neighbor list build after the insertion instead of missing their contacts
TEST(FixSpherocylShape, InsertedAtomBeyondTheCutoffIsAnError)
{
  Lammps l;
  pour_setup(l, "fix 1 rods nve", "", true, false, "0.06");
  const std::string err = l.error_of("run 10");
  EXPECT_HAS(err, "of type 1 reaches l/2 + r = 0.03 from its centre, beyond the largest "
                  "extent 0.026 of type 1");
  EXPECT_HAS(err, "fix spherocyl/shape");
}

TEST(FixSpherocylShape, BadInput)
{
  auto err = [](const std::string &line) {
    Lammps l;
    l.cmds({"units si", "atom_style spherocyl", "region b block 0 1 0 1 0 1", "create_box 2 b"});
    return l.error_of(line);
  };
  const std::string f = "fix s all spherocyl/shape";
  const std::string ok = " type 1 diameter 0.01 length 0.03 density 1000 seed 5";
  EXPECT_HAS(err(f + " type"), "Illegal fix spherocyl/shape type command: missing");
  EXPECT_HAS(err(f + " diameter 0.01 length 0.03 density 1000 seed 5"), "needs the keyword type");
  EXPECT_HAS(err(f + " type 1 length 0.03 density 1000 seed 5"), "needs the keyword diameter");
  EXPECT_HAS(err(f + " type 1 diameter 0.01 density 1000 seed 5"), "needs the keyword length");
  EXPECT_HAS(err(f + " type 1 diameter 0.01 length 0.03 seed 5"), "needs the keyword density");
  EXPECT_HAS(err(f + " type 1 diameter 0.01 length 0.03 density 1000"),
             "orient random needs the keyword seed");
  EXPECT_HAS(err(f + ok + " type 3"), "type 3 out of range 1 to 2");
  EXPECT_HAS(err(f + ok + " diameter -1"), "diameter -1 must be > 0");
  EXPECT_HAS(err(f + ok + " length -0.1"), "length -0.1 must be >= 0");
  EXPECT_HAS(err(f + ok + " density 0"), "density 0 must be > 0");
  EXPECT_HAS(err(f + ok + " seed 0"), "seed 0 must be > 0");
  EXPECT_HAS(err(f + ok + " orient axis 0 0 0"), "orient axis must be non-zero");
  EXPECT_HAS(err(f + ok + " orient axis 0 0"), "orient axis command: missing");
  EXPECT_HAS(err(f + ok + " orient up"), "Unknown fix spherocyl/shape orient style up");
  EXPECT_HAS(err(f + ok + " size 3"), "Unknown fix spherocyl/shape keyword: size");
  Lammps s;
  s.cmds({"atom_style sphere", "region b block 0 1 0 1 0 1", "create_box 1 b"});
  EXPECT_HAS(s.error_of(f + ok),
             "Fix spherocyl/shape requires atom_style spherocyl (atom style is sphere)");
}
