/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "fix_wall_spherocyl.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "math_const.h"
#include "memory.h"
#include "region.h"
#include "spherocyl_atom_rod.h"
#include "spherocyl_coeffs.h"
#include "spherocyl_wall.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SpherocylKernel;

static constexpr double BIG = 1.0e20;
// time step limits in collision times of the lightest rod with the wall (as the pair style)
static constexpr double DT_WARN = 0.1, DT_ERROR = 0.5;
// region walls: golden-section bracket at which the closest point counts as found, in cap
// radii: the contact point is then within 1e-5 r of the closest one along the axis, the
// distance within 1/2 kappa (1e-5 r)^2 (kappa: curvature of d(s))
static constexpr double REFINE_TOL = 1.0e-5;

/* ---------------------------------------------------------------------- */

FixWallSpherocyl::FixWallSpherocyl(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), avec(nullptr), coeffs{}, wallstyle(-1), has_lo(0), has_hi(0),
    lo(-BIG), hi(BIG), cylradius(0.0), idregion(nullptr), region(nullptr), nsamples(0),
    wiggle(0), wshear(0), motion_dim(-1), amplitude(0.0), period(0.0), omega_wiggle(0.0),
    vshear(0.0), time_origin(0), damping_mode(0), limit_damping(0), timestep_check(1),
    dt(0.0), use_history(0), nhist(0), history(nullptr), sums_local{}, sums_all{},
    sums_reduced(0)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix wall/spherocyl", error);
  avec = AtomVecSpherocyl::of(atom);
  if (!avec)
    error->all(FLERR, "Fix wall/spherocyl requires atom_style spherocyl (atom style is {})",
               atom->atom_style);
  if (domain->dimension != 3) error->all(FLERR, "Fix wall/spherocyl requires a 3d simulation");

  // coefficients as pair_coeff spherocyl/hooke gives them, up to the wall style
  int iarg = 3;
  std::vector<std::string> words;
  while (iarg < narg && SpherocylCoeffs::is_keyword(arg[iarg])) {
    words.emplace_back(arg[iarg]);
    if (iarg + 1 < narg) words.emplace_back(arg[iarg + 1]);
    iarg += 2;
  }
  coeffs = SpherocylCoeffs::parse(lmp, words, "fix wall/spherocyl");
  parse_wall(narg, arg, iarg);
  parse_keywords(narg, arg, iarg);

  use_history = coeffs.kt > 0.0 ? 1 : 0;
  if (use_history) {
    // planes: lower and upper wall; cylinder: one; region: count, then (wall id, spring)
    if (wallstyle == ZCYLINDER) nhist = 3;
    else if (wallstyle == REGION) nhist = 1 + 4 * region->cmax;
    else nhist = 6;
    restart_peratom = 1;
    FixWallSpherocyl::grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    for (int i = 0; i < atom->nlocal; i++) FixWallSpherocyl::set_arrays(i);
  }

  scalar_flag = 1;
  extscalar = 1;
  energy_global_flag = 1;
  vector_flag = 1;
  size_vector = (wallstyle == ZCYLINDER || wallstyle == REGION) ? SUM_CONTACTS + 1 : SUM_ENERGY;
  extvector = 1;
  global_freq = 1;
  dynamic_group_allow = 1;
  restart_global = 1;    // the time origin of wiggle
  time_origin = update->ntimestep;
}

/* ---------------------------------------------------------------------- */

FixWallSpherocyl::~FixWallSpherocyl()
{
  if (copymode) return;
  if (use_history) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(history);
  delete[] idregion;
}

/* ----------------------------------------------------------------------
   wallstyle args: xplane|yplane|zplane lo hi (NULL: none), zcylinder R, region ID
------------------------------------------------------------------------- */

