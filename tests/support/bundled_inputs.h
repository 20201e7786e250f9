#pragma once
// The reproduction's inputs from the bundled cases and scenes (PUSHCERT_CASES_DIR), as
// `pushcert reproduce` reads them: cases/*.json and cases/library/*.json by file
// name, cases/scenes/*.json.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/reproduction/reproduction.h"
#include "reports/case_reader.h"
#include "reports/scene_reader.h"

namespace pushcert::test {

inline std::vector<std::filesystem::path> sorted_json(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

inline reproduction::Inputs bundled_inputs(std::uint64_t seed = 1996) {
  const std::filesystem::path root(PUSHCERT_CASES_DIR);
  reproduction::Inputs in;
  in.seed = seed;
  for (const auto& dir : {root, root / "library"})
    for (const auto& f : sorted_json(dir)) in.cases.push_back({f.stem().string(), read_case_file(f.string())});
  for (const auto& f : sorted_json(root / "scenes")) in.scenes.push_back({f.stem().string(), read_scene_file(f.string())});
  return in;
}

}  // namespace pushcert::test
