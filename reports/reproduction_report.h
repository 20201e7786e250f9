#pragma once
// The reproduction report: the records of analysis/reproduction/ as JSON (for
// scripts and for the test that keeps the committed report current), as a
// self-contained HTML page with its figures inline (SVG), and as a Markdown twin whose
// figures are SVG files beside it.

#include <string>
#include <vector>

#include "analysis/reproduction/reproduction.h"

namespace pushcert {

/// What the report says about the run as a whole.
struct ReproductionRun {
  std::uint64_t seed = 0;
  double seconds = 0;  ///< wall-clock time of all items run
};

/// {"seed": S, "seconds": T, "items": [{"id", "claim", "section", "status",
/// "instances", "detail", "seconds", "command", "facts": [{"name", "value"}]}]}, the
/// items in the order given.
std::string reproduction_json(const std::vector<reproduction::ItemResult>& items, const ReproductionRun& run);

/// One SVG document for a figure (a plot with axes, or an equal-scale drawing).
std::string reproduction_figure_svg(const reproduction::Figure& f);

/// The file name of figure k of an item, relative to the report: "figures/<id>-<k>.svg".
std::string reproduction_figure_path(const reproduction::ItemResult& item, std::size_t k);

/// The HTML page: a summary table, then one section per item with the claim, the
/// experiment, the result, its table, its figures and the command that reruns it.
std::string reproduction_html(const std::vector<reproduction::ItemResult>& items, const ReproductionRun& run);

/// The same in Markdown, the figures linked by reproduction_figure_path.
std::string reproduction_markdown(const std::vector<reproduction::ItemResult>& items, const ReproductionRun& run);

}  // namespace pushcert
