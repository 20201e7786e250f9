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

namespace pushcert::kernels {

PUSHCERT_CLONES
void price_four_facets(const double* x, const double* y, std::size_t n, double vx, double vy, double w,
                       const double nrm[4][3], const double dual[4][3], double mn[4]) {
  const double a0 = nrm[0][0], b0 = nrm[0][1], c0 = nrm[0][2], p0 = dual[0][0], q0 = dual[0][1], s0 = dual[0][2];
  const double a1 = nrm[1][0], b1 = nrm[1][1], c1 = nrm[1][2], p1 = dual[1][0], q1 = dual[1][1], s1 = dual[1][2];
  const double a2 = nrm[2][0], b2 = nrm[2][1], c2 = nrm[2][2], p2 = dual[2][0], q2 = dual[2][1], s2 = dual[2][2];
  const double a3 = nrm[3][0], b3 = nrm[3][1], c3 = nrm[3][2], p3 = dual[3][0], q3 = dual[3][1], s3 = dual[3][2];
  double m0 = std::numeric_limits<double>::infinity(), m1 = m0, m2 = m0, m3 = m0;
#pragma omp simd reduction(min : m0, m1, m2, m3)
  for (std::size_t j = 0; j < n; ++j) {
    const double ux = vx - w * y[j], uy = vy + w * x[j];
    const double l2 = ux * ux + uy * uy;
    const double inv = 1 / std::sqrt(l2 > 1e-300 ? l2 : 1e-300);
    const double gx = ux * inv, gy = uy * inv, gm = x[j] * gy - y[j] * gx;
    const double r0 = a0 * gx + b0 * gy + c0 * gm - p0 - q0 * x[j] - s0 * y[j];
    const double r1 = a1 * gx + b1 * gy + c1 * gm - p1 - q1 * x[j] - s1 * y[j];
    const double r2 = a2 * gx + b2 * gy + c2 * gm - p2 - q2 * x[j] - s2 * y[j];
    const double r3 = a3 * gx + b3 * gy + c3 * gm - p3 - q3 * x[j] - s3 * y[j];
    m0 = r0 < m0 ? r0 : m0;
    m1 = r1 < m1 ? r1 : m1;
    m2 = r2 < m2 ? r2 : m2;
    m3 = r3 < m3 ? r3 : m3;
  }
  mn[0] = m0;
  mn[1] = m1;
  mn[2] = m2;
  mn[3] = m3;
}

}  // namespace pushcert::kernels

namespace pushcert::kernels {

PUSHCERT_CLONES
void reduced_costs(const double* x, const double* y, std::size_t n, double vx, double vy, double w,
                   const double nrm[3], const double dual[3], double* r) {
  const double a = nrm[0], b = nrm[1], c = nrm[2], p = dual[0], q = dual[1], s = dual[2];
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    const double ux = vx - w * y[j], uy = vy + w * x[j];
    const double l2 = ux * ux + uy * uy;
    const double inv = 1 / std::sqrt(l2 > 1e-300 ? l2 : 1e-300);
    const double gx = ux * inv, gy = uy * inv, gm = x[j] * gy - y[j] * gx;
    r[j] = a * gx + b * gy + c * gm - p - q * x[j] - s * y[j];
  }
}

}  // namespace pushcert::kernels

namespace pushcert::kernels {

PUSHCERT_CLONES
double price_one_facet(const double* x, const double* y, std::size_t n, double vx, double vy, double w,
                       const double nrm[3], const double dual[3]) {
  const double a = nrm[0], b = nrm[1], c = nrm[2], p = dual[0], q = dual[1], s = dual[2];
  double mn = std::numeric_limits<double>::infinity();
#pragma omp simd reduction(min : mn)
  for (std::size_t j = 0; j < n; ++j) {
    const double ux = vx - w * y[j], uy = vy + w * x[j];
    const double l2 = ux * ux + uy * uy;
    const double inv = 1 / std::sqrt(l2 > 1e-300 ? l2 : 1e-300);
    const double gx = ux * inv, gy = uy * inv, gm = x[j] * gy - y[j] * gx;
    const double r = a * gx + b * gy + c * gm - p - q * x[j] - s * y[j];
    mn = r < mn ? r : mn;
  }
  return mn;
}

}  // namespace pushcert::kernels
