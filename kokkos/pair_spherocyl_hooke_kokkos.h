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

namespace LAMMPS_NS {

template <class DeviceType> class FixNeighHistoryKokkos;

template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int EVFLAG>
struct TagPairSpherocylHookeCompute {};
struct TagPairSpherocylHookeAxes {};

// per type pair, on the device
struct SpherocylHookeParams {
  double kn, gfac, kt, gammat, mu;
};

// pair_style spherocyl/hooke on Kokkos: one thread per owned rod loops over its neighbours and
// calls the same SpherocylKernel::contact_geometry / hooke_force as the CPU style. Full lists
// (no atomics, each contact twice) and half lists (atomics on j, each contact once) are both
// supported for the frictionless case; the tangential history (fix neigh/history/kk) needs a
// half list with newton off, as gran/hooke/history/kk does.
template <class DeviceType> class PairSpherocylHookeKokkos : public PairSpherocylHooke {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  using KK = SpherocylKK<DeviceType>;
  typedef EV_FLOAT value_type;

  PairSpherocylHookeKokkos(class LAMMPS *);
  ~PairSpherocylHookeKokkos() override;
  void compute(int, int) override;
  void init_style() override;
  double init_one(int, int) override;

  template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int EVFLAG>
  KOKKOS_INLINE_FUNCTION void
  operator()(TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, EVFLAG>, const int,
             EV_FLOAT &) const;
  template <int NEIGHFLAG, int NEWTON_PAIR, int HISTORY, int EVFLAG>
  KOKKOS_INLINE_FUNCTION void
  operator()(TagPairSpherocylHookeCompute<NEIGHFLAG, NEWTON_PAIR, HISTORY, EVFLAG>,
             const int) const;
  KOKKOS_INLINE_FUNCTION void operator()(TagPairSpherocylHookeAxes, const int) const;

 protected:
  typename KK::t_x_const x;
  typename KK::t_v_const v, omega;
  typename KK::t_f f, torque;
  typename AT::t_int_1d_randomread type;
  typename KK::t_float_1d_const rmass, radius;
  spherocyl_view_t<DeviceType, tdual_spherocyl_1d> length;
  spherocyl_view_t<DeviceType, tdual_spherocyl_4> quat;
  Kokkos::View<double *[3], Kokkos::LayoutRight, DeviceType> d_axis;    // rod axes, owned + ghost

  typename AT::t_neighbors_2d d_neighbors;
  typename AT::t_int_1d_randomread d_ilist;
  typename AT::t_int_1d_randomread d_numneigh;
  typename AT::t_int_2d d_firsttouch;
  typename KK::t_history d_firstshear;

  Kokkos::DualView<SpherocylHookeParams **, Kokkos::LayoutRight, DeviceType> k_params;
  typename Kokkos::DualView<SpherocylHookeParams **, Kokkos::LayoutRight,
                            DeviceType>::t_dev d_params;

  int neighflag, newton_pair_kk, nlocal, nall, update_history_kk, damping_effective;
  int limit_damping_kk;
  double dt_kk, special_lj_kk[4];
  FixNeighHistoryKokkos<DeviceType> *fix_historyKK;

  template <int NEIGHFLAG, int HISTORY, int EVFLAG> void launch(int inum, EV_FLOAT &ev);
  template <int NEIGHFLAG, int NEWTON_PAIR>
  KOKKOS_INLINE_FUNCTION void tally(EV_FLOAT &ev, int j, double energy, const double fo[3],
                                    const double del[3]) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
