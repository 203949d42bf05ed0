/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Closest points of two rod axis segments, host and device code.
//
// Segment i is { x_i + s a_i : |s| <= h_i } with unit axis a_i and half length h_i >= 0
// (h = 0 is a sphere). The squared distance |w + s a_i - t a_j|^2, w = x_i - x_j, is a convex
// quadratic in (s, t) on a box; it is minimised by clamping (Ericson, Real-Time Collision
// Detection, 5.1.9). Parallel and anti-parallel segments have a whole interval of closest
// points: we take the middle of the overlap of their projections, so that aligned rods feel a
// central force and no torque. Zero-length segments take the same code paths.

#ifndef LMP_SPHEROCYL_SEGMENT_H
#define LMP_SPHEROCYL_SEGMENT_H

#include "spherocyl_math.h"

namespace SpherocylKernel {

// |a_i x a_j|^2 below this counts as parallel (angle below 1e-7 rad). At that angle the
// middle-of-overlap choice changes the distance by less than 1e-7 of the overlap length.
static constexpr double PARALLEL_SIN2 = 1.0e-14;

SPHEROCYL_INLINE double clamp_abs(double v, double h)
{
  return v < -h ? -h : (v > h ? h : v);
}

// Parameters s, t of the closest points p_i = x_i + s a_i, p_j = x_j + t a_j.
// Returns 1 if the segments were treated as parallel, else 0.
SPHEROCYL_INLINE int segment_closest_params(const double xi[3], const double ai[3], double hi,
                                            const double xj[3], const double aj[3], double hj,
                                            double &s, double &t)
{
  const double w[3] = {xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]};
  const double b = dot3(ai, aj);
  const double d = dot3(ai, w);    // = a_i.(x_i - x_j)
  const double e = dot3(aj, w);    // = a_j.(x_i - x_j)
  double c[3];
  cross3(ai, aj, c);
  const double denom = dot3(c, c);    // 1 - b^2, accurate for small angles

  if (hi == 0.0 || hj == 0.0 || denom < PARALLEL_SIN2) {
    if (hi == 0.0) {
      s = 0.0;
      t = clamp_abs(e, hj);
    } else if (hj == 0.0) {
      t = 0.0;
      s = clamp_abs(-d, hi);
    } else {
      // parallel: centre of j sits at -d along a_i; its projection spans [-d - hj, -d + hj]
      const double lo = (-d - hj > -hi) ? -d - hj : -hi;
      const double up = (-d + hj < hi) ? -d + hj : hi;
      if (lo <= up) s = 0.5 * (lo + up);
      else s = (-d > 0.0) ? hi : -hi;    // no overlap: the end facing j
      t = clamp_abs(e + s * b, hj);
      if (lo > up) s = clamp_abs(b * t - d, hi);
    }
    return (hi == 0.0 || hj == 0.0) ? 0 : 1;
  }

  // general position: unconstrained minimum, then clamp s, solve t, clamp t, re-solve s
  s = clamp_abs((b * e - d) / denom, hi);
  const double tt = e + s * b;
  t = clamp_abs(tt, hj);
  if (t != tt) s = clamp_abs(b * t - d, hi);
  return 0;
}

// Closest points and the vector between them, dp = p_i - p_j. Returns |dp|^2.
SPHEROCYL_INLINE double segment_closest_points(const double xi[3], const double ai[3], double hi,
                                               const double xj[3], const double aj[3], double hj,
                                               double pi[3], double pj[3], double dp[3])
{
  double s, t;
  segment_closest_params(xi, ai, hi, xj, aj, hj, s, t);
  for (int k = 0; k < 3; k++) {
    pi[k] = xi[k] + s * ai[k];
    pj[k] = xj[k] + t * aj[k];
    dp[k] = pi[k] - pj[k];
  }
  return dot3(dp, dp);
}

// |v| clamped to h by two selects that do not depend on each other's compare, so that loops
// over many pairs if-convert and vectorise (clamp_abs nests them)
SPHEROCYL_INLINE double clamp_abs_select(double v, double h)
{
  const double lo = v < -h ? -h : v;
  return lo > h ? h : lo;
}

// How far the closest points of segment_distance2_select can be from the true ones, relative to
// h_i + h_j: below the parallel threshold they start from any point of segment i
// (2 sin(angle) (h_i + h_j) at most, taken twice).
static constexpr double SELECT_PARALLEL_SLACK = 4.0e-7;

// The squared distance of two segments with no branch, for loops over many pairs that
// vectorise (the trimmed list's check of every listed pair). The points are those of
// segment_closest_params in general position, except that s is always solved again from the
// clamped t (where t was not clamped, that is the s found, up to rounding). Below the parallel
// threshold the start is a point of segment i (the unconstrained formula over PARALLEL_SIN2,
// clamped): for parallel segments, clamping t for it and then s for that t gives their
// closest points too (the overlap of the projections, or the ends that face each other), for
// nearly parallel ones points within SELECT_PARALLEL_SLACK (h_i + h_j) of the distance.
// Zero-length segments clamp to their centre. The result is the distance of two points of
// the segments: never below the true one (up to rounding).
SPHEROCYL_INLINE double segment_distance2_select(const double xi[3], const double ai[3],
                                                 double hi, const double xj[3],
                                                 const double aj[3], double hj)
{
  const double w[3] = {xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]};
  const double b = dot3(ai, aj), d = dot3(ai, w), e = dot3(aj, w);
  double c[3];
  cross3(ai, aj, c);
  const double denom = dot3(c, c);
  const double general_denom = denom > PARALLEL_SIN2 ? denom : PARALLEL_SIN2;
  const double s0 = clamp_abs_select((b * e - d) / general_denom, hi);
  const double t = clamp_abs_select(e + s0 * b, hj);
  const double s = clamp_abs_select(b * t - d, hi);
  const double dp[3] = {w[0] + s * ai[0] - t * aj[0], w[1] + s * ai[1] - t * aj[1],
                        w[2] + s * ai[2] - t * aj[2]};
  return dot3(dp, dp);
}

}    // namespace SpherocylKernel

#endif
