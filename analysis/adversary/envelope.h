#pragma once
// Proofs that a velocity direction is in V_F for every support distribution: the
// envelope certificate (docs/adversary.md, "Certified directions"; its document and the
// checker's rules are in docs/certificates.md, "Certified regions").
//
// For a line contact, a rotation v with center c and each facet n_k of the composite
// friction cone F, the facet value of a unit mass at x is c_k(x) = n_k . g(x; v). Every
// distribution with its COF at the origin gives n_k . f(v) = sum m_i c_k(x_i), so
// n_k . f(v) >= alpha_k >= 0 for all of them as soon as an affine L_k(x) = alpha_k +
// beta_k . x lies below c_k on the whole support region S (at c, where the wrench is
// set-valued, below every value). The certifier proposes beta_k from the dual of the
// discrete LP over a sample (alpha_k = 0, which leaves the LP's value as the margin at
// the sample points) and proves c_k >= L_k on S by a quadtree of boxes on each of which
// an interval bound (outward rounding) of c_k - L_k is >= 0. A box the bound cannot
// settle is split; a dip of c_k - L_k between sample points joins the LP, which is solved
// again. Everything that decides is rigorous: the LP only proposes.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/exact.h"
#include "geometry/slider.h"
#include "geometry/stable.h"

namespace pushcert {

/// One facet's part of an envelope certificate: L(x) = alpha + beta . x below the facet
/// value on the support region, and the cover on which that is proved.
struct EnvelopeFacet {
  Vec3 normal;        ///< the facet's exact inward normal (primitive)
  Rational alpha{0};  ///< >= 0
  Vec2 beta;
  /// The quadtree of the root square in preorder, '1' = split into (low x, low y),
  /// (high x, low y), (low x, high y), (high x, high y), '0' = leaf; "0" for a support
  /// region of points, where the bound is proved at each point.
  std::string tree;
  std::size_t leaves = 0;  ///< leaves of the tree
};

/// A proof that the rotation v is in V_F for every support distribution with the COF at
/// the origin (not yet that it is stable: see outside_theorem4_strip).
struct EnvelopeCertificate {
  Vec3 v;
  Rational x0, y0, side;  ///< the root square [x0, x0 + side] x [y0, y0 + side]
  std::vector<EnvelopeFacet> facets;
};

/// Why the certifier gave up on a direction.
enum class EnvelopeFailure {
  kNone,
  kTranslation,     ///< w = 0: translations are decided exactly elsewhere (f(v) is fixed)
  kLpNotPositive,   ///< the discrete LP's value of some facet is not positive
  kCoverTooDeep,    ///< a box at the depth limit or beyond the box budget stayed unproved
  kDipPersists,     ///< c_k - L_k < 0 between sample points after every LP round
};
const char* to_string(EnvelopeFailure failure);

struct EnvelopeOptions {
  std::size_t lp_samples = 800;   ///< the LP's base sample of the support region
  int max_depth = 24;             ///< quadtree levels below the root square
  std::size_t box_budget = 40000; ///< boxes bounded per facet and LP round
  int lp_rounds = 4;              ///< LP solves per facet (each adds the dips found)
  /// alpha_k as this share of the LP's value (0: alpha = 0, all of the value left as
  /// slack for the cover). A positive alpha makes the certificate hold for centers of
  /// friction displaced by up to alpha_k / |beta_k| (cof_radius_holds).
  double alpha_share = 0;
};

/// Whether the certificate holds for every center of friction within `radius` of the
/// nominal one: alpha_k >= radius |beta_k| for every facet (every distribution with its
/// COF at d gives n_k . f(v) >= alpha_k + beta_k . d). Exact (squares compared).
bool cof_radius_holds(const EnvelopeCertificate& cert, const Rational& radius);

/// Theorem 4's condition for a rotation: its center lies outside the strip
/// perpendicular to the contact that holds the slider polygon, ccw centers on a's side,
/// cw centers on b's side. Exact. False for translations.
bool outside_theorem4_strip(const Slider& slider, const StableRegion& region, const Vec3& v);

/// Builds envelope certificates for the directions of one line contact. Not thread-safe
/// (it keeps LP warm starts and scratch space): one instance per thread.
class EnvelopeCertifier {
 public:
  /// Precondition: `region` is Stable's result for a line contact of `slider` with a
  /// composite friction cone other than {0}.
  EnvelopeCertifier(const Slider& slider, const StableRegion& region, const EnvelopeOptions& options = {});
  ~EnvelopeCertifier();
  EnvelopeCertifier(const EnvelopeCertifier&) = delete;
  EnvelopeCertifier& operator=(const EnvelopeCertifier&) = delete;

  /// A certificate that v is in V_F for every distribution, or nothing (with the reason
  /// in *failure when given). Deterministic given the directions certified since the
  /// last restart().
  std::optional<EnvelopeCertificate> certify(const Vec3& v, EnvelopeFailure* failure = nullptr);
  /// Forgets the LP warm starts.
  void restart();
  /// Sets EnvelopeOptions::alpha_share for the next certificates.
  void set_alpha_share(double share);
  /// A restarted certifier with this one's set-up (the support's classified boxes, the
  /// LP's sample), for another thread: the set-up is most of a certifier's cost when it
  /// certifies only a few hundred directions. The box counter starts at 0.
  std::unique_ptr<EnvelopeCertifier> clone() const;

  /// The root square of every certificate (dyadic, containing the support region).
  const Rational& x0() const;
  const Rational& y0() const;
  const Rational& side() const;

  /// Boxes bounded so far, over all calls (for the performance notes).
  std::size_t boxes_bounded() const;

  struct Impl;

 private:
  explicit EnvelopeCertifier(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pushcert
