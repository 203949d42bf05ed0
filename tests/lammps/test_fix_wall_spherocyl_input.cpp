// ctest-label: input
// fix wall/spherocyl input: the coefficient messages of pair_coeff spherocyl/hooke under the
// fix's name, wall styles and their arguments, periodic dimensions, motion and keywords, the
// time-step check, the atom style; the guards now send sphere walls to fix wall/spherocyl.
#include "test_dem_helpers.h"

#include <string>
#include <vector>

using namespace SpherocylTest;

namespace {

// one rod in a box, boundary `bc`
void box(Lammps &l, const std::string &bc = "f f f")
{
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "boundary " + bc,
          "region b block -0.1 0.1 -0.1 0.1 0 0.2", "create_box 1 b",
          "spherocyl/create 1 type 1 region NULL seed 1 diameter 0.008 length 0.016 density 2600",
          "fix integ all nve/fincham", "timestep 1e-5"});
}

std::string err_of(const std::string &fix, const std::string &bc = "f f f",
                   const std::vector<std::string> &pre = {})
{
  Lammps l;
  box(l, bc);
  l.cmds(pre);
  return l.error_of(std::vector<std::string>{"fix w all wall/spherocyl " + fix, "run 0"});
}

}    // namespace

TEST(FixWallSpherocylInput, CoefficientsAsPairCoeff)
{
  EXPECT_HAS(err_of("kn 1e4 zplane 0 NULL"), "Fix wall/spherocyl needs both kn and en");
  EXPECT_HAS(err_of("kn -1 en 0.5 zplane 0 NULL"), "Fix wall/spherocyl kn = -1 must be > 0");
  EXPECT_HAS(err_of("kn 1e4 en 1.5 zplane 0 NULL"), "Fix wall/spherocyl en = 1.5 must be in (0, 1]");
  EXPECT_HAS(err_of("kn 1e4 en 0 zplane 0 NULL"), "en = 0 must be in (0, 1]");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 kt -1 zplane 0 NULL"), "kt = -1 must be >= 0");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 kt 1e3 gammat -2 zplane 0 NULL"), "gammat = -2 must be >= 0");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 kt 1e3 mu -0.1 zplane 0 NULL"), "mu = -0.1 must be >= 0");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 mu 0.3 zplane 0 NULL"),
             "Fix wall/spherocyl gammat and mu need a tangential spring kt > 0");
  EXPECT_HAS(err_of("kn 1e4 en"), "Missing value of fix wall/spherocyl keyword en");
  EXPECT_HAS(err_of("kn abc en 0.5 zplane 0 NULL"), "abc");
  EXPECT_EQ(err_of("kn 1e4 en 0.5 kt 3e3 gammat 1 mu 0.5 zplane 0 NULL"), "");
}

TEST(FixWallSpherocylInput, WallStyles)
{
  EXPECT_HAS(err_of("kn 1e4 en 0.5"), "Fix wall/spherocyl needs a wall style after the "
                                      "coefficients: xplane, yplane, zplane, zcylinder or region");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 floor 0"),
             "Unknown fix wall/spherocyl keyword or wall style floor");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane 0"), "fix wall/spherocyl zplane");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane NULL NULL"),
             "Fix wall/spherocyl zplane: lo and hi cannot both be NULL");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 xplane 0.05 -0.05"),
             "Fix wall/spherocyl xplane: lo = 0.05 must be below hi = -0.05");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 yplane -0.1 0.1", "p p f"),
             "Fix wall/spherocyl yplane cannot be used in a periodic dimension");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zcylinder 0"),
             "Fix wall/spherocyl zcylinder radius 0 must be > 0");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zcylinder 0.1", "p f f"),
             "Fix wall/spherocyl zcylinder cannot be used with periodic x or y");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 region nope"),
             "Region nope for fix wall/spherocyl does not exist");
  EXPECT_EQ(err_of("kn 1e4 en 0.5 zplane 0 NULL", "p p f"), "");
  EXPECT_EQ(err_of("kn 1e4 en 0.5 zcylinder 0.1", "f f p"), "");
  EXPECT_EQ(err_of("kn 1e4 en 0.5 kt 1e3 region r", "f f f",
                   {"region r block -0.09 0.09 -0.09 0.09 0 0.19"}),
            "");
}

