/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Step order (LAMMPS Verlet): initial_integrate sees forces and torques of time t, the force
// call evaluates t + dt, final_integrate sees those of t + dt.
//  initial_integrate: v(t + dt/2) = v(t) + dt/2 f(t)/m; x(t + dt) = x(t) + dt v(t + dt/2);
//    one Fincham step with M(t): w_b(t + dt/2), q(t + dt); atom->omega = R(q(t + dt)) w_b(t + dt/2)
//    so that the dashpot of the force call sees the half-step w, as it sees v(t + dt/2).
//  final_integrate: v(t + dt) = v(t + dt/2) + dt/2 f(t + dt)/m; w_b(t + dt) from Eqs. 10-12
//    with M(t + dt); atom->omega = R(q(t + dt)) w_b(t + dt): computes and dumps see full steps.
// The full-step w_b(t + dt) is exactly the w(t) that Eqs. 10-12 give at the next step.

#include "fix_nve_fincham.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "spherocyl_fincham.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SpherocylKernel;

// atom->omega is taken as changed by the user (set, velocity, ...) when it differs from the
// fix's own full-step value by more than this (relative); the fix then restarts from it
static constexpr double OMEGA_MATCH_TOL = 1.0e-13;

/* ---------------------------------------------------------------------- */

FixNVEFincham::FixNVEFincham(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), avec(nullptr), state(nullptr), nmax_state(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix nve/fincham command: it takes no arguments");

  avec = AtomVecSpherocyl::of(atom);
  if (!avec)
    error->all(FLERR, "Fix nve/fincham requires atom style spherocyl (atom style is {})",
               atom->atom_style);

  time_integrate = 1;
  dynamic_group_allow = 1;
  create_attribute = 1;
  restart_peratom = 1;
  maxexchange = NSTATE;

  peratom_flag = 1;
  size_peratom_cols = 6;
  peratom_freq = 1;

  FixNVEFincham::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

/* ---------------------------------------------------------------------- */

FixNVEFincham::~FixNVEFincham()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
}

/* ---------------------------------------------------------------------- */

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
  avec = AtomVecSpherocyl::of(atom);
  if (!avec)
    error->all(FLERR, "Fix nve/fincham requires atom style spherocyl (atom style is {})",
               atom->atom_style);
  if (domain->dimension != 3) error->all(FLERR, "Fix nve/fincham requires a 3d simulation");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix nve/fincham does not support run_style respa");

  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      if (!(atom->radius[i] > 0.0) || !(atom->rmass[i] > 0.0))
        error->one(FLERR, "Fix nve/fincham requires extended particles: atom {} has radius {} "
                   "and mass {}", atom->tag[i], atom->radius[i], atom->rmass[i]);
}

/* ---------------------------------------------------------------------- */

void FixNVEFincham::principal_moments(int i, double *inertia) const
{
  principal_inertia(atom->rmass[i], atom->radius[i], avec->length[i], inertia);
}

// torque in the body frame, in units where I dw/dt = M
void FixNVEFincham::body_torque(int i, const double R[3][3], double *tb) const
{
  space_to_body(R, atom->torque[i], tb);
  for (int k = 0; k < 3; k++) tb[k] *= force->ftm2v;
}

// is atom->omega still the full-step value this fix wrote (and for this orientation)?
bool FixNVEFincham::state_matches_atom(int i, const double R[3][3]) const
{
  const double *s = state[i];
  if (std::isnan(s[DTSTATE])) return false;    // no state yet for this atom
  double w[3];
  body_to_space(R, &s[WFULL], w);
  const double *om = atom->omega[i];
  double diff = 0.0, norm = 0.0;
  for (int k = 0; k < 3; k++) {
    diff += (w[k] - om[k]) * (w[k] - om[k]);
    norm += om[k] * om[k];
  }
  return diff <= OMEGA_MATCH_TOL * OMEGA_MATCH_TOL * norm;
}

/* ----------------------------------------------------------------------
   (re)start the leap-frog of atom i at the current time with the current dt from the stored
   full-step w (taken from atom->omega if the atom has no state). The staggered w(t - dt/2) is
   the one whose half kick with M(t) gives back w(t), so the start is second-order accurate.
   Called from initial_integrate, where M(t) includes the torques of all fixes.
------------------------------------------------------------------------- */

void FixNVEFincham::start_state(int i, bool from_atom_omega)
{
  double R[3][3], inertia[3], tb[3];
  double *s = state[i];
  quat_to_mat(atom->quat[i], R);
  principal_moments(i, inertia);
  body_torque(i, R, tb);
  if (from_atom_omega) space_to_body(R, atom->omega[i], &s[WFULL]);
  fincham_start(&s[WFULL], inertia, tb, update->dt, &s[WHALF]);
  s[DTSTATE] = update->dt;
}

