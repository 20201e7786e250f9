// The cost of the results database per part (docs/performance.md, "The results
// database"): reads the database records that a finished `pushcert batch OUT` kept in
// each part's summary.json, then writes them into a fresh database in one transaction
// each, as the batch does, and prints the time per part, the file's size per part, and
// the ratio to a batch time per part given on the command line. Not a test: run it by
// hand,
//
//   build/tests/results_database_bench OUT [BATCH_MS_PER_PART]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/output_files.h"
#include "reports/results_database.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 2) {
    std::fprintf(stderr, "usage: results_database_bench OUT [BATCH_MS_PER_PART]\n");
    return 2;
  }
  const fs::path out = argv[1];
  std::vector<pushcert::PartRecord> records;
  for (const auto& e : fs::directory_iterator(out)) {
    std::string text;
    if (!e.is_directory() || pushcert::read_file_whole((e.path() / "summary.json").string(), &text) !=
                                 pushcert::ReadFailure::kNone)
      continue;
    records.push_back(pushcert::part_record_from_json(nlohmann::json::parse(text).at("record")));
    records.back().file = e.path().filename().string() + ".json";
  }
  if (records.empty()) {
    std::fprintf(stderr, "results_database_bench: no part with a summary.json in %s\n", argv[1]);
    return 1;
  }
  const fs::path db_file = fs::temp_directory_path() / "pushcert_results_database_bench.sqlite";
  fs::remove(db_file);
  std::size_t sets = 0;
  const auto t0 = std::chrono::steady_clock::now();
  {
    pushcert::ResultsDatabase db(db_file.string(), out.string(), "");
    for (const pushcert::PartRecord& r : records) {
      if (db.recorded(r.part) != r.fingerprint) db.put(r);
      sets += r.sets.size();
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double per_part_ms = 1000 * seconds / static_cast<double>(records.size());
  const double bytes = static_cast<double>(fs::file_size(db_file));
  std::printf("%zu parts, %zu sets: %.3f ms per part written (%.1f us per set), %.1f KB per part (%.1f MB in all)\n",
              records.size(), sets, per_part_ms, 1e6 * seconds / static_cast<double>(sets),
              bytes / 1024 / static_cast<double>(records.size()), bytes / 1048576);
  if (argc > 2) {
    const double batch_ms = std::stod(argv[2]);
    std::printf("against %.3f ms per part of the batch: %.2f%% more work (the parent writes while the workers "
                "certify)\n",
                batch_ms, 100 * per_part_ms / batch_ms);
  }
  fs::remove(db_file);
  return 0;
}
