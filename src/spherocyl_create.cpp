/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Random sequential insertion of rods without overlap.
//
// Every rank gathers the shape of all atoms already there, draws the same sequence of candidate
// rods from the same random stream and tests them against the same data in the same order, so
// every rank accepts the same rods; each rank then creates those whose centre lies in its
// sub-domain, with atom IDs in order of acceptance. Overlap tests use a bin grid of width at
// least the largest sum of two rod extents (l/2 + r), so a candidate meets only the rods of the
// 27 bins around it; periodic images come from the wrapped bins.

#include "spherocyl_create.h"

#include "atom.h"
#include "atom_vec_spherocyl.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "random_mars.h"
#include "region.h"
#include "spherocyl_inertia.h"
#include "spherocyl_math.h"
#include "spherocyl_orient.h"
#include "spherocyl_segment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

using namespace LAMMPS_NS;
using namespace SpherocylKernel;

namespace {

constexpr int DEFAULT_MAXTRIES = 1000;
constexpr int MAXSEED = 900000000;    // RanMars
// non-convex regions: the rod axis is tested at points this fraction of r apart
constexpr double SAMPLE_SPACING = 0.1;
// bin grid: at most this many bins per rod (the bins are made wider instead)
constexpr double BINS_PER_ROD = 4.0;

struct Rod {
  double x[3], a[3];
  double h, r;    // half cylinder length, cap radius
};

// Uniform bin grid over the box; periodic dimensions wrap with image shifts.
class RodBins {
 public:
  RodBins(const double *lo, const double *prd, const int *periodic, double cut, double maxbins)
  {
    for (int d = 0; d < 3; d++) {
      lo_[d] = lo[d];
      prd_[d] = prd[d];
      periodic_[d] = periodic[d];
    }
    // widen the bins until the grid is small enough; each bin stays >= cut wide
    double w = cut;
    while (true) {
      double total = 1.0;
      for (int d = 0; d < 3; d++) {
        nb_[d] = static_cast<int>(std::min(std::floor(prd[d] / w), 1.0e6));
        if (nb_[d] < 1) nb_[d] = 1;
        total *= nb_[d];
      }
      if (total <= maxbins) break;
      w *= 1.25;
    }
    for (int d = 0; d < 3; d++) width_[d] = prd[d] / nb_[d];
    head_.assign(static_cast<std::size_t>(nb_[0]) * nb_[1] * nb_[2], -1);
  }

  void add(int id, const double *x)
  {
    int b[3];
    coords(x, b);
    const std::size_t ib = index(b);
    if (static_cast<int>(next_.size()) <= id) next_.resize(id + 1, -1);
    next_[id] = head_[ib];
    head_[ib] = id;
  }

  // does candidate c overlap any stored rod (or one of its periodic images)?
  bool overlaps(const Rod &c, const std::vector<Rod> &rods) const
  {
    int bc[3];
    coords(c.x, bc);
    const double ext_c = c.h + c.r;
    for (int oz = -1; oz <= 1; oz++) {
      for (int oy = -1; oy <= 1; oy++) {
        for (int ox = -1; ox <= 1; ox++) {
          const int off[3] = {ox, oy, oz};
          int b[3];
          double shift[3] = {0.0, 0.0, 0.0};
          bool valid = true;
          for (int d = 0; d < 3; d++) {
            b[d] = bc[d] + off[d];
            if (b[d] < 0 || b[d] >= nb_[d]) {
              if (!periodic_[d]) {
                valid = false;
                break;
              }
              if (b[d] < 0) {
                b[d] += nb_[d];
                shift[d] = -prd_[d];
              } else {
                b[d] -= nb_[d];
                shift[d] = prd_[d];
              }
            }
          }
          if (!valid) continue;
          for (int j = head_[index(b)]; j >= 0; j = next_[j]) {
            const Rod &o = rods[j];
            const double xo[3] = {o.x[0] + shift[0], o.x[1] + shift[1], o.x[2] + shift[2]};
            const double dx[3] = {c.x[0] - xo[0], c.x[1] - xo[1], c.x[2] - xo[2]};
            const double ext = ext_c + o.h + o.r;
            if (dot3(dx, dx) >= ext * ext) continue;
            double pc[3], po[3], dp[3];
            const double d2 = segment_closest_points(c.x, c.a, c.h, xo, o.a, o.h, pc, po, dp);
            const double rsum = c.r + o.r;
            if (d2 < rsum * rsum) return true;
          }
        }
      }
    }
    return false;
  }

