/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

// The step of src/fix_nve_fincham.cpp (see there), one thread per atom:
//  initial_integrate: v += dt/2 f/m; x += dt v; Fincham step with M(t) from the half-step
//    omega -> q(t + dt), omega = R(q) w_b(t + dt/2).
//  final_integrate: v += dt/2 f/m; the half-step omega saved in fincham_half; w_b(t + dt)
//    from Eqs. 10-12 with M(t + dt); omega = R w_b. The next initial_integrate takes the
//    half-step omega back.
//  fused_integrate (VerletKokkos, steps without output): final_integrate of this step and
//    initial_integrate of the next in one kernel; Eqs. 10-12 of the next step recompute the
//    full-step w of this one, so it is neither stored nor turned into omega, and the state
//    stays in omega: per atom, x, v, quat and omega are read and written once, f and torque
//    read once; the mask only for a group other than all.
// Mass and inertia are constants of the step where on this proc all atoms of the group have
// one mass, radius and length (find_one_shape, on the steps that look for atoms without a
// state): a step then reads none of the three (24 bytes per atom); else it reads them.
// Initial and fused steps launch one of three kernel variants (FinchamVariant, in the
// header): the start path is compiled only into the variant of the steps that look for atoms
// without a state, the constants only into the one-shape variant.
// The continuation rule, the start from omega and the steps that look for atoms without a
// state (FixNVEFincham::starts_possible) are those of the CPU fix.

#include "fix_nve_fincham_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "atom_vec_spherocyl_kokkos.h"
#include "error.h"
#include "force.h"
#include "spherocyl_fincham.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"
#include "update.h"

#include <cfloat>

using namespace LAMMPS_NS;
using namespace SpherocylKernel;

static constexpr int HALF_DT = AtomVecSpherocyl::HALF_DT;

// what the kernels read and write
static constexpr spherocyl_mask_t SHAPE_READ = MASK_MASK | RMASS_MASK | RADIUS_MASK |
    SPHEROCYL_SHAPE_MASK;
static constexpr spherocyl_mask_t STEP_READ = X_MASK | V_MASK | F_MASK | OMEGA_MASK |
    TORQUE_MASK | SPHEROCYL_QUAT_MASK | SPHEROCYL_FINCHAM_MASK | SHAPE_READ;
static constexpr spherocyl_mask_t STEP_MODIFY = X_MASK | V_MASK | OMEGA_MASK |
    SPHEROCYL_QUAT_MASK;
static constexpr spherocyl_mask_t START_MODIFY = STEP_MODIFY | SPHEROCYL_FINCHAM_MASK;
static constexpr spherocyl_mask_t FINAL_MODIFY = V_MASK | OMEGA_MASK | SPHEROCYL_FINCHAM_MASK;
static constexpr spherocyl_mask_t SETUP_READ = OMEGA_MASK | MASK_MASK | SPHEROCYL_QUAT_MASK |
    SPHEROCYL_FINCHAM_MASK;

/* ---------------------------------------------------------------------- */

template <class DeviceType>
FixNVEFinchamKokkos<DeviceType>::FixNVEFinchamKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixNVEFincham(lmp, narg, arg), all_atoms(false), check(true), restore(false), one_shape(false),
    shape_mass(0.0), shape_inertia{0.0, 0.0, 0.0}
{
  kokkosable = 1;
  fuse_integrate_flag = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = EMPTY_MASK;    // each method syncs what it reads
  datamask_modify = EMPTY_MASK;

  if (!dynamic_cast<AtomVecSpherocylKokkos *>(atom->avec))
    error->all(FLERR, "Fix nve/fincham/kk requires atom style spherocyl/kk (atom style is {})",
               atom->atom_style);
}

/* ----------------------------------------------------------------------
   sync what the kernel of Tag reads, take the views, run it over the local atoms, mark what
   it wrote
------------------------------------------------------------------------- */

