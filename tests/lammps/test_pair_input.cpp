// ctest-label: input
// pair spherocyl/hooke input handling: bad coefficients and keywords, wrong atom style,
// missing ghost velocities, named parameter sets from potentials/, mixing of type pairs,
// write_data / read_data of the coefficients.
#include "test_pair_helpers.h"

#include "atom.h"
#include "force.h"
#include "pair.h"

#include <cmath>
#include <fstream>

using namespace SpherocylTest;

namespace {

const std::string POT = std::string(SPHEROCYL_POTENTIALS_DIR) + "/rubio_largo_2016.spherocyl";

RodSpec R(double x, double y, double z, int type = 1)
{
  return RodSpec{type, 0.02, 0.04, 2600.0, {x, y, z}, {1, 0, 0}, {0, 0, 0}, {0, 0, 0}};
}

// rods read, pair_style given, no coefficients yet
void base(Lammps &l, const std::string &style = "spherocyl/hooke", int ntypes = 1)
{
  const std::string f = temp_path("in.data");
  write_file(f, rods_data({R(0, 0, 0), R(0, 0.019, 0, ntypes)}, -1, 1, ntypes));
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
          "read_data " + f, "pair_style " + style});
}

// normal force on atom 1 along y after run 0 (parallel rods at overlap 0.001)
double force_y(Lammps &l)
{
  l.cmd("run 0");
  return l.atom()->f[l.index_of(1)][1];
}

}    // namespace

TEST(PairInput, RestitutionOutOfRange)
{
  for (const char *e : {"0", "-0.5", "1.2"}) {
    Lammps l;
    base(l);
    const std::string err = l.error_of(std::string("pair_coeff * * kn 2.8e6 en ") + e);
    EXPECT_NE(err.find("en = "), std::string::npos) << err;
    EXPECT_NE(err.find("must be in (0, 1]"), std::string::npos) << err;
  }
  Lammps ok;
  base(ok);
  EXPECT_EQ(ok.error_of("pair_coeff * * kn 2.8e6 en 1"), "");
}

TEST(PairInput, BadStiffnessAndFriction)
{
  Lammps a;
  base(a);
  EXPECT_NE(a.error_of("pair_coeff * * kn -5 en 0.9").find("kn = -5 must be > 0"),
            std::string::npos);
  Lammps b;
  base(b);
  EXPECT_NE(b.error_of("pair_coeff * * kn 0 en 0.9").find("must be > 0"), std::string::npos);
  Lammps c;
  base(c);
  EXPECT_NE(c.error_of("pair_coeff * * kn 1e5 en 0.9 kt -1").find("kt = -1 must be >= 0"),
            std::string::npos);
  Lammps d;
  base(d);
  EXPECT_NE(d.error_of("pair_coeff * * kn 1e5 en 0.9 mu 0.5").find("need a tangential spring"),
            std::string::npos);
  Lammps e;
  base(e);
  EXPECT_NE(e.error_of("pair_coeff * * kn 1e5").find("needs both kn and en"), std::string::npos);
  Lammps f;
  base(f);
  EXPECT_NE(f.error_of("pair_coeff * * kn 1e5 en").find("Missing value"), std::string::npos);
  Lammps g;
  base(g);
  EXPECT_NE(g.error_of("pair_coeff * * kn abc en 0.9").find("abc"), std::string::npos);
}

TEST(PairInput, UnknownKeywords)
{
  Lammps a;
  base(a);
  const std::string err = a.error_of("pair_coeff * * kn 1e5 en 0.9 stiffness 3");
  EXPECT_NE(err.find("Unknown pair_coeff spherocyl/hooke keyword stiffness"), std::string::npos)
      << err;
  Lammps b;
  EXPECT_NE(b.error_of({"units si", "atom_style spherocyl", "pair_style spherocyl/hooke bogus"})
                .find("Unknown pair_style spherocyl/hooke keyword bogus"),
            std::string::npos);
  Lammps c;
  EXPECT_NE(c.error_of({"units si", "atom_style spherocyl",
                        "pair_style spherocyl/hooke damping average"})
                .find("damping mode average"),
            std::string::npos);
}

TEST(PairInput, WrongAtomStyle)
{
  Lammps l;
  const std::string err = l.error_of(
      {"units si", "atom_style sphere", "comm_modify vel yes", "region b block -1 1 -1 1 -1 1",
       "create_box 1 b", "create_atoms 1 single 0 0 0", "pair_style spherocyl/hooke",
       "pair_coeff * * kn 1e5 en 0.9", "run 0"});
  EXPECT_NE(err.find("Pair style spherocyl/hooke requires atom_style spherocyl"),
            std::string::npos)
      << err;
}

TEST(PairInput, GhostVelocitiesRequired)
{
  Lammps l;
  const std::string f = temp_path("in.data");
  write_file(f, rods_data({R(0, 0, 0), R(0, 0.019, 0)}, -1, 1));
  const std::string err =
      l.error_of({"units si", "atom_style spherocyl", "read_data " + f,
                  "pair_style spherocyl/hooke", "pair_coeff * * kn 1e5 en 0.9", "run 0"});
  EXPECT_NE(err.find("comm_modify vel yes"), std::string::npos) << err;
}

