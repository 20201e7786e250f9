#pragma once
// The adversary's double-precision inner loops, in their own translation unit so they
// can be compiled for vectorisation (no errno or trapping semantics for sqrt and
// division, no dynamic rounding modes: these loops are doubles only and never decide
// anything; see analysis/adversary/CMakeLists.txt). Internal to the discrete adversary and the LP.

#include <cstddef>

namespace pushcert::kernels {

/// The clone of these kernels the loader picks on this CPU: "x86-64-v3 (AVX2, FMA)" or
/// "baseline (SSE2)", or a baseline without clones off x86-64 GCC (for the benchmark's
/// report).
const char* variant();

/// Unit-mass pusher wrenches g_j = (u_j/|u_j|, p_j x u_j/|u_j|) of the points (x_j, y_j)
/// under the twist (vx, vy, w); a point at the rotation center gets 0.
void unit_wrenches(const double* x, const double* y, std::size_t n, double vx, double vy, double w, double* gx,
                   double* gy, double* gm);

/// r_j = c_j - l0 - l1 x_j - l2 y_j into r; returns min_j r_j.
double price_costs(const double* c, const double* x, const double* y, std::size_t n, double l0, double l1,
                   double l2, double* r);

/// The same with c_j = n0 gx_j + n1 gy_j + n2 gm_j.
double price_wrenches(const double* gx, const double* gy, const double* gm, double n0, double n1, double n2,
                      const double* x, const double* y, std::size_t n, double l0, double l1, double l2, double* r);

/// One pricing pass for four facets at once over all points, the wrenches computed on
/// the fly: mn[k] = min_j (nrm[k] . g_j - dual[k][0] - dual[k][1] x_j - dual[k][2] y_j).
void price_four_facets(const double* x, const double* y, std::size_t n, double vx, double vy, double w,
                       const double nrm[4][3], const double dual[4][3], double mn[4]);

/// The reduced costs of one facet over all points, wrenches on the fly, into r.
void reduced_costs(const double* x, const double* y, std::size_t n, double vx, double vy, double w,
                   const double nrm[3], const double dual[3], double* r);

/// min_j of the reduced costs of one facet over all points, wrenches on the fly.
double price_one_facet(const double* x, const double* y, std::size_t n, double vx, double vy, double w,
                       const double nrm[3], const double dual[3]);

/// Lower bounds of four facets' reduced costs over nb axis-parallel boxes (centers px,
/// py, half-widths hx, hy, hr = |(hx, hy)|) under the twist (vx, vy, w):
/// out[q * nb + b] <= min over the box of nrm[q] . g(x) - dual[q] . (1, x, y), by the
/// value and gradient at the center and a bound of the Hessian (derived in the comment
/// before DiscreteAdversary::blocked_pass in discrete_adversary.cpp); -inf for a box
/// that comes too close to the rotation center.
void box_bounds_four(const double* px, const double* py, const double* hx, const double* hy, const double* hr,
                     std::size_t nb, double vx, double vy, double w, const double nrm[4][3], const double dual[4][3],
                     double* out);

/// The simplex's candidate scan over reduced costs r[0..n): the indices j with
/// r[j] < keep, in order, at most max_out of them into out (returns how many), and in
/// *first_min the first j with r[j] == mn (or SIZE_MAX). Chunks whose minimum is not
/// below `keep` are skipped after a vectorised minimum.
std::size_t collect_below(const double* r, std::size_t n, double keep, double mn, std::size_t* out,
                          std::size_t max_out, std::size_t* first_min);

}  // namespace pushcert::kernels
