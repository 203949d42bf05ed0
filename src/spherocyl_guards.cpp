/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "spherocyl_guards.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "compute.h"
#include "error.h"
#include "fix.h"
#include "fix_spherocyl_shape.h"
#include "group.h"
#include "lammps.h"
#include "modify.h"
#include "spherocyl_inertia.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {

// LAMMPS has at most 32 groups, one bit of the atom mask each (MAX_GROUP in group.cpp)
static constexpr int NGROUP_BITS = 32;

// GROUP: the style acts on the atoms of its group; SYSTEM: on pairs of any atoms
enum Scope { GROUP, SYSTEM };

struct Guard {
  const char *style;
  bool prefix;    // also every style that starts with "style/"
  Scope scope;
  const char *why;
  const char *instead;
};

constexpr char WHY_NVE_SPHERE[] = "integrates the angular velocity with the inertia of a sphere "
                                  "of the cap radius and never turns the quaternion";
constexpr char WHY_ASPHERE[] = "integrates ellipsoids (atom_style ellipsoid) only";
constexpr char WHY_WALL[] = "sees each rod as a sphere of its cap radius (or a point) at its "
                            "centre, so the rod ends pass through the wall";
constexpr char WHY_CONTACT[] = "finds contacts between spheres of the cap radius at the rod "
                               "centres, not between the rods";
constexpr char USE_FINCHAM[] = "fix nve/fincham";
constexpr char USE_FINCHAM_T[] = "fix nve/fincham (with fix langevin as a thermostat)";
constexpr char USE_WALL[] = "fix wall/spherocyl (planes, a z cylinder or any region, with the "
                            "contact model of pair spherocyl/hooke)";
constexpr char USE_CONTACTS[] = "compute contacts/spherocyl";

const Guard FIX_GUARDS[] = {
    {"nve/sphere", false, GROUP, WHY_NVE_SPHERE, USE_FINCHAM},
    {"nvt/sphere", false, GROUP, WHY_NVE_SPHERE, USE_FINCHAM_T},
    {"npt/sphere", false, GROUP, WHY_NVE_SPHERE, USE_FINCHAM_T},
    {"nph/sphere", false, GROUP, WHY_NVE_SPHERE, USE_FINCHAM},
    {"nve/asphere", true, GROUP, WHY_ASPHERE, USE_FINCHAM},
    {"nvt/asphere", false, GROUP, WHY_ASPHERE, USE_FINCHAM_T},
    {"npt/asphere", false, GROUP, WHY_ASPHERE, USE_FINCHAM_T},
    {"nph/asphere", false, GROUP, WHY_ASPHERE, USE_FINCHAM},
    {"rigid", true, GROUP,
     "gives each rod the inertia of a sphere of its cap radius and never turns its quaternion",
     "no rigid-body fix for rods exists; integrate free rods with fix nve/fincham"},
    {"wall/gran", true, GROUP, WHY_WALL, USE_WALL},
    {"wall/region", true, GROUP, WHY_WALL, USE_WALL},
    {"wall/reflect", true, GROUP, WHY_WALL, USE_WALL},
    {"wall/colloid", false, GROUP, WHY_WALL, USE_WALL},
};

const Guard COMPUTE_GUARDS[] = {
    {"erotate/sphere", true, GROUP, "uses the inertia of a sphere of the cap radius",
     "compute erotate/spherocyl"},
    {"temp/sphere", false, GROUP,
     "counts rotation with the inertia of a sphere of the cap radius",
     "compute temp/spherocyl"},
    {"erotate/asphere", false, GROUP, WHY_ASPHERE, "compute erotate/spherocyl"},
    {"temp/asphere", false, GROUP, WHY_ASPHERE, "compute temp/spherocyl"},
    {"contact/atom", false, SYSTEM, WHY_CONTACT, USE_CONTACTS},
    {"fabric", false, SYSTEM, WHY_CONTACT, USE_CONTACTS},
};

const Guard *find_guard(const Guard *table, int n, const std::string &base)
{
  for (int k = 0; k < n; k++) {
    const std::string s = table[k].style;
    if (base == s) return &table[k];
    if (table[k].prefix && base.compare(0, s.size() + 1, s + "/") == 0) return &table[k];
  }
  return nullptr;
}

}    // namespace

/* ---------------------------------------------------------------------- */

Fix *SpherocylGuards::size_changing_fix(LAMMPS *lmp)
{
  const auto adapt = lmp->modify->get_fix_by_style("^adapt");
  return adapt.empty() ? nullptr : adapt.front();
}

/* ---------------------------------------------------------------------- */

std::string SpherocylGuards::base_style(const std::string &style)
{
  static const char *suffixes[] = {"/kk/device", "/kk/host", "/kk", "/omp",
                                   "/gpu",       "/intel",   "/opt"};
  std::string base = style;
  bool stripped = true;
  while (stripped) {
    stripped = false;
    for (const char *sfx : suffixes) {
      const std::size_t n = strlen(sfx);
      if (base.size() > n && base.compare(base.size() - n, n, sfx) == 0) {
        base.erase(base.size() - n);
        stripped = true;
      }
    }
  }
  return base;
}

