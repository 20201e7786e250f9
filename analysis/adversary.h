#pragma once
// The support-distribution adversary (issue 4, docs/adversary.md).
//
// For a line contact with composite friction cone F = {f : n_k . f >= 0} and a velocity
// direction v (slider frame, origin at the COF), the adversary looks for a support
// distribution, inside the support region and with its center of friction exactly at
// the origin, whose pusher wrench f(v) (analysis/support_distribution.h) lies outside F.
// The slack of f is min_k n_k . f / |n_k| (unit facet normals, unit total weight);
// negative slack means sticking is impossible for that distribution, so v is not a
// stable pushing direction.
//
// Three layers:
//  - discrete: support restricted to a sample; for fixed v the wrench is linear in
//    the weights, and per facet the problem min c.m s.t. sum m = 1, sum m x = 0, m >= 0
//    is an LP with three equality rows. Its value is the lower convex envelope of the
//    lifted points (x_j, c_j) at the origin; its dual has three variables. Solved by a
//    dedicated revised simplex on the 3x3 basis (OriginLp).
//  - continuous: three point masses suffice (Caratheodory); NLopt's global ISRES over
//    their positions (weights = barycentric coordinates of the origin), then Ipopt
//    local refinement with exact first and second derivatives.
//  - exact: a candidate is rationalised, its weights solved exactly so that its COF is
//    exactly the origin, its points checked exactly against the support region, and the
//    sign of each facet value decided exactly (analysis/root_sign.h). Only a witness
//    passing this check refutes; no solver status is trusted.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/support_distribution.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/exact.h"
#include "geometry/slider.h"

namespace pushcert {

/// The facets of F: exact primitive inward normals and the same as unit doubles.
struct SlackFacets {
  std::vector<Vec3> normals;
  std::vector<Wrench> unit;
};

/// The half-spaces of F (facets for a full-dimensional cone; a pair of opposite
/// normals per equation otherwise). Throws std::invalid_argument for F = {0}.
SlackFacets slack_facets(const CompositeFrictionCone& F);

/// min_k unit_k . f (doubles).
double slack_of(const SlackFacets& facets, const Wrench& f);

/// The outcome of one LP min sum_j c_j m_j s.t. sum_j m_j (1, x_j, y_j) = (1, 0, 0), m >= 0.
struct OriginLpResult {
  double value = 0;
  std::array<std::size_t, 3> basis{};   ///< sample indices of the optimal vertex
  std::array<double, 3> weights{};      ///< their weights (>= 0 up to rounding)
  std::array<double, 3> dual{};         ///< (lambda0, lambda1, lambda2): the supporting plane
  int pivots = 0;
  bool optimal = false;  ///< false when the pivot limit was hit (value is then an upper bound)
};

/// The dedicated LP solver: a revised primal simplex whose basis is a triangle of
/// sample points containing the origin. The constraint matrix does not depend on the
/// costs, so a basis stays feasible when the direction changes: `solve` warm-starts
/// from the basis given. Pricing is one pass over the sample per pivot; Dantzig's rule,
/// switching to Bland's rule after degenerate pivots (no cycling).
class OriginLp {
 public:
  /// Precondition: the origin lies in the interior of the sample's convex hull
  /// (throws std::invalid_argument otherwise).
  OriginLp(std::vector<double> x, std::vector<double> y);
  std::size_t size() const { return x_.size(); }
  /// A feasible starting basis (computed once).
  const std::array<std::size_t, 3>& initial_basis() const { return initial_; }
  /// Solves for the costs c (size() values) from `start` (a feasible basis).
  OriginLpResult solve(const double* c, const std::array<std::size_t, 3>& start) const;
  /// The same with the costs c_j = n . (gx_j, gy_j, gm_j) computed inside the pricing
  /// pass. Stops early, with *cut = true and `value` a lower bound >= cutoff, once the LP
  /// value is proven to be at least `cutoff` (the minimum over facets is elsewhere).
  OriginLpResult solve_wrenches(const double* gx, const double* gy, const double* gm, const Wrench& n,
                                const std::array<std::size_t, 3>& start, double cutoff, bool* cut) const;

