#pragma once
// The paper's claims as experiments (Lynch and Mason 1996): one item per proposition,
// theorem and corollary, plus the planning experiments of Section 4 and findings
// beyond the paper. Each item runs its experiment on seeded generated families and on
// the paper's own examples, checks exactly where the claim is exact, measures the
// error where it is not, and returns a record: what was claimed, what was run, what
// was found, whether that reproduces the claim, how long it took, and figures.
//
// Nothing here reads or writes files: the bundled cases and scenes come in through
// Inputs, and reports/ turns the records into HTML, Markdown and JSON.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/case.h"
#include "analysis/planning/scene.h"

namespace pushcert::reproduction {

/// An item's outcome. Failed means the experiment contradicted the claim (or could not
/// be carried out); not run means it was not selected.
enum class Status { kReproduced, kFailed, kNotRun };

/// "reproduced", "failed", "not_run".
const char* to_string(Status s);

/// A drawn set of points: a polyline, a closed polygon or markers. Doubles: figures
/// only.
struct Series {
  enum class Style { kLine, kPolygon, kMarkers, kDashed, kBold };
  std::string label;  ///< shown in the legend (empty: not listed)
  Style style = Style::kLine;
  int color = 0;      ///< index into the report's palette
  std::vector<std::array<double, 2>> points;
};

/// A figure of an item.
struct Figure {
  enum class Kind {
    kPlot,   ///< axes with ticks and labels, optionally logarithmic (log10)
    kPlane,  ///< a drawing in the plane, equal scales (slider frame or world frame)
  };
  Kind kind = Kind::kPlot;
  std::string title;
  std::string caption;  ///< what the figure shows, one or two sentences
  std::string x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<Series> series;
};

/// One row of an item's result table: a quantity and its value, as printed.
struct Fact {
  std::string name;
  std::string value;
};

/// The record of one item.
struct ItemResult {
  std::string id;          ///< "prop1", ..., "sec4", "finding_tipline", ...
  std::string claim;       ///< the claim in one sentence
  std::string section;     ///< where the paper states it, e.g. "Section 2.3, Proposition 1"
  std::string experiment;  ///< what was run, in a few sentences
  std::string result;      ///< what was found, in a few sentences
  Status status = Status::kNotRun;
  long instances = 0;      ///< instances examined (sets, polygons, paths, directions, ...)
  std::string detail;      ///< the key numbers in one line
  std::vector<Fact> facts;
  std::vector<Figure> figures;
  double seconds = 0;      ///< wall-clock time of the experiment
};

/// A bundled case or scene under its file name (without ".json").
struct NamedCase {
  std::string name;
  Case value;
};
struct NamedScene {
  std::string name;
  Scene value;
};

/// What the experiments read: the seed of the generated families, the bundled cases
/// (cases/*.json and cases/library/*.json) and scenes (cases/scenes/*.json), and where
/// to report progress (the fraction of the item done, in [0, 1]; may be empty).
struct Inputs {
  std::uint64_t seed = 1996;
  std::vector<NamedCase> cases;
  std::vector<NamedScene> scenes;
  std::function<void(double)> progress;

  /// The bundled case or scene with that name; throws std::invalid_argument naming it
  /// when it is missing.
  const Case& find_case(const std::string& name) const;
  const Scene& find_scene(const std::string& name) const;
  /// Reports progress if someone listens.
  void report(double fraction) const {
    if (progress) progress(fraction);
  }
};

/// One experiment: its id, the claim and where the paper states it, and the function
/// that runs it. `run` fills experiment, result, status, instances, detail, facts and
/// figures; run_item sets the rest.
struct Experiment {
  std::string id;
  std::string claim;
  std::string section;
  std::function<void(const Inputs&, ItemResult&)> run;
};

/// Runs one experiment and times it. An exception thrown by the experiment makes the
/// item failed, with the exception's message in `detail`: nothing is hidden.
ItemResult run_item(const Experiment& e, const Inputs& in);

/// The record of an experiment that was not selected (status not run).
ItemResult not_run(const Experiment& e);

}  // namespace pushcert::reproduction
