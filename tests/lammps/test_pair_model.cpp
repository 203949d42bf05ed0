// ctest-label: physics
// The contact model's loop machinery: the trimmed neighbor list gives the full list's
// trajectories bit for bit, compute contacts/spherocyl counts each collision once, and the
// time step check warns and stops at the documented multiples of the collision time.
#include "lammps_fixture.h"
#include "compute.h"
#include "force.h"
#include "modify.h"
#include "lammps.h"
#include "pair.h"
#include "test_pair_helpers.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace SpherocylTest;

namespace {

// A gas of n rods (diameter 0.01) with friction in a periodic cube of edge L. With few outer
// pairs per rod (the default outer margin), the trimmed list re-checks them all when the
// common bound of all displacements reaches half the near margin; with many (a wide outer
// margin, dense long rods), it re-checks the rods that moved.
void rod_gas(Lammps &l, const std::string &trim, int n, double length, double L,
             double skin = 0.01, const std::string &omega = "30 -20 40",
             const std::string &temp = "3e21", const std::string &extra = "")
{
  const std::string box = std::to_string(L);
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
          "region b block 0 " + box + " 0 " + box + " 0 " + box, "create_box 1 b",
          "spherocyl/create " + std::to_string(n) +
              " type 1 region NULL seed 77 diameter 0.01 length " + std::to_string(length) +
              " density 2600",
          "pair_style spherocyl/hooke neigh_trim " + trim,
          "pair_coeff * * kn 2e5 en 0.8 kt 6e4 gammat 1 mu 0.4",
          "velocity all create " + temp + " 5 dist gaussian mom yes", "set group all omega " + omega,
          "neighbor " + std::to_string(skin) + " bin", "neigh_modify every 1 delay 0 check yes",
          "fix 1 all nve/fincham", "timestep 2e-6", "compute cc all contacts/spherocyl",
          "thermo_style custom step c_cc[1] c_cc[2]", extra, "run 3000"});
}

double trims(Lammps &l, const char *kind)
{
  int dim = -1;
  const void *p = l.lmp()->force->pair->extract(kind, dim);
  return p ? *static_cast<const double *>(p) : -1.0;
}

void expect_same_trajectories(Lammps &a, Lammps &b, size_t n)
{
  const auto sa = snapshot(a), sb = snapshot(b);
  ASSERT_EQ(sa.size(), n);
  double moved = 0.0;
  for (const auto &[tag, s] : sa) {
    const auto &t = sb.at(tag);
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(s.x[k], t.x[k]) << tag;
      EXPECT_EQ(s.v[k], t.v[k]) << tag;
      EXPECT_EQ(s.omega[k], t.omega[k]) << tag;
    }
    for (int k = 0; k < 4; k++) EXPECT_EQ(s.quat[k], t.quat[k]) << tag;
    moved = std::fmax(moved, std::fabs(s.v[0]));
  }
  EXPECT_GT(moved, 0.0);
  // the gas collided (the trimmed list was tested on contacts)
  EXPECT_GT(a.thermo("c_cc[2]"), 20.0);
  EXPECT_EQ(a.thermo("c_cc[2]"), b.thermo("c_cc[2]"));
}

// two crossed rods approaching head-on, with the contacts compute cc: one slow collision
// (50 steps in contact)
void setup_one_collision(Lammps &l)
{
  setup_rods(l,
             {{1, 0.02, 0.04, 2600, {-0.0105, 0, 0}, {0, 0, 1}, {0.5, 0, 0}, {0, 0, 0}},
              {1, 0.02, 0.04, 2600, {0.0105, 0, 0}, {0, 1, 0}, {-0.5, 0, 0}, {0, 0, 0}}},
             "spherocyl/hooke", {"* * kn 2.8e6 en 0.9"});
  l.cmds({"fix 1 all nve/fincham", "timestep 4e-6", "compute cc all contacts/spherocyl"});
}

}    // namespace

