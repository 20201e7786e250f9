#pragma once
// Reading input files whole; writing output files whole or not at all.

#include <string>

namespace pushcert {

/// Writes `contents` to `path` atomically: into a temporary file beside it, then
/// renamed over it, so a reader never sees a half-written file. Creates missing parent
/// directories. Throws std::runtime_error naming the path on failure (and leaves
/// nothing behind).
void write_file_atomically(const std::string& path, const std::string& contents);

/// What read_file_whole found when it fails.
enum class ReadFailure { kNone, kCannotOpen, kCannotRead };

/// Reads the whole file at `path` into *text (one allocation of the file's size and
/// plain read calls). Returns kNone, or why it could not: the file does not open, or a
/// read fails (a directory, an I/O error); *text is then unspecified.
ReadFailure read_file_whole(const std::string& path, std::string* text);

}  // namespace pushcert
