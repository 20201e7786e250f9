// libFuzzer target: the scene reader (docs/scenes.md) on arbitrary bytes either returns a
// scene or throws SceneError. A crash, a sanitizer report, another exception, a leak or
// an input taking over two seconds is a bug.
//
// A scene names its case file by path. So that mutated paths cannot reach devices or
// other files of the machine, an input whose "case" is a string other than the few
// below is skipped (the JSON, every other field and the case's own errors are still
// fuzzed); run from the repository's top folder, the scenes' folder is cases/scenes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "reports/json_document.h"
#include "reports/scene_reader.h"

namespace {

bool allowed_case(const std::string& path) {
  return path == "../library/fig12_slider.json" || path == "../square.json" || path == "../disk.json" ||
         path == "../triangle.json" || path == "missing.json" || path.empty();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pushcert::JsonNode root = pushcert::parse_json_document(text);
    if (root.type == pushcert::JsonNode::Type::kObject)
      if (const pushcert::JsonNode* c = root.find("case"))
        if (c->type == pushcert::JsonNode::Type::kString && !allowed_case(c->text)) return 0;
  } catch (const pushcert::JsonSyntaxError&) {
    // The reader must refuse it too (below).
  }
  try {
    const pushcert::Scene a = pushcert::read_scene(text, "cases/scenes");
    // The reader is a function: the same text gives the same scene.
    const pushcert::Scene b = pushcert::read_scene(text, "cases/scenes");
    if (a.name != b.name || a.slider_case.fingerprint != b.slider_case.fingerprint ||
        a.obstacles.size() != b.obstacles.size() || a.pusher.contacts != b.pusher.contacts)
      __builtin_trap();
  } catch (const pushcert::SceneError&) {
  }
  return 0;
}
