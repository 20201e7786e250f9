#pragma once
// The results database of a part library: OUT/library.sqlite, written by `pushcert
// batch` and `pushcert merge` beside the index, read by `pushcert query` and by the
// Python package (pushcert.library). The schema is docs/reports.md, "The results
// database"; every part is written in one transaction, so a run that is killed leaves
// a database that holds whole parts only, and the rerun completes it.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

struct sqlite3;

namespace pushcert {

/// One contact of a part, as the database keeps it: its id and type, and for a line
/// contact its two ends (slider frame, exact rationals as text).
struct ContactRecord {
  std::string id;
  std::string type;  ///< "line", "point", "point_edge", "boundary"
  std::string ax, ay, bx, by;  ///< empty unless a line contact
};

/// One certified contact set of a part.
struct SetRecord {
  std::string role;  ///< "alone", "all", "minimal_stlc" (a minimal set not listed as another role);
                     ///< "point_alone", "point_all"
  std::vector<std::size_t> members;  ///< contact indices, increasing
  std::string members_text;           ///< the ids joined by "+"
  bool controllable = false;
  std::optional<bool> stlc;  ///< unknown for some point sets (it depends on the support)
  bool minimal_stlc = false;  ///< one of the minimum-size STLC sets of line contacts (at most 20 listed)
  std::string friction_margin, cof_margin;  ///< exact, as text; empty when not computed
  std::string certificate;                  ///< path relative to OUT ("part/x.cert.json")
  std::string certificate_sha256;
  int checker_exit = -1;  ///< pushcert-check's exit code: 0 accepted
  std::string checker_message;  ///< its verdict line (the database keeps it only when not accepted)
};

/// One part of a library.
struct PartRecord {
  std::string part;         ///< the case file's stem
  std::string file;         ///< the case file as the batch found it
  std::string fingerprint;  ///< the case's fingerprint; empty for a bad part
  std::string status;       ///< "certified", "rejected" (a certificate not accepted), "bad_input"
  std::string error;        ///< the reader's message for a bad part
  std::size_t vertices = 0, line_contacts = 0;
  bool controllable = false, stlc = false;  ///< all line contacts together
  std::vector<ContactRecord> contacts;
  std::vector<SetRecord> sets;
};

/// The record as lines of text, for a worker's answer to its batch (a cheap protocol:
/// building and reading it costs a fraction of JSON's): a line per part, per contact
/// and per set, fields separated by tabs, backslash, tab and newline escaped as \\,
/// \t and \n; without `file` (where the library lies is the run's, not the part's).
/// part_record_from_text reads it back exactly; it throws std::invalid_argument on
/// text that is not such a record.
std::string part_record_text(const PartRecord& r);
PartRecord part_record_from_text(const std::string& text);

/// A results database open for writing. Not thread-safe; one writer per file (the
/// caller holds the folder's claim, reports/output_lock.h).
class ResultsDatabase final {
 public:
  /// How writes survive a crash: kJournaled, each transaction whole or not at all (the
  /// database that a batch updates part by part); kScratch, no journal and no sync, for
  /// a new file that is renamed into place only once it is complete (merge's), about
  /// twice as fast.
  enum class Durability { kJournaled, kScratch };

  /// Opens `path`, creating it and its tables if missing, and records `source` (the
  /// library folder as given) and `shard` ("" or "K/N") in its meta table. Throws
  /// std::runtime_error naming the path if it cannot be opened or is not a database
  /// of this format.
  ResultsDatabase(const std::string& path, const std::string& source, const std::string& shard,
                  Durability durability = Durability::kJournaled);
  ~ResultsDatabase();
  ResultsDatabase(const ResultsDatabase&) = delete;
  ResultsDatabase& operator=(const ResultsDatabase&) = delete;

  /// Records `value` under `key` in the meta table (replacing it), e.g. "directions".
  void set_meta(const std::string& key, const std::string& value);
  /// The fingerprint recorded for `part` (empty string for a bad part), if it is there.
  std::optional<std::string> recorded(const std::string& part) const;
  /// Writes `r` in one transaction, replacing what was recorded for the part.
  void put(const PartRecord& r);
  /// Removes, in one transaction, every part not named in `parts` (parts no longer in
  /// the library or no longer in this shard).
  void keep_only(const std::vector<std::string>& parts);
  /// Copies every part of the database at `other` (another file of this format) into
  /// this one, in one transaction: replacing the parts recorded in both (kJournaled),
  /// or appending (kScratch, where the caller makes sure that no part comes twice).
  void copy_from(const std::string& other);
  /// Makes the unique indexes of the keys of a kScratch database, once its copies are
  /// done (a kJournaled database has them from the start). Throws std::runtime_error if
  /// a key is not unique.
  void create_keys();
  /// The number of parts recorded.
  std::size_t parts() const;

 private:
  struct Statements;  // the writing statements, prepared once
  std::string path_;
  Durability durability_;
  sqlite3* db_ = nullptr;
  std::unique_ptr<Statements> statements_;
};

/// One value of a query's answer: its SQLite type and its text (empty for NULL; a
/// number as SQLite writes it).
struct QueryValue {
  enum class Type { kNull, kInteger, kReal, kText };
  Type type = Type::kNull;
  std::string text;
};

/// The answer of a query: column names, and rows of values.
struct QueryResult {
  std::vector<std::string> columns;
  std::vector<std::vector<QueryValue>> rows;
};

/// Runs the statements `sql` on the database at `path`, opened read-only, with each
/// (name, path) of `attach` attached read-only under that name; returns the rows of the
/// last statement that returns any. Throws std::runtime_error with SQLite's message
/// (naming the file) on an error.
QueryResult query_results(const std::string& path, const std::string& sql,
                          const std::vector<std::pair<std::string, std::string>>& attach);

}  // namespace pushcert