void FixWallSpherocyl::parse_wall(int narg, char **arg, int &iarg)
{
  if (iarg >= narg)
    error->all(FLERR, "Fix wall/spherocyl needs a wall style after the coefficients: xplane, "
               "yplane, zplane, zcylinder or region");
  const std::string style = arg[iarg];
  if (style == "xplane" || style == "yplane" || style == "zplane") {
    if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix wall/spherocyl " + style, error);
    wallstyle = style[0] - 'x';
    has_lo = strcmp(arg[iarg + 1], "NULL") != 0;
    has_hi = strcmp(arg[iarg + 2], "NULL") != 0;
    if (has_lo) lo = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (has_hi) hi = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
    if (!has_lo && !has_hi)
      error->all(FLERR, "Fix wall/spherocyl {}: lo and hi cannot both be NULL", style);
    if (has_lo && has_hi && !(lo < hi))
      error->all(FLERR, "Fix wall/spherocyl {}: lo = {} must be below hi = {}", style, lo, hi);
    if (domain->periodicity[wallstyle])
      error->all(FLERR, "Fix wall/spherocyl {} cannot be used in a periodic dimension", style);
    iarg += 3;
  } else if (style == "zcylinder") {
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/spherocyl zcylinder", error);
    wallstyle = ZCYLINDER;
    cylradius = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!(cylradius > 0.0))
      error->all(FLERR, "Fix wall/spherocyl zcylinder radius {} must be > 0", cylradius);
    if (domain->xperiodic || domain->yperiodic)
      error->all(FLERR, "Fix wall/spherocyl zcylinder cannot be used with periodic x or y");
    iarg += 2;
  } else if (style == "region") {
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/spherocyl region", error);
    wallstyle = REGION;
    idregion = utils::strdup(arg[iarg + 1]);
    region = domain->get_region_by_id(idregion);
    if (!region) error->all(FLERR, "Region {} for fix wall/spherocyl does not exist", idregion);
    iarg += 2;
  } else {
    error->all(FLERR, "Unknown fix wall/spherocyl keyword or wall style {}: expected kn, en, "
               "kt, gammat, mu, then xplane, yplane, zplane, zcylinder or region", style);
  }
}

/* ----------------------------------------------------------------------
   wiggle dim A period | shear dim v | damping reduced|effective | limit_damping |
   samples N | timestep_check yes|no
------------------------------------------------------------------------- */

void FixWallSpherocyl::parse_keywords(int narg, char **arg, int iarg)
{
  auto dimension = [&](const char *word, const char *key) {
    if (strcmp(word, "x") == 0) return 0;
    if (strcmp(word, "y") == 0) return 1;
    if (strcmp(word, "z") == 0) return 2;
    error->all(FLERR, "Fix wall/spherocyl {} dimension {} must be x, y or z", key, word);
    return -1;
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "wiggle") {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix wall/spherocyl wiggle", error);
      motion_dim = dimension(arg[iarg + 1], "wiggle");
      amplitude = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      period = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(period > 0.0))
        error->all(FLERR, "Fix wall/spherocyl wiggle period {} must be > 0", period);
      wiggle = 1;
      iarg += 4;
    } else if (key == "shear") {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix wall/spherocyl shear", error);
      motion_dim = dimension(arg[iarg + 1], "shear");
      vshear = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      wshear = 1;
      iarg += 3;
    } else if (key == "damping") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/spherocyl damping", error);
      if (strcmp(arg[iarg + 1], "reduced") == 0) damping_mode = 0;
      else if (strcmp(arg[iarg + 1], "effective") == 0) damping_mode = 1;
      else
        error->all(FLERR, "Unknown fix wall/spherocyl damping mode {}: use reduced or effective",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "limit_damping") {
      limit_damping = 1;
      iarg++;
    } else if (key == "samples") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/spherocyl samples", error);
      nsamples = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nsamples < 1) error->all(FLERR, "Fix wall/spherocyl samples {} must be >= 1", nsamples);
      if (wallstyle != REGION)
        error->all(FLERR, "Fix wall/spherocyl samples applies to region walls only (planes "
                   "and cylinders are exact)");
      iarg += 2;
    } else if (key == "timestep_check") {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "fix wall/spherocyl timestep_check", error);
      timestep_check = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown fix wall/spherocyl keyword {}", key);
    }
  }

  if (wiggle && wshear) error->all(FLERR, "Fix wall/spherocyl cannot both wiggle and shear");
  if ((wiggle || wshear) && wallstyle == REGION)
    error->all(FLERR, "Fix wall/spherocyl region walls move with their region (region ... move "
               "or rotate), not with wiggle or shear");
  if (wiggle && wallstyle == ZCYLINDER && motion_dim != 2)
    error->all(FLERR, "Fix wall/spherocyl zcylinder can wiggle only along z");
  if (wshear && wallstyle <= ZPLANE && motion_dim == wallstyle)
    error->all(FLERR, "Fix wall/spherocyl shear of a plane must be along the plane, not along "
               "its normal");
  if (wiggle) omega_wiggle = 2.0 * MathConst::MY_PI / period;
}

