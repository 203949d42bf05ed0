/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Step order (LAMMPS Verlet): initial_integrate sees forces and torques of time t, the force
// call evaluates t + dt, final_integrate sees those of t + dt.
//  initial_integrate: v(t + dt/2) = v(t) + dt/2 f(t)/m; x(t + dt) = x(t) + dt v(t + dt/2);
//    one Fincham step with M(t) from omega(t - dt/2): w_b(t + dt/2), q(t + dt);
//    omega = R(q(t + dt)) w_b(t + dt/2), so that the dashpot of the force call sees the
//    half-step w, as it sees v(t + dt/2).
//  final_integrate: v(t + dt) = v(t + dt/2) + dt/2 f(t + dt)/m; w_b(t + dt) from Eqs. 10-12
//    with M(t + dt); omega = R(q(t + dt)) w_b(t + dt): computes and dumps see full steps.
//
// The leap-frog state is the half-step omega itself. A final_integrate that writes the
// full-step omega first saves it in the atom style (AtomVecSpherocyl::fincham_half), and the
// next initial_integrate puts it back; a final_integrate whose omega nobody sees (the kick
// alone) leaves it in omega. The two paths give the same bits.
// One rule decides whether the state holds (doc/fix_nve_fincham.rst): at the start of a run
// the state of an atom continues if omega and the quaternion are bit for bit what the
// integrator left (R(q) fincham_full == omega); otherwise, and for atoms without state (new
// atoms: fields are created zero), the leap-frog starts from omega at the first step,
// inverting Eqs. 10-12.
//
// The rotation runs over straight loops of flat arrays, so that the compiler vectorises the
// per-atom kernel (spherocyl_fincham.h) across atoms; the Kokkos fix calls the same kernel
// per thread. Where every atom of a type has the same mass, radius and length (the paper's
// gases, fix pour's rods), initial_integrate takes the rotor inertia from a per-type table
// instead of computing it per atom each step: the same bits, a quarter less time for the
// rotation loop, as the inertia's arithmetic and the reads of radius and length go.

#include "fix_nve_fincham.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "spherocyl_clones.h"
#include "spherocyl_fincham.h"
#include "spherocyl_guards.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"
#include "timer.h"
#include "update.h"

#include <array>
#include <limits>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SpherocylKernel;

static constexpr int HALF_DT = AtomVecSpherocyl::HALF_DT;

