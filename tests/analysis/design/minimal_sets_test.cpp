#define BOOST_TEST_MODULE minimal_sets
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "analysis/controllability/controllability.h"
#include "analysis/controllability/verdict_pipeline.h"
#include "analysis/design/minimal_sets.h"
#include "analysis/stable_analysis.h"
#include "reports/case_reader.h"

// The minimal contact sets of a fixture, on the unit square whose four edges are the
// candidate contacts.

using namespace pushcert;

namespace {

Case square_case(const std::string& mu) {
  return read_case(R"({"name": "sq", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]}, "mu": )" + mu +
                   R"(, "contacts": [{"id": "bottom", "type": "line", "edge": 0},
                     {"id": "right", "type": "line", "edge": 1}, {"id": "top", "type": "line", "edge": 2},
                     {"id": "left", "type": "line", "edge": 3}]})");
}

}  // namespace

BOOST_AUTO_TEST_CASE(MinimalSetsOfTheSquareAreSingleEdgesAndOpposingPairs) {
  // Each edge alone is controllable (Theorem 5); STLC needs two opposing edges: the
  // minimum STLC sets are {bottom, top} and {right, left}.
  const MinimalSets m = minimal_sets(square_case("\"1/2\""));
  BOOST_TEST((m.controllable == std::vector<std::vector<std::size_t>>{{0}, {1}, {2}, {3}}));
  BOOST_TEST(m.controllable_size == 1u);
  BOOST_TEST(m.controllable_count == 4u);
  BOOST_TEST((m.stlc == std::vector<std::vector<std::size_t>>{{0, 2}, {1, 3}}));
  BOOST_TEST(m.stlc_size == 2u);
  BOOST_TEST(m.stlc_count == 2u);
}

BOOST_AUTO_TEST_CASE(TheCapKeepsTheFirstSetsAndCountsAll) {
  const MinimalSets m = minimal_sets(square_case("\"1/2\""), 1);
  BOOST_TEST((m.stlc == std::vector<std::vector<std::size_t>>{{0, 2}}));
  BOOST_TEST(m.stlc_count == 2u);
  BOOST_TEST((m.controllable == std::vector<std::vector<std::size_t>>{{0}}));
  BOOST_TEST(m.controllable_count == 4u);
}

BOOST_AUTO_TEST_CASE(WithoutFrictionNoSetIsControllable) {
  // At mu = 0 Stable only translates (each contact's cone lies in w = 0), so no set
  // can turn the slider: the set of all contacts is not controllable, which proves it.
  const MinimalSets none = minimal_sets(square_case("0"));
  BOOST_TEST(none.controllable.empty());
  BOOST_TEST(none.stlc.empty());
  BOOST_TEST(none.stlc_size == 0u);
}

BOOST_AUTO_TEST_CASE(AgreesWithTheExhaustiveSearchOnRandomPolygons) {
  // Convex polygons with vertices at integer points near a circle, every edge a line
  // contact: the minimum size and the number of minimum-size sets against every subset.
  std::mt19937_64 rng(77);
  std::size_t compared = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const int n = 4 + static_cast<int>(rng() % 6);
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) angles.push_back(6.283185307179586 * (i + 0.8 * std::generate_canonical<double, 53>(rng)) / n);
    std::string vertices, contacts;
    for (int i = 0; i < n; ++i) {
      const long x = std::lround(100 * std::cos(angles[i])), y = std::lround(100 * std::sin(angles[i]));
      vertices += (i ? "," : "") + std::string("[") + std::to_string(x) + "," + std::to_string(y) + "]";
      contacts += (i ? "," : "") + std::string(R"({"id": "e)") + std::to_string(i) + R"(", "type": "line", "edge": )" +
                  std::to_string(i) + "}";
    }
    std::optional<Case> read;
    try {
      read.emplace(read_case(R"({"name": "p", "slider": {"vertices": [)" + vertices + R"(]}, "mu": "1/2", "contacts": [)" +
                    contacts + "]}"));
    } catch (const CaseError&) {
      continue;  // rounding made a degenerate polygon
    }
    const Case& c = *read;
    const std::vector<std::size_t> lines = line_contact_indices(c);
    const std::vector<std::vector<std::size_t>> subsets = nonempty_subsets(lines);
    const PipelineVerdicts v = pipeline_verdicts(c, subsets);
    std::size_t size[2] = {0, 0}, count[2] = {0, 0};
    for (std::size_t k = 0; k < subsets.size(); ++k) {
      const bool holds[2] = {v.sets[k].controllable, v.sets[k].stlc};
      for (int p = 0; p < 2; ++p) {
        if (!holds[p] || (size[p] && subsets[k].size() > size[p])) continue;
        size[p] = subsets[k].size();
        ++count[p];
      }
    }
    const MinimalSets m = minimal_sets(c, 1000);
    BOOST_TEST(m.controllable_size == size[0]);
    BOOST_TEST(m.controllable_count == count[0]);
    BOOST_TEST(m.stlc_size == size[1]);
    BOOST_TEST(m.stlc_count == count[1]);
    BOOST_TEST(m.stlc.size() == count[1]);
    ++compared;
  }
  BOOST_TEST(compared > 15u);
}

BOOST_AUTO_TEST_CASE(ARegularPolygonWithSixtyFourEdgesHasOpposingPairs) {
  // No ceiling on the number of contacts: every edge of a regular 64-gon (vertices
  // rounded to integers) is a candidate; a single edge is never STLC (its cone is
  // pointed), opposing edges are, so the minimum STLC size is two.
  std::string vertices, contacts;
  for (int i = 0; i < 64; ++i) {
    const double a = 6.283185307179586 * i / 64;
    vertices += (i ? "," : "") + std::string("[") + std::to_string(std::lround(10000 * std::cos(a))) + "," +
                std::to_string(std::lround(10000 * std::sin(a))) + "]";
    contacts += (i ? "," : "") + std::string(R"({"id": "e)") + std::to_string(i) + R"(", "type": "line", "edge": )" +
                std::to_string(i) + "}";
  }
  const Case c = read_case(R"({"name": "p64", "slider": {"vertices": [)" + vertices +
                           R"(]}, "mu": "1/2", "contacts": [)" + contacts + "]}");
  const MinimalSets m = minimal_sets(c);
  BOOST_TEST(m.stlc_size == 2u);
  BOOST_TEST(m.stlc.size() == std::min<std::size_t>(20, m.stlc_count));
  const std::vector<ContactStable> stable = analyze_stable(c);
  for (const std::vector<std::size_t>& s : m.stlc) BOOST_TEST(certify_set(c, stable, s).stlc);
  for (const std::vector<std::size_t>& s : m.controllable) BOOST_TEST(certify_set(c, stable, s).controllable);
}
