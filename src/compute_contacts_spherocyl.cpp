/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "compute_contacts_spherocyl.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "pair_spherocyl_hooke.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeContactsSpherocyl::ComputeContactsSpherocyl(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), onsets_start(0.0), peratom(0),
    counts(nullptr), nmax(0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "peratom") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute contacts/spherocyl peratom", error);
      peratom = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown compute contacts/spherocyl keyword {}", arg[iarg]);
    }
  }

  // LAMMPS tells the compute the steps it will be invoked on (addstep): the /kk pair style
  // sums the contacts only on those
  timeflag = 1;
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  extlist = new int[NVALUES]{1, 1, 0, 0, 0};
  vector = new double[NVALUES];
  if (peratom) {
    peratom_flag = 1;
    size_peratom_cols = 0;
  }

  // counting starts now: the pair style counts every force call from here on
  pair = find_pair();
  pair->request_contact_stats(peratom != 0);
  onsets_start = global_onsets();
}

ComputeContactsSpherocyl::~ComputeContactsSpherocyl()
{
  delete[] vector;
  delete[] extlist;
  memory->destroy(counts);
}

/* ---------------------------------------------------------------------- */

PairSpherocylHooke *ComputeContactsSpherocyl::find_pair()
{
  auto p = dynamic_cast<PairSpherocylHooke *>(force->pair_match("^spherocyl/hooke", 0));
  if (!p)
    error->all(FLERR, "Compute contacts/spherocyl requires pair_style spherocyl/hooke "
               "(defined before the compute)");
  return p;
}

void ComputeContactsSpherocyl::init()
{
  // a pair style defined again is a new instance: it counts from its own start
  auto p = find_pair();
  if (p != pair) {
    pair = p;
    pair->request_contact_stats(peratom != 0);
    onsets_start = global_onsets();
  }
}

double ComputeContactsSpherocyl::global_onsets()
{
  double mine = pair->contact_stats().onsets;   // not const: the MPI stubs take void *
  double all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   [1] pairs in contact, [2] onsets since the compute began, [3] mean overlap / cap radius,
   [4] mean coordination number 2 [1] / N, [5] collisions per particle 2 [2] / N (N: atoms
   of the group)
------------------------------------------------------------------------- */

void ComputeContactsSpherocyl::check_current()
{
  if (pair->contact_sums_step() != update->ntimestep)
    error->all(FLERR, "Compute contacts/spherocyl {} invoked on step {}, but the pair style "
               "summed the contacts last on step {}: use it from thermo output, dumps, fix "
               "ave/*, fix halt or fix print, which schedule it", id, update->ntimestep,
               pair->contact_sums_step());
}

void ComputeContactsSpherocyl::compute_vector()
{
  invoked_vector = update->ntimestep;
  check_current();
  const auto s = pair->contact_stats();
  double mine[3] = {s.contacts, s.onsets, s.overlap};
  double all[3];
  MPI_Allreduce(mine, all, 3, MPI_DOUBLE, MPI_SUM, world);
  const double natoms = static_cast<double>(group->count(igroup));
  vector[0] = all[0];
  vector[1] = all[1] - onsets_start;
  vector[2] = all[0] > 0.0 ? all[2] / all[0] : 0.0;
  vector[3] = natoms > 0.0 ? 2.0 * all[0] / natoms : 0.0;
  vector[4] = natoms > 0.0 ? 2.0 * vector[1] / natoms : 0.0;
}

void ComputeContactsSpherocyl::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  check_current();
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->grow(counts, nmax, "contacts/spherocyl:counts");
    vector_atom = counts;
  }
  const double *c = pair->contact_counts();
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) counts[i] = (c && (mask[i] & groupbit)) ? c[i] : 0.0;
}

double ComputeContactsSpherocyl::memory_usage()
{
  return (double) nmax * sizeof(double);
}
