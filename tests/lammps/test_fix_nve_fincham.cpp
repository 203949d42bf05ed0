// ctest-label: physics
// fix nve/fincham inside LAMMPS: free symmetric top against the exact solution (second order),
// constant torque about a principal axis (exact linear spin), spheres against fix nve/sphere,
// full-step omega between steps, timestep changes, reset_timestep, run start/stop, errors.
#include "lammps_fixture.h"

#include "free_top_reference.h"

#include "spherocyl_inertia.h"
#include "spherocyl_math.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace SpherocylTest;
using namespace SpherocylKernel;

namespace {

// Rod of the paper's xi = 3 shape (diameter 2 cm, cylinder 4 cm), density 2600, in SI units.
constexpr double DIAM = 0.02, LEN = 0.04, RHO = 2600.0;
const double Q0[4] = {0.8, 0.3, -0.4, 0.33};
const double WS0[3] = {10.0, -5.0, 20.0};    // space-frame omega at t = 0, rad/s

void one_rod(Lammps &l, double dt)
{
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array",
          "region b block -1 1 -1 1 -1 1", "create_box 1 b", "create_atoms 1 single 0 0 0",
          "spherocyl/set all diameter 0.02 length 0.04 density 2600 quat 0.8 0.3 -0.4 0.33",
          "set atom 1 omega 10 -5 20", "fix integ all nve/fincham",
          "timestep " + std::to_string(dt)});
}

// the exact free top of the rod below, from its space-frame omega WS0 at t = 0
FreeTop exact_top()
{
  double I[3], q0[4], R[3][3], wb[3];
  principal_inertia(RHO * volume(0.5 * DIAM, LEN), 0.5 * DIAM, LEN, I);
  for (int k = 0; k < 4; k++) q0[k] = Q0[k];
  quat_normalize(q0);
  quat_to_mat(q0, R);
  space_to_body(R, WS0, wb);
  return FreeTop(I[0], I[2], q0, wb);
}

double vec_error(const double *a, const double *b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

constexpr int HALF_DT = 3;    // column of the timestep in fincham_half

}    // namespace

TEST(FixNveFincham, RefusesOtherAtomStyles)
{
  Lammps l;
  l.cmds({"atom_style sphere", "region b block 0 1 0 1 0 1", "create_box 1 b"});
  const std::string err = l.error_of("fix 1 all nve/fincham");
  EXPECT_NE(err.find("Fix nve/fincham requires atom style spherocyl"), std::string::npos) << err;
  EXPECT_NE(err.find("sphere"), std::string::npos) << err;
}

TEST(FixNveFincham, RefusesArguments)
{
  Lammps l;
  l.cmds({"atom_style spherocyl", "region b block 0 1 0 1 0 1", "create_box 1 b"});
  EXPECT_NE(l.error_of("fix 1 all nve/fincham 1.0").find("takes no arguments"), std::string::npos);
}

// The rod axis precesses about L at |L| / I_perp; error falls 4x when dt halves.
TEST(FixNveFincham, FreeTopIsSecondOrder)
{
  const FreeTop top = exact_top();
  const double T = 1.0;
  double eq[3], ew[3];
  for (int r = 0; r < 3; r++) {
    const int n = 1000 << r;
    Lammps l;
    one_rod(l, T / n);
    l.cmd("run " + std::to_string(n));
    const int i = l.index_of(1);
    double qe[4], we[3];
    top.quat(T, qe);
    top.omega_space(T, we);
    eq[r] = rotation_error(l.atom()->quat[i], qe);
    ew[r] = vec_error(l.atom()->omega[i], we) / std::sqrt(dot3(we, we));
  }
  for (int r = 0; r < 2; r++) {
    std::printf("dt %g: orientation error %.3e, omega error %.3e; orders %.3f %.3f\n",
                T / (1000 << r), eq[r], ew[r], std::log2(eq[r] / eq[r + 1]),
                std::log2(ew[r] / ew[r + 1]));
    EXPECT_NEAR(std::log2(eq[r] / eq[r + 1]), 2.0, 0.1);
    EXPECT_NEAR(std::log2(ew[r] / ew[r + 1]), 2.0, 0.1);
  }
  EXPECT_LT(eq[0], 1e-3);
}

