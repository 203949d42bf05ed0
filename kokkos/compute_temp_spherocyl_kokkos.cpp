/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#include "compute_temp_spherocyl_kokkos.h"

#include "atom_kokkos.h"
#include "error.h"
#include "spherocyl_kokkos_views.h"
#include "spherocyl_rotation_energy.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

template <class DeviceType>
ComputeTempSpherocylKokkos<DeviceType>::ComputeTempSpherocylKokkos(LAMMPS *lmp, int narg,
                                                                   char **arg) :
    ComputeTempSpherocyl(lmp, narg, arg)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = SPHEROCYL_ROTATION_READ;
  datamask_modify = EMPTY_MASK;
}

/* ----------------------------------------------------------------------
   sum of m v^2 and/or the counted rotational I w^2, as ComputeTempSpherocyl::compute_scalar
------------------------------------------------------------------------- */

template <class DeviceType> double ComputeTempSpherocylKokkos<DeviceType>::sum_kokkos()
{
  const SpherocylRotationViews<DeviceType> a(atomKK, error, "Compute temp/spherocyl/kk");
  const int groupbit_ = groupbit;
  const bool trans = count_translation(), rot = count_rotation(), with_spin = spin;
  double t = 0.0;
  Kokkos::parallel_reduce(
      Kokkos::RangePolicy<DeviceType>(0, atom->nlocal),
      KOKKOS_LAMBDA(const int i, double &sum) {
        if (!(a.mask(i) & groupbit_)) return;
        if (trans)
          sum += (a.v(i, 0) * a.v(i, 0) + a.v(i, 1) * a.v(i, 1) + a.v(i, 2) * a.v(i, 2)) *
              a.rmass(i);
        if (rot) {
          double q[4], w[3], t2, s2;
          a.quat_of(i, q);
          a.omega_of(i, w);
          SpherocylKernel::rotation_energy2(a.rmass(i), a.radius(i), a.length(i), q, w, t2, s2);
          sum += with_spin ? t2 + s2 : t2;
        }
      },
      t);
  return t;
}

template <class DeviceType> double ComputeTempSpherocylKokkos<DeviceType>::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (!avec) init();
  double t = sum_kokkos();
  MPI_Allreduce(&t, &scalar, 1, MPI_DOUBLE, MPI_SUM, world);
  if (dynamic) dof_compute();
  if (dof < 0.0 && natoms_temp > 0.0)
    error->all(FLERR, "Temperature compute degrees of freedom < 0");
  scalar *= tfactor;
  return scalar;
}

// output only: the CPU tensor on host copies of the fields
template <class DeviceType> void ComputeTempSpherocylKokkos<DeviceType>::compute_vector()
{
  atomKK->sync(Host, SPHEROCYL_ROTATION_READ);
  ComputeTempSpherocyl::compute_vector();
}

namespace LAMMPS_NS {
template class ComputeTempSpherocylKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class ComputeTempSpherocylKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
