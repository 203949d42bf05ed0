/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

// The two KOKKOS package APIs the /kk styles build against, and the data masks of our fields.
//
// SPHEROCYL_KOKKOS_API (set by cmake/SpherocylPackage.cmake from LAMMPS's atom_vec_kokkos.h):
//  1: LAMMPS up to 2025 (4Feb2025, Kokkos 4.x): X_FLOAT/F_FLOAT views (t_x_array, t_f_array),
//     32-bit data masks, AtomVecKokkos with one virtual pack/unpack per comm kind per style.
//  2: LAMMPS 2026 (4Jul2026, Kokkos >= 5.1): KK_FLOAT views (t_kkfloat_1d_3_lr, t_kkacc_1d_3),
//     64-bit masks, a host-KK execution space, and an AtomVecKokkos that packs the standard
//     fields itself and calls *_bonus_kokkos hooks for the rest.
// SpherocylKK<DeviceType> names the views of the standard fields once for both, so that the
// styles are one code.

#ifndef LMP_SPHEROCYL_KOKKOS_COMPAT_H
#define LMP_SPHEROCYL_KOKKOS_COMPAT_H

#include "atom_masks.h"
#include "kokkos_type.h"

#include <cstdint>
#include <type_traits>
#include <utility>

#ifndef SPHEROCYL_KOKKOS_API
#error "SPHEROCYL_KOKKOS_API is set by cmake/SpherocylPackage.cmake"
#endif

namespace LAMMPS_NS {

#if SPHEROCYL_KOKKOS_API >= 2
using spherocyl_mask_t = uint64_t;
// comm buffers
using tdual_comm_buf = DAT::tdual_double_2d_lr;
// masks of our own fields: above the last one of atom_masks.h (DARRAY_MASK, 0x20000000000)
static constexpr spherocyl_mask_t SPHEROCYL_QUAT_MASK = 0x0001000000000000ULL;
static constexpr spherocyl_mask_t SPHEROCYL_SHAPE_MASK = 0x0002000000000000ULL;
static constexpr spherocyl_mask_t SPHEROCYL_FINCHAM_MASK = 0x0004000000000000ULL;
#else
using spherocyl_mask_t = unsigned int;
using tdual_comm_buf = DAT::tdual_xfloat_2d;
// bits unused by 4Feb2025's atom_masks.h (standard, granular and DPD-REACT sets)
static constexpr spherocyl_mask_t SPHEROCYL_QUAT_MASK = 0x08000000;
static constexpr spherocyl_mask_t SPHEROCYL_SHAPE_MASK = 0x10000000;
static constexpr spherocyl_mask_t SPHEROCYL_FINCHAM_MASK = 0x20000000;
#endif

// SPHEROCYL_SHAPE_MASK: rod length and density (with radius and rmass what ghosts need of the
// shape); SPHEROCYL_FINCHAM_MASK: the integrator state (fincham_half, fincham_full)
static constexpr spherocyl_mask_t SPHEROCYL_ALL_MASK =
    SPHEROCYL_QUAT_MASK | SPHEROCYL_SHAPE_MASK | SPHEROCYL_FINCHAM_MASK;

// views of the standard per-atom fields in DeviceType's memory
template <class DeviceType> struct SpherocylKK {
  using AT = ArrayTypes<DeviceType>;
#if SPHEROCYL_KOKKOS_API >= 2
  using t_x = typename AT::t_kkfloat_1d_3_lr;
  using t_x_const = typename AT::t_kkfloat_1d_3_lr_randomread;
  using t_v = typename AT::t_kkfloat_1d_3;
  using t_v_const = typename AT::t_kkfloat_1d_3_randomread;
  using t_f = typename AT::t_kkacc_1d_3;
  using t_f_const = typename AT::t_kkacc_1d_3_randomread;
  using t_float_1d = typename AT::t_kkfloat_1d;
  using t_float_1d_const = typename AT::t_kkfloat_1d_randomread;
  using t_history = typename AT::t_kkfloat_2d;    // fix neigh/history/kk values
  using t_buf = typename AT::t_double_2d_lr_um;
  using t_buf_const = typename AT::t_double_2d_lr_const_um;
#else
  using t_x = typename AT::t_x_array;
  using t_x_const = typename AT::t_x_array_randomread;
  using t_v = typename AT::t_v_array;
  using t_v_const = typename AT::t_v_array_randomread;
  using t_f = typename AT::t_f_array;
  using t_f_const = typename AT::t_f_array_randomread;
  using t_float_1d = typename AT::t_float_1d;
  using t_float_1d_const = typename AT::t_float_1d_randomread;
  using t_history = typename AT::t_float_2d;
  using t_buf = typename AT::t_xfloat_2d_um;
  using t_buf_const = typename AT::t_xfloat_2d_const_um;
#endif
};

// our own fields: plain double DualViews in both APIs; the host side of each is the LAMMPS
// per-atom array (atom->quat, AtomVecSpherocyl::length, ...)
using tdual_spherocyl_1d = Kokkos::DualView<double *, Kokkos::LayoutRight, LMPDeviceType>;
using tdual_spherocyl_3 = Kokkos::DualView<double *[3], Kokkos::LayoutRight, LMPDeviceType>;
using tdual_spherocyl_4 = Kokkos::DualView<double *[4], Kokkos::LayoutRight, LMPDeviceType>;

// the view of DualView type DV in DeviceType's memory
template <class DeviceType, class DV>
using spherocyl_view_t = std::decay_t<decltype(std::declval<DV &>().template view<DeviceType>())>;

// is a host space: Host (both APIs) or HostKK (API 2)
inline bool spherocyl_host_space(ExecutionSpace space)
{
  return space != Device;
}

}    // namespace LAMMPS_NS

#endif
