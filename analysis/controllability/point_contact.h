#pragma once
// Controllability by pushing with point contact (Section 3.2): Prop. 5 and Theorems 2
// and 3, stated on force directions. The slider's motion under one pushing point is
// not predictable (it depends on the support distribution), but for any bounded
// distribution the limit surface maps distinct force directions to distinct velocity
// directions, opposite forces to opposite velocities, pure forces (zero moment about
// the COF) to translations, and the sign of the moment to the sense of rotation.
// Those facts are all the verdicts use; docs/certificates.md states the witnesses.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/case.h"
#include "geometry/wrench_pieces.h"

namespace pushcert {

/// One push a point pusher can make: `force` applied at `at` (slider frame) by the
/// pusher of contact `contact` (an index into Case::contacts).
struct ForcePush {
  std::size_t contact = 0;
  Vec2 at;
  Vec2 force;
  /// (force, at x force): the wrench about the COF.
  Vec3 wrench() const { return {force.x, force.y, cross(at, force)}; }
};

/// The convex pieces of the wrenches the pusher of a point-type contact can apply.
/// Precondition: c.contacts[contact] is a point-type contact (throws otherwise).
std::vector<WrenchPiece> contact_pieces(const Case& c, std::size_t contact);

/// Verdicts for a set of point-type contacts.
struct PointSetVerdicts {
  std::vector<std::size_t> contacts;  ///< indices into Case::contacts, increasing

  /// Prop. 5: two force directions, not both pure, not opposite (and distinct).
  bool controllable = false;
  enum class ControlKind { kForcePair, kPureOnly, kOneLine };
  ControlKind control_kind = ControlKind::kPureOnly;
  ForcePush f1, f2;  ///< kForcePair
  Vec3 line;         ///< kOneLine: every available wrench is parallel to it

  /// STLC: true with two independent opposite force pairs (and, when both are pure,
  /// forces of both moment signs); false when every force is pure, all moments have
  /// one sign, or all wrenches lie on one line (then the velocities do too); unknown
  /// (nullopt) otherwise: then it depends on the support distribution.
  std::optional<bool> stlc;
  enum class StlcKind { kOppositePairs, kPureOnly, kOneSense, kOneLine, kUndetermined };
  StlcKind stlc_kind = StlcKind::kUndetermined;
  struct OppositePair {
    ForcePush plus, minus;  ///< minus.wrench() is a negative multiple of plus.wrench()
  };
  std::vector<OppositePair> pairs;  ///< kOppositePairs: two
  std::vector<ForcePush> spin;      ///< kOppositePairs with both pairs pure: m > 0, m < 0
  bool ccw_only = false;            ///< kOneSense: every moment >= 0 (else every one <= 0)
};

/// Decides the set (point-type contacts of `c`, no duplicates; throws
/// std::invalid_argument otherwise, or when the case's support is a set of points:
/// Prop. 5 assumes a bounded support distribution). Exact.
PointSetVerdicts certify_point_set(const Case& c, std::vector<std::size_t> contacts);

}  // namespace pushcert
