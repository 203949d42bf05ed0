// Helpers for tests that drive LAMMPS (with the SPHEROCYL styles) through its C++ API.
#ifndef SPHEROCYL_LAMMPS_FIXTURE_H
#define SPHEROCYL_LAMMPS_FIXTURE_H

#include "atom.h"
#include "lammps.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace SpherocylTest {

// One LAMMPS instance with screen and log output off (SPHEROCYL_TEST_VERBOSE=1 shows them).
class Lammps {
 public:
  Lammps();
  ~Lammps();
  Lammps(const Lammps &) = delete;
  Lammps &operator=(const Lammps &) = delete;

  void cmd(const std::string &line);
  void cmds(const std::vector<std::string> &lines);
  void file(const std::string &path);
  // Runs the command and returns the LAMMPS error message it raised ("" if none).
  std::string error_of(const std::string &line);
  std::string error_of(const std::vector<std::string> &lines);

  double thermo(const std::string &expr);                 // an equal-style formula, now (e.g. "ke")
  double variable(const std::string &name);               // an equal-style variable, now
  double compute_scalar(const std::string &id);

  LAMMPS_NS::LAMMPS *lmp() { return lmp_; }
  LAMMPS_NS::Atom *atom() { return lmp_->atom; }
  int index_of(int tag);                                    // local index of atom tag
  double *length();                                         // per-atom rod lengths
  // the leap-frog state of fix nve/fincham in the atom style (see AtomVecSpherocyl)
  double **fincham_half();
  double **fincham_full();

 private:
  LAMMPS_NS::LAMMPS *lmp_;
};

// Per-atom state by tag, for comparisons between runs.
struct AtomState {
  std::array<double, 3> x, v, omega;
  std::array<double, 4> quat;
  double radius, length, rmass;
};
std::map<int, AtomState> snapshot(Lammps &l);
// Largest difference between the per-atom states of two runs, atoms matched by tag:
// positions, velocities, quaternions, and angular velocities over omega_scale (their size).
double max_state_difference(Lammps &a, Lammps &b, double omega_scale = 1.0);

// Registers the test-only fix style "test/torque" in this instance. It adds a per-atom torque
// in post_force (and at setup): "fix ID group test/torque const Tx Ty Tz" (space frame) or
// "fix ID group test/torque align kappa" (kappa a x z, turns each rod axis a towards z).
void register_test_torque(Lammps &l);

// Temporary file path in the test's working directory.
std::string temp_path(const std::string &name);
// Writes text to a file.
void write_file(const std::string &path, const std::string &text);

}    // namespace SpherocylTest

#endif
