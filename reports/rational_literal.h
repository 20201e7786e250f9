#pragma once
// Exact rational literals of the case format: "3", "-0.1", "2.5e-3", "1/3".

#include <cstddef>
#include <optional>
#include <string>

#include "geometry/exact.h"

namespace pushcert {

/// The largest numerator and denominator a literal may denote, in bits (about 4,900
/// decimal digits): beyond this exact arithmetic on the input gets slow for no
/// geometric purpose, so such numbers are refused.
inline constexpr unsigned long kMaxLiteralBits = 16384;
/// The longest literal text read; longer text is refused before any conversion.
inline constexpr std::size_t kMaxLiteralLength = 10000;

/// Parses a literal straight into an exact rational, never through a double:
/// an optional sign, then digits with an optional fraction and exponent
/// ("-12.5e-3", ".5" and "5." too), or "p/q" with integer p and positive digits q.
/// On failure returns nullopt and sets *why to the reason (quoting at most 40
/// characters of the text). Exponents beyond +-10000, text longer than
/// kMaxLiteralLength and values whose numerator or denominator exceeds
/// kMaxLiteralBits are refused (they would be astronomically large exact numbers). O(length)
/// for literals of up to 18 digits per integer (machine integers, one canonical mpq);
/// longer ones go through GMP's string conversion.
std::optional<Rational> parse_rational_literal(const std::string& text, std::string* why);

}  // namespace pushcert
