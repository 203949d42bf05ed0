/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "compute_temp_spherocyl.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"
#include "spherocyl_rotation_energy.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace SpherocylKernel;

/* ---------------------------------------------------------------------- */

ComputeTempSpherocyl::ComputeTempSpherocyl(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), mode(ALL), spin(true), tfactor(0.0), avec(nullptr)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "compute temp/spherocyl", error);

  scalar_flag = vector_flag = 1;
  size_vector = 6;
  extscalar = 0;
  extvector = 1;
  tempflag = 1;

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "dof") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute temp/spherocyl dof", error);
      if (strcmp(arg[iarg + 1], "all") == 0) mode = ALL;
      else if (strcmp(arg[iarg + 1], "translate") == 0) mode = TRANSLATE;
      else if (strcmp(arg[iarg + 1], "rotate") == 0) mode = ROTATE;
      else
        error->all(FLERR, "Unknown compute temp/spherocyl dof value {}: use all, translate or "
                   "rotate", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "spin") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute temp/spherocyl spin", error);
      spin = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown compute temp/spherocyl keyword {}", arg[iarg]);
  }

  // a purely rotational temperature has no centre-of-mass dof to remove
  if (mode == ROTATE) extra_dof = 0;

  vector = new double[size_vector];
}

ComputeTempSpherocyl::~ComputeTempSpherocyl()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeTempSpherocyl::init()
{
  avec = AtomVecSpherocyl::of(atom);
  if (!avec)
    error->all(FLERR, "Compute temp/spherocyl requires atom style spherocyl (atom style is {})",
               atom->atom_style);
  if (domain->dimension != 3) error->all(FLERR, "Compute temp/spherocyl requires a 3d simulation");
}

void ComputeTempSpherocyl::setup()
{
  dynamic = 0;
  if (dynamic_user || group->dynamic[igroup]) dynamic = 1;
  dof_compute();
}

/* ----------------------------------------------------------------------
   3 translational dof per particle; 3 rotational dof per particle, or 2 per rod (length > 0)
   with spin no. extra_dof (default 3, 0 for dof rotate) and fix dof are removed.
------------------------------------------------------------------------- */

void ComputeTempSpherocyl::dof_compute()
{
  if (!avec) init();
  adjust_dof_fix();
  natoms_temp = group->count(igroup);

  bigint nrods_local = 0, nrods = 0;
  if (!spin) {
    const int *mask = atom->mask;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && avec->length[i] > 0.0) nrods_local++;
    MPI_Allreduce(&nrods_local, &nrods, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  }

  dof = 0.0;
  if (count_translation()) dof += 3.0 * natoms_temp;
  if (count_rotation()) dof += 3.0 * natoms_temp - (double) nrods;
  dof -= extra_dof + fix_dof;
  if (dof > 0.0) tfactor = force->mvv2e / (dof * force->boltz);
  else tfactor = 0.0;
}

/* ---------------------------------------------------------------------- */

double ComputeTempSpherocyl::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (!avec) init();

  double **v = atom->v;
  double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double t = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (count_translation())
      t += (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]) * rmass[i];
    if (count_rotation()) {
      double t2, s2;
      rotation_energy2(rmass[i], atom->radius[i], avec->length[i], atom->quat[i], atom->omega[i],
                       t2, s2);
      t += spin ? t2 + s2 : t2;
    }
  }

  MPI_Allreduce(&t, &scalar, 1, MPI_DOUBLE, MPI_SUM, world);
  if (dynamic) dof_compute();
  if (dof < 0.0 && natoms_temp > 0.0)
    error->all(FLERR, "Temperature compute degrees of freedom < 0");
  scalar *= tfactor;
  return scalar;
}

/* ----------------------------------------------------------------------
   kinetic energy tensor (times 2, as LAMMPS temperature computes): m v_a v_b and, for the
   counted rotations w' (body frame, spin left out if asked), sym(w'_a L'_b) in space frame
------------------------------------------------------------------------- */

void ComputeTempSpherocyl::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (!avec) init();

  double **v = atom->v;
  double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double t[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (count_translation()) {
      const double m = rmass[i];
      t[0] += m * v[i][0] * v[i][0];
      t[1] += m * v[i][1] * v[i][1];
      t[2] += m * v[i][2] * v[i][2];
      t[3] += m * v[i][0] * v[i][1];
      t[4] += m * v[i][0] * v[i][2];
      t[5] += m * v[i][1] * v[i][2];
    }
    if (count_rotation()) {
      const double len = avec->length[i];
      double R[3][3], wb[3], inertia[3], lb[3], w[3], L[3];
      quat_to_mat(atom->quat[i], R);
      space_to_body(R, atom->omega[i], wb);
      if (!spin && len > 0.0) wb[2] = 0.0;
      principal_inertia(rmass[i], atom->radius[i], len, inertia);
      for (int k = 0; k < 3; k++) lb[k] = inertia[k] * wb[k];
      body_to_space(R, wb, w);
      body_to_space(R, lb, L);
      t[0] += w[0] * L[0];
      t[1] += w[1] * L[1];
      t[2] += w[2] * L[2];
      t[3] += 0.5 * (w[0] * L[1] + w[1] * L[0]);
      t[4] += 0.5 * (w[0] * L[2] + w[2] * L[0]);
      t[5] += 0.5 * (w[1] * L[2] + w[2] * L[1]);
    }
  }

  MPI_Allreduce(t, vector, 6, MPI_DOUBLE, MPI_SUM, world);
  for (int i = 0; i < 6; i++) vector[i] *= force->mvv2e;
}