// Between steps atom->omega is the full-step value: R(q) w_body with w_body the atom style's
// fincham_full; the axial body spin fincham_full[2] stays constant (to roundoff: the state is
// kept in space between steps); E_rot and |L| stay put.
TEST(FixNveFincham, FullStepOmegaBetweenStepsAndConstantAxialSpin)
{
  Lammps l;
  one_rod(l, 1e-4);
  l.cmds({"compute erot all erotate/spherocyl", "thermo_style custom step c_erot", "run 0"});
  const int i = l.index_of(1);
  double **st = l.fincham_full();
  ASSERT_NE(st, nullptr);
  // run 0 makes no step: no state yet, omega as set
  EXPECT_EQ(l.fincham_half()[i][HALF_DT], 0.0);
  l.cmd("run 1");
  const double spin0 = st[i][2], e0 = l.compute_scalar("erot");
  double w[3];
  for (int chunk = 0; chunk < 5; chunk++) {
    l.cmd("run 777");
    quat_rotate(l.atom()->quat[i], st[i], w);    // what the continuation check compares
    for (int k = 0; k < 3; k++) EXPECT_EQ(w[k], l.atom()->omega[i][k]);
    EXPECT_NEAR(st[i][2], spin0, 1e-12 * std::fabs(spin0));
    EXPECT_NEAR(l.compute_scalar("erot") / e0, 1.0, 1e-7);
  }
}

// Constant torque along a principal axis, omega along it: linear spin, exact.
TEST(FixNveFincham, ConstantTorqueAboutPrincipalAxisIsExact)
{
  const double m = RHO * volume(0.5 * DIAM, LEN);
  double I[3];
  principal_inertia(m, 0.5 * DIAM, LEN, I);
  const double M = 1e-5, w0 = 3.0, dt = 1e-4;
  // rod axis along z (quat 1 0 0 0): torque about z is the spin axis, about x a tumbling axis
  for (int axis : {2, 0}) {
    Lammps l;
    register_test_torque(l);
    std::string t[3] = {"0", "0", "0"}, w[3] = {"0", "0", "0"};
    t[axis] = std::to_string(M);
    w[axis] = std::to_string(w0);
    l.cmds({"units si", "atom_style spherocyl", "atom_modify map array",
            "region b block -1 1 -1 1 -1 1", "create_box 1 b", "create_atoms 1 single 0 0 0",
            "spherocyl/set all diameter 0.02 length 0.04 density 2600 quat 1 0 0 0",
            "set atom 1 omega " + w[0] + " " + w[1] + " " + w[2],
            "fix integ all nve/fincham", "fix tq all test/torque const " + t[0] + " " + t[1] +
            " " + t[2], "timestep " + std::to_string(dt)});
    for (int chunk = 1; chunk <= 4; chunk++) {
      l.cmd("run 500");
      const double time = chunk * 500 * dt, expect = w0 + M / I[axis] * time;
      const int i = l.index_of(1);
      EXPECT_NEAR(l.atom()->omega[i][axis], expect, 1e-12 * expect) << "axis " << axis;
      for (int k = 0; k < 3; k++)
        if (k != axis) EXPECT_NEAR(l.atom()->omega[i][k], 0.0, 1e-12 * expect);
    }
  }
}

