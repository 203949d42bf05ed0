// ctest-label: restart
// The tangential springs of fix wall/spherocyl (per-atom data, one per wall) and the time
// origin of wiggle go through write_restart / read_restart: rods sliding and rolling on a
// wiggling floor and against side walls with friction continue after a restart bit for bit as
// in the run that wrote it, and a restart whose fix has another ID starts the springs from
// zero (and the wiggle from its own definition). (A run split in two is not
// bit for bit the single run: the setup of the second recomputes the damping forces from the
// full-step velocities, as for any velocity-dependent force in LAMMPS.)
#include "lammps_fixture.h"

#include "fix.h"
#include "modify.h"

#include <cmath>
#include <string>

using namespace SpherocylTest;

namespace {

const char WALLS[] = "wall/spherocyl kn 1e4 en 0.5 kt 3e3 mu 0.4";

// 30 rods dropped onto a floor between two side walls, moving sideways; pair spherocyl/hooke
// with friction too
void pile(Lammps &l)
{
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
          "boundary f p f", "region b block 0 0.1 0 0.1 0 0.1", "create_box 1 b",
          "region fill block 0.001 0.099 INF INF 0.001 0.05",
          "spherocyl/create 30 type 1 region fill seed 5 diameter 0.008 length 0.016 density 2600",
          "velocity all set 0.3 0.1 -0.2", "pair_style spherocyl/hooke",
          "pair_coeff * * kn 1e4 en 0.5 kt 3e3 mu 0.4", "neighbor 0.002 bin",
          "fix grav all gravity 9.81 vector 0 0 -1", "fix integ all nve/fincham",
          std::string("fix floor all ") + WALLS + " zplane 0 NULL wiggle z 0.0002 0.05",
          std::string("fix sides all ") + WALLS + " xplane 0 0.1", "timestep 3e-5"});
}

void reopen(Lammps &l, const std::string &file, const std::string &floor_id)
{
  l.cmds({"read_restart " + file, "comm_modify vel yes", "neighbor 0.002 bin",
          "fix grav all gravity 9.81 vector 0 0 -1", "fix integ all nve/fincham",
          "fix " + floor_id + " all " + WALLS + " zplane 0 NULL wiggle z 0.0002 0.05",
          std::string("fix sides all ") + WALLS + " xplane 0 0.1", "timestep 3e-5"});
}

}    // namespace

TEST(FixWallSpherocylRestart, RestartedRunEqualsTheContinuedRun)
{
  const std::string file = temp_path("walls.restart");
  Lammps a;
  pile(a);
  a.cmds({"run 3000", "write_restart " + file, "run 3000"});
  auto *floor = a.lmp()->modify->get_fix_by_id("floor");
  ASSERT_NE(floor, nullptr);
  EXPECT_GT(a.thermo("f_floor[4]"), 10.0);    // rods on the floor

  Lammps c;
  reopen(c, file, "floor");
  c.cmd("run 3000");
  EXPECT_EQ(max_state_difference(a, c), 0.0);

  // the springs and the phase mattered: with another fix ID they start anew
  Lammps e;
  reopen(e, file, "other");
  e.cmd("run 3000");
  EXPECT_GT(max_state_difference(a, e), 1e-9);
}
