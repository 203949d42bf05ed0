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
#include "spherocyl_contact_model.h"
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
    PairSpherocylHooke(lmp), d_sums("pair:sums"), d_onsets_total("pair:onsets"),
    fix_historyKK(nullptr)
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
  if (history_needed() && !fix_history && !modify->get_fix_by_id(HISTORY_ID)) {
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

  const char *why = friction_anywhere() ? "a tangential spring (kt > 0)" : "contact statistics";
  if (use_history && neighflag == FULL)
    error->all(FLERR, "Pair style spherocyl/hooke/kk with {} needs a half neighbor list: use "
               "-pk kokkos neigh half", why);
  if (use_history && force->newton_pair)
    error->all(FLERR, "Pair style spherocyl/hooke/kk with {} needs newton off (fix "
               "neigh/history/kk): use -pk kokkos newton off", why);

  const int n = atom->ntypes + 1;
  if ((int) k_coeffs.extent(0) != n)
    k_coeffs = decltype(k_coeffs)("pair:coeffs", n, n);
  if ((int) k_ext_type.extent(0) != n) k_ext_type = decltype(k_ext_type)("pair:ext_type", n);
}

/* ----------------------------------------------------------------------
   Pair::init() calls init_one() for every type pair after init_style(): mirror the mixed
   coefficients to the device
------------------------------------------------------------------------- */