TEST(PairModel, TrimmedListGivesTheFullListTrajectories)
{
  Lammps a, b, c;
  rod_gas(a, "no", 300, 0.09, 0.5);
  // few outer pairs per rod: all of them are checked again when the common bound reaches
  // half the near margin
  rod_gas(b, "yes", 300, 0.09, 0.5);
  // every listed pair an outer pair: the rods that moved are checked one by one
  rod_gas(c, "yes trim_outer 1", 300, 0.09, 0.5);
  expect_same_trajectories(a, b, 300);
  expect_same_trajectories(a, c, 300);
  EXPECT_EQ(trims(a, "trim_new_list"), 0.0);
  EXPECT_GT(trims(b, "trim_outer_pairs"), 10.0);
  EXPECT_GT(trims(c, "trim_moved"), 10.0);
  EXPECT_EQ(trims(c, "trim_all_pairs"), 0.0);
  // near pairs left out of the force loop by their gap: with the common bound (b) and the
  // rods' own (c)
  EXPECT_GT(trims(b, "trim_gap_skips"), 1000.0);
  EXPECT_GT(trims(c, "trim_gap_skips"), 1000.0);
  EXPECT_EQ(trims(a, "trim_gap_skips"), 0.0);
}

// neigh_trim auto trims this gas of long rods, but not with a fix adapt, which may change the
// rods' sizes at any step (the trimmed list keeps them from its last check)
TEST(PairModel, TrimmedListOffWithFixAdapt)
{
  Lammps a, b;
  rod_gas(a, "auto", 300, 0.09, 0.5);
  b.cmd("variable d equal 0.01");    // the diameter the rods have
  rod_gas(b, "auto", 300, 0.09, 0.5, 0.01, "30 -20 40", "3e21",
          "fix grow all adapt 1 atom diameter v_d mass no");
  EXPECT_GT(trims(a, "trim_new_list"), 0.0);
  EXPECT_EQ(trims(b, "trim_new_list"), 0.0);
  EXPECT_EQ(trims(b, "trim_moved") + trims(b, "trim_all_pairs") + trims(b, "trim_outer_pairs"),
            0.0);
  expect_same_trajectories(a, b, 300);
}

// dense tumbling long rods (ends at 20 m/s) and a narrow outer margin: the rods that moved
// are checked one by one, and some leave their outer reference before the neighbor list is
// made again, so that all listed pairs are checked again
TEST(PairModel, TrimmedListRemadeWhenARodLeavesItsOuterReference)
{
  Lammps a, b;
  rod_gas(a, "no", 300, 0.09, 0.33, 0.01, "300 -200 400");
  rod_gas(b, "yes trim_outer 0.03", 300, 0.09, 0.33, 0.01, "300 -200 400");
  expect_same_trajectories(a, b, 300);
  EXPECT_GT(trims(b, "trim_moved"), 10.0);
  EXPECT_GT(trims(b, "trim_all_pairs"), 10.0);
  EXPECT_GT(trims(b, "trim_gap_skips"), 1000.0);
}

TEST(PairModel, TrimmedListOfFewPairsRechecksThemAll)
{
  Lammps a, b;
  // slow centres (0.3 m/s), fast tumbling (rod ends at 10 m/s): rotation, which the neighbor
  // list does not watch, brings most pairs into contact
  rod_gas(a, "no", 250, 0.02, 0.2, 0.006, "600 -400 800", "3e19");
  rod_gas(b, "yes", 250, 0.02, 0.2, 0.006, "600 -400 800", "3e19");
  expect_same_trajectories(a, b, 250);
  // all outer pairs checked again, and all listed pairs once the common bound from the outer
  // references has grown too large
  EXPECT_GT(trims(b, "trim_outer_pairs"), 10.0);
  EXPECT_GT(trims(b, "trim_all_pairs"), 0.0);
  EXPECT_EQ(trims(b, "trim_moved"), 0.0);
  EXPECT_GT(trims(b, "trim_new_list"), 0.0);
}

