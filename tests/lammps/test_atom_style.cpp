// ctest-label: input
// atom_style spherocyl: data file reading, mass from density, quaternion normalisation,
// write_data / read_data round trip, restart round trip, spherocyl/set, bad input errors.
#include "lammps_fixture.h"

#include "atom_vec_spherocyl.h"
#include "spherocyl_inertia.h"

#include <cmath>
#include <vector>

using namespace SpherocylTest;

namespace {

const char *DATA = R"(SPHEROCYL test data

3 atoms
2 atom types

-1 1 xlo xhi
-1 1 ylo yhi
-1 1 zlo zhi

Atoms # spherocyl

1 1 0.02 0.04 2600 0.0 0.0 0.0 1 0 0 0
2 2 0.03 0.0  1000 0.5 0.1 0.2 2 0 0 0
3 1 0.01 0.10 2600 -0.5 0.3 0.4 1 1 1 1

Velocities

1 1.0 2.0 3.0 0.1 0.2 0.3
2 0.0 0.0 0.0 0.0 0.0 0.0
3 -1.0 0.5 0.2 1.0 -2.0 3.0
)";

std::string data_with_line(const std::string &atom_line)
{
  std::string d = R"(SPHEROCYL bad data

1 atoms
1 atom types

-1 1 xlo xhi
-1 1 ylo yhi
-1 1 zlo zhi

Atoms # spherocyl

)";
  return d + atom_line + "\n";
}

void setup(Lammps &l, const std::string &data_file)
{
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "read_data " + data_file});
}

}    // namespace

TEST(AtomStyle, ReadsDataFile)
{
  Lammps l;
  const std::string f = temp_path("in.data");
  write_file(f, DATA);
  setup(l, f);
  ASSERT_EQ(l.atom()->natoms, 3);
  const int i1 = l.index_of(1), i2 = l.index_of(2), i3 = l.index_of(3);
  EXPECT_DOUBLE_EQ(l.atom()->radius[i1], 0.01);
  EXPECT_DOUBLE_EQ(l.length()[i1], 0.04);
  EXPECT_NEAR(l.atom()->rmass[i1], 2600.0 * SpherocylKernel::volume(0.01, 0.04), 1e-15);
  EXPECT_NEAR(l.atom()->rmass[i2], 1000.0 * 4.0 / 3.0 * M_PI * 0.015 * 0.015 * 0.015, 1e-15);
  // quaternions are normalised on read
  EXPECT_DOUBLE_EQ(l.atom()->quat[i2][0], 1.0);
  for (int k = 0; k < 4; k++) EXPECT_DOUBLE_EQ(l.atom()->quat[i3][k], 0.5);
  EXPECT_DOUBLE_EQ(l.atom()->omega[i3][1], -2.0);
  EXPECT_DOUBLE_EQ(l.atom()->v[i1][2], 3.0);
}

TEST(AtomStyle, WriteDataRoundTrip)
{
  const std::string f = temp_path("in.data"), g = temp_path("out.data");
  write_file(f, DATA);
  std::map<int, AtomState> a, b;
  {
    Lammps l;
    setup(l, f);
    l.cmd("write_data " + g);
    a = snapshot(l);
  }
  {
    Lammps l;
    setup(l, g);
    b = snapshot(l);
  }
  ASSERT_EQ(a.size(), b.size());
  for (auto &[tag, s] : a) {
    const auto &t = b.at(tag);
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(s.x[k], t.x[k]);
      EXPECT_EQ(s.v[k], t.v[k]);
      EXPECT_EQ(s.omega[k], t.omega[k]);
    }
    for (int k = 0; k < 4; k++) EXPECT_NEAR(s.quat[k], t.quat[k], 1e-16);
    EXPECT_EQ(s.radius, t.radius);
    EXPECT_EQ(s.length, t.length);
    EXPECT_NEAR(s.rmass / t.rmass, 1.0, 1e-15);
  }
}

TEST(AtomStyle, RestartRoundTrip)
{
  const std::string f = temp_path("in.data"), r = temp_path("state.restart");
  write_file(f, DATA);
  std::map<int, AtomState> a, b;
  {
    Lammps l;
    setup(l, f);
    l.cmd("write_restart " + r);
    a = snapshot(l);
  }
  {
    Lammps l;
    l.cmds({"atom_modify map array", "read_restart " + r});
    EXPECT_STREQ(l.atom()->atom_style, "spherocyl");
    b = snapshot(l);
  }
  ASSERT_EQ(a.size(), b.size());
  for (auto &[tag, s] : a) {
    const auto &t = b.at(tag);
    for (int k = 0; k < 3; k++) EXPECT_EQ(s.x[k], t.x[k]);
    for (int k = 0; k < 3; k++) EXPECT_EQ(s.omega[k], t.omega[k]);
    for (int k = 0; k < 4; k++) EXPECT_EQ(s.quat[k], t.quat[k]);
    EXPECT_EQ(s.radius, t.radius);
    EXPECT_EQ(s.length, t.length);
    EXPECT_EQ(s.rmass, t.rmass);
  }
}

