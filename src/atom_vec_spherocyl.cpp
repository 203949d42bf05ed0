/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "atom_vec_spherocyl.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "spherocyl_guards.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"

#include <cmath>

using namespace LAMMPS_NS;

// our own per-atom fields (Atom has none of them)
static constexpr char LENGTH_FIELD[] = "length";
static constexpr char DENSITY_FIELD[] = "density";
static constexpr char FINCHAM_HALF_FIELD[] = "fincham_half";
static constexpr char FINCHAM_FULL_FIELD[] = "fincham_full";
// doubles per atom of the forward communication with velocities: x, v, quat, omega
static constexpr int COMM_VEL = 13;

/* ---------------------------------------------------------------------- */

AtomVecSpherocyl::AtomVecSpherocyl(LAMMPS *lmp) :
    AtomVec(lmp), length(nullptr), rho(nullptr), fincham_half(nullptr), fincham_full(nullptr)
{
  mass_type = PER_ATOM;
  molecular = Atom::ATOMIC;

  atom->radius_flag = atom->rmass_flag = atom->omega_flag = atom->torque_flag = 1;
  atom->quat_flag = 1;

  register_field(LENGTH_FIELD, &length, Atom::DOUBLE, 0);
  register_field(DENSITY_FIELD, &rho, Atom::DOUBLE, 0);
  register_field(FINCHAM_HALF_FIELD, &fincham_half, Atom::DOUBLE, 4);
  register_field(FINCHAM_FULL_FIELD, &fincham_full, Atom::DOUBLE, 3);

  // the pair style needs the full shape and orientation of ghosts;
  // omega travels with ghost velocities for the contact point velocity.
  // The leap-frog state belongs to owned atoms only: no ghost needs it.

  fields_grow = {"radius", "rmass", "omega", "torque", "quat", LENGTH_FIELD, DENSITY_FIELD,
                 FINCHAM_HALF_FIELD, FINCHAM_FULL_FIELD};
  fields_copy = {"radius", "rmass", "omega", "quat", LENGTH_FIELD, DENSITY_FIELD,
                 FINCHAM_HALF_FIELD, FINCHAM_FULL_FIELD};
  // pack_comm_vel(), unpack_comm_vel(), pack_reverse() and unpack_reverse() write these by
  // hand (init() checks the sizes)
  fields_comm = {"quat"};
  fields_comm_vel = {"quat", "omega"};
  fields_reverse = {"torque"};
  fields_border = {"radius", "rmass", "quat", LENGTH_FIELD};
  fields_border_vel = {"radius", "rmass", "quat", LENGTH_FIELD, "omega"};
  fields_exchange = {"radius", "rmass", "omega", "quat", LENGTH_FIELD, DENSITY_FIELD,
                     FINCHAM_HALF_FIELD, FINCHAM_FULL_FIELD};
  fields_restart = {"radius", "rmass", "omega", "quat", LENGTH_FIELD, DENSITY_FIELD,
                    FINCHAM_HALF_FIELD, FINCHAM_FULL_FIELD};
  fields_create = {"radius", "rmass", "omega", "quat", LENGTH_FIELD, DENSITY_FIELD,
                   FINCHAM_HALF_FIELD, FINCHAM_FULL_FIELD};
  fields_data_atom = {"id", "type", "radius", LENGTH_FIELD, DENSITY_FIELD, "x", "quat"};
  fields_data_vel = {"id", "v", "omega"};
}

/* ----------------------------------------------------------------------
   Atom has none of our fields: register them. A second atom_style command deletes the old
   AtomVec first, so an existing entry is pointed at this instance.
------------------------------------------------------------------------- */

void AtomVecSpherocyl::register_field(const char *name, void *address, int datatype, int cols)
{
  for (auto &item : atom->peratom) {
    if (item.name == name) {
      item.address = address;
      return;
    }
  }
  atom->add_peratom(name, address, datatype, cols);
}

/* ---------------------------------------------------------------------- */

void AtomVecSpherocyl::process_args(int narg, char ** /*arg*/)
{
  if (narg != 0) error->all(FLERR, "Illegal atom_style spherocyl command: it takes no arguments");
  // as a hybrid sub-style this object is deleted before the hybrid frees its merged fields,
  // which hold the address of our member `length` (use after free at exit): refuse it
  if (atom->avec != this)
    error->all(FLERR, "Atom style spherocyl cannot be a sub-style of atom style hybrid");
  setup_fields();
}

