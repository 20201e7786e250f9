#define BOOST_TEST_MODULE results_database
#include <boost/test/unit_test.hpp>

// The results database of a part library: a part is written whole, replaced whole,
// removed with everything it owns; shards' databases copy into one; queries are
// read-only; a database of another kind is refused.

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "reports/results_database.h"

using namespace pushcert;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("pushcert_results_database_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// A part with two line contacts, each alone and both together, the pair STLC with
// margins.
PartRecord square(const std::string& name, const std::string& fingerprint) {
  PartRecord r;
  r.part = name;
  r.file = "lib/" + name + ".json";
  r.fingerprint = fingerprint;
  r.status = "certified";
  r.vertices = 4;
  r.line_contacts = 2;
  r.controllable = r.stlc = true;
  r.contacts = {{"bottom", "line", "-1", "-1", "1", "-1"}, {"top", "line", "1", "1", "-1", "1"}};
  for (const auto& [members, text] : std::vector<std::pair<std::vector<std::size_t>, std::string>>{
           {{0}, "bottom"}, {{1}, "top"}, {{0, 1}, "bottom+top"}}) {
    SetRecord s;
    s.role = members.size() == 1 ? "alone" : "all";
    s.members = members;
    s.members_text = text;
    s.controllable = true;
    s.stlc = members.size() == 2;
    s.minimal_stlc = members.size() == 2;
    if (s.minimal_stlc) s.friction_margin = "1023/2048", s.cof_margin = "1/3";
    s.certificate = name + "/" + text + ".cert.json";
    s.certificate_sha256 = std::string(64, 'a');
    s.checker_exit = 0;
    s.checker_message = "all 4 claims established";
    r.sets.push_back(s);
  }
  return r;
}

std::string one(const fs::path& db, const std::string& sql) {
  const QueryResult r = query_results(db.string(), sql, {});
  BOOST_TEST_REQUIRE(r.rows.size() == 1u, sql);
  BOOST_TEST_REQUIRE(r.rows[0].size() == 1u, sql);
  return r.rows[0][0].type == QueryValue::Type::kNull ? "NULL" : r.rows[0][0].text;
}

}  // namespace

BOOST_AUTO_TEST_CASE(APartIsWrittenWholeAndReadBackAsItWasPut) {
  const fs::path file = scratch() / "whole.sqlite";
  {
    ResultsDatabase db(file.string(), "lib", "");
    BOOST_TEST(!db.recorded("sq"));
    db.put(square("sq", "f1"));
    BOOST_TEST(*db.recorded("sq") == "f1");
    BOOST_TEST(db.parts() == 1u);
  }
  BOOST_TEST(one(file, "SELECT count(*) FROM contacts") == "2");
  BOOST_TEST(one(file, "SELECT count(*) FROM contact_sets") == "3");
  BOOST_TEST(one(file, "SELECT count(*) FROM set_members") == "4");  // 1 + 1 + 2
  BOOST_TEST(one(file, "SELECT friction_margin_exact FROM contact_sets WHERE minimal_stlc = 1") == "1023/2048");
  // The REAL beside the exact text: 1023/2048 is a binary fraction, exactly a double.
  BOOST_TEST(one(file, "SELECT friction_margin FROM contact_sets WHERE minimal_stlc = 1") == "0.49951171875");
  BOOST_TEST(one(file, "SELECT cof_margin_exact FROM contact_sets WHERE members = 'bottom'") == "NULL");
  BOOST_TEST(one(file, "SELECT value FROM meta WHERE key = 'format'") == "pushcert-results-v1");
  BOOST_TEST(one(file, "SELECT value FROM meta WHERE key = 'source'") == "lib");
  // The text form (a worker's answer) gives the same record back, but for the file.
  const PartRecord r = square("sq", "f1");
  const PartRecord back = part_record_from_text(part_record_text(r));
  BOOST_TEST(back.file.empty());
  BOOST_TEST(part_record_text(back) == part_record_text(r));
  BOOST_TEST(back.sets[2].friction_margin == "1023/2048");
  BOOST_TEST(!back.sets[0].minimal_stlc);
  BOOST_TEST((back.sets[2].members == std::vector<std::size_t>{0, 1}));
  // No log files are left beside a closed database.
  BOOST_TEST(!fs::exists(file.string() + "-wal"));
  BOOST_TEST(!fs::exists(file.string() + "-shm"));
}

