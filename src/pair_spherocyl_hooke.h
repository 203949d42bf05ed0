/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(spherocyl/hooke,PairSpherocylHooke);
// clang-format on
#else

#ifndef LMP_PAIR_SPHEROCYL_HOOKE_H
#define LMP_PAIR_SPHEROCYL_HOOKE_H

#include "pair.h"
#include "spherocyl_contact.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// Linear spring-dashpot contacts of spherocylinders (atom_style spherocyl): normal force along
// the common normal of the closest points of the two axis segments, optional tangential
// spring with history and Coulomb limit. The physics is in spherocyl_contact.h.
class PairSpherocylHooke : public Pair {
 public:
  PairSpherocylHooke(class LAMMPS *);
  ~PairSpherocylHooke() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void reset_dt() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double memory_usage() override;

  enum { DAMP_REDUCED = 0, DAMP_EFFECTIVE = 1 };

 protected:
  void check_rods_fit_box();
  // per type pair: kn, en, kt, gammat, mu; gfac = gamma_n / sqrt(kn m) from en
  double **kn, **en, **kt, **gammat, **mu, **gfac, **cut;
  double *extent_type;    // max (length/2 + radius) of the atoms of each type

  int damping_mode;       // DAMP_REDUCED (paper) or DAMP_EFFECTIVE
  int limit_damping;      // 1: clip F_n >= 0
  int use_history;        // any type pair with kt > 0
  double dt;

  double **axis;          // space-frame rod axis of owned and ghost atoms
  int nmax_axis;

  class FixDummy *fix_dummy;
  class FixNeighHistory *fix_history;
  class AtomVecSpherocyl *avec;
  int neighprev;

  void allocate();
  void update_axes();
  void set_pair(int, int, double, double, double, double, double);
  void parse_coeff_keywords(const std::vector<std::string> &, double[5]);
  std::vector<std::string> read_parameter_set(const std::string &, const std::string &);
  double contact_gamma(int, int, int, int, const SpherocylKernel::ContactGeom &, const double *,
                       const double *);
  void pair_params(int, int, int, int, const SpherocylKernel::ContactGeom &, const double *,
                   const double *, int, SpherocylKernel::ContactParams &);
};

}    // namespace LAMMPS_NS

#endif
#endif