// the same while the box shrinks: on one proc the common bound, and the marks of the rods
// that moved, come from the owned rods alone only while the box is the reference's (its
// ghosts are then fixed images of them)
TEST(PairModel, TrimmedListUnderABoxThatDeforms)
{
  Lammps a, b;
  const std::string deform = "fix d all deform 1 x final 0 0.17 y final 0 0.17 z final 0 0.17 "
                             "remap x";
  Lammps c;
  rod_gas(a, "no", 250, 0.02, 0.2, 0.006, "600 -400 800", "3e19", deform);
  rod_gas(b, "yes", 250, 0.02, 0.2, 0.006, "600 -400 800", "3e19", deform);
  // the rods that moved one by one: the ghosts are checked with their own displacements
  rod_gas(c, "yes trim_outer 1", 250, 0.02, 0.2, 0.006, "600 -400 800", "3e19", deform);
  expect_same_trajectories(a, b, 250);
  expect_same_trajectories(a, c, 250);
  EXPECT_GT(trims(b, "trim_all_pairs") + trims(b, "trim_outer_pairs"), 10.0);
  EXPECT_GT(trims(c, "trim_moved"), 10.0);
  EXPECT_GT(trims(c, "trim_gap_skips"), 1000.0);
}

// A pair is left out of the trimmed list when a rod that moved checks it while the other rod
// stands away from it, and that other rod then swings back by almost the whole trim margin
// without leaving its own reference by more than half of it. Rod 1 approaches rod 2 at 1 m/s
// (re-checking its pairs every 200 steps); rod 2 steps 1.9 mm away and, just after one of those
// checks, 3.8 mm back (trim_skin 4 mm). Ten standing rods and an outer margin that takes in
// every listed pair make the outer list long, so that the rods that moved are re-checked one
// by one. The trimmed list must see the contact when the full
// list does: identical trajectories for each start.
TEST(PairModel, TrimmedListSeesARodThatSwingsBack)
{
  for (const double gap : {0.0185, 0.019, 0.0195}) {
    auto run = [&](Lammps &l, const char *trim) {
      std::vector<RodSpec> rods = {
          {1, 0.01, 0.1, 2600, {-(0.01 + gap), 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}},
          {1, 0.01, 0.1, 2600, {0, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 0}}};
      for (const auto &xz : std::vector<std::array<double, 2>>{{-0.04, 0.03}, {0.0, 0.03},
                                                               {0.04, 0.03}, {-0.04, -0.03},
                                                               {0.0, -0.03}, {0.04, -0.03},
                                                               {-0.08, 0.06}, {0.04, 0.06},
                                                               {-0.08, -0.06}, {0.04, -0.06}})
        rods.push_back({1, 0.01, 0.1, 2600, {xz[0], 0, xz[1]}, {0, 1, 0}, {0, 0, 0}, {0, 0, 0}});
      setup_rods(l, rods,
                 std::string("spherocyl/hooke neigh_trim ") + trim +
                     " trim_skin 0.004 trim_outer 1",
                 {"* * kn 2e5 en 0.8"}, -0.5, 0.5);
      // rod 2: out to +A over steps 1010-1100, back to -A over 1605-1665
      l.cmds({"neighbor 0.02 bin", "group a id 1", "group b id 2", "fix 1 a nve/fincham",
              "variable A equal 0.0019",
              "variable dx equal \"v_A*((step-1010)/90)*(step>=1010)*(step<1100) + "
              "v_A*(step>=1100)*(step<1605) + v_A*(1-2*(step-1605)/60)*(step>=1605)*(step<1665) "
              "- v_A*(step>=1665)\"",
              "variable vx equal \"v_A/(90*dt)*(step>=1010)*(step<1100) - "
              "2*v_A/(60*dt)*(step>=1605)*(step<1665)\"",
              "fix w b move variable v_dx NULL NULL v_vx NULL NULL", "timestep 1e-5",
              "compute cc all contacts/spherocyl", "thermo_style custom step c_cc[2]",
              "run 2500"});
    };
    Lammps a, b;
    run(a, "no");
    run(b, "yes");
    EXPECT_EQ(a.thermo("c_cc[2]"), 1.0) << gap;    // they collided
    const auto sa = snapshot(a), sb = snapshot(b);
    for (const auto &[tag, s] : sa)
      for (int k = 0; k < 3; k++) {
        EXPECT_EQ(s.x[k], sb.at(tag).x[k]) << "gap " << gap << " rod " << tag;
        EXPECT_EQ(s.v[k], sb.at(tag).v[k]) << "gap " << gap << " rod " << tag;
      }
    EXPECT_GT(trims(b, "trim_moved"), 5.0);
  }
}

