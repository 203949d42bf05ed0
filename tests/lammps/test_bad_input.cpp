// ctest-label: input
// Bad input for every SPHEROCYL style that the other input tests do not cover: each must stop
// with a LAMMPS error that names the problem (checked by its text), never crash or go on.
#include "lammps_fixture.h"

#include <string>
#include <vector>

using namespace SpherocylTest;

namespace {

const std::vector<std::string> ROD_BOX = {
    "units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
    "region b block -1 1 -1 1 -1 1", "create_box 1 b", "create_atoms 1 single 0 0 0",
    "create_atoms 1 single 0.3 0 0",
    "spherocyl/set all diameter 0.1 length 0.2 density 1000"};

void rod_box(Lammps &l, const std::vector<std::string> &more = {})
{
  l.cmds(ROD_BOX);
  l.cmds(more);
}

// error text of `line` after the two-rod box
std::string err_after_box(const std::string &line)
{
  Lammps l;
  rod_box(l);
  return l.error_of(line);
}

// data file of one rod with the given Atoms line (and Velocities line, if any)
std::string data_file(const std::string &atom_line, const std::string &vel_line = "")
{
  std::string d = "SPHEROCYL bad data\n\n1 atoms\n1 atom types\n\n-1 1 xlo xhi\n-1 1 ylo yhi\n"
                  "-1 1 zlo zhi\n\nAtoms # spherocyl\n\n" +
      atom_line + "\n";
  if (!vel_line.empty()) d += "\nVelocities\n\n" + vel_line + "\n";
  const std::string f = temp_path("bad_input.data");
  write_file(f, d);
  return f;
}

std::string err_of_data(const std::string &atom_line, const std::string &vel_line = "")
{
  const std::string f = data_file(atom_line, vel_line);
  Lammps l;
  return l.error_of({"units si", "atom_style spherocyl", "read_data " + f});
}

#define EXPECT_HAS(err, text) EXPECT_NE((err).find(text), std::string::npos) << "error: " << (err)

}    // namespace

// ---------------------------------------------------------------- spherocyl/set

TEST(BadInput, SetBeforeBox)
{
  Lammps l;
  const std::string err =
      l.error_of(std::vector<std::string>{"atom_style spherocyl", "spherocyl/set all diameter 1"});
  EXPECT_HAS(err, "spherocyl/set command before simulation box is defined");
}

TEST(BadInput, SetNeedsSpherocylAtoms)
{
  Lammps l;
  const std::string err =
      l.error_of({"atom_style sphere", "region b block -1 1 -1 1 -1 1", "create_box 1 b",
                  "create_atoms 1 single 0 0 0", "spherocyl/set all diameter 1"});
  EXPECT_HAS(err, "spherocyl/set requires atom_style spherocyl");
}

TEST(BadInput, SetArguments)
{
  EXPECT_HAS(err_after_box("spherocyl/set all"), "Illegal spherocyl/set command: missing");
  EXPECT_HAS(err_after_box("spherocyl/set all density 1 diameter"),
             "Illegal spherocyl/set diameter command: missing");
  EXPECT_HAS(err_after_box("spherocyl/set all quat 1 0 0"),
             "Illegal spherocyl/set quat command: missing");
  EXPECT_HAS(err_after_box("spherocyl/set all axis 1 0"),
             "Illegal spherocyl/set axis command: missing");
  EXPECT_HAS(err_after_box("spherocyl/set rods diameter 1"),
             "spherocyl/set: could not find group ID rods");
  EXPECT_HAS(err_after_box("spherocyl/set all diameter abc"),
             "Expected floating point parameter instead of 'abc'");
  EXPECT_HAS(err_after_box("spherocyl/set all quat/random 1.5"),
             "Expected integer parameter instead of '1.5'");
}

