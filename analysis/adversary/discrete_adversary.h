#pragma once
// The discrete adversary: the LP of analysis/adversary/origin_lp.h for every facet of F
// and one direction at a time, over a fixed support sample, warm-started from
// direction to direction and priced by column generation for large samples. Doubles
// throughout: it proposes the LP vertex as a witness and never decides anything.

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "analysis/adversary/origin_lp.h"
#include "analysis/adversary/slack_facets.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/exact.h"

namespace pushcert {

/// The discrete adversary over a fixed sample: per direction, one LP per facet of F,
/// warm-started from the previous direction's bases. Large samples are priced by column
/// generation: the LPs run over a working set (a coarse subsample plus the points that
/// priced out negative), and one fused pass over the whole sample settles each facet
/// (its optimum over the working set is optimal over the sample when no point has a
/// negative reduced cost) or adds its most negative points and repeats. The pass skips
/// the boxes of sample points whose reduced costs it can bound below by the
/// optimality tolerance (a Taylor bound with a bound of the cost's curvature; see the
/// comment before blocked_pass in discrete_adversary.cpp), so it decides as a full pass would.
class DiscreteAdversary {
 public:
  DiscreteAdversary(SupportSample sample, SlackFacets facets);
  struct Result {
    double slack = 0;           ///< the smallest LP value over the facets
    std::size_t facet = 0;      ///< the facet attaining it
    OriginLpResult lp;          ///< that facet's LP
    int pivots = 0;             ///< over all facets
    int full_passes = 0;        ///< passes over the whole sample (fused pricing and point collection)
    /// Sample points whose reduced costs were evaluated in those passes; with block
    /// bounds (see below) a pass evaluates only the blocks it cannot bound, so this
    /// divided by the sample size is the work of the passes in whole-sample units.
    std::size_t pass_points = 0;
  };
  /// Solves all facets' LPs for the direction (vx, vy, w) (doubles; the direction is
  /// a starting point for the exact check, never a decision).
  Result solve(double vx, double vy, double w);
  /// Forgets the warm starts and the working set's added points: the next solve() runs
  /// as on a freshly constructed adversary, so results depend only on the directions
  /// solved since the last restart.
  void restart();
  const SupportSample& sample() const { return sample_; }
  const SlackFacets& facets() const { return facets_; }
  /// The three-point distribution of an LP vertex with exact sample points (weights
  /// not yet exact: verify with exact_witness()).
  std::vector<Vec2> basis_points(const OriginLpResult& lp) const;

 private:
  Result solve_working_set(double vx, double vy, double w);
  void prune_working_set();
  // Block bounds: the sample is binned into small axis-parallel boxes. For a twist with
  // rotation center c and a facet's dual plane, the reduced cost over a box is bounded
  // below by its value and gradient at the box center minus a curvature term (the
  // wrench cost is s n2 |x - c| + b . (x - c)/|x - c|, whose Hessian norm is at most
  // |n2|/rho + 2|b|/rho^2 at distance rho from c). A box whose bound is not below the
  // optimality tolerance needs no evaluation: a whole-sample pass evaluates only the
  // other boxes and returns a lower bound of the minimum reduced cost (the exact
  // minimum whenever that is negative).
  struct Block {
    std::size_t begin = 0, end = 0;  // range in bx_/by_
    double px = 0, py = 0, hx = 0, hy = 0;
  };
  void build_blocks();
  // Fused pass over the whole sample for the facets `act` with the duals of `res`:
  // mn[k] = a lower bound of min_j r_kj (exact when negative below -tol[k]); the box
  // bounds (or, for the boxes evaluated, their exact minima) are kept in bounds_, the
  // q-th active facet's at [q * blocks_.size() + box].
  void blocked_pass(double vx, double vy, double w, const std::vector<std::size_t>& act,
                    const std::vector<OriginLpResult>& res, const std::vector<double>& tol, std::vector<double>& mn,
                    Result& out);
  std::vector<Block> blocks_;
  std::vector<double> box_px_, box_py_, box_hx_, box_hy_, box_hr_;  // the boxes, SoA
  std::vector<double> bx_, by_;     // the sample, ordered by box
  std::vector<std::size_t> perm_;   // box order -> sample index
  std::vector<double> bounds_;
  // Samples above this size are priced by column generation over a working set.
  static constexpr std::size_t kWorkingSetThreshold = 3000;
  static constexpr std::size_t kCoarseSize = 200;
  static constexpr std::size_t kWorkingSetExtra = 400;
  static constexpr std::size_t kAddPerRound = 24;
  SupportSample sample_;
  SlackFacets facets_;
  OriginLp lp_;
  std::vector<std::array<std::size_t, 3>> warm_;
  std::vector<double> gx_, gy_, gm_;
  std::size_t last_facet_ = 0;
  // The working set (column generation): global indices, coordinates, wrenches.
  bool use_ws_ = false;
  std::size_t coarse_size_ = 0;
  std::vector<char> in_ws_;
  std::vector<std::size_t> ws_idx_;
  std::vector<double> ws_x_, ws_y_, ws_gx_, ws_gy_, ws_gm_;
  std::array<std::size_t, 3> ws_initial_{};
  std::vector<std::array<std::size_t, 3>> ws_warm_;
  std::vector<double> full_r_;  // reduced costs of one facet over the whole sample
  // Scratch space of solve_working_set, kept so that a direction allocates nothing.
  std::vector<OriginLpResult> scratch_res_;
  std::vector<char> scratch_active_, scratch_settled_, scratch_solve_now_;
  std::vector<double> scratch_buf_, scratch_mn_, scratch_tols_;
  std::vector<std::size_t> scratch_act_;
  std::vector<std::pair<double, std::size_t>> scratch_found_;
};

}  // namespace pushcert