// Spheres (length 0): translation bit-identical to fix nve/sphere; omega unchanged without
// torque.
TEST(FixNveFincham, SpheresMatchNveSphere)
{
  auto build = [](Lammps &l, const std::string &style, const std::string &fix) {
    l.cmds({"units lj", "atom_style " + style, "atom_modify map array sort 0 0",
            "lattice sc 1.0", "region b block 0 4 0 4 0 4", "create_box 1 b",
            "create_atoms 1 box",
            style == "spherocyl" ? "spherocyl/set all diameter 1.0 mass 0.7"
                                 : "set group all diameter 1.0",
            style == "spherocyl" ? "spherocyl/set all quat/random 77" : "set group all mass 0.7",
            "velocity all create 1.0 4711 loop geom", "set group all omega 0.3 -0.2 0.5",
            "pair_style soft 1.0", "pair_coeff * * 30.0", "fix integ all " + fix,
            "timestep 0.005"});
    l.cmd("run 400");
  };
  Lammps a, b;
  build(a, "sphere", "nve/sphere");
  build(b, "spherocyl", "nve/fincham");
  auto sa = snapshot(a), sb = snapshot(b);
  ASSERT_EQ(sa.size(), 64u);
  double maxdx = 0.0;
  for (auto &[tag, s] : sa) {
    const auto &t = sb.at(tag);
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(s.x[k], t.x[k]) << tag;
      EXPECT_EQ(s.v[k], t.v[k]) << tag;
      EXPECT_NEAR(s.omega[k], t.omega[k], 1e-13) << tag;
      maxdx = std::fmax(maxdx, std::fabs(s.x[k] - (std::floor(s.x[k]))));
    }
  }
  EXPECT_GT(maxdx, 0.01);    // atoms moved
}

// After "timestep" the stored half-step state is converted: the run continues at second order
// (its error stays below that of a run with the larger step only), omega is unchanged at once.
TEST(FixNveFincham, TimestepChangeKeepsAccuracy)
{
  const FreeTop top = exact_top();
  const double T = 1.0, dt = 1e-3;
  double err_pure, err_mixed, err_fine;
  {
    Lammps l;
    one_rod(l, dt);
    l.cmd("run 1000");
    double qe[4];
    top.quat(T, qe);
    err_pure = rotation_error(l.atom()->quat[l.index_of(1)], qe);
  }
  {
    Lammps l;
    one_rod(l, dt);
    l.cmd("run 500");
    const int i = l.index_of(1);
    const double w[3] = {l.atom()->omega[i][0], l.atom()->omega[i][1], l.atom()->omega[i][2]};
    l.cmds({"timestep " + std::to_string(dt / 2), "run 0"});
    for (int k = 0; k < 3; k++) EXPECT_EQ(l.atom()->omega[i][k], w[k]);
    l.cmd("run 1000");
    double qe[4];
    top.quat(T, qe);
    err_mixed = rotation_error(l.atom()->quat[l.index_of(1)], qe);
  }
  {
    Lammps l;
    one_rod(l, dt / 2);
    l.cmd("run 2000");
    double qe[4];
    top.quat(T, qe);
    err_fine = rotation_error(l.atom()->quat[l.index_of(1)], qe);
  }
  std::printf("errors: dt %.3e, dt then dt/2 %.3e, dt/2 %.3e\n", err_pure, err_mixed, err_fine);
  EXPECT_LT(err_mixed, err_pure);
  EXPECT_GT(err_mixed, err_fine);
  // second order: the mixed run's error is about the average of the two
  EXPECT_NEAR(err_mixed / (0.5 * (err_pure + err_fine)), 1.0, 0.2);
}

// reset_timestep and run N start/stop leave the trajectory bit-identical.
TEST(FixNveFincham, ResetTimestepAndRunStartStopAreTransparent)
{
  Lammps a, b, c;
  register_test_torque(a);
  register_test_torque(b);
  register_test_torque(c);
  for (Lammps *l : {&a, &b, &c}) {
    one_rod(*l, 1e-4);
    l->cmd("fix tq all test/torque align 1e-4");
  }
  a.cmd("run 600");
  b.cmds({"run 300", "reset_timestep 0", "run 300"});
  c.cmds({"run 200 start 0 stop 600", "run 400 start 0 stop 600"});
  auto sa = snapshot(a), sb = snapshot(b), sc = snapshot(c);
  for (int k = 0; k < 3; k++) {
    EXPECT_EQ(sa[1].omega[k], sb[1].omega[k]);
    EXPECT_EQ(sa[1].omega[k], sc[1].omega[k]);
  }
  for (int k = 0; k < 4; k++) {
    EXPECT_EQ(sa[1].quat[k], sb[1].quat[k]);
    EXPECT_EQ(sa[1].quat[k], sc[1].quat[k]);
  }
}

