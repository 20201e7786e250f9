// Differential campaign of the verdict pipeline (docs/performance.md, "Differential
// campaign"): on random and near-degenerate instances (tests/support/degenerate_cases.h:
// collinear vertices, tiny edges, huge and tiny coordinates, mu near 0, the COF near the
// hull), the controllability and STLC verdicts of every single edge, every pair and all
// edges together, computed three ways:
//   rational  GMP rationals throughout: the reference;
//   filtered  error-bounded doubles, GMP where the bound cannot decide: must agree always;
//   double    plain doubles, no guarantee: its disagreements are counted.
// Every set the double path gets wrong is decided a third time by the independent exact
// analysis (Stable's regions with PolyhedralCone and set_properties, sharing no kernel
// code with the pipeline), which must side with the rational verdicts: so each
// disagreement is traced to the double path. Prints, per family, instances, sets, how often the filter fell back to
// GMP, the filtered and double disagreements (and double runs that threw), and the
// first few double disagreements in full. Exit code 1 if the filtered path disagrees
// once, the independent analysis does, or an instance does not read. Not a test: run it by hand,
//   build/tests/differential_bench [instances] [seed] [threads]
// (default 100000 instances, seed 1, 2 threads; progress on a terminal).

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "analysis/controllability/controllability.h"
#include "analysis/controllability/verdict_pipeline.h"
#include "analysis/stable_analysis.h"
#include "reports/case_reader.h"
#include "tests/support/degenerate_cases.h"

using namespace pushcert;
using pushcert::test::kDegenerateFamilies;

namespace {

struct Tally {
  std::size_t instances = 0, refused = 0, sets = 0, contacts = 0, contacts_exact = 0, sets_exact = 0;
  std::size_t filtered_wrong = 0;  // sets whose filtered verdicts differ from the rational ones
  std::size_t double_wrong = 0;    // sets whose double verdicts differ
  std::size_t double_threw = 0;    // instances whose double run threw
  std::size_t instances_double_wrong = 0;
  // Sets where the double path is wrong and the independent exact analysis (Stable's
  // regions and set_properties, no shared kernel code) gives the rational verdicts too.
  std::size_t double_wrong_confirmed = 0;
  void add(const Tally& o) {
    instances += o.instances;
    refused += o.refused;
    sets += o.sets;
    contacts += o.contacts;
    contacts_exact += o.contacts_exact;
    sets_exact += o.sets_exact;
    filtered_wrong += o.filtered_wrong;
    double_wrong += o.double_wrong;
    double_threw += o.double_threw;
    instances_double_wrong += o.instances_double_wrong;
    double_wrong_confirmed += o.double_wrong_confirmed;
  }
};

std::string verdict(const SetProperties& p) {
  return std::string(p.controllable ? "controllable" : "not controllable") + (p.stlc ? ", STLC" : ", not STLC");
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t instances = argc > 1 ? static_cast<std::size_t>(std::atoll(argv[1])) : 100000;
  const std::uint64_t seed = argc > 2 ? static_cast<std::uint64_t>(std::atoll(argv[2])) : 1;
  const int threads = argc > 3 ? std::max(1, std::atoi(argv[3])) : 2;
  const bool terminal = isatty(STDERR_FILENO) != 0;

  std::vector<std::array<Tally, kDegenerateFamilies>> tallies(static_cast<std::size_t>(threads));
  std::mutex report_mutex;
  // The first double disagreement of each instance that has one (the first few by index
  // are printed); filtered disagreements and unread instances.
  std::vector<std::pair<std::size_t, std::string>> examples;
  std::vector<std::string> failures;
  std::atomic<std::size_t> next{0}, done{0};
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t)
    workers.emplace_back([&, t] {
      auto& mine = tallies[static_cast<std::size_t>(t)];
      for (std::size_t i = next++; i < instances; i = next++, ++done) {
        const test::DegenerateCase d = test::degenerate_case(seed, i);
        Tally& tally = mine[d.family];
        ++tally.instances;
        std::optional<Case> read;
        try {
          read.emplace(read_case(d.text));
        } catch (const std::exception& e) {
          ++tally.refused;
          const std::lock_guard<std::mutex> lock(report_mutex);
          failures.push_back("instance " + std::to_string(i) + " does not read: " + e.what());
          continue;
        }
        const Case& c = *read;
        const std::vector<std::vector<std::size_t>> sets = singles_pairs_and_all(c);
        const PipelineVerdicts q = pipeline_verdicts(c, sets, Arithmetic::kRational);
        const PipelineVerdicts f = pipeline_verdicts(c, sets, Arithmetic::kFiltered);
        PipelineVerdicts dbl;
        bool threw = false;
        try {
          dbl = pipeline_verdicts(c, sets, Arithmetic::kDouble);
        } catch (const std::exception&) {
          threw = true;
        }
        tally.sets += sets.size();
        tally.contacts += f.contacts;
        tally.contacts_exact += f.contacts_exact;
        tally.sets_exact += f.sets_exact;
        tally.double_threw += threw;
        bool any_double_wrong = threw;
        std::optional<std::vector<ContactStable>> independent;  // computed for instances the double path gets wrong
        for (std::size_t s = 0; s < sets.size(); ++s) {
          const SetProperties& want = q.sets[s];
          if (f.sets[s].controllable != want.controllable || f.sets[s].stlc != want.stlc) {
            ++tally.filtered_wrong;
            const std::lock_guard<std::mutex> lock(report_mutex);
            failures.push_back("instance " + std::to_string(i) + " set " + std::to_string(s) + ": filtered " +
                               verdict(f.sets[s]) + ", rational " + verdict(want) + "\n  " + d.text);
          }
          if (threw) continue;
          if (dbl.sets[s].controllable != want.controllable || dbl.sets[s].stlc != want.stlc) {
            ++tally.double_wrong;
            // The third opinion: the full exact analysis that certify starts from.
            if (!independent) independent = analyze_stable(c);
            const SetProperties third = set_properties(*independent, sets[s]);
            if (third.controllable == want.controllable && third.stlc == want.stlc) {
              ++tally.double_wrong_confirmed;
            } else {
              const std::lock_guard<std::mutex> lock(report_mutex);
              failures.push_back("instance " + std::to_string(i) + " set " + std::to_string(s) +
                                 ": the independent exact analysis gives " + verdict(third) + ", rational " +
                                 verdict(want));
            }
            if (!any_double_wrong) {
              const std::lock_guard<std::mutex> lock(report_mutex);
              examples.emplace_back(i, std::string(test::degenerate_family_name(d.family)) + " instance " +
                                           std::to_string(i) + ", set " + std::to_string(s) + " (" +
                                           std::to_string(sets[s].size()) + " edges): double " +
                                           verdict(dbl.sets[s]) + ", rational and filtered " + verdict(want));
            }
            any_double_wrong = true;
          }
        }
        tally.instances_double_wrong += any_double_wrong;
        if (terminal && t == 0 && i % 200 == 0) {
          const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::fprintf(stderr, "\r%zu / %zu instances, %.0f s", done.load(), instances, s);
        }
      }
    });
  for (std::thread& w : workers) w.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (terminal) std::fprintf(stderr, "\r%60s\r", "");

