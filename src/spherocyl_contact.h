/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Contact of two spherocylinders, host and device code: overlap, normal, contact point, the
// linear spring-dashpot normal force, an optional tangential spring with Coulomb limit,
// torques on both rods, damping from restitution, effective mass and collision time.
//
// Conventions: n is the unit normal from rod j to rod i, delta = r_i + r_j - d > 0 the overlap,
// c the contact point midway between the two surfaces along n, and the lever arms are
// a_i = c - x_i, a_j = c - x_j. The force F acts on i at c, -F on j at c, so linear and angular
// momentum are conserved exactly.

#ifndef LMP_SPHEROCYL_CONTACT_H
#define LMP_SPHEROCYL_CONTACT_H

#include "spherocyl_inertia.h"
#include "spherocyl_segment.h"

#include <cmath>

namespace SpherocylKernel {

struct ContactGeom {
  double n[3];        // unit normal, from j to i
  double delta;       // overlap r_i + r_j - d (> 0 in contact)
  double dist;        // distance of the axis segments
  double c[3];        // contact point
  double arm_i[3];    // c - x_i
  double arm_j[3];    // c - x_j
};

// Cheap rejection: the bounding spheres of the two rods do not overlap.
SPHEROCYL_INLINE bool bounding_spheres_apart(const double dx[3], double ext_i, double ext_j)
{
  const double cut = ext_i + ext_j;
  return dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2] >= cut * cut;
}

// Any unit vector perpendicular to unit a (for coincident axes).
SPHEROCYL_INLINE void perpendicular_unit(const double a[3], double p[3])
{
  const double ax = fabs(a[0]), ay = fabs(a[1]), az = fabs(a[2]);
  double e[3] = {0.0, 0.0, 0.0};
  if (ax <= ay && ax <= az) e[0] = 1.0;
  else if (ay <= az) e[1] = 1.0;
  else e[2] = 1.0;
  cross3(a, e, p);
  const double inv = 1.0 / sqrt(dot3(p, p));
  p[0] *= inv;
  p[1] *= inv;
  p[2] *= inv;
}

// Near-parallel rods: as the angle between two overlapping rods passes zero, their closest
// points jump from one end of the overlap to the other (at zero angle every point of the
// overlap is closest). For sin^2(angle) below blend_sin2 the contact point moves continuously
// instead, from the closest points towards the middle of the overlap of the two projections,
// with weight (1 - sin^2 / blend_sin2)^2: the middle at zero angle (where the parallel case of
// segment_closest_params takes it too), the closest points at and beyond the blend angle, C1
// in between. Overlap and normal stay those of the closest points. Returns the blended
// parameters in s, t (unchanged outside the blend, or if the projections do not overlap).
SPHEROCYL_INLINE void near_parallel_params(const double xi[3], const double ai[3], double hi,
                                           const double xj[3], const double aj[3], double hj,
                                           double blend_sin2, double &s, double &t)
{
  double c[3];
  cross3(ai, aj, c);
  const double sin2 = dot3(c, c);
  if (!(sin2 < blend_sin2)) return;
  const double w[3] = {xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]};
  const double b = dot3(ai, aj), d = dot3(ai, w), e = dot3(aj, w);
  const double ext = hj * fabs(b);    // half extent of segment j projected on axis i
  const double lo = (-d - ext > -hi) ? -d - ext : -hi;
  const double up = (-d + ext < hi) ? -d + ext : hi;
  if (lo > up) return;    // end to end: no overlap to blend over
  const double s_mid = 0.5 * (lo + up);
  const double t_mid = clamp_abs(e + s_mid * b, hj);
  const double u = 1.0 - sin2 / blend_sin2, lambda = u * u;
  s = lambda * s_mid + (1.0 - lambda) * s;
  t = lambda * t_mid + (1.0 - lambda) * t;
}

