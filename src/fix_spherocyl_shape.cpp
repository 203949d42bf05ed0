/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// New atoms are those with an ID above the largest ID at the start of the run (and, after
// each pre_exchange, above the largest ID seen then). fix pour and fix deposit give new atoms
// IDs above all existing ones and insert them in their own pre_exchange, which runs before
// this one if they are defined first (checked in init()).

#include "fix_spherocyl_shape.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "random_park.h"
#include "spherocyl_guards.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"
#include "spherocyl_orient.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSpherocylShape::FixSpherocylShape(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), avec(nullptr), itype(-1), seed(-1), diameter(-1.0), len(-1.0),
    rho(-1.0), random_orient(true), qfixed{1.0, 0.0, 0.0, 0.0}, maxtag_seen(0),
    nshaped_local(0)
{
  avec = AtomVecSpherocyl::of(atom);
  if (!avec)
    error->all(FLERR, "Fix spherocyl/shape requires atom_style spherocyl (atom style is {})",
               atom->atom_style);
  if (!atom->tag_enable)
    error->all(FLERR, "Fix spherocyl/shape requires atom IDs (atom_modify id yes)");

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix spherocyl/shape " + key, error);
    if (key == "type") {
      itype = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (itype < 1 || itype > atom->ntypes)
        error->all(FLERR, "Fix spherocyl/shape type {} out of range 1 to {}", itype,
                   atom->ntypes);
      iarg += 2;
    } else if (key == "diameter") {
      diameter = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(diameter > 0.0) || !std::isfinite(diameter))
        error->all(FLERR, "Fix spherocyl/shape diameter {} must be > 0", diameter);
      iarg += 2;
    } else if (key == "length") {
      len = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(len >= 0.0) || !std::isfinite(len))
        error->all(FLERR, "Fix spherocyl/shape length {} must be >= 0", len);
      iarg += 2;
    } else if (key == "density") {
      rho = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(rho > 0.0) || !std::isfinite(rho))
        error->all(FLERR, "Fix spherocyl/shape density {} must be > 0", rho);
      iarg += 2;
    } else if (key == "seed") {
      seed = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (seed <= 0) error->all(FLERR, "Fix spherocyl/shape seed {} must be > 0", seed);
      iarg += 2;
    } else if (key == "orient") {
      if (strcmp(arg[iarg + 1], "random") == 0) {
        random_orient = true;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "axis") == 0) {
        if (iarg + 4 >= narg)
          utils::missing_cmd_args(FLERR, "fix spherocyl/shape orient axis", error);
        double a[3];
        for (int k = 0; k < 3; k++) a[k] = utils::numeric(FLERR, arg[iarg + 2 + k], false, lmp);
        const double na = std::sqrt(SpherocylKernel::dot3(a, a));
        if (!(na > 0.0) || !std::isfinite(na))
          error->all(FLERR, "Fix spherocyl/shape orient axis must be non-zero with a finite "
                     "norm (norm = {})", na);
        for (double &ak : a) ak /= na;
        SpherocylKernel::axis_to_quat(a, qfixed);
        random_orient = false;
        iarg += 5;
      } else {
        error->all(FLERR, "Unknown fix spherocyl/shape orient style {}: use random or axis",
                   arg[iarg + 1]);
      }
    } else {
      error->all(FLERR, "Unknown fix spherocyl/shape keyword: {}", key);
    }
  }

  if (itype < 0) error->all(FLERR, "Fix spherocyl/shape needs the keyword type");
  if (diameter < 0.0) error->all(FLERR, "Fix spherocyl/shape needs the keyword diameter");
  if (len < 0.0) error->all(FLERR, "Fix spherocyl/shape needs the keyword length");
  if (rho < 0.0) error->all(FLERR, "Fix spherocyl/shape needs the keyword density");
  if (random_orient && seed < 0)
    error->all(FLERR, "Fix spherocyl/shape orient random needs the keyword seed");
  if (random_orient) random = std::make_unique<RanPark>(lmp, seed);

  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
  maxtag_seen = max_tag();
}

FixSpherocylShape::~FixSpherocylShape() = default;

/* ---------------------------------------------------------------------- */

int FixSpherocylShape::setmask()
{
  return PRE_EXCHANGE;
}

