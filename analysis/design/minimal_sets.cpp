#include "analysis/design/minimal_sets.h"

#include <algorithm>
#include <stdexcept>

#include "analysis/controllability/controllability.h"
#include "analysis/controllability/verdict_pipeline.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

namespace {

// Sets of one size are decided in chunks, so that memory stays small for large C(n, k).
constexpr std::size_t kChunk = 4096;

// Visits the k-subsets of `items` in lexicographic order, in chunks.
template <class Visit>
void for_each_subset_chunk(const std::vector<std::size_t>& items, std::size_t k, Visit&& visit) {
  const std::size_t n = items.size();
  if (k == 0 || k > n) return;
  std::vector<std::size_t> pick(k);
  for (std::size_t i = 0; i < k; ++i) pick[i] = i;
  std::vector<std::vector<std::size_t>> chunk;
  for (;;) {
    std::vector<std::size_t> set(k);
    for (std::size_t i = 0; i < k; ++i) set[i] = items[pick[i]];
    chunk.push_back(std::move(set));
    if (chunk.size() == kChunk) {
      visit(chunk);
      chunk.clear();
    }
    std::size_t i = k;
    while (i > 0 && pick[i - 1] == n - k + i - 1) --i;
    if (i == 0) break;
    ++pick[i - 1];
    for (std::size_t j = i; j < k; ++j) pick[j] = pick[j - 1] + 1;
  }
  if (!chunk.empty()) visit(chunk);
}

// The minimum size (up to `bound`) at which `holds` has a set, all sets of that size
// counted and the first `cap` kept.
void search(PipelineSession& pipeline, const std::vector<std::size_t>& lines, std::size_t bound, bool stlc,
            std::size_t cap, std::vector<std::vector<std::size_t>>* found, std::size_t* size, std::size_t* count) {
  for (std::size_t k = 1; k <= bound && k <= lines.size(); ++k) {
    std::size_t hits = 0;
    auto take = [&](const std::vector<std::size_t>& set, const SetProperties& p) {
      if (!(stlc ? p.stlc : p.controllable)) return;
      ++hits;
      if (found->size() < cap) found->push_back(set);
    };
    if (k == 1) {
      for_each_subset_chunk(lines, k, [&](const std::vector<std::vector<std::size_t>>& sets) {
        const PipelineVerdicts v = pipeline.verdicts(sets);
        for (std::size_t i = 0; i < sets.size(); ++i) take(sets[i], v.sets[i]);
      });
    } else {
      // Lexicographic order: each (k-1)-set of all contacts but the last, then every
      // later contact after it. The prefix's dual cone is built once for its extensions.
      const std::vector<std::size_t> heads(lines.begin(), lines.end() - 1);
      std::vector<std::size_t> lasts, set;
      for_each_subset_chunk(heads, k - 1, [&](const std::vector<std::vector<std::size_t>>& prefixes) {
        for (const std::vector<std::size_t>& prefix : prefixes) {
          const auto after = std::upper_bound(lines.begin(), lines.end(), prefix.back());
          lasts.assign(after, lines.end());
          const std::vector<SetProperties> v = pipeline.extensions(prefix, lasts);
          set = prefix;
          set.push_back(0);
          for (std::size_t i = 0; i < lasts.size(); ++i) {
            set.back() = lasts[i];
            take(set, v[i]);
          }
        }
      });
    }
    if (hits > 0) {
      *size = k;
      *count = hits;
      return;
    }
  }
  throw std::logic_error("minimal_sets: no set within the proven size bound");
}

// Both searches, on one pipeline session (each contact's cone once, for every size).
MinimalSets search_all(const Case& c, const std::vector<ContactStable>* stable, const SetVerdicts& all,
                       std::size_t cap) {
  MinimalSets m;
  const std::vector<std::size_t> lines = line_contact_indices(c);
  if (lines.empty() || c.slider.circle()) return m;
  if (all.contacts != lines) throw std::invalid_argument("minimal_sets: the verdicts are not the whole set's");
  PipelineSession pipeline(c, stable);
  if (all.controllable)
    search(pipeline, lines, 2, false, cap, &m.controllable, &m.controllable_size, &m.controllable_count);
  if (all.stlc) {
    // The contacts of the whole set's witness are an STLC set: the search stops there.
    std::vector<std::size_t> witness;
    for (const SetDirection& d : all.stlc_witness.directions) witness.push_back(d.contact);
    std::sort(witness.begin(), witness.end());
    witness.erase(std::unique(witness.begin(), witness.end()), witness.end());
    search(pipeline, lines, witness.size(), true, cap, &m.stlc, &m.stlc_size, &m.stlc_count);
  }
  return m;
}

}  // namespace

MinimalSets minimal_sets(const Case& c, std::size_t cap) {
  if (c.slider.circle()) return {};
  return minimal_sets(c, analyze_stable(c, line_contact_indices(c)), cap);
}

MinimalSets minimal_sets(const Case& c, const std::vector<ContactStable>& stable, std::size_t cap) {
  const std::vector<std::size_t> lines = line_contact_indices(c);
  if (lines.empty() || c.slider.circle()) return {};
  return minimal_sets(c, stable, certify_set(c, stable, lines), cap);
}

MinimalSets minimal_sets(const Case& c, const SetVerdicts& all, std::size_t cap) {
  return search_all(c, nullptr, all, cap);
}

MinimalSets minimal_sets(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& all,
                         std::size_t cap) {
  return search_all(c, &stable, all, cap);
}

}  // namespace pushcert
