#pragma once
// Boundary pieces of a drawing chained into closed loops, end to end.

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/boundary_piece.h"
#include "geometry/exact.h"

namespace pushcert {

/// One closed loop: pieces in order, each traversed forward or reversed, so that each
/// one's end is the next one's start (exactly, or after a closed gap).
struct ChainedLoop {
  struct Step {
    std::size_t piece = 0;  ///< index into the pieces given
    bool reversed = false;  ///< traversed from `to` to `from`
  };
  std::vector<Step> steps;
};

/// Two piece ends joined although they differ: a gap no longer than the tolerance.
struct ClosedGap {
  std::size_t first_piece = 0, second_piece = 0;
  Vec2 first_end, second_end;  ///< the two ends (drawing frame)
  double distance = 0;         ///< their distance (for reports only)
};

/// An end of a piece that meets no other end, even within the tolerance, or a point
/// where more than two ends meet: the pieces of that chain are left out of the loops.
struct ChainProblem {
  std::size_t piece = 0;            ///< the piece with the offending end
  Vec2 at;                          ///< the end (drawing frame)
  std::string reason;               ///< a sentence naming the gap or the branching
  std::vector<std::size_t> pieces;  ///< every piece of the chain left out
};

/// What chain_loops found.
struct LoopChaining {
  std::vector<ChainedLoop> loops;
  std::vector<ClosedGap> gaps;
  std::vector<ChainProblem> problems;
};

/// Chains `pieces` into closed loops. Ends are joined first where they are exactly
/// equal; each end left over is then joined to the nearest left-over end within
/// `tolerance` (>= 0; squared distances compared exactly), in the order of the ends'
/// coordinates, each join reported as a ClosedGap. A closed piece is a loop by itself.
/// Where three or more ends meet at one point, or an end meets none, the chain through
/// it is reported as a ChainProblem and left out; the other loops are still returned.
/// Deterministic: loops start at their lowest-indexed piece, traversed forward.
/// O(m log m) for m pieces, plus O(g^2) for g ends left over after the exact pass.
LoopChaining chain_loops(const std::vector<BoundaryPiece>& pieces, const Rational& tolerance);

}  // namespace pushcert
