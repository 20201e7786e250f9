#pragma once
// Seeded random part libraries: case files (docs/case-format.md) of random convex and
// non-convex parts for `pushcert generate`, the benchmark and the tests.

#include <cstddef>
#include <cstdint>
#include <string>

#include "geometry/exact.h"

namespace pushcert {

/// What a library's parts are drawn from.
struct RandomCaseOptions {
  int min_edges = 8;            ///< fewest hull edges (>= 4)
  int max_edges = 64;           ///< most hull edges (<= kMaxRandomCaseEdges)
  unsigned convex_percent = 50; ///< share of convex parts, 0 to 100
};

/// The most hull edges a generated part may have: every hull edge is a contact, and the
/// certificate of all of them together is named after their ids ("0+1+...+79"), which
/// must stay a valid file name (255 bytes).
inline constexpr int kMaxRandomCaseEdges = 80;

/// One generated part: its case file and what was drawn for it.
struct RandomCase {
  std::string name;       ///< "part_00042": the index, five digits or more
  std::string text;       ///< the case file
  bool convex = true;
  std::size_t hull_edges = 0;  ///< = the number of line contacts
  std::size_t notches = 0;     ///< notched hull edges (their contacts bridge the notch)
  std::size_t vertices = 0;
  bool decimal = true;         ///< decimal coordinates ("12.34"), else fractions ("123/7")
  bool cof_at_centroid = true; ///< else a COF written out, strictly inside the hull
  bool clockwise = false;      ///< vertex order in the file
  Rational mu;
};

/// Throws std::invalid_argument naming the option when `options` are out of range.
void check_random_case_options(const RandomCaseOptions& options);

/// Part `index` of the library with `seed`. Each part has a generator of its own,
/// seeded from (seed, index), so a part does not depend on the library's size and a
/// library of N parts is the first N parts of every larger one. Mix, each drawn
/// uniformly unless said: the hull-edge count in [min_edges, max_edges]; convex with
/// probability convex_percent, else notches cut into about a third of the hull edges
/// (geometry/random_polygon.h); decimal coordinates (hundredths) or fractions with
/// denominator 3, 7, 9, 11 or 13; x stretched by 4/10 to 10/10; a quarter of the files
/// in clockwise order; the COF at the area centroid (field omitted) or a point written
/// out strictly inside the hull; mu in {1/10, 1/4, 3/10, 1/2, 3/4, 1}. Every hull edge
/// is one line contact, id its position counterclockwise ("0", "1", ...): the polygon
/// edge by index where the hull edge is one, else from/to across the notch. Valid by
/// construction (tests/reports/random_case_test.cpp reads hundreds back with
/// read_case). Deterministic on every platform. Expected O(n log n) for n vertices.
RandomCase random_case(std::uint64_t seed, std::size_t index, const RandomCaseOptions& options);

}  // namespace pushcert
