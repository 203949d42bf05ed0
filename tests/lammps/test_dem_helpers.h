// Helpers for the insertion, shaping and order tests: the rods of a (one-rank) LAMMPS instance,
// the smallest surface gap over all pairs (segment kernel, periodic images), the largest
// eigenvalue of an order tensor (closed form, independent of LAMMPS's Jacobi solver) and the
// distribution of S for isotropic axes by Monte Carlo.
#ifndef SPHEROCYL_TEST_DEM_HELPERS_H
#define SPHEROCYL_TEST_DEM_HELPERS_H

#include "lammps_fixture.h"

#include "domain.h"
#include "spherocyl_math.h"
#include "spherocyl_segment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace SpherocylTest {

#define EXPECT_HAS(err, text) EXPECT_NE((err).find(text), std::string::npos) << "error: " << (err)

struct RodRec {
  int tag, type;
  double x[3], a[3], q[4];
  double h, r, m;
};

inline std::vector<RodRec> rods_of(Lammps &l)
{
  std::vector<RodRec> out;
  auto *at = l.atom();
  const double *len = l.length();
  for (int i = 0; i < at->nlocal; i++) {
    RodRec r{};
    r.tag = static_cast<int>(at->tag[i]);
    r.type = at->type[i];
    for (int k = 0; k < 3; k++) r.x[k] = at->x[i][k];
    for (int k = 0; k < 4; k++) r.q[k] = at->quat[i][k];
    SpherocylKernel::quat_to_axis(r.q, r.a);
    r.h = 0.5 * len[i];
    r.r = at->radius[i];
    r.m = at->rmass[i];
    out.push_back(r);
  }
  std::sort(out.begin(), out.end(), [](const RodRec &a, const RodRec &b) { return a.tag < b.tag; });
  return out;
}

// min over images of the axis-segment distance of rods i and j, minus r_i + r_j
inline double pair_gap(const RodRec &ri, const RodRec &rj, const double *prd, const int *periodic)
{
  double best = 1.0e300;
  for (int ix = -1; ix <= 1; ix++)
    for (int iy = -1; iy <= 1; iy++)
      for (int iz = -1; iz <= 1; iz++) {
        const int img[3] = {ix, iy, iz};
        bool ok = true;
        double xj[3];
        for (int d = 0; d < 3; d++) {
          if (img[d] != 0 && !periodic[d]) ok = false;
          xj[d] = rj.x[d] + img[d] * prd[d];
        }
        if (!ok) continue;
        double pi[3], pj[3], dp[3];
        const double d2 =
            SpherocylKernel::segment_closest_points(ri.x, ri.a, ri.h, xj, rj.a, rj.h, pi, pj, dp);
        best = std::min(best, std::sqrt(d2));
      }
  return best - (ri.r + rj.r);
}

// smallest gap over all pairs (O(N^2)); ij receives the tags of the worst pair
inline double min_gap_all_pairs(Lammps &l, const std::vector<RodRec> &rods, int ij[2] = nullptr)
{
  const double *prd = l.lmp()->domain->prd;
  const int *periodic = l.lmp()->domain->periodicity;
  double worst = 1.0e300;
  for (std::size_t i = 0; i < rods.size(); i++)
    for (std::size_t j = i + 1; j < rods.size(); j++) {
      const double g = pair_gap(rods[i], rods[j], prd, periodic);
      if (g < worst) {
        worst = g;
        if (ij) {
          ij[0] = rods[i].tag;
          ij[1] = rods[j].tag;
        }
      }
    }
  return worst;
}

// Q = <3/2 a a - 1/2 I> as xx yy zz xy xz yz
inline void order_tensor(const std::vector<std::array<double, 3>> &axes, double q[6])
{
  double s[6] = {0, 0, 0, 0, 0, 0};
  for (const auto &a : axes) {
    s[0] += a[0] * a[0];
    s[1] += a[1] * a[1];
    s[2] += a[2] * a[2];
    s[3] += a[0] * a[1];
    s[4] += a[0] * a[2];
    s[5] += a[1] * a[2];
  }
  const double f = 1.5 / axes.size();
  for (int k = 0; k < 6; k++) q[k] = f * s[k] - (k < 3 ? 0.5 : 0.0);
}

// largest eigenvalue of a symmetric 3x3 matrix (xx yy zz xy xz yz), closed form
inline double largest_eigenvalue(const double m[6])
{
  const double p1 = m[3] * m[3] + m[4] * m[4] + m[5] * m[5];
  const double tr = (m[0] + m[1] + m[2]) / 3.0;
  const double p2 = (m[0] - tr) * (m[0] - tr) + (m[1] - tr) * (m[1] - tr) +
      (m[2] - tr) * (m[2] - tr) + 2.0 * p1;
  if (p2 <= 0.0) return tr;
  const double p = std::sqrt(p2 / 6.0);
  const double b0 = (m[0] - tr) / p, b1 = (m[1] - tr) / p, b2 = (m[2] - tr) / p;
  const double b3 = m[3] / p, b4 = m[4] / p, b5 = m[5] / p;
  const double det = b0 * (b1 * b2 - b5 * b5) - b3 * (b3 * b2 - b5 * b4) + b4 * (b3 * b5 - b1 * b4);
  const double r = std::max(-1.0, std::min(1.0, 0.5 * det));
  return tr + 2.0 * p * std::cos(std::acos(r) / 3.0);
}

// S of n isotropic unit vectors: mean, standard deviation and the largest of `samples` draws
struct SStats {
  double mean, sd, max;
};
inline SStats isotropic_S(int n, int samples, unsigned seed)
{
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> s(samples);
  std::vector<std::array<double, 3>> axes(n);
  for (int k = 0; k < samples; k++) {
    for (auto &a : axes) {
      double v[3] = {g(gen), g(gen), g(gen)};
      const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      a = {v[0] / nv, v[1] / nv, v[2] / nv};
    }
    double q[6];
    order_tensor(axes, q);
    s[k] = largest_eigenvalue(q);
  }
  double mean = 0.0, var = 0.0;
  for (double v : s) mean += v;
  mean /= samples;
  for (double v : s) var += (v - mean) * (v - mean);
  var /= samples - 1;
  return {mean, std::sqrt(var), *std::max_element(s.begin(), s.end())};
}

}    // namespace SpherocylTest

#endif