// omega set by the user between runs is taken as the new full-step value: the stored state
// no longer matches omega, so the leap-frog starts again from it.
TEST(FixNveFincham, OmegaSetBetweenRunsIsUsed)
{
  Lammps l;
  one_rod(l, 1e-4);
  l.cmds({"run 100", "set atom 1 omega 1 2 3", "run 0"});
  const int i = l.index_of(1);
  EXPECT_EQ(l.atom()->omega[i][0], 1.0);
  EXPECT_EQ(l.atom()->omega[i][2], 3.0);
  EXPECT_EQ(l.fincham_half()[i][HALF_DT], 0.0);    // starts from omega at the next step
  l.cmd("run 1");
  // one free step of 1e-4 s changes |omega| by O(dt^2) only
  const double n = std::sqrt(dot3(l.atom()->omega[i], l.atom()->omega[i]));
  EXPECT_NEAR(n, std::sqrt(14.0), 1e-6);
}

// A continued run keeps the state exactly; a quaternion set between runs (omega untouched)
// restarts the leap-frog from omega, so the space-frame omega is kept, not the body frame's.
TEST(FixNveFincham, ContinuationRule)
{
  Lammps l;
  one_rod(l, 1e-4);
  l.cmd("run 100");
  const int i = l.index_of(1);
  const double wh = l.fincham_half()[i][0];
  l.cmd("run 0");
  EXPECT_EQ(l.fincham_half()[i][HALF_DT], 1e-4);    // continues
  EXPECT_EQ(l.fincham_half()[i][0], wh);
  const double w[3] = {l.atom()->omega[i][0], l.atom()->omega[i][1], l.atom()->omega[i][2]};
  l.cmds({"set atom 1 quat 0 0 1 90", "run 0"});
  EXPECT_EQ(l.fincham_half()[i][HALF_DT], 0.0);    // restarts from omega
  l.cmd("run 1");
  for (int k = 0; k < 3; k++) EXPECT_NEAR(l.atom()->omega[i][k], w[k], 1e-3 * std::fabs(w[2]));
}

// atoms created after the fix (and into rows freed by delete_atoms) start from their omega
TEST(FixNveFincham, AtomsCreatedLaterStartFromTheirOmega)
{
  Lammps l;
  one_rod(l, 1e-4);
  l.cmds({"create_atoms 1 single 0.5 0.5 0.5", "create_atoms 1 single -0.5 -0.5 -0.5",
          "group new id 2 3", "spherocyl/set new diameter 0.02 length 0.04 density 2600 quat 1 0 0 0",
          "set atom 2 omega 1 2 3", "set atom 3 omega -3 1 2", "run 100", "delete_atoms group new",
          "create_atoms 1 single 0.5 -0.5 0.5", "group new2 id 2",
          "spherocyl/set new2 diameter 0.02 length 0.04 density 2600 quat 1 0 0 0",
          "set atom 2 omega 2 -1 3", "run 0"});
  ASSERT_EQ(l.atom()->natoms, 2);
  const int i = l.index_of(2);
  ASSERT_GE(i, 0);
  EXPECT_EQ(l.fincham_half()[i][HALF_DT], 0.0);    // no state yet
  l.cmd("run 100");
  const double n = std::sqrt(dot3(l.atom()->omega[i], l.atom()->omega[i]));
  EXPECT_NEAR(n, std::sqrt(14.0), 1e-6);
  // axial spin of the free rod (quat 1 0 0 0: w_z), to the roundoff of the state kept in space
  EXPECT_NEAR(l.fincham_full()[i][2], 3.0, 3e-14);
}

