#pragma once
// The certification pipeline without witnesses, fast: Stable's cone for each line
// contact and the controllability and STLC verdicts of many contact sets, computed by
// the number-type-generic kernel of geometry/cone_kernel.h.
//
// Arithmetic::kFiltered is exact: every sign is decided by the error-bounded double
// filter or, where the bound cannot decide, recomputed in GMP rationals for that
// contact or that set. kRational runs the same kernel in GMP rationals throughout;
// kDouble runs it in plain double and guarantees nothing (it measures what exactness
// costs: tests/bench/pipeline_bench). The witnesses behind the verdicts come from
// certify_set (analysis/controllability/controllability.h).

#include <cstddef>
#include <memory>
#include <vector>

#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

enum class Arithmetic { kFiltered, kRational, kDouble };

/// Verdicts for the requested sets, in their order, and how often the filter had to
/// fall back to rationals.
struct PipelineVerdicts {
  std::vector<SetProperties> sets;
  std::size_t contacts = 0;        ///< line contacts whose Stable cone was computed
  std::size_t contacts_exact = 0;  ///< ... of which the filter could not decide (kFiltered)
  std::size_t sets_exact = 0;      ///< sets with a sign the filter could not decide (kFiltered)
  /// Sets both of whose verdicts followed from an earlier set of the request that
  /// they contain (the verdicts only grow with the set), without computation.
  std::size_t sets_inferred = 0;
};

/// Controllability and STLC of each set (indices of line contacts of `c`; throws
/// std::invalid_argument for an index out of range or of a point contact, and for a
/// disk slider). Exact unless `arithmetic` is kDouble.
PipelineVerdicts pipeline_verdicts(const Case& c, const std::vector<std::vector<std::size_t>>& sets,
                                   Arithmetic arithmetic = Arithmetic::kFiltered);

/// The filtered pipeline kept for one case across requests: each line contact's Stable
/// cone is computed when a request first uses it and kept for the next ones. Each
/// request's verdicts (and counts) are those of pipeline_verdicts(c, sets). The case
/// must outlive the session. With `stable` (analyze_stable(c), which must outlive the
/// session too), the filter takes each line contact's friction bands from its exact
/// region instead of scanning the support: the same verdicts.
class PipelineSession {
 public:
  explicit PipelineSession(const Case& c, const std::vector<ContactStable>* stable = nullptr);
  ~PipelineSession();
  PipelineSession(const PipelineSession&) = delete;
  PipelineSession& operator=(const PipelineSession&) = delete;
  PipelineVerdicts verdicts(const std::vector<std::vector<std::size_t>>& sets);
  /// The verdicts of the sets prefix + {l} for each l of `lasts`, in that order: the
  /// same as verdicts() of those sets, computed faster for many sets sharing a prefix.
  /// The dual cone of the prefix's rays is clipped once, then by each last contact's
  /// rays; a set the filter cannot decide that way (a contact of rank below 3 first,
  /// an uncertain sign) is decided by the path of verdicts(). `prefix` must not be
  /// empty; throws as verdicts() does. With `by_span_facts`, adds the number of sets
  /// that were decided by the path of verdicts().
  std::vector<SetProperties> extensions(const std::vector<std::size_t>& prefix, const std::vector<std::size_t>& lasts,
                                        std::size_t* by_span_facts = nullptr);

 private:
  struct Impl;
  const Case& c_;
  std::unique_ptr<Impl> impl_;
};

/// Indices of the line contacts of a case, in case order.
std::vector<std::size_t> line_contact_indices(const Case& c);

/// Every nonempty subset of `items` (each in the order of `items`), smaller sets
/// first. 2^n - 1 sets: callers bound n.
std::vector<std::vector<std::size_t>> nonempty_subsets(const std::vector<std::size_t>& items);

/// The sets the pipeline benchmark and the batch command ask about: every single line
/// contact, every pair, and all line contacts together (once, if more than two).
std::vector<std::vector<std::size_t>> singles_pairs_and_all(const Case& c);

}  // namespace pushcert
