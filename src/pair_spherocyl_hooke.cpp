/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "pair_spherocyl_hooke.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "tokenizer.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace SpherocylKernel;

// one fix neigh/history per simulation (pair_style replaces the previous instance)
static const char HISTORY_ID[] = "NEIGH_HISTORY_SPHEROCYL";
static const char DUMMY_ID[] = "NEIGH_HISTORY_SPHEROCYL_DUMMY";
static constexpr int SIZE_HISTORY = 3;
enum { KN = 0, EN, KT, GAMMAT, MU };

/* ---------------------------------------------------------------------- */

PairSpherocylHooke::PairSpherocylHooke(LAMMPS *lmp) :
    Pair(lmp), kn(nullptr), en(nullptr), kt(nullptr), gammat(nullptr), mu(nullptr),
    gfac(nullptr), cut(nullptr), extent_type(nullptr), damping_mode(DAMP_REDUCED),
    limit_damping(0), use_history(0), dt(0.0), axis(nullptr), nmax_axis(0),
    fix_dummy(nullptr), fix_history(nullptr), avec(nullptr), neighprev(0)
{
  single_enable = 1;
  restartinfo = 1;
  writedata = 1;
  no_virial_fdotr_compute = 1;    // forces are not central; tally the centre-centre virial
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 0;              // cutoffs come from init_one, not from atom->radius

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
    memory->destroy(kn);
    memory->destroy(en);
    memory->destroy(kt);
    memory->destroy(gammat);
    memory->destroy(mu);
    memory->destroy(gfac);
    memory->destroy(cut);
    delete[] extent_type;
  }
  memory->destroy(axis);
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
  memory->create(kn, n, n, "pair:kn");
  memory->create(en, n, n, "pair:en");
  memory->create(kt, n, n, "pair:kt");
  memory->create(gammat, n, n, "pair:gammat");
  memory->create(mu, n, n, "pair:mu");
  memory->create(gfac, n, n, "pair:gfac");
  memory->create(cut, n, n, "pair:cut");
  extent_type = new double[n];
  for (int i = 0; i < n; i++) extent_type[i] = 0.0;
}

/* ----------------------------------------------------------------------
   space-frame axis of every owned and ghost rod, once per force evaluation
------------------------------------------------------------------------- */

void PairSpherocylHooke::update_axes()
{
  if (atom->nmax > nmax_axis) {
    nmax_axis = atom->nmax;
    memory->grow(axis, nmax_axis, 3, "pair:axis");
  }
  double **quat = atom->quat;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) quat_to_axis(quat[i], axis[i]);
}

/* ----------------------------------------------------------------------
   damping coefficient of one contact: gfac sqrt(kn m), m reduced mass of the pair (paper)
   or effective mass along the normal at the contact point (damping effective)
------------------------------------------------------------------------- */

double PairSpherocylHooke::contact_gamma(int i, int j, int itype, int jtype,
                                         const ContactGeom &g, const double *axis_i,
                                         const double *axis_j)
{
  const double *rmass = atom->rmass, *radius = atom->radius, *length = avec->length;
  return contact_damping(damping_mode == DAMP_EFFECTIVE, gfac[itype][jtype], kn[itype][jtype], g,
                         rmass[i], radius[i], length[i], axis_i, rmass[j], radius[j], length[j],
                         axis_j);
}

void PairSpherocylHooke::pair_params(int i, int j, int itype, int jtype, const ContactGeom &g,
                                     const double *axis_i, const double *axis_j,
                                     int update_history, ContactParams &p)
{
  p.kn = kn[itype][jtype];
  p.gamman = contact_gamma(i, j, itype, jtype, g, axis_i, axis_j);
  p.kt = kt[itype][jtype];
  p.gammat = gammat[itype][jtype];
  p.mu = mu[itype][jtype];
  p.dt = dt;
  p.limit_damping = limit_damping;
  p.update_history = update_history;
}

/* ---------------------------------------------------------------------- */

