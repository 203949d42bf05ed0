/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Kernels of compute hcs/modes (CPU and /kk): cloud-in-cell assignment to a periodic grid, its
// window function, and the split of a Fourier momentum mode into longitudinal and transverse
// parts.

#ifndef LMP_SPHEROCYL_MODES_H
#define LMP_SPHEROCYL_MODES_H

#include "spherocyl_inline.h"

#include <cmath>

namespace SpherocylKernel {

// Cloud-in-cell weights along one dimension: grid nodes at j h, j = 0..ng-1 (periodic);
// s = (x - lo) / h. The particle gives weight 1 - f to node j0 and f to node j1.
SPHEROCYL_INLINE void cic_1d(double s, int ng, int &j0, int &j1, double &f)
{
  const double fl = floor(s);
  f = s - fl;
  int j = static_cast<int>(fl) % ng;
  if (j < 0) j += ng;
  j0 = j;
  j1 = (j + 1 == ng) ? 0 : j + 1;
}

// The 8 cloud-in-cell nodes of a particle at x on a periodic ng^3 grid of spacing h from lo,
// as flat indices (ix ng + iy) ng + iz (below 2^24 for ng <= 256), and their weights.
SPHEROCYL_INLINE void cic_nodes(const double x[3], const double lo[3], const double h[3], int ng,
                                int cell[8], double w[8])
{
  int j0[3], j1[3];
  double f[3];
  for (int d = 0; d < 3; d++) cic_1d((x[d] - lo[d]) / h[d], ng, j0[d], j1[d], f[d]);
  int n = 0;
  for (int a = 0; a < 2; a++) {
    const int ix = a ? j1[0] : j0[0];
    const double wx = a ? f[0] : 1.0 - f[0];
    for (int b = 0; b < 2; b++) {
      const int iy = b ? j1[1] : j0[1];
      const double wy = b ? f[1] : 1.0 - f[1];
      for (int c = 0; c < 2; c++, n++) {
        cell[n] = (ix * ng + iy) * ng + (c ? j1[2] : j0[2]);
        w[n] = wx * wy * (c ? f[2] : 1.0 - f[2]);
      }
    }
  }
}

// What a particle of mass m and velocity v puts on the grid, relative to the centre-of-mass
// velocity vcm: q = (m, m dv) with dv = v - vcm; and its m^2 |dv|^2 (the noise level of the
// momentum modes) and kinetic energy m |dv|^2 / 2.
SPHEROCYL_INLINE void mode_charges(double m, const double v[3], const double vcm[3], double q[4],
                                   double &m2v2, double &ke)
{
  const double dv[3] = {v[0] - vcm[0], v[1] - vcm[1], v[2] - vcm[2]};
  const double dv2 = dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2];
  q[0] = m;
  q[1] = m * dv[0];
  q[2] = m * dv[1];
  q[3] = m * dv[2];
  m2v2 = m * m * dv2;
  ke = 0.5 * m * dv2;
}

// Signed wave number of FFT index i on an ng grid: 0, 1, ..., ng/2, -(ng/2 - 1), ..., -1.
SPHEROCYL_INLINE int signed_index(int i, int ng)
{
  return (2 * i <= ng) ? i : i - ng;
}

// CIC window of integer wave vector n on an ng^3 grid: prod_d sinc^2(pi n_d / ng).
SPHEROCYL_INLINE double cic_window(const int n[3], int ng)
{
  const double PI_ = 3.14159265358979323846;
  double w = 1.0;
  for (int d = 0; d < 3; d++) {
    if (n[d] == 0) continue;
    const double a = PI_ * n[d] / ng;
    const double s = sin(a) / a;
    w *= s * s;
  }
  return w;
}

// |j_par|^2 and |j_perp|^2 of a complex vector mode j = re + i im along direction n.
SPHEROCYL_INLINE void split_mode(const int n[3], const double re[3], const double im[3],
                                 double &par2, double &perp2)
{
  const double n2 = double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2];
  const double pr = (n[0] * re[0] + n[1] * re[1] + n[2] * re[2]);
  const double pi = (n[0] * im[0] + n[1] * im[1] + n[2] * im[2]);
  const double all = re[0] * re[0] + re[1] * re[1] + re[2] * re[2] + im[0] * im[0] +
      im[1] * im[1] + im[2] * im[2];
  par2 = (n2 > 0.0) ? (pr * pr + pi * pi) / n2 : 0.0;
  perp2 = all - par2;
  if (perp2 < 0.0) perp2 = 0.0;
}

}    // namespace SpherocylKernel

#endif
