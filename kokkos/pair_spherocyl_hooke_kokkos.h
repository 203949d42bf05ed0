/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(spherocyl/hooke/kk,PairSpherocylHookeKokkos<LMPDeviceType>);
PairStyle(spherocyl/hooke/kk/device,PairSpherocylHookeKokkos<LMPDeviceType>);
PairStyle(spherocyl/hooke/kk/host,PairSpherocylHookeKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_PAIR_SPHEROCYL_HOOKE_KOKKOS_H
#define LMP_PAIR_SPHEROCYL_HOOKE_KOKKOS_H

#include "pair_kokkos.h"
#include "pair_spherocyl_hooke.h"
#include "spherocyl_kokkos_compat.h"
#include "spherocyl_kokkos_views.h"

namespace LAMMPS_NS {

template <class DeviceType> class FixNeighHistoryKokkos;

// STATS of the contact loop: no statistics, onsets only (every force call once a contacts
// compute exists), onsets and the sums of the contacts now (the steps the compute is due)
enum { STATS_NONE = 0, STATS_ONSETS = 1, STATS_SUMS = 2 };

// the two kernels of a force call: the search over all listed pairs (geometry only) marks
// the pairs in contact, the contact kernel computes forces and torques of the marked pairs
template <int HISTORY> struct TagPairSpherocylHookeSearch {};
template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int STATS, int EVFLAG>
struct TagPairSpherocylHookeCompute {};

// what one force call sums over the contacts: energy and virial (EV_FLOAT) and the contact
// statistics of SpherocylKernel::ContactStats but the onsets, which the kernel adds to its
// running total directly
struct SpherocylPairSums {
  EV_FLOAT ev;
  double contacts = 0.0, overlap = 0.0;
  KOKKOS_INLINE_FUNCTION void operator+=(const SpherocylPairSums &o)
  {
    ev += o.ev;
    contacts += o.contacts;
    overlap += o.overlap;
  }
};

// pair_style spherocyl/hooke on Kokkos, in two kernels. The search, a thread per listed pair
// (the list flattened once per neighbor build), tests every pair with the geometry of the CPU
// style's per-contact kernel (SpherocylKernel::spherocyl_touch) and marks the pairs in
// contact; the contact kernel, a thread per owned rod, then calls that per-contact kernel
// (spherocyl_contact) for the marked pairs of the rods that have any. In a gas a rod has
// about one listed pair and touches nothing in most steps: the search is the loop over all
// pairs, and it does not hold the registers of the force, damping and torques (on sm_90 62
// against 156 registers per thread: more threads in flight to hide the loads of rod j).
// Full lists (no atomics, each contact twice) and half lists (atomics on j, each contact
// once) for frictionless contacts; the contact history (fix neigh/history/kk: friction,
// contact statistics) needs a half list with newton off, as gran/hooke/history/kk does. The
// contact statistics stay on the device: onsets added to a device total in every force call,
// the contacts now and overlaps reduced into a device view only on the steps a contacts
// compute is due (Compute::matchstep), read by the compute only when it is invoked.
template <class DeviceType> class PairSpherocylHookeKokkos : public PairSpherocylHooke {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  using KK = SpherocylKK<DeviceType>;
  typedef SpherocylPairSums value_type;

  PairSpherocylHookeKokkos(class LAMMPS *);
  ~PairSpherocylHookeKokkos() override;
  void compute(int, int) override;
  void init_style() override;
  double init_one(int, int) override;
  SpherocylKernel::ContactStats contact_stats() override;
  double *contact_counts() override;
  void check_extents_kk();    // public: these two hold device lambdas (CUDA)
  void flatten_pairs(int inum);

  template <int HISTORY>
  KOKKOS_INLINE_FUNCTION void operator()(TagPairSpherocylHookeSearch<HISTORY>, const int) const;
  template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int STATS, int EVFLAG>
  KOKKOS_INLINE_FUNCTION void
  operator()(TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, STATS, EVFLAG>,
             const int, SpherocylPairSums &) const;
  template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int STATS, int EVFLAG>
  KOKKOS_INLINE_FUNCTION void
  operator()(TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, STATS, EVFLAG>,
             const int) const;

 protected:
  SpherocylContactViews<DeviceType> rods;    // x, v, omega, quat, shape; f, torque
  typename AT::t_int_1d_randomread type;

  typename AT::t_neighbors_2d d_neighbors;
  typename AT::t_int_1d_randomread d_ilist;
  typename AT::t_int_1d_randomread d_numneigh;
  typename AT::t_int_2d d_firsttouch;
  typename KK::t_history d_firstshear;

  // the search's marks, all zero between force calls (the contact kernel clears what it
  // reads): 1 for a listed pair in contact (shaped as the neighbor list) and the number of
  // such pairs of each rod
  Kokkos::View<unsigned char **, typename AT::t_neighbors_2d::array_layout, DeviceType> d_touch;
  Kokkos::View<int *, DeviceType> d_ntouch;

  // the listed pairs in one array, for the search's thread per pair (flatten_pairs): rod i,
  // the index jj in its list and the list's entry j; npairs < 0 until the first flattening
  Kokkos::View<int *, DeviceType> d_pair_start, d_pair_i, d_pair_jj, d_pair_j;
  int npairs = -1, pairs_inum = -1;
  const int *pairs_list = nullptr;    // the neighbor list's storage when flattened

  Kokkos::DualView<SpherocylKernel::ContactCoeffs **, Kokkos::LayoutRight, DeviceType> k_coeffs;
  typename Kokkos::DualView<SpherocylKernel::ContactCoeffs **, Kokkos::LayoutRight,
                            DeviceType>::t_dev d_coeffs;

  Kokkos::DualView<double *, Kokkos::LayoutRight, DeviceType> k_ext_type;
  typename Kokkos::DualView<double *, Kokkos::LayoutRight, DeviceType>::t_dev d_ext_type;

  // contact statistics on the device: the sums of the last force call that made them
  // (stats_step), the onsets since counting began (d_onsets_total), the contacts of each atom
  Kokkos::View<SpherocylPairSums, DeviceType> d_sums;
  Kokkos::View<double, DeviceType> d_onsets_total;
  Kokkos::DualView<double *, Kokkos::LayoutRight, DeviceType> k_count;
  typename Kokkos::DualView<double *, Kokkos::LayoutRight, DeviceType>::t_dev d_count;

  SpherocylKernel::ContactSettings settings_kk;
  int neighflag, newton_pair_kk, nlocal, nall;
  double special_lj_kk[4];
  FixNeighHistoryKokkos<DeviceType> *fix_historyKK;

  void search(int inum);
  template <int NEIGHFLAG> void launch_half(int inum, bool sums, int ev, SpherocylPairSums &psums);
  template <int NEIGHFLAG, int HISTORY, int STATS, int EVFLAG>
  void launch(int inum, SpherocylPairSums &sums);
  template <class Tag, int STATS, int EVFLAG> void launch_tagged(int inum, SpherocylPairSums &sums);
  template <int NEIGHFLAG, int NEWTON_PAIR>
  KOKKOS_INLINE_FUNCTION double pair_weight(int j) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
