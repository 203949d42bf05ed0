/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "compute_spherocyl_order.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "error.h"
#include "math_eigen.h"
#include "memory.h"
#include "spherocyl_math.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeSpherocylOrder::ComputeSpherocylOrder(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), avec(nullptr), p2(nullptr), nmax(0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "atom") == 0) {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "compute spherocyl/order atom", error);
      peratom_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown compute spherocyl/order keyword: {}", arg[iarg]);
    }
  }

  avec = AtomVecSpherocyl::of(atom);
  if (!avec)
    error->all(FLERR, "Compute spherocyl/order requires atom_style spherocyl (atom style is {})",
               atom->atom_style);

  scalar_flag = vector_flag = 1;
  size_vector = SIZE_VECTOR;
  extscalar = extvector = 0;
  vector = new double[SIZE_VECTOR];
  for (int k = 0; k < SIZE_VECTOR; k++) vector[k] = 0.0;
  if (peratom_flag) size_peratom_cols = 0;
}

ComputeSpherocylOrder::~ComputeSpherocylOrder()
{
  delete[] vector;
  memory->destroy(p2);
}

/* ---------------------------------------------------------------------- */

void ComputeSpherocylOrder::init()
{
  avec = AtomVecSpherocyl::of(atom);
  if (!avec) error->all(FLERR, "Compute spherocyl/order requires atom_style spherocyl");
}

/* ----------------------------------------------------------------------
   Q = (1/N) sum (3/2 a a - 1/2 I) over rods of the group, its largest eigenvalue and vector
------------------------------------------------------------------------- */

void ComputeSpherocylOrder::order_tensor()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const double *length = avec->length;
  double **quat = atom->quat;

  // sum a_x a_x, a_y a_y, a_z a_z, a_x a_y, a_x a_z, a_y a_z and the count
  double local[7] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !(length[i] > 0.0)) continue;
    double a[3];
    SpherocylKernel::quat_to_axis(quat[i], a);
    local[0] += a[0] * a[0];
    local[1] += a[1] * a[1];
    local[2] += a[2] * a[2];
    local[3] += a[0] * a[1];
    local[4] += a[0] * a[2];
    local[5] += a[1] * a[2];
    local[6] += 1.0;
  }
  double sum[7];
  MPI_Allreduce(local, sum, 7, MPI_DOUBLE, MPI_SUM, world);

  for (int k = 0; k < SIZE_VECTOR; k++) vector[k] = 0.0;
  const double n = sum[6];
  vector[10] = n;
  if (n == 0.0) return;

  const double f = 1.5 / n;
  double q[3][3];
  q[0][0] = f * sum[0] - 0.5;
  q[1][1] = f * sum[1] - 0.5;
  q[2][2] = f * sum[2] - 0.5;
  q[0][1] = q[1][0] = f * sum[3];
  q[0][2] = q[2][0] = f * sum[4];
  q[1][2] = q[2][1] = f * sum[5];

  double eval[3], evec[3][3];
  if (MathEigen::jacobi3(q, eval, evec) != 0)
    error->all(FLERR, "Compute spherocyl/order: the order tensor could not be diagonalised");

  // columns of evec are the eigenvectors, the largest eigenvalue first; the director's sign is
  // arbitrary: make its largest component positive
  double dir[3] = {evec[0][0], evec[1][0], evec[2][0]};
  int kmax = 0;
  for (int k = 1; k < 3; k++)
    if (std::fabs(dir[k]) > std::fabs(dir[kmax])) kmax = k;
  const double sign = dir[kmax] < 0.0 ? -1.0 : 1.0;
  const double norm = sign / std::sqrt(SpherocylKernel::dot3(dir, dir));

  vector[0] = eval[0];
  for (int k = 0; k < 3; k++) vector[1 + k] = dir[k] * norm;
  vector[4] = q[0][0];
  vector[5] = q[1][1];
  vector[6] = q[2][2];
  vector[7] = q[0][1];
  vector[8] = q[0][2];
  vector[9] = q[1][2];
}

/* ---------------------------------------------------------------------- */

double ComputeSpherocylOrder::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (invoked_vector != update->ntimestep) compute_vector();
  scalar = vector[0];
  return scalar;
}

void ComputeSpherocylOrder::compute_vector()
{
  invoked_vector = update->ntimestep;
  order_tensor();
}

/* ----------------------------------------------------------------------
   P2 of each rod against the director of this step (0 for spheres and atoms not in the group)
------------------------------------------------------------------------- */

void ComputeSpherocylOrder::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (invoked_vector != update->ntimestep) compute_vector();

  if (atom->nmax > nmax) {
    memory->destroy(p2);
    nmax = atom->nmax;
    memory->create(p2, nmax, "spherocyl/order:p2");
    vector_atom = p2;
  }

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const double *length = avec->length;
  const double *dir = &vector[1];
  for (int i = 0; i < nlocal; i++) {
    p2[i] = 0.0;
    if (!(mask[i] & groupbit) || !(length[i] > 0.0) || vector[10] == 0.0) continue;
    double a[3];
    SpherocylKernel::quat_to_axis(atom->quat[i], a);
    const double c = SpherocylKernel::dot3(a, dir);
    p2[i] = 1.5 * c * c - 0.5;
  }
}

/* ---------------------------------------------------------------------- */

double ComputeSpherocylOrder::memory_usage()
{
  return (double) nmax * sizeof(double);
}
