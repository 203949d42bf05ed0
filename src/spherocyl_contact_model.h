/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// The contact model of pair_style spherocyl/hooke (and fix wall/spherocyl) as the CPU and the
// Kokkos styles share it: the coefficients of one type pair as pair_coeff gives them, the
// settings of the style, and the per-contact kernel that the pair styles only loop over:
// exact pre-filter, closest points (with the near-parallel rule), damping from e_n, the
// spring-dashpot force with the tangential history, torques and the special-bond factor.

#ifndef LMP_SPHEROCYL_CONTACT_MODEL_H
#define LMP_SPHEROCYL_CONTACT_MODEL_H

#include "spherocyl_contact.h"
#include "spherocyl_inline.h"
#include "spherocyl_math.h"

#include <cmath>

namespace SpherocylKernel {

// one type pair, parsed once by pair_coeff (or mixed); plain data, copied to the device as is
struct ContactCoeffs {
  double kn;        // normal stiffness
  double en;        // normal restitution
  double kt;        // tangential stiffness (0: frictionless)
  double gammat;    // tangential damping coefficient
  double mu;        // Coulomb friction coefficient
  double damp;      // gamma_n / sqrt(k_n m) for restitution en (damping_prefactor)
};

SPHEROCYL_INLINE ContactCoeffs contact_coeffs(double kn, double en, double kt, double gammat,
                                              double mu)
{
  return {kn, en, kt, gammat, mu, damping_prefactor(en)};
}

// unset I,J from I,I and J,J: geometric means, as granular styles mix
SPHEROCYL_INLINE ContactCoeffs mixed_coeffs(const ContactCoeffs &a, const ContactCoeffs &b)
{
  return contact_coeffs(sqrt(a.kn * b.kn), sqrt(a.en * b.en), sqrt(a.kt * b.kt),
                        sqrt(a.gammat * b.gammat), sqrt(a.mu * b.mu));
}

// the settings of the style, the same for every pair
struct ContactSettings {
  int damping_effective;    // 1: gamma_n from the effective mass at the contact point
  int limit_damping;        // 1: F_n >= 0
  int update_history;       // 0 during setup (run 0): use, do not advance the spring
  double dt;                // time step, for the tangential spring
  double blend_sin2;        // sin^2 of the near-parallel angle (contact_geometry); 0: off
};

// the rod of the outer loop, loaded once
struct ContactRod {
  double x[3], axis[3], v[3], omega[3];
  double half_length, radius, mass;
};

// the rod of an accessor r in the interface of spherocyl_contact (below): its shape (what
// every pair reads) and its motion (what only pairs in contact read), into c in place
template <class J> SPHEROCYL_INLINE void load_rod_shape(const J &r, ContactRod &c)
{
  r.axis(c.axis);
  for (int k = 0; k < 3; k++) c.x[k] = r.x(k);
  c.half_length = r.half_length();
  c.radius = r.radius();
}

template <class J> SPHEROCYL_INLINE void load_rod_motion(const J &r, ContactRod &c)
{
  for (int k = 0; k < 3; k++) {
    c.v[k] = r.v(k);
    c.omega[k] = r.omega(k);
  }
  c.mass = r.mass();
}

template <class J> SPHEROCYL_INLINE void load_rod(const J &r, ContactRod &c)
{
  load_rod_shape(r, c);
  load_rod_motion(r, c);
}

template <class J> SPHEROCYL_INLINE ContactRod load_rod(const J &r)
{
  ContactRod c;
  load_rod(r, c);
  return c;
}

// The rod of an outer loop that loads its motion at its first contact: in a dilute gas most
// rods touch nothing in a step, and their velocities, spins and masses need not be read
// (on a GPU a third of the pair kernel's memory traffic). touched(): whether any pair of
// this rod was in contact, so that forces and torques of rods without contacts need no
// write either. A loaded ContactRod (load_rod) serves spherocyl_contact the same way.
template <class I> struct LazyContactRod {
  ContactRod c;
  I src;
  bool motion = false;
  LazyContactRod() = default;
  SPHEROCYL_INLINE explicit LazyContactRod(const I &r) : src(r) { load_rod_shape(r, c); }
  SPHEROCYL_INLINE const ContactRod &shape() const { return c; }
  SPHEROCYL_INLINE const ContactRod &moving()
  {
    if (!motion) {
      load_rod_motion(src, c);
      motion = true;
    }
    return c;
  }
  SPHEROCYL_INLINE bool touched() const { return motion; }
};

SPHEROCYL_INLINE const ContactRod &rod_shape(const ContactRod &r) { return r; }
SPHEROCYL_INLINE const ContactRod &rod_moving(const ContactRod &r) { return r; }
template <class I> SPHEROCYL_INLINE const ContactRod &rod_shape(const LazyContactRod<I> &r)
{
  return r.shape();
}
template <class I> SPHEROCYL_INLINE const ContactRod &rod_moving(LazyContactRod<I> &r)
{
  return r.moving();
}

struct ContactResult {
  ContactGeom g;
  ContactForce cf;
};

// A lower bound of the distance of the two axis segments proves them farther apart than R
// (no contact): the bounding spheres; the distance of x_j from segment i (below); the slabs
// normal to each axis, where the component of p_i - p_j along a_i is at least
// |dx.a_i| - h_i - h_j |a_i.a_j|; and the common normal of the two lines,
// |dx.(a_i x a_j)| / |a_i x a_j|. Each bound holds exactly; the relative margin keeps rounding
// from rejecting a pair that the full test would take.
static constexpr double PREFILTER_MARGIN = 1.0e-12;

// x_j at least reach from segment i
SPHEROCYL_INLINE bool centre_beyond(const double dx[3], const double ai[3], double hi,
                                    double reach)
{
  const double s = clamp_abs(-dot3(dx, ai), hi);    // closest point x_i + s a_i to x_j
  const double w[3] = {dx[0] + s * ai[0], dx[1] + s * ai[1], dx[2] + s * ai[2]};
  return dot3(w, w) >= reach * reach;
}

// The bound that needs only rod i's axis, so that a rejected pair never builds rod j's axis
// from its quaternion: every point of segment j lies within h_j of x_j, so the segments are
// at least dist(x_j, segment i) - h_j apart.
SPHEROCYL_INLINE bool centre_far_from_segment(const double dx[3], const double ai[3], double hi,
                                              double hj, double R)
{
  return centre_beyond(dx, ai, hi, hj + R * (1.0 + PREFILTER_MARGIN));
}

// Rod j with an upper bound ext_max of its extent h_j + r_j (the largest of its type, which
// sets the pair cutoff): spherocyl_contact tries the bounds that need rod i's axis alone with
// it first, so that most listed pairs of a gas are rejected before rod j's shape is read.
template <class J> struct ExtentBoundedRod {
  J r;
  double ext_max;
  SPHEROCYL_INLINE double x(int k) const { return r.x(k); }
  SPHEROCYL_INLINE double half_length() const { return r.half_length(); }
  SPHEROCYL_INLINE double radius() const { return r.radius(); }
  SPHEROCYL_INLINE void axis(double a[3]) const { r.axis(a); }
  SPHEROCYL_INLINE double v(int k) const { return r.v(k); }
  SPHEROCYL_INLINE double omega(int k) const { return r.omega(k); }
  SPHEROCYL_INLINE double mass() const { return r.mass(); }
};
template <class J> struct is_extent_bounded {
  static constexpr bool value = false;
};
template <class J> struct is_extent_bounded<ExtentBoundedRod<J>> {
  static constexpr bool value = true;
};

// With ext_j <= ext_max: the bounding spheres, and x_j farther than ext_max + r_i (times the
// margin) from segment i, prove the segments at least r_i + r_j apart.
SPHEROCYL_INLINE bool apart_by_extent_bound(const double dx[3], const double ai[3], double hi,
                                            double ri, double ext_max)
{
  return bounding_spheres_apart(dx, hi + ri, ext_max) ||
      centre_beyond(dx, ai, hi, (ext_max + ri) * (1.0 + PREFILTER_MARGIN));
}

SPHEROCYL_INLINE bool segments_apart(const double dx[3], const double ai[3], double hi,
                                     const double aj[3], double hj, double R)
{
  const double Rm = R * (1.0 + PREFILTER_MARGIN);
  const double b = fabs(dot3(ai, aj));
  if (fabs(dot3(dx, ai)) - hi - hj * b >= Rm) return true;
  if (fabs(dot3(dx, aj)) - hj - hi * b >= Rm) return true;
  double c[3];
  cross3(ai, aj, c);
  const double dc = dot3(dx, c);
  return dc * dc > Rm * Rm * dot3(c, c);    // (parallel axes: 0 > 0, no rejection)
}

// The pre-filter of one pair, in order of cost: false if an exact bound proves the axis
// segments at least R apart (the bounding spheres of extents ext_i, ext_j, then
// centre_far_from_segment, then segments_apart). Rod j's axis is read into aj
// (rj.axis(aj), see spherocyl_contact) only for the pairs that the bounds needing rod i's
// axis alone leave; aj is not written otherwise. Two spheres (no axes) pass on the bounding
// spheres alone. The contact kernel and the trimmed list of the CPU pair style call it.
template <class J>
SPHEROCYL_INLINE bool prefilter_passes(const double dx[3], const double ai[3], double hi,
                                       double ext_i, const J &rj, double hj, double ext_j,
                                       double R, double aj[3])
{
  if (bounding_spheres_apart(dx, ext_i, ext_j) || centre_far_from_segment(dx, ai, hi, hj, R))
    return false;
  rj.axis(aj);
  return (hi == 0.0 && hj == 0.0) || !segments_apart(dx, ai, hi, aj, hj, R);
}

// The geometry of one contact: whether the axis segments of rod i (its shape, gi) and of
// rod j come closer than r_i + r_j, with the geometry in g, j's axis in aj and j's half
// length and radius in hj, radj. Reads rod j's x(k), half_length(), radius() and, only for
// pairs the cheap bounds leave, axis(a); never its motion. factor 0 (an excluded special
// pair) never touches. spherocyl_contact below is this and the force; a /kk pair style
// searches all listed pairs with this alone and computes the few contacts apart.
template <class J>
SPHEROCYL_INLINE bool spherocyl_touch(const ContactRod &gi, const J &rj, const ContactSettings &s,
                                      double factor, ContactGeom &g, double aj[3], double &hj,
                                      double &radj)
{
  if (factor == 0.0) return false;
  const double xj[3] = {rj.x(0), rj.x(1), rj.x(2)};
  const double dx[3] = {gi.x[0] - xj[0], gi.x[1] - xj[1], gi.x[2] - xj[2]};
  if constexpr (is_extent_bounded<J>::value) {
    if (apart_by_extent_bound(dx, gi.axis, gi.half_length, gi.radius, rj.ext_max)) return false;
  }
  hj = rj.half_length();
  radj = rj.radius();
  const double R = gi.radius + radj;
  return prefilter_passes(dx, gi.axis, gi.half_length, gi.half_length + gi.radius, rj, hj,
                          hj + radj, R, aj) &&
      contact_geometry(gi.x, gi.axis, gi.half_length, gi.radius, xj, aj, hj, radj, g,
                       s.blend_sin2);
}

// One contact: i is the loop's rod (a loaded ContactRod, or a LazyContactRod whose motion is
// read here for pairs in contact only), J gives rod j's data on demand (x(k), half_length(),
// radius(), then axis(a) filling a[3], then v(k), omega(k), mass() only for pairs in
// contact), so that the loops load no more than they need. shear (3 doubles, or nullptr
// without history) is advanced in contact, and zeroed when the rods are apart. Returns true
// in contact; out then holds the geometry and the force and torques, times the special-bond
// factor.
template <class RI, class J>
SPHEROCYL_INLINE bool spherocyl_contact(RI &&rod_i, const J &rj, const ContactCoeffs &c,
                                        const ContactSettings &s, double factor, double *shear,
                                        ContactResult &out)
{
  double aj[3] = {0.0, 0.0, 0.0}, hj = 0.0, radj = 0.0;
  if (!spherocyl_touch(rod_shape(rod_i), rj, s, factor, out.g, aj, hj, radj)) {
    if (shear) shear[0] = shear[1] = shear[2] = 0.0;
    return false;
  }

  const ContactRod &ri = rod_moving(rod_i);
  const double vj[3] = {rj.v(0), rj.v(1), rj.v(2)};
  const double wj[3] = {rj.omega(0), rj.omega(1), rj.omega(2)};
  const double mj = rj.mass();
  ContactParams p;
  p.kn = c.kn;
  p.gamman = contact_damping(s.damping_effective, c.damp, c.kn, out.g, ri.mass, ri.radius,
                             2.0 * ri.half_length, ri.axis, mj, radj, 2.0 * hj, aj);
  p.kt = c.kt;
  p.gammat = c.gammat;
  p.mu = c.mu;
  p.dt = s.dt;
  p.limit_damping = s.limit_damping;
  p.update_history = s.update_history;
  hooke_force(out.g, ri.v, ri.omega, vj, wj, p, c.kt > 0.0 ? shear : nullptr, out.cf);
  if (factor != 1.0) scale_contact(out.cf, factor);
  return true;
}

// How far any point of a rod's axis segment can have moved since a reference state (x0, q0):
// the centre's displacement plus the largest displacement of an end by the rotation in
// between, 2 h sin(theta/2) with cos(theta/2) = |q . q0|.
// displacement_parts gives the two squares, d2 = |x - x0|^2 and s2 = sin^2(theta/2).
SPHEROCYL_INLINE void displacement_parts(const double x[3], const double x0[3],
                                         const double q[4], const double q0[4], double &d2,
                                         double &s2)
{
  const double d[3] = {x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]};
  const double c = q[0] * q0[0] + q[1] * q0[1] + q[2] * q0[2] + q[3] * q0[3];
  d2 = dot3(d, d);
  s2 = 1.0 - c * c;
  if (!(s2 > 0.0)) s2 = 0.0;
}

SPHEROCYL_INLINE double segment_displacement_bound(const double x[3], const double x0[3],
                                                   const double q[4], const double q0[4],
                                                   double h)
{
  double d2, s2;
  displacement_parts(x, x0, q, q0, d2, s2);
  return sqrt(d2) + 2.0 * h * sqrt(s2);
}

// What the contact statistics (compute contacts/spherocyl) count of one contact seen by a
// loop: weight w (1, or 1/2 for a pair that two loops see: full lists, newton off across
// procs), an onset if the pair did not touch at the previous step, delta / mean cap radius.
struct ContactStats {
  double contacts, onsets, overlap;
};

SPHEROCYL_INLINE void count_contact(ContactStats &st, double w, bool was_touching,
                                    double delta, double ri, double rj)
{
  st.contacts += w;
  if (!was_touching) st.onsets += w;
  st.overlap += w * delta / (0.5 * (ri + rj));
}

}    // namespace SpherocylKernel

#endif
