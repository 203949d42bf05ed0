/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(spherocyl/create,SpherocylCreate);
// clang-format on
#else

#ifndef LMP_SPHEROCYL_CREATE_H
#define LMP_SPHEROCYL_CREATE_H

#include "command.h"

namespace LAMMPS_NS {

// spherocyl/create N type T region ID|NULL seed S diameter D length L density RHO
//                  [orient random|axis ax ay az] [maxtries M]
// Random sequential insertion of N rods with no overlap of their bodies (axis-segment
// distance >= r_i + r_j) against all atoms already there and each other, periodic images
// included, each rod wholly inside the region. Every rank runs the same insertion on the same
// data, so the result does not depend on the number of ranks.
class SpherocylCreate : public Command {
 public:
  SpherocylCreate(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
