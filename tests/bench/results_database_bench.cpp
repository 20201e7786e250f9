// The cost of the results database per part (docs/performance.md, "The results
// database"): reads the records of a finished `pushcert batch OUT` from its
// OUT/library.sqlite, then writes them into a fresh database in one transaction each,
// as the batch does, and prints the time per part, the file's size per part, and
// the ratio to a batch time per part given on the command line. Not a test: run it by
// hand,
//
//   build/tests/results_database_bench OUT [BATCH_MS_PER_PART]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <map>

#include "reports/results_database.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 2) {
    std::fprintf(stderr, "usage: results_database_bench OUT [BATCH_MS_PER_PART]\n");
    return 2;
  }
  const fs::path out = argv[1];
  // The records as the batch wrote them, read back from its database.
  const std::string source = (out / "library.sqlite").string();
  std::map<std::string, pushcert::PartRecord> by_part;
  for (const auto& row : pushcert::query_results(source, "SELECT * FROM parts", {}).rows) {
    pushcert::PartRecord& r = by_part[row[0].text];
    r.part = row[0].text, r.file = row[1].text, r.fingerprint = row[2].text, r.status = row[3].text;
    r.error = row[4].text, r.vertices = std::stoul(row[5].text), r.line_contacts = std::stoul(row[7].text);
    r.controllable = row[8].text == "1", r.stlc = row[9].text == "1";
  }
  for (const auto& row :
       pushcert::query_results(source, "SELECT * FROM contacts ORDER BY part, contact_index", {}).rows)
    by_part[row[0].text].contacts.push_back({row[2].text, row[3].text, row[4].text, row[5].text, row[6].text,
                                             row[7].text});
  for (const auto& row : pushcert::query_results(source, "SELECT * FROM contact_sets ORDER BY part, set_index", {}).rows) {
    pushcert::SetRecord s;
    s.role = row[2].text, s.members_text = row[3].text, s.controllable = row[5].text == "1";
    if (row[6].type != pushcert::QueryValue::Type::kNull) s.stlc = row[6].text == "1";
    s.minimal_stlc = row[7].text == "1";
    s.friction_margin = row[9].text, s.cof_margin = row[11].text, s.certificate = row[12].text;
    s.certificate_sha256 = row[13].text, s.checker_exit = std::stoi(row[14].text), s.checker_message = row[15].text;
    by_part[row[0].text].sets.push_back(s);
  }
  for (const auto& row :
       pushcert::query_results(source, "SELECT * FROM set_members ORDER BY part, set_index, contact_index", {}).rows)
    by_part[row[0].text].sets[std::stoul(row[1].text)].members.push_back(std::stoul(row[2].text));
  std::vector<pushcert::PartRecord> records;
  for (auto& [name, r] : by_part) records.push_back(std::move(r));
  if (records.empty()) {
    std::fprintf(stderr, "results_database_bench: no part in %s\n", source.c_str());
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