template <class DeviceType>
template <class Tag>
void FixNVEFinchamKokkos<DeviceType>::launch(spherocyl_mask_t read, spherocyl_mask_t modify)
{
  atomKK->sync(execution_space, read);
  fetch_rod_views<DeviceType>(atomKK, *this);
  auto avecKK = dynamic_cast<AtomVecSpherocylKokkos *>(atom->avec);
  mask = atomKK->k_mask.template view<DeviceType>();
  half = avecKK->k_fincham_half.template view<DeviceType>();
  full = avecKK->k_fincham_full.template view<DeviceType>();
  dt = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  ftm2v = force->ftm2v;
  all_atoms = (groupbit == 1);

  copymode = 1;
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType, Tag>(0, local_count()), *this);
  copymode = 0;
  atomKK->modified(execution_space, modify);
}

// the kernel variant of this step: the start path only where atoms may need it, the shape as
// constants where there is one
template <class DeviceType>
template <template <int> class Tag>
void FixNVEFinchamKokkos<DeviceType>::launch_step()
{
  if (check || restore) launch<Tag<FINCHAM_START>>(STEP_READ, check ? START_MODIFY : STEP_MODIFY);
  else if (one_shape) launch<Tag<FINCHAM_ONE_SHAPE>>(STEP_READ, STEP_MODIFY);
  else launch<Tag<FINCHAM_PER_ATOM>>(STEP_READ, STEP_MODIFY);
}

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::setup(int)
{
  check_starts = true;
  omega_full = true;
  launch<TagFinchamSetup>(SETUP_READ, SPHEROCYL_FINCHAM_MASK);
}

// this step's flags (FixNVEFincham::take_step_flags) for the kernel
template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::step_flags()
{
  const StepFlags flags = take_step_flags();
  check = flags.check;
  restore = flags.restore;
}

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::initial_integrate(int)
{
  step_flags();
  if (check) find_one_shape();
  launch_step<TagFinchamInitial>();
}

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::final_integrate()
{
  omega_full = true;
  launch<TagFinchamFinal>(STEP_READ, FINAL_MODIFY);
}

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::fused_integrate(int)
{
  step_flags();
  if (check) find_one_shape();
  launch_step<TagFinchamFused>();
}

/* ----------------------------------------------------------------------
   one_shape: whether all atoms of the group on this proc have the same mass, radius and
   length (bit for bit: their smallest and largest values agree); then the step takes
   shape_mass and shape_inertia for each of them. The CPU fix keeps a table per type
   (FixNVEFincham::update_type_inertia); on a GPU one shape for all is what saves the reads,
   with no type to read. Never with a fix adapt, which may change them at any step.
------------------------------------------------------------------------- */

namespace {
// the smallest and largest mass, radius and length over the atoms of a group
template <class DeviceType> struct ShapeRange {
  struct value_type {
    double lo[3], hi[3];
  };
  typename SpherocylKK<DeviceType>::t_float_1d_const rmass, radius;
  spherocyl_view_t<DeviceType, tdual_spherocyl_1d> length;
  typename ArrayTypes<DeviceType>::t_int_1d_randomread mask;
  int groupbit;

  KOKKOS_INLINE_FUNCTION void init(value_type &r) const
  {
    for (int k = 0; k < 3; k++) {
      r.lo[k] = DBL_MAX;
      r.hi[k] = -DBL_MAX;
    }
  }
  KOKKOS_INLINE_FUNCTION void join(value_type &r, const value_type &o) const
  {
    for (int k = 0; k < 3; k++) {
      r.lo[k] = o.lo[k] < r.lo[k] ? o.lo[k] : r.lo[k];
      r.hi[k] = o.hi[k] > r.hi[k] ? o.hi[k] : r.hi[k];
    }
  }
  KOKKOS_INLINE_FUNCTION void operator()(const int i, value_type &r) const
  {
    if (!(mask(i) & groupbit)) return;
    const double s[3] = {rmass(i), radius(i), length(i)};
    for (int k = 0; k < 3; k++) {
      r.lo[k] = s[k] < r.lo[k] ? s[k] : r.lo[k];
      r.hi[k] = s[k] > r.hi[k] ? s[k] : r.hi[k];
    }
  }
};
}    // namespace

