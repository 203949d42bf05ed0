/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#include "fix_wall_spherocyl_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "atom_vec_spherocyl_kokkos.h"
#include "error.h"
#include "memory_kokkos.h"
#include "spherocyl_math.h"
#include "spherocyl_wall.h"

using namespace LAMMPS_NS;
using namespace SpherocylKernel;

static constexpr spherocyl_mask_t WALL_READ = X_MASK | V_MASK | OMEGA_MASK | F_MASK |
    TORQUE_MASK | MASK_MASK | RMASS_MASK | RADIUS_MASK | SPHEROCYL_SHAPE_MASK |
    SPHEROCYL_QUAT_MASK;
static constexpr spherocyl_mask_t WALL_MODIFY = F_MASK | TORQUE_MASK;

/* ---------------------------------------------------------------------- */

template <class DeviceType>
FixWallSpherocylKokkos<DeviceType>::FixWallSpherocylKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixWallSpherocyl(lmp, narg, arg), d_sums("wall/spherocyl/kk:sums"), nrecv1_kk(0),
    nextrarecv1_kk(0)
{
  kokkosable = 1;
  exchange_comm_device = sort_device = 1;
  maxexchange = nhist;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = EMPTY_MASK;    // post_force syncs what it reads
  datamask_modify = EMPTY_MASK;

  if (!dynamic_cast<AtomVecSpherocylKokkos *>(atom->avec))
    error->all(FLERR, "Fix wall/spherocyl/kk requires atom style spherocyl/kk (atom style is {})",
               atom->atom_style);
  if (wallstyle == REGION)
    error->all(FLERR, "Fix wall/spherocyl/kk supports plane and zcylinder walls; region walls "
               "need the CPU fix: define it as fix wall/spherocyl (suffix off)");

  // the springs move to a DualView (the base class made a plain array)
  if (use_history) {
    memory->destroy(history);
    history = nullptr;
    grow_arrays(atom->nmax);
  }
}

template <class DeviceType> FixWallSpherocylKokkos<DeviceType>::~FixWallSpherocylKokkos()
{
  if (copymode) return;
  memoryKK->destroy_kokkos(k_history, history);
  history = nullptr;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void FixWallSpherocylKokkos<DeviceType>::init()
{
  // the time step check reads masses and groups on the host
  atomKK->sync(Host, MASK_MASK | RMASS_MASK);
  FixWallSpherocyl::init();
}

/* ----------------------------------------------------------------------
   one kernel over the owned rods; the sums go into a device view (no host round trip)
------------------------------------------------------------------------- */

template <class DeviceType> void FixWallSpherocylKokkos<DeviceType>::post_force(int)
{
  atomKK->sync(execution_space, WALL_READ);
  rods.fetch(atomKK);
  mask = atomKK->k_mask.template view<DeviceType>();

  walls_kk = fixed_walls_now();
  settings_kk = contact_settings();
  coeffs_kk = coeffs;
  groupbit_kk = groupbit;
  cylinder_kk = wallstyle == ZCYLINDER ? 1 : 0;
  if (use_history) {
    k_history.template sync<DeviceType>();
    d_history = k_history.template view<DeviceType>();
  }

  copymode = 1;
  const int nlocal = atom->nlocal;
  if (use_history)
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, TagFixWallSpherocyl<1>>(0, nlocal),
                            *this, d_sums);
  else
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, TagFixWallSpherocyl<0>>(0, nlocal),
                            *this, d_sums);
  copymode = 0;

  atomKK->modified(execution_space, WALL_MODIFY);
  if (use_history) k_history.template modify<DeviceType>();
  sums_reduced = 0;
}

