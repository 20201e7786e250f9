#pragma once
// The checkpoint of an unfinished `pushcert map`: its finished runs of directions, kept
// in DIR/map.partial/ so that a map stopped at any moment (killed, out of power) goes on
// where it was when it is run again with the same case and options.
//
// DIR/map.partial/key holds what the map is of (a digest of the case's fingerprint, the
// contact, the grid, the window, the sample and translation counts, and the program
// that computes it); each finished run is one file, run-NNNNNN, written whole or not at
// all, holding that key, its run index, and per direction its LP slack (a hexadecimal
// double, exact) and its two classes. A checkpoint of another map is cleared; a run
// file that does not read back exactly as written is computed again. The folder is
// removed once map.json and map.svg are written.

#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "analysis/adversary/conservatism_map.h"

namespace pushcert::cli {

class MapCheckpoint {
 public:
  /// Opens (or starts) the checkpoint in `out_dir` for a map whose inputs are
  /// summarised by `what` (any text that changes when the map would). Throws
  /// std::runtime_error naming the path if the folder cannot be made or written.
  MapCheckpoint(const std::string& out_dir, const std::string& what);
  /// MapOptions::restore and MapOptions::save; thread-safe.
  bool restore(std::size_t run, const std::vector<MapCell*>& cells) const;
  void save(std::size_t run, const std::vector<const MapCell*>& cells) const;
  /// Removes the folder (after the map's outputs are written). Throws std::runtime_error
  /// naming the path on failure.
  void remove() const;
  const std::string& folder() const { return folder_; }

 private:
  std::string run_path(std::size_t run) const;
  std::string folder_, key_;
};

/// The text a checkpoint key of a map is made from: the case's fingerprint (the SHA-256
/// of its canonical text, which holds every value the map depends on), the contact and
/// the options that decide the result (not the thread count, which does not), and the
/// size and modification time of the running program.
std::string map_checkpoint_inputs(const std::string& case_fingerprint, const std::string& contact,
                                  const MapOptions& o);

}  // namespace pushcert::cli