BOOST_AUTO_TEST_CASE(APartPutAgainReplacesEverythingItOwned) {
  const fs::path file = scratch() / "replace.sqlite";
  ResultsDatabase db(file.string(), "lib", "");
  db.put(square("sq", "f1"));
  PartRecord smaller = square("sq", "f2");
  smaller.sets.resize(1);
  smaller.contacts.resize(1);
  db.put(smaller);
  BOOST_TEST(one(file, "SELECT fingerprint FROM parts") == "f2");
  BOOST_TEST(one(file, "SELECT count(*) FROM contacts") == "1");
  BOOST_TEST(one(file, "SELECT count(*) FROM contact_sets") == "1");
  BOOST_TEST(one(file, "SELECT count(*) FROM set_members") == "1");  // the old sets' members went too
}

BOOST_AUTO_TEST_CASE(PartsNoLongerInTheLibraryAreRemoved) {
  const fs::path file = scratch() / "keep.sqlite";
  ResultsDatabase db(file.string(), "lib", "");
  for (const char* name : {"a", "b", "c"}) db.put(square(name, name));
  db.keep_only({"a", "c", "not_recorded"});
  BOOST_TEST(db.parts() == 2u);
  BOOST_TEST(!db.recorded("b"));
  BOOST_TEST(one(file, "SELECT count(*) FROM set_members WHERE part = 'b'") == "0");
}

BOOST_AUTO_TEST_CASE(ShardDatabasesCopyIntoOne) {
  const fs::path s0 = scratch() / "s0.sqlite", s1 = scratch() / "s1.sqlite", all = scratch() / "all.sqlite";
  {
    ResultsDatabase a(s0.string(), "lib", "0/2"), b(s1.string(), "lib", "1/2");
    a.put(square("p0", "x"));
    a.put(square("p2", "y"));
    b.put(square("p1", "z"));
  }
  ResultsDatabase merged(all.string(), "lib", "");
  merged.copy_from(s0.string());
  merged.copy_from(s1.string());
  BOOST_TEST(merged.parts() == 3u);
  BOOST_TEST(one(all, "SELECT count(*) FROM contact_sets") == "9");
  merged.copy_from(s1.string());  // again: replaced, not doubled
  BOOST_TEST(merged.parts() == 3u);
  BOOST_TEST(one(all, "SELECT value FROM meta WHERE key = 'shard'") == "");
}

BOOST_AUTO_TEST_CASE(AnotherKindOfDatabaseIsRefused) {
  // A database whose format is another's (another program's, or a later pushcert's).
  const fs::path file = scratch() / "other.sqlite";
  {
    ResultsDatabase db(file.string(), "lib", "");
  }
  sqlite3* raw = nullptr;
  BOOST_TEST_REQUIRE(sqlite3_open(file.c_str(), &raw) == SQLITE_OK);
  BOOST_TEST_REQUIRE(sqlite3_exec(raw, "UPDATE meta SET value = 'someone-else-v9' WHERE key = 'format'", nullptr,
                                  nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(raw);
  try {
    ResultsDatabase db(file.string(), "lib", "");
    BOOST_TEST(false, "another format was opened");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("a database of another format (someone-else-v9)") != std::string::npos,
               e.what());
  }
  // A file that is no database at all, opened or copied from.
  std::ofstream(scratch() / "text.sqlite") << "not a database, just text that is long enough to look like a header";
  BOOST_CHECK_THROW(ResultsDatabase((scratch() / "text.sqlite").string(), "lib", ""), std::runtime_error);
  ResultsDatabase db((scratch() / "fresh.sqlite").string(), "lib", "");
  BOOST_CHECK_THROW(db.copy_from((scratch() / "text.sqlite").string()), std::runtime_error);
  BOOST_CHECK_THROW(db.copy_from(file.string()), std::runtime_error);  // not of this format
}

BOOST_AUTO_TEST_CASE(QueriesAreReadOnlyAndNameTheirErrors) {
  const fs::path file = scratch() / "query.sqlite";
  {
    ResultsDatabase db(file.string(), "lib", "");
    db.put(square("sq", "f1"));
  }
  try {
    query_results(file.string(), "DELETE FROM parts", {});
    BOOST_TEST(false, "a write was accepted");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("readonly") != std::string::npos, e.what());
  }
  BOOST_TEST(one(file, "SELECT count(*) FROM parts") == "1");
  BOOST_CHECK_THROW(query_results(file.string(), "SELECT nonsense FROM parts", {}), std::runtime_error);
  BOOST_CHECK_THROW(query_results((scratch() / "missing.sqlite").string(), "SELECT 1", {}), std::runtime_error);
  BOOST_TEST(!fs::exists(scratch() / "missing.sqlite"));  // not created by looking
  // Two runs compared: the same database attached as "old", nothing changed.
  const QueryResult changed = query_results(
      file.string(), "SELECT p.part FROM parts p JOIN old.parts q USING (part) WHERE p.stlc <> q.stlc",
      {{"old", file.string()}});
  BOOST_TEST(changed.rows.empty());
  BOOST_TEST(changed.columns.size() == 1u);
  // The last statement that returns rows is the answer; the types come with the values.
  const QueryResult typed = query_results(file.string(), "SELECT 1; SELECT 2 AS n, 0.5 AS x, 'a' AS t, NULL AS z", {});
  BOOST_TEST(typed.rows.size() == 1u);
  BOOST_TEST((typed.rows[0][0].type == QueryValue::Type::kInteger));
  BOOST_TEST((typed.rows[0][1].type == QueryValue::Type::kReal));
  BOOST_TEST((typed.rows[0][2].type == QueryValue::Type::kText));
  BOOST_TEST((typed.rows[0][3].type == QueryValue::Type::kNull));
}

