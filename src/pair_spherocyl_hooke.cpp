/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "pair_spherocyl_hooke.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "output.h"
#include "spherocyl_atom_rod.h"
#include "spherocyl_clones.h"
#include "spherocyl_coeffs.h"
#include "spherocyl_guards.h"
#include "spherocyl_inertia.h"
#include "tokenizer.h"
#include "update.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace SpherocylKernel;
using MathConst::DEG2RAD;

// one fix neigh/history per simulation (pair_style replaces the previous instance)
static const char HISTORY_ID[] = "NEIGH_HISTORY_SPHEROCYL";
static const char DUMMY_ID[] = "NEIGH_HISTORY_SPHEROCYL_DUMMY";
static constexpr int SIZE_HISTORY = 3;
// default near-parallel blend angle of the contact point (degrees): off, the blend is not
// conservative (doc/pair_spherocyl_hooke.rst)
static constexpr double PARALLEL_ANGLE_DEFAULT = 0.0;
// neigh_trim auto trims a neighbor list with more pairs per atom than this: measured on the
// benchmark gas (one core, N = 4096, fastest of 3 runs of 10000 steps), trimming costs more
// than it saves at l = 0 (0.04 pairs per rod: 1.13 s against 0.92 s) and pays from xi = 2 on
// (0.3 - 0.5 pairs: 1.34 s against 1.51 s; xi = 3, 0.9 - 1.2 pairs: 1.78 s against 2.67 s)
static constexpr double TRIM_AUTO_PAIRS = 0.15;
// a check of every outer pair re-references every rod; it replaces the per-rod displacement
// check while there are at most this many outer pairs per rod (the paper's gases: up to 2.2
// listed pairs; packing 0.1, xi = 3: 2, xi = 20: 8, where 12 instead of 4 cost 1848 against
// 1683 instructions per rod-step: the common outer bound is loose, and a check of every
// listed pair came often)
static constexpr double RECHECK_ALL_PAIRS = 4.0;
// while all rods share a near reference, each rod's drift is found anyway when the near list
// holds more pairs per rod than this (its cost is a few pair tests per rod)
static constexpr double DRIFT_PER_ROD_PAIRS = 0.5;
static constexpr double SQRT3 = 1.7320508075688772;
// time step limits in shortest collision times: a warning above the first, an error above
// the second (timestep_check no: a warning)
static constexpr double DT_WARN = 0.1, DT_ERROR = 0.5;

namespace {

// drift[i]: how far the axis segment of rod i may have moved since its reference (x0, q0),
// segment_displacement_bound; the rods that moved farther than half go into list, in order,
// and their number is returned. Flat arrays (LAMMPS allocates per-atom arrays contiguously):
// the pass over every rod every step vectorises.
SPHEROCYL_CLONES int mark_moved(const double *__restrict x, const double *__restrict x0,
                                const double *__restrict q, const double *__restrict q0,
                                const double *__restrict length, double *__restrict drift,
                                int *__restrict list, int n, double half)
{
  int any = 0;
  for (int i = 0; i < n; i++) {
    drift[i] = segment_displacement_bound(&x[3 * i], &x0[3 * i], &q[4 * i], &q0[4 * i],
                                          0.5 * length[i]);
    any |= drift[i] > half ? 1 : 0;
  }
  if (!any) return 0;
  int count = 0;
  for (int i = 0; i < n; i++)
    if (drift[i] > half) list[count++] = i;
  return count;
}

// the squared distances of segment A (centre xa, unit axis aa, half length ha) from n segments
// B given as a structure of arrays (segment_distance2_select: no branch, so that the loop
// vectorises; a check of every listed pair, 124 pairs per rod at xi = 20 and packing 0.1)
SPHEROCYL_CLONES void segment_distances2(const double *xa, const double *aa, double ha, int n,
                                         const double *__restrict bx,
                                         const double *__restrict by,
                                         const double *__restrict bz,
                                         const double *__restrict ax,
                                         const double *__restrict ay,
                                         const double *__restrict az,
                                         const double *__restrict hb, double *__restrict d2)
{
  for (int k = 0; k < n; k++) {
    const double xb[3] = {bx[k], by[k], bz[k]}, ab[3] = {ax[k], ay[k], az[k]};
    d2[k] = segment_distance2_select(xa, aa, ha, xb, ab, hb[k]);
  }
}

// the largest |a[k] - b[k]| over n values; 4 x 4 lanes at a time where the compiler has
// vector types (its max-reduction is not vectorised without -ffast-math; four accumulators
// keep the loads in flight; 4-lane vectors, which the AVX2 clone keeps in registers, where
// 8-lane ones are split through memory), |d| by clearing the sign bit
SPHEROCYL_CLONES double max_abs_diff(const double *__restrict a, const double *__restrict b,
                                     int n)
{
  double r = 0.0;
  int k = 0;
#if defined(__GNUC__)
  typedef double lanes __attribute__((vector_size(4 * sizeof(double))));
  typedef long long bits __attribute__((vector_size(4 * sizeof(double))));
  static constexpr long long MAG = 0x7fffffffffffffffLL;
  const bits magnitude = {MAG, MAG, MAG, MAG};
  lanes m0 = {0.0, 0.0, 0.0, 0.0}, m1 = m0, m2 = m0, m3 = m0;
  auto max_with = [&](lanes &m, int at) {
    lanes x, y;
    std::memcpy(&x, a + at, sizeof(lanes));
    std::memcpy(&y, b + at, sizeof(lanes));
    const lanes d = (lanes) ((bits) (x - y) & magnitude);
    m = m > d ? m : d;
  };
  for (; k + 16 <= n; k += 16) {
    max_with(m0, k);
    max_with(m1, k + 4);
    max_with(m2, k + 8);
    max_with(m3, k + 12);
  }
  m0 = m0 > m1 ? m0 : m1;
  m2 = m2 > m3 ? m2 : m3;
  m0 = m0 > m2 ? m0 : m2;
  for (int l = 0; l < 4; l++) r = r > m0[l] ? r : m0[l];
#endif
  for (; k < n; k++) {
    const double d = std::fabs(a[k] - b[k]);
    r = r > d ? r : d;
  }
  return r;
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairSpherocylHooke::PairSpherocylHooke(LAMMPS *lmp) :
    Pair(lmp), coeffs(nullptr), cut(nullptr), extent_type(nullptr), damping_mode(DAMP_REDUCED),
    limit_damping(0), parallel_angle(PARALLEL_ANGLE_DEFAULT), timestep_check(1), use_history(0),
    dt(0.0), stats_flag(0), stats_peratom(0), stats_now{0.0, 0.0, 0.0}, stats_step(-1),
    onsets_total(0.0), contact_count(nullptr), nmax_count(0), trim_mode(TRIM_AUTO),
    trim_skin(-1.0), trim_outer(-1.0), trim_s(0.0), trim_m(0.0), trimmed(false),
    refs_common(false), refs_outer(false), images_fixed(false), trim_hmax(0.0),
    trim_count{0.0, 0.0, 0.0, 0.0}, fix_dummy(nullptr),
    fix_history(nullptr), avec(nullptr),
    neighprev(0)
{
  single_enable = 1;
  restartinfo = 1;
  writedata = 1;
  no_virial_fdotr_compute = 1;    // forces are not central; tally the centre-centre virial
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 0;              // cutoffs come from init_one, not from atom->radius
  comm_reverse = 1;               // per-atom contact counts of ghosts (newton on)

  // fx fy fz (total on i), fn, ft, delta, cx cy cz (contact point), nx ny nz
  single_extra = 12;
  svector = new double[single_extra];

  // placeholder for fix neigh/history, so the fix order follows the input script
  fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix(std::string(DUMMY_ID) + " all DUMMY"));
}

/* ---------------------------------------------------------------------- */

PairSpherocylHooke::~PairSpherocylHooke()
{
  if (copymode) return;
  delete[] svector;

  if (modify->get_fix_by_id(HISTORY_ID)) modify->delete_fix(HISTORY_ID);
  if (modify->get_fix_by_id(DUMMY_ID)) modify->delete_fix(DUMMY_ID);

  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(coeffs);
    memory->destroy(cut);
    delete[] extent_type;
  }
  memory->destroy(contact_count);
}

