#pragma once
// SHA-256 (FIPS 180-4), for case fingerprints in certificates and the certificates'
// digests in a library's results database.

#include <string>
#include <vector>

namespace pushcert {

/// How a digest is computed: portable C++, or the processor's SHA extensions (x86-64
/// SHA-NI, about ten times faster), where it has them. Both give the same digest.
enum class Sha256Engine { kPortable, kShaExtensions };

/// The engines this processor runs: kPortable, and kShaExtensions where available.
std::vector<Sha256Engine> sha256_engines();

/// The SHA-256 digest of `data` as 64 lowercase hex digits, by the fastest engine this
/// processor runs. O(size).
std::string sha256_hex(const std::string& data);

/// The same digest by the given engine (for tests that compare engines). Throws
/// std::invalid_argument for an engine that this processor does not run.
std::string sha256_hex(const std::string& data, Sha256Engine engine);

}  // namespace pushcert
