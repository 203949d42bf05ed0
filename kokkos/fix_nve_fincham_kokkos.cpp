/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

// Same step order as src/fix_nve_fincham.cpp (see there):
//  initial_integrate: v += dt/2 f/m; x += dt v; Fincham step with M(t) -> w_b(t + dt/2),
//    q(t + dt); omega = R(q) w_b(t + dt/2).
//  final_integrate: v += dt/2 f/m; w_b(t + dt) from Eqs. 10-12 with M(t + dt); omega = R w_b.

#include "fix_nve_fincham_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "atom_vec_spherocyl_kokkos.h"
#include "error.h"
#include "force.h"
#include "memory_kokkos.h"
#include "spherocyl_fincham.h"
#include "spherocyl_inertia.h"
#include "spherocyl_kokkos_masks.h"
#include "spherocyl_math.h"
#include "update.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;
using namespace SpherocylKernel;

static constexpr unsigned int SHAPE_READ =
    RMASS_MASK | RADIUS_MASK | SPHEROCYL_LENGTH_MASK | MASK_MASK;
static constexpr unsigned int INITIAL_READ =
    X_MASK | V_MASK | F_MASK | OMEGA_MASK | TORQUE_MASK | SPHEROCYL_QUAT_MASK | SHAPE_READ;
static constexpr unsigned int INITIAL_MODIFY = X_MASK | V_MASK | OMEGA_MASK | SPHEROCYL_QUAT_MASK;
static constexpr unsigned int FINAL_READ =
    V_MASK | F_MASK | OMEGA_MASK | TORQUE_MASK | SPHEROCYL_QUAT_MASK | SHAPE_READ;
static constexpr unsigned int FINAL_MODIFY = V_MASK | OMEGA_MASK;

/* ---------------------------------------------------------------------- */

template <class DeviceType>
FixNVEFinchamKokkos<DeviceType>::FixNVEFinchamKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixNVEFincham(lmp, narg, arg)
{
  kokkosable = 1;
  exchange_comm_device = sort_device = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = EMPTY_MASK;      // each method syncs what it reads
  datamask_modify = EMPTY_MASK;

  if (!dynamic_cast<AtomVecSpherocylKokkos *>(atom->avec))
    error->all(FLERR, "Fix nve/fincham/kk requires atom style spherocyl/kk (atom style is {})",
               atom->atom_style);

  // the CPU constructor allocated the (all-NaN: no atom has a state yet) rows with
  // memory->grow: allocate them as a DualView instead
  memory->destroy(state);
  state = nullptr;
  nmax_state = 0;
  grow_arrays(atom->nmax);
}

