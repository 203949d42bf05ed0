/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(spherocyl/order,ComputeSpherocylOrder);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHEROCYL_ORDER_H
#define LMP_COMPUTE_SPHEROCYL_ORDER_H

#include "compute.h"

namespace LAMMPS_NS {

// Nematic order tensor Q = < 3/2 a a - 1/2 I > over the rods (length > 0) of the group.
// Scalar: S, the largest eigenvalue. Vector: S, director (3), Q_xx Q_yy Q_zz Q_xy Q_xz Q_yz,
// number of rods. Per-atom (keyword atom yes): P2(a . n) = (3 (a . n)^2 - 1) / 2.
class ComputeSpherocylOrder : public Compute {
 public:
  ComputeSpherocylOrder(class LAMMPS *, int, char **);
  ~ComputeSpherocylOrder() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;
  void compute_peratom() override;
  double memory_usage() override;

  static constexpr int SIZE_VECTOR = 11;

 protected:
  class AtomVecSpherocyl *avec;
  double *p2;
  int nmax;

  void order_tensor();
};

}    // namespace LAMMPS_NS

#endif
#endif
