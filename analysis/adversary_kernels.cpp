#include "analysis/adversary_kernels.h"

#include <cmath>
#include <limits>

namespace pushcert::kernels {

// Each kernel is built for AVX2/FMA and for the baseline; the loader picks one.
#define PUSHCERT_CLONES __attribute__((target_clones("arch=haswell", "default")))

PUSHCERT_CLONES
void unit_wrenches(const double* x, const double* y, std::size_t n, double vx, double vy, double w, double* gx,
                   double* gy, double* gm) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    const double ux = vx - w * y[j], uy = vy + w * x[j];
    const double l2 = ux * ux + uy * uy;
    // u = 0 (the rotation center): 0 * 1e150 = 0, the zero force.
    const double inv = 1 / std::sqrt(l2 > 1e-300 ? l2 : 1e-300);
    gx[j] = ux * inv;
    gy[j] = uy * inv;
    gm[j] = x[j] * gy[j] - y[j] * gx[j];
  }
}

PUSHCERT_CLONES
double price_costs(const double* c, const double* x, const double* y, std::size_t n, double l0, double l1,
                   double l2, double* r) {
  double mn = std::numeric_limits<double>::infinity();
#pragma omp simd reduction(min : mn)
  for (std::size_t j = 0; j < n; ++j) {
    const double rc = c[j] - l0 - l1 * x[j] - l2 * y[j];
    r[j] = rc;
    mn = rc < mn ? rc : mn;
  }
  return mn;
}

PUSHCERT_CLONES
double price_wrenches(const double* gx, const double* gy, const double* gm, double n0, double n1, double n2,
                      const double* x, const double* y, std::size_t n, double l0, double l1, double l2, double* r) {
  double mn = std::numeric_limits<double>::infinity();
#pragma omp simd reduction(min : mn)
  for (std::size_t j = 0; j < n; ++j) {
    const double rc = n0 * gx[j] + n1 * gy[j] + n2 * gm[j] - l0 - l1 * x[j] - l2 * y[j];
    r[j] = rc;
    mn = rc < mn ? rc : mn;
  }
  return mn;
}

}  // namespace pushcert::kernels
