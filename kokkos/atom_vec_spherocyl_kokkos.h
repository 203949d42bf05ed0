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
#include "spherocyl_kokkos_compat.h"

namespace LAMMPS_NS {

// atom_style spherocyl on Kokkos. AtomKokkos has no quaternion DualView and knows nothing of
// the rod length, density or the integrator state, so their DualViews live here (k_quat backs
// atom->quat, k_length/k_density AtomVecSpherocyl::length/rho, k_fincham_half/full the state).
// Forward comm moves the quaternion (with ghost velocities also v, omega), borders the shape
// and orientation, exchange and sort everything, all on the device. The packing of our fields
// is one set of functors for both KOKKOS APIs (spherocyl_kokkos_compat.h): API 2 packs the
// standard fields itself and calls our *_bonus_kokkos hooks; with API 1 our own pack methods
// pack the standard fields and then call the same functors.
class AtomVecSpherocylKokkos : public AtomVecKokkos, public AtomVecSpherocyl {
 public:
  AtomVecSpherocylKokkos(class LAMMPS *);
  ~AtomVecSpherocylKokkos() override;

  void init() override;
  void grow(int) override;
  void grow_pointers() override;
  void sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &Sorter) override;
  void sync(ExecutionSpace space, spherocyl_mask_t mask) override;
  void modified(ExecutionSpace space, spherocyl_mask_t mask) override;

  // LAMMPS's classic forward comm (comm no, and what KOKKOS switches to for several ranks
  // without GPU-aware MPI) syncs only x and v around the host packing: these bring the
  // quaternion (and omega) to the host before packing and mark the ghosts' values after
  int pack_comm(int, int *, double *, int, int *) override;
  int pack_comm_vel(int, int *, double *, int, int *) override;
  void unpack_comm(int, int, double *) override;
  void unpack_comm_vel(int, int, double *) override;

#if SPHEROCYL_KOKKOS_API >= 2
  void sync_pinned(ExecutionSpace space, uint64_t mask, int async_flag = 0) override;
  void set_size_exchange() override;

  void pack_comm_bonus_kokkos(const int &n, const DAT::tdual_int_1d &list,
                              const DAT::tdual_double_2d_lr &buf, int vel_flag = 0) override;
  void unpack_comm_bonus_kokkos(const int &n, const int &nfirst,
                                const DAT::tdual_double_2d_lr &buf, int vel_flag = 0) override;
  void pack_comm_self_bonus_kokkos(const int &n, const DAT::tdual_int_1d &list,
                                   const int nfirst) override;
  void pack_comm_self_fused_bonus_kokkos(const int &n, const DAT::tdual_int_2d_lr &list,
                                         const DAT::tdual_int_1d &sendnum_scan,
                                         const DAT::tdual_int_1d &firstrecv,
                                         const DAT::tdual_int_1d &g2l) override;
  void pack_border_bonus_kokkos(int n, DAT::tdual_int_1d k_sendlist,
                                DAT::tdual_double_2d_lr &buf, ExecutionSpace space,
                                int vel_flag = 0) override;
  void unpack_border_bonus_kokkos(const int &n, const int &nfirst,
                                  const DAT::tdual_double_2d_lr &buf, ExecutionSpace space,
                                  int vel_flag = 0) override;
  void pack_exchange_bonus_kokkos(const int &nsend, DAT::tdual_double_2d_lr &buf,
                                  DAT::tdual_int_1d k_sendlist, DAT::tdual_int_1d k_copylist,
                                  DAT::tdual_int_1d k_copylist_bonus,
                                  ExecutionSpace space) override;
  void unpack_exchange_bonus_kokkos(DAT::tdual_double_2d_lr &k_buf, int nrecv,
                                    ExecutionSpace space, DAT::tdual_int_1d &k_indices) override;
#else
  void sync_overlapping_device(ExecutionSpace space, unsigned int mask) override;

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
#endif

  // quaternion (w, i, j, k; body -> space), cylinder length, density and the leap-frog state,
  // on host and device
  tdual_spherocyl_4 k_quat, k_fincham_half;
  tdual_spherocyl_3 k_fincham_full;
  tdual_spherocyl_1d k_length, k_density;

  // columns of our fields in the comm buffers, after the standard ones
  enum Extra { EXTRA_COMM = 4, EXTRA_BORDER = 5, EXTRA_EXCHANGE = 13 };

 // the kernels of the methods above (public: CUDA allows device lambdas only in public
 // member functions)
  template <class DeviceType> void pack_extra(int n, const DAT::tdual_int_1d &list,
                                              const tdual_comm_buf &buf, int ncol, int offset,
                                              int what);
  template <class DeviceType> void unpack_extra(int n, int first, const tdual_comm_buf &buf,
                                                int ncol, int offset, int what);
  template <class DeviceType> void copy_extra_self(int n, const DAT::tdual_int_1d &list,
                                                   int first);
  template <class DeviceType>
  void pack_exchange_extra(int nsend, const tdual_comm_buf &buf, int ncol, int offset,
                           const DAT::tdual_int_1d &sendlist, const DAT::tdual_int_1d &copylist);
  template <class DeviceType>
  void unpack_exchange_extra(int nrecv, const tdual_comm_buf &buf, int ncol, int offset,
                             const DAT::tdual_int_1d &indices);
#if SPHEROCYL_KOKKOS_API >= 2
  template <class D>
  void copy_extra_self_fused(int n, const DAT::tdual_int_2d_lr &list,
                             const DAT::tdual_int_1d &sendnum_scan,
                             const DAT::tdual_int_1d &firstrecv, const DAT::tdual_int_1d &g2l);
#endif
  int comm_offset(bool vel) const;
  int border_offset(bool vel) const;
  ExecutionSpace comm_space() const;

#if SPHEROCYL_KOKKOS_API < 2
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
  int size_exchange_standard() const;
  template <class D>
  void comm_self_on(int n, const DAT::tdual_int_1d &list, int nfirst, int pbc_flag,
                    const int *pbc);
  template <class D>
  void comm_self_fused_on(int n, const DAT::tdual_int_2d &list,
                          const DAT::tdual_int_1d &sendnum_scan,
                          const DAT::tdual_int_1d &firstrecv, const DAT::tdual_int_1d &pbc_flag,
                          const DAT::tdual_int_2d &pbc, const DAT::tdual_int_1d &g2l);
  template <class D>
  void exchange_pack_on(int nsend, DAT::tdual_xfloat_2d &k_buf,
                        const DAT::tdual_int_1d &k_sendlist, const DAT::tdual_int_1d &k_copylist);
  template <class D>
  void exchange_unpack_on(int nrows, DAT::tdual_xfloat_2d &k_buf, int dim, double lo, double hi,
                          DAT::tdual_int_1d &k_indices);
#endif
};

}    // namespace LAMMPS_NS

#endif
#endif