// A near pair that the force loop leaves out by its gap is apart, and its contact history
// goes as the kernel's would: rod 2 presses into the standing rod 1 (steps 100-150), leaps
// 4 mm back in one step (step 200: it takes a new near reference 3.5 mm from rod 1, and the
// pair is left out by its gap) and straight back into contact (step 201). That is a second
// collision, and with friction a fresh spring: the same onsets and forces as the full list,
// with rod 2 alone (the common bound) and with eight standing rods and a wide outer margin
// (each rod's own bound). Rod 1 is heavy (it moves by microns) and free: its motion shows the
// forces.
TEST(PairModel, TrimmedListGapLeavesOutAPairThatJustParted)
{
  for (const bool many : {false, true}) {
    auto run = [&](Lammps &l, const char *trim) {
      std::vector<RodSpec> rods = {
          {1, 0.01, 0.1, 2.6e6, {0, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 0}},
          {1, 0.01, 0.1, 2600, {-0.011, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0}}};
      if (many)
        for (const double z : {-0.24, -0.12, 0.12, 0.24})
          for (const double x : {-0.3, 0.3})
            rods.push_back({1, 0.01, 0.1, 2600, {x, 0, z}, {0, 1, 0}, {0, 0, 0}, {0, 0, 0}});
      setup_rods(l, rods,
                 std::string("spherocyl/hooke neigh_trim ") + trim + " trim_skin 0.004" +
                     (many ? " trim_outer 1" : ""),
                 {"* * kn 2e5 en 0.8 kt 6e4 gammat 1 mu 0.4"}, -0.5, 0.5);
      l.cmds({"neighbor 0.02 bin", "group a id 1", "group b id 2", "fix 1 a nve/fincham",
              "variable zero equal 0",
              "variable dx equal \"0.0015*((step-100)/50)*(step>=100)*(step<150) + "
              "0.0015*(step>=150)*(step<200) - 0.0025*(step==200) + 0.0015*(step>200)\"",
              "variable vz equal \"0.2*(step>=100)\"",
              "fix w b move variable v_dx NULL NULL v_zero NULL v_vz", "timestep 1e-5",
              "compute cc all contacts/spherocyl", "thermo_style custom step c_cc[2]",
              "run 260"});
    };
    Lammps a, b;
    run(a, "no");
    run(b, "yes");
    EXPECT_EQ(a.thermo("c_cc[2]"), 2.0) << many;
    EXPECT_EQ(b.thermo("c_cc[2]"), 2.0) << many;
    EXPECT_GT(trims(b, "trim_gap_skips"), 0.0) << many;
    const auto sa = snapshot(a), sb = snapshot(b);
    for (const auto &[tag, s] : sa)
      for (int k = 0; k < 3; k++) {
        EXPECT_EQ(s.x[k], sb.at(tag).x[k]) << many << " rod " << tag;
        EXPECT_EQ(s.v[k], sb.at(tag).v[k]) << many << " rod " << tag;
        EXPECT_EQ(s.omega[k], sb.at(tag).omega[k]) << many << " rod " << tag;
      }
  }
}

// two rods pass through one slow collision (50 steps in contact): one onset, one pair in
// contact while they touch, none after
TEST(PairModel, ContactsComputeCountsOneCollisionOnce)
{
  Lammps l;
  setup_one_collision(l);
  l.cmd("thermo_style custom step c_cc[1] c_cc[2] c_cc[3] c_cc[5]");
  double max_contacts = 0.0;
  for (int n = 0; n < 60; n++) {
    l.cmd("run 20 post no");
    max_contacts = std::fmax(max_contacts, l.thermo("c_cc[1]"));
    if (l.thermo("c_cc[1]") > 0.0) EXPECT_GT(l.thermo("c_cc[3]"), 0.0);
  }
  EXPECT_EQ(max_contacts, 1.0);
  EXPECT_EQ(l.thermo("c_cc[1]"), 0.0);    // they separated
  EXPECT_EQ(l.thermo("c_cc[2]"), 1.0);
  EXPECT_EQ(l.thermo("c_cc[5]"), 1.0);    // 2 onsets / 2 rods
}

