// ctest-label: physics
// fix wall/spherocyl zcylinder and region walls: a gas of rods stays inside a z cylinder, a
// cylinder region and a sphere region (no surface point further out than the elastic estimate
// from the kinetic energy); a block region gives the trajectories of six plane walls; the
// overlap with a spherical obstacle (region side out) between the axis samples is found to
// the refinement bound; a turning z cylinder drags a rod along its surface.
#include "test_pair_helpers.h"

#include "atom.h"
#include "spherocyl_contact.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"

#include <cmath>
#include <iostream>
#include <sstream>

using namespace SpherocylTest;
using namespace SpherocylKernel;

namespace {

constexpr double KN = 1.0e5, RHO = 2600.0;

std::string num(double v)
{
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

double gas_rod_mass()
{
  return RHO * volume(0.003, 0.012);
}

// 50 rods (d 0.006, l 0.012) moving at random, created (whole) in the region `fill` (default
// |x|, |y| < 0.026, 0.012 < z < 0.068) of a box [-0.05, 0.05]^2 x [0, 0.08]; pair
// spherocyl/hooke, no gravity, e_n = 0.95; per-atom variables of the rod ends
// e1 = x + l/2 a, e2 = x - l/2 a
const char FILL_BLOCK[] = "region fill block -0.026 0.026 -0.026 0.026 0.012 0.068";
const char FILL_CYL[] = "region fill cylinder z 0 0 0.0395 0.0005 0.0795";
void rod_gas(Lammps &l, double speed, const std::string &fill = FILL_BLOCK)
{
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
          "boundary f f f", "region box block -0.05 0.05 -0.05 0.05 0 0.08", "create_box 1 box",
          fill,
          "spherocyl/create 50 type 1 region fill seed 99 diameter 0.006 length 0.012 density 2600",
          "pair_style spherocyl/hooke", "pair_coeff * * kn 1e5 en 0.95", "neighbor 0.002 bin",
          "fix integ all nve/fincham"});
  // kinetic energy 3/2 kB T per rod: the temperature of this speed
  const double m = gas_rod_mass();
  l.cmd("velocity all create " + num(m * speed * speed / (3.0 * 1.380649e-23)) +
        " 4711 dist gaussian mom yes rot no");
  l.cmds({"compute q all property/atom quatw quati quatj quatk length",
          "variable ax atom 2*(c_q[2]*c_q[4]+c_q[1]*c_q[3])",
          "variable ay atom 2*(c_q[3]*c_q[4]-c_q[1]*c_q[2])",
          "variable az atom c_q[1]^2-c_q[2]^2-c_q[3]^2+c_q[4]^2",
          "variable e1x atom x+0.5*c_q[5]*v_ax", "variable e1y atom y+0.5*c_q[5]*v_ay",
          "variable e1z atom z+0.5*c_q[5]*v_az", "variable e2x atom x-0.5*c_q[5]*v_ax",
          "variable e2y atom y-0.5*c_q[5]*v_ay", "variable e2z atom z-0.5*c_q[5]*v_az"});
}

// larger / smaller of two variable formulas
std::string vmax(const std::string &a, const std::string &b)
{
  return "ternary((" + a + ")>(" + b + ")," + a + "," + b + ")";
}
std::string vmin(const std::string &a, const std::string &b)
{
  return "ternary((" + a + ")<(" + b + ")," + a + "," + b + ")";
}

double total_ke(Lammps &l)
{
  double e = 0.0;
  auto *at = l.atom();
  for (int i = 0; i < at->nlocal; i++) e += 0.5 * at->rmass[i] * dot3(at->v[i], at->v[i]);
  return e;
}

struct Containment {
  double outmost;     // largest excursion of a rod surface point beyond the walls
  double bound;       // sqrt(2 E_kin / k_n), E_kin the total at the start
  double contacts;    // rod-wall contacts summed over the steps
};

