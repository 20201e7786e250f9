#pragma once
// SHA-256 (FIPS 180-4), for case fingerprints in certificates.

#include <string>

namespace pushcert {

/// The SHA-256 digest of `data` as 64 lowercase hex digits. O(size).
std::string sha256_hex(const std::string& data);

}  // namespace pushcert