// LAMMPS schedules the contacts compute ahead (thermo, fix ave/time: addstep) and only
// Compute::matchstep() drops the steps that passed: the pair style calls it in every force
// call, so the schedule stays short however many steps are output
TEST(PairModel, ContactsComputeScheduleStaysShort)
{
  Lammps l;
  setup_one_collision(l);
  l.cmds({"thermo_style custom step c_cc[1]", "thermo 1",
          "fix av all ave/time 3 1 3 c_cc[1] c_cc[3]", "run 600 post no"});
  const auto *cc = l.lmp()->modify->get_compute_by_id("cc");
  ASSERT_NE(cc, nullptr);
  EXPECT_LE(cc->ntime, 3) << "scheduled steps kept after 600 steps of output";
  EXPECT_EQ(l.thermo("c_cc[2]"), 1.0);    // one collision, counted
}

// a compute invoked where the pair style's sums are not of this step (here by fix move's
// variable, evaluated in initial_integrate, before the step's force call) is an error that
// names the compute and the two steps, never the sums of another step
TEST(PairModel, ContactsComputeOffItsStepIsAnError)
{
  Lammps l;
  setup_one_collision(l);
  l.cmds({"group one id 1", "variable vz equal 1e-6*c_cc[1]"});
  l.cmd("fix mv one move variable NULL NULL NULL NULL NULL v_vz");
  const std::string err = l.error_of("run 5 post no");
  EXPECT_NE(err.find("Compute contacts/spherocyl cc invoked on step 1, but the pair style "
                     "summed the contacts last on step 0"),
            std::string::npos)
      << err;
}

// t_c = pi sqrt(m_r / kn) sqrt(1 + ln^2 e / pi^2): a warning above t_c / 10, an error above
// t_c / 2 that timestep_check no turns into the warning
TEST(PairModel, TimestepCheck)
{
  const double m = 2600.0 * (M_PI * 0.01 * 0.01 * 0.04 + 4.0 / 3.0 * M_PI * 1e-6);
  const double le = std::log(0.9);
  const double tc = M_PI * std::sqrt(0.5 * m / 2.8e6) * std::sqrt(1.0 + le * le / (M_PI * M_PI));
  auto run_with = [&](double dt, const std::string &style) {
    Lammps l;
    setup_rods(l,
               {{1, 0.02, 0.04, 2600, {-0.1, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0}},
                {1, 0.02, 0.04, 2600, {0.1, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0}}},
               style, {"* * kn 2.8e6 en 0.9"});
    char line[64];
    std::snprintf(line, sizeof(line), "timestep %.12g", dt);
    l.cmd(line);
    return l.error_of("run 0");
  };
  EXPECT_EQ(run_with(tc / 20.0, "spherocyl/hooke"), "");
  const std::string err = run_with(0.6 * tc, "spherocyl/hooke");
  EXPECT_NE(err.find("above t_c/2"), std::string::npos) << err;
  EXPECT_NE(err.find("0.6 collision times"), std::string::npos) << err;
  EXPECT_EQ(run_with(0.6 * tc, "spherocyl/hooke timestep_check no"), "");
}

TEST(PairModel, BadKeywords)
{
  Lammps l;
  l.cmds({"units si", "atom_style spherocyl", "region b block 0 1 0 1 0 1", "create_box 1 b"});
  EXPECT_NE(l.error_of("pair_style spherocyl/hooke parallel 95").find("must be in [0, 90)"),
            std::string::npos);
  EXPECT_NE(l.error_of("pair_style spherocyl/hooke trim_skin -1").find("must be >= 0"),
            std::string::npos);
  EXPECT_NE(
      l.error_of("pair_style spherocyl/hooke trim_outer -0.1").find("trim_outer -0.1 must be"),
      std::string::npos);
  EXPECT_NE(l.error_of("pair_style spherocyl/hooke neigh_trim maybe").find("maybe"),
            std::string::npos);
  Lammps m;
  m.cmds({"units si", "atom_style spherocyl", "region b block 0 1 0 1 0 1", "create_box 1 b"});
  EXPECT_NE(m.error_of("compute c all contacts/spherocyl").find("requires pair_style"),
            std::string::npos);
}
