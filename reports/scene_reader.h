#pragma once
// Reader for planning scene files (docs/scenes.md).

#include <cstddef>
#include <string>

#include "analysis/planning/scene.h"
#include "reports/case_reader.h"

namespace pushcert {

/// The scene format's limits (docs/scenes.md): beyond them a scene is refused, naming the
/// field, instead of being planned for hours or exhausting memory. The planner tests every
/// motion against every obstacle edge, so its time grows with their number.
inline constexpr std::size_t kMaxSceneFileBytes = 64u << 20;         ///< the scene file (64 MiB)
inline constexpr std::size_t kMaxSceneObstacles = 10000;             ///< entries of "obstacles"
inline constexpr std::size_t kMaxSceneObstacleVertices = 100000;     ///< vertices of all obstacles together
inline constexpr std::size_t kMaxScenePusherVertices = 1000;         ///< vertices of "pusher.polygon"

/// A scene file that cannot be used; `path()` is the JSON path of the offending field.
/// Errors inside the referenced case file are reported under "case".
class SceneError : public CaseError {
 public:
  using CaseError::CaseError;
};

/// Parses and validates the text of a scene; `base_dir` is the folder that a relative
/// "case" path is resolved against. Throws SceneError naming the first bad field.
Scene read_scene(const std::string& json_text, const std::string& base_dir);

/// Reads a scene file from disk (its case path is relative to the file's folder).
Scene read_scene_file(const std::string& file_path);

}  // namespace pushcert