TEST(FixWallSpherocylInput, MotionAndKeywords)
{
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane 0 NULL wiggle z 0.001 0.1 shear x 1"),
             "Fix wall/spherocyl cannot both wiggle and shear");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane 0 NULL wiggle w 0.001 0.1"),
             "Fix wall/spherocyl wiggle dimension w must be x, y or z");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane 0 NULL wiggle z 0.001 0"),
             "Fix wall/spherocyl wiggle period 0 must be > 0");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane 0 NULL shear z 0.1"),
             "shear of a plane must be along the plane, not along its normal");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zcylinder 0.1 wiggle x 0.001 0.1"),
             "Fix wall/spherocyl zcylinder can wiggle only along z");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 region r wiggle z 0.001 0.1", "f f f",
                    {"region r block -0.09 0.09 -0.09 0.09 0 0.19"}),
             "region walls move with their region");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane 0 NULL damping heavy"),
             "Unknown fix wall/spherocyl damping mode heavy: use reduced or effective");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane 0 NULL samples 4"),
             "Fix wall/spherocyl samples applies to region walls only");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 region r samples 0", "f f f",
                    {"region r block -0.09 0.09 -0.09 0.09 0 0.19"}),
             "Fix wall/spherocyl samples 0 must be >= 1");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane 0 NULL bogus 1"), "Unknown fix wall/spherocyl keyword bogus");
  EXPECT_HAS(err_of("kn 1e4 en 0.5 zplane 0 NULL shear"), "fix wall/spherocyl shear");
  EXPECT_EQ(err_of("kn 1e4 en 0.5 zplane 0 NULL damping effective limit_damping wiggle x 1e-3 0.1"),
            "");
  EXPECT_EQ(err_of("kn 1e4 en 0.5 zcylinder 0.09 shear x 0.1"), "");
}

TEST(FixWallSpherocylInput, TimestepCheck)
{
  // t_c = pi sqrt(m / k_n) = 1.66e-3 s for this rod at k_n = 1e4, e_n = 1
  EXPECT_HAS(err_of("kn 1e4 en 1 zplane 0 NULL", "f f f", {"timestep 1e-3"}),
             "above t_c/2 rods gain energy or pass the wall");
  EXPECT_EQ(err_of("kn 1e4 en 1 zplane 0 NULL timestep_check no", "f f f", {"timestep 1e-3"}), "");
  EXPECT_EQ(err_of("kn 1e4 en 1 zplane 0 NULL", "f f f", {"timestep 3e-4"}), "");    // a warning
}

TEST(FixWallSpherocylInput, AtomStyleAndDimension)
{
  Lammps l;
  l.cmds({"units si", "atom_style sphere", "region b block 0 1 0 1 0 1", "create_box 1 b"});
  EXPECT_HAS(l.error_of("fix w all wall/spherocyl kn 1e4 en 0.5 zplane 0 NULL"),
             "Fix wall/spherocyl requires atom_style spherocyl (atom style is sphere)");
  Lammps m;
  m.cmds({"units si", "dimension 2", "atom_style spherocyl", "boundary p p p",
          "region b block 0 1 0 1 -0.5 0.5", "create_box 1 b"});
  EXPECT_HAS(m.error_of("fix w all wall/spherocyl kn 1e4 en 0.5 xplane 0 NULL"),
             "Fix wall/spherocyl requires a 3d simulation");
}

TEST(FixWallSpherocylInput, GuardsNameTheRodWall)
{
  Lammps l;
  box(l);
  EXPECT_HAS(l.error_of(std::vector<std::string>{"fix a all wall/gran hooke 1e5 0 1 0 0.5 0 zplane 0 NULL",
                                                 "run 0"}),
             "use fix wall/spherocyl (planes, a z cylinder or any region");
}
