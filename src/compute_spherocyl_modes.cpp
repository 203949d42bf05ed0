/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "compute_spherocyl_modes.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "math_const.h"
#include "memory.h"
#include "update.h"

#include "spherocyl_modes.h"

#include <cmath>
#include <cstring>

#ifdef SPHEROCYL_FFTW3
#include <fftw3.h>
#endif

using namespace LAMMPS_NS;
using namespace SpherocylKernel;
using MathConst::MY_PI;

static constexpr int NVEC = 4;

/* ---------------------------------------------------------------------- */

ComputeSpherocylModes::ComputeSpherocylModes(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), grid(nullptr), gridall(nullptr), fft_in(nullptr), fft_out(nullptr),
    plan(nullptr), shell_sum(nullptr), modes(nullptr)
{
#ifndef SPHEROCYL_FFTW3
  error->all(FLERR,
             "Compute hcs/modes requires FFTW3: this LAMMPS was built without it (install "
             "libfftw3-dev and re-run cmake for the SPHEROCYL package)");
#endif
  if (narg != 4) error->all(FLERR, "Illegal compute hcs/modes command: expected Ngrid, got {} "
                            "arguments", narg - 3);
  ngrid = utils::inumeric(FLERR, arg[3], false, lmp);
  if (ngrid < 4 || ngrid > 256)
    error->all(FLERR, "Compute hcs/modes Ngrid must be between 4 and 256, got {}", ngrid);
  if (domain->dimension != 3) error->all(FLERR, "Compute hcs/modes requires a 3d system");

  nshell = ngrid / 2;
  ncell = (bigint) ngrid * ngrid * ngrid;

  vector_flag = 1;
  size_vector = NVEC;
  extvector = 0;
  array_flag = 1;
  size_array_rows = nshell;
  size_array_cols = NCOL;
  extarray = 0;

  memory->create(vector, NVEC, "hcs/modes:vector");
  memory->create(array, nshell, NCOL, "hcs/modes:array");
  memory->create(grid, NFIELD * ncell, "hcs/modes:grid");
  memory->create(gridall, NFIELD * ncell, "hcs/modes:gridall");
  memory->create(shell_sum, nshell * NCOL, "hcs/modes:shell_sum");
  memory->create(modes, 7 * (bigint) ngrid * ngrid * (ngrid / 2 + 1), "hcs/modes:modes");

#ifdef SPHEROCYL_FFTW3
  fft_in = fftw_alloc_real(ncell);
  const bigint nout = (bigint) ngrid * ngrid * (ngrid / 2 + 1);
  auto out = fftw_alloc_complex(nout);
  fft_out = out;
  plan = fftw_plan_dft_r2c_3d(ngrid, ngrid, ngrid, fft_in, out, FFTW_ESTIMATE);
  if (!plan) error->all(FLERR, "Compute hcs/modes: FFTW3 could not plan a {}^3 transform", ngrid);
#endif
}

/* ---------------------------------------------------------------------- */

ComputeSpherocylModes::~ComputeSpherocylModes()
{
  memory->destroy(vector);
  memory->destroy(array);
  memory->destroy(grid);
  memory->destroy(gridall);
  memory->destroy(shell_sum);
  memory->destroy(modes);
#ifdef SPHEROCYL_FFTW3
  if (plan) fftw_destroy_plan(static_cast<fftw_plan>(plan));
  if (fft_in) fftw_free(fft_in);
  if (fft_out) fftw_free(fft_out);
#endif
}

/* ---------------------------------------------------------------------- */

void ComputeSpherocylModes::init()
{
  if (domain->triclinic) error->all(FLERR, "Compute hcs/modes requires an orthogonal box");
  if (!domain->xperiodic || !domain->yperiodic || !domain->zperiodic)
    error->all(FLERR, "Compute hcs/modes requires a box periodic in x, y and z");
}

/* ---------------------------------------------------------------------- */

void ComputeSpherocylModes::compute_vector()
{
  invoked_vector = update->ntimestep;
  evaluate();
}

/* ---------------------------------------------------------------------- */

void ComputeSpherocylModes::compute_array()
{
  invoked_array = update->ntimestep;
  evaluate();
}

