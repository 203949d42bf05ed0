/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// Kernels of compute hcs/modes: cloud-in-cell assignment to a periodic grid, its window
// function, and the split of a Fourier momentum mode into longitudinal and transverse parts.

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