  std::printf("%zu instances (seed %llu), %d threads, %.1f s (%.0f instances/s)\n", instances,
              static_cast<unsigned long long>(seed), threads, seconds, instances / seconds);
  std::printf("%-14s %9s %9s %10s %12s %12s %10s %12s %9s %9s\n", "family", "instances", "unread", "sets",
              "GMP contacts", "GMP sets", "filtered", "double sets", "double", "double");
  std::printf("%-14s %9s %9s %10s %12s %12s %10s %12s %9s %9s\n", "", "", "", "", "(of all)", "(of all)", "wrong",
              "wrong", "instances", "threw");
  Tally total;
  for (std::size_t fam = 0; fam < kDegenerateFamilies; ++fam) {
    Tally t;
    for (const auto& per_thread : tallies) t.add(per_thread[fam]);
    total.add(t);
    std::printf("%-14s %9zu %9zu %10zu %5zu/%-6zu %5zu/%-6zu %10zu %12zu %9zu %9zu\n",
                test::degenerate_family_name(fam), t.instances, t.refused, t.sets, t.contacts_exact, t.contacts,
                t.sets_exact, t.sets, t.filtered_wrong, t.double_wrong, t.instances_double_wrong, t.double_threw);
  }
  std::printf("%-14s %9zu %9zu %10zu %5zu/%-6zu %5zu/%-6zu %10zu %12zu %9zu %9zu\n", "all", total.instances,
              total.refused, total.sets, total.contacts_exact, total.contacts, total.sets_exact, total.sets,
              total.filtered_wrong, total.double_wrong, total.instances_double_wrong, total.double_threw);
  std::printf("filtered vs rational: %zu disagreements in %zu sets; double vs rational: %zu sets wrong in %zu "
              "instances, %zu runs threw\n",
              total.filtered_wrong, total.sets, total.double_wrong, total.instances_double_wrong,
              total.double_threw);
  std::printf("of the %zu sets the double path got wrong, the independent exact analysis (analyze_stable + "
              "set_properties) gives the rational verdicts on %zu: %s\n",
              total.double_wrong, total.double_wrong_confirmed,
              total.double_wrong_confirmed == total.double_wrong ? "every disagreement is the double path's"
                                                                 : "SOME DISAGREEMENTS ARE NOT THE DOUBLE PATH'S");
  std::sort(examples.begin(), examples.end());
  for (std::size_t k = 0; k < std::min<std::size_t>(examples.size(), 8); ++k)
    std::printf("  double wrong: %s\n", examples[k].second.c_str());
  for (const std::string& e : failures) std::printf("FAILURE: %s\n", e.c_str());
  return failures.empty() ? 0 : 1;
}
