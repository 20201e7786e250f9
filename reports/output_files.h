#pragma once
// Writing output files whole or not at all.

#include <string>

namespace pushcert {

/// Writes `contents` to `path` atomically: into a temporary file beside it, then
/// renamed over it, so a reader never sees a half-written file. Creates missing parent
/// directories. Throws std::runtime_error naming the path on failure (and leaves
/// nothing behind).
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace pushcert
