// pushcert-check: the case file (docs/case-format.md) read with GMP rationals, its
// canonical text (docs/certificates.md), the eight band half-spaces of Stable
// (docs/stable.md) and the wrench pieces of point-type contacts (docs/certificates.md,
// "Point-contact sets") re-derived from first principles. Nothing here is shared with the
// pushcert libraries: the checker is an independent second implementation.
//
// A slider is a polygon ("vertices") or a disk ("circle", docs/certificates.md, "Disk
// sliders"): a disk has only point contacts on its circle and boundary contacts, and its
// boundary has no finite set of wrench generators.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "json.h"

namespace check {

using Q = mpq_class;
struct Vec2 {
  Q x, y;
};
using Vec3 = std::array<Q, 3>;
// A point of a list scaled to integers (scaled_to_integers). When both coordinates are
// below 2^62 in magnitude (`small`), sx and sy hold them as machine integers: then every
// difference of two such coordinates fits in 64 bits, and a sum of two products of
// differences in 128 bits, so the orientation and dot-product signs of small points are
// computed exactly without GMP (decimal parts scale to small integers).
struct Z2 {
  mpz_class x, y;
  bool small = false;
  std::int64_t sx = 0, sy = 0;
};
// Sets z.small, z.sx and z.sy from z.x and z.y.
void set_small(Z2& z);

// Exit codes of the checker (docs/certificates.md) and the failure that carries one.
enum Code { kOk = 0, kUsage = 1, kMalformed = 2, kRefuted = 3, kWrongCase = 4 };
struct Failure : std::runtime_error {
  int code;
  Failure(int c, const std::string& message) : std::runtime_error(message), code(c) {}
};
[[noreturn]] void malformed(const std::string& message);
[[noreturn]] void refuted(const std::string& message);

// An exact rational from a literal: [+-]p/q with digit strings p, q (q != 0), or
// [+-]digits[.digits][(e|E)[+-]digits] with at least one mantissa digit and an exponent
// of at most 10000 in magnitude. Returns false on anything else.
bool parse_rational(const std::string& text, Q* out);
// The same for the literals that fit machine integers ([+-]p, [+-]p/q, [+-]p.f with at
// most 19 digits in each of p and q, and in p and f together), parsed without GMP's
// string conversion; false for anything else, which parse_rational then decides.
bool parse_small_rational(const std::string& text, Q* out);
// The checker's limits (docs/certificates.md): a number's literal, and the two files.
// Beyond them an input is malformed, so that no input makes the checker run for minutes
// or exhaust memory. Everything pushcert writes for a case within the case format's
// limits is far within these.
inline constexpr std::size_t kMaxNumberChars = 1000000;
inline constexpr std::size_t kMaxCaseFileBytes = 256u << 20;         // 256 MiB
inline constexpr std::size_t kMaxCertificateFileBytes = 64u << 20;   // 64 MiB

// The number at JSON path `path` whose literal is `text`, exactly (parse_rational);
// malformed, naming the path and showing at most the start of a long literal, when it is
// not one or is longer than kMaxNumberChars.
Q exact_number(const std::string& text, const std::string& path);

// Lowest terms, sign on the numerator: "3", "-3/4", "0".
std::string str(const Q& q);
std::string str(const Vec3& v);  // "(a, b, c)"
std::string str(const Vec2& v);  // "(x, y)"

struct CaseContact {
  // kEdge, kSegment: line contacts; kPoint ("at"), kPointEdge (a point pusher anywhere on
  // a polygon edge) and kBoundary (anywhere on the boundary): point-type contacts.
  enum class Kind { kEdge, kSegment, kPoint, kPointEdge, kBoundary };
  std::string id;
  Kind kind = Kind::kEdge;
  long edge = 0;            // kEdge, kPointEdge
  Vec2 p, q;                // kSegment: from, to; kPoint: at, normal (if has_normal)
  bool has_normal = false;  // kPoint
  bool is_line() const { return kind == Kind::kEdge || kind == Kind::kSegment; }
};

struct Case {
  enum class Support { kDefault, kPolygon, kPoints };
  // As given in the file (case frame).
  std::string name;
  Q mu;
  std::vector<Vec2> vertices;  // a polygon slider; empty for a disk
  bool disk = false;           // a disk slider: center, radius; support default (the disk)
  Vec2 center;
  Q radius;
  std::optional<Vec2> cof_given;
  Support support_kind = Support::kDefault;
  std::vector<Vec2> support_given;
  // Holes of a support polygon (case frame): no support point lies strictly inside one.
  std::vector<std::vector<Vec2>> holes_given;
  std::vector<CaseContact> contacts;
  // Derived.
  Vec2 cof;                   // case frame
  std::vector<Vec2> support;  // support vertices or points, slider frame (polygon sliders)
  std::vector<std::vector<Vec2>> holes;  // the holes, slider frame
  Q r2;                       // max |x - COF|^2 over the support (polygon sliders; 0 for a disk)
  // The vertices and the support points (case frame) scaled to integers, each list by
  // its own positive factor: the signs of orientations and the order of dot products
  // with one direction are those of the rational points, and integers need no gcds.
  std::vector<Z2> vertices_z, support_z;

