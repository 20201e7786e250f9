#include "analysis/adversary/kernels.h"

#include <cmath>
#include <limits>

namespace pushcert::kernels {

// Each kernel is built for x86-64-v3 (AVX2, FMA) and for the baseline; the loader picks
// one by the CPU's features. (Not "arch=haswell": that clone is chosen by CPU model, so
// an AMD EPYC, which has every Haswell feature, ran the baseline clone.)
// Other architectures get one build for their baseline, and so does a ThreadSanitizer
// build (its instrumented ifunc resolvers would run before the sanitizer's runtime).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
#define PUSHCERT_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))

const char* variant() {
  // The resolver of target_clones("arch=x86-64-v3") makes this same test.
  __builtin_cpu_init();
  return __builtin_cpu_supports("x86-64-v3") ? "x86-64-v3 (AVX2, FMA)" : "baseline (SSE2)";
}
#else
#define PUSHCERT_CLONES

const char* variant() { return "baseline (no clones on this architecture or compiler)"; }
#endif

namespace {

// The unit-mass wrench (u/|u|, p x u/|u|) of the point p = (x, y) under the twist
// (vx, vy, w), u = (vx - w y, vy + w x). At the rotation center (u = 0): 0 * 1e150 = 0,
// the zero force. Inlined into every kernel (and each clone) so the loops vectorise.
[[gnu::always_inline]] inline void unit_wrench(double x, double y, double vx, double vy, double w, double& gx,
                                               double& gy, double& gm) {
  const double ux = vx - w * y, uy = vy + w * x;
  const double l2 = ux * ux + uy * uy;
  const double inv = 1 / std::sqrt(l2 > 1e-300 ? l2 : 1e-300);
  gx = ux * inv;
  gy = uy * inv;
  gm = x * gy - y * gx;
}

// A facet's reduced cost n . g - l0 - l1 x - l2 y at the point (x, y) with wrench g.
[[gnu::always_inline]] inline double reduced_cost(const double n[3], const double l[3], double gx, double gy,
                                                  double gm, double x, double y) {
  return n[0] * gx + n[1] * gy + n[2] * gm - l[0] - l[1] * x - l[2] * y;
}

}  // namespace

PUSHCERT_CLONES
void unit_wrenches(const double* x, const double* y, std::size_t n, double vx, double vy, double w, double* gx,
                   double* gy, double* gm) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) unit_wrench(x[j], y[j], vx, vy, w, gx[j], gy[j], gm[j]);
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
  const double nrm[3] = {n0, n1, n2}, dual[3] = {l0, l1, l2};
  double mn = std::numeric_limits<double>::infinity();
#pragma omp simd reduction(min : mn)
  for (std::size_t j = 0; j < n; ++j) {
    const double rc = reduced_cost(nrm, dual, gx[j], gy[j], gm[j], x[j], y[j]);
    r[j] = rc;
    mn = rc < mn ? rc : mn;
  }
  return mn;
}