BOOST_AUTO_TEST_CASE(ARecordsTextKeepsTabsNewlinesAndBackslashesAndRefusesWhatIsNotOne) {
  PartRecord r = square("odd\tname", "f");
  r.error = "line one\nline two \\ with a backslash\\";
  r.contacts[0].id = "a\\tb";  // a backslash and a t, not a tab
  r.sets[0].stlc.reset();      // unknown: a point set's
  r.sets[1].checker_exit = -1;
  r.sets[1].checker_message = "killed\t(signal 9)\n";
  const std::string text = part_record_text(r);
  const PartRecord back = part_record_from_text(text);
  BOOST_TEST(back.part == "odd\tname");
  BOOST_TEST(back.error == r.error);
  BOOST_TEST(back.contacts[0].id == "a\\tb");
  BOOST_TEST(!back.sets[0].stlc);
  BOOST_TEST(back.sets[1].checker_exit == -1);
  BOOST_TEST(back.sets[1].checker_message == "killed\t(signal 9)\n");
  BOOST_TEST(part_record_text(back) == text);
  // Negative controls: a line cut off, a line too many, a count or a flag that is not one.
  BOOST_CHECK_THROW(part_record_from_text(text.substr(0, text.size() - 1)), std::invalid_argument);
  BOOST_CHECK_THROW(part_record_from_text(text + "set\tx\n"), std::invalid_argument);
  BOOST_CHECK_THROW(part_record_from_text(""), std::invalid_argument);
  std::string flag = text;
  flag.replace(flag.find("\t1\t1\t2\t3\n"), 9, "\t2\t1\t2\t3\n");  // controllable "2"
  BOOST_CHECK_THROW(part_record_from_text(flag), std::invalid_argument);
}

// A batch killed while its database is open leaves the write-ahead log beside it: a
// query applies it and reads every part that was committed (a read-only connection
// could not, "attempt to write a readonly database").
BOOST_AUTO_TEST_CASE(ADatabaseLeftByAKilledWriterIsRead) {
  const fs::path file = scratch() / "killed.sqlite";
  const pid_t child = ::fork();
  BOOST_TEST_REQUIRE(child >= 0);
  if (child == 0) {
    try {
      auto* db = new ResultsDatabase(file.string(), "lib", "");  // never closed: the process dies with it open
      db->put(square("a", "fa"));
      db->put(square("b", "fb"));
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  BOOST_TEST_REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  BOOST_TEST_REQUIRE(fs::exists(file.string() + "-wal"));  // the log is there, not yet applied
  BOOST_TEST(one(file, "SELECT count(*) FROM parts") == "2");
  BOOST_TEST(one(file, "SELECT count(*) FROM contact_sets") == "6");
  BOOST_CHECK_THROW(query_results(file.string(), "DELETE FROM parts", {}), std::runtime_error);
  BOOST_TEST(one(file, "SELECT count(*) FROM parts") == "2");
}
