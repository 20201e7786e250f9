// Benchmark of the certification pipeline (docs/performance.md): random convex
// polygons with 8 to 32 vertices, every hull edge a line contact; per part, Stable's
// cone for every contact and the verdicts (controllable, STLC) of every single edge,
// every pair and the full set (analysis/controllability/verdict_pipeline.h). The same pipeline runs in
// three arithmetics over the same parts, one after the other in one process:
//   filtered  exact: error-bounded doubles, GMP where the bound cannot decide;
//   rational  exact: GMP rationals throughout;
//   double    plain double, no guarantee.
// Prints parts per second of each, the exact/double ratio, how often the filter fell
// back to GMP, that the two exact runs agree, and how many verdicts plain double got
// wrong. Also times the full exact analysis (analyze_stable + set_properties) that the
// certify command starts from. Not a test: run it by hand,
//   build/tests/pipeline_bench [parts] [seed] [repeats] [reference parts]
// The rational run and the full analysis use only the first `reference parts` (100).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <random>
#include <string>

#include "analysis/controllability/controllability.h"
#include "analysis/controllability/verdict_pipeline.h"
#include "analysis/stable_analysis.h"
#include "geometry/polygon.h"
#include "reports/case_reader.h"

using namespace pushcert;

namespace {

// A random convex polygon with exactly n vertices: integer points near a circle of
// radius 1000 at jittered angles (the gaps and the radius are large enough that
// rounding keeps every point on the hull; a rare failure is drawn again).
std::vector<Vec2> random_convex(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> jitter(0.2, 0.8), radius(990.0, 1000.0);
  for (;;) {
    std::vector<Vec2> pts;
    for (int k = 0; k < n; ++k) {
      const double t = 2 * M_PI * (k + jitter(rng)) / n, r = radius(rng);
      pts.push_back({Rational(static_cast<long>(std::lround(r * std::cos(t)))),
                     Rational(static_cast<long>(std::lround(r * std::sin(t))))});
    }
    std::vector<Vec2> hull = convex_hull(pts);
    if (static_cast<int>(hull.size()) == n) return hull;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int parts = argc > 1 ? std::atoi(argv[1]) : 200;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1;
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  const std::size_t reference_parts = argc > 4 ? static_cast<std::size_t>(std::atoi(argv[4])) : 100;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> size(8, 32);
  std::vector<Case> cases;
  std::size_t vertices_total = 0;
  for (int p = 0; p < parts; ++p) {
    const std::vector<Vec2> h = random_convex(rng, size(rng));
    vertices_total += h.size();
    std::string vertices, contacts;
    for (std::size_t k = 0; k < h.size(); ++k) {
      vertices += (k ? "," : "") + std::string("[") + to_string(h[k].x) + "," + to_string(h[k].y) + "]";
      contacts += (k ? "," : "") + std::string(R"({"id": "e)") + std::to_string(k) + R"(", "type": "line", "edge": )" +
                  std::to_string(k) + "}";
    }
    cases.push_back(read_case(R"({"name": "b", "slider": {"vertices": [)" + vertices + R"(]}, "mu": "1/2", "contacts": [)" +
                              contacts + "]}"));
  }
  std::vector<std::vector<std::vector<std::size_t>>> sets;
  std::size_t set_count = 0;
  for (const Case& c : cases) {
    sets.push_back(singles_pairs_and_all(c));
    set_count += sets.back().size();
  }
  std::printf("%d parts (mean %.1f vertices), %zu contact sets; best of %d runs each\n", parts,
              static_cast<double>(vertices_total) / parts, set_count, repeats);

  // The two arithmetics of the goal, interleaved, best of `repeats`.
  struct Run {
    const char* name;
    Arithmetic arithmetic;
    double seconds = 1e300;
    std::vector<PipelineVerdicts> out = {};
  };
  Run runs[2] = {{"filtered (exact)", Arithmetic::kFiltered}, {"double (no guarantee)", Arithmetic::kDouble}};
  auto time_run = [&](Run& r, std::size_t count) {
    std::vector<PipelineVerdicts> out;
    out.reserve(count);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t p = 0; p < count; ++p) out.push_back(pipeline_verdicts(cases[p], sets[p], r.arithmetic));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (s < r.seconds) r.seconds = s;
    r.out = std::move(out);
  };
  for (int rep = 0; rep < repeats; ++rep)
    for (Run& r : runs) time_run(r, cases.size());
  // GMP throughout is two orders of magnitude slower: a prefix of the parts, once.
  Run rational{"rational (exact)", Arithmetic::kRational};
  const std::size_t rational_parts = std::min<std::size_t>(cases.size(), reference_parts);
  time_run(rational, rational_parts);

  std::size_t stlc = 0, controllable = 0, exact_mismatch = 0, double_wrong = 0, contacts = 0, contacts_exact = 0,
              sets_exact = 0, rational_sets = 0, inferred = 0;
  for (std::size_t p = 0; p < cases.size(); ++p) {
    const PipelineVerdicts &f = runs[0].out[p], &d = runs[1].out[p];
    contacts += f.contacts;
    contacts_exact += f.contacts_exact;
    sets_exact += f.sets_exact;
    inferred += f.sets_inferred;
    for (std::size_t s = 0; s < f.sets.size(); ++s) {
      stlc += f.sets[s].stlc;
      controllable += f.sets[s].controllable;
      double_wrong += f.sets[s].stlc != d.sets[s].stlc || f.sets[s].controllable != d.sets[s].controllable;
      if (p < rational_parts) {
        const SetProperties& q = rational.out[p].sets[s];
        exact_mismatch += f.sets[s].stlc != q.stlc || f.sets[s].controllable != q.controllable;
        ++rational_sets;
      }
    }
  }
  for (const Run& r : runs)
    std::printf("  %-22s %8.3f s  %9.1f parts/s  %10.0f sets/s\n", r.name, r.seconds, parts / r.seconds,
                set_count / r.seconds);
  std::printf("  %-22s %8.3f s  %9.1f parts/s  (first %zu parts, once)\n", rational.name, rational.seconds,
              rational_parts / rational.seconds, rational_parts);
  std::printf("exact (filtered) / double time ratio: %.2f (goal <= 3); rational / double: %.0f\n",
              runs[0].seconds / runs[1].seconds,
              (rational.seconds / rational_parts) / (runs[1].seconds / static_cast<double>(parts)));
  std::printf("filtered parts/s: %.0f (goal >= 1000)\n", parts / runs[0].seconds);
  std::printf("filter fell back to GMP for %zu of %zu contacts and %zu of %zu sets\n", contacts_exact, contacts,
              sets_exact, set_count);
  std::printf("sets settled by a decided subset (the verdicts only grow): %zu of %zu\n", inferred, set_count);
  std::printf("verdicts: %zu controllable, %zu STLC; filtered vs rational mismatches: %zu of %zu sets; plain double "
              "wrong: %zu\n",
              controllable, stlc, exact_mismatch, rational_sets, double_wrong);

  // The full exact analysis the certify command starts from (regions with bands,
  // composite cones, irredundant half-spaces), and agreement with its verdicts.
  const std::size_t full_parts = std::min<std::size_t>(cases.size(), reference_parts);
  std::size_t full_mismatch = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t p = 0; p < full_parts; ++p) {
    const std::vector<ContactStable> stable = analyze_stable(cases[p]);
    for (std::size_t s = 0; s < sets[p].size(); ++s) {
      const SetProperties e = set_properties(stable, sets[p][s]);
      full_mismatch += e.stlc != runs[0].out[p].sets[s].stlc || e.controllable != runs[0].out[p].sets[s].controllable;
    }
  }
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (full_parts > 0)
    std::printf("full analysis (analyze_stable + set_properties) on %zu parts: %.1f parts/s; mismatches with the "
              "pipeline: %zu\n",
              full_parts, full_parts / full, full_mismatch);
  return exact_mismatch == 0 && full_mismatch == 0 ? 0 : 1;
}
