/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "compute_erotate_spherocyl.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "error.h"
#include "force.h"
#include "spherocyl_rotation_energy.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeERotateSpherocyl::ComputeERotateSpherocyl(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), avec(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "Illegal compute erotate/spherocyl command: it takes no arguments");

  scalar_flag = vector_flag = 1;
  size_vector = 2;
  extscalar = extvector = 1;
  vector = new double[size_vector];
}

ComputeERotateSpherocyl::~ComputeERotateSpherocyl()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeERotateSpherocyl::init()
{
  avec = AtomVecSpherocyl::of(atom);
  if (!avec)
    error->all(FLERR, "Compute erotate/spherocyl requires atom style spherocyl (atom style is {})",
               atom->atom_style);
}

/* ---------------------------------------------------------------------- */

void ComputeERotateSpherocyl::sum_energies(double &tumble, double &spin)
{
  if (!avec) init();
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double local[2] = {0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double t2, s2;
    SpherocylKernel::rotation_energy2(atom->rmass[i], atom->radius[i], avec->length[i],
                                      atom->quat[i], atom->omega[i], t2, s2);
    local[0] += t2;
    local[1] += s2;
  }
  double all[2];
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  tumble = 0.5 * force->mvv2e * all[0];
  spin = 0.5 * force->mvv2e * all[1];
}

double ComputeERotateSpherocyl::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  double tumble, spin;
  sum_energies(tumble, spin);
  scalar = tumble + spin;
  return scalar;
}

void ComputeERotateSpherocyl::compute_vector()
{
  invoked_vector = update->ntimestep;
  sum_energies(vector[0], vector[1]);
}