/* ---------------------------------------------------------------------- */

void PairSpherocylHooke::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(coeffs, n, n, "pair:coeffs");
  memory->create(cut, n, n, "pair:cut");
  extent_type = new double[n];
  for (int i = 0; i < n; i++) extent_type[i] = 0.0;
}

ContactSettings PairSpherocylHooke::contact_settings(int update_history) const
{
  const double s = std::sin(parallel_angle * DEG2RAD);
  return {damping_mode == DAMP_EFFECTIVE ? 1 : 0, limit_damping, update_history, dt, s * s};
}

/* ---------------------------------------------------------------------- */

void PairSpherocylHooke::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x;
  double **f = atom->f;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *length = avec->length;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;
  // run 0 / setup: forces from the stored spring, which is not advanced; no onsets counted
  const int update_history = update->setupflag ? 0 : 1;
  const ContactSettings settings = contact_settings(update_history);

  const int *ilist = list->ilist;
  int **firsttouch = use_history ? fix_history->firstflag : nullptr;
  double **firstshear = use_history ? fix_history->firstvalue : nullptr;

  ContactStats stats = {0.0, 0.0, 0.0};
  if (stats_peratom) {
    if (atom->nmax > nmax_count) {
      nmax_count = atom->nmax;
      memory->grow(contact_count, nmax_count, "pair:contact_count");
    }
    const int nall = nlocal + atom->nghost;
    for (int i = 0; i < nall; i++) contact_count[i] = 0.0;
  }

  // the loop body: pair (i, jlist[jj]) of the neighbor list; ri is rod i
  const bool rebuilt = neighbor->ago == 0;
  if (rebuilt) check_extents();
  trim_needed(rebuilt);
  int ilast = -1;
  LazyContactRod<AtomRod> ri;    // motion read at the rod's first contact
  // how far rod a (owned or ghost) may have moved from its near reference (the trimmed list);
  // on one proc a ghost takes its owned rod's drift, plus the rounding of the image shift
  // (twice: the shift at the reference and now)
  const double *drift_of = drift_per_rod ? drift.data() : nullptr;
  const int *owner_of = (drift_per_rod && images_fixed) ? image_of.data() : nullptr;
  const double drift_slack = owner_of ? 2.0 * image_rounding() : 0.0;
  const auto ref_drift = [&](int a) SPHEROCYL_ALWAYS_INLINE {
    if (!drift_of) return drift_common;
    return drift_of[(owner_of && a >= nlocal) ? owner_of[a - nlocal] : a];
  };
  for_each_pair([&](int ii, int jj, int jfull, float gap) SPHEROCYL_ALWAYS_INLINE {
    const int i = ilist[ii];
    // a near pair whose gap exceeds what the two rods may have moved since: apart, as the
    // contact kernel would find (and as it does, the spring of a pair apart is cleared)
    if (gap > 0.0f && gap > ref_drift(i) + ref_drift(jfull & NEIGHMASK) + drift_slack) {
      gap_skips += 1.0;
      if (use_history) {
        firsttouch[i][jj] = 0;
        if (coeffs[type[i]][type[jfull & NEIGHMASK]].kt > 0.0)
          for (int k = 0; k < SIZE_HISTORY; k++) firstshear[i][SIZE_HISTORY * jj + k] = 0.0;
      }
      return;
    }
    if (i != ilast) {
      ri = LazyContactRod<AtomRod>(atom_rod(atom, length, i));
      ilast = i;
    }
    const int j = jfull & NEIGHMASK;
    const double factor_lj = special_lj[sbmask(jfull)];
    const ContactCoeffs &c = coeffs[type[i]][type[j]];
    const AtomRod rj = atom_rod(atom, length, j);
    int *touch = use_history ? &firsttouch[i][jj] : nullptr;
    double *shear = (touch && c.kt > 0.0) ? &firstshear[i][SIZE_HISTORY * jj] : nullptr;
    const bool was_touching = touch && *touch;

    ContactResult res;
    const bool touching = spherocyl_contact(ri, rj, c, settings, factor_lj, shear, res);
    if (touch) *touch = touching ? 1 : 0;
    if (!touching) return;

    const ContactForce &cf = res.cf;
    for (int k = 0; k < 3; k++) {
      f[i][k] += cf.f[k];
      torque[i][k] += cf.torque_i[k];
    }
    if (newton_pair || j < nlocal) {
      for (int k = 0; k < 3; k++) {
        f[j][k] -= cf.f[k];
        torque[j][k] += cf.torque_j[k];
      }
    }
    if (stats_flag) {
      const double w = (newton_pair || j < nlocal) ? 1.0 : 0.5;
      count_contact(stats, w, was_touching || !update_history, res.g.delta, ri.shape().radius,
                    radius[j]);
      if (stats_peratom) {
        contact_count[i] += 1.0;
        contact_count[j] += 1.0;
      }
    }
    if (evflag)
      ev_tally_xyz(i, j, nlocal, newton_pair, cf.energy, 0.0, cf.f[0], cf.f[1], cf.f[2],
                   x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]);
  });

  if (stats_flag) {
    // the CPU sums every call; this drops the computes' passed steps (LAMMPS schedules
    // them ahead, timeflag, and only matchstep() removes them)
    contact_sums_wanted();
    stats_now = stats;
    stats_step = update->ntimestep;
    onsets_total += stats.onsets;
    if (stats_peratom && newton_pair) comm->reverse_comm(this);
  }
}

/* ----------------------------------------------------------------------
   the trimmed list. With long rods the neighbor list (cut at the largest rod extents) holds
   many pairs whose segments are far apart: at packing 0.1 about 3 pairs per rod at xi = 3,
   111 at xi = 20. The trimmed list keeps the near pairs, closer than r_i + r_j + s
   (trim_s). Each rod has a near reference (position and orientation); while every rod stays
   within s / 2 of its own (centre plus rotated ends: segment_displacement_bound), a pair
   left out cannot touch: it was farther than r_i + r_j + s between the two rods' references
   when last checked (check_row, ref_distances2). The rods that moved farther check their
   pairs again and take a new reference. They check their outer pairs only, those closer than
   r_i + r_j + m (trim_m > s) at the outer references, which all rods take at a check of every
   listed pair: a rod takes a near reference only while it is within (m - s) / 2 of its outer
   one, so it stays within m / 2 of it, and a pair outside stays apart. A rod beyond that
   makes all listed pairs be checked again. The neighbor list's rebuild checks all pairs and
   gives all rods one reference; while they share a near one, one bound of all displacements
   (common_bound) replaces the per-rod check, and a short outer list (RECHECK_ALL_PAIRS)
   checks all its pairs again when that bound reaches s / 2, so that they share the next one
   too. Checked on each proc for its own pairs, owned and ghost rods. Each near pair keeps its
   gap, the clearance between the two references when it was checked; while it exceeds what
   the two rods may have moved since (their drifts: the common bound, or each rod's own), the
   pair is apart and the force loop leaves it out (most near pairs of a gas: they are kept
   within s, the contact needs 0). Forces are those of the full list bit for bit: the pairs
   left out are apart, the pairs kept keep their order.
------------------------------------------------------------------------- */