// fix dt/reset changes dt during the run (here every 50 steps, from 1e-3 s down to ~5e-4 s as
// a constant force speeds the rod up): the free rotation stays second-order accurate, between
// the errors of runs at the largest and the smallest step.
TEST(FixNveFincham, FixDtResetDuringRun)
{
  const FreeTop top = exact_top();
  const double m = RHO * volume(0.5 * DIAM, LEN);
  Lammps l;
  one_rod(l, 1e-3);
  l.cmds({"velocity all set 1 0 0", "fix push all addforce " + std::to_string(m) + " 0 0",
          "fix dtr all dt/reset 50 NULL NULL 1e-3 units box", "thermo 50",
          "thermo_style custom step dt time", "run 1400"});
  const double t = l.thermo("time"), dt_end = l.thermo("dt");
  EXPECT_NEAR(dt_end, 1e-3 / (1.0 + t), 1e-4);
  double qe[4];
  top.quat(t, qe);
  const double err = rotation_error(l.atom()->quat[l.index_of(1)], qe);
  // the fixed-step errors at t = 1 s are 6.1e-4 (dt 1e-3) and 1.5e-4 (dt 5e-4): C dt^2 t
  const double c = 6.118e-4 / (1e-3 * 1e-3);
  std::printf("dt/reset: t = %.4f s, dt %.3e -> %.3e, error %.3e (fixed steps: %.3e .. %.3e)\n",
              t, 1e-3, dt_end, err, c * dt_end * dt_end * t, c * 1e-6 * t);
  EXPECT_LT(err, c * 1e-6 * t);
  EXPECT_GT(err, c * dt_end * dt_end * t);
}

// final_integrate does only the velocity kick on steps whose full-step omega nobody sees (no
// output, no end-of-step fix, not the last step): output every step, output at the ends only,
// and an end-of-step fix every step give the same state bit for bit, the leap-frog state too
TEST(FixNveFincham, OutputIntervalDoesNotChangeTheTrajectory)
{
  Lammps a, b, c;
  for (Lammps *l : {&a, &b, &c}) {
    register_test_torque(*l);
    one_rod(*l, 1e-4);
    l->cmd("fix tq all test/torque align 1e-4");
  }
  a.cmds({"thermo 1", "run 70"});
  b.cmds({"thermo 0", "run 70"});
  c.cmds({"thermo 0", "fix each all print 1 \"$(step)\" screen no", "run 70"});
  auto sa = snapshot(a), sb = snapshot(b), sc = snapshot(c);
  for (int k = 0; k < 3; k++) {
    EXPECT_EQ(sa[1].omega[k], sb[1].omega[k]);
    EXPECT_EQ(sa[1].omega[k], sc[1].omega[k]);
    EXPECT_EQ(a.fincham_full()[0][k], b.fincham_full()[0][k]);
    EXPECT_EQ(a.fincham_half()[0][k], b.fincham_half()[0][k]);
  }
  for (int k = 0; k < 4; k++) {
    EXPECT_EQ(sa[1].quat[k], sb[1].quat[k]);
    EXPECT_EQ(sa[1].quat[k], sc[1].quat[k]);
  }
}

namespace {

// Three rods under the aligning torque: rods 1 and 2 of one shape (group pair), rod 3 twice as
// long (group three), of type 1, or 2 if own_type
void three_rods(Lammps &l, bool own_type)
{
  register_test_torque(l);
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array",
          "region b block -1 1 -1 1 -1 1", "create_box 2 b", "create_atoms 1 single 0 0 0",
          "create_atoms 1 single 0.5 0 0", "create_atoms 1 single 0 0.5 0", "group pair id 1 2",
          "group two id 2", "group three id 3",
          "spherocyl/set all diameter 0.02 length 0.04 density 2600 quat 0.8 0.3 -0.4 0.33",
          "spherocyl/set three length 0.08 quat 0.1 0.9 0.2 -0.3", "set atom 1 omega 10 -5 20",
          "set atom 2 omega -4 12 3", "set atom 3 omega 7 2 -9", "fix integ all nve/fincham",
          "fix tq all test/torque align 1e-4", "timestep 1e-4"});
  if (own_type) l.cmd("set atom 3 type 2");
}

