// Closest points of two axis segments (spherocyl_segment.h) against brute-force sampling and
// hand-worked special cases.
#include "spherocyl_segment.h"

#include "random_unit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace SpherocylKernel;
using SpherocylTest::random_unit;

namespace {

struct Seg {
  double x[3], a[3], h;
};

void point(const Seg &g, double s, double p[3])
{
  for (int k = 0; k < 3; k++) p[k] = g.x[k] + s * g.a[k];
}

double dist(const double p[3], const double q[3])
{
  const double d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
  return std::sqrt(dot3(d, d));
}

double kernel_distance(const Seg &i, const Seg &j, double *s_out = nullptr,
                       double *t_out = nullptr)
{
  double s, t;
  segment_closest_params(i.x, i.a, i.h, j.x, j.a, j.h, s, t);
  if (s_out) *s_out = s;
  if (t_out) *t_out = t;
  double p[3], q[3];
  point(i, s, p);
  point(j, t, q);
  return dist(p, q);
}

// Minimum over an n x n grid of parameter pairs.
double grid_distance(const Seg &i, const Seg &j, int n)
{
  double best = 1e300;
  for (int a = 0; a < n; a++) {
    const double s = (n == 1) ? 0.0 : -i.h + 2.0 * i.h * a / (n - 1);
    double p[3];
    point(i, s, p);
    for (int b = 0; b < n; b++) {
      const double t = (n == 1) ? 0.0 : -j.h + 2.0 * j.h * b / (n - 1);
      double q[3];
      point(j, t, q);
      best = std::fmin(best, dist(p, q));
    }
  }
  return best;
}

Seg make(double x, double y, double z, double ax, double ay, double az, double h)
{
  const double n = std::sqrt(ax * ax + ay * ay + az * az);
  Seg g{{x, y, z}, {ax / n, ay / n, az / n}, h};
  return g;
}

// Pair m of a random sequence: i centred at the origin, j within the unit cube, random axes and
// half lengths up to 1; every 10th pair j is a sphere, every 7th nearly parallel to i (angles
// down to 10^(-2 - decades)), every 11th parallel or anti-parallel.
void random_pair(std::mt19937_64 &rng, int m, double decades, Seg &i, Seg &j)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0), uh(0.0, 1.0);
  for (int k = 0; k < 3; k++) {
    i.x[k] = 0.0;
    j.x[k] = u(rng);
  }
  random_unit(rng, i.a);
  random_unit(rng, j.a);
  i.h = uh(rng);
  j.h = uh(rng);
  if (m % 10 == 3) j.h = 0.0;
  if (m % 7 == 2) {
    double p[3];
    random_unit(rng, p);
    const double eps = std::pow(10.0, -2.0 - decades * uh(rng));
    for (int k = 0; k < 3; k++) j.a[k] = i.a[k] + eps * p[k];
    const double nn = std::sqrt(dot3(j.a, j.a));
    for (int k = 0; k < 3; k++) j.a[k] /= nn;
  }
  if (m % 11 == 5)
    for (int k = 0; k < 3; k++) j.a[k] = (m % 2 ? 1.0 : -1.0) * i.a[k];
}

}    // namespace

// Thousands of random pairs: the kernel is never farther than any sample, and the densest
// sampling is within its spacing of the kernel.
TEST(Segment, RandomPairsAgainstBruteForce)
{
  std::mt19937_64 rng(12345);
  const int npairs = 3000, n = 201;
  int nonzero_length_pairs = 0;
  for (int m = 0; m < npairs; m++) {
    Seg i{}, j{};
    random_pair(rng, m, 8.0, i, j);
    if (i.h > 0 && j.h > 0) nonzero_length_pairs++;

    double s, t;
    const double dk = kernel_distance(i, j, &s, &t);
    // within the parallel threshold the kernel takes the middle of the overlap on purpose;
    // that costs at most sin(angle) times the overlap length
    double c[3];
    cross3(i.a, j.a, c);
    const double sin2 = dot3(c, c);
    const double tol = 1e-12 + (sin2 < PARALLEL_SIN2 ? std::sqrt(sin2) * 2.0 * (i.h + j.h) : 0.0);
    ASSERT_LE(std::fabs(s), i.h + 1e-15);
    ASSERT_LE(std::fabs(t), j.h + 1e-15);

    const double dg = grid_distance(i, j, n);
    // no sample is closer than the kernel's answer
    ASSERT_LE(dk, dg + tol) << "pair " << m;
    // sampling error: each parameter is within half a grid step of the optimum
    const double step = (i.h + j.h) / (n - 1);
    ASSERT_LE(dg - dk, step + 1e-12) << "pair " << m;

    // semi-brute force: fine samples of s, each with its exact closest t on j
    double best = 1e300;
    const int ns = 20001;
    for (int a = 0; a < ns; a++) {
      const double ss = -i.h + 2.0 * i.h * a / (ns - 1);
      double p[3];
      point(i, ss, p);
      double w[3] = {p[0] - j.x[0], p[1] - j.x[1], p[2] - j.x[2]};
      const double tt = clamp_abs(dot3(w, j.a), j.h);
      double q[3];
      point(j, tt, q);
      best = std::fmin(best, dist(p, q));
    }
    ASSERT_LE(dk, best + tol) << "pair " << m;
    ASSERT_LE(best - dk, 2.0 * i.h / (ns - 1) + 1e-12) << "pair " << m;
  }
  EXPECT_GT(nonzero_length_pairs, npairs / 2);
}

