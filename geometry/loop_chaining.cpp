#include "geometry/loop_chaining.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <sstream>

namespace pushcert {

namespace {

const Vec2& end_point(const std::vector<BoundaryPiece>& pieces, std::size_t e) {
  return e % 2 == 0 ? pieces[e / 2].from : pieces[e / 2].to;
}

std::string point_text(const Vec2& p) {
  std::ostringstream s;
  s << "(" << to_double(p.x) << ", " << to_double(p.y) << ")";
  return s.str();
}

}  // namespace

LoopChaining chain_loops(const std::vector<BoundaryPiece>& pieces, const Rational& tolerance) {
  LoopChaining result;
  const std::size_t m = pieces.size();
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> partner(2 * m, kNone);
  std::vector<bool> branching(2 * m, false);

  // Exact pass: ends sorted by their point, equal runs joined.
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < m; ++i)
    if (!pieces[i].closed()) {
      ends.push_back(2 * i);
      ends.push_back(2 * i + 1);
    }
  // Lexicographic order, decided by the nearest doubles where they differ (rounding
  // is monotone, so differing doubles order the rationals the same way) and exactly
  // where they tie.
  std::vector<std::pair<double, double>> key(2 * m);
  for (std::size_t e : ends) key[e] = {to_double(end_point(pieces, e).x), to_double(end_point(pieces, e).y)};
  std::stable_sort(ends.begin(), ends.end(), [&](std::size_t a, std::size_t b) {
    const Vec2& pa = end_point(pieces, a);
    const Vec2& pb = end_point(pieces, b);
    if (key[a].first != key[b].first) return key[a].first < key[b].first;
    if (pa.x != pb.x) return pa.x < pb.x;
    if (key[a].second != key[b].second) return key[a].second < key[b].second;
    return pa.y < pb.y;
  });
  std::vector<std::size_t> leftover;
  for (std::size_t i = 0; i < ends.size();) {
    std::size_t j = i + 1;
    while (j < ends.size() && end_point(pieces, ends[j]) == end_point(pieces, ends[i])) ++j;
    if (j - i == 2) {
      partner[ends[i]] = ends[i + 1];
      partner[ends[i + 1]] = ends[i];
    } else if (j - i == 1) {
      leftover.push_back(ends[i]);
    } else {
      for (std::size_t k = i; k < j; ++k) branching[ends[k]] = true;
    }
    i = j;
  }

  // Tolerance pass: each left-over end, in coordinate order, joined to the nearest
  // unjoined one whose x lies within the tolerance (then compared exactly).
  const Rational tol2 = tolerance * tolerance;
  for (std::size_t a = 0; a < leftover.size(); ++a) {
    const std::size_t ea = leftover[a];
    if (partner[ea] != kNone) continue;
    const Vec2& pa = end_point(pieces, ea);
    std::size_t best = kNone;
    Rational best_d2;
    for (std::size_t b = a + 1; b < leftover.size(); ++b) {
      const std::size_t eb = leftover[b];
      const Vec2& pb = end_point(pieces, eb);
      if (pb.x - pa.x > tolerance) break;
      if (partner[eb] != kNone || eb / 2 == ea / 2) continue;
      const Rational d2 = squared_length(pb - pa);
      if (d2 <= tol2 && (best == kNone || d2 < best_d2)) {
        best = eb;
        best_d2 = d2;
      }
    }
    if (best == kNone) continue;
    partner[ea] = best;
    partner[best] = ea;
    result.gaps.push_back(ClosedGap{ea / 2, best / 2, pa, end_point(pieces, best), std::sqrt(to_double(best_d2))});
  }

  // Walks: each loop from its lowest-indexed piece, forward.
  std::vector<bool> used(m, false);
  for (std::size_t i = 0; i < m; ++i) {
    if (used[i]) continue;
    if (pieces[i].closed()) {
      used[i] = true;
      result.loops.push_back(ChainedLoop{{{i, false}}});
      continue;
    }
    ChainedLoop loop;
    loop.steps.push_back({i, false});
    used[i] = true;
    std::size_t at = 2 * i + 1;  // the end we stand at
    std::size_t bad = kNone;
    for (;;) {
      const std::size_t next = partner[at];
      if (next == kNone) {
        bad = at;
        break;
      }
      if (next == 2 * i) break;  // back at the start: closed
      const std::size_t piece = next / 2;
      if (used[piece]) {  // cannot happen with partners paired both ways; kept safe
        bad = at;
        break;
      }
      used[piece] = true;
      loop.steps.push_back({piece, next % 2 == 1});
      at = next ^ 1u;
    }
    if (bad == kNone) {
      result.loops.push_back(std::move(loop));
      continue;
    }
    // An open or branching chain: every piece reachable through joined ends is left out.
    ChainProblem problem;
    std::vector<std::size_t> stack{i};
    std::vector<bool> in_chain(m, false);
    in_chain[i] = true;
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      problem.pieces.push_back(p);
      used[p] = true;
      for (std::size_t e : {2 * p, 2 * p + 1}) {
        const std::size_t q = partner[e];
        if (q != kNone && !in_chain[q / 2]) {
          in_chain[q / 2] = true;
          stack.push_back(q / 2);
        }
      }
    }
    std::sort(problem.pieces.begin(), problem.pieces.end());
    // Report the first offending end of the chain's lowest piece with one.
    std::size_t report = bad;
    for (std::size_t p : problem.pieces) {
      if (partner[2 * p] == kNone) { report = 2 * p; break; }
      if (partner[2 * p + 1] == kNone) { report = 2 * p + 1; break; }
    }
    problem.piece = report / 2;
    problem.at = end_point(pieces, report);
    if (branching[report]) {
      problem.reason = "more than two pieces meet at " + point_text(problem.at) + ": the outline branches";
    } else {
      // The nearest other end, for the message.
      double nearest = -1;
      std::size_t nearest_piece = kNone;
      for (std::size_t e = 0; e < 2 * m; ++e) {
        if (e / 2 == report / 2 || pieces[e / 2].closed()) continue;
        const double d = std::sqrt(to_double(squared_length(end_point(pieces, e) - problem.at)));
        if (nearest < 0 || d < nearest) {
          nearest = d;
          nearest_piece = e / 2;
        }
      }
      std::ostringstream s;
      s << "open outline: the end " << point_text(problem.at) << " meets no other end within the tolerance "
        << to_double(tolerance);
      if (nearest_piece != kNone) s << " (the nearest, of " << pieces[nearest_piece].source << ", is " << nearest << " away)";
      problem.reason = s.str();
    }
    result.problems.push_back(std::move(problem));
  }
  return result;
}

}  // namespace pushcert