 private:
  std::vector<double> x_, y_;
  std::array<std::size_t, 3> initial_{};
  mutable std::vector<double> buffer_;  // reduced costs of the last pricing pass
};

/// The same LP solved by Ipopt (interior point, generic sparse LP), for comparison in
/// the benchmark and tests. Returns the optimal value.
double solve_origin_lp_with_ipopt(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& c);

/// The discrete adversary over a fixed sample: per direction, one LP per facet of F,
/// warm-started from the previous direction's bases. Large samples are priced by column
/// generation: the LPs run over a working set (a coarse subsample plus the points that
/// priced out negative), and one fused pass over the whole sample settles each facet
/// (its optimum over the working set is optimal over the sample when no point has a
/// negative reduced cost) or adds its most negative points and repeats. The pass skips
/// the boxes of sample points whose reduced costs it can bound below by the
/// optimality tolerance (a Taylor bound with a bound of the cost's curvature; see the
/// comment before blocked_pass in adversary.cpp), so it decides as a full pass would.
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

/// Why an exact witness check failed, or that it passed.
enum class WitnessStatus {
  kRefutes,           ///< admissible and some facet value is negative, exactly
  kDoesNotRefute,     ///< admissible, every facet value >= 0 exactly
  kNegativeWeight,
  kZeroWeight,        ///< total weight not positive
  kCofNotAtOrigin,
  kOutsideSupport,
  kAtRotationCenter,  ///< a weighted point at the rotation center (set-valued force)
  kUndecided,         ///< a facet sign could not be decided within the precision cap
};

/// "refutes", "does_not_refute", "negative_weight", ...
const char* to_string(WitnessStatus s);

/// The exact check of a distribution against (region, F, v).
struct WitnessCheck {
  WitnessStatus status = WitnessStatus::kUndecided;
  std::optional<std::size_t> facet;  ///< for kRefutes: a facet with negative value
  std::string detail;                ///< a sentence for messages
};

/// Checks exactly: weights >= 0 with positive total, COF exactly at the origin, every
/// weighted point inside or on the support region (polygon) or equal to a support point
/// (point set), no weighted point at the rotation center, then the sign of each facet
/// value n_k . f(v). Exact throughout. Precondition: v nonzero.
WitnessCheck check_witness(const SupportRegion& region, const SlackFacets& facets, const Vec3& v,
                           const std::vector<PointMass>& masses);

/// The weights, summing to 1, that put the COF of the given 1 to 3 points exactly at the
/// origin, if they exist, are unique and are all >= 0 (exact). For two points the
/// origin must lie on their segment; for three, the points must not be collinear.
std::optional<std::vector<PointMass>> origin_weights(const std::vector<Vec2>& points);

/// Search settings.
struct ProbeOptions {
  std::size_t samples = 4000;     ///< support sample size for the discrete LP
  int global_evaluations = 20000; ///< NLopt ISRES budget (0: no continuous search)
  unsigned seed = 1;
  bool refine = true;             ///< Ipopt local refinement
};

/// The adversary's verdict for one (contact, direction).
struct ProbeResult {
  bool refuted = false;
  double slack = 0;            ///< best (smallest) slack found, double
  double discrete_bound = 0;   ///< the discrete LP's value over the sample
  /// refuted: the exactly verified witness (weights sum to 1). not_refuted: the best
  /// exactly admissible distribution found (its slack is >= 0 exactly, or undecided).
  std::vector<PointMass> witness;
  std::optional<std::size_t> facet;  ///< refuted: the violated facet of F
  std::string source;          ///< "discrete", "global" or "refined": where the witness came from
  std::size_t sample_size = 0;
};

/// The exact layer only, on a discrete result already computed for `v` (by
/// discrete.solve): the LP vertex (or a repaired neighbour) is checked exactly. Used by
/// the map, which solves its LPs in parallel first. `in_region`, if given, must be
/// sample_in_region(discrete.sample(), region): sample points it marks are not located
/// in the region again (the others are, as without it). Throws std::invalid_argument if
/// its size differs from the sample's.
ProbeResult verify_discrete(const DiscreteAdversary& discrete, const SupportRegion& region, const Vec3& v,
                            const DiscreteAdversary::Result& d, const std::vector<char>* in_region = nullptr);

/// For each sample point, 1 if it lies inside or on the support polygon (or is one of the
/// support points), else 0: the exact test of check_witness, done once per sample point.
std::vector<char> sample_in_region(const SupportSample& sample, const SupportRegion& region);

/// Runs the discrete, continuous and exact layers for `v` against the contact with
/// composite friction cone F, support region of `slider`. Precondition: v nonzero.
ProbeResult probe(const Slider& slider, const CompositeFrictionCone& F, const Vec3& v,
                  const ProbeOptions& options = {});

/// The same with a prepared discrete adversary (its sample and facets; reused across
/// directions by the campaign and the map).
ProbeResult probe(DiscreteAdversary& discrete, const SupportRegion& region, const Vec3& v,
                  const ProbeOptions& options);

}  // namespace pushcert
