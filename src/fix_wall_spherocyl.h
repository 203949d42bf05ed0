/* -*- c++ -*- ----------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/spherocyl,FixWallSpherocyl);
// clang-format on
#else

#ifndef LMP_FIX_WALL_SPHEROCYL_H
#define LMP_FIX_WALL_SPHEROCYL_H

#include "fix.h"
#include "spherocyl_wall.h"

#include <vector>

namespace LAMMPS_NS {

// fix ID group wall/spherocyl kn K en E [kt KT] [gammat G] [mu MU] wallstyle args keyword ...
// Walls for rods (atom_style spherocyl) with the contact model of pair spherocyl/hooke: the
// wall is an immovable body of infinite mass touching the closest point of each rod's axis
// segment (kernels in spherocyl_wall.h). Wall styles: x/y/zplane lo hi, zcylinder R, region ID.
// The tangential springs (kt > 0) are per-atom data of this fix, one per wall, which migrate
// with the atoms and go into restart files.
class FixWallSpherocyl : public Fix {
 public:
  FixWallSpherocyl(class LAMMPS *, int, char **);
  ~FixWallSpherocyl() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void reset_dt() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  enum { XPLANE = 0, YPLANE = 1, ZPLANE = 2, ZCYLINDER, REGION };
  // what post_force sums over the contacts: force of the rods on the walls (total), contacts,
  // force on the lower and the upper plane, spring energy; the global vector is the first 10
  // of them (planes) or the first 4
  static constexpr int NSUM = 11;
  static constexpr int SUM_CONTACTS = 3, SUM_LO = 4, SUM_HI = 7, SUM_ENERGY = 10;

 protected:
  class AtomVecSpherocyl *avec;
  SpherocylKernel::ContactCoeffs coeffs;
  int wallstyle;
  int has_lo, has_hi;     // planes: which of the two walls exist
  double lo, hi;          // plane positions (at the time origin of wiggle)
  double cylradius;
  char *idregion;
  class Region *region;
  int nsamples;           // region: intervals along the axis (0: about one per cap radius)

  int wiggle, wshear, motion_dim;
  double amplitude, period, omega_wiggle, vshear;
  bigint time_origin;

  int damping_mode;       // 0: rod mass (reduced), 1: effective mass at the contact point
  int limit_damping;
  int timestep_check;
  double dt;

  int use_history;        // kt > 0: per-atom tangential springs
  int nhist;              // history columns per atom
  double **history;

  double sums_local[NSUM], sums_all[NSUM];
  int sums_reduced;
  void reduce_sums();
  virtual void local_sums() {}    // /kk: bring this proc's sums from the device

  void parse_wall(int narg, char **arg, int &iarg);
  void parse_keywords(int narg, char **arg, int iarg);
  void check_timestep();
  SpherocylKernel::ContactSettings contact_settings() const;
  // position of the moving planes (lo, hi) and the wall velocity at this step
  void wall_motion(double &wlo, double &whi, double vwall[3]) const;
  SpherocylKernel::FixedWalls fixed_walls_now() const;
  void fixed_walls();
  void region_walls();
  void add_contact(int i, const SpherocylKernel::ContactResult &res, int sum_slot);

  // region walls: the closest sample of each wall face (region contact iwall) of one rod
  struct FaceHit {
    int iwall;
    double s, d, del[3];
  };
  std::vector<FaceHit> hits;
  std::vector<int> touching;
  // the springs of rod i: drop those of faces not in touching, return that of face iwall
  void region_keep_springs(int i);
  double *region_spring(int i, int iwall);
};

}    // namespace LAMMPS_NS

#endif
#endif