  const CaseContact* find(const std::string& id) const;
};

// The points times the lcm of all their coordinates' denominators: integers, in order.
std::vector<Z2> scaled_to_integers(const std::vector<Vec2>& points);

// Reads and validates a case document. Throws Failure(kMalformed) naming the JSON path.
Case read_case(const Json& root);

// The canonical case text whose SHA-256 is the fingerprint.
std::string canonical_text(const Case& c);

// The eight band half-spaces of Stable, index k has label kLabels[k]: band k/2, its
// low line (k even) or its high line (k odd).
extern const std::array<const char*, 8> kLabels;

struct Band {
  const char* source;  // friction_right, friction_left, endpoint_a, endpoint_b
  Vec2 d;
  Q low, high;
  bool ccw_low;  // the ccw side is "low"
};

struct LineGeometry {
  Vec2 a, b, n;                   // slider frame; n = perp(b - a) points into the slider
  std::array<Band, 4> bands;
  std::array<Vec3, 8> halfspaces;  // primitive normals: a . v >= 0
};

// Throws Failure(kRefuted) when the contact does not lie on the convex hull of the slider
// (or the slider is a disk).
LineGeometry line_geometry(const Case& c, const CaseContact& contact);

// The positive multiple with coprime integer components (zero stays zero).
Vec3 primitive(const Vec3& v);

// ---------------------------------------------------------------- point-type contacts

// cone(g1, g2): the angle from g1 to g2 is below 180 degrees; g1 = g2 (a ray) is allowed.
struct ForceCone {
  Vec2 g1, g2;
};
// f != 0 and f = a g1 + b g2 with a, b >= 0, decided with exact cross and dot products.
bool in_cone(const ForceCone& c, const Vec2& f);

// One place of a pusher: the closed segment [a, b] (a = b: one point) of the slider
// boundary, slider frame, and the cones of forces it may apply there; or (circle) the
// whole circle of a disk, |at - a|^2 = r2 with a the center, where the pusher may apply
// FC(a - at).
struct Piece {
  std::string name;               // "the point (0, -1)", "edge 0", "vertex 1", "the circle ..."
  Vec2 a, b;
  std::vector<ForceCone> cones;   // friction cones first, then at a boundary vertex cone(n_{k-1}, n_k)
  std::size_t friction_cones = 0; // the first ones: the generators' directions
  bool circle = false;            // a disk's boundary: a = b the center, r2 the squared radius, mu
  Q r2 = 0, mu = 0;               // the friction coefficient of FC(a - at); no cones listed
};

struct PointGeometry {
  std::vector<Piece> pieces;
  std::vector<Vec3> generators;   // (d, q x d): q the piece's end points, d its friction cones' edges
  // A disk's boundary contact: infinitely many places, no finite set of generators (the
  // generators above do not span its wrenches). Only "pure_only" can be established for
  // it, when pure_disk holds: mu = 0 and the center is the COF (every force is normal,
  // through the center).
  bool disk_boundary = false;
  bool pure_disk = false;
};

// The pieces and generators of the table of docs/certificates.md. Throws Failure(kRefuted)
// for a point contact the case file may not have: off the boundary, at a vertex without
// a normal or with one outside the adjacent edge normals, or on an edge with a normal that
// is not a positive multiple of the edge's inward normal. On a disk, a point contact has
// its one piece (normal center - at) and the boundary one circle piece.
PointGeometry point_geometry(const Case& c, const CaseContact& contact);

// Empty when the pusher can apply `force` at `at` (slider frame); otherwise the reason.
std::string cannot_apply(const PointGeometry& g, const Vec2& at, const Vec2& force);

}  // namespace check