// the quaternions and angular velocities of the three rods are the same bits in a and b
void expect_same_rotation(Lammps &a, Lammps &b)
{
  const auto sa = snapshot(a), sb = snapshot(b);
  for (int id = 1; id <= 3; id++) {
    for (int k = 0; k < 3; k++) EXPECT_EQ(sa.at(id).omega[k], sb.at(id).omega[k]) << id;
    for (int k = 0; k < 4; k++) EXPECT_EQ(sa.at(id).quat[k], sb.at(id).quat[k]) << id;
  }
}

}    // namespace

// Where all atoms of each type have one mass, radius and length, the step takes the rotor
// inertia from a per-type table, else it computes it per atom: the same bits either way. The
// three rods as types (1, 1, 1) (per atom: type 1 has two shapes) and (1, 1, 2) (the table);
// between two runs rod 2 becomes longer, so that the second run of (1, 1, 2) must leave the
// table of the first.
TEST(FixNveFincham, TypeInertiaTableGivesTheSameBits)
{
  Lammps a, b;
  three_rods(a, false);
  three_rods(b, true);
  for (Lammps *l : {&a, &b})
    l->cmds({"run 60", "spherocyl/set two length 0.06 density 2600", "run 60"});
  expect_same_rotation(a, b);
  // the rods turned and their shapes differ (the comparison would hold for rods at rest too)
  const auto s = snapshot(a);
  EXPECT_GT(std::fabs(s.at(2).quat[0] - s.at(1).quat[0]), 1e-6);
  EXPECT_GT(std::fabs(s.at(2).quat[0] - 0.8 / std::sqrt(0.9989)), 1e-3);
}

// Rods of a type that has no atoms at the start arrive during the run (fix deposit, fix
// spherocyl/shape): the step takes in their type's inertia at the neighbor list build that
// follows each insertion (a stale per-type table would give them no or NaN inertia).
TEST(FixNveFincham, RodsOfANewTypeDepositedDuringARunTurn)
{
  Lammps l;
  register_test_torque(l);
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array",
          "region b block 0 1 0 1 0 1", "create_box 2 b", "create_atoms 1 single 0.5 0.5 0.5",
          "spherocyl/set all diameter 0.02 length 0.04 density 2600 quat 1 0 0 0",
          "fix dep all deposit 3 2 20 4711 region b near 0.2 attempt 100",
          "fix shape all spherocyl/shape type 2 diameter 0.02 length 0.08 density 2600 seed 7",
          "fix integ all nve/fincham", "fix tq all test/torque const 1e-5 0 0", "timestep 1e-4",
          "run 100"});
  ASSERT_EQ(l.atom()->natoms, 4);
  const double m2 = RHO * volume(0.01, 0.08);
  for (int i = 0; i < l.atom()->nlocal; i++) {
    const double *w = l.atom()->omega[i];
    for (int k = 0; k < 3; k++) ASSERT_TRUE(std::isfinite(w[k])) << l.atom()->tag[i];
    EXPECT_GT(std::sqrt(dot3(w, w)), 1e-3) << l.atom()->tag[i];
    if (l.atom()->type[i] == 2) EXPECT_NEAR(l.atom()->rmass[i], m2, 1e-12 * m2);
  }
}

// fix adapt changes radius and mass at any step: the step then takes the inertia per atom and
// step. Fix adapt changes the diameter of rods 1 and 2 at every step; types (1, 1, 2) (the
// table would hold at the setup) give the bits of (1, 1, 1) (per atom anyway).
TEST(FixNveFincham, FixAdaptShapesAreTakenEachStep)
{
  Lammps a, b;
  three_rods(a, true);
  three_rods(b, false);
  for (Lammps *l : {&a, &b})
    l->cmds({"variable d equal 0.02+2e-5*step", "fix ad pair adapt 1 atom diameter v_d",
             "run 60"});
  ASSERT_NEAR(a.atom()->radius[a.index_of(1)], 0.5 * (0.02 + 2e-5 * 60), 1e-12);
  expect_same_rotation(a, b);
}
