/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(spherocyl/set,SpherocylSet);
// clang-format on
#else

#ifndef LMP_SPHEROCYL_SET_H
#define LMP_SPHEROCYL_SET_H

#include "command.h"

namespace LAMMPS_NS {

// spherocyl/set group-ID keyword value ...
// Sets diameter, length and density together (mass from the spherocylinder volume) and the
// orientation of rods made by create_atoms; LAMMPS's set command would compute sphere masses.
class SpherocylSet : public Command {
 public:
  SpherocylSet(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