void PairSpherocylHooke::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  update_axes();

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *length = avec->length;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;
  // run 0 / setup: forces from the stored spring, which is not advanced
  const int update_history = update->setupflag ? 0 : 1;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = use_history ? fix_history->firstflag : nullptr;
  double **firstshear = use_history ? fix_history->firstvalue : nullptr;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double hi = 0.5 * length[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = use_history ? firsttouch[i] : nullptr;
    double *allshear = use_history ? firstshear[i] : nullptr;

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      const int jtype = type[j];

      ContactGeom g;
      if (factor_lj == 0.0 ||
          !contact_geometry(x[i], axis[i], hi, radius[i], x[j], axis[j], 0.5 * length[j],
                            radius[j], g)) {
        if (touch) {
          touch[jj] = 0;
          for (int k = 0; k < SIZE_HISTORY; k++) allshear[SIZE_HISTORY * jj + k] = 0.0;
        }
        continue;
      }

      double *shear = nullptr;
      if (touch) {
        touch[jj] = 1;
        if (kt[itype][jtype] > 0.0) shear = &allshear[SIZE_HISTORY * jj];
      }

      ContactParams p;
      pair_params(i, j, itype, jtype, g, axis[i], axis[j], update_history, p);
      ContactForce cf;
      hooke_force(g, v[i], omega[i], v[j], omega[j], p, shear, cf);

      if (factor_lj != 1.0) scale_contact(cf, factor_lj);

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
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, cf.energy, 0.0, cf.f[0], cf.f[1], cf.f[2],
                     x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]);
    }
  }
}

/* ----------------------------------------------------------------------
   pair_style spherocyl/hooke [damping reduced|effective] [limit_damping]
------------------------------------------------------------------------- */

void PairSpherocylHooke::settings(int narg, char **arg)
{
  damping_mode = DAMP_REDUCED;
  limit_damping = 0;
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
    } else {
      error->all(FLERR, "Unknown pair_style spherocyl/hooke keyword {}", arg[iarg]);
    }
  }
}

/* ----------------------------------------------------------------------
   keyword value pairs of pair_coeff (or of a parameter set): kn en kt gammat mu
------------------------------------------------------------------------- */

