#pragma once
// Reading input files whole; writing output files whole or not at all.

#include <cstddef>
#include <string>

namespace pushcert {

/// Writes `contents` to `path` atomically: into a temporary file beside it, then
/// renamed over it, so a reader never sees a half-written file. Creates missing parent
/// directories. Throws std::runtime_error naming the path on failure (and leaves
/// nothing behind).
void write_file_atomically(const std::string& path, const std::string& contents);

/// Writes `contents` to `path` directly (created or truncated), one system call fewer
/// than write_file_atomically and no rename: for files that a later atomic file marks
/// as complete (a batch's part folder is done when its summary.json is in place), so
/// that a reader who trusts only marked files never sees a half-written one. Creates
/// missing parent directories. Throws std::runtime_error naming the path on failure
/// (and removes what it wrote).
void write_file_in_place(const std::string& path, const std::string& contents);

/// What read_file_whole found when it fails.
enum class ReadFailure { kNone, kCannotOpen, kCannotRead, kTooLarge };

/// Reads the whole file at `path` into *text (one allocation of the file's size and
/// plain read calls). Returns kNone, or why it could not: the file does not open, a
/// read fails (a directory, an I/O error), or it holds more than `max_bytes` (found
/// before reading for a regular file, while reading for others); *text is then
/// empty.
ReadFailure read_file_whole(const std::string& path, std::string* text,
                            std::size_t max_bytes = static_cast<std::size_t>(-1));

}  // namespace pushcert