TEST(AtomStyle, AtomStyleTwice)
{
  Lammps l;
  l.cmds({"atom_style spherocyl", "atom_style spherocyl", "region b block 0 1 0 1 0 1",
          "create_box 1 b", "create_atoms 1 single 0.5 0.5 0.5"});
  ASSERT_NE(l.length(), nullptr);
  EXPECT_EQ(l.length()[0], 0.0);
  EXPECT_DOUBLE_EQ(l.atom()->quat[0][0], 1.0);
}

TEST(AtomStyle, SetCommand)
{
  Lammps l;
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "region b block 0 1 0 1 0 1",
          "create_box 1 b", "create_atoms 1 random 20 4711 NULL",
          "spherocyl/set all diameter 0.02 length 0.05 density 2600 quat/random 99"});
  const double m = 2600.0 * SpherocylKernel::volume(0.01, 0.05);
  for (int i = 0; i < l.atom()->nlocal; i++) {
    EXPECT_DOUBLE_EQ(l.atom()->radius[i], 0.01);
    EXPECT_DOUBLE_EQ(l.length()[i], 0.05);
    EXPECT_NEAR(l.atom()->rmass[i] / m, 1.0, 1e-14);
    const double *q = l.atom()->quat[i];
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-14);
  }
  // orientation along a given axis: body z onto (1,1,0)/sqrt(2)
  l.cmd("spherocyl/set all axis 1 1 0");
  const double *q = l.atom()->quat[0];
  // third column of the rotation matrix
  const double zx = 2 * (q[1] * q[3] + q[0] * q[2]);
  const double zy = 2 * (q[2] * q[3] - q[0] * q[1]);
  const double zz = q[0] * q[0] - q[1] * q[1] - q[2] * q[2] + q[3] * q[3];
  EXPECT_NEAR(zx, M_SQRT1_2, 1e-14);
  EXPECT_NEAR(zy, M_SQRT1_2, 1e-14);
  EXPECT_NEAR(zz, 0.0, 1e-14);
  // density kept when only the length changes
  l.cmd("spherocyl/set all length 0.01");
  EXPECT_NEAR(l.atom()->rmass[0] / (2600.0 * SpherocylKernel::volume(0.01, 0.01)), 1.0, 1e-14);
  EXPECT_NE(l.error_of("spherocyl/set all length -1").find("must be >= 0"), std::string::npos);
  EXPECT_NE(l.error_of("spherocyl/set all color 1").find("Unknown spherocyl/set keyword"),
            std::string::npos);
}

TEST(AtomStyle, CorePropertyAtomAndSetQuat)
{
  Lammps l;
  const std::string f = temp_path("in.data");
  write_file(f, DATA);
  setup(l, f);
  l.cmds({"set atom 1 quat 0 0 1 90", "compute p all property/atom quatw length density",
          "compute s all reduce sum c_p[1] c_p[2]", "compute m all reduce min c_p[3]",
          "variable lsum equal c_s[2]", "variable rhomin equal c_m", "run 0"});
  const int i1 = l.index_of(1);
  EXPECT_NEAR(l.atom()->quat[i1][0], std::cos(M_PI / 4), 1e-14);
  EXPECT_NEAR(l.atom()->quat[i1][3], std::sin(M_PI / 4), 1e-14);
  EXPECT_NEAR(l.variable("lsum"), 0.14, 1e-15);
  EXPECT_NEAR(l.variable("rhomin"), 1000.0, 1e-10);
}

struct BadLine {
  const char *line;
  const char *message;
};

class AtomStyleBadInput : public ::testing::TestWithParam<BadLine> {};

TEST_P(AtomStyleBadInput, GivesClearError)
{
  Lammps l;
  const std::string f = temp_path("bad.data");
  write_file(f, data_with_line(GetParam().line));
  const std::string err =
      l.error_of({"atom_style spherocyl", "read_data " + f});
  EXPECT_NE(err.find(GetParam().message), std::string::npos) << "error was: " << err;
}

