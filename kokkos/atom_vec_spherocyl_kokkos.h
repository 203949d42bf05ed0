/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(spherocyl/kk,AtomVecSpherocylKokkos);
AtomStyle(spherocyl/kk/device,AtomVecSpherocylKokkos);
AtomStyle(spherocyl/kk/host,AtomVecSpherocylKokkos);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_SPHEROCYL_KOKKOS_H
#define LMP_ATOM_VEC_SPHEROCYL_KOKKOS_H

#include "atom_vec_kokkos.h"
#include "atom_vec_spherocyl.h"
#include "kokkos_type.h"
#include "spherocyl_kokkos_masks.h"

namespace LAMMPS_NS {

// atom_style spherocyl on Kokkos. AtomKokkos (4Feb2025) has no quaternion DualView and knows
// nothing of the rod length, so both DualViews live here (as the dipole and spin styles keep
// their 4-vectors in AtomKokkos): k_quat backs atom->quat, k_length backs
// AtomVecSpherocyl::length, both regrown with the other per-atom arrays. Every pack/unpack of
// forward comm (with and without ghost velocities), borders, exchange and sort moves them on
// the device, and sync()/modified() honour SPHEROCYL_QUAT_MASK / SPHEROCYL_LENGTH_MASK.
class AtomVecSpherocylKokkos : public AtomVecKokkos, public AtomVecSpherocyl {
 public:
  AtomVecSpherocylKokkos(class LAMMPS *);
  ~AtomVecSpherocylKokkos() override;

  void grow(int) override;
  void grow_pointers() override;
  void sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &Sorter) override;

  int pack_comm_self(const int &n, const DAT::tdual_int_1d &list, const int nfirst,
                     const int &pbc_flag, const int pbc[]) override;
  int pack_comm_self_fused(const int &n, const DAT::tdual_int_2d &list,
                           const DAT::tdual_int_1d &sendnum_scan,
                           const DAT::tdual_int_1d &firstrecv, const DAT::tdual_int_1d &pbc_flag,
                           const DAT::tdual_int_2d &pbc, const DAT::tdual_int_1d &g2l) override;
  int pack_comm_kokkos(const int &n, const DAT::tdual_int_1d &list,
                       const DAT::tdual_xfloat_2d &buf, const int &pbc_flag,
                       const int pbc[]) override;
  void unpack_comm_kokkos(const int &n, const int &nfirst,
                          const DAT::tdual_xfloat_2d &buf) override;
  int pack_comm_vel_kokkos(const int &n, const DAT::tdual_int_1d &list,
                           const DAT::tdual_xfloat_2d &buf, const int &pbc_flag,
                           const int pbc[]) override;
  void unpack_comm_vel_kokkos(const int &n, const int &nfirst,
                              const DAT::tdual_xfloat_2d &buf) override;
  int pack_border_kokkos(int n, DAT::tdual_int_1d k_sendlist, DAT::tdual_xfloat_2d buf,
                         int pbc_flag, int *pbc, ExecutionSpace space) override;
  void unpack_border_kokkos(const int &n, const int &nfirst, const DAT::tdual_xfloat_2d &buf,
                            ExecutionSpace space) override;
  int pack_border_vel_kokkos(int n, DAT::tdual_int_1d k_sendlist, DAT::tdual_xfloat_2d buf,
                             int pbc_flag, int *pbc, ExecutionSpace space) override;
  void unpack_border_vel_kokkos(const int &n, const int &nfirst,
                                const DAT::tdual_xfloat_2d &buf, ExecutionSpace space) override;
  int pack_exchange_kokkos(const int &nsend, DAT::tdual_xfloat_2d &buf,
                           DAT::tdual_int_1d k_sendlist, DAT::tdual_int_1d k_copylist,
                           ExecutionSpace space) override;
  int unpack_exchange_kokkos(DAT::tdual_xfloat_2d &k_buf, int nrecv, int nlocal, int dim,
                             X_FLOAT lo, X_FLOAT hi, ExecutionSpace space,
                             DAT::tdual_int_1d &k_indices) override;

  void sync(ExecutionSpace space, unsigned int mask) override;
  void modified(ExecutionSpace space, unsigned int mask) override;
  void sync_overlapping_device(ExecutionSpace space, unsigned int mask) override;

  // quaternion (w, i, j, k; body -> space) and cylinder length, on host and device
  DAT::tdual_float_1d_4 k_quat;
  DAT::tdual_float_1d k_length;

  // per-atom doubles moved by one exchange (see pack_exchange_kokkos)
  static constexpr int SIZE_EXCHANGE = 21;

 private:
  template <class DeviceType>
  int pack_comm_impl(int n, const DAT::tdual_int_1d &list, const DAT::tdual_xfloat_2d &buf,
                     int pbc_flag, const int *pbc, bool vel);
  template <class DeviceType>
  void unpack_comm_impl(int n, int nfirst, const DAT::tdual_xfloat_2d &buf, bool vel);
  template <class DeviceType>
  int pack_border_impl(int n, DAT::tdual_int_1d &list, DAT::tdual_xfloat_2d &buf, int pbc_flag,
                       const int *pbc, bool vel);
  template <class DeviceType>
  void unpack_border_impl(int n, int nfirst, const DAT::tdual_xfloat_2d &buf, bool vel);
};

}    // namespace LAMMPS_NS

#endif
#endif
