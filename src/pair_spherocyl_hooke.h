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
#include "spherocyl_contact_model.h"

#include <array>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// Linear spring-dashpot contacts of spherocylinders (atom_style spherocyl): normal force along
// the common normal of the closest points of the two axis segments, optional tangential
// spring with history and Coulomb limit. The physics is the per-contact kernel of
// spherocyl_contact_model.h; this class parses the model, loops over the neighbor list and
// keeps the contact statistics of compute contacts/spherocyl.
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
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

  // contact statistics for compute contacts/spherocyl: counted in every force call once a
  // compute asked for them (they need the contact history: a pair touching at the previous
  // step is not a new collision)
  void request_contact_stats(bool per_atom);
  // whether this step's force call must sum the contacts now: in setup, and on the steps
  // LAMMPS scheduled a contacts compute for (thermo, dumps, fix ave/*, fix halt and fix print
  // call addstep_compute, as for the energy tallies of compute pe)
  bool contact_sums_wanted();
  // this proc's totals: pairs in contact at the last force call, onsets since the pair
  // style began counting, sum of delta / mean cap radius over the contacts
  virtual SpherocylKernel::ContactStats contact_stats();
  // contacts of each owned atom at the last force call (nullptr unless per_atom was asked)
  virtual double *contact_counts();
  // the step of the last force call that summed the contacts now, the overlaps and the
  // per-atom counts (every call on the CPU; on /kk only the steps a compute is due)
  bigint contact_sums_step() const { return stats_step; }

  enum { DAMP_REDUCED = 0, DAMP_EFFECTIVE = 1 };

 protected:
  SpherocylKernel::ContactCoeffs **coeffs;    // per type pair
  double **cut;
  double *extent_type;    // max (length/2 + radius) of the atoms of each type

  int damping_mode;       // DAMP_REDUCED (paper) or DAMP_EFFECTIVE
  int limit_damping;      // 1: clip F_n >= 0
  double parallel_angle;  // near-parallel blend angle (degrees; 0: off)
  int timestep_check;     // 0: a time step above t_c/2 only warns
  int use_history;        // friction or contact statistics need fix neigh/history
  double dt;

  int stats_flag, stats_peratom;
  SpherocylKernel::ContactStats stats_now;    // last force call (contacts, overlap)
  bigint stats_step;                          // step of stats_now (-1: none yet)
  std::vector<class Compute *> stats_computes;    // the contacts/spherocyl computes
  double onsets_total;                        // since counting began
  double *contact_count;                      // per atom, owned and ghost
  int nmax_count;

  // the trimmed list (CPU), on two levels: the near pairs (axis segments closer than
  // r_i + r_j + trim_s at the rods' near references), the only ones the force loop computes,
  // are re-checked when a rod leaves its near reference by trim_s / 2; they are found among
  // the outer pairs (closer than r_i + r_j + trim_m at the outer references, taken by a check
  // of every listed pair), which are made again when a rod leaves its outer reference by
  // (trim_m - trim_s) / 2
  enum { TRIM_NO = 0, TRIM_YES = 1, TRIM_AUTO = 2 };
  int trim_mode;
  double trim_skin;        // < 0: the default margin (trim_margin)
  double trim_outer;       // < 0: the default outer margin (trim_outer_margin)
  double trim_s, trim_m;   // the near and outer margins now
  bool trimmed;            // this step loops over the trimmed list
  bool shapes_fixed = true;    // no fix adapt: sizes change only at neighbor list builds
  std::vector<int> pair_start;             // per ilist index: first entry in keep, near
  std::vector<int> near_count;             // per ilist index: its near pairs, near[...]
  struct NearPair {
    int jj;    // index in the row of the neighbor list
    int j;     // the list entry there (j and special bits)
  };
  std::vector<NearPair> near;              // row ii's near pairs from pair_start[ii] on
  struct FlatPair {
    int ii, jj, j;    // the row (ilist index) and NearPair
    float gap;        // pair_gap's (a copy: the force loop reads one array)
  };
  // all near pairs in list order, what the force loop reads (most rows of a gas have none)
  std::vector<FlatPair> near_flat, flat_next;    // flat_next: patch_near_flat's buffer
  // per ilist index, this step: a pair became near or apart (ROW_PAIRS: the row is collected
  // again), or a near pair was checked again (ROW_GAPS: its gap in near_flat is refreshed)
  enum : char { ROW_CLEAN = 0, ROW_GAPS = 1, ROW_PAIRS = 2 };
  std::vector<char> row_dirty;
  std::vector<int> dirty_rows;
  std::vector<char> keep;                  // per pair of the neighbor list: near or not
  // per pair: its near gap when last checked, the clearance at the two rods' near
  // references, rounded down
  std::vector<float> pair_gap;
  // how far each rod may have moved from its near reference: one bound for all rods
  // (drift_common) while they share a reference, else per rod (drift; on one proc with
  // images_fixed the owned rods' entries serve their ghosts)
  bool drift_per_rod = false;
  double drift_common = 0.0;
  std::vector<double> drift;
  double gap_skips = 0.0;                  // near pairs the force loop left out by their gap
  std::vector<int> outer_start;            // per rod: its outer pairs, from outer_start[a] on
  struct OuterEntry {
    int p, ii, other;    // the pair, its row (ilist index), the other rod
  };
  std::vector<OuterEntry> outer_pair;      // per entry
  std::vector<int> outer_row_start;        // per ilist index: first of its outer pairs in
  std::vector<int> outer_row_pair;         // outer_row_pair
  struct alignas(64) RodRef {    // a rod at its near reference, one cache line
    double x[3], axis[3], h, r;
  };
  std::vector<RodRef> refs;                // per owned and ghost rod
  static constexpr int ROW_FIELDS = 9;     // ref_distances2's arrays per pair (other rod, d^2)
  std::vector<double> row_scratch;
  std::vector<int> moved_list;             // rods farther than s / 2 (mark_moved), nmoved
  int nmoved = 0;
  std::vector<double> trim_x, trim_q;      // the near references' positions and quaternions
  std::vector<double> outer_x, outer_q;    // the outer references (common to all rods)
  std::array<double, 9> trim_box{};        // the box when the rods took a common reference
  std::array<double, 9> outer_box{};       // the box of the outer references
  bool refs_common;        // every rod's near reference is from the same step
  bool refs_outer;         // the near references are the outer ones (a check of every pair)
  bool images_fixed;       // one proc, the box of the list: each ghost moves with its rod
  std::vector<int> image_of;               // per ghost: the owned rod it is an image of
  std::vector<int> images_start, images;   // per owned rod: its ghosts, from images_start[i]
  std::array<double, 9> image_box{};       // the box when image_of was found
  double trim_hmax;        // largest half length, owned and ghost rods
  double trim_count[4];    // trims made, per TrimScope (extract: trim_new_list, ...)

  class FixDummy *fix_dummy;
  class FixNeighHistory *fix_history;
  class AtomVecSpherocyl *avec;
  int neighprev;

  void allocate();
  bool trim_needed(bool list_rebuilt);
  int rod_drifts(double half);
  enum TrimScope { TRIM_NEW_LIST, TRIM_ALL_PAIRS, TRIM_MOVED, TRIM_OUTER_PAIRS };
  void trim(TrimScope scope);
  // ref_distances2's results, in row_scratch: the others' half lengths, cap radii, d^2
  struct RefDistances {
    const double *hb, *rb, *d2;
    bool within(const RodRef &A, int k, double margin) const;
    double gap(const RodRef &A, int k) const;
  };
  template <class Other> RefDistances ref_distances2(int a, int n, Other other);
  void take_ref(int a);
  void take_refs();
  double common_bound(const std::vector<double> &x0, const std::vector<double> &q0,
                      const std::array<double, 9> &box) const;
  bool outer_left(int a) const;
  void index_outer_pairs();
  void find_images();
  void box_of(std::array<double, 9> &b) const;
  bool same_box(const std::array<double, 9> &b) const;
  double image_rounding() const;
  bool set_near(int p, int ii, bool is_near, double gap);
  void check_row(int ii);
  bool check_row_outer(int ii);
  void collect_row(int ii);
  void flatten_near();    // near_flat from the rows' near pairs
  void patch_near_flat();    // near_flat again for the rows in dirty_rows
  FlatPair flat_pair(int ii, const NearPair &n) const;
  double trim_margin() const;
  double trim_outer_margin(double s) const;
  template <class Fn> void for_each_pair(Fn fn);
  bool friction_anywhere() const;
  bool history_needed() const;
  void check_rods_fit_box();
  void check_extents() const;
  void extent_error(int i) const;
  void check_timestep();
  SpherocylKernel::ContactSettings contact_settings(int update_history) const;
  std::vector<std::string> read_parameter_set(const std::string &, const std::string &);
};

}    // namespace LAMMPS_NS

#endif
#endif
