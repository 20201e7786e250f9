#pragma once
// One way to start Ipopt for the adversary's solvers: silent, no banner, a given
// tolerance and an iteration cap. Shared by the LP cross-check, the local refinement
// of the continuous search and the limit-surface inverse.

#include <coin/IpIpoptApplication.hpp>

namespace pushcert {

/// An initialised Ipopt application that prints nothing, with convergence tolerance
/// `tol` and at most 500 iterations. Throws std::runtime_error if Ipopt cannot start.
Ipopt::SmartPtr<Ipopt::IpoptApplication> quiet_ipopt(double tol);

}  // namespace pushcert