/* ----------------------------------------------------------------------
   bin, reduce, transform, and average |F(k)|^2 per shell. Every rank does the small FFT on
   the reduced grid, so every rank holds the result.
------------------------------------------------------------------------- */

void ComputeSpherocylModes::evaluate()
{
  // group mass, momentum, sum of m^2: the centre-of-mass velocity and the shot-noise level
  double loc[5] = {0.0, 0.0, 0.0, 0.0, 0.0}, all[5];
  sum_group(loc);
  MPI_Allreduce(loc, all, 5, MPI_DOUBLE, MPI_SUM, world);
  const double mtot = all[0], sum_m2 = all[4];
  for (int k = 0; k < NVEC; k++) vector[k] = 0.0;
  for (int s = 0; s < nshell; s++)
    for (int c = 0; c < NCOL; c++) array[s][c] = 0.0;
  if (mtot <= 0.0) return;
  const double vcm[3] = {all[1] / mtot, all[2] / mtot, all[3] / mtot};

  double m2v2_ke[2] = {0.0, 0.0};
  bin_group(vcm, m2v2_ke);
  modes_from_grid(mtot, sum_m2, m2v2_ke);
}

/* ---------------------------------------------------------------------- */

void ComputeSpherocylModes::sum_group(double sums[5])
{
  double **v = atom->v;
  int *mask = atom->mask;
  int *type = atom->type;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    sums[0] += m;
    sums[1] += m * v[i][0];
    sums[2] += m * v[i][1];
    sums[3] += m * v[i][2];
    sums[4] += m * m;
  }
}

/* ----------------------------------------------------------------------
   cloud-in-cell assignment of mass and momentum relative to the centre of mass
------------------------------------------------------------------------- */

void ComputeSpherocylModes::bin_group(const double vcm[3], double sums[2])
{
  double **x = atom->x;
  double **v = atom->v;
  int *mask = atom->mask;
  int *type = atom->type;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  const int nlocal = atom->nlocal;

  std::memset(grid, 0, sizeof(double) * NFIELD * ncell);
  const double *lo = domain->boxlo;
  const double h[3] = {domain->xprd / ngrid, domain->yprd / ngrid, domain->zprd / ngrid};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    double q[NFIELD], m2v2, ke;
    mode_charges(m, v[i], vcm, q, m2v2, ke);
    sums[0] += m2v2;
    sums[1] += ke;
    int cell[8];
    double w[8];
    cic_nodes(x[i], lo, h, ngrid, cell, w);
    for (int n = 0; n < 8; n++)
      for (int fld = 0; fld < NFIELD; fld++) grid[fld * ncell + cell[n]] += w[n] * q[fld];
  }
}

/* ----------------------------------------------------------------------
   the host part after binning: sum the grid and the rank sums local = {sum m^2 |v - vcm|^2,
   KE relative to vcm} over ranks, transform, average per shell
------------------------------------------------------------------------- */