PUSHCERT_CLONES
void price_four_facets(const double* x, const double* y, std::size_t n, double vx, double vy, double w,
                       const double nrm_in[4][3], const double dual_in[4][3], double mn[4]) {
  // Local copies: loop invariants the compiler keeps in registers.
  double nrm[4][3], dual[4][3];
  for (int q = 0; q < 4; ++q)
    for (int t = 0; t < 3; ++t) {
      nrm[q][t] = nrm_in[q][t];
      dual[q][t] = dual_in[q][t];
    }
  double m0 = std::numeric_limits<double>::infinity(), m1 = m0, m2 = m0, m3 = m0;
#pragma omp simd reduction(min : m0, m1, m2, m3)
  for (std::size_t j = 0; j < n; ++j) {
    double gx, gy, gm;
    unit_wrench(x[j], y[j], vx, vy, w, gx, gy, gm);
    const double r0 = reduced_cost(nrm[0], dual[0], gx, gy, gm, x[j], y[j]);
    const double r1 = reduced_cost(nrm[1], dual[1], gx, gy, gm, x[j], y[j]);
    const double r2 = reduced_cost(nrm[2], dual[2], gx, gy, gm, x[j], y[j]);
    const double r3 = reduced_cost(nrm[3], dual[3], gx, gy, gm, x[j], y[j]);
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

PUSHCERT_CLONES
void reduced_costs(const double* x, const double* y, std::size_t n, double vx, double vy, double w,
                   const double nrm_in[3], const double dual_in[3], double* r) {
  const double nrm[3] = {nrm_in[0], nrm_in[1], nrm_in[2]}, dual[3] = {dual_in[0], dual_in[1], dual_in[2]};
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    double gx, gy, gm;
    unit_wrench(x[j], y[j], vx, vy, w, gx, gy, gm);
    r[j] = reduced_cost(nrm, dual, gx, gy, gm, x[j], y[j]);
  }
}

PUSHCERT_CLONES
double price_one_facet(const double* x, const double* y, std::size_t n, double vx, double vy, double w,
                       const double nrm_in[3], const double dual_in[3]) {
  const double nrm[3] = {nrm_in[0], nrm_in[1], nrm_in[2]}, dual[3] = {dual_in[0], dual_in[1], dual_in[2]};
  double mn = std::numeric_limits<double>::infinity();
#pragma omp simd reduction(min : mn)
  for (std::size_t j = 0; j < n; ++j) {
    double gx, gy, gm;
    unit_wrench(x[j], y[j], vx, vy, w, gx, gy, gm);
    const double r = reduced_cost(nrm, dual, gx, gy, gm, x[j], y[j]);
    mn = r < mn ? r : mn;
  }
  return mn;
}

PUSHCERT_CLONES
void box_bounds_four(const double* px, const double* py, const double* hx, const double* hy, const double* hr,
                     std::size_t nb, double vx, double vy, double w, const double nrm[4][3], const double dual[4][3],
                     double* out) {
  const double inf = std::numeric_limits<double>::infinity();
  if (w == 0) {
    // A translation: the cost n . g is affine in the point, g = (ex, ey, x ey - y ex).
    const double len = std::sqrt(vx * vx + vy * vy);
    for (int q = 0; q < 4; ++q) {
      double* o = out + static_cast<std::size_t>(q) * nb;
      if (!(len > 0)) {
        for (std::size_t b = 0; b < nb; ++b) o[b] = -inf;
        continue;
      }
      const double ex = vx / len, ey = vy / len;
      const double n0 = nrm[q][0], n1 = nrm[q][1], n2 = nrm[q][2];
      const double l0 = dual[q][0], l1 = dual[q][1], l2 = dual[q][2];
      const double gx = n2 * ey - l1, gy = -n2 * ex - l2;
#pragma omp simd
      for (std::size_t b = 0; b < nb; ++b) {
        const double fp = n0 * ex + n1 * ey + n2 * (px[b] * ey - py[b] * ex);
        const double rp = fp - l0 - l1 * px[b] - l2 * py[b];
        const double first = std::abs(gx) * hx[b] + std::abs(gy) * hy[b];
        const double margin =
            1e-12 * (1 + std::abs(fp) + std::abs(l0) + std::abs(l1 * px[b]) + std::abs(l2 * py[b])) + 1e-9 * first;
        o[b] = rp - first - margin;
      }
    }
    return;
  }
  // Rotation center c, sense s, d = x - c = rho e: g = s (-ey, ex, x . e), and
  // n . g = s n2 rho + b . e with b = s (n1 + n2 cx, n2 cy - n0); gradient
  // s n2 e + (b - (b . e) e) / rho, Hessian norm <= |n2| / rho + 2 |b| / rho^2.
  // The box geometry (e, 1/rho, the curvature factors) is computed once per box and
  // shared by the four facets.
  const double s = w > 0 ? 1 : -1;
  const double cx = -vy / w, cy = vx / w;
  double n0[4], n1[4], n2[4], l0[4], l1[4], l2[4], bx[4], by[4], bn[4], an2[4];
  for (int q = 0; q < 4; ++q) {
    n0[q] = nrm[q][0];
    n1[q] = nrm[q][1];
    n2[q] = nrm[q][2];
    l0[q] = dual[q][0];
    l1[q] = dual[q][1];
    l2[q] = dual[q][2];
    bx[q] = s * (n1[q] + n2[q] * cx);
    by[q] = s * (n2[q] * cy - n0[q]);
    bn[q] = std::sqrt(bx[q] * bx[q] + by[q] * by[q]);
    an2[q] = std::abs(n2[q]);
  }
  double* o0 = out;
  double* o1 = out + nb;
  double* o2 = out + 2 * nb;
  double* o3 = out + 3 * nb;
#pragma omp simd
  for (std::size_t b = 0; b < nb; ++b) {
    const double dx = px[b] - cx, dy = py[b] - cy;
    const double rho = std::sqrt(dx * dx + dy * dy);
    const double irho = 1 / (rho > 1e-300 ? rho : 1e-300);
    const double ex = dx * irho, ey = dy * irho;
    const double gxw = -s * ey, gyw = s * ex, gmw = s * (px[b] * ex + py[b] * ey);
    const double rmin = (rho - hr[b]) * (1 - 1e-12);
    const double ir = 1 / (rmin > 1e-300 ? rmin : 1e-300);
    const double hr2 = 0.5 * hr[b] * hr[b];
    const double apx = std::abs(px[b]), apy = std::abs(py[b]);
    double bound[4];
    for (int q = 0; q < 4; ++q) {
      const double fp = n0[q] * gxw + n1[q] * gyw + n2[q] * gmw;
      const double rp = fp - l0[q] - l1[q] * px[b] - l2[q] * py[b];
      const double be = bx[q] * ex + by[q] * ey;
      const double gx = s * n2[q] * ex + (bx[q] - be * ex) * irho - l1[q];
      const double gy = s * n2[q] * ey + (by[q] - be * ey) * irho - l2[q];
      const double M = an2[q] * ir + 2 * bn[q] * ir * ir;
      const double first = std::abs(gx) * hx[b] + std::abs(gy) * hy[b];
      const double second = M * hr2;
      const double margin = 1e-12 * (1 + std::abs(fp) + std::abs(l0[q]) + std::abs(l1[q]) * apx +
                                     std::abs(l2[q]) * apy) +
                            1e-9 * (first + second);
      const double v = rp - first - second - margin;
      bound[q] = rmin > 0 && v == v ? v : -inf;
    }
    o0[b] = bound[0];
    o1[b] = bound[1];
    o2[b] = bound[2];
    o3[b] = bound[3];
  }
}

PUSHCERT_CLONES
std::size_t collect_below(const double* r, std::size_t n, double keep, double mn, std::size_t* out,
                          std::size_t max_out, std::size_t* first_min) {
  constexpr std::size_t kChunk = 16;
  std::size_t count = 0;
  *first_min = std::numeric_limits<std::size_t>::max();
  for (std::size_t j0 = 0; j0 < n; j0 += kChunk) {
    const std::size_t end = j0 + kChunk < n ? j0 + kChunk : n;
    double m = std::numeric_limits<double>::infinity();
#pragma omp simd reduction(min : m)
    for (std::size_t j = j0; j < end; ++j) m = r[j] < m ? r[j] : m;
    if (!(m < keep)) continue;
    for (std::size_t j = j0; j < end; ++j) {
      if (!(r[j] < keep)) continue;
      if (r[j] == mn && *first_min == std::numeric_limits<std::size_t>::max()) *first_min = j;
      if (count < max_out) out[count++] = j;
    }
  }
  return count;
}

}  // namespace pushcert::kernels
