#define BOOST_TEST_MODULE minimal_sets
#include <boost/test/unit_test.hpp>

#include <string>
#include <vector>

#include "analysis/design/minimal_sets.h"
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
  // minimal STLC sets are {bottom, top} and {right, left}, and every larger STLC set
  // (three or four edges) contains one of them.
  const MinimalSets m = minimal_sets(square_case("\"1/2\""));
  BOOST_TEST((m.controllable == std::vector<std::vector<std::size_t>>{{0}, {1}, {2}, {3}}));
  BOOST_TEST((m.stlc == std::vector<std::vector<std::size_t>>{{0, 2}, {1, 3}}));
}

BOOST_AUTO_TEST_CASE(WithoutFrictionNoSetIsControllable) {
  // At mu = 0 Stable only translates (each contact's cone lies in w = 0), so no set
  // can turn the slider.
  const MinimalSets none = minimal_sets(square_case("0"));
  BOOST_TEST(none.controllable.empty());
  BOOST_TEST(none.stlc.empty());
}

BOOST_AUTO_TEST_CASE(MoreLineContactsThanTheLimitAreRefused) {
  BOOST_CHECK_THROW(minimal_sets(square_case("\"1/2\""), 3), std::invalid_argument);
}