namespace {

// the per-atom arrays one integration pass reads and writes, as flat arrays (LAMMPS allocates
// each 2d per-atom array contiguously)
struct Arrays {
  double *x, *v, *quat, *omega, *half, *full;
  const double *f, *torque, *rmass, *radius, *length;
  const int *type;
};

// the flat arrays of atoms (nlocal > 0: they exist)
Arrays arrays_of(Atom *atom, AtomVecSpherocyl *avec)
{
  return {atom->x[0],  atom->v[0],      atom->quat[0],  atom->omega[0], avec->fincham_half[0],
          avec->fincham_full[0], atom->f[0], atom->torque[0], atom->rmass, atom->radius,
          avec->length, atom->type};
}

// velocity Verlet half kick (v += dtf f / m) of atoms i0 <= i < i1, and the drift x += dt v
// if DRIFT. The 3-vectors are used as they lie (x, y, z of one atom after another), with
// dtf / m spread over the three components of each atom: no transposition from and to
// atom-by-atom order, which would cost more than the arithmetic.
template <bool DRIFT>
SPHEROCYL_ALWAYS_INLINE inline void translate_range(double *__restrict x,
                                                    double *__restrict v,
                                                    const double *__restrict f,
                                                    const double *__restrict rmass, int i0,
                                                    int i1, double dt, double dtf)
{
  static constexpr int BLOCK = 64;
  alignas(64) double dm[BLOCK], dtfm[3 * BLOCK];
  for (int b0 = i0; b0 < i1; b0 += BLOCK) {
    const int n = (i1 - b0 < BLOCK) ? i1 - b0 : BLOCK;
    for (int j = 0; j < n; j++) dm[j] = dtf / rmass[b0 + j];
    for (int j = 0; j < n; j++) {
      dtfm[3 * j] = dm[j];
      dtfm[3 * j + 1] = dm[j];
      dtfm[3 * j + 2] = dm[j];
    }
    double *__restrict vb = v + 3 * b0;
    const double *__restrict fb = f + 3 * b0;
    for (int j = 0; j < 3 * n; j++) vb[j] += dtfm[j] * fb[j];
    if constexpr (DRIFT) {
      double *__restrict xb = x + 3 * b0;
      for (int j = 0; j < 3 * n; j++) xb[j] += dt * vb[j];
    }
  }
}

// initial_integrate of atoms i0 <= i < i1: velocity Verlet half kick and drift, one Fincham
// step from the half-step omega to the next. Straight loops over flat arrays (restrict pointers
// as arguments: GCC then vectorises the per-atom kernel across atoms). The torque times ftm2v
// (1 in SI units: the same bits). TYPED: the inertia is inertia_of[type] (equal to
// rotor_inertia of each atom of the type).
template <bool TYPED>
SPHEROCYL_ALWAYS_INLINE inline void
initial_body(double *__restrict x, double *__restrict v, double *__restrict quat,
             double *__restrict omega, const double *__restrict f,
             const double *__restrict torque, const double *__restrict rmass,
             const double *__restrict radius, const double *__restrict length,
             const int *__restrict type, const RotorInertia *__restrict inertia_of, int i0,
             int i1, double dt, double dtf, double ftm2v)
{
  translate_range<true>(x, v, f, rmass, i0, i1, dt, dtf);
  for (int i = i0; i < i1; i++) {
    double q[4] = {quat[4 * i], quat[4 * i + 1], quat[4 * i + 2], quat[4 * i + 3]};
    double om[3] = {omega[3 * i], omega[3 * i + 1], omega[3 * i + 2]};
    const double ts[3] = {torque[3 * i] * ftm2v, torque[3 * i + 1] * ftm2v,
                          torque[3 * i + 2] * ftm2v};
    const RotorInertia inertia =
        TYPED ? inertia_of[type[i]] : rotor_inertia(rmass[i], radius[i], length[i]);
    fincham_rotate(q, om, ts, inertia, dt);
    for (int k = 0; k < 4; k++) quat[4 * i + k] = q[k];
    for (int k = 0; k < 3; k++) omega[3 * i + k] = om[k];
  }
}

// one function per way of taking the inertia, so that GCC inlines the kernel into each (more
// instances in one function exceed its inlining limits, and the step is then 3x slower)
#define SPHEROCYL_INITIAL_RANGE(NAME, TYPED)                                                  \
  SPHEROCYL_CLONES void NAME(double *__restrict x, double *__restrict v,                     \
                             double *__restrict quat, double *__restrict omega,               \
                             const double *__restrict f, const double *__restrict torque,     \
                             const double *__restrict rmass, const double *__restrict radius, \
                             const double *__restrict length, const int *__restrict type,     \
                             const RotorInertia *__restrict inertia_of, int i0, int i1,       \
                             double dt, double dtf, double ftm2v)                             \
  {                                                                                           \
    initial_body<TYPED>(x, v, quat, omega, f, torque, rmass, radius, length, type,           \
                        inertia_of, i0, i1, dt, dtf, ftm2v);                                  \
  }
SPHEROCYL_INITIAL_RANGE(initial_range, false)
SPHEROCYL_INITIAL_RANGE(initial_range_typed, true)
#undef SPHEROCYL_INITIAL_RANGE

// final_integrate of atoms i0 <= i < i1: velocity half kick, the half-step omega saved in
// half, the full-step w and omega
SPHEROCYL_CLONES void final_range(double *__restrict v, double *__restrict omega,
                                  double *__restrict full, double *__restrict half,
                                  const double *__restrict quat, const double *__restrict f,
                                  const double *__restrict torque,
                                  const double *__restrict rmass,
                                  const double *__restrict radius,
                                  const double *__restrict length, int i0, int i1, double dt,
                                  double dtf, double ftm2v)
{
  translate_range<false>(nullptr, v, f, rmass, i0, i1, 0.0, dtf);
  for (int i = i0; i < i1; i++) {
    const double q[4] = {quat[4 * i], quat[4 * i + 1], quat[4 * i + 2], quat[4 * i + 3]};
    const double wh[3] = {omega[3 * i], omega[3 * i + 1], omega[3 * i + 2]};
    for (int k = 0; k < 3; k++) half[4 * i + k] = wh[k];
    const double ts[3] = {torque[3 * i] * ftm2v, torque[3 * i + 1] * ftm2v,
                          torque[3 * i + 2] * ftm2v};
    double wf[3], om[3];
    fincham_full_step(q, wh, ts, rotor_inertia(rmass[i], radius[i], length[i]), dt, wf, om);
    for (int k = 0; k < 3; k++) {
      full[3 * i + k] = wf[k];
      omega[3 * i + k] = om[k];
    }
  }
}

// final_integrate of atoms i0 <= i < i1 on a step whose full-step omega nobody sees: the
// velocity half kick alone
SPHEROCYL_CLONES void kick_range(double *__restrict v, const double *__restrict f,
                                 const double *__restrict rmass, int i0, int i1, double dtf)
{
  translate_range<false>(nullptr, v, f, rmass, i0, i1, 0.0, dtf);
}

// number of atoms i0 <= i < i1 whose leap-frog state is not of timestep dt
SPHEROCYL_CLONES int count_unstarted(const double *__restrict half, int i0, int i1, double dt)
{
  int n = 0;
  for (int i = i0; i < i1; i++) n += (half[4 * i + HALF_DT] != dt) ? 1 : 0;
  return n;
}

// calls fn(i0, i1) for each maximal run of consecutive atoms i < nlocal of the group
template <class Fn> void for_each_run(int nlocal, const int *mask, int groupbit, Fn fn)
{
  if (groupbit == 1) {    // group all
    fn(0, nlocal);
    return;
  }
  auto take = [&](int j) { return (mask[j] & groupbit) != 0; };
  int i = 0;
  while (i < nlocal) {
    while (i < nlocal && !take(i)) i++;
    const int i0 = i;
    while (i < nlocal && take(i)) i++;
    if (i > i0) fn(i0, i);
  }
}

}    // namespace

