// ctest-label: physics
// Binary collisions of rods integrated with fix nve/fincham (translation and rotation):
// off-centre hits conserve linear and angular momentum (orbital plus spin), e_n = 1 keeps the
// kinetic energy, head-on hits give e_n, and `damping effective` gives the normal restitution
// e_n at the contact point for off-centre hits where the default reduced-mass damping does
// not. Skipped while fix nve/fincham is not compiled in.
#include "test_pair_helpers.h"

#include "atom.h"
#include "spherocyl_contact.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

using namespace SpherocylTest;
using namespace SpherocylKernel;

namespace {

constexpr double KN = 2.8e6;

std::string num(double v)
{
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

RodSpec R(double x, double y, double z, double ax, double ay, double az, double len)
{
  return RodSpec{1, 0.02, len, 2600.0, {x, y, z}, {ax, ay, az}, {0, 0, 0}, {0, 0, 0}};
}

bool have_fincham()
{
  Lammps l;
  const std::string err = l.error_of({"units si", "atom_style spherocyl",
                                      "region b block -1 1 -1 1 -1 1", "create_box 1 b",
                                      "fix 1 all nve/fincham"});
  return err.find("Unrecognized fix style") == std::string::npos;
}

// space-frame angular momentum I omega of atom i, and 1/2 omega . I omega
void spin(Lammps &l, int i, double L[3], double &erot)
{
  LAMMPS_NS::Atom *a = l.atom();
  double R[3][3], I[3], wb[3], Lb[3];
  quat_to_mat(a->quat[i], R);
  principal_inertia(a->rmass[i], a->radius[i], l.length()[i], I);
  space_to_body(R, a->omega[i], wb);
  for (int k = 0; k < 3; k++) Lb[k] = I[k] * wb[k];
  body_to_space(R, Lb, L);
  erot = 0.5 * dot3(a->omega[i], L);
}

struct Totals {
  double p[3], L[3], ke;
};

Totals totals(Lammps &l)
{
  Totals t{{0, 0, 0}, {0, 0, 0}, 0};
  LAMMPS_NS::Atom *a = l.atom();
  for (int i = 0; i < a->nlocal; i++) {
    double Ls[3], er, xp[3];
    spin(l, i, Ls, er);
    const double m = a->rmass[i];
    const double p[3] = {m * a->v[i][0], m * a->v[i][1], m * a->v[i][2]};
    cross3(a->x[i], p, xp);
    for (int k = 0; k < 3; k++) {
      t.p[k] += p[k];
      t.L[k] += xp[k] + Ls[k];
    }
    t.ke += 0.5 * m * dot3(a->v[i], a->v[i]) + er;
  }
  return t;
}

// normal relative velocity of atom 1 with respect to atom 2 at their closest points, with
// the normal from 2 to 1 (negative while approaching)
double normal_velocity(Lammps &l)
{
  LAMMPS_NS::Atom *a = l.atom();
  const int i = l.index_of(1), j = l.index_of(2);
  double ai[3], aj[3], pi[3], pj[3], dp[3];
  quat_to_axis(a->quat[i], ai);
  quat_to_axis(a->quat[j], aj);
  const double d2 = segment_closest_points(a->x[i], ai, 0.5 * l.length()[i], a->x[j], aj,
                                           0.5 * l.length()[j], pi, pj, dp);
  const double d = std::sqrt(d2);
  double n[3] = {dp[0] / d, dp[1] / d, dp[2] / d};
  ContactGeom g{};
  for (int k = 0; k < 3; k++) {
    g.n[k] = n[k];
    const double c = 0.5 * (pi[k] + pj[k]) + 0.5 * (a->radius[j] - a->radius[i]) * n[k];
    g.arm_i[k] = c - a->x[i][k];
    g.arm_j[k] = c - a->x[j][k];
  }
  double vr[3];
  contact_relative_velocity(g, a->v[i], a->omega[i], a->v[j], a->omega[j], vr);
  return dot3(vr, n);
}

struct Result {
  double e_contact;        // -v_n after / v_n before at the contact point
  double dp, dL;           // max relative change of momentum, angular momentum
  double ke_ratio;
  int contact_steps;
};

Result collide(const std::vector<RodSpec> &rods, const std::string &style, double en,
               double steps_per_tc)
{
  Lammps l;
  setup_rods(l, rods, style, {"* * kn 2.8e6 en " + num(en)});
  const double m1 = l.atom()->rmass[l.index_of(1)], m2 = l.atom()->rmass[l.index_of(2)];
  const double tc = collision_time(KN, m1 * m2 / (m1 + m2), en);
  l.cmds({"fix 1 all nve/fincham", "thermo_style custom step pe", "thermo 0",
          "timestep " + num(tc / steps_per_tc), "run 0"});
  const Totals t0 = totals(l);
  Result r{0, 0, 0, 0, 0};
  double vn_before = 0.0;
  const double pscale = std::sqrt(dot3(t0.p, t0.p)) + m1 * 0.1;
  const double Lscale = std::sqrt(dot3(t0.L, t0.L)) + m1 * 0.1 * 0.05;
  for (int s = 0; s < 40 * steps_per_tc; s++) {
    if (r.contact_steps == 0) vn_before = normal_velocity(l);
    l.cmd("run 1 pre no post no");
    const double pe = l.thermo("pe");
    if (pe > 0.0) r.contact_steps++;
    const Totals t = totals(l);
    for (int k = 0; k < 3; k++) {
      r.dp = std::fmax(r.dp, std::fabs(t.p[k] - t0.p[k]) / pscale);
      r.dL = std::fmax(r.dL, std::fabs(t.L[k] - t0.L[k]) / Lscale);
    }
    if (r.contact_steps > 0 && pe == 0.0) break;
  }
  r.e_contact = -normal_velocity(l) / vn_before;
  r.ke_ratio = totals(l).ke / t0.ke;
  if (std::getenv("PAIR_DEBUG"))
    std::fprintf(stderr, "collide '%s' en %g steps/tc %g: e_contact %.6f ke_ratio %.8f "
                 "dp %.2e dL %.2e contact steps %d\n", style.c_str(), en, steps_per_tc,
                 r.e_contact, r.ke_ratio, r.dp, r.dL, r.contact_steps);
  return r;
}

// rod 2 (along y) hits rod 1 (along x) off its centre; surfaces 2e-6 m apart at the start
std::vector<RodSpec> off_centre(double offset, double speed)
{
  RodSpec a = R(0, 0, 0, 1, 0, 0, 0.06);
  RodSpec b = R(offset, 0.005, 0.020002, 0, 1, 0, 0.03);
  b.v[2] = -speed;
  a.w[2] = 0.0;
  return {a, b};
}

// T-shaped: rod 2 upright, its cap falls onto rod 1 near rod 1's end
std::vector<RodSpec> t_shaped(double offset, double speed)
{
  RodSpec a = R(0, 0, 0, 1, 0, 0, 0.06);
  RodSpec b = R(offset, 0, 0.020002 + 0.015, 0, 0, 1, 0.03);
  b.v[2] = -speed;
  b.v[0] = 0.2 * speed;
  return {a, b};
}

}    // namespace

class PairCollisions : public ::testing::Test {
 protected:
  void SetUp() override
  {
    if (!have_fincham()) GTEST_SKIP() << "fix nve/fincham is not compiled in";
  }
};

TEST_F(PairCollisions, HeadOnRodsGiveRestitution)
{
  // broadside and end-to-end, central: no torque, e = e_n up to the dashpot-onset error
  std::vector<RodSpec> side = {R(-0.010001, 0, 0, 0, 1, 0, 0.04), R(0.010001, 0, 0, 0, 1, 0, 0.04)};
  side[0].v[0] = 0.5;
  side[1].v[0] = -0.5;
  const Result r = collide(side, "spherocyl/hooke", 0.88, 1000);
  EXPECT_NEAR(r.e_contact, 0.88, 2.0 * std::log(1 / 0.88) / 1000 + 1e-6);
  EXPECT_LT(r.dL, 1e-12);
}

TEST_F(PairCollisions, OffCentreConservesMomentumAndAngularMomentum)
{
  for (auto rods : {off_centre(0.022, 0.3), t_shaped(0.025, 0.3)}) {
    const Result r = collide(rods, "spherocyl/hooke", 0.9, 50);
    EXPECT_GT(r.contact_steps, 10);
    EXPECT_LT(r.dp, 1e-13);
    EXPECT_LT(r.dL, 1e-10);
    EXPECT_LT(r.ke_ratio, 0.99);    // it dissipated
  }
}

TEST_F(PairCollisions, ElasticOffCentreKeepsKineticEnergy)
{
  for (auto rods : {off_centre(0.022, 0.3), t_shaped(0.025, 0.3)}) {
    const Result coarse = collide(rods, "spherocyl/hooke", 1.0, 50);
    EXPECT_NEAR(coarse.ke_ratio, 1.0, 2e-3);
    const Result fine = collide(rods, "spherocyl/hooke", 1.0, 500);
    EXPECT_NEAR(fine.ke_ratio, 1.0, 2e-5);
    EXPECT_NEAR(fine.e_contact, 1.0, 1e-3);
  }
}

TEST_F(PairCollisions, DampingEffectiveGivesRestitutionOffCentre)
{
  for (auto rods : {off_centre(0.022, 0.05), t_shaped(0.025, 0.05)}) {
    const Result eff = collide(rods, "spherocyl/hooke damping effective", 0.88, 500);
    EXPECT_NEAR(eff.e_contact, 0.88, 1e-3);
    // the paper's reduced-mass damping over-damps off-centre hits
    const Result red = collide(rods, "spherocyl/hooke", 0.88, 500);
    EXPECT_LT(red.e_contact, 0.88 - 0.01);
  }
}