TEST(PairInput, MissingCoefficients)
{
  Lammps l;
  base(l, "spherocyl/hooke", 2);
  l.cmd("pair_coeff 1 1 kn 1e5 en 0.9");
  EXPECT_NE(l.error_of("run 0"), "");
}

TEST(PairInput, NamedParameterSets)
{
  // the paper's sets: kn 2.8e6 and en 0.88 / 0.90 / 0.96
  Lammps a;
  base(a);
  a.cmd("pair_coeff * * " + POT + " en088");
  EXPECT_NEAR(force_y(a), -2.8e6 * 0.001, 1e-6);
  // the same contact through explicit keywords; restitution shows in damping: compare
  // write_data lines
  const std::string out = temp_path("out.data");
  a.cmd("write_data " + out);
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("1 kn 2800000 en 0.88"), std::string::npos) << text;

  for (const char *set : {"en090", "en096", "elastic"}) {
    Lammps b;
    base(b);
    EXPECT_EQ(b.error_of("pair_coeff * * " + POT + " " + set), "") << set;
  }
  // keywords after the set override it
  Lammps c;
  base(c);
  c.cmd("pair_coeff * * " + POT + " en096 kn 1e6");
  EXPECT_NEAR(force_y(c), -1e6 * 0.001, 1e-6);

  Lammps d;
  base(d);
  EXPECT_NE(d.error_of("pair_coeff * * " + POT + " en050").find("Parameter set en050 not found"),
            std::string::npos);
  Lammps e;
  base(e);
  EXPECT_NE(e.error_of("pair_coeff * * no_such_file.spherocyl en088").find("Cannot open"),
            std::string::npos);
}

TEST(PairInput, ParameterFileUnitsChecked)
{
  Lammps l;
  const std::string f = temp_path("in.data");
  write_file(f, rods_data({R(0, 0, 0), R(0, 0.019, 0)}, -1, 1));
  const std::string err = l.error_of({"units cgs", "atom_style spherocyl", "read_data " + f,
                                      "pair_style spherocyl/hooke",
                                      "pair_coeff * * " + POT + " en088"});
  EXPECT_NE(err.find("requires si units but cgs units are in use"), std::string::npos) << err;
}

TEST(PairInput, MixingIsGeometric)
{
  Lammps l;
  base(l, "spherocyl/hooke", 2);
  l.cmds({"pair_coeff 1 1 kn 1e6 en 0.9", "pair_coeff 2 2 kn 4e6 en 0.9"});
  EXPECT_NEAR(force_y(l), -2e6 * 0.001, 1e-6);
  // an explicit I,J overrides the mixing
  l.cmd("pair_coeff 1 2 kn 3e6 en 0.8");
  EXPECT_NEAR(force_y(l), -3e6 * 0.001, 1e-6);
}

TEST(PairInput, CutoffFollowsRodExtent)
{
  Lammps l;
  base(l);
  l.cmds({"pair_coeff * * kn 1e5 en 0.9", "run 0"});
  // extent l/2 + r = 0.03 per rod
  EXPECT_NEAR(l.lmp()->force->pair->cutforce, 0.06, 1e-15);
}

TEST(PairInput, WriteDataRoundTrip)
{
  Lammps a;
  base(a, "spherocyl/hooke damping effective", 2);
  a.cmds({"pair_coeff 1 1 kn 1e6 en 0.9 kt 3e5 gammat 2 mu 0.4",
          "pair_coeff 2 2 kn 4e6 en 0.8", "pair_coeff 1 2 kn 2.5e6 en 0.7", "run 0"});
  const double f0 = a.atom()->f[a.index_of(1)][1];
  const std::string out = temp_path("rt.data");
  a.cmd("write_data " + out + " pair ij");
  Lammps b;
  b.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
          "pair_style spherocyl/hooke damping effective", "read_data " + out, "run 0"});
  EXPECT_EQ(b.atom()->f[b.index_of(1)][1], f0);
  EXPECT_NEAR(f0, -2.5e6 * 0.001, 1e-6);
}

// the trimmed list keeps each rod's size between neighbor list builds: with a fix adapt
// (sizes at any step) neigh_trim yes stops, naming the fix
TEST(PairInput, TrimmedListRefusesFixAdapt)
{
  Lammps l;
  base(l, "spherocyl/hooke neigh_trim yes");
  l.cmds({"pair_coeff * * kn 2.8e6 en 0.9", "fix 1 all nve/fincham", "variable d equal 0.02",
          "fix grow all adapt 1 atom diameter v_d mass no"});
  const std::string err = l.error_of("run 0");
  EXPECT_NE(err.find("neigh_trim yes: fix grow (style adapt)"), std::string::npos) << err;
  Lammps ok;
  base(ok, "spherocyl/hooke neigh_trim auto");
  ok.cmds({"pair_coeff * * kn 2.8e6 en 0.9", "fix 1 all nve/fincham", "variable d equal 0.02",
           "fix grow all adapt 1 atom diameter v_d mass no"});
  EXPECT_EQ(ok.error_of("run 0"), "");
}
