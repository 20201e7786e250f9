#include "reports/results_database.h"

#include <sqlite3.h>

#include <stdexcept>

namespace pushcert {

namespace {

constexpr const char* kFormat = "pushcert-results-v1";

// The tables (docs/reports.md, "The results database"). Text keys, so that the
// databases of shards merge by plain copying; the foreign keys document the schema and
// are not enforced.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS parts(
  part TEXT NOT NULL,
  file TEXT NOT NULL,
  fingerprint TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('certified', 'rejected', 'bad_input')),
  error TEXT NOT NULL,
  vertices INTEGER NOT NULL,
  contacts INTEGER NOT NULL,
  line_contacts INTEGER NOT NULL,
  controllable INTEGER NOT NULL,
  stlc INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS contacts(
  part TEXT NOT NULL REFERENCES parts(part) ON DELETE CASCADE,
  contact_index INTEGER NOT NULL,
  id TEXT NOT NULL,
  type TEXT NOT NULL,
  ax TEXT, ay TEXT, bx TEXT, by TEXT);
CREATE TABLE IF NOT EXISTS contact_sets(
  part TEXT NOT NULL REFERENCES parts(part) ON DELETE CASCADE,
  set_index INTEGER NOT NULL,
  role TEXT NOT NULL,
  members TEXT NOT NULL,
  size INTEGER NOT NULL,
  controllable INTEGER NOT NULL,
  stlc INTEGER,
  minimal_stlc INTEGER NOT NULL,
  friction_margin REAL, friction_margin_exact TEXT,
  cof_margin REAL, cof_margin_exact TEXT,
  certificate TEXT NOT NULL,
  certificate_sha256 TEXT NOT NULL,
  checker_exit INTEGER NOT NULL,
  checker_message TEXT);
CREATE TABLE IF NOT EXISTS set_members(
  part TEXT NOT NULL,
  set_index INTEGER NOT NULL,
  contact_index INTEGER NOT NULL,
  FOREIGN KEY (part, set_index) REFERENCES contact_sets(part, set_index) ON DELETE CASCADE);
)sql";

// The keys, unique: made with the tables for a database written part by part, and
// after the bulk copies for a merged one (an index built at the end is sorted once; one
// kept up while the shards' interleaved parts go in costs a random page per row).
constexpr const char* kKeys = R"sql(
CREATE UNIQUE INDEX IF NOT EXISTS parts_key ON parts(part);
CREATE UNIQUE INDEX IF NOT EXISTS contacts_key ON contacts(part, contact_index);
CREATE UNIQUE INDEX IF NOT EXISTS contact_sets_key ON contact_sets(part, set_index);
CREATE UNIQUE INDEX IF NOT EXISTS set_members_key ON set_members(part, set_index, contact_index);
)sql";

[[noreturn]] void fail(sqlite3* db, const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
}

void exec(sqlite3* db, const std::string& path, const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message ? message : "unknown error";
    sqlite3_free(message);
    throw std::runtime_error(path + ": " + why);
  }
}

// A prepared statement, finalized when it goes.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& path, const char* sql) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) fail(db, path, "cannot prepare a statement");
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& text(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& text_or_null(int i, const std::string& v) {
    if (v.empty()) sqlite3_bind_null(s_, i);
    else text(i, v);
    return *this;
  }
  Statement& integer(int i, long long v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Statement& real_or_null(int i, const std::string& exact) {
    if (exact.empty()) sqlite3_bind_null(s_, i);
    else sqlite3_bind_double(s_, i, rational_value(exact));
    return *this;
  }
  /// Steps once; true while it returns rows.
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail(db_, path_, "a statement failed");
    return false;
  }
  void run() {
    step();
    finish();
  }
  /// Ready for the next use: reset, bindings cleared.
  void finish() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  sqlite3_stmt* get() const { return s_; }

 private:
  // The value of "p/q" or a decimal, for the REAL column beside the exact text: only for
  // sorting and plotting, the exact value is in the _exact column.
  static double rational_value(const std::string& t) {
    const std::size_t slash = t.find('/');
    if (slash == std::string::npos) return std::stod(t);
    return std::stod(t.substr(0, slash)) / std::stod(t.substr(slash + 1));
  }
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* s_ = nullptr;
};

