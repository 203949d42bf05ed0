/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

// The contact coefficients "kn K en E [kt KT] [gammat G] [mu MU]" as pair_coeff
// spherocyl/hooke and fix wall/spherocyl read them: one parser, one set of messages.

#ifndef LMP_SPHEROCYL_COEFFS_H
#define LMP_SPHEROCYL_COEFFS_H

#include "spherocyl_contact_model.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class LAMMPS;

namespace SpherocylCoeffs {

  // kn, en, kt, gammat or mu
  bool is_keyword(const std::string &word);

  // keyword/value words; errors (error->all) name `command`, e.g. "pair_coeff
  // spherocyl/hooke" or "fix wall/spherocyl"
  SpherocylKernel::ContactCoeffs parse(LAMMPS *lmp, const std::vector<std::string> &words,
                                       const std::string &command);

}    // namespace SpherocylCoeffs
}    // namespace LAMMPS_NS

#endif