/* ---------------------------------------------------------------------- */

int FixWallSpherocyl::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixWallSpherocyl::init()
{
  avec = AtomVecSpherocyl::of(atom);
  if (!avec) error->all(FLERR, "Fix wall/spherocyl requires atom_style spherocyl");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix wall/spherocyl does not support run_style respa");
  dt = update->dt;
  if (wallstyle == REGION) {
    region = domain->get_region_by_id(idregion);
    if (!region) error->all(FLERR, "Region {} for fix wall/spherocyl does not exist", idregion);
    if (use_history && nhist != 1 + 4 * region->cmax)
      error->all(FLERR, "Region {} of fix wall/spherocyl {} has changed its number of walls",
                 idregion, id);
  }
  check_timestep();
}

/* ----------------------------------------------------------------------
   collision time of the lightest rod of the group with the wall (reduced mass = its mass):
   a warning above t_c/10, an error above t_c/2 (timestep_check no: a warning), as the pair
------------------------------------------------------------------------- */

void FixWallSpherocyl::check_timestep()
{
  const double inf = std::numeric_limits<double>::infinity();
  double mlocal = inf, mmin = inf;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mlocal = MIN(mlocal, atom->rmass[i]);
  MPI_Allreduce(&mlocal, &mmin, 1, MPI_DOUBLE, MPI_MIN, world);
  if (!(mmin < inf) || comm->me != 0) return;
  const double tc = collision_time(coeffs.kn, mmin, coeffs.en);
  const double ratio = update->dt / tc;
  const std::string what = fmt::format("timestep {} is {:.3g} collision times t_c = {:.6g} of "
                                       "the lightest rod with the wall (from kn, en, its mass)",
                                       update->dt, ratio, tc);
  if (ratio > DT_ERROR && timestep_check)
    error->one(FLERR, "Fix wall/spherocyl {}: {}; above t_c/2 rods gain energy or pass the "
               "wall: use a timestep of t_c/50 or less (or timestep_check no)", id, what);
  if (ratio > DT_WARN)
    error->warning(FLERR, "Fix wall/spherocyl {}: {}; contacts are resolved poorly above "
                   "t_c/10", id, what);
}

/* ---------------------------------------------------------------------- */

void FixWallSpherocyl::setup(int vflag)
{
  post_force(vflag);
}

void FixWallSpherocyl::reset_dt()
{
  dt = update->dt;
}

ContactSettings FixWallSpherocyl::contact_settings() const
{
  return {damping_mode, limit_damping, update->setupflag ? 0 : 1, dt, 0.0};
}

/* ----------------------------------------------------------------------
   fix wall/gran's motion: wiggle moves a plane along its normal by A (1 - cos wt) and gives
   the wall the velocity A w sin wt along dim; shear gives it vshear along dim (a z cylinder
   sheared along x or y turns about z instead: zcylinder_surface_velocity)
------------------------------------------------------------------------- */