/* ----------------------------------------------------------------------
   every run: stop on stock styles that would treat rods as spheres (spherocyl_guards.h)
------------------------------------------------------------------------- */

void AtomVecSpherocyl::init()
{
  AtomVec::init();
  SpherocylGuards::check(lmp, this);
  // x and size_velocity (v and fields_comm_vel) forward, size_reverse (f and torque) back
  if (3 + size_velocity != COMM_VEL || size_reverse != 6)
    error->all(FLERR, "Atom style spherocyl: its communicated fields (3 + {}, {}) are not the "
               "{} and 6 doubles its pack functions write", size_velocity, size_reverse,
               COMM_VEL);
}

/* ---------------------------------------------------------------------- */

void AtomVecSpherocyl::grow_pointers()
{
  radius = atom->radius;
  rmass = atom->rmass;
  omega = atom->omega;
  quat = atom->quat;
}

/* ----------------------------------------------------------------------
   forward communication with velocities: x (shifted by the periodic image), v, quat, omega
   of each atom, 13 doubles. The generic AtomVec code walks the field list once per field,
   with a row pointer per atom and field; this is the same data in one pass (about half the
   instructions, doc/atom_style_spherocyl.rst). Under fix deform remap v, the generic code
   on both sides (it also shifts v).
------------------------------------------------------------------------- */

int AtomVecSpherocyl::pack_comm_vel(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  if (deform_vremap) return AtomVec::pack_comm_vel(n, list, buf, pbc_flag, pbc);
  double d[3] = {0.0, 0.0, 0.0};
  if (pbc_flag) {
    d[0] = pbc[0] * domain->xprd;
    d[1] = pbc[1] * domain->yprd;
    d[2] = pbc[2] * domain->zprd;
    if (domain->triclinic) {
      d[0] += pbc[5] * domain->xy + pbc[4] * domain->xz;
      d[1] += pbc[3] * domain->yz;
    }
  }
  const double *xa = atom->x[0], *va = atom->v[0], *qa = atom->quat[0], *wa = atom->omega[0];
  double *b = buf;
  for (int i = 0; i < n; i++, b += COMM_VEL) {
    const int j = list[i];
    for (int k = 0; k < 3; k++) b[k] = xa[3 * j + k] + d[k];
    for (int k = 0; k < 3; k++) b[3 + k] = va[3 * j + k];
    for (int k = 0; k < 4; k++) b[6 + k] = qa[4 * j + k];
    for (int k = 0; k < 3; k++) b[10 + k] = wa[3 * j + k];
  }
  return COMM_VEL * n;
}

void AtomVecSpherocyl::unpack_comm_vel(int n, int first, double *buf)
{
  if (deform_vremap) {
    AtomVec::unpack_comm_vel(n, first, buf);
    return;
  }
  double *xa = atom->x[0], *va = atom->v[0], *qa = atom->quat[0], *wa = atom->omega[0];
  const double *b = buf;
  for (int i = first; i < first + n; i++, b += COMM_VEL) {
    for (int k = 0; k < 3; k++) xa[3 * i + k] = b[k];
    for (int k = 0; k < 3; k++) va[3 * i + k] = b[3 + k];
    for (int k = 0; k < 4; k++) qa[4 * i + k] = b[6 + k];
    for (int k = 0; k < 3; k++) wa[3 * i + k] = b[10 + k];
  }
}

// reverse communication: f and torque of each ghost, 6 doubles
int AtomVecSpherocyl::pack_reverse(int n, int first, double *buf)
{
  const double *fa = atom->f[0], *ta = atom->torque[0];
  double *b = buf;
  for (int i = first; i < first + n; i++, b += 6) {
    for (int k = 0; k < 3; k++) b[k] = fa[3 * i + k];
    for (int k = 0; k < 3; k++) b[3 + k] = ta[3 * i + k];
  }
  return 6 * n;
}

// a ghost without contacts sends zeros: its owned atom's rows are not touched (most ghosts
// of a dilute gas; adding +0.0 changes no sum that started from the cleared +0.0)
void AtomVecSpherocyl::unpack_reverse(int n, int *list, double *buf)
{
  double *fa = atom->f[0], *ta = atom->torque[0];
  const double *b = buf;
  for (int i = 0; i < n; i++, b += 6) {
    if (b[0] == 0.0 && b[1] == 0.0 && b[2] == 0.0 && b[3] == 0.0 && b[4] == 0.0 && b[5] == 0.0)
      continue;
    const int j = list[i];
    for (int k = 0; k < 3; k++) fa[3 * j + k] += b[k];
    for (int k = 0; k < 3; k++) ta[3 * j + k] += b[3 + k];
  }
}

