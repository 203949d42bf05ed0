/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(nve/fincham/kk,FixNVEFinchamKokkos<LMPDeviceType>);
FixStyle(nve/fincham/kk/device,FixNVEFinchamKokkos<LMPDeviceType>);
FixStyle(nve/fincham/kk/host,FixNVEFinchamKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_NVE_FINCHAM_KOKKOS_H
#define LMP_FIX_NVE_FINCHAM_KOKKOS_H

#include "fix_nve_fincham.h"
#include "kokkos_base.h"
#include "kokkos_type.h"

namespace LAMMPS_NS {

struct TagFinchamInitial {};
struct TagFinchamFinal {};

// fix nve/fincham on Kokkos: the same step (src/spherocyl_fincham.h kernels) in one kernel per
// half step. The staggered per-atom state of the CPU fix is a DualView here (k_state, backing
// FixNVEFincham::state on the host), moved on the device at exchange and sort. setup() runs the
// CPU fix's setup on the host, once per run (it decides whether the stored state still belongs
// to each atom); every step stays on the device.
template <class DeviceType> class FixNVEFinchamKokkos : public FixNVEFincham, public KokkosBase {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  FixNVEFinchamKokkos(class LAMMPS *, int, char **);
  ~FixNVEFinchamKokkos() override;

  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;

  void sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &Sorter) override;
  int pack_exchange_kokkos(const int &nsend, DAT::tdual_xfloat_2d &buf,
                           DAT::tdual_int_1d k_sendlist, DAT::tdual_int_1d k_copylist,
                           ExecutionSpace space) override;
  void unpack_exchange_kokkos(DAT::tdual_xfloat_2d &k_buf, DAT::tdual_int_1d &indices, int nrecv,
                              int nrecv1, int nextrarecv1, ExecutionSpace space) override;

  KOKKOS_INLINE_FUNCTION void operator()(TagFinchamInitial, const int &i) const;
  KOKKOS_INLINE_FUNCTION void operator()(TagFinchamFinal, const int &i) const;

  DAT::tdual_float_2d k_state;

 private:
  typename AT::t_x_array x;
  typename AT::t_v_array v, omega;
  typename AT::t_f_array_randomread f, torque;
  typename AT::t_float_1d_randomread rmass, radius, length;
  typename AT::t_int_1d_randomread mask;
  typename AT::t_mu_array quat;
  typename AT::t_float_2d d_state;
  double dt, dtf, ftm2v;

  void set_views();
};

}    // namespace LAMMPS_NS

#endif
#endif
