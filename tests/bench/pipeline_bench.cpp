// Benchmark of the exact certification pipeline (issue: "Performance"): random convex
// polygons with 8 to 32 vertices, every hull edge a line contact; per part, Stable for
// every contact and the verdicts (controllable, STLC) of every single edge, every pair
// and the full set. Prints parts per second. Not a test: run it by hand,
//   build/tests/pipeline_bench [parts] [seed]
// The comparison with the same pipeline in plain double (the issue's 3x goal) needs a
// double instantiation of Stable and the verdicts, which pushcert does not have yet.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "analysis/controllability.h"
#include "analysis/stable_analysis.h"
#include "geometry/polygon.h"
#include "reports/case_reader.h"

using namespace pushcert;

namespace {

// A random convex polygon: the hull of points on a jittered circle, integer coordinates.
std::vector<Vec2> random_convex(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> jitter(0.2, 0.8), radius(40.0, 60.0);
  for (;;) {
    std::vector<Vec2> pts;
    for (int k = 0; k < n; ++k) {
      const double t = 2 * M_PI * (k + jitter(rng)) / n, r = radius(rng);
      pts.push_back({Rational(static_cast<long>(std::lround(r * std::cos(t)))),
                     Rational(static_cast<long>(std::lround(r * std::sin(t))))});
    }
    std::vector<Vec2> hull = convex_hull(pts);
    if (hull.size() >= 8 || static_cast<int>(hull.size()) >= n) return hull;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int parts = argc > 1 ? std::atoi(argv[1]) : 200;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> size(8, 32);
  std::vector<Case> cases;
  for (int p = 0; p < parts; ++p) {
    const std::vector<Vec2> h = random_convex(rng, size(rng));
    std::string vertices, contacts;
    for (std::size_t k = 0; k < h.size(); ++k) {
      vertices += (k ? "," : "") + std::string("[") + to_string(h[k].x) + "," + to_string(h[k].y) + "]";
      contacts += (k ? "," : "") + std::string(R"({"id": "e)") + std::to_string(k) + R"(", "type": "line", "edge": )" +
                  std::to_string(k) + "}";
    }
    cases.push_back(read_case(R"({"name": "b", "slider": {"vertices": [)" + vertices + R"(]}, "mu": "1/2", "contacts": [)" +
                              contacts + "]}"));
  }
  std::size_t sets = 0, stlc = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const Case& c : cases) {
    const std::vector<ContactStable> stable = analyze_stable(c);
    const std::size_t n = c.contacts.size();
    std::vector<std::size_t> all;
    for (std::size_t i = 0; i < n; ++i) {
      all.push_back(i);
      stlc += set_properties(stable, {i}).stlc;
      ++sets;
      for (std::size_t j = i + 1; j < n; ++j) {
        stlc += set_properties(stable, {i, j}).stlc;
        ++sets;
      }
    }
    stlc += set_properties(stable, all).stlc;
    ++sets;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("parts %d, contact sets %zu (%zu STLC), %.3f s: %.1f parts/s, %.0f sets/s (exact; goal 1000 parts/s)\n",
              parts, sets, stlc, seconds, parts / seconds, sets / seconds);
  return 0;
}
