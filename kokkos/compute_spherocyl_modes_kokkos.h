/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(hcs/modes/kk,ComputeSpherocylModesKokkos<LMPDeviceType>);
ComputeStyle(hcs/modes/kk/device,ComputeSpherocylModesKokkos<LMPDeviceType>);
ComputeStyle(hcs/modes/kk/host,ComputeSpherocylModesKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHEROCYL_MODES_KOKKOS_H
#define LMP_COMPUTE_SPHEROCYL_MODES_KOKKOS_H

#include "compute_spherocyl_modes.h"
#include "kokkos_type.h"

namespace LAMMPS_NS {

// compute hcs/modes with the per-atom work on the device: the group sums are device
// reductions and the cloud-in-cell grid is scattered with atomic adds into a device grid; the
// grid then goes to the host for the CPU compute's MPI sum, FFTW transforms and shell averages.
template <class DeviceType> class ComputeSpherocylModesKokkos : public ComputeSpherocylModes {
 public:
  typedef DeviceType device_type;
  ComputeSpherocylModesKokkos(class LAMMPS *, int, char **);
  double memory_usage() override;

  // public: they hold extended device lambdas
  void sum_group(double sums[5]) override;
  void bin_group(const double vcm[3], double sums[2]) override;

 private:
  Kokkos::View<double *, DeviceType> d_grid;    // NFIELD * ngrid^3, as ComputeSpherocylModes::grid
};

}    // namespace LAMMPS_NS

#endif
#endif