INSTANTIATE_TEST_SUITE_P(
    DataFile, AtomStyleBadInput,
    ::testing::Values(BadLine{"1 1 0.02 -0.04 2600 0 0 0 1 0 0 0", "Invalid length -0.04"},
                      BadLine{"1 1 0.0 0.04 2600 0 0 0 1 0 0 0", "Invalid diameter 0"},
                      BadLine{"1 1 -0.02 0.04 2600 0 0 0 1 0 0 0", "Invalid diameter -0.02"},
                      BadLine{"1 1 0.02 0.04 0 0 0 0 1 0 0 0", "Invalid density 0"},
                      BadLine{"1 1 0.02 0.04 2600 0 0 0 0 0 0 0", "Invalid quaternion"},
                      BadLine{"1 1 0.02 0.04 2600 0 0 0 1 0 0", "Incorrect format in Atoms"},
                      BadLine{"1 1 0.02 abc 2600 0 0 0 1 0 0 0", "Expected floating point"}));

// the style's own forward (with velocities) and reverse communication: the values of the
// generic field-by-field AtomVec code (x shifted by the image, v, quat, omega; f, torque)
TEST(AtomStyle, CommPackMatchesGenericFields)
{
  Lammps l;
  const std::string f = temp_path("in.data");
  write_file(f, DATA);
  setup(l, f);
  l.cmd("run 0 post no");    // AtomVec::init(): the deform flags the pack functions read
  LAMMPS_NS::Atom *atom = l.atom();
  auto *avec = LAMMPS_NS::AtomVecSpherocyl::of(atom);
  ASSERT_NE(avec, nullptr);
  const int nlocal = atom->nlocal, n = 3;
  if (atom->nmax < nlocal + 2 * n) avec->grow(nlocal + 2 * n);    // room for ghosts
  int list[n] = {l.index_of(3), l.index_of(1), l.index_of(2)};
  int pbc[6] = {1, 0, -1, 0, 0, 0};
  std::vector<double> ours(13 * n), generic(13 * n);
  ASSERT_EQ(avec->pack_comm_vel(n, list, ours.data(), 1, pbc), 13 * n);
  ASSERT_EQ(avec->AtomVec::pack_comm_vel(n, list, generic.data(), 1, pbc), 13 * n);
  // generic: x and v of each atom, then quat of each, then omega of each
  for (int i = 0; i < n; i++) {
    for (int k = 0; k < 6; k++) EXPECT_EQ(ours[13 * i + k], generic[6 * i + k]);
    for (int k = 0; k < 4; k++) EXPECT_EQ(ours[13 * i + 6 + k], generic[6 * n + 4 * i + k]);
    for (int k = 0; k < 3; k++) EXPECT_EQ(ours[13 * i + 10 + k], generic[10 * n + 3 * i + k]);
  }
  // unpacked into ghost slots: each ghost is its atom, x shifted by the periodic image
  avec->unpack_comm_vel(n, nlocal, ours.data());
  for (int i = 0; i < n; i++) {
    const int g = nlocal + i, j = list[i];
    EXPECT_EQ(atom->x[g][0], atom->x[j][0] + 2.0);
    EXPECT_EQ(atom->x[g][1], atom->x[j][1]);
    EXPECT_EQ(atom->x[g][2], atom->x[j][2] - 2.0);
    for (int k = 0; k < 3; k++) EXPECT_EQ(atom->v[g][k], atom->v[j][k]);
    for (int k = 0; k < 4; k++) EXPECT_EQ(atom->quat[g][k], atom->quat[j][k]);
    for (int k = 0; k < 3; k++) EXPECT_EQ(atom->omega[g][k], atom->omega[j][k]);
  }
  // reverse: the ghosts' f and torque added to their atoms, as the generic code adds them
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) {
      atom->f[nlocal + i][k] = 1.0 + i + 0.25 * k;
      atom->torque[nlocal + i][k] = -2.0 - i + 0.5 * k;
    }
  std::vector<double> rev(6 * n), rev_generic(6 * n);
  ASSERT_EQ(avec->pack_reverse(n, nlocal, rev.data()), 6 * n);
  ASSERT_EQ(avec->AtomVec::pack_reverse(n, nlocal, rev_generic.data()), 6 * n);
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(rev[6 * i + k], rev_generic[3 * i + k]);
      EXPECT_EQ(rev[6 * i + 3 + k], rev_generic[3 * n + 3 * i + k]);
    }
  std::vector<double> f0(3 * n), t0(3 * n);
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) {
      f0[3 * i + k] = atom->f[list[i]][k];
      t0[3 * i + k] = atom->torque[list[i]][k];
    }
  avec->unpack_reverse(n, list, rev.data());
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(atom->f[list[i]][k], f0[3 * i + k] + atom->f[nlocal + i][k]);
      EXPECT_EQ(atom->torque[list[i]][k], t0[3 * i + k] + atom->torque[nlocal + i][k]);
    }
}
