#pragma once
// A small seeded pseudo-random generator whose output is fixed by this file alone.
//
// std::mt19937_64 is portable but the std:: distributions are not (each standard
// library maps raw numbers to ranges its own way), so a generator that must give the
// same library from the same seed on every platform draws its integers here: SplitMix64
// (Steele, Lea and Flood 2014) and an unbiased bounded draw by rejection. No doubles.

#include <cstdint>

namespace pushcert {

/// SplitMix64: a 64-bit state advanced by a fixed odd constant and mixed. Every value of
/// the state is a valid seed; equal seeds give equal sequences everywhere.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : state_(seed) {}

  /// The next raw 64-bit value. O(1).
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  /// A uniform integer in [0, n). Precondition: n > 0. Rejection keeps it unbiased; the
  /// expected number of draws is below 2.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = -n % n;  // 2^64 mod n: values below it are rejected
    for (;;) {
      const std::uint64_t r = next();
      if (r >= limit) return r % n;
    }
  }

  /// A uniform integer in [lo, hi]. Precondition: lo <= hi.
  long long between(long long lo, long long hi) {
    return lo + static_cast<long long>(below(static_cast<std::uint64_t>(hi - lo) + 1));
  }

  /// True with probability percent/100.
  bool percent(unsigned percent) { return below(100) < percent; }

 private:
  std::uint64_t state_;
};

/// A seed for the stream number `index` derived from `seed`, so that streams are
/// independent of how many are drawn (part 7 of a library is the same part whatever the
/// library's size).
inline std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t index) {
  SeededRandom mix(seed ^ (0xD1B54A32D192ED03ull * (index + 1)));
  return mix.next();
}

}  // namespace pushcert
