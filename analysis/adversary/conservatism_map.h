#pragma once
// The conservatism map: how much Stable leaves on the table. A grid of rotation centers over a window of
// the COR plane, both senses, plus a fan of translations, each classified by the
// adversary: inside Stable's region, not refuted by the search ("guaranteed" as far as
// the search can tell) but missed by Stable, or refuted with an exact witness.
//
// The search per direction is the discrete LP over a support sample (doubles); every
// direction whose LP slack is not clearly positive is decided by the exact witness check
// of its LP vertex, so a "refuted" cell always has an exactly verified witness. A "not
// refuted" cell is only the outcome of a search over the sample (docs/adversary.md).

#include <cstddef>
#include <functional>
#include <vector>

#include "analysis/adversary/probe.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/stable.h"

namespace pushcert {

/// One classified direction.
struct MapCell {
  Vec3 v;                 ///< the direction (exact)
  double slack = 0;       ///< the discrete LP's value (smallest slack over the sample)
  bool in_stable = false; ///< in Stable's region (exact)
  bool refuted = false;   ///< refuted with an exactly verified witness
};

/// Settings of a map.
struct MapOptions {
  int grid = 200;               ///< cells per side of the window
  std::size_t samples = 4000;   ///< support sample size of the LP
  int translations = 360;       ///< translation directions around the circle
  int threads = 2;              ///< worker threads for the double LPs and the exact classification
  /// The window: the square [xmin, xmin + side] x [ymin, ymin + side] (slider frame).
  /// side = 0: a default square around the slider, the COF and Stable's extremal rotation
  /// centers within six slider radii, twice their extent.
  Rational xmin{0}, ymin{0}, side{0};
  /// Called on the calling thread (never on a worker), about five times a second and
  /// once at the end, with the phase ("directions"), the directions done and their
  /// total. Empty: no reports.
  std::function<void(const char* phase, std::size_t done, std::size_t total)> progress;
  /// Resuming an interrupted map. The directions are classified in runs of kMapRun
  /// consecutive directions of a fixed order (the ccw cells row by row, odd rows right
  /// to left, then the cw cells likewise, then the translations); a run's outcome
  /// depends only on the run. If `restore` is set it is asked before run `run` is
  /// computed: returning true means it has set slack, in_stable and refuted of every
  /// cell of the run (saved by an earlier computation of the same map) and the run is
  /// not computed again. `save`, if set, is given each computed run, except a run with
  /// a refuted Stable direction, whose witness is not saved: such a run is always
  /// computed. Both are called on worker threads, concurrently; an exception from
  /// either stops the map, which then throws std::runtime_error with its message.
  std::function<bool(std::size_t run, const std::vector<MapCell*>& cells)> restore;
  std::function<void(std::size_t run, const std::vector<const MapCell*>& cells)> save;
};

/// The number of consecutive directions of a run (see MapOptions::restore).
constexpr std::size_t kMapRun = 512;

/// A refutation of one of Stable's own directions: a research finding. `result` holds
/// the exactly verified witness (result.witness, result.facet), as pushcert probe would
/// report it; `pushcert map` writes it as a refutation certificate (docs/certificates.md).
struct StableRefutation {
  Vec3 v;
  ProbeResult result;
};

/// The map and its numbers.
struct ConservatismMap {
  int grid = 0;
  Rational xmin, ymin, side;
  std::size_t samples = 0;
  /// Row-major cells, row 0 at the lowest y, column 0 at the lowest x; cell (i, j) has
  /// its rotation center at the cell's center.
  std::vector<MapCell> ccw, cw;
  std::vector<MapCell> translations;
  std::size_t directions = 0;       ///< all classified directions
  std::size_t stable = 0;           ///< in Stable's region
  std::size_t refuted = 0;          ///< refuted, exact witnesses
  std::size_t guaranteed = 0;       ///< not refuted by the search
  std::size_t guaranteed_in_stable = 0;
  /// Not refuted, outside Stable, and outside Theorem 4's strip on the side of its
  /// sense (ccw on a's side, cw on b's side): there Theorem 4 would make sticking the
  /// only mode if f(v) is in F for every distribution.
  std::size_t guaranteed_missed_outside_strip = 0;
  std::vector<StableRefutation> stable_refuted;  ///< should be empty
  /// guaranteed_in_stable / guaranteed: the share of the (searched) guaranteed set
  /// that Stable finds.
  double share_found_by_stable() const {
    return guaranteed == 0 ? 0.0 : static_cast<double>(guaranteed_in_stable) / static_cast<double>(guaranteed);
  }
  /// Thread time (the workers' wall time, summed over them) spent in the double LPs and
  /// in the exact classification; runs restored from a checkpoint count nothing.
  double seconds_lp = 0;
  double seconds_exact = 0;
  std::size_t runs = 0;           ///< runs of kMapRun directions
  std::size_t runs_restored = 0;  ///< of which restored (MapOptions::restore)
};

/// A square window [xmin, xmin + side] x [ymin, ymin + side] of rotation centers.
struct MapWindow {
  Rational xmin{0}, ymin{0}, side{0};
};

/// The default window of a map (MapOptions::side = 0): the slider, the COF and Stable's
/// extremal rotation centers within six slider radii, twice their extent.
MapWindow default_map_window(const Slider& slider, const StableRegion& region);

/// Computes the map of `region` (Stable's result for a line contact of `slider`).
/// Throws std::invalid_argument for grid < 1 or a negative side.
ConservatismMap conservatism_map(const Slider& slider, const StableRegion& region, const MapOptions& options);

}  // namespace pushcert
