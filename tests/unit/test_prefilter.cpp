// The exact pre-filter of the per-contact kernel (spherocyl_contact_model.h): none of its
// lower bounds of the segment distance ever rejects a pair in contact, also for pairs placed
// a relative 1e-9 inside the contact distance, spherocyl_contact takes exactly the pairs
// that contact_geometry takes, and spherocyl_touch (the search of the /kk pair style) takes
// the same pairs with the same geometry.
#include "spherocyl_contact_model.h"

#include "random_unit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace SpherocylKernel;
using SpherocylTest::random_unit;

namespace {

struct Rod {
  double x[3], a[3], h, r;
};

// rod j in the accessor interface of spherocyl_contact
struct TestRod {
  const Rod *p;
  double x(int k) const { return p->x[k]; }
  double half_length() const { return p->h; }
  double radius() const { return p->r; }
  void axis(double a[3]) const
  {
    for (int k = 0; k < 3; k++) a[k] = p->a[k];
  }
  double v(int) const { return 0.0; }
  double omega(int) const { return 0.0; }
  double mass() const { return 1.0; }
};

// distance of the axis segments and its direction (from j to i)
double segment_distance(const Rod &i, const Rod &j, double dp[3])
{
  double pi[3], pj[3];
  return std::sqrt(segment_closest_points(i.x, i.a, i.h, j.x, j.a, j.h, pi, pj, dp));
}

// random rods of half lengths up to 3 (some spheres), radii 0.2 - 1, centres within reach
Rod random_rod(std::mt19937_64 &rng, double box)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Rod r{};
  for (int k = 0; k < 3; k++) r.x[k] = box * (2.0 * u(rng) - 1.0);
  random_unit(rng, r.a);
  r.h = u(rng) < 0.1 ? 0.0 : 3.0 * u(rng);
  r.r = 0.2 + 0.8 * u(rng);
  return r;
}

struct Verdicts {
  bool spheres, centre, slabs;
};

Verdicts prefilter(const Rod &i, const Rod &j)
{
  const double dx[3] = {i.x[0] - j.x[0], i.x[1] - j.x[1], i.x[2] - j.x[2]};
  const double R = i.r + j.r;
  return {bounding_spheres_apart(dx, i.h + i.r, j.h + j.r),
          centre_far_from_segment(dx, i.a, i.h, j.h, R),
          segments_apart(dx, i.a, i.h, j.a, j.h, R)};
}

bool kernel_takes(const Rod &i, const Rod &j)
{
  const ContactCoeffs c = contact_coeffs(1.0e3, 0.9, 0.0, 0.0, 0.0);
  const ContactSettings s{0, 0, 1, 1.0e-3, 0.0};
  ContactResult out;
  return spherocyl_contact(load_rod(TestRod{&i}), TestRod{&j}, c, s, 1.0, nullptr, out);
}

}    // namespace

// Random pairs, most of them near contact: a bound that rejects implies the segments are at
// least R apart; the kernel's verdict is contact_geometry's.
TEST(Prefilter, NoBoundRejectsAPairInContact)
{
  std::mt19937_64 rng(20161);
  int rejected_by_centre = 0, in_contact = 0;
  for (int n = 0; n < 200000; n++) {
    const Rod i = random_rod(rng, 0.0), j = random_rod(rng, 6.0);
    const double R = i.r + j.r;
    double dp[3];
    const double d = segment_distance(i, j, dp);
    const Verdicts v = prefilter(i, j);
    if (v.spheres) EXPECT_GE(d, R) << n;
    if (v.centre) EXPECT_GE(d, R) << n;
    if (v.slabs) EXPECT_GE(d, R) << n;
    if (!v.spheres && v.centre) rejected_by_centre++;
    ContactGeom g;
    const bool geo = contact_geometry(i.x, i.a, i.h, i.r, j.x, j.a, j.h, j.r, g);
    EXPECT_EQ(kernel_takes(i, j), geo) << n;
    in_contact += geo;
  }
  // the bounds do work: many pairs in reach of the bounding spheres are rejected early
  EXPECT_GT(rejected_by_centre, 10000);
  EXPECT_GT(in_contact, 2000);
}

