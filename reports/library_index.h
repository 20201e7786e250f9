#pragma once
// The index of a certified part library (OUT/index.html and its pages), made to open
// fast at any size: a summary first (counts, the parts that need a look, histograms as
// SVG), then the rows of the parts, on pages of a bounded size once there are many.

#include <cstddef>
#include <string>
#include <vector>

namespace pushcert {

/// One row of a batch index.
struct IndexRow {
  std::string part;         ///< file stem of the case
  std::string report_link;  ///< relative link to its report (empty for a bad part)
  std::string error;        ///< the reader's message for a bad part (else empty)
  std::size_t line_contacts = 0;
  bool controllable = false;  ///< with all line contacts together
  bool stlc = false;          ///< with all line contacts together
  std::string minimal_stlc;   ///< the smallest minimal STLC set, ids joined by ", "
  std::size_t minimal_stlc_size = 0;  ///< its size (0: none)
  std::string margins;        ///< its friction and COF margins, in words (empty if none)
  double delta_fraction = -1;  ///< its friction margin over mu, for the histogram (-1: none)
  double epsilon = -1;         ///< its COF margin, for the histogram (-1: none)
  bool all_checked = false;    ///< every certificate accepted by pushcert-check
};

/// One file of the index: its path relative to OUT, and its text.
struct IndexPage {
  std::string path;
  std::string html;
};

/// The most rows index.html lists itself; a library with more gets pages of this many.
inline constexpr std::size_t kIndexRowsPerPage = 1000;

/// The index of `rows` (in the order given: the library's, by file name), titled
/// `title`. index.html holds the summary (how many parts are analysed, bad, rejected by
/// the checker, controllable and STLC with all their contacts; the bad and rejected
/// parts by name, the first 200 of each; histograms of the line contacts per part, of
/// the size of the minimal STLC set, and of the margins), then the rows themselves when
/// there are at most `rows_per_page`, otherwise a list of the pages, each with its first
/// and last part, in index-page-0001.html, ... (beside index.html), each page with `rows_per_page` rows (the
/// last fewer) and links to its neighbours and the index. Self-contained HTML and SVG,
/// no script, deterministic: the same rows give the same bytes. O(rows) time and size.
std::vector<IndexPage> library_index(const std::string& title, const std::vector<IndexRow>& rows,
                                     std::size_t rows_per_page = kIndexRowsPerPage);

}  // namespace pushcert
