#pragma once
// The adversary's discrete LP (analysis/adversary/origin_lp.h) solved by Ipopt as a
// generic sparse LP, to cross-check the dedicated simplex in tests and to measure it
// in the benchmark.

#include <vector>

namespace pushcert {

/// min sum_j c_j m_j s.t. sum_j m_j (1, x_j, y_j) = (1, 0, 0), m >= 0 by Ipopt's interior
/// point method; returns the optimal value (NaN if Ipopt returned none).
double solve_origin_lp_with_ipopt(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& c);

}  // namespace pushcert