TEST(Segment, CrossingAxes)
{
  const Seg i = make(0, 0, 0, 1, 0, 0, 1.0);
  const Seg j = make(0.3, 0, 0, 0, 1, 0, 0.5);
  double s, t;
  EXPECT_NEAR(kernel_distance(i, j, &s, &t), 0.0, 1e-15);
  EXPECT_NEAR(s, 0.3, 1e-15);
  EXPECT_NEAR(t, 0.0, 1e-15);
}

TEST(Segment, SkewInterior)
{
  // lines x-axis and (0.2 + t, 0.5, ...) rotated: closest points are the interior crossing
  const Seg i = make(0, 0, 0, 1, 0, 0, 1.0);
  const Seg j = make(0.25, -0.1, 0.4, 0, 1, 1, 2.0);
  double s, t;
  const double d = kernel_distance(i, j, &s, &t);
  // analytic: line j passes (0.25, -0.1 + u, 0.4 + u)/; distance to x axis minimised at
  // u = -(y0 + z0)/2 = -0.15 -> (y, z) = (-0.25, 0.25), d = sqrt(0.125)
  EXPECT_NEAR(s, 0.25, 1e-14);
  EXPECT_NEAR(t, -0.15 * std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(d, std::sqrt(0.125), 1e-14);
}

TEST(Segment, ParallelAlignedUsesMiddleOfOverlap)
{
  // i spans x in [-1, 1], j spans [0.5, 2.5] at y = 0.3: overlap [0.5, 1], middle 0.75
  const Seg i = make(0, 0, 0, 1, 0, 0, 1.0);
  const Seg j = make(1.5, 0.3, 0, 1, 0, 0, 1.0);
  double s, t;
  EXPECT_EQ(segment_closest_params(i.x, i.a, i.h, j.x, j.a, j.h, s, t), 1);
  EXPECT_NEAR(kernel_distance(i, j), 0.3, 1e-15);
  EXPECT_NEAR(s, 0.75, 1e-15);
  EXPECT_NEAR(t, -0.75, 1e-15);
}

TEST(Segment, AntiParallelUsesMiddleOfOverlap)
{
  const Seg i = make(0, 0, 0, 1, 0, 0, 1.0);
  const Seg j = make(-0.4, 0, 0.2, -1, 0, 0, 0.5);    // spans [-0.9, 0.1]
  double s, t;
  EXPECT_NEAR(kernel_distance(i, j, &s, &t), 0.2, 1e-15);
  EXPECT_NEAR(s, -0.4, 1e-15);
  EXPECT_NEAR(t, 0.0, 1e-15);
  // j inside i entirely: middle of j
  const Seg k = make(0.3, 0.1, 0, -1, 0, 0, 0.2);
  EXPECT_NEAR(kernel_distance(i, k, &s, &t), 0.1, 1e-15);
  EXPECT_NEAR(s, 0.3, 1e-15);
  EXPECT_NEAR(t, 0.0, 1e-15);
}

TEST(Segment, CollinearEndToEnd)
{
  const Seg i = make(0, 0, 0, 1, 0, 0, 1.0);
  const Seg j = make(2.5, 0, 0, -1, 0, 0, 1.0);    // spans [1.5, 3.5]
  double s, t;
  EXPECT_NEAR(kernel_distance(i, j, &s, &t), 0.5, 1e-15);
  EXPECT_NEAR(s, 1.0, 1e-15);
  EXPECT_NEAR(t, 1.0, 1e-15);    // j's end at x = 1.5 is t = +1 along -x
  const Seg k = make(-2.2, 0, 0, 1, 0, 0, 1.0);    // on the other side
  EXPECT_NEAR(kernel_distance(i, k, &s, &t), 0.2, 1e-15);
  EXPECT_NEAR(s, -1.0, 1e-15);
  EXPECT_NEAR(t, 1.0, 1e-15);
  // parallel, offset sideways and no overlap: end to end
  const Seg l = make(2.0, 0.5, 0, 1, 0, 0, 0.5);
  EXPECT_NEAR(kernel_distance(i, l, &s, &t), std::sqrt(0.25 + 0.25), 1e-15);
  EXPECT_NEAR(s, 1.0, 1e-15);
  EXPECT_NEAR(t, -0.5, 1e-15);
}

TEST(Segment, ZeroLengthSegments)
{
  const Seg rod = make(0, 0, 0, 0, 0, 1, 1.0);
  const Seg side = make(0.3, 0.4, 0.2, 1, 0, 0, 0.0);    // sphere beside the rod
  const Seg cap = make(0.0, 0.3, 1.4, 0, 1, 0, 0.0);     // sphere beyond the end
  const Seg sph = make(1.0, 2.0, 2.0, 0, 0, 1, 0.0);
  double s, t;
  EXPECT_NEAR(kernel_distance(rod, side, &s, &t), 0.5, 1e-15);
  EXPECT_NEAR(s, 0.2, 1e-15);
  EXPECT_NEAR(kernel_distance(side, rod, &s, &t), 0.5, 1e-15);
  EXPECT_NEAR(t, 0.2, 1e-15);
  EXPECT_NEAR(kernel_distance(rod, cap, &s, &t), 0.5, 1e-15);
  EXPECT_NEAR(s, 1.0, 1e-15);
  EXPECT_NEAR(kernel_distance(side, sph), std::sqrt(0.49 + 2.56 + 3.24), 1e-15);
  // sphere on a parallel axis (degenerate axis directions must not matter)
  const Seg par = make(0.5, 0, 0.7, 0, 0, 1, 0.0);
  EXPECT_NEAR(kernel_distance(rod, par, &s, &t), 0.5, 1e-15);
  EXPECT_NEAR(s, 0.7, 1e-15);
}

TEST(Segment, NearlyParallelIsContinuous)
{
  // rotating j by a tiny angle about its centre must change the distance only by O(angle)
  const Seg i = make(0, 0, 0, 1, 0, 0, 1.0);
  for (double ang : {0.0, 1e-12, 1e-9, 1e-7, 1e-6, 1e-4}) {
    const Seg j = make(0.5, 0.2, 0.0, std::cos(ang), std::sin(ang), 0.0, 1.0);
    const double d = kernel_distance(i, j);
    const double exact = grid_distance(i, j, 2001);
    EXPECT_LE(d, exact + ang + 1e-12) << ang;
    EXPECT_NEAR(d, 0.2, 1.0 * ang + 2e-12) << ang;
  }
}

// The branch-free distance of the trimmed list's row check: the distance of two points of the
// segments (never below the exact distance), equal to the closest points' distance in general
// position, within SELECT_PARALLEL_SLACK (h_i + h_j) of it for (nearly) parallel segments, and
// exact for zero-length ones. Random pairs as above, with every kind of degenerate pair.
TEST(Segment, SelectDistanceMatchesClosestPoints)
{
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int parallel_pairs = 0, general_pairs = 0;
  for (int m = 0; m < 20000; m++) {
    Seg i{}, j{};
    random_pair(rng, m, 10.0, i, j);
    // more kinds: i a sphere, j on the axis of i (collinear); both off the origin
    if (m % 13 == 4) i.h = 0.0;
    if (m % 17 == 6)
      for (int k = 0; k < 3; k++) j.x[k] = 2.0 * u(rng) * i.a[k];
    for (int k = 0; k < 3; k++) {
      const double shift = 0.3 * u(rng);
      i.x[k] += shift;
      j.x[k] += shift;
    }
    const double dsel = std::sqrt(segment_distance2_select(i.x, i.a, i.h, j.x, j.a, j.h));
    const double dker = kernel_distance(i, j);
    double c[3];
    cross3(i.a, j.a, c);
    const bool parallel = dot3(c, c) <= PARALLEL_SIN2 && i.h > 0.0 && j.h > 0.0;
    // the kernel's parallel rule is itself within 2 sin(angle) (h_i + h_j) of the distance
    const double slack = parallel ? SELECT_PARALLEL_SLACK * (i.h + j.h) : 0.0;
    ASSERT_GE(dsel, dker - slack - 1e-14) << "pair " << m;
    ASSERT_LE(dsel, dker + slack + 1e-14) << "pair " << m;
    if (parallel) parallel_pairs++;
    else general_pairs++;
  }
  EXPECT_GT(parallel_pairs, 1000);
  EXPECT_GT(general_pairs, 10000);
}

// exactly parallel and collinear segments: the select distance is exact (overlap, facing ends)
TEST(Segment, SelectDistanceOfParallelSegments)
{
  const Seg i = make(0, 0, 0, 1, 0, 0, 1.0);
  const Seg beside = make(0.5, 0.2, 0.0, 1, 0, 0, 1.0);     // overlap: 0.2 apart
  const Seg facing = make(3.0, 0.0, 0.0, -1, 0, 0, 0.5);    // collinear: ends 1.5 apart
  const Seg offset = make(-2.5, 0.3, 0.4, 1, 0, 0, 0.5);    // ends 1.0 along, 0.5 across
  EXPECT_NEAR(std::sqrt(segment_distance2_select(i.x, i.a, i.h, beside.x, beside.a, beside.h)),
              0.2, 1e-15);
  EXPECT_NEAR(std::sqrt(segment_distance2_select(i.x, i.a, i.h, facing.x, facing.a, facing.h)),
              1.5, 1e-15);
  EXPECT_NEAR(std::sqrt(segment_distance2_select(i.x, i.a, i.h, offset.x, offset.a, offset.h)),
              std::sqrt(1.25), 1e-15);
}
