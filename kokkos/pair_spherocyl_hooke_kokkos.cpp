/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#include "pair_spherocyl_hooke_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "atom_vec_spherocyl_kokkos.h"
#include "error.h"
#include "fix_neigh_history_kokkos.h"
#include "force.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "modify.h"
#include "neigh_list_kokkos.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "spherocyl_contact.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace SpherocylKernel;

// IDs of the history fix and its placeholder: the CPU style's (src/pair_spherocyl_hooke.cpp)
static const char HISTORY_ID[] = "NEIGH_HISTORY_SPHEROCYL";
static const char DUMMY_ID[] = "NEIGH_HISTORY_SPHEROCYL_DUMMY";

/* ---------------------------------------------------------------------- */

template <class DeviceType>
PairSpherocylHookeKokkos<DeviceType>::PairSpherocylHookeKokkos(LAMMPS *lmp) :
    PairSpherocylHooke(lmp), fix_historyKK(nullptr)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | OMEGA_MASK | F_MASK | TORQUE_MASK | TYPE_MASK |
      RMASS_MASK | RADIUS_MASK | SPHEROCYL_SHAPE_MASK | SPHEROCYL_QUAT_MASK | ENERGY_MASK |
      VIRIAL_MASK;
  datamask_modify = F_MASK | TORQUE_MASK | ENERGY_MASK | VIRIAL_MASK;
}

template <class DeviceType> PairSpherocylHookeKokkos<DeviceType>::~PairSpherocylHookeKokkos()
{
  if (copymode) return;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void PairSpherocylHookeKokkos<DeviceType>::init_style()
{
  if (!dynamic_cast<AtomVecSpherocylKokkos *>(atom->avec))
    error->all(FLERR, "Pair style spherocyl/hooke/kk requires atom style spherocyl/kk");

  // the CPU init_style() finds the history fix by ID: put the Kokkos one there first
  int history = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && kt[i][j] > 0.0) history = 1;
  if (history && !fix_history && !modify->get_fix_by_id(HISTORY_ID)) {
    const bool device = execution_space == Device;
    modify->replace_fix(DUMMY_ID,
                        fmt::format("{} all NEIGH_HISTORY/KK/{} 3", HISTORY_ID,
                                    device ? "DEVICE" : "HOST"),
                        1);
  }

  PairSpherocylHooke::init_style();

  fix_historyKK = nullptr;
  if (use_history) {
    fix_historyKK = dynamic_cast<FixNeighHistoryKokkos<DeviceType> *>(fix_history);
    if (!fix_historyKK)
      error->all(FLERR, "Pair style spherocyl/hooke/kk: fix {} is not a fix neigh/history/kk "
                 "of the same execution space", HISTORY_ID);
  }

  neighflag = lmp->kokkos->neighflag;
  auto request = neighbor->find_request(this);
  request->set_kokkos_host(std::is_same_v<DeviceType, LMPHostType> &&
                           !std::is_same_v<DeviceType, LMPDeviceType>);
  request->set_kokkos_device(std::is_same_v<DeviceType, LMPDeviceType>);
  if (neighflag == FULL) request->enable_full();

  if (use_history && neighflag == FULL)
    error->all(FLERR, "Pair style spherocyl/hooke/kk with a tangential spring (kt > 0) needs a "
               "half neighbor list: use -pk kokkos neigh half");
  if (use_history && force->newton_pair)
    error->all(FLERR, "Pair style spherocyl/hooke/kk with a tangential spring (kt > 0) needs "
               "newton off (fix neigh/history/kk): use -pk kokkos newton off");

  const int n = atom->ntypes + 1;
  if ((int) k_params.extent(0) != n)
    k_params = Kokkos::DualView<SpherocylHookeParams **, Kokkos::LayoutRight, DeviceType>(
        "pair:params", n, n);
}

/* ----------------------------------------------------------------------
   Pair::init() calls init_one() for every type pair after init_style(): mirror the mixed
   coefficients to the device
------------------------------------------------------------------------- */

