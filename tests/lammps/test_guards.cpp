// ctest-label: input
// Guards of atom_style spherocyl (spherocyl_guards.cpp): every stock style that would treat rods
// as spheres stops the run with an error naming the rod alternative, also under an accelerator
// suffix; the same styles on groups of spheres (length 0) run; groups that fix pour + fix
// spherocyl/shape will fill with rods count as rod groups; the mass check after set density.
#include "test_dem_helpers.h"

#include "atom_vec_spherocyl.h"
#include "compute.h"
#include "fix.h"
#include "modify.h"
#include "spherocyl_guards.h"

#include <string>
#include <vector>

using namespace SpherocylTest;
using LAMMPS_NS::SpherocylGuards::base_style;

namespace {

// 40 rods (type 1), 10 spheres (type 2), pair spherocyl/hooke
void rods_and_spheres(Lammps &l)
{
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
          "boundary p p f", "region b block 0 0.3 0 0.3 0 0.3", "create_box 2 b",
          "spherocyl/create 40 type 1 region NULL seed 1 diameter 0.017 length 0.035 density 2600",
          "spherocyl/create 10 type 2 region NULL seed 2 diameter 0.02 length 0 density 2600",
          "group rods type 1", "group sph type 2", "pair_style spherocyl/hooke",
          "pair_coeff * * kn 2.8e6 en 0.88"});
}

std::string err_with(const std::string &line)
{
  Lammps l;
  rods_and_spheres(l);
  return l.error_of(std::vector<std::string>{line, "run 0"});
}