TEST(BadInput, SetOutOfRange)
{
  EXPECT_HAS(err_after_box("spherocyl/set all diameter 0"), "spherocyl/set diameter 0 must be > 0");
  EXPECT_HAS(err_after_box("spherocyl/set all diameter -1"),
             "spherocyl/set diameter -1 must be > 0");
  EXPECT_HAS(err_after_box("spherocyl/set all density 0"), "spherocyl/set density 0 must be > 0");
  EXPECT_HAS(err_after_box("spherocyl/set all density -5"),
             "spherocyl/set density -5 must be > 0");
  EXPECT_HAS(err_after_box("spherocyl/set all quat 0 0 0 0"),
             "spherocyl/set quat must be non-zero");
  EXPECT_HAS(err_after_box("spherocyl/set all axis 0 0 0"),
             "spherocyl/set axis must be non-zero");
  EXPECT_HAS(err_after_box("spherocyl/set all quat/random 0"),
             "spherocyl/set quat/random seed 0 must be > 0");
  EXPECT_HAS(err_after_box("spherocyl/set all length 1e400"), "out of range");
  // norms that overflow: these used to store the zero quaternion, or the axis z, silently
  EXPECT_HAS(err_after_box("spherocyl/set all quat 1e200 0 0 0"),
             "spherocyl/set quat must be non-zero with a finite norm (norm^2 = inf)");
  EXPECT_HAS(err_after_box("spherocyl/set all axis 1e200 1e200 0"),
             "spherocyl/set axis must be non-zero with a finite norm (norm = inf)");
}

TEST(BadInput, SetLeavesAtomsUnchangedOnError)
{
  // the keywords are parsed before any atom is changed
  Lammps l;
  rod_box(l);
  EXPECT_NE(l.error_of("spherocyl/set all length 0.5 density -1"), "");
  EXPECT_DOUBLE_EQ(l.length()[0], 0.2);
}

// ---------------------------------------------------------------- atom_style, data file

TEST(BadInput, AtomStyleArguments)
{
  Lammps l;
  EXPECT_HAS(l.error_of("atom_style spherocyl 3"),
             "Illegal atom_style spherocyl command: it takes no arguments");
}

TEST(BadInput, AtomStyleHybridRefused)
{
  // used to run and then abort at exit (use after free of the length field), losing output
  for (const char *style : {"hybrid spherocyl charge", "hybrid charge spherocyl"}) {
    Lammps l;
    EXPECT_HAS(l.error_of(std::string("atom_style ") + style),
               "Atom style spherocyl cannot be a sub-style of atom style hybrid");
  }
}

TEST(BadInput, DataFileValues)
{
  EXPECT_HAS(err_of_data("1 1 0.02 0.04 -2600 0 0 0 1 0 0 0"), "Invalid density -2600");
  EXPECT_HAS(err_of_data("1 1 0.02 0.04 2600 0 0 0 1e200 1e200 0 0"),
             "must be non-zero with a finite norm (norm = inf)");
  EXPECT_HAS(err_of_data("1 1 0.02 0.04 2600 0 0 0 1 0 0 q"),
             "Expected floating point parameter instead of 'q'");
  EXPECT_HAS(err_of_data("1 1 0.02 0.04 2600 0 0 0 nan 0 0 0"),
             "Expected floating point parameter instead of 'nan'");
  EXPECT_HAS(err_of_data("1 2 0.02 0.04 2600 0 0 0 1 0 0 0"), "Invalid atom type 2");
  EXPECT_HAS(err_of_data("1 1 0.02 0.04 2600 0 0 0 1 0 0 0 7"), "Incorrect format in Atoms");
  // a sphere Atoms line (id type diameter density x y z)
  EXPECT_HAS(err_of_data("1 1 0.02 2600 0 0 0"), "Incorrect format in Atoms");
}

TEST(BadInput, DataFileVelocities)
{
  const std::string atom = "1 1 0.02 0.04 2600 0 0 0 1 0 0 0";
  EXPECT_HAS(err_of_data(atom, "1 0 0 0 0 0"), "Incorrect format in Velocities");
  EXPECT_HAS(err_of_data(atom, "1 0 0 0 x 0 0"),
             "Expected floating point parameter instead of 'x'");
  EXPECT_EQ(err_of_data(atom, "1 0 0 0 1 2 3"), "");
}