/* ---------------------------------------------------------------------- */

FixNVEFincham::FixNVEFincham(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), avec(nullptr), check_starts(true), omega_full(true), started_dt(0.0),
    shapes_change_any_step(false)
{
  if (narg != 3) error->all(FLERR, "Illegal fix nve/fincham command: it takes no arguments");
  check_atom_style();
  time_integrate = 1;
}

/* ---------------------------------------------------------------------- */

void FixNVEFincham::check_atom_style()
{
  avec = AtomVecSpherocyl::of(atom);
  if (!avec)
    error->all(FLERR, "Fix nve/fincham requires atom style spherocyl (atom style is {})",
               atom->atom_style);
}

int FixNVEFincham::setmask()
{
  int mask = 0;
  mask |= INITIAL_INTEGRATE;
  mask |= FINAL_INTEGRATE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixNVEFincham::init()
{
  check_atom_style();
  if (domain->dimension != 3) error->all(FLERR, "Fix nve/fincham requires a 3d simulation");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix nve/fincham does not support run_style respa");
  shapes_change_any_step = SpherocylGuards::size_changing_fix(lmp) != nullptr;

  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      if (!(atom->radius[i] > 0.0) || !(atom->rmass[i] > 0.0))
        error->one(FLERR, "Fix nve/fincham requires extended particles: atom {} has radius {} "
                   "and mass {}", atom->tag[i], atom->radius[i], atom->rmass[i]);
}

int FixNVEFincham::local_count() const
{
  return (igroup == atom->firstgroup) ? atom->nfirst : atom->nlocal;
}

/* ----------------------------------------------------------------------
   the continuation rule: the stored state holds if omega and the quaternion are bit for bit
   what final_integrate left; else the leap-frog starts from omega at the first step
------------------------------------------------------------------------- */

void FixNVEFincham::setup(int /*vflag*/)
{
  double **quat = atom->quat, **omega = atom->omega;
  double **half = avec->fincham_half, **full = avec->fincham_full;
  const int *mask = atom->mask;
  const int nlocal = local_count();
  check_starts = true;
  omega_full = true;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || half[i][HALF_DT] == 0.0) continue;
    double w[3];
    quat_rotate(quat[i], full[i], w);
    if (w[0] != omega[i][0] || w[1] != omega[i][1] || w[2] != omega[i][2])
      half[i][HALF_DT] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   (re)start the leap-frog of atoms whose state is not of this timestep: from the stored
   full-step w if there is one (a timestep change), else from omega. The staggered w(t - dt/2)
   is the one whose half kick with M(t) gives w(t): a second-order start. It goes into omega
   (in space), where the step reads it.
------------------------------------------------------------------------- */

void FixNVEFincham::start_leapfrog(int nlocal)
{
  double **quat = atom->quat, **omega = atom->omega, **torque = atom->torque;
  double **half = avec->fincham_half, **full = avec->fincham_full;
  const int *mask = atom->mask;
  const double dt = update->dt, ftm2v = force->ftm2v;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || half[i][HALF_DT] == dt) continue;
    double wf[3];
    const double ts[3] = {torque[i][0] * ftm2v, torque[i][1] * ftm2v, torque[i][2] * ftm2v};
    if (half[i][HALF_DT] > 0.0)
      for (int k = 0; k < 3; k++) wf[k] = full[i][k];
    else
      quat_rotate_inverse(quat[i], omega[i], wf);
    fincham_start_omega(quat[i], wf, ts,
                        rotor_inertia(atom->rmass[i], atom->radius[i], avec->length[i]), dt,
                        omega[i]);
    half[i][HALF_DT] = dt;
  }
}

