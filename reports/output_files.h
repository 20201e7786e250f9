#pragma once
// Reading input files whole; writing output files whole or not at all.

#include <cstddef>
#include <string>

namespace pushcert {

/// Writes `contents` to `path` atomically: into a temporary file beside it, then
/// renamed over it, so a reader never sees a half-written file, even one that another
/// process or thread is writing at the same moment. The temporary file's name is used
/// by no other writer: ".<name>.<pid>-<n>.tmp" in the same folder, n counting this
/// process's writes. Creates missing parent directories. Throws std::runtime_error
/// naming the path on failure (and leaves nothing behind).
void write_file_atomically(const std::string& path, const std::string& contents);

/// Removes the temporary files that write_file_atomically leaves in `dir` when a
/// process is killed between writing and renaming: those of the files whose names start
/// with `prefix` (all of them for an empty prefix). Only for a folder that the caller
/// owns (holds an OutputLock on, or whose part the caller alone writes): another
/// writer's file in progress would be removed too. Not recursive; a missing folder is
/// no error. Returns how many it removed.
std::size_t remove_temporary_files(const std::string& dir, const std::string& prefix = "");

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
