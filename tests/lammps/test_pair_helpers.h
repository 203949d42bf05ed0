// Small helpers for the pair spherocyl/hooke tests: data files of a few rods and their setup.
#ifndef SPHEROCYL_TEST_PAIR_HELPERS_H
#define SPHEROCYL_TEST_PAIR_HELPERS_H

#include "lammps_fixture.h"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace SpherocylTest {

struct RodSpec {
  int type;
  double diameter, length, density;
  double x[3];
  double axis[3];    // rod direction (normalised here)
  double v[3];
  double w[3];
};

// unit quaternion (w, i, j, k) that turns the body z axis onto direction a
inline void quat_from_axis(const double a_in[3], double q[4])
{
  const double n = std::sqrt(a_in[0] * a_in[0] + a_in[1] * a_in[1] + a_in[2] * a_in[2]);
  const double a[3] = {a_in[0] / n, a_in[1] / n, a_in[2] / n};
  if (a[2] < -1.0 + 1e-12) {
    q[0] = 0.0;
    q[1] = 1.0;
    q[2] = q[3] = 0.0;
    return;
  }
  // q = (1 + z.a, z x a) normalised
  double w = 1.0 + a[2], x = -a[1], y = a[0], z = 0.0;
  const double m = std::sqrt(w * w + x * x + y * y + z * z);
  q[0] = w / m;
  q[1] = x / m;
  q[2] = y / m;
  q[3] = z / m;
}

inline std::string rods_data(const std::vector<RodSpec> &rods, double lo, double hi,
                             int ntypes = 1)
{
  std::ostringstream d;
  d.precision(17);
  d << "pair test data\n\n" << rods.size() << " atoms\n" << ntypes << " atom types\n\n";
  d << lo << " " << hi << " xlo xhi\n" << lo << " " << hi << " ylo yhi\n";
  d << lo << " " << hi << " zlo zhi\n\nAtoms # spherocyl\n\n";
  for (std::size_t n = 0; n < rods.size(); n++) {
    const RodSpec &r = rods[n];
    double q[4];
    quat_from_axis(r.axis, q);
    d << n + 1 << " " << r.type << " " << r.diameter << " " << r.length << " " << r.density << " "
      << r.x[0] << " " << r.x[1] << " " << r.x[2] << " " << q[0] << " " << q[1] << " " << q[2]
      << " " << q[3] << "\n";
  }
  d << "\nVelocities\n\n";
  for (std::size_t n = 0; n < rods.size(); n++) {
    const RodSpec &r = rods[n];
    d << n + 1 << " " << r.v[0] << " " << r.v[1] << " " << r.v[2] << " " << r.w[0] << " "
      << r.w[1] << " " << r.w[2] << "\n";
  }
  return d.str();
}

// units si, atom_style spherocyl, the rods read from a data file, pair style and coeffs
inline void setup_rods(Lammps &l, const std::vector<RodSpec> &rods,
                       const std::string &pair_style, const std::vector<std::string> &coeffs,
                       double lo = -1.0, double hi = 1.0, const std::string &boundary = "f f f",
                       int ntypes = 1)
{
  const std::string f = temp_path("rods.data");
  write_file(f, rods_data(rods, lo, hi, ntypes));
  l.cmds({"units si", "atom_style spherocyl", "atom_modify map array", "boundary " + boundary,
          "comm_modify vel yes", "read_data " + f, "pair_style " + pair_style});
  for (const auto &c : coeffs) l.cmd("pair_coeff " + c);
  l.cmds({"neighbor 0.005 bin", "neigh_modify delay 0 every 1 check yes"});
}

}    // namespace SpherocylTest

#endif