template <class DeviceType>
template <int HISTORY>
KOKKOS_INLINE_FUNCTION void FixWallSpherocylKokkos<DeviceType>::operator()(
    TagFixWallSpherocyl<HISTORY>, const int i, SpherocylWallSums &sums) const
{
  if (!(mask(i) & groupbit_kk)) return;
  const ContactRod ri = load_rod(rods.rod(i));

  double sh[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const int nsh = cylinder_kk ? 3 : 6;
  if (HISTORY)
    for (int m = 0; m < nsh; m++) sh[m] = d_history(i, m);

  ContactResult res[2];
  int which[2];
  const int n =
      fixed_wall_contacts(ri, walls_kk, coeffs_kk, settings_kk, HISTORY ? sh : nullptr, res, which);
  if (HISTORY)
    for (int m = 0; m < nsh; m++) d_history(i, m) = sh[m];

  for (int c = 0; c < n; c++) {
    const ContactForce &cf = res[c].cf;
    const int slot = cylinder_kk ? -1 : (which[c] == 0 ? SUM_LO : SUM_HI);
    for (int k = 0; k < 3; k++) {
      rods.f(i, k) += cf.f[k];
      rods.torque(i, k) += cf.torque_i[k];
      sums.s[k] -= cf.f[k];
      if (slot >= 0) sums.s[slot + k] -= cf.f[k];
    }
    sums.s[SUM_CONTACTS] += 1.0;
    sums.s[SUM_ENERGY] += cf.energy;
  }
}

// the global output asks for the sums: this proc's from the device
template <class DeviceType> void FixWallSpherocylKokkos<DeviceType>::local_sums()
{
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_sums);
  for (int k = 0; k < NSUM; k++) sums_local[k] = h().s[k];
}

/* ----------------------------------------------------------------------
   the springs on the host side: sync before, mark modified after
------------------------------------------------------------------------- */

template <class DeviceType> void FixWallSpherocylKokkos<DeviceType>::grow_arrays(int nmax)
{
  if (!use_history) return;
  // the resize copies on the side it calls newer and marks that side modified (the device when
  // both are equal): bring the host up to date again before the host side is marked
  k_history.sync_host();
  memoryKK->grow_kokkos(k_history, history, nmax, nhist, "wall/spherocyl/kk:history");
  k_history.sync_host();
  k_history.modify_host();
}

template <class DeviceType>
void FixWallSpherocylKokkos<DeviceType>::copy_arrays(int i, int j, int delflag)
{
  if (!use_history) return;
  k_history.sync_host();
  FixWallSpherocyl::copy_arrays(i, j, delflag);
  k_history.modify_host();
}

template <class DeviceType> void FixWallSpherocylKokkos<DeviceType>::set_arrays(int i)
{
  if (!use_history) return;
  k_history.sync_host();
  FixWallSpherocyl::set_arrays(i);
  k_history.modify_host();
}

template <class DeviceType>
int FixWallSpherocylKokkos<DeviceType>::pack_exchange(int i, double *buf)
{
  if (use_history) k_history.sync_host();
  return FixWallSpherocyl::pack_exchange(i, buf);
}

template <class DeviceType>
int FixWallSpherocylKokkos<DeviceType>::unpack_exchange(int nlocal, double *buf)
{
  if (!use_history) return 0;
  k_history.sync_host();
  const int n = FixWallSpherocyl::unpack_exchange(nlocal, buf);
  k_history.modify_host();
  return n;
}

template <class DeviceType>
int FixWallSpherocylKokkos<DeviceType>::pack_restart(int i, double *buf)
{
  if (use_history) k_history.sync_host();
  return FixWallSpherocyl::pack_restart(i, buf);
}

template <class DeviceType>
void FixWallSpherocylKokkos<DeviceType>::unpack_restart(int nlocal, int nth)
{
  if (!use_history) return;
  k_history.sync_host();
  FixWallSpherocyl::unpack_restart(nlocal, nth);
  k_history.modify_host();
}

/* ----------------------------------------------------------------------
   atom sort and exchange on the device
------------------------------------------------------------------------- */

