// Random unit vectors for the unit tests of the header kernels.
#ifndef SPHEROCYL_TEST_RANDOM_UNIT_H
#define SPHEROCYL_TEST_RANDOM_UNIT_H

#include "spherocyl_math.h"

#include <cmath>
#include <random>

namespace SpherocylTest {

// uniform on the unit sphere (normalised Gaussian triple; near-zero draws are redrawn)
inline void random_unit(std::mt19937_64 &rng, double a[3])
{
  std::normal_distribution<double> g(0.0, 1.0);
  double n2 = 0.0;
  do {
    for (int k = 0; k < 3; k++) a[k] = g(rng);
    n2 = SpherocylKernel::dot3(a, a);
  } while (n2 < 1e-6);
  for (int k = 0; k < 3; k++) a[k] /= std::sqrt(n2);
}

}    // namespace SpherocylTest

#endif