template <class DeviceType> double PairSpherocylHookeKokkos<DeviceType>::init_one(int i, int j)
{
  const double cutone = PairSpherocylHooke::init_one(i, j);
  const SpherocylHookeParams p = {kn[i][j], gfac[i][j], kt[i][j], gammat[i][j], mu[i][j]};
  k_params.view_host()(i, j) = k_params.view_host()(j, i) = p;
  k_params.modify_host();
  return cutone;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void PairSpherocylHookeKokkos<DeviceType>::compute(int eflag_in, int vflag_in)
{
  ev_init(eflag_in, vflag_in, 0);
  if (eflag_atom || vflag_atom)
    error->all(FLERR, "Pair style spherocyl/hooke/kk does not tally per-atom energy or virial");

  update_history_kk = update->setupflag ? 0 : 1;

  atomKK->sync(execution_space, datamask_read);
  if (eflag_in || vflag_in) atomKK->modified(execution_space, datamask_modify);
  else atomKK->modified(execution_space, F_MASK | TORQUE_MASK);

  auto avecKK = dynamic_cast<AtomVecSpherocylKokkos *>(atom->avec);
  x = atomKK->k_x.view<DeviceType>();
  v = atomKK->k_v.view<DeviceType>();
  omega = atomKK->k_omega.view<DeviceType>();
  f = atomKK->k_f.view<DeviceType>();
  torque = atomKK->k_torque.view<DeviceType>();
  type = atomKK->k_type.view<DeviceType>();
  rmass = atomKK->k_rmass.view<DeviceType>();
  radius = atomKK->k_radius.view<DeviceType>();
  length = avecKK->k_length.template view<DeviceType>();
  quat = avecKK->k_quat.template view<DeviceType>();

  nlocal = atom->nlocal;
  nall = atom->nlocal + atom->nghost;
  newton_pair_kk = force->newton_pair;
  for (int k = 0; k < 4; k++) special_lj_kk[k] = force->special_lj[k];
  dt_kk = dt;
  damping_effective = (damping_mode == DAMP_EFFECTIVE) ? 1 : 0;
  limit_damping_kk = limit_damping;

  k_params.template sync<DeviceType>();
  d_params = k_params.template view<DeviceType>();

  copymode = 1;

  // rod axes of owned and ghost atoms, once per force call
  if ((int) d_axis.extent(0) < nall) d_axis = decltype(d_axis)("pair:axis", atom->nmax);
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType, TagPairSpherocylHookeAxes>(0, nall),
                       *this);

  auto k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
  d_numneigh = k_list->d_numneigh;
  d_neighbors = k_list->d_neighbors;
  d_ilist = k_list->d_ilist;
  const int inum = list->inum;

  if (use_history) {
    fix_historyKK->k_firstflag.template sync<DeviceType>();
    fix_historyKK->k_firstvalue.template sync<DeviceType>();
    d_firsttouch = fix_historyKK->k_firstflag.template view<DeviceType>();
    d_firstshear = fix_historyKK->k_firstvalue.template view<DeviceType>();
  }

  EV_FLOAT ev;
  const int evflag_kk = (eflag_global || vflag_global) ? 1 : 0;
  if (neighflag == FULL) {
    if (evflag_kk) launch<FULL, 0, 1>(inum, ev);
    else launch<FULL, 0, 0>(inum, ev);
  } else if (neighflag == HALFTHREAD) {
    if (use_history) {
      if (evflag_kk) launch<HALFTHREAD, 1, 1>(inum, ev);
      else launch<HALFTHREAD, 1, 0>(inum, ev);
    } else {
      if (evflag_kk) launch<HALFTHREAD, 0, 1>(inum, ev);
      else launch<HALFTHREAD, 0, 0>(inum, ev);
    }
  } else {
    if (use_history) {
      if (evflag_kk) launch<HALF, 1, 1>(inum, ev);
      else launch<HALF, 1, 0>(inum, ev);
    } else {
      if (evflag_kk) launch<HALF, 0, 1>(inum, ev);
      else launch<HALF, 0, 0>(inum, ev);
    }
  }

  if (use_history) {
    fix_historyKK->k_firstflag.template modify<DeviceType>();
    fix_historyKK->k_firstvalue.template modify<DeviceType>();
  }

  copymode = 0;

  if (eflag_global) eng_vdwl += ev.evdwl;
  if (vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += ev.v[k];
}

template <class DeviceType>
template <int NEIGHFLAG, int HISTORY, int EVFLAG>
void PairSpherocylHookeKokkos<DeviceType>::launch(int inum, EV_FLOAT &ev)
{
  // a full list never writes j, whatever newton says
  if (NEIGHFLAG != FULL && newton_pair_kk) {
    using Tag = TagPairSpherocylHookeCompute<NEIGHFLAG, 1, HISTORY, EVFLAG>;
    if (EVFLAG) Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, Tag>(0, inum), *this, ev);
    else Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType, Tag>(0, inum), *this);
  } else {
    using Tag = TagPairSpherocylHookeCompute<NEIGHFLAG, 0, HISTORY, EVFLAG>;
    if (EVFLAG) Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, Tag>(0, inum), *this, ev);
    else Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType, Tag>(0, inum), *this);
  }
}

