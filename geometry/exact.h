#pragma once
// The one exact number type of pushcert and the small exact vector types built on it.
//
// Every predicate and construction in geometry/ and analysis/ is computed in these
// types. Doubles appear only in named adapters (to_double, for drawing and as optimizer
// start points), never in a decision.

#include <CGAL/Gmpq.h>

#include <cstddef>
#include <string>

namespace pushcert {

/// An exact rational number (GMP mpq through CGAL).
using Rational = CGAL::Gmpq;

/// Sign of an exact rational: -1, 0 or +1.
int sign(const Rational& q);

/// Canonical text of a rational: "p" for integers, "p/q" otherwise, lowest terms,
/// the sign on the numerator ("-3/4"). Identical input gives identical text.
std::string to_string(const Rational& q);

/// Nearest double; for drawing and optimizer start points only.
double to_double(const Rational& q);
/// The double x exactly, as a rational. Throws std::invalid_argument naming `what` when x
/// is infinite or NaN (a computation in doubles that overflowed on a number of the
/// input), which no rational represents.
Rational rational_of_double(double x, const char* what);
/// q reduced into [0, period) exactly (q - period * floor(q / period)); period > 0.
/// Angles in degrees are reduced before they meet doubles, whatever their size.
Rational reduced_modulo(const Rational& q, const Rational& period);
/// A copy of q with storage of its own (Rational copies share reference-counted
/// storage; threads that each work on their own copies never touch a shared count).
Rational unshared(const Rational& q);

/// An exact planar vector or point. The frame is the caller's: say it in names.
struct Vec2 {
  Rational x{0};
  Rational y{0};
};

/// An exact vector of R^3: a velocity (vx, vy, w) or a wrench (fx, fy, m).
struct Vec3 {
  Rational x{0};
  Rational y{0};
  Rational z{0};
};

bool operator==(const Vec2& a, const Vec2& b);
bool operator!=(const Vec2& a, const Vec2& b);
Vec2 operator+(const Vec2& a, const Vec2& b);
Vec2 operator-(const Vec2& a, const Vec2& b);
Vec2 operator-(const Vec2& a);
Vec2 operator*(const Rational& s, const Vec2& a);
Rational dot(const Vec2& a, const Vec2& b);
/// z-component of the cross product: a.x*b.y - a.y*b.x.
Rational cross(const Vec2& a, const Vec2& b);
/// Rotation by +90 degrees (counterclockwise): J a = (-a.y, a.x).
Vec2 perp(const Vec2& a);
/// Rotation by -90 degrees (clockwise): J^T a = (a.y, -a.x).
Vec2 perp_cw(const Vec2& a);
Rational squared_length(const Vec2& a);

bool operator==(const Vec3& a, const Vec3& b);
bool operator!=(const Vec3& a, const Vec3& b);
Vec3 operator+(const Vec3& a, const Vec3& b);
Vec3 operator-(const Vec3& a, const Vec3& b);
Vec3 operator-(const Vec3& a);
Vec3 operator*(const Rational& s, const Vec3& a);
Rational dot(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);
bool is_zero(const Vec3& a);
/// det(a, b, c) = a . (b x c).
Rational det(const Vec3& a, const Vec3& b, const Vec3& c);

/// The canonical representative of the ray through a nonzero vector: the positive
/// multiple with coprime integer components. Two vectors span the same ray if and only
/// if their primitive forms are equal. Precondition: a is nonzero (throws otherwise).
Vec3 primitive(const Vec3& a);
/// The same for a planar vector.
Vec2 primitive(const Vec2& a);

/// 128-bit integer forms of integer vectors, for the fast paths of the exact
/// constructions and predicates: components below 2^kWideBits = 2^41 in magnitude give
/// cross products below 2^83 and determinants below 6 * 2^123 < 2^127.
__extension__ using Wide = __int128;  // GCC and Clang
inline constexpr std::size_t kWideBits = 41;
/// Every component an integer (denominator 1).
bool is_integral(const Vec3& v);
/// The components of an integral vector as 128-bit integers, if each is below
/// 2^kWideBits in magnitude; false otherwise (out is then unspecified).
bool to_wide(const Vec3& v, Wide out[3]);

/// primitive(a x b), or the zero vector when a and b are parallel. The same result as
/// primitive(cross(a, b)), computed in integers when a and b have integer components:
/// 128-bit ones when they are below 2^41 in magnitude, GMP integers otherwise.
Vec3 primitive_cross(const Vec3& a, const Vec3& b);

/// Strict lexicographic order (x, then y, then z); for deterministic sorting.
bool lex_less(const Vec3& a, const Vec3& b);

}  // namespace pushcert