// the gas against the fixes `walls` (IDs w0, w1, ...), with `outward` a per-atom formula of
// how far a rod's outermost surface point is beyond the walls, tracked every other step
Containment contain(const std::string &fill, const std::vector<std::string> &pre,
                    const std::vector<std::string> &walls, const std::string &outward)
{
  constexpr int STEPS = 10000, EVERY = 2;
  Lammps l;
  rod_gas(l, 1.0, fill);
  l.cmds(pre);
  std::string nc = "0";
  for (std::size_t k = 0; k < walls.size(); k++) {
    l.cmd("fix w" + std::to_string(k) + " all " + walls[k]);
    nc += "+f_w" + std::to_string(k) + "[4]";
  }
  l.cmds({"variable out atom " + outward, "compute outmax all reduce max v_out",
          "fix track all vector " + std::to_string(EVERY) + " c_outmax",
          "variable nc equal " + nc,
          "fix ncsum all ave/time 1 " + std::to_string(STEPS) + " " + std::to_string(STEPS) +
              " v_nc",
          "timestep " + num(collision_time(KN, 0.5 * gas_rod_mass(), 0.95) / 50),
          "run 0 post no"});
  Containment c{};
  c.bound = std::sqrt(2.0 * total_ke(l) / KN);
  l.cmd("run " + std::to_string(STEPS) + " post no");
  c.outmost = l.thermo("max(f_track)");
  c.contacts = l.thermo("f_ncsum") * STEPS;
  EXPECT_EQ(l.atom()->natoms, 50);
  return c;
}

}    // namespace

TEST(FixWallSpherocylRegion, ZCylinderAndRegionsKeepRodsInside)
{
  const std::string rho = vmax("sqrt(v_e1x^2+v_e1y^2)", "sqrt(v_e2x^2+v_e2y^2)");
  const std::string zout = vmax("-" + vmin("v_e1z", "v_e2z"), vmax("v_e1z", "v_e2z") + "-0.08");
  const std::string rs = vmax("sqrt(v_e1x^2+v_e1y^2+(v_e1z-0.04)^2)",
                              "sqrt(v_e2x^2+v_e2y^2+(v_e2z-0.04)^2)");
  struct Case {
    const char *name;
    std::string fill;
    std::vector<std::string> pre, walls;
    std::string outward;
  };
  const std::vector<Case> cases = {
      {"zcylinder 0.04 + zplane 0 0.08",
       FILL_CYL,
       {},
       {"wall/spherocyl kn 1e5 en 0.95 zcylinder 0.04",
        "wall/spherocyl kn 1e5 en 0.95 zplane 0 0.08"},
       vmax(rho + "-0.04", zout) + "+radius"},
      {"region cylinder R 0.04, 0 < z < 0.08",
       FILL_CYL,
       {"region can cylinder z 0 0 0.04 0 0.08"},
       {"wall/spherocyl kn 1e5 en 0.95 region can"},
       vmax(rho + "-0.04", zout) + "+radius"},
      {"region sphere R 0.04", "region fill sphere 0 0 0.04 0.037",
       {"region ball sphere 0 0 0.04 0.04"},
       {"wall/spherocyl kn 1e5 en 0.95 region ball"}, rs + "+radius-0.04"},
  };
  for (const auto &c : cases) {
    const Containment res = contain(c.fill, c.pre, c.walls, c.outward);
    EXPECT_LT(res.outmost, res.bound) << c.name;
    EXPECT_GT(res.contacts, 100.0) << c.name;    // the rods did hit the walls
    std::cout << "  " << c.name << ": outermost surface point " << res.outmost
              << " m beyond the wall (elastic bound " << res.bound << " m), " << res.contacts
              << " rod-wall contacts over the steps\n";
  }
}

TEST(FixWallSpherocylRegion, BlockRegionGivesThePlanesTrajectories)
{
  // the faces of a block are planes: the region wall's end samples are the planes' exact
  // closest points, with friction (one spring per face) and gravity
  const std::string coeffs = "kn 1e5 en 0.8 kt 3e4 mu 0.4 ";
  double contacts[2] = {0.0, 0.0};
  auto run = [&](bool region) {
    Lammps l;
    rod_gas(l, 0.3);
    l.cmd("fix grav all gravity 9.81 vector 0 0 -1");
    if (region) {
      l.cmds({"region walls block -0.03 0.03 -0.03 0.03 0 0.08",
              "fix w all wall/spherocyl " + coeffs + "region walls"});
    } else {
      l.cmds({"fix wx all wall/spherocyl " + coeffs + "xplane -0.03 0.03",
              "fix wy all wall/spherocyl " + coeffs + "yplane -0.03 0.03",
              "fix wz all wall/spherocyl " + coeffs + "zplane 0 0.08"});
    }
    l.cmds({"variable nc equal " + std::string(region ? "f_w[4]" : "f_wx[4]+f_wy[4]+f_wz[4]"),
            "fix ncsum all ave/time 1 20000 20000 v_nc",
            "timestep " + num(collision_time(KN, 0.5 * gas_rod_mass(), 0.8) / 50), "run 20000"});
    contacts[region] = l.thermo("f_ncsum") * 20000;
    return snapshot(l);
  };
  const auto planes = run(false), block = run(true);
  EXPECT_GT(contacts[0], 1000.0);
  EXPECT_EQ(contacts[0], contacts[1]);
  double dx = 0.0, dv = 0.0, vel = 0.0;
  for (const auto &p : planes) {
    const auto &b = block.at(p.first);
    for (int k = 0; k < 3; k++) {
      dx = std::max(dx, std::fabs(p.second.x[k] - b.x[k]));
      dv = std::max(dv, std::fabs(p.second.v[k] - b.v[k]));
      vel = std::max(vel, std::fabs(p.second.v[k]));
    }
  }
  EXPECT_LT(dx / 0.06, 1e-9);
  EXPECT_LT(dv / vel, 1e-7);
  std::cout << "  block region vs six planes after 20000 steps (" << contacts[0]
            << " rod-wall contacts over the steps): max |dx| " << dx << " m, |dv| " << dv
            << " m/s (of " << vel << ")\n";
}