void ComputeSpherocylModes::modes_from_grid(double mtot, double sum_m2, const double local[2])
{
#ifdef SPHEROCYL_FFTW3
  double mine[2] = {local[0], local[1]}, m2v2_ke[2];    // the MPI stubs take void *
  MPI_Allreduce(mine, m2v2_ke, 2, MPI_DOUBLE, MPI_SUM, world);
  const double sum_m2v2 = m2v2_ke[0];
  const double ke = m2v2_ke[1];    // for the flow fraction
  MPI_Allreduce(grid, gridall, NFIELD * ncell, MPI_DOUBLE, MPI_SUM, world);

  // transform the four fields; keep |rho_k|^2 and the momentum split per mode
  const int nzc = ngrid / 2 + 1;
  const bigint nout = (bigint) ngrid * ngrid * nzc;
  auto out = static_cast<fftw_complex *>(fft_out);
  double *rho2 = modes;    // rho2[nout], jre[3 nout], jim[3 nout]
  double *jre = modes + nout, *jim = jre + 3 * nout;
  for (int fld = 0; fld < NFIELD; fld++) {
    std::memcpy(fft_in, gridall + fld * ncell, sizeof(double) * ncell);
    fftw_execute(static_cast<fftw_plan>(plan));
    for (bigint k = 0; k < nout; k++) {
      if (fld == 0) {
        rho2[k] = out[k][0] * out[k][0] + out[k][1] * out[k][1];
      } else {
        jre[(fld - 1) * nout + k] = out[k][0];
        jim[(fld - 1) * nout + k] = out[k][1];
      }
    }
  }

  const double s_norm = 1.0 / sum_m2;                                // S = 1 uncorrelated
  const double perp_norm = sum_m2v2 > 0.0 ? 1.5 / sum_m2v2 : 0.0;    // 2/3 sum m^2 v^2
  const double par_norm = sum_m2v2 > 0.0 ? 3.0 / sum_m2v2 : 0.0;     // 1/3 sum m^2 v^2

  std::memset(shell_sum, 0, sizeof(double) * nshell * NCOL);
  double fund_w = 0.0, fund_s = 0.0, fund_perp = 0.0, fund_par = 0.0, fund_flow = 0.0;
  const double twopi = 2.0 * MY_PI;
  for (int ix = 0; ix < ngrid; ix++) {
    for (int iy = 0; iy < ngrid; iy++) {
      for (int iz = 0; iz < nzc; iz++) {
        const int n[3] = {signed_index(ix, ngrid), signed_index(iy, ngrid),
                          signed_index(iz, ngrid)};
        const int n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        if (n2 == 0) continue;
        const bigint k = ((bigint) ix * ngrid + iy) * nzc + iz;
        // modes with 0 < iz < ngrid/2 stand for k and -k
        const double weight = (iz == 0 || 2 * iz == ngrid) ? 1.0 : 2.0;
        const double win = cic_window(n, ngrid);
        const double win2 = win * win;
        const double s = rho2[k] / win2 * s_norm;
        const double re[3] = {jre[k], jre[nout + k], jre[2 * nout + k]};
        const double im[3] = {jim[k], jim[nout + k], jim[2 * nout + k]};
        double par2, perp2;
        split_mode(n, re, im, par2, perp2);
        par2 /= win2;
        perp2 /= win2;
        const double nabs = sqrt((double) n2);
        const int shell = static_cast<int>(nabs + 0.5);
        if (shell >= 1 && shell <= nshell) {
          double *ss = shell_sum + (shell - 1) * NCOL;
          const double kabs = twopi * sqrt(n[0] * n[0] / (domain->xprd * domain->xprd) +
                                           n[1] * n[1] / (domain->yprd * domain->yprd) +
                                           n[2] * n[2] / (domain->zprd * domain->zprd));
          ss[0] += weight * kabs;
          ss[1] += weight * s;
          ss[2] += weight * perp2 * perp_norm;
          ss[3] += weight * par2 * par_norm;
          ss[4] += weight;
        }
        if (n2 == 1) {
          fund_w += weight;
          fund_s += weight * s;
          fund_perp += weight * perp2 * perp_norm;
          fund_par += weight * par2 * par_norm;
          fund_flow += weight * perp2;    // sum over +k and -k of |j_perp(k)|^2
        }
      }
    }
  }
  for (int s = 0; s < nshell; s++) {
    const double *ss = shell_sum + s * NCOL;
    if (ss[4] <= 0.0) continue;
    array[s][0] = ss[0] / ss[4];
    array[s][1] = ss[1] / ss[4];
    array[s][2] = ss[2] / ss[4];
    array[s][3] = ss[3] / ss[4];
    array[s][4] = ss[4];
  }
  if (fund_w > 0.0) {
    vector[0] = fund_s / fund_w;
    vector[1] = fund_perp / fund_w;
    vector[2] = fund_par / fund_w;
    // kinetic energy of the |n| = 1 transverse flow over the translational KE: the flow
    // u(x) = sum_k u_k e^{ikx} has u_k = j_k / M, so its energy is sum_k |j_perp(k)|^2 / (2M)
    vector[3] = ke > 0.0 ? fund_flow / (2.0 * mtot) / ke : 0.0;
  }
#endif
}

/* ---------------------------------------------------------------------- */

double ComputeSpherocylModes::memory_usage()
{
  const double nout = (double) ngrid * ngrid * (ngrid / 2 + 1);
  return sizeof(double) * (2.0 * NFIELD * ncell + ncell + 9.0 * nout + nshell * NCOL * 2.0);
}