template <class Fn> void PairSpherocylHooke::for_each_pair(Fn fn)
{
  const int inum = list->inum;
  if (trimmed) {
    for (const FlatPair &e : near_flat) fn(e.ii, e.jj, e.j, e.gap);
  } else {
    static constexpr float NO_GAP = -std::numeric_limits<float>::infinity();
    const int *ilist = list->ilist, *numneigh = list->numneigh;
    int **firstneigh = list->firstneigh;
    for (int ii = 0; ii < inum; ii++) {
      const int *jlist = firstneigh[ilist[ii]];
      for (int jj = 0; jj < numneigh[ilist[ii]]; jj++) fn(ii, jj, jlist[jj], NO_GAP);
    }
  }
}

// the margin of a new trimmed list: trim_skin, or by default half the neighbor skin or half
// the smallest cap radius, whichever is smaller (pairs kept but not in contact cost more than
// extra re-checks: instructions per rod-step at packing 0.1, neighbor skin 9 mm, a margin of
// r instead of 2r saves 18 % at xi = 20, r / 2 instead of r 17 % at xi = 3 and 4 % at
// xi = 20; Pair time in the dilute benchmark gas, neighbor skin 3 mm, half the skin instead
// of the whole: -23 % at xi = 2, -18 % at xi = 3, -13 % at xi = 4)
double PairSpherocylHooke::trim_margin() const
{
  if (trim_skin >= 0.0) return trim_skin;
  const double *radius = atom->radius;
  double rmin = std::numeric_limits<double>::max();
  for (int a = 0; a < atom->nlocal + atom->nghost; a++) rmin = MIN(rmin, radius[a]);
  return 0.5 * MIN(neighbor->skin, rmin);
}

// the outer margin: trim_outer, or by default twice the neighbor skin plus s: a rod's outer
// budget (m - s) / 2 is then the skin, twice what the neighbor list allows a centre, so that
// the outer pairs are made again mostly with the neighbor list
double PairSpherocylHooke::trim_outer_margin(double s) const
{
  if (trim_outer >= 0.0) return MAX(trim_outer, s);
  return 2.0 * neighbor->skin + s;
}

// true if the trimmed list must be made again, in full (a new neighbor list) or for the
// rods that left their reference (rod_drifts' moved_list)
bool PairSpherocylHooke::trim_needed(bool list_rebuilt)
{
  if (list_rebuilt) {
    // neigh_trim auto: trim a list with many pairs per rod (that is, long rods)
    bool on = trim_mode == TRIM_YES;
    if (trim_mode == TRIM_AUTO && shapes_fixed && list->inum > 0) {
      bigint npairs = 0;
      for (int ii = 0; ii < list->inum; ii++) npairs += list->numneigh[list->ilist[ii]];
      on = npairs > TRIM_AUTO_PAIRS * list->inum;
    }
    trimmed = on;
    if (on) trim(TRIM_NEW_LIST);
    return on;
  }
  if (!trimmed) return false;
  const int nall = atom->nlocal + atom->nghost;
  if (nall == 0) return false;
  const double half = 0.5 * trim_s;
  if (refs_common) {
    const double bound = common_bound(trim_x, trim_q, trim_box);
    if (bound <= half) {
      // a long near list: each rod's own bound, tighter than the common one, lets the force
      // loop leave out more near pairs by their gap (trim_gap_skips)
      if (near_flat.size() > DRIFT_PER_ROD_PAIRS * atom->nlocal) {
        rod_drifts(std::numeric_limits<double>::infinity());
      } else {
        drift_per_rod = false;
        drift_common = bound;
      }
      return false;
    }
    // few outer pairs: check them all while no rod can have left its outer reference (the
    // near references are the outer ones right after a check of every listed pair)
    const double limit = RECHECK_ALL_PAIRS * list->inum;
    if (static_cast<int>(outer_pair.size()) / 2 <= limit &&
        (refs_outer ? bound : common_bound(outer_x, outer_q, outer_box)) <=
            0.5 * (trim_m - trim_s)) {
      trim(TRIM_OUTER_PAIRS);
      return true;
    }
    // a short list: every listed pair again; a long one: the rods' own bounds (the common
    // one is loose), so that only a rod that did leave its outer reference remakes the
    // outer pairs
    if (pair_start[list->inum] <= limit) {
      trim(TRIM_ALL_PAIRS);
      return true;
    }
  }
  nmoved = rod_drifts(half);
  if (nmoved > 0) trim(TRIM_MOVED);
  return nmoved > 0;
}

// each rod's drift from its near reference, and the rods (owned and ghost) that moved farther
// than half into moved_list; returns how many
int PairSpherocylHooke::rod_drifts(double half)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  // on one proc, while the box is the neighbor list's, each ghost moves with its owned rod:
  // the owned rods are checked (with the image shift's rounding), the ghosts follow them
  if (images_fixed && !same_box(image_box)) images_fixed = false;
  // mark_moved's drifts and its list, owned and ghost rods
  if (static_cast<int>(moved_list.size()) < nall) {
    moved_list.resize(nall);
    drift.resize(nall);
  }
  drift_per_rod = true;
  if (!images_fixed)
    return mark_moved(atom->x[0], trim_x.data(), atom->quat[0], trim_q.data(), avec->length,
                      drift.data(), moved_list.data(), nall, half);
  int count = mark_moved(atom->x[0], trim_x.data(), atom->quat[0], trim_q.data(), avec->length,
                         drift.data(), moved_list.data(), nlocal, half - image_rounding());
  const int nowned = count;
  for (int k = 0; k < nowned; k++) {
    const int o = moved_list[k];
    for (int e = images_start[o]; e < images_start[o + 1]; e++) moved_list[count++] = images[e];
  }
  return count;
}

// on one proc every ghost is a periodic image of an owned rod: which one (from the tags)
void PairSpherocylHooke::find_images()
{
  images_fixed = comm->nprocs == 1;
  if (!images_fixed) return;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const tagint *tag = atom->tag;
  tagint tmax = 0;
  for (int i = 0; i < nlocal; i++) tmax = MAX(tmax, tag[i]);
  std::vector<int> owned(tmax + 1, -1);
  for (int i = 0; i < nlocal; i++) owned[tag[i]] = i;
  image_of.resize(nall - nlocal);
  for (int g = nlocal; g < nall; g++) {
    const int o = tag[g] <= tmax ? owned[tag[g]] : -1;
    if (o < 0) {
      images_fixed = false;    // not an image of an owned rod (cannot be on one proc)
      return;
    }
    image_of[g - nlocal] = o;
  }
  // each owned rod's images (ghost indices), in ghost order
  images_start.assign(nlocal + 1, 0);
  for (int g = nlocal; g < nall; g++) images_start[image_of[g - nlocal] + 1]++;
  for (int i = 0; i < nlocal; i++) images_start[i + 1] += images_start[i];
  images.resize(nall - nlocal);
  std::vector<int> fill(images_start.begin(), images_start.end() - 1);
  for (int g = nlocal; g < nall; g++) images[fill[image_of[g - nlocal]]++] = g;
  box_of(image_box);
}