void PairSpherocylHooke::parse_coeff_keywords(const std::vector<std::string> &words,
                                              double c[5])
{
  static const char *names[5] = {"kn", "en", "kt", "gammat", "mu"};
  bool seen[5] = {false, false, false, false, false};
  for (std::size_t iw = 0; iw < words.size(); iw += 2) {
    int which = -1;
    for (int k = 0; k < 5; k++)
      if (words[iw] == names[k]) which = k;
    if (which < 0)
      error->all(FLERR, "Unknown pair_coeff spherocyl/hooke keyword {}: expected kn, en, kt, "
                 "gammat or mu", words[iw]);
    if (iw + 1 >= words.size())
      error->all(FLERR, "Missing value of pair_coeff spherocyl/hooke keyword {}", words[iw]);
    c[which] = utils::numeric(FLERR, words[iw + 1], false, lmp);
    seen[which] = true;
  }
  if (!seen[KN] || !seen[EN])
    error->all(FLERR, "Pair_coeff spherocyl/hooke needs both kn and en");
  if (!(c[KN] > 0.0))
    error->all(FLERR, "Pair_coeff spherocyl/hooke kn = {} must be > 0", c[KN]);
  if (!(c[EN] > 0.0 && c[EN] <= 1.0))
    error->all(FLERR, "Pair_coeff spherocyl/hooke en = {} must be in (0, 1]", c[EN]);
  if (!(c[KT] >= 0.0))
    error->all(FLERR, "Pair_coeff spherocyl/hooke kt = {} must be >= 0", c[KT]);
  if (!(c[GAMMAT] >= 0.0))
    error->all(FLERR, "Pair_coeff spherocyl/hooke gammat = {} must be >= 0", c[GAMMAT]);
  if (!(c[MU] >= 0.0))
    error->all(FLERR, "Pair_coeff spherocyl/hooke mu = {} must be >= 0", c[MU]);
  if (c[KT] == 0.0 && (c[GAMMAT] > 0.0 || c[MU] > 0.0))
    error->all(FLERR, "Pair_coeff spherocyl/hooke gammat and mu need a tangential spring kt > 0");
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

  static const char *keys[5] = {"kn", "en", "kt", "gammat", "mu"};
  bool keyword_first = false;
  for (auto &k : keys)
    if (strcmp(arg[2], k) == 0) keyword_first = true;

  std::vector<std::string> words;
  int iarg = 2;
  if (!keyword_first) {
    words = read_parameter_set(arg[2], arg[3]);
    iarg = 4;
  }
  for (int k = iarg; k < narg; k++) words.emplace_back(arg[k]);

  double c[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  parse_coeff_keywords(words, c);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      set_pair(i, j, c[KN], c[EN], c[KT], c[GAMMAT], c[MU]);
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients (no type pair set)");
}

void PairSpherocylHooke::set_pair(int i, int j, double kn_, double en_, double kt_,
                                  double gammat_, double mu_)
{
  kn[i][j] = kn[j][i] = kn_;
  en[i][j] = en[j][i] = en_;
  kt[i][j] = kt[j][i] = kt_;
  gammat[i][j] = gammat[j][i] = gammat_;
  mu[i][j] = mu[j][i] = mu_;
  gfac[i][j] = gfac[j][i] = damping_prefactor(en_);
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

  use_history = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && kt[i][j] > 0.0) use_history = 1;

  // a plain cutoff list: size lists would use only the cap radius
  if (use_history) neighbor->add_request(this, NeighConst::REQ_HISTORY);
  else neighbor->add_request(this, NeighConst::REQ_DEFAULT);

  dt = update->dt;

  // the friction history lives in one fix with a fixed ID
  // pair_match() returns the only instance for any nsub, so two differ only if there are two
  Pair *first = force->pair_match("^spherocyl/hooke", 0, 1);
  if (use_history && first != force->pair_match("^spherocyl/hooke", 0, 2))
    error->all(FLERR, "Pair style spherocyl/hooke with friction (kt > 0) can be used only once "
               "in pair_style hybrid");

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
    local[type[i]] = MAX(local[type[i]], 0.5 * length[i] + radius[i]);
  MPI_Allreduce(local.data(), extent_type, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  check_rods_fit_box();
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
    set_pair(i, j, sqrt(kn[i][i] * kn[j][j]), sqrt(en[i][i] * en[j][j]),
             sqrt(kt[i][i] * kt[j][j]), sqrt(gammat[i][i] * gammat[j][j]),
             sqrt(mu[i][i] * mu[j][j]));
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

  double **x = atom->x;
  double ai[3], aj[3];
  quat_to_axis(atom->quat[i], ai);
  quat_to_axis(atom->quat[j], aj);
  const double *length = avec->length;
  ContactGeom g;
  if (!contact_geometry(x[i], ai, 0.5 * length[i], atom->radius[i], x[j], aj, 0.5 * length[j],
                        atom->radius[j], g))
    return 0.0;

  double *shear = nullptr;
  double shear_copy[SIZE_HISTORY] = {0.0, 0.0, 0.0};
  if (use_history && kt[itype][jtype] > 0.0 && fix_history && fix_history->firstvalue) {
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

  ContactParams p;
  pair_params(i, j, itype, jtype, g, ai, aj, 0, p);
  ContactForce cf;
  hooke_force(g, atom->v[i], atom->omega[i], atom->v[j], atom->omega[j], p, shear, cf);

  // projection on the centre line, so that fforce * del is the central part of F
  const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  if (rsq > 0.0) fforce = factor_lj * dot3(cf.f, del) / rsq;
  for (int k = 0; k < 3; k++) {
    svector[k] = factor_lj * cf.f[k];
    svector[6 + k] = g.c[k];
    svector[9 + k] = g.n[k];
  }
  svector[3] = factor_lj * cf.fnormal;
  svector[4] = factor_lj * cf.ftang;
  svector[5] = g.delta;
  return factor_lj * cf.energy;
}

/* ---------------------------------------------------------------------- */

void PairSpherocylHooke::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double c[5] = {kn[i][j], en[i][j], kt[i][j], gammat[i][j], mu[i][j]};
        fwrite(c, sizeof(double), 5, fp);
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
        double c[5];
        if (me == 0) utils::sfread(FLERR, c, sizeof(double), 5, fp, nullptr, error);
        MPI_Bcast(c, 5, MPI_DOUBLE, 0, world);
        set_pair(i, j, c[KN], c[EN], c[KT], c[GAMMAT], c[MU]);
      }
    }
  }
}

void PairSpherocylHooke::write_restart_settings(FILE *fp)
{
  fwrite(&damping_mode, sizeof(int), 1, fp);
  fwrite(&limit_damping, sizeof(int), 1, fp);
}

void PairSpherocylHooke::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &damping_mode, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &limit_damping, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&damping_mode, 1, MPI_INT, 0, world);
  MPI_Bcast(&limit_damping, 1, MPI_INT, 0, world);
}

/* ---------------------------------------------------------------------- */

void PairSpherocylHooke::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    fmt::print(fp, "{} kn {:.17g} en {:.17g} kt {:.17g} gammat {:.17g} mu {:.17g}\n", i,
               kn[i][i], en[i][i], kt[i][i], gammat[i][i], mu[i][i]);
}

void PairSpherocylHooke::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      fmt::print(fp, "{} {} kn {:.17g} en {:.17g} kt {:.17g} gammat {:.17g} mu {:.17g}\n", i, j,
                 kn[i][j], en[i][j], kt[i][j], gammat[i][j], mu[i][j]);
}

/* ---------------------------------------------------------------------- */

double PairSpherocylHooke::memory_usage()
{
  return Pair::memory_usage() + 3.0 * nmax_axis * sizeof(double);
}
