// ctest-label: physics
// fix wall/spherocyl with fix nve/fincham: rods dropped at random orientations never sink
// deeper than the elastic estimate sqrt(2 E_kin / k_n); restitution e_n end-on and broadside
// (and at the contact point off centre with damping effective); a rod let go at 45 degrees
// settles flat; Coulomb friction stops a rod sliding along its axis at mu g and makes a rod
// sliding broadside roll; a sheared floor drags a rod, a wiggling floor carries it; elastic
// impacts keep kinetic + wall spring energy (fix_modify energy); the measured numbers are
// printed.
#include "test_pair_helpers.h"

#include "atom.h"
#include "fix.h"
#include "modify.h"
#include "spherocyl_contact.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"

#include <cmath>
#include <iostream>
#include <random>
#include <sstream>

using namespace SpherocylTest;
using namespace SpherocylKernel;

namespace {

constexpr double D = 0.008, L = 0.016, RHO = 2600.0, G = 9.81, KN = 1.0e4;
constexpr double R0 = 0.5 * D;

double rod_mass()
{
  return RHO * volume(R0, L);
}

std::string num(double v)
{
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// one rod of d = 0.008, l = 0.016 in a box [-0.2, 0.2]^3 without pair interactions
void one_rod(Lammps &l, const double x[3], const double a[3], const double v[3],
             const double w[3])
{
  RodSpec r{1, D, L, RHO, {x[0], x[1], x[2]}, {a[0], a[1], a[2]}, {v[0], v[1], v[2]},
            {w[0], w[1], w[2]}};
  setup_rods(l, {r}, "none", {}, -0.2, 0.2);
  l.cmd("fix integ all nve/fincham");
}

struct Rod {
  double x[3], v[3], w[3], a[3];
};

Rod rod(Lammps &l, int tag = 1)
{
  const int i = l.index_of(tag);
  auto *at = l.atom();
  Rod r{};
  for (int k = 0; k < 3; k++) {
    r.x[k] = at->x[i][k];
    r.v[k] = at->v[i][k];
    r.w[k] = at->omega[i][k];
  }
  quat_to_axis(at->quat[i], r.a);
  return r;
}

// lowest point of the rod surface (floor at z = 0: minus the penetration)
double lowest(const Rod &r)
{
  return r.x[2] - 0.5 * L * std::fabs(r.a[2]) - R0;
}

// translational + rotational kinetic energy of rod 1
double kinetic(Lammps &l)
{
  const Rod r = rod(l);
  const int i = l.index_of(1);
  double Rm[3][3], I[3], wb[3];
  quat_to_mat(l.atom()->quat[i], Rm);
  principal_inertia(rod_mass(), R0, L, I);
  space_to_body(Rm, r.w, wb);
  double e = 0.5 * rod_mass() * dot3(r.v, r.v);
  for (int k = 0; k < 3; k++) e += 0.5 * I[k] * wb[k] * wb[k];
  return e;
}

double contacts(Lammps &l)
{
  return l.thermo("f_w[4]");
}

// tilt: axis (cos th, 0, sin th)
void tilted(double th, double a[3])
{
  a[0] = std::cos(th);
  a[1] = 0.0;
  a[2] = std::sin(th);
}

}    // namespace

TEST(FixWallSpherocyl, DropAtRandomOrientationsSinksNoDeeperThanTheElasticEstimate)
{
  // no gravity: the rod reaches the floor with the kinetic energy it starts with, so no
  // overlap can exceed sqrt(2 E_kin / k_n) (v sqrt(m / k_n) without spin); dissipation and
  // friction only lower it
  std::mt19937_64 rng(2025);
  std::normal_distribution<double> g(0.0, 1.0);
  const double m = rod_mass(), v0 = 0.5;
  const double tc = collision_time(KN, m, 1.0);
  double worst = 0.0, lowest_ratio = 1e9;
  for (int trial = 0; trial < 12; trial++) {
    double a[3] = {g(rng), g(rng), g(rng)};
    const double na = std::sqrt(dot3(a, a));
    for (double &ak : a) ak /= na;
    const bool spin = trial % 2 == 1;
    const double w[3] = {spin ? 20.0 * g(rng) : 0.0, spin ? 20.0 * g(rng) : 0.0,
                         spin ? 20.0 * g(rng) : 0.0};
    const double x[3] = {0.0, 0.0, 0.5 * L * std::fabs(a[2]) + R0 + 1e-4};
    const double v[3] = {0.1 * g(rng), 0.1 * g(rng), -v0};
    Lammps l;
    one_rod(l, x, a, v, w);
    const std::string fric = trial % 3 == 0 ? " kt 3e3 mu 0.5" : "";
    l.cmds({"fix w all wall/spherocyl kn 1e4 en 0.7" + fric + " zplane 0 NULL",
            "compute q all property/atom quatw quati quatj quatk length",
            "variable az atom c_q[1]^2-c_q[2]^2-c_q[3]^2+c_q[4]^2",
            "variable low atom z-0.5*c_q[5]*abs(v_az)-radius",
            "compute lowest all reduce min v_low", "fix track all vector 1 c_lowest",
            "timestep " + num(tc / 100), "run 0 post no"});
    const double ekin = kinetic(l);
    l.cmd("run 2000 post no");
    const double deepest = -l.thermo("min(f_track)");
    const double bound = std::sqrt(2.0 * ekin / KN);
    const double ratio = deepest / bound;
    worst = std::max(worst, ratio);
    lowest_ratio = std::min(lowest_ratio, ratio);
    EXPECT_GT(deepest, 0.0) << "trial " << trial << ": the rod never touched the floor";
    EXPECT_LE(ratio, 1.0 + 0.01) << "trial " << trial;    // 1 %: time-step error at t_c/100
  }
  std::cout << "  12 drops: deepest overlap / sqrt(2 E_kin / k_n) between " << lowest_ratio
            << " and " << worst << " (bound v sqrt(m / k_n) = "
            << v0 * std::sqrt(rod_mass() / KN) << " m without spin)\n";
}

TEST(FixWallSpherocyl, RestitutionEndOnAndBroadside)
{
  const double m = rod_mass(), v0 = 0.5;
  for (double en : {0.5, 0.88}) {
    const double tc = collision_time(KN, m, en);
    const double steps = 200.0;
    const double tol = 2.0 * std::log(1.0 / en) / steps;    // dashpot-onset error
    for (const std::string damping : {"reduced", "effective"}) {
      for (int flat = 0; flat < 2; flat++) {
        const double a[3] = {flat ? 1.0 : 0.0, 0.0, flat ? 0.0 : 1.0};
        const double x[3] = {0.0, 0.0, (flat ? 0.0 : 0.5 * L) + R0 + 1e-5};
        const double v[3] = {0.0, 0.0, -v0}, w[3] = {0.0, 0.0, 0.0};
        Lammps l;
        one_rod(l, x, a, v, w);
        l.cmds({"fix w all wall/spherocyl kn 1e4 en " + num(en) + " zplane 0 NULL damping " +
                    damping,
                "timestep " + num(tc / steps), "run " + std::to_string(3 * (int) steps)});
        const Rod r = rod(l);
        const double e = r.v[2] / v0;
        EXPECT_NEAR(e, en, tol) << (flat ? "broadside" : "end-on") << " damping " << damping;
        EXPECT_EQ(contacts(l), 0.0);
        // central hits: no torque, no spin
        EXPECT_EQ(dot3(r.w, r.w), 0.0);
        std::cout << "  e_n " << en << (flat ? " broadside" : " end-on   ") << " damping "
                  << damping << ": restitution " << e << " (tolerance " << tol << ")\n";
      }
    }
  }
}

namespace {

// a rod at 30 degrees lands on its lower end at speed v0: -v_n after / v_n before of the
// contact point (the cap's bottom below the lower end)
double end_hit_restitution(double v0, bool effective)
{
  const double m = rod_mass(), en = 0.88, th = M_PI / 6.0;
  double a[3];
  tilted(th, a);
  const double x[3] = {0.0, 0.0, 0.5 * L * std::sin(th) + R0 + 1e-6};
  const double v[3] = {0.0, 0.0, -v0}, w[3] = {0.0, 0.0, 0.0};
  Lammps l;
  one_rod(l, x, a, v, w);
  const double tc = collision_time(KN, m, en);
  l.cmds({"fix w all wall/spherocyl kn 1e4 en 0.88 zplane 0 NULL damping " +
              std::string(effective ? "effective" : "reduced"),
          "timestep " + num(tc / 1000), "run 0 post no"});
  bool touched = false;
  for (int s = 0; s < 20000; s++) {
    l.cmd("run 1 pre no post no");
    if (contacts(l) > 0) touched = true;
    else if (touched) break;
  }
  EXPECT_TRUE(touched);
  const Rod r = rod(l);
  const double arm[3] = {-0.5 * L * r.a[0], -0.5 * L * r.a[1], -0.5 * L * r.a[2] - R0};
  double wxa[3];
  cross3(r.w, arm, wxa);
  return (r.v[2] + wxa[2]) / v0;
}

}    // namespace

TEST(FixWallSpherocyl, OffCentreHitDampingEffectiveGivesRestitutionAtTheContact)
{
  // damping effective: e_n at the contact point, up to the turn of the lever arm during the
  // contact, which adds about 0.04 (v / (m/s)) here: at v -> 0 (linear extrapolation from
  // 0.05 and 0.025 m/s) e_n itself. The rod mass alone over-damps the softer contact.
  const double e1 = end_hit_restitution(0.05, true), e2 = end_hit_restitution(0.025, true);
  const double e0 = 2.0 * e2 - e1;
  const double red = end_hit_restitution(0.025, false);
  EXPECT_NEAR(e2, 0.88, 2e-3);
  EXPECT_NEAR(e0, 0.88, 5e-4);
  EXPECT_LT(red, 0.88 - 0.03);
  std::cout << "  30 degree end hit, e_n 0.88: contact-point restitution " << e1 << " (0.05 m/s), "
            << e2 << " (0.025 m/s), " << e0 << " (v -> 0) with damping effective; " << red
            << " (0.025 m/s) with damping reduced\n";
}

TEST(FixWallSpherocyl, RodLetGoAt45DegreesSettlesFlat)
{
  const double m = rod_mass();
  double a[3];
  tilted(0.25 * M_PI, a);
  const double x[3] = {0.0, 0.0, 0.5 * L * std::sin(0.25 * M_PI) + R0};
  const double v[3] = {0.0, 0.0, 0.0}, w[3] = {0.0, 0.0, 0.0};
  Lammps l;
  one_rod(l, x, a, v, w);
  l.cmds({"fix grav all gravity 9.81 vector 0 0 -1",
          "fix w all wall/spherocyl kn 1e4 en 0.5 zplane 0 NULL", "timestep 3e-5", "run 20000"});
  const Rod r = rod(l);
  const double delta = m * G / KN;    // static overlap under the weight
  EXPECT_LT(std::fabs(r.a[2]), 1e-5);
  EXPECT_NEAR(R0 - r.x[2], delta, 0.05 * delta);
  EXPECT_NEAR(-l.thermo("f_w[3]"), m * G, 0.1 * m * G);
  EXPECT_LT(kinetic(l), 1e-4 * m * G * R0);
  std::cout << "  let go at 45 deg: after 0.6 s |a_z| = " << std::fabs(r.a[2])
            << ", overlap " << R0 - r.x[2] << " m (m g / k_n = " << delta << ")\n";
}

TEST(FixWallSpherocyl, FrictionStopsARodSlidingAlongItsAxisAtMuG)
{
  // friction at mu m g: v(t) falls at mu g, the rod stops after v0^2 / (2 mu g) and then stays
  // (the undamped tangential spring, gammat = 0, may still ring by mu m g / k_t)
  const double m = rod_mass(), mu = 0.4, v0 = 0.3, kt = 3e3;
  const double a[3] = {1.0, 0.0, 0.0}, x[3] = {0.0, 0.0, R0 - m * G / KN};
  const double v[3] = {v0, 0.0, 0.0}, w[3] = {0.0, 0.0, 0.0};
  Lammps l;
  one_rod(l, x, a, v, w);
  const double dt = 2e-5;
  l.cmds({"fix grav all gravity 9.81 vector 0 0 -1",
          "fix w all wall/spherocyl kn 1e4 en 0.5 kt 3e3 mu 0.4 zplane 0 NULL",
          "timestep " + num(dt), "run 0 post no"});
  // least-squares slope of v_x(t) while it slides
  std::vector<double> ts, vs;
  for (int k = 1; k <= 500; k++) {
    l.cmd("run 10 pre no post no");
    const double vx = rod(l).v[0];
    if (vx > 0.05 * v0 && vx < 0.95 * v0) {
      ts.push_back(k * 10 * dt);
      vs.push_back(vx);
    }
  }
  ASSERT_GT(ts.size(), 20u);
  double st = 0, sv = 0, stt = 0, stv = 0;
  const double n = ts.size();
  for (std::size_t k = 0; k < ts.size(); k++) {
    st += ts[k];
    sv += vs[k];
    stt += ts[k] * ts[k];
    stv += ts[k] * vs[k];
  }
  const double decel = -(n * stv - st * sv) / (n * stt - st * st);
  EXPECT_NEAR(decel / (mu * G), 1.0, 0.02);
  const double stop = v0 * v0 / (2.0 * mu * G), ring = 2.0 * mu * m * G / kt;
  const double x1 = rod(l).x[0];
  EXPECT_NEAR(x1, stop, 0.02 * stop);
  l.cmd("run 5000 pre no post no");    // 0.1 s more
  EXPECT_NEAR(rod(l).x[0], x1, ring);
  std::cout << "  sliding along the axis: deceleration " << decel << " m/s^2 = "
            << decel / (mu * G) << " mu g; stopped after " << x1 << " m (v0^2 / 2 mu g = "
            << stop << "), then moved " << rod(l).x[0] - x1 << " m in 0.1 s\n";
}

TEST(FixWallSpherocyl, FrictionMakesARodSlidingBroadsideRoll)
{
  // sliding perpendicular to its axis, friction at the contact below the centre spins the rod
  // about its axis until it rolls: v = v0 / (1 + I_par / (m r^2)) (rigid-body result)
  const double m = rod_mass(), v0 = 0.3;
  const double a[3] = {1.0, 0.0, 0.0}, x[3] = {0.0, 0.0, R0 - m * G / KN};
  const double v[3] = {0.0, v0, 0.0}, w[3] = {0.0, 0.0, 0.0};
  Lammps l;
  one_rod(l, x, a, v, w);
  l.cmds({"fix grav all gravity 9.81 vector 0 0 -1",
          "fix w all wall/spherocyl kn 1e4 en 0.5 kt 3e3 mu 0.4 zplane 0 NULL",
          "timestep 2e-5", "run 10000"});
  double I[3];
  principal_inertia(m, R0, L, I);
  const double expect = v0 / (1.0 + I[2] / (m * R0 * R0));
  const Rod r = rod(l);
  EXPECT_NEAR(r.v[1] / expect, 1.0, 0.01);
  EXPECT_NEAR(-r.w[0] * R0 / r.v[1], 1.0, 0.01);    // rolling: v = -w_x r
  EXPECT_LT(std::fabs(r.a[2]), 1e-6);
  std::cout << "  sliding broadside: rolls at " << r.v[1] << " m/s (rigid body "
            << expect << "), w r / v = " << -r.w[0] * R0 / r.v[1] << "\n";
}

TEST(FixWallSpherocyl, ShearedFloorDragsARestingRod)
{
  const double m = rod_mass(), vs = 0.2;
  const double a[3] = {1.0, 0.0, 0.0}, x[3] = {0.0, 0.0, R0 - m * G / KN};
  const double v[3] = {0.0, 0.0, 0.0}, w[3] = {0.0, 0.0, 0.0};
  Lammps l;
  one_rod(l, x, a, v, w);
  l.cmds({"fix grav all gravity 9.81 vector 0 0 -1",
          "fix w all wall/spherocyl kn 1e4 en 0.5 kt 3e3 gammat 1 mu 0.4 zplane 0 NULL shear x 0.2",
          "timestep 2e-5", "run 0 post no"});
  const double t_slip = vs / (0.4 * G);    // accelerates at mu g up to the floor speed
  l.cmd("run " + std::to_string((int) (0.5 * t_slip / 2e-5)) + " pre no post no");
  EXPECT_NEAR(rod(l).v[0], 0.5 * vs, 0.03 * vs);
  l.cmd("run " + std::to_string((int) (2.0 * t_slip / 2e-5)) + " pre no post no");
  EXPECT_NEAR(rod(l).v[0], vs, 1e-3 * vs);
  EXPECT_LT(std::fabs(rod(l).v[1]), 1e-12);
}

TEST(FixWallSpherocyl, WigglingFloorCarriesARestingRod)
{
  // A w^2 = 0.4 g: the rod stays on the floor and follows lo + A (1 - cos w t)
  const double m = rod_mass(), A = 0.001, T = 0.1;
  const double a[3] = {1.0, 0.0, 0.0}, x[3] = {0.0, 0.0, R0 - m * G / KN};
  const double v[3] = {0.0, 0.0, 0.0}, w[3] = {0.0, 0.0, 0.0};
  Lammps l;
  one_rod(l, x, a, v, w);
  const double dt = 2e-5;
  l.cmds({"fix grav all gravity 9.81 vector 0 0 -1",
          "fix w all wall/spherocyl kn 1e4 en 0.5 zplane 0 NULL wiggle z 0.001 0.1",
          "timestep " + num(dt), "run 0 post no"});
  double worst = 0.0;
  const double om = 2.0 * M_PI / T;
  for (int k = 1; k <= 100; k++) {
    l.cmd("run 50 pre no post no");
    const double t = k * 50 * dt;
    const double floor_z = A * (1.0 - std::cos(om * t));
    // overlap from the weight and the floor's acceleration A w^2 cos(w t)
    const double delta = m * (G + A * om * om * std::cos(om * t)) / KN;
    worst = std::max(worst, std::fabs(rod(l).x[2] - (floor_z + R0 - delta)));
  }
  EXPECT_LT(worst, 0.1 * A);
  std::cout << "  wiggling floor (A = 1 mm): the rod follows it to " << worst << " m\n";
}

TEST(FixWallSpherocyl, ElasticImpactKeepsKineticPlusWallSpringEnergy)
{
  // e_n = 1, a tilted spinning rod hits the floor and a side wall; fix_modify energy adds the
  // spring energy to pe, so ke + erot + pe stays constant through the contacts
  const double m = rod_mass();
  double a[3];
  tilted(0.6, a);
  const double x[3] = {0.0, 0.0, 0.5 * L * std::sin(0.6) + R0 + 1e-4};
  const double v[3] = {0.3, 0.0, -0.4}, w[3] = {5.0, -30.0, 10.0};
  Lammps l;
  one_rod(l, x, a, v, w);
  const double tc = collision_time(KN, m, 1.0);
  l.cmds({"fix w all wall/spherocyl kn 1e4 en 1 zplane 0 NULL", "fix_modify w energy yes",
          "fix s all wall/spherocyl kn 1e4 en 1 xplane NULL 0.012", "fix_modify s energy yes",
          "timestep " + num(tc / 200), "run 0 post no"});
  const double e0 = kinetic(l) + l.thermo("pe");
  double worst = 0.0, pe_max = 0.0;
  for (int k = 0; k < 600; k++) {
    l.cmd("run 5 pre no post no");
    const double pe = l.thermo("pe");
    EXPECT_NEAR(pe, l.thermo("f_w") + l.thermo("f_s"), 1e-15 * e0);
    pe_max = std::max(pe_max, pe);
    worst = std::max(worst, std::fabs(kinetic(l) + pe - e0) / e0);
  }
  EXPECT_GT(pe_max, 0.05 * e0);    // the springs took up a good part of the energy
  EXPECT_LT(worst, 1e-3);
  std::cout << "  elastic impacts: largest energy error " << worst << " of E (springs held up to "
            << pe_max / e0 << " of it)\n";
}