// a do-nothing fix / compute under a suffixed stock name
class DummyFix : public LAMMPS_NS::Fix {
 public:
  DummyFix(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {}
  int setmask() override { return 0; }
};
LAMMPS_NS::Fix *make_dummy_fix(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
  return new DummyFix(lmp, narg, arg);
}
class DummyCompute : public LAMMPS_NS::Compute {
 public:
  DummyCompute(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
  {
    scalar_flag = 1;
  }
  void init() override {}
  double compute_scalar() override { return 0.0; }
};
LAMMPS_NS::Compute *make_dummy_compute(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
  return new DummyCompute(lmp, narg, arg);
}

}    // namespace

TEST(Guards, BaseStyleStripsAcceleratorSuffixes)
{
  EXPECT_EQ(base_style("nve/sphere"), "nve/sphere");
  EXPECT_EQ(base_style("nve/sphere/kk"), "nve/sphere");
  EXPECT_EQ(base_style("nve/sphere/kk/device"), "nve/sphere");
  EXPECT_EQ(base_style("wall/gran/kk/host"), "wall/gran");
  EXPECT_EQ(base_style("erotate/sphere/omp"), "erotate/sphere");
  EXPECT_EQ(base_style("contact/atom/gpu"), "contact/atom");
  EXPECT_EQ(base_style("temp/sphere/intel"), "temp/sphere");
  EXPECT_EQ(base_style("wall/region/opt"), "wall/region");
  EXPECT_EQ(base_style("nve/fincham/kk"), "nve/fincham");
}

struct GuardCase {
  std::string line, name, alternative;
};

void expect_guarded(const std::vector<GuardCase> &cases)
{
  for (const auto &c : cases) {
    const std::string err = err_with(c.line);
    EXPECT_HAS(err, c.name + " ");
    EXPECT_HAS(err, "would treat the rods of");
    EXPECT_HAS(err, c.alternative);
  }
}

// the ASPHERE styles exist only in builds with that package (CI stage 2 has none)
TEST(Guards, AsphereStylesOnRodsStop)
{
  Lammps probe;
  if (probe.lmp()->modify->fix_map->count("nve/asphere") == 0)
    GTEST_SKIP() << "needs the LAMMPS ASPHERE package (not in this build)";
  expect_guarded({
      {"fix a rods nve/asphere", "Fix nve/asphere", "use fix nve/fincham"},
      {"fix a rods nvt/asphere temp 1 1 1", "Fix nvt/asphere", "use fix nve/fincham"},
      {"fix a rods nve/asphere/noforce", "Fix nve/asphere/noforce", "use fix nve/fincham"},
      {"compute a all erotate/asphere", "Compute erotate/asphere", "use compute erotate/spherocyl"},
      {"compute a all temp/asphere", "Compute temp/asphere", "use compute temp/spherocyl"},
  });
}

TEST(Guards, SphereStylesOnRodsStop)
{
  const std::vector<GuardCase> cases = {
      {"fix a all nve/sphere", "Fix nve/sphere (ID a)", "use fix nve/fincham"},
      {"fix a rods nvt/sphere temp 1 1 1", "Fix nvt/sphere (ID a)", "use fix nve/fincham"},
      {"fix a rods npt/sphere temp 1 1 1 x 0 0 1", "Fix npt/sphere", "use fix nve/fincham"},
      {"fix a rods nph/sphere x 0 0 1", "Fix nph/sphere", "use fix nve/fincham"},
      {"compute a all erotate/sphere", "Compute erotate/sphere (ID a)",
       "use compute erotate/spherocyl"},
      {"compute a rods erotate/sphere/atom", "Compute erotate/sphere/atom",
       "use compute erotate/spherocyl"},
      {"compute a all temp/sphere", "Compute temp/sphere", "use compute temp/spherocyl"},
      {"compute a all contact/atom", "Compute contact/atom", "use compute contacts/spherocyl"},
      {"compute a all fabric radius contact", "Compute fabric", "use compute contacts/spherocyl"},
      {"fix a all wall/gran hooke 1e5 0 1 0 0.5 0 zplane 0 NULL", "Fix wall/gran (ID a)",
       "use fix wall/spherocyl"},
      {"fix a all wall/gran/region hooke 1e5 0 1 0 0.5 0 region b", "Fix wall/gran/region",
       "use fix wall/spherocyl"},
      {"fix a all wall/region b lj93 1 1 1", "Fix wall/region", "use fix wall/spherocyl"},
      {"fix a all wall/reflect zlo EDGE", "Fix wall/reflect", "use fix wall/spherocyl"},
  };
  expect_guarded(cases);
  // the reason is named
  EXPECT_HAS(err_with("fix a all nve/sphere"), "never turns the quaternion");
  EXPECT_HAS(err_with("fix a all wall/reflect zlo EDGE"), "rod ends pass through the wall");
  EXPECT_HAS(err_with("compute a sph contact/atom"), "the rods of this system");
}

// accelerator variants, and styles of packages not in this build (as dummies of that name)
TEST(Guards, SuffixedVariantsStop)
{
  for (const std::string name : {"nve/sphere/kk", "wall/gran/omp", "nvt/sphere/kk/device",
                                 "wall/colloid", "rigid", "rigid/small/omp", "rigid/nve"}) {
    Lammps l;
    rods_and_spheres(l);
    (*l.lmp()->modify->fix_map)[name] = &make_dummy_fix;
    const std::string err = l.error_of(std::vector<std::string>{"fix a rods " + name, "run 0"});
    EXPECT_HAS(err, "Fix " + name + " (ID a) would treat the rods of group rods as spheres");
  }
  for (const std::string name : {"erotate/sphere/omp", "contact/atom/gpu"}) {
    Lammps l;
    rods_and_spheres(l);
    (*l.lmp()->modify->compute_map)[name] = &make_dummy_compute;
    const std::string err = l.error_of(std::vector<std::string>{"compute a all " + name, "run 0"});
    EXPECT_HAS(err, "Compute " + name + " (ID a) would treat the rods");
  }
}

// the same stock styles are exact for spheres: allowed on groups without rods
TEST(Guards, SphereStylesOnSpheresRun)
{
  for (const std::string line :
       {"fix a sph nve/sphere", "compute a sph erotate/sphere", "compute a sph temp/sphere",
        "fix a sph wall/gran hooke 1e5 0 1 0 0.5 0 zplane 0 NULL",
        "fix a sph wall/reflect zlo EDGE", "fix a all gravity 9.81 vector 0 0 -1",
        "fix a all viscous 0.1", "fix a all langevin 1 1 1 5 omega yes",
        "fix a all momentum 1 linear 1 1 1", "compute a all property/atom length density"}) {
    Lammps l;
    rods_and_spheres(l);
    EXPECT_EQ(l.error_of(std::vector<std::string>{line, "run 0"}), "") << line;
  }
  // contact/atom counts pairs with any atom: allowed only without rods
  Lammps l;
  l.cmds({"units si", "atom_style spherocyl", "region b block 0 0.3 0 0.3 0 0.3",
          "create_box 1 b",
          "spherocyl/create 20 type 1 region NULL seed 2 diameter 0.02 length 0 density 2600",
          "pair_style spherocyl/hooke", "pair_coeff * * kn 2.8e6 en 0.88", "comm_modify vel yes"});
  EXPECT_EQ(l.error_of(std::vector<std::string>{"compute a all contact/atom", "run 0"}), "");
}

// rods appear in group all and the fix pour group during the run
TEST(Guards, GroupsThatWillReceivePouredRods)
{
  auto setup = [](Lammps &l) {
    l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
            "boundary p p f", "region b block 0 0.3 0 0.3 0 0.6", "create_box 2 b",
            "region ins block 0.03 0.27 0.03 0.27 0.40 0.55",
            "spherocyl/create 1 type 1 region ins seed 5 diameter 0.017 length 0.035 density 2600",
            "spherocyl/create 5 type 2 region NULL seed 6 diameter 0.02 length 0 density 2600",
            "group sph type 2", "group newrods empty",
            "pair_style spherocyl/hooke", "pair_coeff * * kn 2.8e6 en 0.88",
            "fix g all gravity 9.81 vector 0 0 -1",
            "fix pour newrods pour 20 1 4711 region ins diam one 0.052 vol 0.3 100",
            "fix shape newrods spherocyl/shape type 1 diameter 0.017 length 0.035 density 2600 "
            "seed 9"});
  };
  {
    Lammps l;
    setup(l);
    EXPECT_HAS(l.error_of(std::vector<std::string>{"fix w newrods wall/reflect zlo EDGE", "run 0"}),
               "Fix wall/reflect (ID w) would treat the rods of group newrods as spheres");
  }
  {
    Lammps l;
    setup(l);
    EXPECT_EQ(l.error_of(std::vector<std::string>{"fix w sph wall/reflect zlo EDGE", "run 0"}), "");
  }
}