void FixWallSpherocyl::wall_motion(double &wlo, double &whi, double vwall[3]) const
{
  wlo = lo;
  whi = hi;
  vwall[0] = vwall[1] = vwall[2] = 0.0;
  if (wiggle) {
    const double arg = omega_wiggle * (update->ntimestep - time_origin) * dt;
    if (motion_dim == wallstyle) {
      wlo = lo + amplitude - amplitude * cos(arg);
      whi = hi + amplitude - amplitude * cos(arg);
    }
    vwall[motion_dim] = amplitude * omega_wiggle * sin(arg);
  } else if (wshear && !(wallstyle == ZCYLINDER && motion_dim != 2)) {
    vwall[motion_dim] = vshear;
  }
}

/* ---------------------------------------------------------------------- */

void FixWallSpherocyl::post_force(int /*vflag*/)
{
  for (double &s : sums_local) s = 0.0;
  sums_reduced = 0;
  if (wallstyle == REGION) region_walls();
  else fixed_walls();
}

void FixWallSpherocyl::add_contact(int i, const ContactResult &res, int sum_slot)
{
  const ContactForce &cf = res.cf;
  for (int k = 0; k < 3; k++) {
    atom->f[i][k] += cf.f[k];
    atom->torque[i][k] += cf.torque_i[k];
    sums_local[k] -= cf.f[k];    // the force of the rod on the wall
    if (sum_slot >= 0) sums_local[sum_slot + k] -= cf.f[k];
  }
  sums_local[SUM_CONTACTS] += 1.0;
  sums_local[SUM_ENERGY] += cf.energy;
}

/* ----------------------------------------------------------------------
   planes and the z cylinder: exact closest points (spherocyl_wall.h)
------------------------------------------------------------------------- */

FixedWalls FixWallSpherocyl::fixed_walls_now() const
{
  FixedWalls w;
  w.style = wallstyle == ZCYLINDER ? WALL_ZCYLINDER : wallstyle;
  w.has_lo = has_lo;
  w.has_hi = has_hi;
  w.radius = cylradius;
  wall_motion(w.lo, w.hi, w.vwall);
  w.vturn = (wallstyle == ZCYLINDER && wshear && motion_dim != 2) ? vshear : 0.0;
  return w;
}

void FixWallSpherocyl::fixed_walls()
{
  const FixedWalls walls = fixed_walls_now();
  const ContactSettings settings = contact_settings();
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  ContactResult res[2];
  int which[2];
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const ContactRod ri = load_rod(atom_rod(atom, avec->length, i));
    const int n = fixed_wall_contacts(ri, walls, coeffs, settings,
                                      use_history ? history[i] : nullptr, res, which);
    for (int k = 0; k < n; k++)
      add_contact(i, res[k], wallstyle == ZCYLINDER ? -1 : (which[k] == 0 ? SUM_LO : SUM_HI));
  }
}

/* ----------------------------------------------------------------------
   region walls. Region::surface() gives the distance of one point to each wall (face) of the
   region within a cutoff. For each rod it is asked at N + 1 points along the axis (both ends
   and N - 1 between, spacing ds <= r by default), with cutoff r + ds/2: the distance to a
   face is 1-Lipschitz along the axis, so every face closer than r to some axis point is seen.
   Each face's closest sample is then refined by golden-section search over the neighbouring
   intervals. Exact where the distance along the axis has its minimum at an end (flat faces,
   the insides of spheres, cylinders, cones); unimodal otherwise (the outside of a convex
   region) to REFINE_TOL; in general the overlap is underestimated by at most ds/2.
------------------------------------------------------------------------- */

