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
#include "spherocyl_kokkos_compat.h"
#include "spherocyl_kokkos_views.h"

namespace LAMMPS_NS {

// The step kernels come in three variants (FinchamVariant), each compiled for what it does:
// the kernel of the common step neither holds the start path nor reads the shape where
// there is one, so it needs fewer registers (ptxas, sm_90: 60 for the start variant, 44
// for one shape).
enum FinchamVariant {
  FINCHAM_START,        // atoms may need a (re)start (check or restore); one_shape decides
  FINCHAM_PER_ATOM,     // every atom continues; mass and inertia read per atom
  FINCHAM_ONE_SHAPE     // every atom continues; one mass and inertia for all
};
struct TagFinchamSetup {};
template <int VARIANT> struct TagFinchamInitial {};
struct TagFinchamFinal {};
template <int VARIANT> struct TagFinchamFused {};

// fix nve/fincham on Kokkos: the CPU fix's step (the spherocyl_fincham.h kernels) with the
// leap-frog state of atom_style spherocyl/kk on the device. Between output steps VerletKokkos
// fuses final_integrate and the next initial_integrate into one kernel (fused_integrate), as
// LAMMPS's fix nve/sphere/kk does: each per-atom array is read and written once per step.
// Where all atoms of the group have one mass and shape, that step takes them as constants
// and reads no mass, radius or length.
template <class DeviceType> class FixNVEFinchamKokkos : public FixNVEFincham {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  using KK = SpherocylKK<DeviceType>;

  FixNVEFinchamKokkos(class LAMMPS *, int, char **);

  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void fused_integrate(int) override;

  KOKKOS_INLINE_FUNCTION void operator()(TagFinchamSetup, const int &i) const;
  template <int VARIANT>
  KOKKOS_INLINE_FUNCTION void operator()(TagFinchamInitial<VARIANT>, const int &i) const;
  KOKKOS_INLINE_FUNCTION void operator()(TagFinchamFinal, const int &i) const;
  template <int VARIANT>
  KOKKOS_INLINE_FUNCTION void operator()(TagFinchamFused<VARIANT>, const int &i) const;

 private:
  template <class D, class H> friend void fetch_rod_views(AtomKokkos *, H &);
  typename KK::t_x x;
  typename KK::t_v v, omega;
  typename KK::t_f_const f, torque;
  typename KK::t_float_1d_const rmass, radius;
  typename AT::t_int_1d_randomread mask;
  spherocyl_view_t<DeviceType, tdual_spherocyl_4> quat, half;
  spherocyl_view_t<DeviceType, tdual_spherocyl_3> full;
  spherocyl_view_t<DeviceType, tdual_spherocyl_1d> length;
  double dt, dtf, ftm2v;
  bool all_atoms;    // group all: no mask read
  bool check;        // this step may have atoms without a state of this timestep
  bool restore;      // the half-step omega is in fincham_half (the last final was a full step)
  // one shape: all atoms of the group here have the mass and rotor inertia below
  bool one_shape;
  double shape_mass;
  SpherocylKernel::RotorInertia shape_inertia;

  template <class Tag> void launch(spherocyl_mask_t read, spherocyl_mask_t modify);
  template <template <int> class Tag> void launch_step();
  void step_flags();
  void find_one_shape();
  template <int VARIANT> KOKKOS_INLINE_FUNCTION double mass_of(int i) const;
  template <int VARIANT>
  KOKKOS_INLINE_FUNCTION SpherocylKernel::RotorInertia inertia_of(int i) const;
  template <int VARIANT> KOKKOS_INLINE_FUNCTION void translate_half(int i, int kicks) const;
  template <int VARIANT> KOKKOS_INLINE_FUNCTION void rotate(int i) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
