// ctest-label: restart
// The leap-frog state of fix nve/fincham (per-atom fields of atom_style spherocyl) goes through
// a continued run and through write_restart / read_restart into a new LAMMPS instance: it
// comes back bit for bit and the trajectory equals the uninterrupted one, whatever the ID of
// the fix defined after read_restart. write_data / read_data keep only omega: the leap-frog
// restarts from it, which inverts Eqs. 10-12 and so costs only rounding.
#include "lammps_fixture.h"


#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace SpherocylTest;

namespace {

// the angular velocities of the gas are of this size (rad/s): differences relative to it
constexpr double OMEGA_SCALE = 40.0;

// 64 rods of random orientation, velocity and angular velocity in a periodic box, ballistic
// translation, an orientation-dependent torque (test/torque align) and free precession.
void gas(Lammps &l)
{
  register_test_torque(l);
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array",
          "region b block 0 0.4 0 0.4 0 0.4", "create_box 1 b",
          "create_atoms 1 random 64 4711 NULL",
          "spherocyl/set all diameter 0.02 length 0.04 density 2600 quat/random 99",
          "variable vx atom normal(0,0.5,11)", "variable vy atom normal(0,0.5,12)",
          "variable vz atom normal(0,0.5,13)", "velocity all set v_vx v_vy v_vz",
          "variable wx atom normal(0,40,21)", "variable wy atom normal(0,40,22)",
          "variable wz atom normal(0,40,23)", "set group all omega v_wx v_wy v_wz",
          "fix integ all nve/fincham", "fix tq all test/torque align 2e-4", "timestep 1e-4"});
}

void reopen(Lammps &l, const std::string &file, const std::string &fix_id)
{
  register_test_torque(l);
  l.cmds({"read_restart " + file, "fix " + fix_id + " all nve/fincham",
          "fix tq all test/torque align 2e-4"});
}

}    // namespace

TEST(FixNveFinchamRestart, ContinuedRunEqualsOneRun)
{
  Lammps a, b;
  gas(a);
  gas(b);
  a.cmd("run 1000");
  b.cmds({"run 500", "run 500"});
  // not bit for bit: the setup of the second run remaps atoms into the periodic box
  EXPECT_LE(max_state_difference(a, b, OMEGA_SCALE), 1e-15);
}

// the atom style's leap-frog state by tag: fincham_half (4 columns) and fincham_full (3)
std::map<int, std::vector<double>> fincham_state(Lammps &l)
{
  std::map<int, std::vector<double>> out;
  double **h = l.fincham_half(), **f = l.fincham_full();
  for (int i = 0; i < l.atom()->nlocal; i++)
    out[l.atom()->tag[i]] = {h[i][0], h[i][1], h[i][2], h[i][3], f[i][0], f[i][1], f[i][2]};
  return out;
}

TEST(FixNveFinchamRestart, RestartEqualsOneRun)
{
  const std::string file = temp_path("fincham.restart"), data = temp_path("fincham.data");
  Lammps a;
  gas(a);
  a.cmd("run 1000");
  std::map<int, std::vector<double>> written;
  {
    Lammps b;
    gas(b);
    b.cmds({"run 500", "write_restart " + file, "write_data " + data});
    written = fincham_state(b);
  }
  Lammps c;
  reopen(c, file, "other_id");
  auto read = fincham_state(c);
  ASSERT_EQ(read.size(), 64u);
  for (auto &[tag, v] : written)
    for (int k = 0; k < 7; k++) EXPECT_EQ(read.at(tag)[k], v[k]) << tag << " " << k;
  EXPECT_GT(read.begin()->second[3], 0.0);    // a state of this timestep
  c.cmd("run 500");
  const double d = max_state_difference(a, c, OMEGA_SCALE);
  std::printf("restart vs uninterrupted: max difference %.3e\n", d);
  EXPECT_LE(d, 1e-14);

  // a data file has omega only: the leap-frog starts from it, rounding only
  Lammps e;
  register_test_torque(e);
  e.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "read_data " + data,
          "fix integ all nve/fincham", "fix tq all test/torque align 2e-4", "timestep 1e-4",
          "run 0"});
  EXPECT_EQ(fincham_state(e).begin()->second[3], 0.0);
  e.cmd("run 500");
  const double de = max_state_difference(a, e, OMEGA_SCALE);
  std::printf("restart from the data file: max difference %.3e\n", de);
  EXPECT_LE(de, 1e-12);
}

// a restart written before the first step (no state yet) also continues exactly
TEST(FixNveFinchamRestart, RestartAfterRunZero)
{
  const std::string file = temp_path("fincham0.restart");
  Lammps a;
  gas(a);
  a.cmds({"run 0", "run 300"});
  {
    Lammps b;
    gas(b);
    b.cmds({"run 0", "write_restart " + file});
  }
  Lammps c;
  reopen(c, file, "integ");
  c.cmd("run 300");
  EXPECT_LE(max_state_difference(a, c, OMEGA_SCALE), 1e-12);
}

// replicate copies each atom's state with it: the replicas turn exactly as their originals
TEST(FixNveFinchamRestart, ReplicateCopiesTheState)
{
  Lammps a;
  gas(a);
  a.cmds({"run 200", "replicate 2 1 1", "run 0"});
  auto st = fincham_state(a);
  ASSERT_EQ(st.size(), 128u);
  for (int tag = 1; tag <= 64; tag++) {
    EXPECT_GT(st.at(tag)[3], 0.0);
    for (int k = 0; k < 7; k++) EXPECT_EQ(st.at(tag)[k], st.at(tag + 64)[k]) << tag;
  }
}