template <class DeviceType>
void FixWallSpherocylKokkos<DeviceType>::sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &Sorter)
{
  if (!use_history) return;
  k_history.sync_device();
  Sorter.sort(LMPDeviceType(), k_history.template view<LMPDeviceType>());
  k_history.modify_device();
}

// send row mysend: the springs of atom i; the atom j that fills its place gets j's springs
template <class DeviceType>
KOKKOS_INLINE_FUNCTION void FixWallSpherocylKokkos<DeviceType>::operator()(
    TagFixWallSpherocylPackExchange, const int mysend) const
{
  const int i = d_sendlist(mysend);
  for (int m = 0; m < nhist; m++) d_buf(mysend * nhist + m) = d_history(i, m);
  const int j = d_copylist(mysend);
  if (j > -1)
    for (int m = 0; m < nhist; m++) d_history(i, m) = d_history(j, m);
}

template <class DeviceType>
int FixWallSpherocylKokkos<DeviceType>::pack_exchange_kokkos(const int &nsend,
                                                             tdual_comm_buf &k_buf,
                                                             DAT::tdual_int_1d k_sendlist,
                                                             DAT::tdual_int_1d k_copylist,
                                                             ExecutionSpace space)
{
  if (!use_history) return 0;
  k_history.template sync<DeviceType>();
  k_buf.template sync<DeviceType>();
  k_sendlist.template sync<DeviceType>();
  k_copylist.template sync<DeviceType>();
  d_history = k_history.template view<DeviceType>();
  d_sendlist = k_sendlist.template view<DeviceType>();
  d_copylist = k_copylist.template view<DeviceType>();
  d_buf = decltype(d_buf)(k_buf.template view<DeviceType>().data(),
                          k_buf.extent(0) * k_buf.extent(1));
  copymode = 1;
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType, TagFixWallSpherocylPackExchange>(0, nsend),
                       *this);
  copymode = 0;
  k_buf.template modify<DeviceType>();
  if (spherocyl_host_space(space)) k_buf.sync_host();
  else k_buf.sync_device();
  k_history.template modify<DeviceType>();
  return nsend * nhist;
}

// received atom i (index in the buffer) becomes local atom d_indices(i), or is not kept (-1);
// the rows of the second neighbour start at nextrarecv1
template <class DeviceType>
KOKKOS_INLINE_FUNCTION void FixWallSpherocylKokkos<DeviceType>::operator()(
    TagFixWallSpherocylUnpackExchange, const int i) const
{
  const int index = d_indices(i);
  if (index < 0) return;
  const int m0 = i < nrecv1_kk ? i * nhist : nextrarecv1_kk + (i - nrecv1_kk) * nhist;
  for (int m = 0; m < nhist; m++) d_history(index, m) = d_buf(m0 + m);
}

template <class DeviceType>
void FixWallSpherocylKokkos<DeviceType>::unpack_exchange_kokkos(tdual_comm_buf &k_buf,
                                                                DAT::tdual_int_1d &k_indices,
                                                                int nrecv, int nrecv1,
                                                                int nextrarecv1,
                                                                ExecutionSpace /*space*/)
{
  if (!use_history) return;
  k_history.template sync<DeviceType>();
  k_buf.template sync<DeviceType>();
  k_indices.template sync<DeviceType>();
  d_history = k_history.template view<DeviceType>();
  d_indices = k_indices.template view<DeviceType>();
  d_buf = decltype(d_buf)(k_buf.template view<DeviceType>().data(),
                          k_buf.extent(0) * k_buf.extent(1));
  nrecv1_kk = nrecv1;
  nextrarecv1_kk = nextrarecv1;
  copymode = 1;
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType, TagFixWallSpherocylUnpackExchange>(0, nrecv), *this);
  copymode = 0;
  k_history.template modify<DeviceType>();
}

namespace LAMMPS_NS {
template class FixWallSpherocylKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixWallSpherocylKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