// ---------------------------------------------------------------- pair spherocyl/hooke

TEST(BadInput, PairStyleKeywords)
{
  EXPECT_HAS(err_after_box("pair_style spherocyl/hooke damping"),
             "Illegal pair_style spherocyl/hooke damping command: missing");
  EXPECT_HAS(err_after_box("pair_style spherocyl/hooke limit_damping yes"),
             "Unknown pair_style spherocyl/hooke keyword yes");
}

TEST(BadInput, PairCoeffArguments)
{
  const std::string style = "pair_style spherocyl/hooke";
  auto err = [&](const std::string &coeff) {
    Lammps l;
    rod_box(l, {style});
    return l.error_of(coeff);
  };
  EXPECT_HAS(err("pair_coeff * *"), "Illegal pair_coeff spherocyl/hooke command: missing");
  EXPECT_HAS(err("pair_coeff * * kn"), "Illegal pair_coeff spherocyl/hooke command: missing");
  EXPECT_HAS(err("pair_coeff 2 2 kn 1e5 en 0.9"), "Numeric index 2 is out of bounds");
  EXPECT_HAS(err("pair_coeff * * kn 1e5 en 0.9 gammat -1"), "gammat = -1 must be >= 0");
  EXPECT_HAS(err("pair_coeff * * kn 1e5 en 0.9 kt 1e4 mu -0.1"), "mu = -0.1 must be >= 0");
  EXPECT_HAS(err("pair_coeff * * kn 1e5 en 0.9 gammat 1"), "need a tangential spring kt > 0");
  EXPECT_HAS(err("pair_coeff * * kn 1e5 en 1.0000001"), "en = 1.0000001 must be in (0, 1]");
  EXPECT_HAS(err("pair_coeff * * kn 1e5 en nan"), "Expected floating point parameter");
  EXPECT_HAS(err("pair_coeff * * kn 1e400 en 0.9"), "out of range");
  EXPECT_HAS(err("pair_coeff * * " + std::string(SPHEROCYL_POTENTIALS_DIR) +
                 "/rubio_largo_2016.spherocyl"),
             "Illegal pair_coeff spherocyl/hooke command: missing");
  EXPECT_HAS(err("pair_coeff * * " + std::string(SPHEROCYL_POTENTIALS_DIR) +
                 "/rubio_largo_2016.spherocyl en088 en 0"),
             "en = 0 must be in (0, 1]");
}

TEST(BadInput, PairCoeffsMissingAtRun)
{
  Lammps l;
  rod_box(l, {"pair_style spherocyl/hooke"});
  EXPECT_HAS(l.error_of("run 0"), "All pair coeffs are not set");
}

// ---------------------------------------------------------------- fix nve/fincham

TEST(BadInput, PairRodLongerThanPeriodicBox)
{
  Lammps l;
  rod_box(l, {"spherocyl/set all length 2.0", "pair_style spherocyl/hooke",
              "pair_coeff * * kn 1e5 en 0.9"});
  EXPECT_HAS(l.error_of("run 0"), "does not fit the periodic box (2 between the faces normal");
}

TEST(BadInput, PairFrictionOnlyOnceInHybrid)
{
  Lammps l;
  l.cmds({"units si", "atom_style spherocyl", "comm_modify vel yes",
          "region b block -1 1 -1 1 -1 1", "create_box 2 b", "create_atoms 1 single 0 0 0",
          "create_atoms 2 single 0.5 0 0", "spherocyl/set all diameter 0.1 length 0.2 density 1000",
          "pair_style hybrid spherocyl/hooke spherocyl/hooke",
          "pair_coeff * * spherocyl/hooke 1 kn 1e5 en 0.9 kt 1e4 mu 0.5",
          "pair_coeff 2 2 spherocyl/hooke 2 kn 1e5 en 0.9"});
  EXPECT_HAS(l.error_of("run 0"), "with friction (kt > 0) can be used only once");
}