// a bound of how far any point of any rod's axis segment has moved since references taken at
// one step (x0, q0; the box then): a point has moved by at most sqrt(3) max|dx_k| +
// 2 h_max sin(theta/2), and sin(theta/2) = sqrt(1 - (q.q0)^2) <= |q - q0| <= 2 max|dq_k|
// (unit quaternions). On one proc every ghost is a periodic image of an owned rod: while the
// box is the reference's, the owned rods bound it too, up to the rounding of the image shift
// (returned as an addition to the bound).
double PairSpherocylHooke::common_bound(const std::vector<double> &x0,
                                        const std::vector<double> &q0,
                                        const std::array<double, 9> &box) const
{
  const bool owned_only = comm->nprocs == 1 && same_box(box);
  const int n = owned_only ? atom->nlocal : atom->nlocal + atom->nghost;
  const double slack = owned_only ? image_rounding() : 0.0;
  const double bx = max_abs_diff(atom->x[0], x0.data(), 3 * n);
  const double bq = max_abs_diff(atom->quat[0], q0.data(), 4 * n);
  return SQRT3 * bx + 4.0 * trim_hmax * bq + slack;
}

// whether rod a has left its outer reference by more than (trim_m - trim_s) / 2
bool PairSpherocylHooke::outer_left(int a) const
{
  return segment_displacement_bound(atom->x[a], &outer_x[3 * a], atom->quat[a], &outer_q[4 * a],
                                    0.5 * avec->length[a]) > 0.5 * (trim_m - trim_s);
}

// the box bounds and tilts
void PairSpherocylHooke::box_of(std::array<double, 9> &b) const
{
  b = {domain->boxlo[0], domain->boxlo[1], domain->boxlo[2], domain->boxhi[0],
       domain->boxhi[1], domain->boxhi[2], domain->xy,       domain->xz,
       domain->yz};
}

bool PairSpherocylHooke::same_box(const std::array<double, 9> &b) const
{
  std::array<double, 9> now;
  box_of(now);
  return now == b;
}

// how far an image's displacement can differ from its rod's: x + shift rounds twice
double PairSpherocylHooke::image_rounding() const
{
  double big = 0.0;
  for (int k = 0; k < 3; k++)
    big = MAX(big, MAX(std::fabs(domain->boxlo[k]), std::fabs(domain->boxhi[k])));
  return 8.0 * std::numeric_limits<double>::epsilon() * 2.0 * big;
}

// the squared distances of the axis segments of rod a and n other rods (other(k)) at their
// near references, and the others' half lengths and cap radii, through row_scratch
// (segment_distances2: one branch-free loop). A rod checked now takes its present state as
// its reference first (take_refs, take_ref); the other rod of a pair stays at its own: a
// pair left out is then farther than r_a + r_b + trim_s between the two references, and
// stays apart while each rod is within trim_s / 2 of its own. (Rod b where it is now would
// not do: b may have moved by up to trim_s / 2 from its reference before the check and by as
// much back after it, a full trim_s, unseen.)
template <class Other>
PairSpherocylHooke::RefDistances PairSpherocylHooke::ref_distances2(int a, int n, Other other)
{
  if (static_cast<int>(row_scratch.size()) < ROW_FIELDS * n) row_scratch.resize(ROW_FIELDS * n);
  double *bx = row_scratch.data(), *by = bx + n, *bz = by + n, *ax = bz + n, *ay = ax + n,
         *az = ay + n, *hb = az + n, *rb = hb + n, *d2 = rb + n;
  for (int k = 0; k < n; k++) {
    const RodRef &B = refs[other(k)];
    bx[k] = B.x[0];
    by[k] = B.x[1];
    bz[k] = B.x[2];
    ax[k] = B.axis[0];
    ay[k] = B.axis[1];
    az[k] = B.axis[2];
    hb[k] = B.h;
    rb[k] = B.r;
  }
  const RodRef &A = refs[a];
  segment_distances2(A.x, A.axis, A.h, n, bx, by, bz, ax, ay, az, hb, d2);
  return {hb, rb, d2};
}

// pair k of ref_distances2 (of rod A) closer than r_a + r_b + margin: the distance less the
// slack of nearly parallel segments (segment_distance2_select)
SPHEROCYL_ALWAYS_INLINE inline bool
PairSpherocylHooke::RefDistances::within(const RodRef &A, int k, double margin) const
{
  const double Rx = A.r + rb[k] + margin + SELECT_PARALLEL_SLACK * (A.h + hb[k]);
  return d2[k] < Rx * Rx;
}

// the gap of pair k: a lower bound of its clearance d - r_a - r_b at the references, less
// the slack (a relative margin, the contact pre-filter's, covers the rounding of d)
SPHEROCYL_ALWAYS_INLINE inline double PairSpherocylHooke::RefDistances::gap(const RodRef &A,
                                                                          int k) const
{
  return std::sqrt(d2[k]) - (A.r + rb[k]) * (1.0 + PREFILTER_MARGIN) -
      SELECT_PARALLEL_SLACK * (A.h + hb[k]);
}

// rod a takes its present state as its near reference: for the pair tests (refs, one cache
// line per rod, the axis from the quaternion once) and for mark_moved (trim_x, trim_q)
void PairSpherocylHooke::take_ref(int a)
{
  const double *x = atom->x[a], *q = atom->quat[a];
  RodRef &r = refs[a];
  for (int k = 0; k < 3; k++) r.x[k] = trim_x[3 * a + k] = x[k];
  for (int k = 0; k < 4; k++) trim_q[4 * a + k] = q[k];
  quat_to_axis(q, r.axis);
  r.h = 0.5 * avec->length[a];
  r.r = atom->radius[a];
}

void PairSpherocylHooke::take_refs()
{
  const int nall = atom->nlocal + atom->nghost;
  refs.resize(nall);
  trim_x.resize(3 * nall);
  trim_q.resize(4 * nall);
  for (int a = 0; a < nall; a++) take_ref(a);
}

// pair p (of row ii) near (with its gap) or not; returns true if that changed (the caller
// collects the row's near pairs again; a new gap alone reaches near_flat as ROW_GAPS)
bool PairSpherocylHooke::set_near(int p, int ii, bool is_near, double gap)
{
  if (is_near) {
    // rounded down: the stored gap stays a lower bound
    float g = static_cast<float>(gap);
    if (static_cast<double>(g) > gap) g = std::nextafter(g, -std::numeric_limits<float>::max());
    pair_gap[p] = g;
    const bool changed = !keep[p];
    keep[p] = 1;
    return changed;
  }
  if (!keep[p]) return false;
  if (use_history) {
    // apart by more than the skin: no contact, no spring
    const int i = list->ilist[ii], jj = p - pair_start[ii];
    fix_history->firstflag[i][jj] = 0;
    for (int k = 0; k < SIZE_HISTORY; k++) fix_history->firstvalue[i][SIZE_HISTORY * jj + k] = 0.0;
  }
  keep[p] = 0;
  return true;
}

// all pairs of row ii checked again for both levels, every rod where it is now: near (closer
// than r_i + r_j + trim_s, with its gap) and outer (closer than r_i + r_j + trim_m). The other
// rods' references are copied into a structure of arrays first, for segment_distances2. The
// row's near pairs go to its slots of near (collect_row's work), its outer pairs to the end of
// outer_row_pair: rows are checked in order, after outer_row_pair was cleared.
void PairSpherocylHooke::check_row(int ii)
{
  const int i = list->ilist[ii];
  const int *jlist = list->firstneigh[i];
  const int p0 = pair_start[ii], n = pair_start[ii + 1] - p0;
  const RefDistances d = ref_distances2(i, n, [&](int k) { return jlist[k] & NEIGHMASK; });
  const RodRef &A = refs[i];
  int c = p0;
  for (int k = 0; k < n; k++) {
    const int p = p0 + k;
    if (d.within(A, k, trim_m)) outer_row_pair.push_back(p);
    if (d.within(A, k, trim_s)) {
      set_near(p, ii, true, d.gap(A, k));
      near[c++] = {k, jlist[k]};
    } else if (keep[p]) {
      set_near(p, ii, false, 0.0);
    }
  }
  near_count[ii] = c - p0;
  outer_row_start[ii + 1] = static_cast<int>(outer_row_pair.size());
}