/* ----------------------------------------------------------------------
   default for create_atoms: sphere of diameter 1 and density 1, body frame = space frame
------------------------------------------------------------------------- */

void AtomVecSpherocyl::create_atom_post(int ilocal)
{
  set_shape(ilocal, 1.0, 0.0, 1.0);
  quat[ilocal][0] = 1.0;
  quat[ilocal][1] = quat[ilocal][2] = quat[ilocal][3] = 0.0;
}

/* ----------------------------------------------------------------------
   Atoms line: atom-ID atom-type diameter length density x y z quatw quati quatj quatk
------------------------------------------------------------------------- */

void AtomVecSpherocyl::data_atom_post(int ilocal)
{
  const double diameter = radius[ilocal];
  const double len = length[ilocal];
  const double density = rho[ilocal];

  if (!(diameter > 0.0))
    error->one(FLERR, "Invalid diameter {} in Atoms section of data file: must be > 0", diameter);
  if (!(len >= 0.0))
    error->one(FLERR, "Invalid length {} in Atoms section of data file: must be >= 0", len);
  if (!(density > 0.0))
    error->one(FLERR, "Invalid density {} in Atoms section of data file: must be > 0", density);

  double *q = quat[ilocal];
  const double qnorm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(qnorm > 0.0) || !std::isfinite(qnorm))
    error->one(FLERR, "Invalid quaternion {} {} {} {} in Atoms section of data file: "
               "must be non-zero with a finite norm (norm = {})", q[0], q[1], q[2], q[3], qnorm);
  for (int k = 0; k < 4; k++) q[k] /= qnorm;

  set_shape(ilocal, diameter, len, density);
  omega[ilocal][0] = omega[ilocal][1] = omega[ilocal][2] = 0.0;
}

/* ----------------------------------------------------------------------
   write_data writes the diameter, as read
------------------------------------------------------------------------- */

void AtomVecSpherocyl::pack_data_pre(int ilocal)
{
  radius_one = radius[ilocal];
  radius[ilocal] = 2.0 * radius_one;
}

void AtomVecSpherocyl::pack_data_post(int ilocal)
{
  radius[ilocal] = radius_one;
}

/* ---------------------------------------------------------------------- */

AtomVecSpherocyl *AtomVecSpherocyl::of(Atom *atom)
{
  if (auto avec = dynamic_cast<AtomVecSpherocyl *>(atom->avec)) return avec;
  return dynamic_cast<AtomVecSpherocyl *>(atom->style_match("spherocyl"));
}

/* ---------------------------------------------------------------------- */

void AtomVecSpherocyl::set_shape(int i, double diameter, double len, double density)
{
  radius[i] = 0.5 * diameter;
  length[i] = len;
  rho[i] = density;
  rmass[i] = shape_mass(i);
  for (int k = 0; k < 4; k++) fincham_half[i][k] = 0.0;    // no leap-frog state
  for (int k = 0; k < 3; k++) fincham_full[i][k] = 0.0;
}

double AtomVecSpherocyl::shape_mass(int i) const
{
  return rho[i] * SpherocylKernel::volume(radius[i], length[i]);
}

/* ----------------------------------------------------------------------
   extra per-atom properties for compute property/atom and dump custom
------------------------------------------------------------------------- */

int AtomVecSpherocyl::property_atom(const std::string &name)
{
  if (name == "length") return 0;
  if (name == "density") return 1;
  if (name == "wbodyx") return 2;
  if (name == "wbodyy") return 3;
  if (name == "wbodyz") return 4;
  return -1;
}

// length, density, and the body-frame angular velocity R(q)^T omega (body z = rod axis:
// wbodyz is the spin about the axis, wbodyx/y the tumbling)
void AtomVecSpherocyl::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  int n = 0;
  for (int i = 0; i < nlocal; i++) {
    double value = 0.0;
    if (mask[i] & groupbit) {
      if (index == 0) value = length[i];
      else if (index == 1) value = rho[i];
      else {
        double wb[3];
        SpherocylKernel::quat_rotate_inverse(quat[i], omega[i], wb);
        value = wb[index - 2];
      }
    }
    buf[n] = value;
    n += nvalues;
  }
}