void FixWallSpherocyl::region_walls()
{
  const int dynamic = region->dynamic_check();
  if (dynamic) {
    region->prematch();
    region->set_velocity();
  }
  const ContactSettings settings = contact_settings();
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const ContactRod ri = load_rod(atom_rod(atom, avec->length, i));
    const double h = ri.half_length, r = ri.radius;
    int n = 0;
    if (h > 0.0) n = nsamples > 0 ? nsamples : MAX(1, static_cast<int>(std::ceil(2.0 * h / r)));
    const double ds = n > 0 ? 2.0 * h / n : 0.0;
    const double cutoff = r + 0.5 * ds;

    // a centre inside a simple region (not a union or intersection, whose faces hide one
    // another) and farther than h + r from every face: the whole rod is farther than r (one
    // query instead of n + 1)
    hits.clear();
    touching.clear();
    if (h > 0.0 && region->nregion == 1 && region->match(ri.x[0], ri.x[1], ri.x[2]) &&
        region->surface(ri.x[0], ri.x[1], ri.x[2], h + r) == 0) {
      if (use_history) region_keep_springs(i);
      continue;
    }

    // every face near the axis, with its closest sample
    auto probe = [&](double s, double cut, int only_wall) {
      const double p[3] = {ri.x[0] + s * ri.axis[0], ri.x[1] + s * ri.axis[1],
                           ri.x[2] + s * ri.axis[2]};
      const int nc = region->surface(p[0], p[1], p[2], cut);
      double found = BIG;
      for (int ic = 0; ic < nc; ic++) {
        const Region::Contact &c = region->contact[ic];
        if (only_wall >= 0 && c.iwall != only_wall) continue;
        FaceHit *hit = nullptr;
        for (auto &hh : hits)
          if (hh.iwall == c.iwall) hit = &hh;
        if (!hit) {
          hits.push_back({c.iwall, s, BIG, {0.0, 0.0, 0.0}});
          hit = &hits.back();
        }
        if (c.r < hit->d) *hit = FaceHit{c.iwall, s, c.r, {c.delx, c.dely, c.delz}};
        found = c.r;
      }
      return found;
    };
    for (int k = 0; k <= n; k++) probe(k == n ? h : -h + k * ds, cutoff, -1);
    if (n > 0) {
      const std::size_t nfaces = hits.size();
      for (std::size_t f = 0; f < nfaces; f++) {
        // a minimum between the samples is at most ds/2 below the closest sample
        if (hits[f].d - 0.5 * ds >= r) continue;
        const int iwall = hits[f].iwall;
        const double a = MAX(-h, hits[f].s - ds), b = MIN(h, hits[f].s + ds);
        double fmin;
        golden_section_min([&](double s) { return probe(s, cutoff + ds, iwall); }, a, b,
                           REFINE_TOL * r, fmin);
      }
    }

    for (const auto &hit : hits)
      if (hit.d < r && hit.d > 0.0) touching.push_back(hit.iwall);
    if (use_history) region_keep_springs(i);

    for (const auto &hit : hits) {
      if (!(hit.d < r && hit.d > 0.0)) continue;    // d = 0: the region gives no normal
      WallPoint wp;
      wp.s = hit.s;
      wp.d = hit.d;
      for (int k = 0; k < 3; k++) wp.n[k] = hit.del[k] / hit.d;
      double vwall[3] = {0.0, 0.0, 0.0};
      if (dynamic) {
        // the wall velocity at this contact: ask the region again at the contact's axis point
        double p[3] = {ri.x[0] + hit.s * ri.axis[0], ri.x[1] + hit.s * ri.axis[1],
                       ri.x[2] + hit.s * ri.axis[2]};
        const int nc = region->surface(p[0], p[1], p[2], cutoff + ds);
        for (int ic = 0; ic < nc; ic++)
          if (region->contact[ic].iwall == hit.iwall) region->velocity_contact(vwall, p, ic);
      }
      ContactResult res;
      double *shear = use_history ? region_spring(i, hit.iwall) : nullptr;
      if (wall_contact(ri, wp, vwall, coeffs, settings, shear, res)) add_contact(i, res, -1);
    }
  }
}

/* ----------------------------------------------------------------------
   region springs of atom i: history[i] = {count, (wall id, spring x y z) ...}
------------------------------------------------------------------------- */

void FixWallSpherocyl::region_keep_springs(int i)
{
  double *hist = history[i];
  const int n = static_cast<int>(hist[0]);
  int kept = 0;
  for (int k = 0; k < n; k++) {
    const int iwall = static_cast<int>(hist[1 + 4 * k]);
    bool still = false;
    for (int w : touching)
      if (w == iwall) still = true;
    if (!still) continue;
    if (kept != k)
      for (int m = 0; m < 4; m++) hist[1 + 4 * kept + m] = hist[1 + 4 * k + m];
    kept++;
  }
  hist[0] = kept;
}

