/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "spherocyl_set.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "random_park.h"
#include "spherocyl_inertia.h"
#include "spherocyl_orient.h"

#include <cmath>
#include <cstring>
#include <memory>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void SpherocylSet::command(int narg, char **arg)
{
  if (domain->box_exist == 0) error->all(FLERR, "spherocyl/set command before simulation box is defined");
  if (narg < 3) utils::missing_cmd_args(FLERR, "spherocyl/set", error);

  auto avec = AtomVecSpherocyl::of(atom);
  if (!avec) error->all(FLERR, "spherocyl/set requires atom_style spherocyl");

  const int igroup = group->find(arg[0]);
  if (igroup < 0) error->all(FLERR, "spherocyl/set: could not find group ID {}", arg[0]);
  const int groupbit = group->bitmask[igroup];

  double diameter = -1.0, len = -1.0, rho = -1.0, mass = -1.0;
  enum { KEEP, GIVEN, RANDOM, AXIS } orient = KEEP;
  double qgiven[4] = {1.0, 0.0, 0.0, 0.0};
  int seed = 0;

  int iarg = 1;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "diameter") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "spherocyl/set diameter", error);
      diameter = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(diameter > 0.0)) error->all(FLERR, "spherocyl/set diameter {} must be > 0", diameter);
      iarg += 2;
    } else if (strcmp(arg[iarg], "length") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "spherocyl/set length", error);
      len = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(len >= 0.0)) error->all(FLERR, "spherocyl/set length {} must be >= 0", len);
      iarg += 2;
    } else if (strcmp(arg[iarg], "density") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "spherocyl/set density", error);
      rho = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(rho > 0.0)) error->all(FLERR, "spherocyl/set density {} must be > 0", rho);
      iarg += 2;
    } else if (strcmp(arg[iarg], "mass") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "spherocyl/set mass", error);
      mass = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(mass > 0.0)) error->all(FLERR, "spherocyl/set mass {} must be > 0", mass);
      iarg += 2;
    } else if (strcmp(arg[iarg], "quat") == 0) {
      if (iarg + 5 > narg) utils::missing_cmd_args(FLERR, "spherocyl/set quat", error);
      double norm = 0.0;
      for (int k = 0; k < 4; k++) {
        qgiven[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
        norm += qgiven[k] * qgiven[k];
      }
      // an overflowing norm (inf) would store a zero quaternion
      if (!(norm > 0.0) || !std::isfinite(norm))
        error->all(FLERR, "spherocyl/set quat must be non-zero with a finite norm (norm^2 = {})",
                   norm);
      norm = std::sqrt(norm);
      for (double &q : qgiven) q /= norm;
      orient = GIVEN;
      iarg += 5;
    } else if (strcmp(arg[iarg], "axis") == 0) {
      // rotation taking the body z axis onto the given direction
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "spherocyl/set axis", error);
      double a[3];
      for (int k = 0; k < 3; k++) a[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
      const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      if (!(na > 0.0) || !std::isfinite(na))
        error->all(FLERR, "spherocyl/set axis must be non-zero with a finite norm (norm = {})", na);
      for (double &ak : a) ak /= na;
      SpherocylKernel::axis_to_quat(a, qgiven);
      orient = AXIS;
      iarg += 4;
    } else if (strcmp(arg[iarg], "quat/random") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "spherocyl/set quat/random", error);
      seed = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (seed <= 0) error->all(FLERR, "spherocyl/set quat/random seed {} must be > 0", seed);
      orient = RANDOM;
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown spherocyl/set keyword: {}", arg[iarg]);
    }
  }

  if (rho > 0.0 && mass > 0.0)
    error->all(FLERR, "spherocyl/set: give density or mass, not both");
  const bool reshape = diameter > 0.0 || len >= 0.0 || rho > 0.0 || mass > 0.0;

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **x = atom->x;
  double **quat = atom->quat;
  std::unique_ptr<RanPark> random;
  if (orient == RANDOM) random = std::make_unique<RanPark>(lmp, seed);

  bigint nlocal_set = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (reshape) {
      const double d_i = diameter > 0.0 ? diameter : 2.0 * atom->radius[i];
      const double l_i = len >= 0.0 ? len : avec->length[i];
      // a given mass sets the density; else the density stays (or is given)
      const double rho_i = mass > 0.0 ? mass / SpherocylKernel::volume(0.5 * d_i, l_i)
                                      : (rho > 0.0 ? rho : avec->density(i));
      avec->set_shape(i, d_i, l_i, rho_i);
      if (mass > 0.0) atom->rmass[i] = mass;
    }

    if (orient == GIVEN || orient == AXIS) {
      for (int k = 0; k < 4; k++) quat[i][k] = qgiven[k];
    } else if (orient == RANDOM) {
      // uniform on the unit 3-sphere, seeded by position so the result is independent of ranks
      random->reset(seed, x[i]);
      const double u1 = random->uniform();
      const double u2 = random->uniform();
      const double u3 = random->uniform();
      SpherocylKernel::uniform_quat(u1, u2, u3, quat[i]);
    }
    nlocal_set++;
  }

  bigint nall_set = 0;
  MPI_Allreduce(&nlocal_set, &nall_set, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0) utils::logmesg(lmp, "  spherocyl/set: {} rods set\n", nall_set);
}
