/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

// Views of the per-atom fields that the /kk styles read: what the rotation of a
// spherocylinder needs (computes), and what a contact kernel reads and writes (pair, wall).

#ifndef LMP_SPHEROCYL_KOKKOS_VIEWS_H
#define LMP_SPHEROCYL_KOKKOS_VIEWS_H

#include "atom_kokkos.h"
#include "atom_vec_spherocyl_kokkos.h"
#include "error.h"
#include "spherocyl_contact_model.h"
#include "spherocyl_kokkos_compat.h"

namespace LAMMPS_NS {

static constexpr spherocyl_mask_t SPHEROCYL_ROTATION_READ = MASK_MASK | V_MASK | OMEGA_MASK |
    RMASS_MASK | RADIUS_MASK | SPHEROCYL_SHAPE_MASK | SPHEROCYL_QUAT_MASK;

template <class DeviceType> struct SpherocylRotationViews {
  using AT = ArrayTypes<DeviceType>;
  using KK = SpherocylKK<DeviceType>;
  typename AT::t_int_1d_randomread mask;
  typename KK::t_v_const v, omega;
  typename KK::t_float_1d_const rmass, radius;
  spherocyl_view_t<DeviceType, tdual_spherocyl_1d> length;
  spherocyl_view_t<DeviceType, tdual_spherocyl_4> quat;

  // syncs the fields to DeviceType's memory space first
  SpherocylRotationViews(AtomKokkos *a, Error *error, const char *style)
  {
    auto avec = dynamic_cast<AtomVecSpherocylKokkos *>(a->avec);
    if (!avec)
      error->all(FLERR, "{} requires atom style spherocyl/kk (atom style is {})", style,
                 a->atom_style);
    a->sync(ExecutionSpaceFromDevice<DeviceType>::space, SPHEROCYL_ROTATION_READ);
    mask = a->k_mask.template view<DeviceType>();
    v = a->k_v.template view<DeviceType>();
    omega = a->k_omega.template view<DeviceType>();
    rmass = a->k_rmass.template view<DeviceType>();
    radius = a->k_radius.template view<DeviceType>();
    length = avec->k_length.template view<DeviceType>();
    quat = avec->k_quat.template view<DeviceType>();
  }

  KOKKOS_INLINE_FUNCTION void quat_of(int i, double q[4]) const
  {
    for (int k = 0; k < 4; k++) q[k] = quat(i, k);
  }
  KOKKOS_INLINE_FUNCTION void omega_of(int i, double w[3]) const
  {
    for (int k = 0; k < 3; k++) w[k] = omega(i, k);
  }
};

// x, v, omega, f, torque, rmass, radius, length and quat of DeviceType's memory space into
// the members of those names of h (const or not, as h declares them); the caller syncs
template <class DeviceType, class H> void fetch_rod_views(AtomKokkos *a, H &h)
{
  auto avec = dynamic_cast<AtomVecSpherocylKokkos *>(a->avec);
  h.x = a->k_x.template view<DeviceType>();
  h.v = a->k_v.template view<DeviceType>();
  h.omega = a->k_omega.template view<DeviceType>();
  h.f = a->k_f.template view<DeviceType>();
  h.torque = a->k_torque.template view<DeviceType>();
  h.rmass = a->k_rmass.template view<DeviceType>();
  h.radius = a->k_radius.template view<DeviceType>();
  h.length = avec->k_length.template view<DeviceType>();
  h.quat = avec->k_quat.template view<DeviceType>();
}

// The fields of a contact kernel. rod(j) reads rod j on demand in the interface of
// SpherocylKernel::spherocyl_contact (the axis from the quaternion, only where asked);
// load_rod(rod(i)) loads the rod of the outer loop once.
template <class DeviceType> struct SpherocylContactViews {
  using KK = SpherocylKK<DeviceType>;
  typename KK::t_x_const x;
  typename KK::t_v_const v, omega;
  typename KK::t_f f, torque;
  typename KK::t_float_1d_const rmass, radius;
  spherocyl_view_t<DeviceType, tdual_spherocyl_1d> length;
  spherocyl_view_t<DeviceType, tdual_spherocyl_4> quat;

  // the views of DeviceType's memory space (the caller syncs)
  void fetch(AtomKokkos *a) { fetch_rod_views<DeviceType>(a, *this); }

  struct Rod {
    const SpherocylContactViews *p;
    int j;
    KOKKOS_INLINE_FUNCTION double x(int k) const { return p->x(j, k); }
    KOKKOS_INLINE_FUNCTION double half_length() const { return 0.5 * p->length(j); }
    KOKKOS_INLINE_FUNCTION double radius() const { return p->radius(j); }
    KOKKOS_INLINE_FUNCTION void axis(double a[3]) const
    {
      const double q[4] = {p->quat(j, 0), p->quat(j, 1), p->quat(j, 2), p->quat(j, 3)};
      SpherocylKernel::quat_to_axis(q, a);
    }
    KOKKOS_INLINE_FUNCTION double v(int k) const { return p->v(j, k); }
    KOKKOS_INLINE_FUNCTION double omega(int k) const { return p->omega(j, k); }
    KOKKOS_INLINE_FUNCTION double mass() const { return p->rmass(j); }
  };
  KOKKOS_INLINE_FUNCTION Rod rod(int j) const { return {this, j}; }
};

}    // namespace LAMMPS_NS

#endif