// the outer pairs of row ii checked again for the near level; returns true if one changed
bool PairSpherocylHooke::check_row_outer(int ii)
{
  const int k0 = outer_row_start[ii], n = outer_row_start[ii + 1] - k0;
  if (n == 0) return false;
  const int i = list->ilist[ii], p0 = pair_start[ii];
  const int *jlist = list->firstneigh[i];
  const RefDistances d = ref_distances2(
      i, n, [&](int k) { return jlist[outer_row_pair[k0 + k] - p0] & NEIGHMASK; });
  bool changed = false;
  for (int k = 0; k < n; k++) {
    const bool is_near = d.within(refs[i], k, trim_s);
    changed = set_near(outer_row_pair[k0 + k], ii, is_near, is_near ? d.gap(refs[i], k) : 0.0) ||
        changed;
  }
  return changed;
}

// the near pairs of row ii, in list order, into the row's own slots of near (with their
// neighbor list entries: the force loop reads no list row, one cache line per row)
void PairSpherocylHooke::collect_row(int ii)
{
  const int *jlist = list->firstneigh[list->ilist[ii]];
  int c = pair_start[ii];
  for (int p = pair_start[ii]; p < pair_start[ii + 1]; p++)
    if (keep[p]) near[c++] = {p - pair_start[ii], jlist[p - pair_start[ii]]};
  near_count[ii] = c - pair_start[ii];
}

// near pair n of row ii as the force loop reads it
PairSpherocylHooke::FlatPair PairSpherocylHooke::flat_pair(int ii, const NearPair &n) const
{
  return {ii, n.jj, n.j, pair_gap[pair_start[ii] + n.jj]};
}

void PairSpherocylHooke::flatten_near()
{
  near_flat.clear();
  for (int ii = 0; ii < list->inum; ii++)
    for (int k = pair_start[ii]; k < pair_start[ii] + near_count[ii]; k++)
      near_flat.push_back(flat_pair(ii, near[k]));
}

// near_flat again for the rows in dirty_rows (a few rows of many): a collected row's entries
// from near, a row of new gaps alone in place; while no row was collected, near_flat stays
void PairSpherocylHooke::patch_near_flat()
{
  std::sort(dirty_rows.begin(), dirty_rows.end());
  bool collected = false;
  for (const int ii : dirty_rows) collected = collected || row_dirty[ii] == ROW_PAIRS;
  flat_next.clear();
  auto from = near_flat.begin();
  const auto by_row = [](const FlatPair &e, int ii) { return e.ii < ii; };
  for (const int ii : dirty_rows) {
    const auto lo = std::lower_bound(from, near_flat.end(), ii, by_row);
    auto hi = lo;
    while (hi != near_flat.end() && hi->ii == ii) ++hi;
    if (row_dirty[ii] == ROW_GAPS)
      for (auto e = lo; e != hi; ++e) e->gap = pair_gap[pair_start[ii] + e->jj];
    if (collected) {
      flat_next.insert(flat_next.end(), from, lo);
      if (row_dirty[ii] == ROW_PAIRS)
        for (int k = pair_start[ii]; k < pair_start[ii] + near_count[ii]; k++)
          flat_next.push_back(flat_pair(ii, near[k]));
      else
        flat_next.insert(flat_next.end(), lo, hi);
    }
    from = hi;
    row_dirty[ii] = ROW_CLEAN;
  }
  if (!collected) return;
  flat_next.insert(flat_next.end(), from, near_flat.end());
  near_flat.swap(flat_next);
}

// each rod's outer pairs, as i or as j (with the other rod), from the rows' (check_row)
void PairSpherocylHooke::index_outer_pairs()
{
  const int nall = atom->nlocal + atom->nghost;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  int **firstneigh = list->firstneigh;
  outer_start.assign(nall + 1, 0);
  const auto for_each_outer = [&](auto fn) {
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      for (int k = outer_row_start[ii]; k < outer_row_start[ii + 1]; k++) {
        const int p = outer_row_pair[k];
        fn(p, ii, i, firstneigh[i][p - pair_start[ii]] & NEIGHMASK);
      }
    }
  };
  for_each_outer([&](int, int, int i, int j) {
    outer_start[i + 1]++;
    outer_start[j + 1]++;
  });
  for (int a = 0; a < nall; a++) outer_start[a + 1] += outer_start[a];
  outer_pair.resize(outer_start[nall]);
  std::vector<int> fill(outer_start.begin(), outer_start.end() - 1);
  for_each_outer([&](int p, int ii, int i, int j) {
    outer_pair[fill[i]++] = {p, ii, j};
    outer_pair[fill[j]++] = {p, ii, i};
  });
}

// a new neighbor list (index every pair), every listed pair again (both levels, new outer
// references), every outer pair again, or the outer pairs of the rods that moved (and
// collect again only the rows where a near pair changed)
void PairSpherocylHooke::trim(TrimScope scope)
{
  double **x = atom->x, **quat = atom->quat;
  const int nall = atom->nlocal + atom->nghost;
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;

  if (scope == TRIM_NEW_LIST) {
    trim_s = trim_margin();
    trim_m = trim_outer_margin(trim_s);
    pair_start.assign(inum + 1, 0);
    for (int ii = 0; ii < inum; ii++) pair_start[ii + 1] = pair_start[ii] + numneigh[ilist[ii]];
    const int npairs = pair_start[inum];
    keep.assign(npairs, 0);
    pair_gap.assign(npairs, 0.0f);
    near.resize(npairs);
    near_count.assign(inum, 0);
    row_dirty.assign(inum, ROW_CLEAN);
    trim_hmax = 0.0;
    for (int a = 0; a < nall; a++) trim_hmax = MAX(trim_hmax, 0.5 * avec->length[a]);
    find_images();
  }
  if (scope == TRIM_MOVED) {
    // a rod that left its outer reference: the outer pairs are made again
    for (int k = 0; k < nmoved; k++)
      if (outer_left(moved_list[k])) {
        scope = TRIM_ALL_PAIRS;
        break;
      }
  }

  if (scope != TRIM_MOVED) {
    // every rod is checked where it is now
    take_refs();
    if (scope == TRIM_OUTER_PAIRS) {
      for (int ii = 0; ii < inum; ii++)
        if (check_row_outer(ii)) collect_row(ii);
    } else {
      outer_row_start.assign(inum + 1, 0);
      outer_row_pair.clear();
      for (int ii = 0; ii < inum; ii++) check_row(ii);
      index_outer_pairs();
      if (nall > 0) {
        outer_x.assign(x[0], x[0] + 3 * nall);
        outer_q.assign(quat[0], quat[0] + 4 * nall);
      }
      box_of(outer_box);
    }
  } else {
    dirty_rows.clear();
    // the rods that moved are checked where they are now
    for (int k = 0; k < nmoved; k++) {
      take_ref(moved_list[k]);
      drift[moved_list[k]] = 0.0;
    }
    // each checks its outer pairs (they come with the other rod: no walk through the list)
    for (int k = 0; k < nmoved; k++) {
      const int a = moved_list[k], e0 = outer_start[a], n = outer_start[a + 1] - e0;
      const RefDistances d = ref_distances2(a, n, [&](int e) { return outer_pair[e0 + e].other; });
      for (int e = 0; e < n; e++) {
        const OuterEntry &o = outer_pair[e0 + e];
        const bool is_near = d.within(refs[a], e, trim_s);
        const char mark = set_near(o.p, o.ii, is_near, is_near ? d.gap(refs[a], e) : 0.0)
            ? ROW_PAIRS
            : (is_near ? ROW_GAPS : ROW_CLEAN);
        if (mark > row_dirty[o.ii]) {
          if (row_dirty[o.ii] == ROW_CLEAN) dirty_rows.push_back(o.ii);
          row_dirty[o.ii] = mark;
        }
      }
    }
    for (const int ii : dirty_rows)
      if (row_dirty[ii] == ROW_PAIRS) collect_row(ii);
    if (!dirty_rows.empty()) patch_near_flat();
  }
  if (scope != TRIM_MOVED) {
    flatten_near();
    // every rod is at its reference
    drift_per_rod = false;
    drift_common = 0.0;
  }
  refs_common = scope != TRIM_MOVED;
  refs_outer = scope == TRIM_NEW_LIST || scope == TRIM_ALL_PAIRS;
  if (refs_common) box_of(trim_box);
  trim_count[scope] += 1.0;
}