/* ---------------------------------------------------------------------- */

void SpherocylGuards::check(LAMMPS *lmp, AtomVecSpherocyl *avec)
{
  Atom *atom = lmp->atom;
  Modify *modify = lmp->modify;
  Group *group = lmp->group;
  Error *error = lmp->error;
  MPI_Comm world = lmp->world;

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const double *length = avec->length;

  // groups that hold a rod now
  int rodmask_local = 0;
  for (int i = 0; i < nlocal; i++)
    if (length[i] > 0.0) rodmask_local |= mask[i];
  // OR over the ranks, one group bit at a time (the MPI stubs of a serial build have no
  // MPI_BOR)
  int bits_local[NGROUP_BITS], bits[NGROUP_BITS];
  for (int b = 0; b < NGROUP_BITS; b++)
    bits_local[b] = (static_cast<unsigned>(rodmask_local) >> b) & 1U;
  MPI_Allreduce(bits_local, bits, NGROUP_BITS, MPI_INT, MPI_MAX, world);
  unsigned rodbits = 0;
  for (int b = 0; b < NGROUP_BITS; b++)
    if (bits[b]) rodbits |= 1U << b;
  int rodmask = static_cast<int>(rodbits);

  // groups that can receive a rod during the run: fix spherocyl/shape gives a rod shape to
  // atoms that fix pour / fix deposit insert into group all and their own group
  bool inserts_rods = false;
  int insertmask = 1;    // group all
  for (const auto *f : modify->get_fix_list()) {
    auto shape = dynamic_cast<const FixSpherocylShape *>(f);
    if (shape && shape->shape_length() > 0.0) inserts_rods = true;
    const std::string base = base_style(f->style);
    if (base == "pour" || base == "deposit") insertmask |= f->groupbit;
  }
  if (inserts_rods) rodmask |= insertmask;
  const bool any_rods = rodmask != 0;

  auto stop = [&](const char *kind, const char *style, const char *id, int igroup,
                  const Guard &g) {
    const std::string where = g.scope == GROUP
        ? fmt::format("the rods of group {}", group->names[igroup])
        : std::string("the rods of this system");
    error->all(FLERR, "{} {} (ID {}) would treat {} as spheres: it {}. With atom_style "
               "spherocyl use {}", kind, style, id, where, g.why, g.instead);
  };

  for (const auto *f : modify->get_fix_list()) {
    const Guard *g = find_guard(FIX_GUARDS, sizeof(FIX_GUARDS) / sizeof(Guard), base_style(f->style));
    if (!g) continue;
    if ((g->scope == SYSTEM && any_rods) || (g->scope == GROUP && (rodmask & f->groupbit)))
      stop("Fix", f->style, f->id, f->igroup, *g);
  }
  for (const auto *c : modify->get_compute_list()) {
    const Guard *g =
        find_guard(COMPUTE_GUARDS, sizeof(COMPUTE_GUARDS) / sizeof(Guard), base_style(c->style));
    if (!g) continue;
    if ((g->scope == SYSTEM && any_rods) || (g->scope == GROUP && (rodmask & c->groupbit)))
      stop("Compute", c->style, c->id, c->igroup, *g);
  }

  // mass = density * V(r, l) for every atom: set density / set diameter / set mass /
  // fix adapt change the mass or the radius as for a sphere
  tagint bad_local = MAXTAGINT;
  double info_local[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    const double r = atom->radius[i];
    const double vol = SpherocylKernel::volume(r, length[i]);
    if (!(vol > 0.0)) continue;    // radius 0: the integrator and pair style stop on it
    const double expect = avec->density(i) * vol;
    const double m = atom->rmass[i];
    if (std::fabs(m - expect) <= MASS_TOL * std::fabs(expect)) continue;
    if (atom->tag[i] < bad_local) {
      bad_local = atom->tag[i];
      info_local[0] = m;
      info_local[1] = expect;
      info_local[2] = 2.0 * r;
      info_local[3] = length[i];
    }
  }
  tagint bad = MAXTAGINT;
  MPI_Allreduce(&bad_local, &bad, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (bad != MAXTAGINT) {
    // the values of the lowest rank that has that atom (IDs may all be 0 without atom IDs)
    int me = 0, nprocs = 1, owner = 0;
    MPI_Comm_rank(world, &me);
    MPI_Comm_size(world, &nprocs);
    int mine = bad_local == bad ? me : nprocs;    // not const: the MPI stubs take void *
    MPI_Allreduce(&mine, &owner, 1, MPI_INT, MPI_MIN, world);
    double info[4];
    if (me != owner)
      for (double &v : info_local) v = 0.0;
    MPI_Allreduce(info_local, info, 4, MPI_DOUBLE, MPI_SUM, world);
    error->all(FLERR, "Atom {} (diameter {}, length {}) has mass {} but its density and "
               "spherocylinder volume give {}: set density, set diameter, set mass or fix adapt "
               "changed it as for a sphere. Use spherocyl/set (diameter, length, density "
               "together)", bad, info[2], info[3], info[0], info[1]);
  }
}
