/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/spherocyl/kk,FixWallSpherocylKokkos<LMPDeviceType>);
FixStyle(wall/spherocyl/kk/device,FixWallSpherocylKokkos<LMPDeviceType>);
FixStyle(wall/spherocyl/kk/host,FixWallSpherocylKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_WALL_SPHEROCYL_KOKKOS_H
#define LMP_FIX_WALL_SPHEROCYL_KOKKOS_H

#include "fix_wall_spherocyl.h"
#include "kokkos_base.h"
#include "spherocyl_kokkos_compat.h"
#include "spherocyl_kokkos_views.h"

namespace LAMMPS_NS {

template <int HISTORY> struct TagFixWallSpherocyl {};
struct TagFixWallSpherocylPackExchange {};
struct TagFixWallSpherocylUnpackExchange {};

// what one step sums over the contacts (FixWallSpherocyl::NSUM values)
struct SpherocylWallSums {
  double s[FixWallSpherocyl::NSUM] = {};
  KOKKOS_INLINE_FUNCTION void operator+=(const SpherocylWallSums &o)
  {
    for (int k = 0; k < FixWallSpherocyl::NSUM; k++) s[k] += o.s[k];
  }
};

// fix wall/spherocyl on Kokkos, for plane and z cylinder walls: one thread per owned rod calls
// the CPU fix's per-rod kernel (SpherocylKernel::fixed_wall_contacts). The tangential springs
// live in a DualView that moves with the atoms on the device (exchange, sort); the sums of the
// global output are reduced into a device view every step and read only when asked.
template <class DeviceType> class FixWallSpherocylKokkos : public FixWallSpherocyl, public KokkosBase {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  using KK = SpherocylKK<DeviceType>;
  typedef SpherocylWallSums value_type;

  FixWallSpherocylKokkos(class LAMMPS *, int, char **);
  ~FixWallSpherocylKokkos() override;
  void init() override;
  void post_force(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  void sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &Sorter) override;
  int pack_exchange_kokkos(const int &nsend, tdual_comm_buf &k_buf,
                           DAT::tdual_int_1d k_sendlist, DAT::tdual_int_1d k_copylist,
                           ExecutionSpace space) override;
  void unpack_exchange_kokkos(tdual_comm_buf &k_buf, DAT::tdual_int_1d &k_indices, int nrecv,
                              int nrecv1, int nextrarecv1, ExecutionSpace space) override;

  template <int HISTORY>
  KOKKOS_INLINE_FUNCTION void operator()(TagFixWallSpherocyl<HISTORY>, const int,
                                         SpherocylWallSums &) const;
  KOKKOS_INLINE_FUNCTION void operator()(TagFixWallSpherocylPackExchange, const int) const;
  KOKKOS_INLINE_FUNCTION void operator()(TagFixWallSpherocylUnpackExchange, const int) const;

 protected:
  void local_sums() override;

 private:
  using tdual_history = Kokkos::DualView<double **, Kokkos::LayoutRight, LMPDeviceType>;
  tdual_history k_history;
  spherocyl_view_t<DeviceType, tdual_history> d_history;

  SpherocylContactViews<DeviceType> rods;    // x, v, omega, quat, shape; f, torque
  typename AT::t_int_1d_randomread mask;

  SpherocylKernel::FixedWalls walls_kk;
  SpherocylKernel::ContactSettings settings_kk;
  SpherocylKernel::ContactCoeffs coeffs_kk;
  int groupbit_kk, cylinder_kk;
  Kokkos::View<SpherocylWallSums, DeviceType> d_sums;

  // exchange
  typename AT::t_int_1d d_sendlist, d_copylist, d_indices;
  Kokkos::View<double *, DeviceType, Kokkos::MemoryTraits<Kokkos::Unmanaged>> d_buf;
  int nrecv1_kk, nextrarecv1_kk;
};

}    // namespace LAMMPS_NS

#endif
#endif
