#pragma once
// The list of the paper's experiments (analysis/reproduction/reproduction.h), in the
// order of the paper.

#include <string>
#include <vector>

#include "analysis/reproduction/reproduction.h"

namespace pushcert::reproduction {

/// Every experiment, in the order of the paper: prop1, prop2, cor1, prop3, thm1, prop4,
/// cor2, prop5, thm2, thm3, prop6, thm4, thm5, thm6, thm7, sec4, then the findings.
const std::vector<Experiment>& experiments();

/// The experiment with that id, or nullptr.
const Experiment* find_experiment(const std::string& id);

}  // namespace pushcert::reproduction
