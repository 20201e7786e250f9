#pragma once
// The command line's progress bar on a terminal (stderr): one line, redrawn.

#include <cstddef>
#include <ostream>
#include <string>

namespace pushcert::cli {

/// Draws "\r<before>[#####.....] done/total <after>" on `err` and flushes; at done ==
/// total it ends the line. For a terminal only (the caller checks isatty).
void draw_progress_bar(std::ostream& err, const std::string& before, std::size_t done, std::size_t total,
                       const std::string& after);

}  // namespace pushcert::cli