double *FixWallSpherocyl::region_spring(int i, int iwall)
{
  double *hist = history[i];
  const int n = static_cast<int>(hist[0]);
  for (int k = 0; k < n; k++)
    if (static_cast<int>(hist[1 + 4 * k]) == iwall) return &hist[2 + 4 * k];
  if (n >= region->cmax)
    error->one(FLERR, "Fix wall/spherocyl {}: more than {} contacts of one rod with region {}",
               id, region->cmax, idregion);
  hist[1 + 4 * n] = iwall;
  for (int m = 0; m < 3; m++) hist[2 + 4 * n + m] = 0.0;
  hist[0] = n + 1;
  return &hist[2 + 4 * n];
}

/* ----------------------------------------------------------------------
   global output: energy (scalar), forces on the walls and contact count (vector)
------------------------------------------------------------------------- */

void FixWallSpherocyl::reduce_sums()
{
  if (sums_reduced) return;
  local_sums();
  MPI_Allreduce(sums_local, sums_all, NSUM, MPI_DOUBLE, MPI_SUM, world);
  sums_reduced = 1;
}

double FixWallSpherocyl::compute_scalar()
{
  reduce_sums();
  return sums_all[SUM_ENERGY];
}

double FixWallSpherocyl::compute_vector(int n)
{
  reduce_sums();
  return sums_all[n];
}

/* ----------------------------------------------------------------------
   global restart data: the time origin of wiggle, so that a restarted wall keeps its phase
------------------------------------------------------------------------- */

void FixWallSpherocyl::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list[1] = {static_cast<double>(time_origin)};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 1, fp);
}

void FixWallSpherocyl::restart(char *buf)
{
  const auto *list = reinterpret_cast<double *>(buf);
  time_origin = static_cast<bigint>(list[0]);
}

/* ----------------------------------------------------------------------
   per-atom springs: grow, copy, exchange, restart (as fix wall/gran)
------------------------------------------------------------------------- */

double FixWallSpherocyl::memory_usage()
{
  return use_history ? (double) atom->nmax * nhist * sizeof(double) : 0.0;
}

void FixWallSpherocyl::grow_arrays(int nmax)
{
  if (use_history) memory->grow(history, nmax, nhist, "wall/spherocyl:history");
}

void FixWallSpherocyl::copy_arrays(int i, int j, int /*delflag*/)
{
  if (!use_history) return;
  for (int m = 0; m < nhist; m++) history[j][m] = history[i][m];
}

void FixWallSpherocyl::set_arrays(int i)
{
  if (!use_history) return;
  for (int m = 0; m < nhist; m++) history[i][m] = 0.0;
}

int FixWallSpherocyl::pack_exchange(int i, double *buf)
{
  if (!use_history) return 0;
  for (int m = 0; m < nhist; m++) buf[m] = history[i][m];
  return nhist;
}

int FixWallSpherocyl::unpack_exchange(int nlocal, double *buf)
{
  if (!use_history) return 0;
  for (int m = 0; m < nhist; m++) history[nlocal][m] = buf[m];
  return nhist;
}

int FixWallSpherocyl::pack_restart(int i, double *buf)
{
  if (!use_history) return 0;
  buf[0] = nhist + 1;    // the first value is the length (atom->extra convention)
  for (int m = 0; m < nhist; m++) buf[1 + m] = history[i][m];
  return nhist + 1;
}

void FixWallSpherocyl::unpack_restart(int nlocal, int nth)
{
  if (!use_history) return;
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < nhist; k++) history[nlocal][k] = extra[nlocal][m++];
}

int FixWallSpherocyl::maxsize_restart()
{
  return use_history ? nhist + 1 : 0;
}

int FixWallSpherocyl::size_restart(int /*nlocal*/)
{
  return use_history ? nhist + 1 : 0;
}