// A file name as an SQLite URI opened read-only ("file:...?mode=ro"), with the
// characters that URIs give a meaning percent-encoded.
std::string read_only_uri(const std::string& path) {
  std::string out = "file:";
  for (char ch : path) {
    if (ch == '%' || ch == '?' || ch == '#') {
      static const char* hex = "0123456789ABCDEF";
      out += '%';
      out += hex[(static_cast<unsigned char>(ch) >> 4) & 15];
      out += hex[static_cast<unsigned char>(ch) & 15];
    } else {
      out += ch;
    }
  }
  return out + "?mode=ro";
}

std::string column_text(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(s, i)))
           : std::string();
}

}  // namespace

struct ResultsDatabase::Statements {
  Statements(sqlite3* db, const std::string& path)
      : gone_members(db, path, "DELETE FROM set_members WHERE part = ?"),
        gone_sets(db, path, "DELETE FROM contact_sets WHERE part = ?"),
        gone_contacts(db, path, "DELETE FROM contacts WHERE part = ?"),
        gone(db, path, "DELETE FROM parts WHERE part = ?"),
        part(db, path,
             "INSERT INTO parts(part, file, fingerprint, status, error, vertices, contacts, line_contacts, "
             "controllable, stlc) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        contact(db, path,
                "INSERT INTO contacts(part, contact_index, id, type, ax, ay, bx, by) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"),
        set(db, path,
            "INSERT INTO contact_sets(part, set_index, role, members, size, controllable, stlc, minimal_stlc, "
            "friction_margin, friction_margin_exact, cof_margin, cof_margin_exact, certificate, certificate_sha256, "
            "checker_exit, checker_message) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        member(db, path, "INSERT INTO set_members(part, set_index, contact_index) VALUES (?, ?, ?)"),
        recorded(db, path, "SELECT fingerprint FROM parts WHERE part = ?"),
        begin(db, path, "BEGIN IMMEDIATE"),
        commit(db, path, "COMMIT") {}
  Statement gone_members, gone_sets, gone_contacts, gone, part, contact, set, member, recorded, begin, commit;
};

nlohmann::ordered_json part_record_json(const PartRecord& r) {
  nlohmann::ordered_json contacts = nlohmann::ordered_json::array(), sets = nlohmann::ordered_json::array();
  for (const ContactRecord& c : r.contacts) {
    nlohmann::ordered_json j{{"id", c.id}, {"type", c.type}};
    if (!c.ax.empty()) j["line"] = {c.ax, c.ay, c.bx, c.by};
    contacts.push_back(j);
  }
  for (const SetRecord& s : r.sets) {
    nlohmann::ordered_json j{{"role", s.role},
                             {"members", s.members},
                             {"members_text", s.members_text},
                             {"controllable", s.controllable}};
    j["stlc"] = s.stlc ? nlohmann::ordered_json(*s.stlc) : nlohmann::ordered_json();
    j["minimal_stlc"] = s.minimal_stlc;
    j["friction_margin"] = s.friction_margin;
    j["cof_margin"] = s.cof_margin;
    j["certificate"] = s.certificate;
    j["certificate_sha256"] = s.certificate_sha256;
    j["checker_exit"] = s.checker_exit;
    j["checker_message"] = s.checker_message;
    sets.push_back(j);
  }
  return {{"part", r.part},
          {"fingerprint", r.fingerprint}, {"status", r.status},
          {"error", r.error},       {"vertices", r.vertices},
          {"line_contacts", r.line_contacts}, {"controllable", r.controllable},
          {"stlc", r.stlc},         {"contacts", contacts},
          {"sets", sets}};
}

PartRecord part_record_from_json(const nlohmann::json& j) {
  PartRecord r;
  r.part = j.at("part").get<std::string>();
  r.fingerprint = j.at("fingerprint").get<std::string>();
  r.status = j.at("status").get<std::string>();
  r.error = j.at("error").get<std::string>();
  r.vertices = j.at("vertices").get<std::size_t>();
  r.line_contacts = j.at("line_contacts").get<std::size_t>();
  r.controllable = j.at("controllable").get<bool>();
  r.stlc = j.at("stlc").get<bool>();
  for (const nlohmann::json& c : j.at("contacts")) {
    ContactRecord x;
    x.id = c.at("id").get<std::string>();
    x.type = c.at("type").get<std::string>();
    if (c.contains("line")) {
      const nlohmann::json& l = c.at("line");
      x.ax = l.at(0).get<std::string>(), x.ay = l.at(1).get<std::string>();
      x.bx = l.at(2).get<std::string>(), x.by = l.at(3).get<std::string>();
    }
    r.contacts.push_back(x);
  }
  for (const nlohmann::json& s : j.at("sets")) {
    SetRecord x;
    x.role = s.at("role").get<std::string>();
    x.members = s.at("members").get<std::vector<std::size_t>>();
    x.members_text = s.at("members_text").get<std::string>();
    x.controllable = s.at("controllable").get<bool>();
    if (!s.at("stlc").is_null()) x.stlc = s.at("stlc").get<bool>();
    x.minimal_stlc = s.at("minimal_stlc").get<bool>();
    x.friction_margin = s.at("friction_margin").get<std::string>();
    x.cof_margin = s.at("cof_margin").get<std::string>();
    x.certificate = s.at("certificate").get<std::string>();
    x.certificate_sha256 = s.at("certificate_sha256").get<std::string>();
    x.checker_exit = s.at("checker_exit").get<int>();
    x.checker_message = s.at("checker_message").get<std::string>();
    r.sets.push_back(x);
  }
  return r;
}

ResultsDatabase::ResultsDatabase(const std::string& path, const std::string& source, const std::string& shard,
                                 Durability durability)
    : path_(path), durability_(durability) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_URI,
                      nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(path + ": cannot open the results database: " + why);
  }
  try {
    sqlite3_busy_timeout(db_, 10000);
    // A write-ahead log without a sync at each commit: a crash may lose the last parts
    // but never leaves a part half-written, and the rerun writes them again.
    // The foreign keys document the schema; they are not enforced (a check per row
    // would double the cost of writing), since this writer removes a part's rows itself.
    exec(db_, path_,
         durability == Durability::kJournaled
             ? "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=OFF;"
             : "PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF; PRAGMA foreign_keys=OFF; PRAGMA cache_size=-65536;");
    exec(db_, path_, kSchema);
    if (durability == Durability::kJournaled) exec(db_, path_, kKeys);
    Statement format(db_, path_, "SELECT value FROM meta WHERE key = 'format'");
    if (format.step()) {
      if (column_text(format.get(), 0) != kFormat)
        throw std::runtime_error(path_ + ": a database of another format (" + column_text(format.get(), 0) +
                                 "), not pushcert's results");
    }
    Statement meta(db_, path_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)");
    meta.text(1, "format").text(2, kFormat).run();
    meta.text(1, "source").text(2, source).run();
    meta.text(1, "shard").text(2, shard).run();
    statements_ = std::make_unique<Statements>(db_, path_);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

ResultsDatabase::~ResultsDatabase() {
  statements_.reset();  // finalized before the connection closes
  // Closed as one self-contained file, without the write-ahead log: so that it can be
  // copied as it is, and a read-only reader (pushcert query, a merge) makes no log files
  // beside it. A failure leaves the log, which the next opening applies.
  sqlite3_exec(db_, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr);
  sqlite3_close(db_);
}

std::optional<std::string> ResultsDatabase::recorded(const std::string& part) const {
  Statement& s = statements_->recorded;
  s.text(1, part);
  std::optional<std::string> found;
  if (s.step()) found = column_text(s.get(), 0);
  s.finish();
  return found;
}

void ResultsDatabase::put(const PartRecord& r) {
  Statements& st = *statements_;
  st.begin.run();
  try {
    for (Statement* gone : {&st.gone_members, &st.gone_sets, &st.gone_contacts, &st.gone}) gone->text(1, r.part).run();
    st.part.text(1, r.part)
        .text(2, r.file)
        .text(3, r.fingerprint)
        .text(4, r.status)
        .text(5, r.error)
        .integer(6, static_cast<long long>(r.vertices))
        .integer(7, static_cast<long long>(r.contacts.size()))
        .integer(8, static_cast<long long>(r.line_contacts))
        .integer(9, r.controllable)
        .integer(10, r.stlc)
        .run();
    for (std::size_t i = 0; i < r.contacts.size(); ++i) {
      const ContactRecord& c = r.contacts[i];
      st.contact.text(1, r.part)
          .integer(2, static_cast<long long>(i))
          .text(3, c.id)
          .text(4, c.type)
          .text_or_null(5, c.ax)
          .text_or_null(6, c.ay)
          .text_or_null(7, c.bx)
          .text_or_null(8, c.by)
          .run();
    }
    for (std::size_t k = 0; k < r.sets.size(); ++k) {
      const SetRecord& s = r.sets[k];
      Statement& set = st.set;
      set.text(1, r.part)
          .integer(2, static_cast<long long>(k))
          .text(3, s.role)
          .text(4, s.members_text)
          .integer(5, static_cast<long long>(s.members.size()))
          .integer(6, s.controllable);
      if (s.stlc) set.integer(7, *s.stlc);
      set.integer(8, s.minimal_stlc)
          .real_or_null(9, s.friction_margin)
          .text_or_null(10, s.friction_margin)
          .real_or_null(11, s.cof_margin)
          .text_or_null(12, s.cof_margin)
          .text(13, s.certificate)
          .text(14, s.certificate_sha256)
          .integer(15, s.checker_exit)
          .text_or_null(16, s.checker_exit == 0 ? std::string() : s.checker_message)
          .run();
      for (std::size_t i : s.members)
        st.member.text(1, r.part).integer(2, static_cast<long long>(k)).integer(3, static_cast<long long>(i)).run();
    }
    st.commit.run();
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDatabase::keep_only(const std::vector<std::string>& parts) {
  exec(db_, path_, "BEGIN IMMEDIATE");
  try {
    exec(db_, path_, "CREATE TEMP TABLE IF NOT EXISTS kept(part TEXT PRIMARY KEY) WITHOUT ROWID; DELETE FROM kept;");
    Statement keep(db_, path_, "INSERT OR IGNORE INTO kept(part) VALUES (?)");
    for (const std::string& p : parts) keep.text(1, p).run();
    exec(db_, path_,
         "DELETE FROM set_members WHERE part NOT IN (SELECT part FROM kept);"
         "DELETE FROM contact_sets WHERE part NOT IN (SELECT part FROM kept);"
         "DELETE FROM contacts WHERE part NOT IN (SELECT part FROM kept);"
         "DELETE FROM parts WHERE part NOT IN (SELECT part FROM kept); DELETE FROM kept;");
    exec(db_, path_, "COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDatabase::copy_from(const std::string& other) {
  {
    Statement attach(db_, path_, "ATTACH DATABASE ? AS other");
    attach.text(1, read_only_uri(other)).run();
  }
  try {
    Statement format(db_, path_, "SELECT value FROM other.meta WHERE key = 'format'");
    if (!format.step() || column_text(format.get(), 0) != kFormat)
      throw std::runtime_error(other + ": not a results database of pushcert (" + kFormat + ")");
    exec(db_, path_, "BEGIN IMMEDIATE");
    try {
      if (durability_ == Durability::kJournaled)
        exec(db_, path_,
             "DELETE FROM set_members WHERE part IN (SELECT part FROM other.parts);"
             "DELETE FROM contact_sets WHERE part IN (SELECT part FROM other.parts);"
             "DELETE FROM contacts WHERE part IN (SELECT part FROM other.parts);"
             "DELETE FROM parts WHERE part IN (SELECT part FROM other.parts);");
      exec(db_, path_,
           "INSERT INTO parts SELECT * FROM other.parts;"
           "INSERT INTO contacts SELECT * FROM other.contacts;"
           "INSERT INTO contact_sets SELECT * FROM other.contact_sets;"
           "INSERT INTO set_members SELECT * FROM other.set_members;");
      exec(db_, path_, "COMMIT");
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  } catch (...) {
    sqlite3_exec(db_, "DETACH DATABASE other", nullptr, nullptr, nullptr);
    throw;
  }
  exec(db_, path_, "DETACH DATABASE other");
}

void ResultsDatabase::create_keys() { exec(db_, path_, kKeys); }

std::size_t ResultsDatabase::parts() const {
  Statement s(db_, path_, "SELECT count(*) FROM parts");
  s.step();
  return static_cast<std::size_t>(sqlite3_column_int64(s.get(), 0));
}

QueryResult query_results(const std::string& path, const std::string& sql,
                          const std::vector<std::pair<std::string, std::string>>& attach) {
  sqlite3* db = nullptr;
  // Read-only, and no file created: a missing database is an error, not an empty one.
  if (sqlite3_open_v2(read_only_uri(path).c_str(), &db,
                      SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string why = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw std::runtime_error(path + ": cannot open the results database: " + why);
  }
  struct Closer {
    sqlite3* db;
    ~Closer() { sqlite3_close(db); }
  } closer{db};
  sqlite3_busy_timeout(db, 10000);
  for (const auto& [name, file] : attach) {
    const std::string statement = "ATTACH DATABASE ? AS \"" + name + "\"";
    Statement a(db, path, statement.c_str());
    a.text(1, read_only_uri(file));
    try {
      a.run();
    } catch (const std::runtime_error&) {
      throw std::runtime_error(file + ": cannot attach as " + name + ": " + sqlite3_errmsg(db));
    }
  }
  QueryResult result;
  const char* rest = sql.c_str();
  while (rest && *rest) {
    sqlite3_stmt* raw = nullptr;
    const char* tail = nullptr;
    if (sqlite3_prepare_v2(db, rest, -1, &raw, &tail) != SQLITE_OK)
      throw std::runtime_error(std::string("the query: ") + sqlite3_errmsg(db));
    rest = tail;
    if (!raw) continue;  // only a comment or white space
    struct Finalizer {
      sqlite3_stmt* s;
      ~Finalizer() { sqlite3_finalize(s); }
    } finalizer{raw};
    QueryResult mine;
    const int columns = sqlite3_column_count(raw);
    for (int i = 0; i < columns; ++i) mine.columns.push_back(sqlite3_column_name(raw, i));
    for (;;) {
      const int rc = sqlite3_step(raw);
      if (rc == SQLITE_DONE) break;
      if (rc != SQLITE_ROW) throw std::runtime_error(std::string("the query: ") + sqlite3_errmsg(db));
      std::vector<QueryValue> row;
      for (int i = 0; i < columns; ++i) {
        QueryValue v;
        switch (sqlite3_column_type(raw, i)) {
          case SQLITE_NULL: v.type = QueryValue::Type::kNull; break;
          case SQLITE_INTEGER: v.type = QueryValue::Type::kInteger; break;
          case SQLITE_FLOAT: v.type = QueryValue::Type::kReal; break;
          default: v.type = QueryValue::Type::kText; break;
        }
        if (v.type != QueryValue::Type::kNull) v.text = column_text(raw, i);
        row.push_back(std::move(v));
      }
      mine.rows.push_back(std::move(row));
    }
    if (columns > 0) result = std::move(mine);
  }
  return result;
}

}  // namespace pushcert
