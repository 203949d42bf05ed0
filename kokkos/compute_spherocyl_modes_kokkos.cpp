/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#include "compute_spherocyl_modes_kokkos.h"

#include "atom_kokkos.h"
#include "domain.h"
#include "spherocyl_kokkos_compat.h"
#include "spherocyl_modes.h"

using namespace LAMMPS_NS;

namespace {

// read-only views of what the mode sums read: velocity, mask and mass (per atom, or per type
// for atom styles without rmass), and with_x the positions; synced to DeviceType's memory
template <class DeviceType> struct ModesViews {
  using AT = ArrayTypes<DeviceType>;
  using KK = SpherocylKK<DeviceType>;
  typename KK::t_x_const x;
  typename KK::t_v_const v;
  typename AT::t_int_1d_randomread mask, type;
  typename KK::t_float_1d_const rmass, mass;
  bool per_atom_mass;

  ModesViews(AtomKokkos *a, bool with_x) : per_atom_mass(a->rmass != nullptr)
  {
    spherocyl_mask_t read = V_MASK | MASK_MASK | (per_atom_mass ? RMASS_MASK : TYPE_MASK);
    if (with_x) read |= X_MASK;
    a->sync(ExecutionSpaceFromDevice<DeviceType>::space, read);
    if (with_x) x = a->k_x.template view<DeviceType>();
    v = a->k_v.template view<DeviceType>();
    mask = a->k_mask.template view<DeviceType>();
    if (per_atom_mass) {
      rmass = a->k_rmass.template view<DeviceType>();
    } else {
      a->k_mass.template sync<DeviceType>();
      mass = a->k_mass.template view<DeviceType>();
      type = a->k_type.template view<DeviceType>();
    }
  }

  KOKKOS_INLINE_FUNCTION double mass_of(int i) const
  {
    return per_atom_mass ? rmass(i) : mass(type(i));
  }
  KOKKOS_INLINE_FUNCTION void v_of(int i, double vi[3]) const
  {
    for (int d = 0; d < 3; d++) vi[d] = v(i, d);
  }
};

// the grid geometry and the centre-of-mass velocity, captured by value in the kernel
struct ModesGrid {
  double lo[3], h[3], vcm[3];
};

}    // namespace

/* ---------------------------------------------------------------------- */

template <class DeviceType>
ComputeSpherocylModesKokkos<DeviceType>::ComputeSpherocylModesKokkos(LAMMPS *lmp, int narg,
                                                                     char **arg) :
    ComputeSpherocylModes(lmp, narg, arg)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | MASK_MASK | RMASS_MASK | TYPE_MASK;
  datamask_modify = EMPTY_MASK;
  d_grid = Kokkos::View<double *, DeviceType>(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "hcs/modes/kk:grid"), NFIELD * ncell);
}

/* ----------------------------------------------------------------------
   group mass, momentum and sum of m^2, as ComputeSpherocylModes::sum_group
------------------------------------------------------------------------- */

template <class DeviceType> void ComputeSpherocylModesKokkos<DeviceType>::sum_group(double sums[5])
{
  const ModesViews<DeviceType> a(atomKK, false);
  const int groupbit_ = groupbit;
  double s[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  Kokkos::parallel_reduce(
      Kokkos::RangePolicy<DeviceType>(0, atom->nlocal),
      KOKKOS_LAMBDA(const int i, double &m, double &px, double &py, double &pz, double &m2) {
        if (!(a.mask(i) & groupbit_)) return;
        const double mi = a.mass_of(i);
        m += mi;
        px += mi * a.v(i, 0);
        py += mi * a.v(i, 1);
        pz += mi * a.v(i, 2);
        m2 += mi * mi;
      },
      s[0], s[1], s[2], s[3], s[4]);
  for (int k = 0; k < 5; k++) sums[k] += s[k];
}

/* ----------------------------------------------------------------------
   the cloud-in-cell grid on the device (atomic adds: the order of the additions, and so the
   last bits, vary from run to run), then copied into the host grid
------------------------------------------------------------------------- */

template <class DeviceType>
void ComputeSpherocylModesKokkos<DeviceType>::bin_group(const double vcm[3], double sums[2])
{
  const ModesViews<DeviceType> a(atomKK, true);
  ModesGrid g;
  for (int d = 0; d < 3; d++) {
    g.lo[d] = domain->boxlo[d];
    g.h[d] = domain->prd[d] / ngrid;
    g.vcm[d] = vcm[d];
  }
  const int groupbit_ = groupbit, ng = ngrid;
  const bigint ncell_ = ncell;
  const auto grid_ = d_grid;
  Kokkos::deep_copy(grid_, 0.0);
  double m2v2 = 0.0, ke = 0.0;
  Kokkos::parallel_reduce(
      Kokkos::RangePolicy<DeviceType>(0, atom->nlocal),
      KOKKOS_LAMBDA(const int i, double &s_m2v2, double &s_ke) {
        if (!(a.mask(i) & groupbit_)) return;
        const double xi[3] = {a.x(i, 0), a.x(i, 1), a.x(i, 2)};
        double vi[3], q[NFIELD], m2v2_i, ke_i;
        a.v_of(i, vi);
        SpherocylKernel::mode_charges(a.mass_of(i), vi, g.vcm, q, m2v2_i, ke_i);
        s_m2v2 += m2v2_i;
        s_ke += ke_i;
        int cell[8];
        double w[8];
        SpherocylKernel::cic_nodes(xi, g.lo, g.h, ng, cell, w);
        for (int n = 0; n < 8; n++)
          for (int fld = 0; fld < NFIELD; fld++)
            Kokkos::atomic_add(&grid_(fld * ncell_ + cell[n]), w[n] * q[fld]);
      },
      m2v2, ke);
  sums[0] += m2v2;
  sums[1] += ke;
  const Kokkos::View<double *, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> host(
      grid, NFIELD * ncell);
  Kokkos::deep_copy(host, grid_);
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> double ComputeSpherocylModesKokkos<DeviceType>::memory_usage()
{
  return ComputeSpherocylModes::memory_usage() + sizeof(double) * (double) d_grid.size();
}

namespace LAMMPS_NS {
template class ComputeSpherocylModesKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class ComputeSpherocylModesKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