template <class DeviceType> FixNVEFinchamKokkos<DeviceType>::~FixNVEFinchamKokkos()
{
  if (copymode) return;
  memoryKK->destroy_kokkos(k_state, state);
  array_atom = nullptr;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::set_views()
{
  auto avecKK = dynamic_cast<AtomVecSpherocylKokkos *>(atom->avec);
  x = atomKK->k_x.view<DeviceType>();
  v = atomKK->k_v.view<DeviceType>();
  omega = atomKK->k_omega.view<DeviceType>();
  f = atomKK->k_f.view<DeviceType>();
  torque = atomKK->k_torque.view<DeviceType>();
  rmass = atomKK->k_rmass.view<DeviceType>();
  radius = atomKK->k_radius.view<DeviceType>();
  mask = atomKK->k_mask.view<DeviceType>();
  length = avecKK->k_length.template view<DeviceType>();
  quat = avecKK->k_quat.template view<DeviceType>();
  d_state = k_state.template view<DeviceType>();
  dt = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  ftm2v = force->ftm2v;
}

/* ----------------------------------------------------------------------
   once per run, on the host: the CPU fix decides which stored states still hold
------------------------------------------------------------------------- */

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::setup(int vflag)
{
  atomKK->sync(Host, INITIAL_READ);
  k_state.sync_host();
  FixNVEFincham::setup(vflag);
  k_state.modify_host();
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::initial_integrate(int)
{
  atomKK->sync(execution_space, INITIAL_READ);
  k_state.template sync<DeviceType>();
  set_views();
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  copymode = 1;
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType, TagFinchamInitial>(0, nlocal), *this);
  copymode = 0;
  atomKK->modified(execution_space, INITIAL_MODIFY);
  k_state.template modify<DeviceType>();
}

template <class DeviceType>
KOKKOS_INLINE_FUNCTION void FixNVEFinchamKokkos<DeviceType>::operator()(TagFinchamInitial,
                                                                      const int &i) const
{
  if (!(mask(i) & groupbit)) return;

  const double dtfm = dtf / rmass(i);
  for (int k = 0; k < 3; k++) {
    v(i, k) += dtfm * f(i, k);
    x(i, k) += dt * v(i, k);
  }

  double q[4] = {quat(i, 0), quat(i, 1), quat(i, 2), quat(i, 3)};
  double s[NSTATE];
  for (int k = 0; k < NSTATE; k++) s[k] = d_state(i, k);

  double R[3][3], inertia[3], tb[3];
  const double ts[3] = {torque(i, 0), torque(i, 1), torque(i, 2)};
  quat_to_mat(q, R);
  principal_inertia(rmass(i), radius(i), length(i), inertia);
  space_to_body(R, ts, tb);
  for (int k = 0; k < 3; k++) tb[k] *= ftm2v;

  // timestep changed during the run, or an atom without state (NaN): start it here, as the
  // CPU fix's start_state() does
  if (s[DTSTATE] != dt) {
    if (!(s[DTSTATE] > 0.0)) {
      const double om[3] = {omega(i, 0), omega(i, 1), omega(i, 2)};
      space_to_body(R, om, &s[WFULL]);
    }
    fincham_start(&s[WFULL], inertia, tb, dt, &s[WHALF]);
    s[DTSTATE] = dt;
  }

  fincham_step(&s[WHALF], q, inertia, tb, dt, &s[WHALF], q, &s[WFULL]);

  double w[3];
  quat_to_mat(q, R);
  body_to_space(R, &s[WHALF], w);
  for (int k = 0; k < 3; k++) omega(i, k) = w[k];
  for (int k = 0; k < 4; k++) quat(i, k) = q[k];
  for (int k = 0; k < NSTATE; k++) d_state(i, k) = s[k];
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::final_integrate()
{
  atomKK->sync(execution_space, FINAL_READ);
  k_state.template sync<DeviceType>();
  set_views();
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  copymode = 1;
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType, TagFinchamFinal>(0, nlocal), *this);
  copymode = 0;
  atomKK->modified(execution_space, FINAL_MODIFY);
  k_state.template modify<DeviceType>();
}

template <class DeviceType>
KOKKOS_INLINE_FUNCTION void FixNVEFinchamKokkos<DeviceType>::operator()(TagFinchamFinal,
                                                                      const int &i) const
{
  if (!(mask(i) & groupbit)) return;

  const double dtfm = dtf / rmass(i);
  for (int k = 0; k < 3; k++) v(i, k) += dtfm * f(i, k);

  const double q[4] = {quat(i, 0), quat(i, 1), quat(i, 2), quat(i, 3)};
  const double wh[3] = {d_state(i, WHALF + 0), d_state(i, WHALF + 1), d_state(i, WHALF + 2)};
  const double ts[3] = {torque(i, 0), torque(i, 1), torque(i, 2)};
  double R[3][3], inertia[3], tb[3], wf[3], w[3];
  quat_to_mat(q, R);
  principal_inertia(rmass(i), radius(i), length(i), inertia);
  space_to_body(R, ts, tb);
  for (int k = 0; k < 3; k++) tb[k] *= ftm2v;

  fincham_half_kick(wh, inertia, tb, dt, wf);
  body_to_space(R, wf, w);
  for (int k = 0; k < 3; k++) {
    d_state(i, WFULL + k) = wf[k];
    omega(i, k) = w[k];
  }
}

/* ----------------------------------------------------------------------
   per-atom state: host-side paths (classic exchange, restart, new atoms)
------------------------------------------------------------------------- */

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::grow_arrays(int nmax)
{
  // DualView::resize keeps the contents of the last modified side: make it the device, then
  // bring the host copy up to date and give the new rows no state (NaN), as the CPU fix does
  k_state.sync_device();
  k_state.modify_device();
  memoryKK->grow_kokkos(k_state, state, nmax, NSTATE, "nve/fincham/kk:state");
  k_state.sync_host();
  for (int i = nmax_state; i < nmax; i++) FixNVEFincham::set_arrays(i);
  nmax_state = nmax;
  k_state.modify_host();
  array_atom = state;
}

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::copy_arrays(int i, int j, int d)
{
  k_state.sync_host();
  FixNVEFincham::copy_arrays(i, j, d);
  k_state.modify_host();
}

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::set_arrays(int i)
{
  k_state.sync_host();
  FixNVEFincham::set_arrays(i);
  k_state.modify_host();
}

template <class DeviceType> int FixNVEFinchamKokkos<DeviceType>::pack_exchange(int i, double *buf)
{
  k_state.sync_host();
  return FixNVEFincham::pack_exchange(i, buf);
}

template <class DeviceType>
int FixNVEFinchamKokkos<DeviceType>::unpack_exchange(int nlocal, double *buf)
{
  k_state.sync_host();
  const int n = FixNVEFincham::unpack_exchange(nlocal, buf);
  k_state.modify_host();
  return n;
}

template <class DeviceType> int FixNVEFinchamKokkos<DeviceType>::pack_restart(int i, double *buf)
{
  k_state.sync_host();
  return FixNVEFincham::pack_restart(i, buf);
}

template <class DeviceType>
void FixNVEFinchamKokkos<DeviceType>::unpack_restart(int nlocal, int nth)
{
  k_state.sync_host();
  FixNVEFincham::unpack_restart(nlocal, nth);
  k_state.modify_host();
}

/* ----------------------------------------------------------------------
   device paths: sort and exchange
------------------------------------------------------------------------- */

template <class DeviceType>
void FixNVEFinchamKokkos<DeviceType>::sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &Sorter)
{
  // AtomKokkos sorts on the device whatever this fix's execution space
  k_state.sync_device();
  Sorter.sort(LMPDeviceType(), k_state.d_view);
  k_state.modify_device();
}