template <class DeviceType> double PairSpherocylHookeKokkos<DeviceType>::init_one(int i, int j)
{
  const double cutone = PairSpherocylHooke::init_one(i, j);
  k_coeffs.view_host()(i, j) = k_coeffs.view_host()(j, i) = coeffs[i][j];
  k_coeffs.modify_host();
  k_ext_type.view_host()(i) = extent_type[i];
  k_ext_type.view_host()(j) = extent_type[j];
  k_ext_type.modify_host();
  return cutone;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType>
void PairSpherocylHookeKokkos<DeviceType>::compute(int eflag_in, int vflag_in)
{
  ev_init(eflag_in, vflag_in, 0);
  if (eflag_atom || vflag_atom)
    error->all(FLERR, "Pair style spherocyl/hooke/kk does not tally per-atom energy or virial");

  atomKK->sync(execution_space, datamask_read);
  if (eflag_in || vflag_in) atomKK->modified(execution_space, datamask_modify);
  else atomKK->modified(execution_space, F_MASK | TORQUE_MASK);

  rods.fetch(atomKK);
  type = atomKK->k_type.template view<DeviceType>();

  nlocal = atom->nlocal;
  nall = atom->nlocal + atom->nghost;
  newton_pair_kk = force->newton_pair;
  for (int k = 0; k < 4; k++) special_lj_kk[k] = force->special_lj[k];
  settings_kk = contact_settings(update->setupflag ? 0 : 1);

  k_coeffs.template sync<DeviceType>();
  d_coeffs = k_coeffs.template view<DeviceType>();
  k_ext_type.template sync<DeviceType>();
  d_ext_type = k_ext_type.template view<DeviceType>();
  if (neighbor->ago == 0) check_extents_kk();

  // onsets are counted in every force call; the contacts now, the overlaps and the per-atom
  // counts (a reduction) only on the steps a contacts compute is due
  const bool sums = stats_flag && contact_sums_wanted();
  if (sums && stats_peratom) {
    if ((int) k_count.extent(0) < nall) k_count = decltype(k_count)("pair:contact_count", atom->nmax);
    d_count = k_count.template view<DeviceType>();
    Kokkos::deep_copy(d_count, 0.0);
    k_count.template modify<DeviceType>();
  }

  copymode = 1;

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

  search(inum);
  SpherocylPairSums psums;
  const int ev = (eflag_global || vflag_global) ? 1 : 0;
  if (neighflag == FULL) {
    if (ev) launch<FULL, 0, STATS_NONE, 1>(inum, psums);
    else launch<FULL, 0, STATS_NONE, 0>(inum, psums);
  } else if (neighflag == HALFTHREAD) {
    launch_half<HALFTHREAD>(inum, sums, ev, psums);
  } else {
    launch_half<HALF>(inum, sums, ev, psums);
  }

  if (use_history) {
    fix_historyKK->k_firstflag.template modify<DeviceType>();
    fix_historyKK->k_firstvalue.template modify<DeviceType>();
  }
  if (sums) {
    stats_step = update->ntimestep;
    if (stats_peratom) k_count.template modify<DeviceType>();
  }

  copymode = 0;

  if (eflag_global) eng_vdwl += psums.ev.evdwl;
  if (vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += psums.ev.v[k];
}

/* ----------------------------------------------------------------------
   PairSpherocylHooke::check_extents() on the device: the kernel's pre-test takes l/2 + r of
   rod j as at most the largest of its type when the run started
------------------------------------------------------------------------- */

template <class DeviceType> void PairSpherocylHookeKokkos<DeviceType>::check_extents_kk()
{
  const auto len = rods.length;
  const auto rad = rods.radius;
  const auto typ = type;
  const auto ext = d_ext_type;
  int bad = 0;    // 1 + the last local atom beyond its type's extent; none: Max's identity
  Kokkos::parallel_reduce(
      Kokkos::RangePolicy<DeviceType>(0, nlocal),
      KOKKOS_LAMBDA(const int i, int &b) {
        if (rod_extent(rad(i), len(i)) > ext(typ(i)) && i + 1 > b) b = i + 1;
      },
      Kokkos::Max<int>(bad));
  if (bad <= 0) return;
  atomKK->sync(Host, TAG_MASK | TYPE_MASK | RADIUS_MASK | SPHEROCYL_SHAPE_MASK);
  extent_error(bad - 1);
}

/* ----------------------------------------------------------------------
   the listed pairs as one flat array, made again whenever the list is (neighbor->ago == 0:
   LAMMPS sorts and exchanges atoms only then): pair p is rod d_pair_i(p)'s listed neighbor
   d_pair_jj(p), the list's entry d_pair_j(p) (j with its special bits). A thread per pair
   instead of per rod: with about one listed pair per rod, a warp's loop over each rod's
   pairs ran as often as the longest list of its 32 rods, most lanes idle.
------------------------------------------------------------------------- */

template <class DeviceType> void PairSpherocylHookeKokkos<DeviceType>::flatten_pairs(int inum)
{
  const auto ilist = d_ilist;
  const auto numneigh = d_numneigh;
  const auto neighbors = d_neighbors;
  if ((int) d_pair_start.extent(0) < inum)
    d_pair_start = decltype(d_pair_start)("pair:pair_start", inum);
  const auto start = d_pair_start;
  int total = 0;
  Kokkos::parallel_scan(
      Kokkos::RangePolicy<DeviceType>(0, inum),
      KOKKOS_LAMBDA(const int ii, int &sum, const bool final) {
        if (final) start(ii) = sum;
        sum += numneigh[ilist[ii]];
      },
      total);
  npairs = total;
  pairs_inum = inum;
  pairs_list = d_neighbors.data();
  if ((int) d_pair_i.extent(0) < npairs) {
    const int n = npairs + npairs / 8 + 64;    // headroom: the next lists are a bit longer
    using Pairs = decltype(d_pair_i);
    d_pair_i = Pairs(Kokkos::view_alloc("pair:pair_i", Kokkos::WithoutInitializing), n);
    d_pair_jj = Pairs(Kokkos::view_alloc("pair:pair_jj", Kokkos::WithoutInitializing), n);
    d_pair_j = Pairs(Kokkos::view_alloc("pair:pair_j", Kokkos::WithoutInitializing), n);
  }
  const auto pi = d_pair_i, pjj = d_pair_jj, pj = d_pair_j;
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, inum), KOKKOS_LAMBDA(const int ii) {
        const int i = ilist[ii];
        const int jnum = numneigh[i];
        for (int jj = 0, p = start(ii); jj < jnum; jj++, p++) {
          pi(p) = i;
          pjj(p) = jj;
          pj(p) = neighbors(i, jj);
        }
      });
}

/* ----------------------------------------------------------------------
   the search kernel over all listed pairs; its marks are sized as the neighbor list (new
   views are zero, as the contact kernel leaves them)
------------------------------------------------------------------------- */

