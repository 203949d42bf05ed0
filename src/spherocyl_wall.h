/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Contact of a rod with a wall, host and device code (fix wall/spherocyl and its /kk variant).
//
// The wall is body j of the contact model of pair spherocyl/hooke: immovable (infinite mass,
// no rotation; it may translate), surface radius 0. The contact point of the rod is the point
// p = x + s a of its axis segment closest to the wall surface, at signed distance d from it;
// the overlap is delta = r - d, the normal n points from the wall into the rod's side. Walls
// are one-sided: a rod whose axis has crossed the surface (d < 0) is pushed back, harder.
//  - plane n.y = offset (the rods on the side n points to): d(s) is linear in s, so the
//    closest point is the lower end, or the middle (s = 0) for a rod parallel to the plane
//    (sin^2 of the angle below PARALLEL_SIN2, the pair style's parallel rule): exact.
//  - inside of a cylinder of radius R about the z axis (x = y = 0): d(s) = R - rho(s) with
//    rho the distance from the axis, convex in s, so the closest point is the end farther
//    from the axis, or the middle for a rod parallel to z: exact.
//  - general surfaces (LAMMPS regions, in the CPU fix): sampled along the axis, refined by
//    golden_section_min() below.

#ifndef LMP_SPHEROCYL_WALL_H
#define LMP_SPHEROCYL_WALL_H

#include "spherocyl_contact_model.h"

#include <cmath>