/* ---------------------------------------------------------------------- */

template <class DeviceType>
KOKKOS_INLINE_FUNCTION void
PairSpherocylHookeKokkos<DeviceType>::operator()(TagPairSpherocylHookeAxes, const int i) const
{
  const double q[4] = {quat(i, 0), quat(i, 1), quat(i, 2), quat(i, 3)};
  double a[3];
  quat_to_axis(q, a);
  for (int k = 0; k < 3; k++) d_axis(i, k) = a[k];
}

/* ----------------------------------------------------------------------
   all contacts of owned rod ii: the loop of PairSpherocylHooke::compute()
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int EVFLAG>
KOKKOS_INLINE_FUNCTION void PairSpherocylHookeKokkos<DeviceType>::operator()(
    TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, EVFLAG>, const int ii,
    EV_FLOAT &ev) const
{
  // j is written only by half lists, atomically with HALFTHREAD
  Kokkos::View<typename KK::t_f::data_type, typename KK::t_f::array_layout,
               typename KKDevice<DeviceType>::value,
               Kokkos::MemoryTraits<AtomicF<NEIGHFLAG>::value>>
      a_f = f, a_torque = torque;

  const int i = d_ilist[ii];
  const double xi[3] = {x(i, 0), x(i, 1), x(i, 2)};
  const double ai[3] = {d_axis(i, 0), d_axis(i, 1), d_axis(i, 2)};
  const double vi[3] = {v(i, 0), v(i, 1), v(i, 2)};
  const double wi[3] = {omega(i, 0), omega(i, 1), omega(i, 2)};
  const double li = length(i), hi = 0.5 * li, ri = radius(i), mi = rmass(i);
  const int itype = type(i);
  const int jnum = d_numneigh[i];

  double fi[3] = {0.0, 0.0, 0.0}, ti[3] = {0.0, 0.0, 0.0};

  for (int jj = 0; jj < jnum; jj++) {
    int j = d_neighbors(i, jj);
    const double factor_lj = special_lj_kk[j >> SBBITS & 3];
    j &= NEIGHMASK;

    const double xj[3] = {x(j, 0), x(j, 1), x(j, 2)};
    const double dx[3] = {xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]};
    const double lj = length(j), hj = 0.5 * lj, rj = radius(j);

    // bounding spheres first: most listed pairs of a gas are apart, skip their other loads
    ContactGeom g;
    bool touching = factor_lj != 0.0 && !bounding_spheres_apart(dx, hi + ri, hj + rj);
    if (touching) {
      const double aj[3] = {d_axis(j, 0), d_axis(j, 1), d_axis(j, 2)};
      touching = contact_geometry(xi, ai, hi, ri, xj, aj, hj, rj, g);
    }
    if (!touching) {
      if (HISTORY) {
        d_firsttouch(i, jj) = 0;
        for (int k = 0; k < 3; k++) d_firstshear(i, 3 * jj + k) = 0.0;
      }
      continue;
    }

    const SpherocylHookeParams p = d_params(itype, type(j));
    const double mj = rmass(j);

    const double aj[3] = {d_axis(j, 0), d_axis(j, 1), d_axis(j, 2)};
    const double gamman = contact_damping(damping_effective, p.gfac, p.kn, g, mi, ri, li, ai,
                                          rmass(j), rj, lj, aj);

    ContactParams cp;
    cp.kn = p.kn;
    cp.gamman = gamman;
    cp.kt = p.kt;
    cp.gammat = p.gammat;
    cp.mu = p.mu;
    cp.dt = dt_kk;
    cp.limit_damping = limit_damping_kk;
    cp.update_history = update_history_kk;

    double sh[3] = {0.0, 0.0, 0.0};
    double *shear = nullptr;
    if (HISTORY) {
      d_firsttouch(i, jj) = 1;
      if (p.kt > 0.0) {
        for (int k = 0; k < 3; k++) sh[k] = d_firstshear(i, 3 * jj + k);
        shear = sh;
      }
    }

    const double vj[3] = {v(j, 0), v(j, 1), v(j, 2)};
    const double wj[3] = {omega(j, 0), omega(j, 1), omega(j, 2)};
    ContactForce cf;
    hooke_force(g, vi, wi, vj, wj, cp, shear, cf);
    if (HISTORY && shear)
      for (int k = 0; k < 3; k++) d_firstshear(i, 3 * jj + k) = sh[k];

    if (factor_lj != 1.0) scale_contact(cf, factor_lj);

    for (int k = 0; k < 3; k++) {
      fi[k] += cf.f[k];
      ti[k] += cf.torque_i[k];
    }
    if (NEIGHFLAG != FULL && (NEWTON_PAIR || j < nlocal)) {
      for (int k = 0; k < 3; k++) {
        a_f(j, k) -= cf.f[k];
        a_torque(j, k) += cf.torque_j[k];
      }
    }
    if (EVFLAG) tally<NEIGHFLAG, NEWTON_PAIR>(ev, j, cf.energy, cf.f, dx);
  }

  for (int k = 0; k < 3; k++) {
    a_f(i, k) += fi[k];
    a_torque(i, k) += ti[k];
  }
}

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int EVFLAG>
KOKKOS_INLINE_FUNCTION void PairSpherocylHookeKokkos<DeviceType>::operator()(
    TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, EVFLAG>, const int ii) const
{
  EV_FLOAT ev;
  this->template operator()<NEIGHFLAG, NEWTON_PAIR, HISTORY, EVFLAG>(
      TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, EVFLAG>(), ii, ev);
}

/* ----------------------------------------------------------------------
   global energy and centre-centre virial, as Pair::ev_tally_xyz of the CPU style; a full list
   sees every contact twice
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR>
KOKKOS_INLINE_FUNCTION void PairSpherocylHookeKokkos<DeviceType>::tally(EV_FLOAT &ev, int j,
                                                                       double energy,
                                                                       const double fo[3],
                                                                       const double del[3]) const
{
  double fac;
  if (NEIGHFLAG == FULL) fac = 0.5;
  else if (NEWTON_PAIR) fac = 1.0;
  else fac = (j < nlocal) ? 1.0 : 0.5;
  if (eflag_global) ev.evdwl += fac * energy;
  if (vflag_global) {
    ev.v[0] += fac * del[0] * fo[0];
    ev.v[1] += fac * del[1] * fo[1];
    ev.v[2] += fac * del[2] * fo[2];
    ev.v[3] += fac * del[0] * fo[1];
    ev.v[4] += fac * del[0] * fo[2];
    ev.v[5] += fac * del[1] * fo[2];
  }
}

namespace LAMMPS_NS {
template class PairSpherocylHookeKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class PairSpherocylHookeKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