/* ----------------------------------------------------------------------
   after a final_integrate that wrote the full-step omega (and after setup: the last step of
   a run is one), the half-step omega back from fincham_half, for atoms with a state
------------------------------------------------------------------------- */

void FixNVEFincham::restore_half_step(int nlocal)
{
  double **omega = atom->omega, **half = avec->fincham_half;
  const int *mask = atom->mask;
  const double dt = update->dt;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && half[i][HALF_DT] == dt)
      for (int k = 0; k < 3; k++) omega[i][k] = half[i][k];
}

/* ----------------------------------------------------------------------
   whether an atom can be without a started leap-frog at this step: after setup(), after a
   timestep change (fix dt/reset), and after a neighbor list build, the only time atoms
   arrive (fix pour, fix deposit and every other fix that creates atoms trigger one; atoms
   that migrate bring their state). On the other steps the look at every atom is skipped.
------------------------------------------------------------------------- */

bool FixNVEFincham::starts_possible() const
{
  return check_starts || neighbor->ago == 0 || update->dt != started_dt;
}

/* ----------------------------------------------------------------------
   the flags of this initial_integrate, taken on every proc at every step, also on one without
   atoms now: atoms that reach it later must find the flags of the step they arrive in
------------------------------------------------------------------------- */

FixNVEFincham::StepFlags FixNVEFincham::take_step_flags()
{
  const StepFlags flags{starts_possible(), omega_full};
  check_starts = false;
  omega_full = false;
  started_dt = update->dt;
  return flags;
}

/* ---------------------------------------------------------------------- */

void FixNVEFincham::initial_integrate(int /*vflag*/)
{
  const StepFlags flags = take_step_flags();
  const int nlocal = local_count();
  if (nlocal == 0) return;
  const Arrays a = arrays_of(atom, avec);
  const double dt = update->dt, dtf = 0.5 * dt * force->ftm2v, ftm2v = force->ftm2v;
  if (flags.restore) restore_half_step(nlocal);
  if (flags.check && count_unstarted(a.half, 0, nlocal, dt) > 0) start_leapfrog(nlocal);
  if (flags.check) update_type_inertia(nlocal);

  const RotorInertia *inertia_of = type_inertia.empty() ? nullptr : type_inertia.data();
  const auto range = inertia_of ? initial_range_typed : initial_range;
  for_each_run(nlocal, atom->mask, groupbit, [&](int i0, int i1) {
                 range(a.x, a.v, a.quat, a.omega, a.f, a.torque, a.rmass, a.radius, a.length,
                       a.type, inertia_of, i0, i1, dt, dtf, ftm2v);
               });
}

