/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(temp/spherocyl/kk,ComputeTempSpherocylKokkos<LMPDeviceType>);
ComputeStyle(temp/spherocyl/kk/device,ComputeTempSpherocylKokkos<LMPDeviceType>);
ComputeStyle(temp/spherocyl/kk/host,ComputeTempSpherocylKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_COMPUTE_TEMP_SPHEROCYL_KOKKOS_H
#define LMP_COMPUTE_TEMP_SPHEROCYL_KOKKOS_H

#include "compute_temp_spherocyl.h"
#include "kokkos_type.h"

namespace LAMMPS_NS {

// compute temp/spherocyl: the scalar (used every step by thermostats and thermo) is a device
// reduction of SpherocylKernel::rotation_energy2 and m v^2; the kinetic energy tensor (output
// only) is the CPU compute's, after a host sync.
template <class DeviceType> class ComputeTempSpherocylKokkos : public ComputeTempSpherocyl {
 public:
  typedef DeviceType device_type;
  ComputeTempSpherocylKokkos(class LAMMPS *, int, char **);
  double compute_scalar() override;
  void compute_vector() override;

  // public: it holds an extended device lambda
  double sum_kokkos();
};

}    // namespace LAMMPS_NS

#endif
#endif