template <class DeviceType> void PairSpherocylHookeKokkos<DeviceType>::search(int inum)
{
  if (d_touch.extent(0) != d_neighbors.extent(0) || d_touch.extent(1) != d_neighbors.extent(1))
    d_touch = decltype(d_touch)("pair:touch", d_neighbors.extent(0), d_neighbors.extent(1));
  if (d_ntouch.extent(0) < d_neighbors.extent(0))
    d_ntouch = decltype(d_ntouch)("pair:ntouch", d_neighbors.extent(0));
  // (the list is the same between builds: a new inum or storage is only a safeguard)
  if (neighbor->ago == 0 || npairs < 0 || inum != pairs_inum || d_neighbors.data() != pairs_list)
    flatten_pairs(inum);
  if (use_history)
    Kokkos::parallel_for(
        Kokkos::RangePolicy<DeviceType, TagPairSpherocylHookeSearch<1>>(0, npairs), *this);
  else
    Kokkos::parallel_for(
        Kokkos::RangePolicy<DeviceType, TagPairSpherocylHookeSearch<0>>(0, npairs), *this);
}

/* ----------------------------------------------------------------------
   one launch of the contact loop: a plain loop, or a reduction for energy/virial (to the
   host, as LAMMPS's pair styles) or for the sums of the contact statistics only (into a
   device view); the kernel adds onsets to the device's running total: no host round trip
------------------------------------------------------------------------- */

// a half list: the statistics' sums, the onsets only, the contact history alone, or none
template <class DeviceType>
template <int NEIGHFLAG>
void PairSpherocylHookeKokkos<DeviceType>::launch_half(int inum, bool sums, int ev,
                                                       SpherocylPairSums &psums)
{
  if (sums) {
    if (ev) launch<NEIGHFLAG, 1, STATS_SUMS, 1>(inum, psums);
    else launch<NEIGHFLAG, 1, STATS_SUMS, 0>(inum, psums);
  } else if (stats_flag) {
    if (ev) launch<NEIGHFLAG, 1, STATS_ONSETS, 1>(inum, psums);
    else launch<NEIGHFLAG, 1, STATS_ONSETS, 0>(inum, psums);
  } else if (use_history) {
    if (ev) launch<NEIGHFLAG, 1, STATS_NONE, 1>(inum, psums);
    else launch<NEIGHFLAG, 1, STATS_NONE, 0>(inum, psums);
  } else {
    if (ev) launch<NEIGHFLAG, 0, STATS_NONE, 1>(inum, psums);
    else launch<NEIGHFLAG, 0, STATS_NONE, 0>(inum, psums);
  }
}

template <class DeviceType>
template <int NEIGHFLAG, int HISTORY, int STATS, int EVFLAG>
void PairSpherocylHookeKokkos<DeviceType>::launch(int inum, SpherocylPairSums &sums)
{
  // a full list never writes j, whatever newton says; the history needs newton off
  // (init_style)
  if (NEIGHFLAG != FULL && !HISTORY && newton_pair_kk)
    launch_tagged<TagPairSpherocylHookeCompute<NEIGHFLAG, 1, HISTORY, STATS, EVFLAG>, STATS,
                  EVFLAG>(inum, sums);
  else
    launch_tagged<TagPairSpherocylHookeCompute<NEIGHFLAG, 0, HISTORY, STATS, EVFLAG>, STATS,
                  EVFLAG>(inum, sums);
}

template <class DeviceType>
template <class Tag, int STATS, int EVFLAG>
void PairSpherocylHookeKokkos<DeviceType>::launch_tagged(int inum, SpherocylPairSums &sums)
{
  auto policy = Kokkos::RangePolicy<DeviceType, Tag>(0, inum);
  if (EVFLAG) {
    Kokkos::parallel_reduce(policy, *this, sums);
    if (STATS == STATS_SUMS) Kokkos::deep_copy(d_sums, sums);
  } else if (STATS == STATS_SUMS) {
    Kokkos::parallel_reduce(policy, *this, d_sums);
  } else {
    Kokkos::parallel_for(policy, *this);
  }
}

/* ---------------------------------------------------------------------- */