/* ---------------------------------------------------------------------- */

tagint FixSpherocylShape::max_tag() const
{
  tagint mine = 0;
  for (int i = 0; i < atom->nlocal; i++) mine = MAX(mine, atom->tag[i]);
  tagint all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  return all;
}

/* ----------------------------------------------------------------------
   atoms present when a run starts are left alone
------------------------------------------------------------------------- */

void FixSpherocylShape::init()
{
  avec = AtomVecSpherocyl::of(atom);
  if (!avec) error->all(FLERR, "Fix spherocyl/shape requires atom_style spherocyl");
  maxtag_seen = max_tag();
  check_insert_order();
  check_pair_cutoff();
}

/* ----------------------------------------------------------------------
   an inserting fix defined after this one would insert after this pre_exchange: its atoms
   would keep their sphere shape through the first step
------------------------------------------------------------------------- */

void FixSpherocylShape::check_insert_order()
{
  const auto &fixes = modify->get_fix_list();
  bool seen_me = false;
  for (const auto *f : fixes) {
    if (f == this) {
      seen_me = true;
      continue;
    }
    const std::string base = SpherocylGuards::base_style(f->style);
    if (seen_me && (base == "pour" || base == "deposit"))
      error->all(FLERR, "Fix spherocyl/shape {} must be defined after fix {} {}: it shapes the "
                 "atoms that fix inserts in the same pre_exchange", id, f->style, f->id);
  }
}

/* ----------------------------------------------------------------------
   the pair cutoffs are set when the run starts; a pair style that takes them from the atoms
   present then (pair spherocyl/hooke) would miss contacts of longer rods inserted later
------------------------------------------------------------------------- */

void FixSpherocylShape::check_pair_cutoff()
{
  Pair *pair = force->pair;
  if (!pair || !pair->cutsq) return;
  const int ntypes = atom->ntypes;
  std::vector<double> ext_local(ntypes + 1, 0.0), ext(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    ext_local[atom->type[i]] =
        MAX(ext_local[atom->type[i]],
            SpherocylKernel::rod_extent(atom->radius[i], avec->length[i]));
  MPI_Allreduce(ext_local.data(), ext.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  const double ext_new = shape_extent();
  ext[itype] = MAX(ext[itype], ext_new);
  for (int j = 1; j <= ntypes; j++) {
    if (ext[j] == 0.0 && j != itype) continue;    // no atoms of type j yet
    const double need = ext_new + ext[j];
    const double have = std::sqrt(pair->cutsq[itype][j]);
    if (have < need * (1.0 - 1.0e-12))
      error->all(FLERR, "Fix spherocyl/shape {}: the pair cutoff of types {} {} is {}, but the "
                 "rods it inserts (l/2 + r = {}) need {} to see their contacts. Pair style {} "
                 "sets its cutoffs from the atoms present when the run starts: create a rod of "
                 "this size and type first (e.g. spherocyl/create 1 type {} ...)",
                 id, itype, j, have, ext_new, need, force->pair_style, itype);
  }
}

/* ----------------------------------------------------------------------
   shape the atoms that appeared since the last call
------------------------------------------------------------------------- */

void FixSpherocylShape::pre_exchange()
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  const int *mask = atom->mask;
  double **x = atom->x;
  double **quat = atom->quat;

  for (int i = 0; i < nlocal; i++) {
    if (tag[i] <= maxtag_seen || type[i] != itype || !(mask[i] & groupbit)) continue;
    avec->set_shape(i, diameter, len, rho);
    if (random_orient) {
      // seeded by position (as spherocyl/set quat/random): independent of the ranks
      random->reset(seed, x[i]);
      const double u1 = random->uniform();
      const double u2 = random->uniform();
      const double u3 = random->uniform();
      SpherocylKernel::uniform_quat(u1, u2, u3, quat[i]);
    } else {
      for (int k = 0; k < 4; k++) quat[i][k] = qfixed[k];
    }
    nshaped_local++;
  }
  maxtag_seen = max_tag();
}

/* ----------------------------------------------------------------------
   number of atoms shaped by this fix so far
------------------------------------------------------------------------- */

double FixSpherocylShape::compute_scalar()
{
  bigint all = 0;
  MPI_Allreduce(&nshaped_local, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return static_cast<double>(all);
}