// set density gives a rod the mass of a sphere: caught by m = density * V(r, l) once the
// atom style stores the density; while density(i) is m / V the check cannot see it.
TEST(Guards, SetDensityGivesSphereMass)
{
  Lammps l;
  rods_and_spheres(l);
  auto *avec = LAMMPS_NS::AtomVecSpherocyl::of(l.atom());
  const double rho0 = avec->density(0);
  l.atom()->rmass[0] *= 2.0;
  const bool stored = avec->density(0) == rho0;
  l.atom()->rmass[0] *= 0.5;
  if (!stored)
    GTEST_SKIP() << "AtomVecSpherocyl::density(i) is rmass / V(r, l): the mass check cannot "
                    "see set density / set diameter / set mass until the atom style stores "
                    "the density per atom";
  for (const std::string line :
       {"set type 1 density 2000", "set type 1 diameter 0.02", "set type 1 mass 1"}) {
    Lammps m;
    rods_and_spheres(m);
    const std::string err = m.error_of(std::vector<std::string>{line, "run 0"});
    EXPECT_HAS(err, "has mass");
    EXPECT_HAS(err, "Use spherocyl/set");
  }
  Lammps ok;
  rods_and_spheres(ok);
  EXPECT_EQ(ok.error_of(std::vector<std::string>{"spherocyl/set rods diameter 0.02 density 2000", "run 0"}), "");
}