namespace SpherocylKernel {

// the closest axis point of a rod to a wall surface
struct WallPoint {
  double s;       // p = x + s a, |s| <= h
  double d;       // signed distance of p from the surface (< 0: p behind the wall)
  double n[3];    // unit normal from the wall into the rod's side
};

// Plane {y : n.y = offset}, unit normal n towards the rods. Rod: centre x, unit axis a, half
// cylinder length h.
SPHEROCYL_INLINE void plane_closest(const double x[3], const double a[3], double h,
                                    const double n[3], double offset, WallPoint &wp)
{
  const double an = dot3(a, n);
  wp.s = (h == 0.0 || an * an < PARALLEL_SIN2) ? 0.0 : (an > 0.0 ? -h : h);
  const double p[3] = {x[0] + wp.s * a[0], x[1] + wp.s * a[1], x[2] + wp.s * a[2]};
  wp.d = dot3(n, p) - offset;
  for (int k = 0; k < 3; k++) wp.n[k] = n[k];
}

// Axis-aligned plane of fix wall/spherocyl: normal +e_dim (lower wall at pos, rods above it)
// for side = 1, -e_dim (upper wall) for side = -1.
SPHEROCYL_INLINE void axis_plane_closest(const double x[3], const double a[3], double h,
                                         int dim, double pos, double side, WallPoint &wp)
{
  double n[3] = {0.0, 0.0, 0.0};
  n[dim] = side;
  plane_closest(x, a, h, n, side * pos, wp);
}

// Inside of the cylinder of radius R about the z axis through x = y = 0.
SPHEROCYL_INLINE void zcylinder_closest(const double x[3], const double a[3], double h,
                                        double R, WallPoint &wp)
{
  // rho^2(s) = |x_xy|^2 + 2 s x_xy.a_xy + s^2 |a_xy|^2: largest at the end along x_xy.a_xy
  const double axy2 = a[0] * a[0] + a[1] * a[1];
  const double xa = x[0] * a[0] + x[1] * a[1];
  wp.s = (h == 0.0 || axy2 < PARALLEL_SIN2) ? 0.0 : (xa >= 0.0 ? h : -h);
  const double px = x[0] + wp.s * a[0], py = x[1] + wp.s * a[1];
  const double rho = sqrt(px * px + py * py);
  wp.d = R - rho;
  if (rho > 0.0) {
    wp.n[0] = -px / rho;
    wp.n[1] = -py / rho;
  } else {
    // on the cylinder axis: every direction is as close (only if R < r)
    wp.n[0] = 1.0;
    wp.n[1] = 0.0;
  }
  wp.n[2] = 0.0;
}

// Surface velocity of a z cylinder turning about its axis with surface speed vshear, at the
// contact of normal n (fix wall/gran's convention: (y, -x)/rho times vshear).
SPHEROCYL_INLINE void zcylinder_surface_velocity(const double n[3], double vshear, double v[3])
{
  v[0] = -vshear * n[1];
  v[1] = vshear * n[0];
  v[2] = 0.0;
}

// Geometry of the contact of a rod (centre x, unit axis a, cap radius r) with the wall at its
// closest point wp, in the pair style's conventions: wall = body j, contact point midway
// between the rod surface p - r n and the wall surface p - d n. False if d >= r.
SPHEROCYL_INLINE bool wall_geometry(const double x[3], const double a[3], double r,
                                    const WallPoint &wp, ContactGeom &g)
{
  if (!(wp.d < r)) return false;
  g.dist = wp.d;
  g.delta = r - wp.d;
  const double back = 0.5 * (r + wp.d);
  for (int k = 0; k < 3; k++) {
    g.n[k] = wp.n[k];
    g.c[k] = x[k] + wp.s * a[k] - back * wp.n[k];
    g.arm_i[k] = g.c[k] - x[k];
    g.arm_j[k] = 0.0;    // the wall does not turn: its lever arm never enters
  }
  return true;
}

// Normal damping against a wall of infinite mass: the rod's mass m (reduced mass of the pair
// style's *damping reduced*), or its effective mass along n at the contact point,
// 1/m* = 1/m + (a_i x n).I^-1 (a_i x n) (*damping effective*); rod cap radius r, length l.
SPHEROCYL_INLINE double wall_damping(int effective, double prefactor, double kn,
                                     const ContactGeom &g, double m, double r, double l,
                                     const double axis[3])
{
  if (prefactor == 0.0) return 0.0;
  double meff = m;
  if (effective) {
    double I[3], u[3];
    principal_inertia(m, r, l, I);
    cross3(g.arm_i, g.n, u);
    meff = 1.0 / (1.0 / m + inverse_inertia_quadratic(u, axis, I[0], I[2]));
  }
  return normal_damping(prefactor, kn, meff);
}

// One rod-wall contact: the force law of the pair style (hooke_force) with the wall as body j
// moving with velocity vwall. shear (3 doubles, or nullptr without friction) is advanced in
// contact and zeroed when the rod is off the wall. Returns true in contact.
SPHEROCYL_INLINE bool wall_contact(const ContactRod &ri, const WallPoint &wp,
                                   const double vwall[3], const ContactCoeffs &c,
                                   const ContactSettings &s, double *shear, ContactResult &out)
{
  if (!wall_geometry(ri.x, ri.axis, ri.radius, wp, out.g)) {
    if (shear) shear[0] = shear[1] = shear[2] = 0.0;
    return false;
  }
  ContactParams p;
  p.kn = c.kn;
  p.gamman = wall_damping(s.damping_effective, c.damp, c.kn, out.g, ri.mass, ri.radius,
                          2.0 * ri.half_length, ri.axis);
  p.kt = c.kt;
  p.gammat = c.gammat;
  p.mu = c.mu;
  p.dt = s.dt;
  p.limit_damping = s.limit_damping;
  p.update_history = s.update_history;
  const double w0[3] = {0.0, 0.0, 0.0};
  hooke_force(out.g, ri.v, ri.omega, vwall, w0, p, c.kt > 0.0 ? shear : nullptr, out.cf);
  return true;
}

// The fixed walls of fix wall/spherocyl at one step: a pair of planes normal to x, y or z
// (either may be absent), or the inside of a z cylinder.
static constexpr int WALL_ZCYLINDER = 3;
struct FixedWalls {
  int style;            // 0, 1, 2: planes normal to x, y, z; WALL_ZCYLINDER
  int has_lo, has_hi;   // planes: the lower (normal +e) and the upper (normal -e) one
  double lo, hi;        // plane positions at this step
  double radius;        // cylinder radius
  double vwall[3];      // wall velocity
  double vturn;         // cylinder turning about z with this surface speed (0: it does not)
};

// The contacts of one rod with the fixed walls, for the CPU fix and the /kk kernel alike: up to
// two (a rod can touch both planes), in res[0..n-1], which[k] = 0 for the lower plane or the
// cylinder, 1 for the upper plane. shear: the springs, 3 doubles per wall (lower, upper), or
// nullptr without friction.
SPHEROCYL_INLINE int fixed_wall_contacts(const ContactRod &ri, const FixedWalls &w,
                                         const ContactCoeffs &c, const ContactSettings &s,
                                         double *shear, ContactResult res[2], int which[2])
{
  int n = 0;
  WallPoint wp;
  if (w.style == WALL_ZCYLINDER) {
    zcylinder_closest(ri.x, ri.axis, ri.half_length, w.radius, wp);
    double vw[3] = {w.vwall[0], w.vwall[1], w.vwall[2]};
    if (w.vturn != 0.0) zcylinder_surface_velocity(wp.n, w.vturn, vw);
    if (wall_contact(ri, wp, vw, c, s, shear, res[n])) which[n++] = 0;
    return n;
  }
  for (int side = 0; side < 2; side++) {
    if (!(side == 0 ? w.has_lo : w.has_hi)) continue;
    axis_plane_closest(ri.x, ri.axis, ri.half_length, w.style, side == 0 ? w.lo : w.hi,
                       side == 0 ? 1.0 : -1.0, wp);
    if (wall_contact(ri, wp, w.vwall, c, s, shear ? shear + 3 * side : nullptr, res[n]))
      which[n++] = side;
  }
  return n;
}

// Golden-section search for the minimum of f on [lo, hi] down to a bracket of width tol;
// returns the abscissa of the smallest value seen (fmin). Finds the minimum of a unimodal f;
// otherwise a local one. f(s) is called about log(width / tol) / log(1.618) + 2 times.
// Host only (the region walls).
template <class F>
inline double golden_section_min(const F &f, double lo, double hi, double tol,
                                           double &fmin)
{
  constexpr double INVPHI = 0.61803398874989484820;
  double a = lo, b = hi;
  double x1 = b - INVPHI * (b - a), x2 = a + INVPHI * (b - a);
  double f1 = f(x1), f2 = f(x2);
  double best = f1 < f2 ? x1 : x2;
  fmin = f1 < f2 ? f1 : f2;
  for (int it = 0; it < 200 && b - a > tol; it++) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - INVPHI * (b - a);
      f1 = f(x1);
      if (f1 < fmin) {
        fmin = f1;
        best = x1;
      }
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + INVPHI * (b - a);
      f2 = f(x2);
      if (f2 < fmin) {
        fmin = f2;
        best = x2;
      }
    }
  }
  return best;
}

}    // namespace SpherocylKernel

#endif