template <class DeviceType>
int FixNVEFinchamKokkos<DeviceType>::pack_exchange_kokkos(const int &nsend,
                                                          DAT::tdual_xfloat_2d &k_buf,
                                                          DAT::tdual_int_1d k_sendlist,
                                                          DAT::tdual_int_1d k_copylist,
                                                          ExecutionSpace /*space*/)
{
  k_state.template sync<DeviceType>();
  k_buf.template sync<DeviceType>();
  k_sendlist.template sync<DeviceType>();
  k_copylist.template sync<DeviceType>();

  auto l_state = k_state.template view<DeviceType>();
  auto sendlist = k_sendlist.template view<DeviceType>();
  auto copylist = k_copylist.template view<DeviceType>();
  typename AT::t_xfloat_1d_um buf(k_buf.template view<DeviceType>().data(),
                                  k_buf.extent(0) * k_buf.extent(1));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, nsend), KOKKOS_LAMBDA(const int &m) {
    const int i = sendlist(m);
    for (int k = 0; k < NSTATE; k++) buf(m * NSTATE + k) = l_state(i, k);
    // the atom vec moved atom j into the hole i: move its state too, and leave j's row
    // without state, as the CPU fix's copy_arrays(j, i, delflag = 1) does
    const int j = copylist(m);
    if (j > -1)
      for (int k = 0; k < NSTATE; k++) {
        l_state(i, k) = l_state(j, k);
        l_state(j, k) = nan;
      }
  });
  k_state.template modify<DeviceType>();
  k_buf.template modify<DeviceType>();
  return nsend * NSTATE;
}

template <class DeviceType>
void FixNVEFinchamKokkos<DeviceType>::unpack_exchange_kokkos(DAT::tdual_xfloat_2d &k_buf,
                                                             DAT::tdual_int_1d &k_indices,
                                                             int nrecv, int /*nrecv1*/,
                                                             int /*nextrarecv1*/,
                                                             ExecutionSpace /*space*/)
{
  // fixed size per atom: the second neighbour's atoms follow the first's contiguously
  k_state.template sync<DeviceType>();
  k_indices.template sync<DeviceType>();
  auto l_state = k_state.template view<DeviceType>();
  auto indices = k_indices.template view<DeviceType>();
  typename AT::t_xfloat_1d_um buf(k_buf.template view<DeviceType>().data(),
                                  k_buf.extent(0) * k_buf.extent(1));

  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, nrecv), KOKKOS_LAMBDA(const int &m) {
    const int i = indices(m);
    if (i > -1)
      for (int k = 0; k < NSTATE; k++) l_state(i, k) = buf(m * NSTATE + k);
  });
  k_state.template modify<DeviceType>();
}

namespace LAMMPS_NS {
template class FixNVEFinchamKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixNVEFinchamKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
