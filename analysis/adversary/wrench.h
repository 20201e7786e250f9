#pragma once
// A wrench in doubles, for the adversary's searches and drawings only: every decision
// is made on exact values.

#include <array>

namespace pushcert {

/// A wrench (fx, fy, m), moment about the slider frame's origin (the COF), in doubles.
using Wrench = std::array<double, 3>;

}  // namespace pushcert