// a pair seen by two loops (full list; newton off with j a ghost) counts half in each
template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR>
KOKKOS_INLINE_FUNCTION double PairSpherocylHookeKokkos<DeviceType>::pair_weight(int j) const
{
  if (NEIGHFLAG == FULL) return 0.5;
  if (NEWTON_PAIR) return 1.0;
  return (j < nlocal) ? 1.0 : 0.5;
}

/* ----------------------------------------------------------------------
   the search for listed pair p: mark it if in contact and count it for its rod i; a pair
   that touched at the last step and is apart now ends its history here (the contact kernel
   does not see it), as the loop of PairSpherocylHooke::compute() does
------------------------------------------------------------------------- */

template <class DeviceType>
template <int HISTORY>
KOKKOS_INLINE_FUNCTION void PairSpherocylHookeKokkos<DeviceType>::operator()(
    TagPairSpherocylHookeSearch<HISTORY>, const int p) const
{
  const int i = d_pair_i(p);
  const int jj = d_pair_jj(p);
  int j = d_pair_j(p);
  const double factor_lj = special_lj_kk[j >> SBBITS & 3];
  j &= NEIGHMASK;
  ContactRod gi;
  load_rod_shape(rods.rod(i), gi);
  const ExtentBoundedRod<typename SpherocylContactViews<DeviceType>::Rod> rj{
      rods.rod(j), d_ext_type(type(j))};
  ContactGeom g;
  double aj[3], hj, radj;
  if (spherocyl_touch(gi, rj, settings_kk, factor_lj, g, aj, hj, radj)) {
    d_touch(i, jj) = 1;
    Kokkos::atomic_add(&d_ntouch(i), 1);    // rare: pairs in contact only
  } else if (HISTORY && d_firsttouch(i, jj)) {
    d_firsttouch(i, jj) = 0;
    if (d_coeffs(type(i), type(j)).kt > 0.0)
      for (int k = 0; k < 3; k++) d_firstshear(i, 3 * jj + k) = 0.0;
  }
}

