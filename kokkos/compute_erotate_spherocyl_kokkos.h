/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(erotate/spherocyl/kk,ComputeERotateSpherocylKokkos<LMPDeviceType>);
ComputeStyle(erotate/spherocyl/kk/device,ComputeERotateSpherocylKokkos<LMPDeviceType>);
ComputeStyle(erotate/spherocyl/kk/host,ComputeERotateSpherocylKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_COMPUTE_EROTATE_SPHEROCYL_KOKKOS_H
#define LMP_COMPUTE_EROTATE_SPHEROCYL_KOKKOS_H

#include "compute_erotate_spherocyl.h"
#include "kokkos_type.h"

namespace LAMMPS_NS {

// compute erotate/spherocyl as one device reduction of SpherocylKernel::rotation_energy2
template <class DeviceType> class ComputeERotateSpherocylKokkos : public ComputeERotateSpherocyl {
 public:
  typedef DeviceType device_type;
  ComputeERotateSpherocylKokkos(class LAMMPS *, int, char **);
  double compute_scalar() override;
  void compute_vector() override;

  // public: it holds an extended device lambda
  void sum_energies_kokkos(double &tumble, double &spin);
};

}    // namespace LAMMPS_NS

#endif
#endif
