#include "analysis/design/minimal_sets.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "analysis/controllability/verdict_pipeline.h"

namespace pushcert {

MinimalSets minimal_sets(const Case& c, std::size_t max_line_contacts) {
  const std::vector<std::size_t> lines = line_contact_indices(c);
  if (lines.size() > max_line_contacts)
    throw std::invalid_argument("minimal_sets: " + std::to_string(lines.size()) +
                                " line contacts exceed the limit of " + std::to_string(max_line_contacts));
  const std::vector<std::vector<std::size_t>> subsets = nonempty_subsets(lines);
  // Every subset's verdicts at once, by the fast exact pipeline.
  const PipelineVerdicts verdicts = pipeline_verdicts(c, subsets);
  auto contains_found = [](const std::vector<std::vector<std::size_t>>& found, const std::vector<std::size_t>& s) {
    return std::any_of(found.begin(), found.end(), [&](const std::vector<std::size_t>& f) {
      return std::includes(s.begin(), s.end(), f.begin(), f.end());
    });
  };
  MinimalSets m;
  for (std::size_t k = 0; k < subsets.size(); ++k) {
    const std::vector<std::size_t>& s = subsets[k];
    if (verdicts.sets[k].controllable && !contains_found(m.controllable, s)) m.controllable.push_back(s);
    if (verdicts.sets[k].stlc && !contains_found(m.stlc, s)) m.stlc.push_back(s);
  }
  return m;
}

}  // namespace pushcert