template <class DeviceType> void FixNVEFinchamKokkos<DeviceType>::find_one_shape()
{
  one_shape = false;
  if (shapes_change_any_step) return;
  const int n = local_count();
  if (n == 0) return;
  atomKK->sync(execution_space, SHAPE_READ);
  auto avecKK = dynamic_cast<AtomVecSpherocylKokkos *>(atom->avec);
  ShapeRange<DeviceType> range;
  range.rmass = atomKK->k_rmass.template view<DeviceType>();
  range.radius = atomKK->k_radius.template view<DeviceType>();
  range.length = avecKK->k_length.template view<DeviceType>();
  range.mask = atomKK->k_mask.template view<DeviceType>();
  range.groupbit = groupbit;
  typename ShapeRange<DeviceType>::value_type r;
  Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType>(0, n), range, r);
  if (r.lo[0] != r.hi[0] || r.lo[1] != r.hi[1] || r.lo[2] != r.hi[2]) return;
  one_shape = true;
  shape_mass = r.lo[0];
  shape_inertia = rotor_inertia(r.lo[0], r.lo[1], r.lo[2]);
}

template <class DeviceType>
template <int VARIANT>
KOKKOS_INLINE_FUNCTION double FixNVEFinchamKokkos<DeviceType>::mass_of(int i) const
{
  if (VARIANT == FINCHAM_ONE_SHAPE) return shape_mass;
  if (VARIANT == FINCHAM_PER_ATOM) return rmass(i);
  return one_shape ? shape_mass : rmass(i);
}

template <class DeviceType>
template <int VARIANT>
KOKKOS_INLINE_FUNCTION RotorInertia FixNVEFinchamKokkos<DeviceType>::inertia_of(int i) const
{
  if (VARIANT == FINCHAM_ONE_SHAPE) return shape_inertia;
  if (VARIANT == FINCHAM_START && one_shape) return shape_inertia;
  return rotor_inertia(rmass(i), radius(i), length(i));
}

/* ----------------------------------------------------------------------
   per-atom parts
------------------------------------------------------------------------- */

// the continuation rule: omega and the quaternion as the integrator left them
template <class DeviceType>
KOKKOS_INLINE_FUNCTION void FixNVEFinchamKokkos<DeviceType>::operator()(TagFinchamSetup,
                                                                      const int &i) const
{
  if (!(mask(i) & groupbit) || half(i, HALF_DT) == 0.0) return;
  const double q[4] = {quat(i, 0), quat(i, 1), quat(i, 2), quat(i, 3)};
  const double wf[3] = {full(i, 0), full(i, 1), full(i, 2)};
  double w[3];
  quat_rotate(q, wf, w);
  if (w[0] != omega(i, 0) || w[1] != omega(i, 1) || w[2] != omega(i, 2)) half(i, HALF_DT) = 0.0;
}

// kicks (1, or 2 for final + initial of the fused step) velocity half kicks, added one after
// the other as the separate calls add them; f, m read and v written once
template <class DeviceType>
template <int VARIANT>
KOKKOS_INLINE_FUNCTION void FixNVEFinchamKokkos<DeviceType>::translate_half(int i,
                                                                           int kicks) const
{
  const double dtfm = dtf / mass_of<VARIANT>(i);
  for (int k = 0; k < 3; k++) {
    const double a = dtfm * f(i, k);
    double vk = v(i, k) + a;
    if (kicks == 2) vk += a;
    v(i, k) = vk;
  }
}

