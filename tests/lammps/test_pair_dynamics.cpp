// ctest-label: physics
// pair spherocyl/hooke in motion with core fix nve (translation only; these contacts exert no
// torque): restitution of central collisions of spheres and rods, energy conservation for
// e_n = 1, and a sphere sliding on a rod with friction (Coulomb slip, then stick).
#include "test_pair_helpers.h"

#include "atom.h"
#include "spherocyl_contact.h"

#include <cmath>
#include <sstream>
#include <cstdio>
#include <cstdlib>

using namespace SpherocylTest;

namespace {

constexpr double KN = 2.8e6;
constexpr double RHO = 2600.0;
constexpr double G = 0.010001;    // centre (or cap centre) offset: surfaces 2e-6 apart

std::string num(double v)
{
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

RodSpec R(double x, double y, double z, double ax, double ay, double az, double len, double vx)
{
  return RodSpec{1, 0.02, len, RHO, {x, y, z}, {ax, ay, az}, {vx, 0, 0}, {0, 0, 0}};
}

struct Collision {
  double e;            // measured restitution
  double ke_ratio;     // KE after / KE before
  double max_drift;    // max |KE + PE - E0| / E0 during the run
  int steps_in_contact;
};

// two bodies approaching along x, integrated with fix nve at dt = t_c / steps_per_tc
Collision collide(const RodSpec &a, const RodSpec &b, double en, double steps_per_tc,
                  const std::string &style = "spherocyl/hooke")
{
  Lammps l;
  setup_rods(l, {a, b}, style, {"* * kn 2.8e6 en " + num(en)});
  const int i0 = l.index_of(1), j0 = l.index_of(2);
  const double m1 = l.atom()->rmass[i0], m2 = l.atom()->rmass[j0];
  const double mr = m1 * m2 / (m1 + m2);
  const double tc = SpherocylKernel::collision_time(KN, mr, en);
  l.cmds({"fix 1 all nve", "thermo_style custom step ke pe", "thermo 0",
          "timestep " + num(tc / steps_per_tc), "run 0"});
  const double vrel0 = l.atom()->v[i0][0] - l.atom()->v[j0][0];
  const double ke0 = l.thermo("ke"), e0 = ke0 + l.thermo("pe");
  Collision c{0, 0, 0, 0};
  const int chunk = steps_per_tc >= 100 ? static_cast<int>(steps_per_tc / 100) : 1;
  const std::string run = "run " + std::to_string(chunk) + " pre no post no";
  for (int s = 0; s < 4 * steps_per_tc / chunk; s++) {
    l.cmd(run);
    const double pe = l.thermo("pe");
    c.max_drift = std::fmax(c.max_drift, std::fabs(l.thermo("ke") + pe - e0) / e0);
    if (pe > 0) c.steps_in_contact += chunk;
    if (c.steps_in_contact > 0 && pe == 0.0) break;
  }
  const int i = l.index_of(1), j = l.index_of(2);
  c.e = -(l.atom()->v[i][0] - l.atom()->v[j][0]) / vrel0;
  c.ke_ratio = l.thermo("ke") / ke0;
  if (std::getenv("PAIR_DEBUG")) fprintf(stderr, "collide en %g steps %g: e %.8f ke %.8f drift %.3g contact %d\n", en, steps_per_tc, c.e, c.ke_ratio, c.max_drift, c.steps_in_contact);
  return c;
}

}    // namespace

// The dashpot force -gamma v_n switches on at first touch, so a discrete step misplaces an
// impulse of order gamma v dt at entry and at exit: |e - e_n| <= 2 ln(1/e_n) dt / t_c.
// The measured e converges to e_n as dt -> 0.
double restitution_bound(double en, double steps_per_tc)
{
  return 2.0 * std::log(1.0 / en) / steps_per_tc + 1e-6;
}

TEST(PairDynamics, HeadOnSpheresRestitution)
{
  for (double en : {0.88, 0.9, 0.96}) {
    for (double steps : {50.0, 1000.0, 20000.0}) {
      const Collision c = collide(R(-G, 0, 0, 0, 0, 1, 0.0, 0.5),
                                  R(G, 0, 0, 0, 0, 1, 0.0, -0.5), en, steps);
      EXPECT_NEAR(c.e, en, restitution_bound(en, steps)) << en << " " << steps;
      EXPECT_NEAR(c.steps_in_contact, steps, steps / 25 + 1);
    }
  }
}

TEST(PairDynamics, BroadsideRodsRestitution)
{
  // parallel rods along y moving along x: a line contact, central
  for (double steps : {50.0, 20000.0}) {
    const Collision c = collide(R(-G, 0, 0, 0, 1, 0, 0.04, 0.5),
                                R(G, 0.005, 0, 0, 1, 0, 0.04, -0.3), 0.88, steps);
    EXPECT_NEAR(c.e, 0.88, restitution_bound(0.88, steps)) << steps;
  }
}

TEST(PairDynamics, EndToEndRodsRestitution)
{
  // collinear rods of different lengths (different masses), caps meeting on the axis
  for (double steps : {50.0, 20000.0}) {
    const Collision c = collide(R(-0.02 - G, 0, 0, 1, 0, 0, 0.04, 0.4),
                                R(0.01 + G, 0, 0, 1, 0, 0, 0.02, -0.6), 0.9, steps);
    EXPECT_NEAR(c.e, 0.9, restitution_bound(0.9, steps)) << steps;
  }
}

// limit_damping clips the attraction at the end of the contact: e rises above e_n
// (0.8829 for e_n = 0.88, the known value for a clipped linear spring-dashpot)
TEST(PairDynamics, LimitDampingRaisesRestitution)
{
  const Collision c = collide(R(-G, 0, 0, 0, 0, 1, 0.0, 0.5), R(G, 0, 0, 0, 0, 1, 0.0, -0.5),
                              0.88, 5000, "spherocyl/hooke limit_damping");
  EXPECT_NEAR(c.e, 0.8829, 2e-4);
}

TEST(PairDynamics, ElasticCollisionConservesEnergy)
{
  const Collision c = collide(R(-G, 0, 0, 0, 1, 0, 0.04, 0.5),
                              R(G, 0.01, 0, 0, 1, 0, 0.04, -0.5), 1.0, 50);
  EXPECT_GT(c.steps_in_contact, 40);
  EXPECT_NEAR(c.e, 1.0, 2e-3);
  EXPECT_NEAR(c.ke_ratio, 1.0, 4e-3);
  EXPECT_LT(c.max_drift, 1e-2);    // velocity Verlet, dt = t_c / 50
  const Collision f = collide(R(-G, 0, 0, 0, 1, 0, 0.04, 0.5),
                              R(G, 0.01, 0, 0, 1, 0, 0.04, -0.5), 1.0, 1000);
  EXPECT_NEAR(f.ke_ratio, 1.0, 1e-5);
  EXPECT_LT(f.max_drift, 3e-5);
}

// A sphere pressed onto a resting rod by a constant load F_n and sliding along it:
// while it slips |F_t| = mu F_n and it decelerates at mu F_n / m; then it sticks.
TEST(PairDynamics, FrictionSlipThenStick)
{
  const double fn = 5.0, mu = 0.5, v0 = 0.5;
  const double z0 = 0.02 - fn / KN;    // equilibrium overlap under the load
  RodSpec rod = R(0, 0, 0, 1, 0, 0, 0.2, 0.0);
  RodSpec sph = R(0.01, 0, z0, 0, 0, 1, 0.0, v0);
  Lammps l;
  setup_rods(l, {rod, sph}, "spherocyl/hooke",
             {"* * kn 2.8e6 en 0.5 kt 8e5 gammat 50 mu 0.5"}, -0.2, 0.2);
  l.cmds({"group ball id 2", "fix 1 ball nve", "fix 2 ball addforce 0 0 " + std::to_string(-fn),
          "compute pl all pair/local p4 p5", "compute fn all reduce max c_pl[1] inputs local",
          "compute ft all reduce max c_pl[2] inputs local", "thermo_style custom step ke pe c_fn c_ft",
          "timestep 1e-6", "run 0"});
  const double m = l.atom()->rmass[l.index_of(2)];
  const double a = mu * fn / m;
  // slipping: velocity falls linearly, the friction force is at the Coulomb limit
  l.cmd("run 1000");
  const double v1 = l.atom()->v[l.index_of(2)][0];
  EXPECT_NEAR(v1, v0 - a * 1000e-6, 0.01 * a * 1000e-6);
  EXPECT_NEAR(l.thermo("c_fn"), fn, 0.02 * fn);
  // the force of the last step: f_z = F_n - load, f_x = -mu F_n exactly
  const double *f = l.atom()->f[l.index_of(2)];
  EXPECT_NEAR(f[0], -mu * (f[2] + fn), 1e-12 * fn);
  EXPECT_NEAR(f[1], 0.0, 1e-12 * fn);
  // single() (compute pair/local) re-evaluates with the end-of-step velocities; its
  // dashpot part differs by gammat * a * dt / 2
  EXPECT_NEAR(l.thermo("c_ft"), mu * l.thermo("c_fn"), 50.0 * a * 1e-6);
  // energy never grows: kinetic + contact + load potential (F_n z)
  auto energy = [&]() { return l.thermo("ke") + l.thermo("pe") + fn * l.atom()->x[l.index_of(2)][2]; };
  double prev = energy();
  for (int s = 0; s < 30; s++) {
    l.cmd("run 100 pre no post no");
    const double e = energy();
    EXPECT_LE(e, prev + 1e-9 * prev) << s;
    prev = e;
  }
  // stopped (stick): the spring holds below the limit, the sphere stays put
  const double x_stop = l.atom()->x[l.index_of(2)][0];
  l.cmd("run 2000");
  EXPECT_NEAR(l.atom()->v[l.index_of(2)][0], 0.0, 1e-4);
  EXPECT_NEAR(l.atom()->x[l.index_of(2)][0], x_stop, 1e-6);
  EXPECT_LT(l.thermo("c_ft"), 0.9 * mu * l.thermo("c_fn"));
  // sliding distance v0^2 / (2 a)
  EXPECT_NEAR(x_stop - 0.01, v0 * v0 / (2 * a), 0.02 * v0 * v0 / (2 * a));
}
