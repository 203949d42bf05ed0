/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#include "compute_erotate_spherocyl_kokkos.h"

#include "atom_kokkos.h"
#include "force.h"
#include "spherocyl_kokkos_views.h"
#include "spherocyl_rotation_energy.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

template <class DeviceType>
ComputeERotateSpherocylKokkos<DeviceType>::ComputeERotateSpherocylKokkos(LAMMPS *lmp, int narg,
                                                                         char **arg) :
    ComputeERotateSpherocyl(lmp, narg, arg)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = SPHEROCYL_ROTATION_READ;
  datamask_modify = EMPTY_MASK;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType>
void ComputeERotateSpherocylKokkos<DeviceType>::sum_energies_kokkos(double &tumble, double &spin)
{
  const SpherocylRotationViews<DeviceType> a(atomKK, error, "Compute erotate/spherocyl/kk");
  const int groupbit_ = groupbit;
  double local[2] = {0.0, 0.0};
  Kokkos::parallel_reduce(
      Kokkos::RangePolicy<DeviceType>(0, atom->nlocal),
      KOKKOS_LAMBDA(const int i, double &t, double &s) {
        if (!(a.mask(i) & groupbit_)) return;
        double q[4], w[3], t2, s2;
        a.quat_of(i, q);
        a.omega_of(i, w);
        SpherocylKernel::rotation_energy2(a.rmass(i), a.radius(i), a.length(i), q, w, t2, s2);
        t += t2;
        s += s2;
      },
      local[0], local[1]);
  double all[2];
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  tumble = 0.5 * force->mvv2e * all[0];
  spin = 0.5 * force->mvv2e * all[1];
}

template <class DeviceType> double ComputeERotateSpherocylKokkos<DeviceType>::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  double tumble, spin;
  sum_energies_kokkos(tumble, spin);
  scalar = tumble + spin;
  return scalar;
}

template <class DeviceType> void ComputeERotateSpherocylKokkos<DeviceType>::compute_vector()
{
  invoked_vector = update->ntimestep;
  sum_energies_kokkos(vector[0], vector[1]);
}

namespace LAMMPS_NS {
template class ComputeERotateSpherocylKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class ComputeERotateSpherocylKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