// how often the trimmed list was made since the pair style was created: for a new neighbor
// list, by a check of every pair, for the rods that moved
void *PairSpherocylHooke::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "trim_new_list") == 0) return &trim_count[TRIM_NEW_LIST];
  if (strcmp(str, "trim_all_pairs") == 0) return &trim_count[TRIM_ALL_PAIRS];
  if (strcmp(str, "trim_moved") == 0) return &trim_count[TRIM_MOVED];
  if (strcmp(str, "trim_outer_pairs") == 0) return &trim_count[TRIM_OUTER_PAIRS];
  if (strcmp(str, "trim_gap_skips") == 0) return &gap_skips;
  return nullptr;
}

/* ----------------------------------------------------------------------
   contact statistics
------------------------------------------------------------------------- */

void PairSpherocylHooke::request_contact_stats(bool per_atom)
{
  stats_flag = 1;
  if (per_atom) stats_peratom = 1;
}

bool PairSpherocylHooke::contact_sums_wanted()
{
  if (update->setupflag) return true;
  const bigint n = update->ntimestep;
  bool want = output->any_time_dumps && output->next_time_dump_any == n;
  // every compute asked: matchstep() also drops the steps that have passed
  for (auto *c : stats_computes)
    if (c->matchstep(n)) want = true;
  return want;
}

ContactStats PairSpherocylHooke::contact_stats()
{
  return {stats_now.contacts, onsets_total, stats_now.overlap};
}

double *PairSpherocylHooke::contact_counts()
{
  return contact_count;
}

int PairSpherocylHooke::pack_reverse_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; i++) buf[i] = contact_count[first + i];
  return n;
}

void PairSpherocylHooke::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int i = 0; i < n; i++) contact_count[list[i]] += buf[i];
}

/* ----------------------------------------------------------------------
   pair_style spherocyl/hooke [damping reduced|effective] [limit_damping] [parallel ANGLE]
                              [timestep_check yes|no]
------------------------------------------------------------------------- */

void PairSpherocylHooke::settings(int narg, char **arg)
{
  damping_mode = DAMP_REDUCED;
  limit_damping = 0;
  parallel_angle = PARALLEL_ANGLE_DEFAULT;
  timestep_check = 1;
  trim_mode = TRIM_AUTO;
  trim_skin = -1.0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "damping") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style spherocyl/hooke damping", error);
      if (strcmp(arg[iarg + 1], "reduced") == 0) damping_mode = DAMP_REDUCED;
      else if (strcmp(arg[iarg + 1], "effective") == 0) damping_mode = DAMP_EFFECTIVE;
      else
        error->all(FLERR, "Unknown pair_style spherocyl/hooke damping mode {}: "
                   "use reduced or effective", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "limit_damping") == 0) {
      limit_damping = 1;
      iarg++;
    } else if (strcmp(arg[iarg], "parallel") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style spherocyl/hooke parallel", error);
      parallel_angle = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(parallel_angle >= 0.0 && parallel_angle < 90.0))
        error->all(FLERR, "Pair_style spherocyl/hooke parallel angle {} must be in [0, 90) "
                   "degrees", parallel_angle);
      iarg += 2;
    } else if (strcmp(arg[iarg], "neigh_trim") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style spherocyl/hooke neigh_trim", error);
      if (strcmp(arg[iarg + 1], "auto") == 0) trim_mode = TRIM_AUTO;
      else trim_mode = utils::logical(FLERR, arg[iarg + 1], false, lmp) ? TRIM_YES : TRIM_NO;
      iarg += 2;
    } else if (strcmp(arg[iarg], "trim_skin") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style spherocyl/hooke trim_skin", error);
      trim_skin = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(trim_skin >= 0.0))
        error->all(FLERR, "Pair_style spherocyl/hooke trim_skin {} must be >= 0", trim_skin);
      iarg += 2;
    } else if (strcmp(arg[iarg], "trim_outer") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style spherocyl/hooke trim_outer", error);
      trim_outer = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(trim_outer >= 0.0))
        error->all(FLERR, "Pair_style spherocyl/hooke trim_outer {} must be >= 0", trim_outer);
      iarg += 2;
    } else if (strcmp(arg[iarg], "timestep_check") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style spherocyl/hooke timestep_check", error);
      timestep_check = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown pair_style spherocyl/hooke keyword {}", arg[iarg]);
    }
  }
}

/* ----------------------------------------------------------------------
   a named set from a parameter file: lines "NAME keyword value ...", '#' comments
------------------------------------------------------------------------- */

std::vector<std::string> PairSpherocylHooke::read_parameter_set(const std::string &file,
                                                                 const std::string &name)
{
  std::string line;
  int found = 0;
  if (comm->me == 0) {
    FILE *fp = utils::open_potential(file, lmp, nullptr);
    if (!fp)
      error->one(FLERR, "Cannot open pair_coeff spherocyl/hooke parameter file {}: {}", file,
                 utils::getsyserror());
    char buf[1024];
    while (fgets(buf, sizeof(buf), fp)) {
      std::string text = utils::trim_comment(buf);
      auto words = utils::split_words(text);
      if (!words.empty() && words[0] == name) {
        line = text;
        found = 1;
        break;
      }
    }
    fclose(fp);
  }
  MPI_Bcast(&found, 1, MPI_INT, 0, world);
  if (!found)
    error->all(FLERR, "Parameter set {} not found in pair_coeff spherocyl/hooke file {}", name,
               file);
  int n = line.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  line.resize(n);
  MPI_Bcast(&line[0], n, MPI_CHAR, 0, world);
  auto words = utils::split_words(line);
  words.erase(words.begin());
  return words;
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn K en E [kt KT] [gammat G] [mu M]
   pair_coeff I J FILE SET [keyword value ...]   (keywords override the set)
------------------------------------------------------------------------- */

void PairSpherocylHooke::coeff(int narg, char **arg)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "pair_coeff spherocyl/hooke", error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const bool keyword_first = SpherocylCoeffs::is_keyword(arg[2]);

  std::vector<std::string> words;
  int iarg = 2;
  if (!keyword_first) {
    words = read_parameter_set(arg[2], arg[3]);
    iarg = 4;
  }
  for (int k = iarg; k < narg; k++) words.emplace_back(arg[k]);
  const ContactCoeffs c = SpherocylCoeffs::parse(lmp, words, "pair_coeff spherocyl/hooke");

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      coeffs[i][j] = coeffs[j][i] = c;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients (no type pair set)");
}