/* ----------------------------------------------------------------------
   the rotor inertia of each atom type (type_inertia), if on this proc all atoms of the
   group of each type have the same mass, radius and length (bit for bit: the table's entry is
   then what rotor_inertia gives each of them); else an empty table and the step computes it
   per atom. Shapes and masses change only where atoms arrive or are reshaped (a neighbor
   list build follows: fix pour, fix deposit, fix spherocyl/shape) or between runs, which is
   when this is called; with a fix adapt (init) they can change at any step, and the table
   stays empty from the first step of the run on.
------------------------------------------------------------------------- */

void FixNVEFincham::update_type_inertia(int nlocal)
{
  type_inertia.clear();
  if (shapes_change_any_step) return;
  const int *type = atom->type, *mask = atom->mask;
  const double *rmass = atom->rmass, *radius = atom->radius, *length = avec->length;
  std::vector<int> first(atom->ntypes + 1, -1);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int j = first[type[i]];
    if (j < 0)
      first[type[i]] = i;
    else if (rmass[i] != rmass[j] || radius[i] != radius[j] || length[i] != length[j])
      return;
  }
  // types without atoms now: NaN, so that an atom reaching the step with a stale table shows
  static constexpr double NONE = std::numeric_limits<double>::quiet_NaN();
  type_inertia.assign(atom->ntypes + 1, RotorInertia{NONE, NONE, NONE});
  for (int t = 1; t <= atom->ntypes; t++)
    if (first[t] >= 0)
      type_inertia[t] = rotor_inertia(rmass[first[t]], radius[first[t]], length[first[t]]);
}

/* ----------------------------------------------------------------------
   whether anything can read the full-step omega and w of this step: output, a fix at
   end_of_step, the next run (last step), a timeout ending the run. On the other steps the
   next initial_integrate steps on from the half-step omega that stays in place, so
   final_integrate does only the velocity kick: the trajectory is the same bit for bit. The
   rule of LAMMPS's VerletKokkos for fusing final and initial.
------------------------------------------------------------------------- */

bool FixNVEFincham::full_step_seen() const
{
  return modify->n_end_of_step > 0 || update->ntimestep == output->next ||
      update->ntimestep >= update->laststep || timer->has_timeout();
}

/* ----------------------------------------------------------------------
   atoms created during this step (fix pour, fix deposit) have no state yet: they get the
   velocity half kick, their omega stays as given and the leap-frog starts from it at the next
   step: their omega is kept across final_range
------------------------------------------------------------------------- */

void FixNVEFincham::final_integrate()
{
  const bool full = full_step_seen();
  if (full) omega_full = true;    // on every proc, as take_step_flags
  const int nlocal = local_count();
  if (nlocal == 0) return;

  const Arrays a = arrays_of(atom, avec);
  const double dt = update->dt, dtf = 0.5 * dt * force->ftm2v, ftm2v = force->ftm2v;
  if (!full) {
    for_each_run(nlocal, atom->mask, groupbit,
                 [&](int i0, int i1) { kick_range(a.v, a.f, a.rmass, i0, i1, dtf); });
    return;
  }
  std::vector<std::pair<int, std::array<double, 3>>> kept;
  if (count_unstarted(a.half, 0, nlocal, dt) > 0)
    for (int i = 0; i < nlocal; i++)
      if ((atom->mask[i] & groupbit) && a.half[4 * i + HALF_DT] != dt)
        kept.push_back({i, {atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]}});

  for_each_run(nlocal, atom->mask, groupbit, [&](int i0, int i1) {
                 final_range(a.v, a.omega, a.full, a.half, a.quat, a.f, a.torque, a.rmass,
                             a.radius, a.length, i0, i1, dt, dtf, ftm2v);
               });
  for (auto &[i, w] : kept)
    for (int k = 0; k < 3; k++) atom->omega[i][k] = w[k];
}