// Pairs moved along their common normal to a relative 1e-9 inside (and outside) the contact
// distance: inside, no bound rejects and the kernel takes the pair; outside, it does not.
TEST(Prefilter, PairsAtTheContactDistance)
{
  std::mt19937_64 rng(7);
  int tested = 0;
  for (int n = 0; n < 50000; n++) {
    const Rod i = random_rod(rng, 0.0);
    Rod j = random_rod(rng, 4.0);
    double dp[3];
    const double d = segment_distance(i, j, dp);
    if (!(d > 1e-3)) continue;
    const double R = i.r + j.r;
    for (const double target : {R * (1.0 - 1e-9), R * (1.0 + 1e-9)}) {
      Rod jt = j;
      // move j along the direction of the closest points: the distance becomes target if the
      // closest points stay where they are; check it
      for (int k = 0; k < 3; k++) jt.x[k] = j.x[k] + dp[k] / d * (d - target);
      double dq[3];
      const double dt = segment_distance(i, jt, dq);
      if (std::fabs(dt - target) > 1e-12 * R) continue;
      const Verdicts v = prefilter(i, jt);
      const bool inside = target < R;
      if (inside) {
        EXPECT_FALSE(v.spheres || v.centre || v.slabs) << n;
        EXPECT_TRUE(kernel_takes(i, jt)) << n;
      } else {
        EXPECT_FALSE(kernel_takes(i, jt)) << n;
      }
      tested++;
    }
  }
  EXPECT_GT(tested, 50000);
}

// spherocyl_touch, the geometry half of spherocyl_contact that the /kk pair style's search
// runs over all listed pairs: the same verdict and the same geometry, bit for bit, with rod j
// as it is and behind an extent bound (the largest extent of its type, here 1.5 times its
// own); an excluded pair (factor 0) never touches.
TEST(Prefilter, TouchIsTheKernelsGeometry)
{
  std::mt19937_64 rng(2016);
  const ContactCoeffs c = contact_coeffs(1.0e3, 0.9, 0.0, 0.0, 0.0);
  const ContactSettings s{0, 0, 1, 1.0e-3, 0.0};
  int in_contact = 0;
  for (int n = 0; n < 100000; n++) {
    const Rod i = random_rod(rng, 0.0), j = random_rod(rng, 6.0);
    const ContactRod gi = load_rod(TestRod{&i});
    ContactResult out;
    const bool kernel = spherocyl_contact(gi, TestRod{&j}, c, s, 1.0, nullptr, out);
    const ExtentBoundedRod<TestRod> bounded{TestRod{&j}, 1.5 * (j.h + j.r)};
    ContactGeom g, gb, g0;
    double aj[3], hj, radj;
    const bool touch = spherocyl_touch(gi, TestRod{&j}, s, 1.0, g, aj, hj, radj);
    EXPECT_EQ(touch, kernel) << n;
    EXPECT_EQ(spherocyl_touch(gi, bounded, s, 1.0, gb, aj, hj, radj), kernel) << n;
    EXPECT_FALSE(spherocyl_touch(gi, TestRod{&j}, s, 0.0, g0, aj, hj, radj)) << n;
    if (touch && kernel) {
      EXPECT_EQ(g.delta, out.g.delta) << n;
      EXPECT_EQ(gb.delta, out.g.delta) << n;
      for (int k = 0; k < 3; k++) {
        EXPECT_EQ(g.n[k], out.g.n[k]) << n;
        EXPECT_EQ(g.c[k], out.g.c[k]) << n;
      }
      EXPECT_EQ(hj, j.h);
      EXPECT_EQ(radj, j.r);
      in_contact++;
    }
  }
  EXPECT_GT(in_contact, 1000);
}