/* ----------------------------------------------------------------------
   fix neigh/history: friction needs the tangential spring, the contact statistics the
   "touching at the previous step" of each pair
------------------------------------------------------------------------- */

bool PairSpherocylHooke::friction_anywhere() const
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && coeffs[i][j].kt > 0.0) return true;
  return false;
}

bool PairSpherocylHooke::history_needed() const
{
  return stats_flag || friction_anywhere();
}

/* ---------------------------------------------------------------------- */

void PairSpherocylHooke::init_style()
{
  avec = AtomVecSpherocyl::of(atom);
  if (!avec) error->all(FLERR, "Pair style spherocyl/hooke requires atom_style spherocyl");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style spherocyl/hooke requires ghost atoms store velocity: "
               "use comm_modify vel yes");
  if (domain->dimension != 3) error->all(FLERR, "Pair style spherocyl/hooke requires a 3d simulation");

  use_history = history_needed() ? 1 : 0;
  // computes exist before the run's init (defined after the pair, deleted only between runs)
  stats_computes = modify->get_compute_by_style("^contacts/spherocyl");

  // a plain cutoff list: size lists would use only the cap radius
  if (use_history) neighbor->add_request(this, NeighConst::REQ_HISTORY);
  else neighbor->add_request(this, NeighConst::REQ_DEFAULT);

  dt = update->dt;

  // the trimmed list keeps each rod's size from its last check: sizes may change only where
  // the neighbor list is made again (atoms migrate), not at any step as with fix adapt
  const Fix *resizer = SpherocylGuards::size_changing_fix(lmp);
  shapes_fixed = resizer == nullptr;
  if (resizer && trim_mode == TRIM_YES)
    error->all(FLERR, "Pair style spherocyl/hooke neigh_trim yes: fix {} (style {}) can change "
               "rod sizes at any step, which the trimmed list does not follow; use neigh_trim "
               "auto (off with a fix adapt) or no", resizer->id, resizer->style);

  // the history lives in one fix with a fixed ID
  // pair_match() returns the only instance for any nsub, so two differ only if there are two
  Pair *first = force->pair_match("^spherocyl/hooke", 0, 1);
  if (use_history && first != force->pair_match("^spherocyl/hooke", 0, 2))
    error->all(FLERR, "Pair style spherocyl/hooke with {} can be used only once in pair_style "
               "hybrid", friction_anywhere() ? "friction (kt > 0)" : "contact statistics");

  if (use_history && !fix_history) {
    auto fix = modify->get_fix_by_id(HISTORY_ID);
    if (fix) fix_history = dynamic_cast<FixNeighHistory *>(fix);
    else
      fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
          DUMMY_ID, fmt::format("{} all NEIGH_HISTORY {}", HISTORY_ID, SIZE_HISTORY), 1));
    if (!fix_history) error->all(FLERR, "Could not create fix neigh/history {}", HISTORY_ID);
  }
  if (fix_history) {
    fix_history->pair = this;
    // a cutoff list carries no "touching" bit: keep the history of every listed pair
    fix_history->use_bit_flag = 0;
  }

  // the largest extent l/2 + r of each type sets the cutoffs
  const int ntypes = atom->ntypes;
  std::vector<double> local(ntypes + 1, 0.0);
  const double *radius = atom->radius, *length = avec->length;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    local[type[i]] = MAX(local[type[i]], rod_extent(radius[i], length[i]));
  MPI_Allreduce(local.data(), extent_type, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  check_rods_fit_box();
  check_timestep();
}

/* ----------------------------------------------------------------------
   the cutoffs (and the /kk kernel's pre-test, spherocyl_contact with ExtentBoundedRod) hold
   while no rod reaches farther from its centre than the largest l/2 + r of its type when the
   run started. Rods appear or change shape only where atoms migrate (fix pour, fix deposit,
   fix spherocyl/shape at pre_exchange), so a check at each neighbor list build finds any.
------------------------------------------------------------------------- */

void PairSpherocylHooke::check_extents() const
{
  const double *radius = atom->radius, *length = avec->length;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    if (rod_extent(radius[i], length[i]) > extent_type[type[i]]) extent_error(i);
}

void PairSpherocylHooke::extent_error(int i) const
{
  const int t = atom->type[i];
  error->one(FLERR, "Pair style spherocyl/hooke: atom {} of type {} reaches l/2 + r = {:.8g} "
             "from its centre, beyond the largest extent {:.8g} of type {} when the run "
             "started, which set the pair cutoffs: its contacts would be missed. Give atoms "
             "inserted during a run their shape with fix spherocyl/shape (it checks the "
             "cutoffs), or create an atom of that size and type before the run", atom->tag[i], t,
             rod_extent(atom->radius[i], avec->length[i]), extent_type[t], t);
}

/* ----------------------------------------------------------------------
   the shortest collision time of the type pairs present, from the smallest mass of each
   type: a warning when dt > t_c / 10 (poorly resolved contacts), an error when dt > t_c / 2
   (contacts then gain energy or pass through), unless timestep_check no
------------------------------------------------------------------------- */

void PairSpherocylHooke::check_timestep()
{
  const int ntypes = atom->ntypes;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> local(ntypes + 1, inf), mmin(ntypes + 1, inf);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = MIN(local[atom->type[i]], atom->rmass[i]);
  MPI_Allreduce(local.data(), mmin.data(), ntypes + 1, MPI_DOUBLE, MPI_MIN, world);

  double tc_min = inf;
  int ti = 0, tj = 0;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (!setflag[i][j] && !(setflag[i][i] && setflag[j][j])) continue;
      if (!(mmin[i] < inf && mmin[j] < inf)) continue;
      const ContactCoeffs c = setflag[i][j] ? coeffs[i][j] : mixed_coeffs(coeffs[i][i], coeffs[j][j]);
      const double tc = collision_time(c.kn, reduced_mass(mmin[i], mmin[j]), c.en);
      if (tc < tc_min) {
        tc_min = tc;
        ti = i;
        tj = j;
      }
    }
  if (!(tc_min < inf) || comm->me != 0) return;
  const double ratio = update->dt / tc_min;
  const std::string what = fmt::format("timestep {} is {:.3g} collision times t_c = {:.6g} of "
                                       "types {} {} (from kn, en and their smallest masses)",
                                       update->dt, ratio, tc_min, ti, tj);
  if (ratio > DT_ERROR && timestep_check)
    error->one(FLERR, "Pair style spherocyl/hooke: {}; above t_c/2 contacts gain energy or "
               "pass through each other: use a timestep of t_c/50 or less (or "
               "timestep_check no to run anyway)", what);
  if (ratio > DT_WARN)
    error->warning(FLERR, "Pair style spherocyl/hooke: {}; contacts are resolved poorly above "
                   "t_c/10 (t_c/50 keeps restitution within 0.1 %)", what);
}

/* ----------------------------------------------------------------------
   a rod as long as a periodic box edge (l + 2r >= distance between the box faces) would touch
   its own periodic image
------------------------------------------------------------------------- */