// drift, the half-step omega (in the start variant: back from fincham_half after a full step,
// or (re)started if needed, as the CPU fix's start_leapfrog), one Fincham step
template <class DeviceType>
template <int VARIANT>
KOKKOS_INLINE_FUNCTION void FixNVEFinchamKokkos<DeviceType>::rotate(int i) const
{
  for (int k = 0; k < 3; k++) x(i, k) += dt * v(i, k);

  double q[4] = {quat(i, 0), quat(i, 1), quat(i, 2), quat(i, 3)};
  const double ts[3] = {torque(i, 0) * ftm2v, torque(i, 1) * ftm2v, torque(i, 2) * ftm2v};
  const RotorInertia I = inertia_of<VARIANT>(i);
  const double state_dt = VARIANT == FINCHAM_START ? half(i, HALF_DT) : dt;
  double om[3];
  if (VARIANT == FINCHAM_START && state_dt != dt) {
    // no state of this timestep: start from the stored full-step w or from omega
    double wf[3];
    if (state_dt > 0.0) {
      for (int k = 0; k < 3; k++) wf[k] = full(i, k);
    } else {
      for (int k = 0; k < 3; k++) om[k] = omega(i, k);
      quat_rotate_inverse(q, om, wf);
    }
    fincham_start_omega(q, wf, ts, I, dt, om);
    half(i, HALF_DT) = dt;
  } else {
    const bool from_half = VARIANT == FINCHAM_START && restore;
    for (int k = 0; k < 3; k++) om[k] = from_half ? half(i, k) : omega(i, k);
  }

  fincham_rotate(q, om, ts, I, dt);
  for (int k = 0; k < 4; k++) quat(i, k) = q[k];
  for (int k = 0; k < 3; k++) omega(i, k) = om[k];
}

template <class DeviceType>
template <int VARIANT>
KOKKOS_INLINE_FUNCTION void
FixNVEFinchamKokkos<DeviceType>::operator()(TagFinchamInitial<VARIANT>, const int &i) const
{
  if (!all_atoms && !(mask(i) & groupbit)) return;
  translate_half<VARIANT>(i, 1);
  rotate<VARIANT>(i);
}

// atoms created during this step have no state: velocity half kick only, omega as given.
// Mass and inertia per atom: atoms may have arrived at a neighbor list build of this step,
// after find_one_shape.
template <class DeviceType>
KOKKOS_INLINE_FUNCTION void FixNVEFinchamKokkos<DeviceType>::operator()(TagFinchamFinal,
                                                                      const int &i) const
{
  if (!all_atoms && !(mask(i) & groupbit)) return;
  translate_half<FINCHAM_PER_ATOM>(i, 1);
  if (half(i, HALF_DT) != dt) return;
  const double q[4] = {quat(i, 0), quat(i, 1), quat(i, 2), quat(i, 3)};
  const double wh[3] = {omega(i, 0), omega(i, 1), omega(i, 2)};
  for (int k = 0; k < 3; k++) half(i, k) = wh[k];
  const double ts[3] = {torque(i, 0) * ftm2v, torque(i, 1) * ftm2v, torque(i, 2) * ftm2v};
  double wf[3], om[3];
  fincham_full_step(q, wh, ts, inertia_of<FINCHAM_PER_ATOM>(i), dt, wf, om);
  for (int k = 0; k < 3; k++) {
    full(i, k) = wf[k];
    omega(i, k) = om[k];
  }
}

// final of this step, initial of the next; an atom created during this step starts from its
// omega with this torque, as the separate calls do
template <class DeviceType>
template <int VARIANT>
KOKKOS_INLINE_FUNCTION void
FixNVEFinchamKokkos<DeviceType>::operator()(TagFinchamFused<VARIANT>, const int &i) const
{
  if (!all_atoms && !(mask(i) & groupbit)) return;
  translate_half<VARIANT>(i, 2);
  rotate<VARIANT>(i);
}

namespace LAMMPS_NS {
template class FixNVEFinchamKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixNVEFinchamKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
