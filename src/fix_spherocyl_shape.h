/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(spherocyl/shape,FixSpherocylShape);
// clang-format on
#else

#ifndef LMP_FIX_SPHEROCYL_SHAPE_H
#define LMP_FIX_SPHEROCYL_SHAPE_H

#include "fix.h"

#include <memory>

namespace LAMMPS_NS {

// fix ID group spherocyl/shape type T diameter D length L density RHO
//     [orient random|axis ax ay az] [seed S]
// Gives the atoms that fix pour / fix deposit insert during a run (new atom IDs) of type T in
// the group a rod shape, mass and orientation, in pre_exchange of the step they appear: before
// that step's exchange and borders, so ghosts carry the rod shape from the first force call.
class FixSpherocylShape : public Fix {
 public:
  FixSpherocylShape(class LAMMPS *, int, char **);
  ~FixSpherocylShape() override;
  int setmask() override;
  void init() override;
  void pre_exchange() override;
  double compute_scalar() override;

  int shape_type() const { return itype; }
  double shape_length() const { return len; }
  double shape_extent() const { return 0.5 * len + 0.5 * diameter; }

 protected:
  class AtomVecSpherocyl *avec;
  int itype, seed;
  double diameter, len, rho;
  bool random_orient;
  double qfixed[4];
  tagint maxtag_seen;
  bigint nshaped_local;
  std::unique_ptr<class RanPark> random;

  tagint max_tag() const;
  void check_insert_order();
  void check_pair_cutoff();
};

}    // namespace LAMMPS_NS

#endif
#endif