// Geometry of the contact of rods i and j (centres, unit axes, half cylinder lengths, cap
// radii). Returns true and fills g if they overlap (d < r_i + r_j). blend_sin2 > 0 applies
// the near-parallel rule to the contact point (near_parallel_params).
SPHEROCYL_INLINE bool contact_geometry(const double xi[3], const double ai[3], double hi,
                                       double ri, const double xj[3], const double aj[3],
                                       double hj, double rj, ContactGeom &g,
                                       double blend_sin2 = 0.0)
{
  const double dx[3] = {xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]};
  if (bounding_spheres_apart(dx, hi + ri, hj + rj)) return false;

  double s, t, pi[3], pj[3], dp[3];
  const int parallel = segment_closest_params(xi, ai, hi, xj, aj, hj, s, t);
  for (int k = 0; k < 3; k++) {
    pi[k] = xi[k] + s * ai[k];
    pj[k] = xj[k] + t * aj[k];
    dp[k] = pi[k] - pj[k];
  }
  const double d2 = dot3(dp, dp);
  const double radsum = ri + rj;
  if (d2 >= radsum * radsum) return false;

  const double d = sqrt(d2);
  if (d > 0.0) {
    const double inv = 1.0 / d;
    for (int k = 0; k < 3; k++) g.n[k] = dp[k] * inv;
  } else {
    // axes touch: normal perpendicular to both axes (or to one, if they are parallel,
    // or towards j's centre for concentric spheres)
    double c[3];
    cross3(ai, aj, c);
    const double c2 = dot3(c, c);
    if (c2 > PARALLEL_SIN2) {
      const double inv = 1.0 / sqrt(c2);
      for (int k = 0; k < 3; k++) g.n[k] = c[k] * inv;
    } else {
      perpendicular_unit(ai, g.n);
    }
  }
  g.dist = d;
  g.delta = radsum - d;
  if (blend_sin2 > 0.0 && !parallel && hi > 0.0 && hj > 0.0) {
    near_parallel_params(xi, ai, hi, xj, aj, hj, blend_sin2, s, t);
    for (int k = 0; k < 3; k++) {
      pi[k] = xi[k] + s * ai[k];
      pj[k] = xj[k] + t * aj[k];
    }
  }
  // midway between the surface points p_i - r_i n and p_j + r_j n
  for (int k = 0; k < 3; k++) {
    g.c[k] = 0.5 * (pi[k] + pj[k]) + 0.5 * (rj - ri) * g.n[k];
    g.arm_i[k] = g.c[k] - xi[k];
    g.arm_j[k] = g.c[k] - xj[k];
  }
  return true;
}

// gamma / sqrt(k m): damping prefactor that gives restitution e for a linear spring-dashpot
// m x'' + gamma x' + k x = 0, gamma = 2 sqrt(k m) (-ln e) / sqrt(pi^2 + ln^2 e). e = 1 gives 0.
SPHEROCYL_INLINE double damping_prefactor(double e)
{
  if (e >= 1.0) return 0.0;
  const double le = log(e);
  return -2.0 * le / sqrt(PI * PI + le * le);
}

// Damping coefficient gamma = prefactor sqrt(k m) for mass m (reduced or effective).
SPHEROCYL_INLINE double normal_damping(double prefactor, double k, double m)
{
  return prefactor * sqrt(k * m);
}

SPHEROCYL_INLINE double reduced_mass(double mi, double mj)
{
  return mi * mj / (mi + mj);
}

// Contact duration pi / omega of the unclipped oscillator, omega = sqrt(k/m - (gamma/2m)^2).
SPHEROCYL_INLINE double collision_time(double k, double m, double e)
{
  const double le = (e >= 1.0) ? 0.0 : log(e);
  return PI * sqrt(m / k) * sqrt(1.0 + le * le / (PI * PI));
}

// u . I^-1 u for an axisymmetric body with unit axis a and moments I_perp, I_par.
SPHEROCYL_INLINE double inverse_inertia_quadratic(const double u[3], const double a[3],
                                                  double iperp, double ipar)
{
  const double ua = dot3(u, a);
  return dot3(u, u) / iperp + ua * ua * (1.0 / ipar - 1.0 / iperp);
}

// Effective mass along n at the contact: 1/m* = 1/m_i + 1/m_j + (a_i x n).I_i^-1 (a_i x n)
// + (a_j x n).I_j^-1 (a_j x n). inertia_* = {I_perp, I_par}; 0 moments mean no rotation.
SPHEROCYL_INLINE double effective_mass(const ContactGeom &g, double mi, const double axis_i[3],
                                       const double inertia_i[2], double mj,
                                       const double axis_j[3], const double inertia_j[2])
{
  double u[3], inv = 1.0 / mi + 1.0 / mj;
  cross3(g.arm_i, g.n, u);
  if (inertia_i[0] > 0.0 && inertia_i[1] > 0.0)
    inv += inverse_inertia_quadratic(u, axis_i, inertia_i[0], inertia_i[1]);
  cross3(g.arm_j, g.n, u);
  if (inertia_j[0] > 0.0 && inertia_j[1] > 0.0)
    inv += inverse_inertia_quadratic(u, axis_j, inertia_j[0], inertia_j[1]);
  return 1.0 / inv;
}

// Normal damping coefficient of one contact from the restitution prefactor
// (damping_prefactor(e_n)): gamma = prefactor sqrt(k_n m) with m the reduced mass
// m_i m_j / (m_i + m_j) (effective = 0, the paper's choice) or the effective mass along the
// normal at the contact point (effective = 1; moments of inertia from mass, cap radius r and
// cylinder length l of each rod).
SPHEROCYL_INLINE double contact_damping(int effective, double prefactor, double kn,
                                        const ContactGeom &g, double mi, double ri, double li,
                                        const double axis_i[3], double mj, double rj,
                                        double lj, const double axis_j[3])
{
  if (prefactor == 0.0) return 0.0;
  double m;
  if (effective) {
    double Ii[3], Ij[3];
    principal_inertia(mi, ri, li, Ii);
    principal_inertia(mj, rj, lj, Ij);
    const double ii[2] = {Ii[0], Ii[2]}, ij[2] = {Ij[0], Ij[2]};
    m = effective_mass(g, mi, axis_i, ii, mj, axis_j, ij);
  } else {
    m = reduced_mass(mi, mj);
  }
  return normal_damping(prefactor, kn, m);
}