TEST(FixWallSpherocylRegion, SphereObstacleOverlapBetweenSamplesIsFound)
{
  // a horizontal rod (l = 0.04, r = 0.004) over a sphere obstacle of radius 0.02 (region side
  // out); its axis point nearest the centre, s = -0.007, lies between the samples (spacing
  // 0.004; with samples 1 only the ends are sampled). Overlap 1e-4 from the exact geometry.
  const double R = 0.02, r = 0.004, delta = 1.0e-4, shift = 0.007;
  const double z = R + r - delta;
  for (const std::string samples : {"", " samples 1", " samples 3"}) {
    RodSpec rod{1, 2 * r, 0.04, RHO, {shift, 0.0, z}, {1, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    Lammps l;
    setup_rods(l, {rod}, "none", {}, -0.1, 0.1);
    l.cmds({"region ball sphere 0 0 0 0.02 side out",
            "fix w all wall/spherocyl kn 1e5 en 0.9 region ball" + samples,
            "fix_modify w energy yes", "run 0"});
    const double e = l.thermo("f_w");
    const double d_found = std::sqrt(2.0 * e / KN);
    EXPECT_NEAR(d_found, delta, 1e-6 * delta) << samples;
    auto *at = l.atom();
    // the force along the normal through the centre (up), the torque from its lever arm: the
    // contact point is within the refinement bracket 1e-5 r of the closest point, which tilts
    // the normal by at most 1e-5 r / R
    const double tilt = 1e-5 * r / R, F = KN * delta;
    EXPECT_NEAR(at->f[0][2], F, 1e-9 * F);
    EXPECT_NEAR(at->f[0][0], 0.0, tilt * F);
    EXPECT_NEAR(at->torque[0][1], shift * F, 1e-5 * r * F + tilt * r * F);
    std::cout << "  sphere obstacle" << (samples.empty() ? " (default samples)" : samples)
              << ": overlap found " << d_found << " (exact " << delta << "), normal tilted by "
              << std::fabs(at->f[0][0]) / F << " rad (bound " << tilt << ")\n";
  }
}

TEST(FixWallSpherocylRegion, TurningCylinderDragsAlongItsSurface)
{
  // a rod touching the inside of a z cylinder at +x: shear y 0.1 turns the wall with surface
  // velocity vshear (y, -x) / rho = (0, -0.1): the tangential damping pulls the rod along -y
  const double r = 0.004, R = 0.05, delta = 1e-4;
  RodSpec rod{1, 2 * r, 0.016, RHO, {R - r + delta, 0.0, 0.0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0}};
  Lammps l;
  setup_rods(l, {rod}, "none", {}, -0.1, 0.1);
  l.cmds({"fix w all wall/spherocyl kn 1e5 en 0.9 kt 1e4 gammat 2 mu 1 zcylinder 0.05 shear y "
          "0.1",
          "run 0"});
  auto *at = l.atom();
  EXPECT_NEAR(at->f[0][0], -KN * delta, 1e-9);
  EXPECT_NEAR(at->f[0][1], -2.0 * 0.1, 1e-12);    // -gammat (v - v_wall)
  EXPECT_NEAR(l.thermo("f_w[2]"), 2.0 * 0.1, 1e-12);    // on the wall: the opposite
}