/* ----------------------------------------------------------------------
   the contacts of owned rod ii that the search marked (clearing the marks): the loop of
   PairSpherocylHooke::compute() over them. The contact is computed again from the same data
   (its geometry is cheap, a contact rare); this computation decides.
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int STATS, int EVFLAG>
KOKKOS_INLINE_FUNCTION void PairSpherocylHookeKokkos<DeviceType>::operator()(
    TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, STATS, EVFLAG>, const int ii,
    SpherocylPairSums &sums) const
{
  // j is written only by half lists, atomically with HALFTHREAD
  Kokkos::View<typename KK::t_f::data_type, typename KK::t_f::array_layout,
               typename KKDevice<DeviceType>::value,
               Kokkos::MemoryTraits<AtomicF<NEIGHFLAG>::value>>
      a_f = rods.f, a_torque = rods.torque;
  Kokkos::View<double *, Kokkos::LayoutRight, typename KKDevice<DeviceType>::value,
               Kokkos::MemoryTraits<AtomicF<NEIGHFLAG>::value>>
      a_count = d_count;

  const int i = d_ilist[ii];
  const int ntouch = d_ntouch(i);
  if (ntouch == 0) return;    // most rods of a gas touch nothing in a step
  d_ntouch(i) = 0;
  LazyContactRod<typename SpherocylContactViews<DeviceType>::Rod> ri(rods.rod(i));
  const int itype = type(i);
  const int jnum = d_numneigh[i];

  double fi[3] = {0.0, 0.0, 0.0}, ti[3] = {0.0, 0.0, 0.0}, count_i = 0.0;

  for (int jj = 0, seen = 0; jj < jnum && seen < ntouch; jj++) {
    if (!d_touch(i, jj)) continue;
    d_touch(i, jj) = 0;
    seen++;
    int j = d_neighbors(i, jj);
    const double factor_lj = special_lj_kk[j >> SBBITS & 3];
    j &= NEIGHMASK;
    const ContactCoeffs c = d_coeffs(itype, type(j));

    // the spring of a pair apart is zero (fix neigh/history starts new pairs so too): load
    // and store it only for pairs that touch or touched
    const bool was_touching = HISTORY && d_firsttouch(i, jj);
    const bool spring = HISTORY && c.kt > 0.0;
    double sh[3] = {0.0, 0.0, 0.0};
    if (spring && was_touching)
      for (int k = 0; k < 3; k++) sh[k] = d_firstshear(i, 3 * jj + k);

    ContactResult res;
    // rod j's extent is at most its type's (check_extents_kk): most pairs end there
    const ExtentBoundedRod<typename SpherocylContactViews<DeviceType>::Rod> rj{
        rods.rod(j), d_ext_type(type(j))};
    const bool touching = spherocyl_contact(ri, rj, c, settings_kk, factor_lj,
                                            spring ? sh : nullptr, res);
    if (HISTORY) {
      if (touching != was_touching) d_firsttouch(i, jj) = touching ? 1 : 0;
      if (spring && (touching || was_touching))
        for (int k = 0; k < 3; k++) d_firstshear(i, 3 * jj + k) = sh[k];
    }
    if (!touching) continue;

    const ContactForce &cf = res.cf;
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
    const double w = pair_weight<NEIGHFLAG, NEWTON_PAIR>(j);
    if (STATS) {
      ContactStats st = {0.0, 0.0, 0.0};
      count_contact(st, w, was_touching || !settings_kk.update_history, res.g.delta,
                    ri.shape().radius, rods.radius(j));
      // onsets are rare: straight into the running total (sums of 1 and 1/2, exact in any
      // order), no second kernel per step
      if (st.onsets != 0.0) Kokkos::atomic_add(&d_onsets_total(), st.onsets);
      if (STATS == STATS_SUMS) {
        sums.contacts += st.contacts;
        sums.overlap += st.overlap;
        if (stats_peratom) {
          count_i += 1.0;
          if (NEIGHFLAG != FULL && j < nlocal) a_count(j) += 1.0;
        }
      }
    }
    if (EVFLAG) {
      const double *xi = ri.shape().x;
      const double dx[3] = {xi[0] - rods.x(j, 0), xi[1] - rods.x(j, 1), xi[2] - rods.x(j, 2)};
      if (eflag_global) sums.ev.evdwl += w * cf.energy;
      if (vflag_global) {
        sums.ev.v[0] += w * dx[0] * cf.f[0];
        sums.ev.v[1] += w * dx[1] * cf.f[1];
        sums.ev.v[2] += w * dx[2] * cf.f[2];
        sums.ev.v[3] += w * dx[0] * cf.f[1];
        sums.ev.v[4] += w * dx[0] * cf.f[2];
        sums.ev.v[5] += w * dx[1] * cf.f[2];
      }
    }
  }

  // a rod without contacts adds nothing: no read-modify-write (atomic with HALFTHREAD)
  if (!ri.touched()) return;
  for (int k = 0; k < 3; k++) {
    a_f(i, k) += fi[k];
    a_torque(i, k) += ti[k];
  }
  if (STATS == STATS_SUMS && stats_peratom) a_count(i) += count_i;
}

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int STATS, int EVFLAG>
KOKKOS_INLINE_FUNCTION void PairSpherocylHookeKokkos<DeviceType>::operator()(
    TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, STATS, EVFLAG>,
    const int ii) const
{
  SpherocylPairSums sums;
  this->template operator()<NEIGHFLAG, NEWTON_PAIR, HISTORY, STATS, EVFLAG>(
      TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, STATS, EVFLAG>(), ii, sums);
}

/* ----------------------------------------------------------------------
   the statistics, read from the device when a compute asks (output steps only)
------------------------------------------------------------------------- */

template <class DeviceType> ContactStats PairSpherocylHookeKokkos<DeviceType>::contact_stats()
{
  auto h_sums = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_sums);
  auto h_total = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_onsets_total);
  return {h_sums().contacts, h_total(), h_sums().overlap};
}

template <class DeviceType> double *PairSpherocylHookeKokkos<DeviceType>::contact_counts()
{
  if (!stats_peratom || k_count.extent(0) == 0) return nullptr;
  k_count.sync_host();
  return k_count.view_host().data();
}

namespace LAMMPS_NS {
template class PairSpherocylHookeKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class PairSpherocylHookeKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