// Velocity of i relative to j at the contact point: (v_i + w_i x a_i) - (v_j + w_j x a_j).
SPHEROCYL_INLINE void contact_relative_velocity(const ContactGeom &g, const double vi[3],
                                                const double wi[3], const double vj[3],
                                                const double wj[3], double vr[3])
{
  double ti[3], tj[3];
  cross3(wi, g.arm_i, ti);
  cross3(wj, g.arm_j, tj);
  for (int k = 0; k < 3; k++) vr[k] = (vi[k] + ti[k]) - (vj[k] + tj[k]);
}

struct ContactParams {
  double kn;            // normal stiffness
  double gamman;        // normal damping coefficient (force / velocity) for this contact
  double kt;            // tangential stiffness (0: frictionless)
  double gammat;        // tangential damping coefficient (force / velocity)
  double mu;            // Coulomb friction coefficient
  double dt;            // time step, for the tangential spring
  int limit_damping;    // 1: clip the normal force at F_n >= 0
  int update_history;   // 0 during setup (run 0): use, but do not advance the tangential spring
};

struct ContactForce {
  double f[3];          // force on i (on j: -f)
  double torque_i[3];
  double torque_j[3];
  double fnormal;       // signed normal force along n (> 0 repulsive)
  double ftang;         // magnitude of the tangential force
  double energy;        // 1/2 k_n delta^2 + 1/2 k_t |shear|^2
};

// Linear spring-dashpot force and torques of one contact.
// F_n = k_n delta - gamma_n v_n along n, v_n = v_rel . n (< 0 approaching); optionally
// clipped at 0. With k_t > 0 and shear != nullptr: shear (3 doubles, tangential spring
// displacement of i relative to j) is rotated into the current tangent plane keeping its
// length, advanced by v_t dt, and F_t = -k_t shear - gamma_t v_t is limited to mu max(F_n, 0);
// when the limit applies the spring is reset to the length that gives the limited force.
SPHEROCYL_INLINE void hooke_force(const ContactGeom &g, const double vi[3], const double wi[3],
                                  const double vj[3], const double wj[3],
                                  const ContactParams &p, double *shear, ContactForce &out)
{
  double vr[3];
  contact_relative_velocity(g, vi, wi, vj, wj, vr);
  const double vn = dot3(vr, g.n);

  double fn = p.kn * g.delta - p.gamman * vn;
  if (p.limit_damping && fn < 0.0) fn = 0.0;
  out.fnormal = fn;
  out.energy = 0.5 * p.kn * g.delta * g.delta;

  double ft[3] = {0.0, 0.0, 0.0};
  out.ftang = 0.0;
  if (shear && p.kt > 0.0) {
    const double vt[3] = {vr[0] - vn * g.n[0], vr[1] - vn * g.n[1], vr[2] - vn * g.n[2]};
    // rotate the old spring into the tangent plane, keeping its length
    const double len0 = sqrt(dot3(shear, shear));
    const double sn = dot3(shear, g.n);
    double s[3] = {shear[0] - sn * g.n[0], shear[1] - sn * g.n[1], shear[2] - sn * g.n[2]};
    const double len1 = sqrt(dot3(s, s));
    if (len1 > 0.0) {
      const double scale = len0 / len1;
      s[0] *= scale;
      s[1] *= scale;
      s[2] *= scale;
    }
    if (p.update_history)
      for (int k = 0; k < 3; k++) s[k] += vt[k] * p.dt;
    for (int k = 0; k < 3; k++) ft[k] = -p.kt * s[k] - p.gammat * vt[k];
    const double ftmag = sqrt(dot3(ft, ft));
    const double fmax = p.mu * (fn > 0.0 ? fn : 0.0);
    if (ftmag > fmax) {
      // slip: |F_t| = mu F_n; the spring holds the elastic part of the limited force
      const double scale = ftmag > 0.0 ? fmax / ftmag : 0.0;
      for (int k = 0; k < 3; k++) {
        ft[k] *= scale;
        s[k] = -(ft[k] + p.gammat * vt[k]) / p.kt;
      }
      out.ftang = fmax;
    } else {
      out.ftang = ftmag;
    }
    if (p.update_history)
      for (int k = 0; k < 3; k++) shear[k] = s[k];
    out.energy += 0.5 * p.kt * dot3(s, s);
  }

  for (int k = 0; k < 3; k++) out.f[k] = fn * g.n[k] + ft[k];
  cross3(g.arm_i, out.f, out.torque_i);
  double fj[3] = {-out.f[0], -out.f[1], -out.f[2]};
  cross3(g.arm_j, fj, out.torque_j);
}

// Scales a contact by a special-bond factor (force, both torques and the energy).
SPHEROCYL_INLINE void scale_contact(ContactForce &cf, double factor)
{
  for (int k = 0; k < 3; k++) {
    cf.f[k] *= factor;
    cf.torque_i[k] *= factor;
    cf.torque_j[k] *= factor;
  }
  cf.energy *= factor;
}

}    // namespace SpherocylKernel

#endif