  std::size_t nbins() const { return head_.size(); }

 private:
  double lo_[3], prd_[3], width_[3];
  int periodic_[3], nb_[3];
  std::vector<int> head_, next_;

  void coords(const double *x, int *b) const
  {
    for (int d = 0; d < 3; d++) {
      int k = static_cast<int>(std::floor((x[d] - lo_[d]) / width_[d]));
      b[d] = k < 0 ? 0 : (k >= nb_[d] ? nb_[d] - 1 : k);
    }
  }
  std::size_t index(const int *b) const
  {
    return (static_cast<std::size_t>(b[2]) * nb_[1] + b[1]) * nb_[0] + b[0];
  }
};

}    // namespace

/* ---------------------------------------------------------------------- */

void SpherocylCreate::command(int narg, char **arg)
{
  if (domain->box_exist == 0)
    error->all(FLERR, "spherocyl/create command before simulation box is defined");
  if (narg < 1) utils::missing_cmd_args(FLERR, "spherocyl/create", error);

  auto avec = AtomVecSpherocyl::of(atom);
  if (!avec) error->all(FLERR, "spherocyl/create requires atom_style spherocyl");
  if (domain->triclinic)
    error->all(FLERR, "spherocyl/create does not support triclinic boxes");
  if (domain->dimension != 3) error->all(FLERR, "spherocyl/create requires a 3d simulation");

  const bigint nrequest = utils::bnumeric(FLERR, arg[0], false, lmp);
  if (nrequest <= 0 || nrequest > MAXSMALLINT)
    error->all(FLERR, "spherocyl/create number of rods {} must be between 1 and {}", nrequest,
               MAXSMALLINT);
  const int nrods = static_cast<int>(nrequest);

  int itype = -1, seed = -1, maxtries = DEFAULT_MAXTRIES;
  double diameter = -1.0, len = -1.0, rho = -1.0;
  Region *region = nullptr;
  bool region_given = false, random_orient = true;
  double qfixed[4] = {1.0, 0.0, 0.0, 0.0};

  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg) utils::missing_cmd_args(FLERR, "spherocyl/create " + key, error);
    };
    if (key == "type") {
      need(1);
      itype = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (itype < 1 || itype > atom->ntypes)
        error->all(FLERR, "spherocyl/create type {} out of range 1 to {}", itype, atom->ntypes);
      iarg += 2;
    } else if (key == "region") {
      need(1);
      region_given = true;
      if (strcmp(arg[iarg + 1], "NULL") != 0) {
        region = domain->get_region_by_id(arg[iarg + 1]);
        if (!region) error->all(FLERR, "spherocyl/create region {} does not exist", arg[iarg + 1]);
      }
      iarg += 2;
    } else if (key == "seed") {
      need(1);
      seed = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (seed <= 0 || seed > MAXSEED)
        error->all(FLERR, "spherocyl/create seed {} must be between 1 and {}", seed, MAXSEED);
      iarg += 2;
    } else if (key == "diameter") {
      need(1);
      diameter = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(diameter > 0.0) || !std::isfinite(diameter))
        error->all(FLERR, "spherocyl/create diameter {} must be > 0", diameter);
      iarg += 2;
    } else if (key == "length") {
      need(1);
      len = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(len >= 0.0) || !std::isfinite(len))
        error->all(FLERR, "spherocyl/create length {} must be >= 0", len);
      iarg += 2;
    } else if (key == "density") {
      need(1);
      rho = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(rho > 0.0) || !std::isfinite(rho))
        error->all(FLERR, "spherocyl/create density {} must be > 0", rho);
      iarg += 2;
    } else if (key == "orient") {
      need(1);
      if (strcmp(arg[iarg + 1], "random") == 0) {
        random_orient = true;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "axis") == 0) {
        if (iarg + 4 >= narg) utils::missing_cmd_args(FLERR, "spherocyl/create orient axis", error);
        double a[3];
        for (int k = 0; k < 3; k++) a[k] = utils::numeric(FLERR, arg[iarg + 2 + k], false, lmp);
        const double na = std::sqrt(dot3(a, a));
        if (!(na > 0.0) || !std::isfinite(na))
          error->all(FLERR, "spherocyl/create orient axis must be non-zero with a finite norm "
                     "(norm = {})", na);
        for (double &ak : a) ak /= na;
        axis_to_quat(a, qfixed);
        random_orient = false;
        iarg += 5;
      } else {
        error->all(FLERR, "Unknown spherocyl/create orient style {}: use random or axis",
                   arg[iarg + 1]);
      }
    } else if (key == "maxtries") {
      need(1);
      maxtries = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (maxtries < 1) error->all(FLERR, "spherocyl/create maxtries {} must be >= 1", maxtries);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown spherocyl/create keyword: {}", key);
    }
  }

  if (itype < 0) error->all(FLERR, "spherocyl/create needs the keyword type");
  if (!region_given) error->all(FLERR, "spherocyl/create needs the keyword region (ID or NULL)");
  if (seed < 0) error->all(FLERR, "spherocyl/create needs the keyword seed");
  if (diameter < 0.0) error->all(FLERR, "spherocyl/create needs the keyword diameter");
  if (len < 0.0) error->all(FLERR, "spherocyl/create needs the keyword length");
  if (rho < 0.0) error->all(FLERR, "spherocyl/create needs the keyword density");

  const double rnew = 0.5 * diameter, hnew = 0.5 * len;
  const double *boxlo = domain->boxlo, *boxhi = domain->boxhi, *prd = domain->prd;
  const int *periodic = domain->periodicity;

  // a rod as long as a periodic box edge would touch its own image
  for (int d = 0; d < 3; d++)
    if (periodic[d] && len + diameter >= prd[d])
      error->all(FLERR, "spherocyl/create: a rod of length l + 2r = {} does not fit the periodic "
                 "box ({} along dimension {}); it would touch its own image", len + diameter,
                 prd[d], d + 1);

  // the region: whole rod inside. For convex regions testing both cap centres with a clearance
  // of r is exact; otherwise points along the axis are tested too.
  bool convex = true;
  if (region) {
    if (region->openflag)
      error->all(FLERR, "spherocyl/create region {} has open faces: use a closed region",
                 region->id);
    region->init();
    region->prematch();
    static const char *convex_styles[] = {"block", "sphere",    "cylinder", "cone",
                                          "prism", "ellipsoid", "plane"};
    convex = false;
    if (region->interior)
      for (auto s : convex_styles)
        if (strcmp(region->style, s) == 0) convex = true;
  }

  // candidate centres: box, cut down to the region's bounding box
  double lo[3], hi[3];
  for (int d = 0; d < 3; d++) {
    lo[d] = boxlo[d];
    hi[d] = boxhi[d];
  }
  if (region && region->bboxflag) {
    lo[0] = MAX(lo[0], region->extent_xlo);
    hi[0] = MIN(hi[0], region->extent_xhi);
    lo[1] = MAX(lo[1], region->extent_ylo);
    hi[1] = MIN(hi[1], region->extent_yhi);
    lo[2] = MAX(lo[2], region->extent_zlo);
    hi[2] = MIN(hi[2], region->extent_zhi);
  }
  if (lo[0] >= hi[0] || lo[1] >= hi[1] || lo[2] >= hi[2])
    error->all(FLERR, "spherocyl/create region {} does not overlap the simulation box",
               region ? region->id : "NULL");

  // gather the rods already there, on every rank (wrapped into periodic box dimensions)
  static constexpr int NPACK = 8;
  const int nlocal = atom->nlocal;
  std::vector<double> mine(static_cast<std::size_t>(NPACK) * nlocal);
  for (int i = 0; i < nlocal; i++) {
    double *p = &mine[static_cast<std::size_t>(NPACK) * i];
    for (int d = 0; d < 3; d++) p[d] = atom->x[i][d];
    quat_to_axis(atom->quat[i], &p[3]);
    p[6] = 0.5 * avec->length[i];
    p[7] = atom->radius[i];
  }
  const int nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs);
  const bigint nall_big = atom->natoms;
  if (nall_big * NPACK > MAXSMALLINT)
    error->all(FLERR, "spherocyl/create: too many atoms ({}) to gather the existing ones",
               nall_big);
  int nsend = NPACK * nlocal;
  MPI_Allgather(&nsend, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  int ntotal = 0;
  for (int p = 0; p < nprocs; p++) {
    displs[p] = ntotal;
    ntotal += counts[p];
  }
  std::vector<double> all(ntotal);
  MPI_Allgatherv(mine.data(), nsend, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);
  mine.clear();
  mine.shrink_to_fit();

  const int nexist = ntotal / NPACK;
  std::vector<Rod> rods(static_cast<std::size_t>(nexist) + nrods);
  double ext_max = 0.0;
  for (int j = 0; j < nexist; j++) {
    const double *p = &all[static_cast<std::size_t>(NPACK) * j];
    Rod &o = rods[j];
    for (int d = 0; d < 3; d++) {
      o.x[d] = p[d];
      if (periodic[d]) {
        o.x[d] -= prd[d] * std::floor((o.x[d] - boxlo[d]) / prd[d]);
        if (o.x[d] >= boxhi[d]) o.x[d] = boxlo[d];
      }
      o.a[d] = p[3 + d];
    }
    o.h = p[6];
    o.r = p[7];
    ext_max = MAX(ext_max, o.h + o.r);
  }
  all.clear();
  all.shrink_to_fit();

  // volume of the atoms already in the insertion box, for the messages
  double vol_exist = 0.0;
  for (int j = 0; j < nexist; j++) {
    const Rod &o = rods[j];
    bool in = true;
    for (int d = 0; d < 3; d++)
      if (o.x[d] < lo[d] || o.x[d] >= hi[d]) in = false;
    if (in) vol_exist += volume(o.r, 2.0 * o.h);
  }
  double vol_box = 1.0;
  for (int d = 0; d < 3; d++) vol_box *= hi[d] - lo[d];

  const double ext_new = hnew + rnew;
  const double cut = MAX(ext_max, ext_new) + ext_new;
  RodBins bins(boxlo, prd, periodic, cut, MAX(27.0, BINS_PER_ROD * (nexist + nrods)));
  for (int j = 0; j < nexist; j++) bins.add(j, rods[j].x);

  // a point p of the axis is fine if the sphere of radius r around it is inside
  auto point_inside = [&](const double *p) -> bool {
    if (region) return region->match(p[0], p[1], p[2]) && region->surface(p[0], p[1], p[2], rnew) == 0;
    for (int d = 0; d < 3; d++)
      if (!periodic[d] && (p[d] - rnew < boxlo[d] || p[d] + rnew > boxhi[d])) return false;
    return true;
  };
  const int nsample = (hnew > 0.0 && !convex)
      ? static_cast<int>(std::ceil(2.0 * hnew / (SAMPLE_SPACING * rnew)))
      : 1;
  auto body_inside = [&](const Rod &c) -> bool {
    for (int k = 0; k <= nsample; k++) {
      const double s = -hnew + 2.0 * hnew * k / nsample;
      const double p[3] = {c.x[0] + s * c.a[0], c.x[1] + s * c.a[1], c.x[2] + s * c.a[2]};
      if (!point_inside(p)) return false;
      if (hnew == 0.0) break;
    }
    return true;
  };

  // random sequential insertion, identical on every rank
  const double time1 = platform::walltime();
  RanMars random(lmp, seed);
  std::vector<std::array<double, 4>> quats(nrods);
  bigint ntries_total = 0;
  int nplaced = 0;
  for (int k = 0; k < nrods; k++) {
    Rod &c = rods[static_cast<std::size_t>(nexist) + k];
    c.h = hnew;
    c.r = rnew;
    bool placed = false;
    for (int t = 0; t < maxtries; t++) {
      ntries_total++;
      for (int d = 0; d < 3; d++) {
        c.x[d] = lo[d] + random.uniform() * (hi[d] - lo[d]);
        if (c.x[d] >= hi[d]) c.x[d] = lo[d];    // round-off: keep [lo, hi)
      }
      double *q = quats[k].data();
      if (random_orient) {
        const double u1 = random.uniform();
        const double u2 = random.uniform();
        const double u3 = random.uniform();
        uniform_quat(u1, u2, u3, q);
      } else {
        for (int m = 0; m < 4; m++) q[m] = qfixed[m];
      }
      quat_to_axis(q, c.a);

      if (region && !region->match(c.x[0], c.x[1], c.x[2])) continue;
      if (!body_inside(c)) continue;
      if (bins.overlaps(c, rods)) continue;
      placed = true;
      break;
    }
    if (!placed)
      error->all(FLERR, "spherocyl/create placed only {} of {} rods: rod {} found no free place "
                 "in {} tries (maxtries); the new rods fill {:.4g} of the insertion box, {:.4g} "
                 "with the {} atoms already there. Use fewer or smaller rods, a larger region, "
                 "or more maxtries", nplaced, nrods, nplaced + 1, maxtries,
                 nplaced * volume(rnew, len) / vol_box,
                 (nplaced * volume(rnew, len) + vol_exist) / vol_box, nexist);
    bins.add(nexist + k, c.x);
    nplaced++;
  }

  // create the rods whose centre is in my sub-domain; IDs in order of acceptance
  tagint maxtag = 0;
  for (int i = 0; i < nlocal; i++) maxtag = MAX(maxtag, atom->tag[i]);
  tagint maxtag_all = 0;
  MPI_Allreduce(&maxtag, &maxtag_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (atom->tag_enable && maxtag_all + nrods >= MAXTAGINT)
    error->all(FLERR, "spherocyl/create: new atom IDs exceed the largest allowed ID");

  if (atom->map_style != Atom::MAP_NONE) atom->map_clear();
  atom->nghost = 0;
  atom->avec->clear_bonus();

  const double *sublo = domain->sublo, *subhi = domain->subhi;
  const int nlocal_previous = atom->nlocal;
  for (int k = 0; k < nrods; k++) {
    const Rod &c = rods[static_cast<std::size_t>(nexist) + k];
    bool mine_k = true;
    for (int d = 0; d < 3; d++)
      if (!(c.x[d] >= sublo[d] && (c.x[d] < subhi[d] || subhi[d] == boxhi[d]))) mine_k = false;
    if (!mine_k) continue;
    double xnew[3] = {c.x[0], c.x[1], c.x[2]};
    atom->avec->create_atom(itype, xnew);
    const int n = atom->nlocal - 1;
    if (atom->tag_enable) atom->tag[n] = maxtag_all + k + 1;
    avec->set_shape(n, diameter, len, rho);
    for (int m = 0; m < 4; m++) atom->quat[n][m] = quats[k][m];
  }

  atom->data_fix_compute_variable(nlocal_previous, atom->nlocal);

  const bigint natoms_previous = atom->natoms;
  bigint nblocal = atom->nlocal;
  MPI_Allreduce(&nblocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (atom->natoms != natoms_previous + nrods)
    error->all(FLERR, "spherocyl/create: {} rods were placed but {} atoms created (a centre "
               "outside every sub-domain)", nrods, atom->natoms - natoms_previous);
  if (atom->tag_enable) atom->tag_check();
  if (atom->map_style != Atom::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }

  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Created {} rods of type {} ({} tries, {} atoms already there, {} bins)\n"
                   "  the new rods fill {:.4g} of the insertion box, {:.4g} with the others\n"
                   "  spherocyl/create CPU = {:.3f} seconds\n",
                   nrods, itype, ntries_total, nexist, bins.nbins(),
                   nrods * volume(rnew, len) / vol_box,
                   (nrods * volume(rnew, len) + vol_exist) / vol_box,
                   platform::walltime() - time1);
}