TEST(BadInput, PairNeeds3d)
{
  Lammps l;
  EXPECT_HAS(l.error_of({"units si", "dimension 2", "atom_style spherocyl", "comm_modify vel yes",
                         "region b block -1 1 -1 1 -0.5 0.5", "create_box 1 b",
                         "create_atoms 1 single 0 0 0", "pair_style spherocyl/hooke",
                         "pair_coeff * * kn 1e5 en 0.9", "run 0"}),
             "requires a 3d simulation");
}

TEST(BadInput, FixNeeds3d)
{
  Lammps l;
  l.cmds({"units si", "atom_style spherocyl", "dimension 2", "region b block -1 1 -1 1 -0.1 0.1",
          "create_box 1 b", "create_atoms 1 single 0 0 0", "fix 1 all nve/fincham"});
  EXPECT_HAS(l.error_of("run 1"), "Fix nve/fincham requires a 3d simulation");
}

// ---------------------------------------------------------------- computes

TEST(BadInput, ComputeERotateArguments)
{
  EXPECT_HAS(err_after_box("compute e all erotate/spherocyl tumble"),
             "Illegal compute erotate/spherocyl command: it takes no arguments");
}

TEST(BadInput, ComputeTempArguments)
{
  EXPECT_HAS(err_after_box("compute t all temp/spherocyl dof"),
             "Illegal compute temp/spherocyl dof command: missing");
  EXPECT_HAS(err_after_box("compute t all temp/spherocyl dof all spin"),
             "Illegal compute temp/spherocyl spin command: missing");
  EXPECT_HAS(err_after_box("compute t all temp/spherocyl spin maybe"),
             "Expected boolean parameter instead of 'maybe'");
}

TEST(BadInput, ComputeTempNeedsSpherocylAtomsAnd3d)
{
  Lammps a;
  a.cmds({"units si", "atom_style atomic", "region b block -1 1 -1 1 -1 1", "create_box 1 b",
          "mass 1 1", "create_atoms 1 single 0 0 0", "compute t all temp/spherocyl",
          "thermo_style custom step c_t"});
  EXPECT_HAS(a.error_of("run 0"), "Compute temp/spherocyl requires atom style spherocyl (atom "
                                  "style is atomic)");
  Lammps b;
  b.cmds({"units si", "atom_style spherocyl", "dimension 2", "region b block -1 1 -1 1 -0.1 0.1",
          "create_box 1 b", "create_atoms 1 single 0 0 0", "compute t all temp/spherocyl",
          "thermo_style custom step c_t"});
  EXPECT_HAS(b.error_of("run 0"), "Compute temp/spherocyl requires a 3d simulation");
}

// the style stops at once without FFTW3 (that error is tested in test_modes)
bool modes_available()
{
  Lammps l;
  rod_box(l);
  return l.error_of("compute m all hcs/modes 8").find("requires FFTW3") == std::string::npos;
}

TEST(BadInput, ComputeModesArguments)
{
  if (!modes_available()) GTEST_SKIP() << "built without FFTW3";
  EXPECT_HAS(err_after_box("compute m all hcs/modes 8 9"),
             "Illegal compute hcs/modes command: expected Ngrid, got 2 arguments");
  EXPECT_HAS(err_after_box("compute m all hcs/modes 4.5"),
             "Expected integer parameter instead of '4.5'");
  EXPECT_HAS(err_after_box("compute m all hcs/modes 300"),
             "Compute hcs/modes Ngrid must be between 4 and 256, got 300");
}

TEST(BadInput, ComputeModesNeedsOrthogonalBox)
{
  if (!modes_available()) GTEST_SKIP() << "built without FFTW3";
  Lammps l;
  rod_box(l, {"change_box all triclinic", "compute m all hcs/modes 8",
              "thermo_style custom step c_m[1]"});
  EXPECT_HAS(l.error_of("run 0"), "Compute hcs/modes requires an orthogonal box");
}
