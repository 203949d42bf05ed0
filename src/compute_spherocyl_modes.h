/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(hcs/modes,ComputeSpherocylModes);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHEROCYL_MODES_H
#define LMP_COMPUTE_SPHEROCYL_MODES_H

#include "compute.h"

namespace LAMMPS_NS {

// compute ID group hcs/modes Ngrid
// Bins mass and momentum density on a global Ngrid^3 grid (cloud in cell), Fourier transforms
// them with FFTW3 and reports the density structure factor and the longitudinal / transverse
// (vortex) momentum-mode energies, normalised by their values in a gas without spatial
// correlations, at the smallest wave number (vector) and per wave-number shell (array).
// Flags the end of homogeneous cooling (clustering, vortices).
class ComputeSpherocylModes : public Compute {
 public:
  ComputeSpherocylModes(class LAMMPS *, int, char **);
  ~ComputeSpherocylModes() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;
  double memory_usage() override;

  static constexpr int NFIELD = 4;    // mass, momentum x, y, z
  static constexpr int NCOL = 5;      // array columns: |k|, S, V_perp, V_par, modes

 protected:
  int ngrid, nshell;
  bigint ncell;
  double *grid;    // this rank's NFIELD * ngrid^3 grid, filled by bin_group()

  // The per-rank steps of an evaluation (the /kk variant runs them on the device):
  // sums[5] = mass, momentum x, y, z and sum of m^2 of this rank's group atoms
  virtual void sum_group(double sums[5]);
  // CIC grid of mass and momentum relative to vcm into grid; sums[2] = sum of m^2 |v - vcm|^2
  // and the kinetic energy relative to vcm
  virtual void bin_group(const double vcm[3], double sums[2]);

 private:
  double *gridall;    // NFIELD * ngrid^3, summed over ranks
  double *fft_in;     // real input of one transform
  void *fft_out;      // complex output, ngrid * ngrid * (ngrid/2 + 1)
  void *plan;
  double *shell_sum;    // per shell: weighted sums of |k|, S, V_perp, V_par, weight
  double *modes;        // per mode: |rho_k|^2, Re j_k, Im j_k

  void evaluate();
  void modes_from_grid(double mtot, double sum_m2, const double local[2]);
};

}    // namespace LAMMPS_NS

#endif
#endif