void PairSpherocylHooke::check_rods_fit_box()
{
  double longest = 0.0;
  for (int i = 1; i <= atom->ntypes; i++) longest = MAX(longest, 2.0 * extent_type[i]);
  const double *h = domain->h;
  // distances between opposite faces: V / |b x c|, V / |c x a|, V / |a x b|
  const double a[3] = {h[0], 0.0, 0.0}, b[3] = {h[5], h[1], 0.0}, c[3] = {h[4], h[3], h[2]};
  const double *edges[3][2] = {{b, c}, {c, a}, {a, b}};
  const double vol = h[0] * h[1] * h[2];
  for (int d = 0; d < 3; d++) {
    if (!domain->periodicity[d]) continue;
    double n[3];
    SpherocylKernel::cross3(edges[d][0], edges[d][1], n);
    const double gap = vol / std::sqrt(SpherocylKernel::dot3(n, n));
    if (longest >= gap)
      error->all(FLERR, "Pair style spherocyl/hooke: a rod of length l + 2r = {} does not fit "
                 "the periodic box ({} between the faces normal to dimension {}); it would "
                 "touch its own image", longest, gap, d + 1);
  }
}

/* ----------------------------------------------------------------------
   cutoff = sum of the largest extents; unset I,J mix as geometric means
------------------------------------------------------------------------- */

double PairSpherocylHooke::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    if (!setflag[i][i] || !setflag[j][j])
      error->all(FLERR, "Pair spherocyl/hooke coefficients for types {} {} are not set", i, j);
    coeffs[i][j] = coeffs[j][i] = mixed_coeffs(coeffs[i][i], coeffs[j][j]);
  }
  cut[i][j] = cut[j][i] = extent_type[i] + extent_type[j];
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairSpherocylHooke::reset_dt()
{
  dt = update->dt;
}

/* ----------------------------------------------------------------------
   one pair for compute pair/local; history is used but not advanced
------------------------------------------------------------------------- */

double PairSpherocylHooke::single(int i, int j, int itype, int jtype, double rsq,
                                  double /*factor_coul*/, double factor_lj, double &fforce)
{
  fforce = 0.0;
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  if (factor_lj == 0.0) return 0.0;

  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *length = avec->length, *rmass = atom->rmass;
  double *pq[2] = {atom->quat[i], atom->quat[j]};
  double *pos[2] = {x[i], x[j]}, *vel[2] = {v[i], v[j]}, *om[2] = {omega[i], omega[j]};
  const double rad[2] = {radius[i], radius[j]}, len[2] = {length[i], length[j]};
  const double mass[2] = {rmass[i], rmass[j]};
  const ContactRod ri = load_rod(AtomRod{pos, pq, vel, om, rad, len, mass, 0});
  const AtomRod rj = {pos, pq, vel, om, rad, len, mass, 1};

  double shear_copy[SIZE_HISTORY] = {0.0, 0.0, 0.0};
  double *shear = nullptr;
  if (use_history && coeffs[itype][jtype].kt > 0.0 && fix_history && fix_history->firstvalue) {
    const int jnum = list->numneigh[i];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      neighprev++;
      if (neighprev >= jnum) neighprev = 0;
      if ((jlist[neighprev] & NEIGHMASK) == j) {
        for (int k = 0; k < SIZE_HISTORY; k++)
          shear_copy[k] = fix_history->firstvalue[i][SIZE_HISTORY * neighprev + k];
        break;
      }
    }
    shear = shear_copy;
  }

  ContactResult res;
  if (!spherocyl_contact(ri, rj, coeffs[itype][jtype], contact_settings(0), factor_lj, shear,
                         res))
    return 0.0;

  // projection on the centre line, so that fforce * del is the central part of F
  const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  if (rsq > 0.0) fforce = dot3(res.cf.f, del) / rsq;
  for (int k = 0; k < 3; k++) {
    svector[k] = res.cf.f[k];
    svector[6 + k] = res.g.c[k];
    svector[9 + k] = res.g.n[k];
  }
  svector[3] = factor_lj * res.cf.fnormal;
  svector[4] = factor_lj * res.cf.ftang;
  svector[5] = res.g.delta;
  return res.cf.energy;
}

/* ---------------------------------------------------------------------- */

void PairSpherocylHooke::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const ContactCoeffs &c = coeffs[i][j];
        const double w[5] = {c.kn, c.en, c.kt, c.gammat, c.mu};
        fwrite(w, sizeof(double), 5, fp);
      }
    }
  }
}

void PairSpherocylHooke::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++) {
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        double w[5];
        if (me == 0) utils::sfread(FLERR, w, sizeof(double), 5, fp, nullptr, error);
        MPI_Bcast(w, 5, MPI_DOUBLE, 0, world);
        coeffs[i][j] = coeffs[j][i] = contact_coeffs(w[0], w[1], w[2], w[3], w[4]);
      }
    }
  }
}

void PairSpherocylHooke::write_restart_settings(FILE *fp)
{
  fwrite(&damping_mode, sizeof(int), 1, fp);
  fwrite(&limit_damping, sizeof(int), 1, fp);
  fwrite(&parallel_angle, sizeof(double), 1, fp);
  fwrite(&timestep_check, sizeof(int), 1, fp);
  fwrite(&trim_mode, sizeof(int), 1, fp);
  fwrite(&trim_skin, sizeof(double), 1, fp);
}

void PairSpherocylHooke::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &damping_mode, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &limit_damping, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &parallel_angle, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &timestep_check, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &trim_mode, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &trim_skin, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&damping_mode, 1, MPI_INT, 0, world);
  MPI_Bcast(&limit_damping, 1, MPI_INT, 0, world);
  MPI_Bcast(&parallel_angle, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&timestep_check, 1, MPI_INT, 0, world);
  MPI_Bcast(&trim_mode, 1, MPI_INT, 0, world);
  MPI_Bcast(&trim_skin, 1, MPI_DOUBLE, 0, world);
}

/* ---------------------------------------------------------------------- */

void PairSpherocylHooke::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    const ContactCoeffs &c = coeffs[i][i];
    utils::print(fp, "{} kn {:.17g} en {:.17g} kt {:.17g} gammat {:.17g} mu {:.17g}\n", i, c.kn,
               c.en, c.kt, c.gammat, c.mu);
  }
}

void PairSpherocylHooke::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      const ContactCoeffs &c = coeffs[i][j];
      utils::print(fp, "{} {} kn {:.17g} en {:.17g} kt {:.17g} gammat {:.17g} mu {:.17g}\n", i, j,
                 c.kn, c.en, c.kt, c.gammat, c.mu);
    }
}

/* ---------------------------------------------------------------------- */

double PairSpherocylHooke::memory_usage()
{
  auto bytes = [](const auto &vec) {
    return (double) vec.capacity() * sizeof(typename std::decay_t<decltype(vec)>::value_type);
  };
  // the trimmed list: per pair keep, gap, near; per outer pair two entries; per rod the
  // rest
  const double trimmed_list = bytes(pair_start) + bytes(near_count) + bytes(near) +
      bytes(near_flat) + bytes(row_dirty) + bytes(dirty_rows) + bytes(keep) + bytes(pair_gap) +
      bytes(outer_start) + bytes(outer_pair) + bytes(outer_row_start) + bytes(outer_row_pair) +
      bytes(moved_list) + bytes(trim_x) + bytes(trim_q) + bytes(outer_x) +
      bytes(outer_q) + bytes(image_of) + bytes(images_start) + bytes(images) + bytes(refs) +
      bytes(flat_next) + bytes(drift) + bytes(row_scratch);
  return Pair::memory_usage() + (double) nmax_count * sizeof(double) + trimmed_list;
}
