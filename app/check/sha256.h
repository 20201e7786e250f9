// SHA-256 (FIPS 180-4), for the case fingerprint of pushcert-check.
#pragma once

#include <string>

namespace check {

// The digest of the bytes of `data`, as 64 lowercase hex digits.
std::string sha256_hex(const std::string& data);

}  // namespace check