/* ----------------------------------------------------------------------
   Keep the stored state when it belongs to the atom's current omega and quaternion
   (continued run, restart). Otherwise (first run, new atoms, omega or quat changed by the
   user) take the full-step w from atom->omega and mark the leap-frog for a start at the first
   step (DTSTATE = 0). A stored state made with another timestep is converted at the first
   step (DTSTATE != dt).
------------------------------------------------------------------------- */

void FixNVEFincham::setup(int /*vflag*/)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double R[3][3];
    quat_to_mat(atom->quat[i], R);
    if (!state_matches_atom(i, R)) {
      space_to_body(R, atom->omega[i], &state[i][WFULL]);
      state[i][DTSTATE] = 0.0;
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixNVEFincham::initial_integrate(int /*vflag*/)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **quat = atom->quat;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;

  const double dt = update->dt;
  const double dtv = dt;
  const double dtf = 0.5 * dt * force->ftm2v;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;

    const double dtfm = dtf / rmass[i];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    v[i][2] += dtfm * f[i][2];
    x[i][0] += dtv * v[i][0];
    x[i][1] += dtv * v[i][1];
    x[i][2] += dtv * v[i][2];

    // first step, timestep changed (timestep, fix dt/reset), or an atom added during the run
    if (state[i][DTSTATE] != dt) start_state(i, std::isnan(state[i][DTSTATE]));

    double *s = state[i];
    double R[3][3], inertia[3], tb[3];
    quat_to_mat(quat[i], R);
    principal_moments(i, inertia);
    body_torque(i, R, tb);
    fincham_step(&s[WHALF], quat[i], inertia, tb, dt, &s[WHALF], quat[i], &s[WFULL]);

    quat_to_mat(quat[i], R);
    body_to_space(R, &s[WHALF], omega[i]);
  }
}

/* ---------------------------------------------------------------------- */

void FixNVEFincham::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;

  const double dt = update->dt;
  const double dtf = 0.5 * dt * force->ftm2v;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;

    const double dtfm = dtf / rmass[i];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    v[i][2] += dtfm * f[i][2];

    double *s = state[i];
    double R[3][3], inertia[3], tb[3];
    quat_to_mat(atom->quat[i], R);
    principal_moments(i, inertia);
    body_torque(i, R, tb);
    fincham_half_kick(&s[WHALF], inertia, tb, dt, &s[WFULL]);
    body_to_space(R, &s[WFULL], omega[i]);
  }
}

/* ---------------------------------------------------------------------- */

// new rows hold no state (NaN): atoms made by create_atoms or read_data after the fix was
// defined start from their omega like the others
void FixNVEFincham::grow_arrays(int nmax)
{
  memory->grow(state, nmax, NSTATE, "nve/fincham:state");
  for (int i = nmax_state; i < nmax; i++) FixNVEFincham::set_arrays(i);
  nmax_state = nmax;
  array_atom = state;
}

// with delflag, atom i moved into the slot of a deleted atom: its old row is free, and a later
// create_atoms must not find a state there
void FixNVEFincham::copy_arrays(int i, int j, int delflag)
{
  memcpy(state[j], state[i], sizeof(double) * NSTATE);
  if (delflag && i != j) FixNVEFincham::set_arrays(i);
}

// new atom: no state yet; setup() or initial_integrate() start it from atom->omega
void FixNVEFincham::set_arrays(int i)
{
  for (int k = 0; k < NSTATE; k++) state[i][k] = std::numeric_limits<double>::quiet_NaN();
}

int FixNVEFincham::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NSTATE; k++) buf[k] = state[i][k];
  return NSTATE;
}

int FixNVEFincham::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NSTATE; k++) state[nlocal][k] = buf[k];
  return NSTATE;
}

int FixNVEFincham::pack_restart(int i, double *buf)
{
  // buf[0] = size of this fix's entry, as the other fixes read it
  buf[0] = NSTATE + 1;
  for (int k = 0; k < NSTATE; k++) buf[k + 1] = state[i][k];
  return NSTATE + 1;
}

void FixNVEFincham::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NSTATE; k++) state[nlocal][k] = extra[nlocal][m++];
}

int FixNVEFincham::size_restart(int /*nlocal*/)
{
  return NSTATE + 1;
}

int FixNVEFincham::maxsize_restart()
{
  return NSTATE + 1;
}

double FixNVEFincham::memory_usage()
{
  return (double) atom->nmax * NSTATE * sizeof(double);
}
