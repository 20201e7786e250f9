#include "reports/results_database.h"

#include <sqlite3.h>

#include <algorithm>
#include <stdexcept>

namespace pushcert {

namespace {

constexpr const char* kFormat = "pushcert-results-v1";

// The tables (docs/reports.md, "The results database"). Text keys, so that the
// databases of shards merge by plain copying; the foreign keys document the schema and
// are not enforced. Each table's columns, then its key.
struct TableSpec {
  const char* name;
  const char* columns;
  const char* key;
};
constexpr TableSpec kTables[] = {
    {"parts", R"sql(
  part TEXT NOT NULL,
  file TEXT NOT NULL,
  fingerprint TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('certified', 'rejected', 'bad_input')),
  error TEXT NOT NULL,
  vertices INTEGER NOT NULL,
  contacts INTEGER NOT NULL,
  line_contacts INTEGER NOT NULL,
  controllable INTEGER NOT NULL,
  stlc INTEGER NOT NULL)sql", "part"},
    {"contacts", R"sql(
  part TEXT NOT NULL REFERENCES parts(part) ON DELETE CASCADE,
  contact_index INTEGER NOT NULL,
  id TEXT NOT NULL,
  type TEXT NOT NULL,
  ax TEXT, ay TEXT, bx TEXT, by TEXT)sql", "part, contact_index"},
    {"contact_sets", R"sql(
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
  checker_message TEXT)sql", "part, set_index"},
    {"set_members", R"sql(
  part TEXT NOT NULL,
  set_index INTEGER NOT NULL,
  contact_index INTEGER NOT NULL,
  FOREIGN KEY (part, set_index) REFERENCES contact_sets(part, set_index) ON DELETE CASCADE)sql",
     "part, set_index, contact_index"},
};

// The tables in one of two layouts with the same columns and keys:
// - keyed (a database written part by part, by batch): each table WITHOUT ROWID with
//   its key as primary key, so that a row goes into one B-tree, not into a table and
//   the unique index of its key;
// - plain (a merged database, written in bulk): rowid tables whose unique key indexes
//   (keys_sql) are made after the copies (an index built at the end is sorted once;
//   one kept up while the shards' interleaved parts go in costs a random page per row).
// A database keeps the layout it was made with (CREATE TABLE IF NOT EXISTS).
std::string schema_sql(bool keyed) {
  std::string s = "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID;\n";
  for (const TableSpec& t : kTables) {
    s += std::string("CREATE TABLE IF NOT EXISTS ") + t.name + "(" + t.columns;
    s += keyed ? std::string(",\n  PRIMARY KEY (") + t.key + ")) WITHOUT ROWID;\n" : std::string(");\n");
  }
  return s;
}

// The unique key indexes of the plain layout.
std::string keys_sql() {
  std::string s;
  for (const TableSpec& t : kTables)
    s += std::string("CREATE UNIQUE INDEX IF NOT EXISTS ") + t.name + "_key ON " + t.name + "(" + t.key + ");\n";
  return s;
}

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
  /// How a text is bound: copied by SQLite, or kept, without the copy (for the rows of
  /// put(), whose strings are the record's): a kept `v` must stay as it is until run()
  /// (or finish()) has been called, which clears the binding.
  enum class Text { kCopied, kKept };
  Statement& text(int i, const std::string& v, Text how = Text::kCopied) {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), how == Text::kKept ? SQLITE_STATIC : SQLITE_TRANSIENT);
    return *this;
  }
  Statement& text_or_null(int i, const std::string& v, Text how = Text::kCopied) {
    if (v.empty()) sqlite3_bind_null(s_, i);
    else text(i, v, how);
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

// A file name as an SQLite URI ("file:...?mode=ro", or "rw": an existing file only),
// with the characters that URIs give a meaning percent-encoded.
std::string file_uri(const std::string& path, const char* mode) {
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
  return out + "?mode=" + mode;
}

// Attaches `file` as `name` for reading: opened for writing where it may be (never
// created), so that SQLite can first apply the log a killed writer left, else read-only.
// The caller keeps its statements from writing (query_only, or reading only).
void attach_for_reading(sqlite3* db, const std::string& path, const std::string& file, const std::string& name) {
  for (const char* mode : {"rw", "ro"}) {
    const std::string statement = "ATTACH DATABASE ? AS \"" + name + "\"";
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, statement.c_str(), -1, &s, nullptr) != SQLITE_OK) fail(db, path, "cannot attach");
    const std::string uri = file_uri(file, mode);
    sqlite3_bind_text(s, 1, uri.data(), static_cast<int>(uri.size()), SQLITE_TRANSIENT);
    const int rc = sqlite3_step(s);
    sqlite3_finalize(s);
    if (rc == SQLITE_DONE) return;
  }
  throw std::runtime_error(file + ": cannot attach as " + name + ": " + sqlite3_errmsg(db));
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

namespace {

void field(std::string* out, const std::string& text) {
  out->push_back('\t');
  for (char ch : text) {
    if (ch == '\\') *out += "\\\\";
    else if (ch == '\t') *out += "\\t";
    else if (ch == '\n') *out += "\\n";
    else out->push_back(ch);
  }
}

void field(std::string* out, std::size_t n) {
  out->push_back('\t');
  *out += std::to_string(n);
}

// The fields of one line, unescaped; the first is the line's kind.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (ch == '\t') {
      out.emplace_back();
    } else if (ch == '\\' && i + 1 < line.size()) {
      const char next = line[++i];
      out.back().push_back(next == 't' ? '\t' : next == 'n' ? '\n' : next);
    } else {
      out.back().push_back(ch);
    }
  }
  return out;
}

std::size_t count_of(const std::string& text) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("a part record: '" + text + "' is not a count");
  return static_cast<std::size_t>(std::stoull(text));
}

bool flag_of(const std::string& text) {
  if (text != "0" && text != "1") throw std::invalid_argument("a part record: '" + text + "' is not 0 or 1");
  return text == "1";
}

}  // namespace

std::string part_record_text(const PartRecord& r) {
  std::string out = "part";
  field(&out, r.part);
  field(&out, r.fingerprint);
  field(&out, r.status);
  field(&out, r.error);
  field(&out, r.vertices);
  field(&out, r.line_contacts);
  field(&out, r.controllable);
  field(&out, r.stlc);
  field(&out, r.contacts.size());
  field(&out, r.sets.size());
  out.push_back('\n');
  for (const ContactRecord& c : r.contacts) {
    out += "contact";
    for (const std::string* f : {&c.id, &c.type, &c.ax, &c.ay, &c.bx, &c.by}) field(&out, *f);
    out.push_back('\n');
  }
  for (const SetRecord& s : r.sets) {
    out += "set";
    field(&out, s.role);
    std::string members;
    for (std::size_t i : s.members) members += (members.empty() ? "" : ",") + std::to_string(i);
    field(&out, members);
    field(&out, s.members_text);
    field(&out, s.controllable);
    field(&out, s.stlc ? (*s.stlc ? "1" : "0") : "-");
    field(&out, s.minimal_stlc);
    field(&out, s.friction_margin);
    field(&out, s.cof_margin);
    field(&out, s.certificate);
    field(&out, s.certificate_sha256);
    field(&out, std::to_string(s.checker_exit));
    field(&out, s.checker_message);
    out.push_back('\n');
  }
  return out;
}

PartRecord part_record_from_text(const std::string& text) {
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) throw std::invalid_argument("a part record: its last line has no end");
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  if (lines.empty()) throw std::invalid_argument("a part record: empty");
  const std::vector<std::string> p = fields(lines[0]);
  if (p.size() != 11 || p[0] != "part") throw std::invalid_argument("a part record: no part line first");
  PartRecord r;
  r.part = p[1], r.fingerprint = p[2], r.status = p[3], r.error = p[4];
  r.vertices = count_of(p[5]);
  r.line_contacts = count_of(p[6]);
  r.controllable = flag_of(p[7]);
  r.stlc = flag_of(p[8]);
  const std::size_t contacts = count_of(p[9]), sets = count_of(p[10]);
  if (lines.size() != 1 + contacts + sets)
    throw std::invalid_argument("a part record: " + std::to_string(lines.size() - 1) + " lines after its part line, not " +
                                std::to_string(contacts + sets));
  for (std::size_t k = 1; k <= contacts; ++k) {
    const std::vector<std::string> c = fields(lines[k]);
    if (c.size() != 7 || c[0] != "contact") throw std::invalid_argument("a part record: line " + std::to_string(k + 1));
    r.contacts.push_back({c[1], c[2], c[3], c[4], c[5], c[6]});
  }
  for (std::size_t k = 1 + contacts; k < lines.size(); ++k) {
    const std::vector<std::string> f = fields(lines[k]);
    if (f.size() != 13 || f[0] != "set") throw std::invalid_argument("a part record: line " + std::to_string(k + 1));
    SetRecord s;
    s.role = f[1];
    for (std::size_t at = 0; at < f[2].size();) {
      const std::size_t comma = std::min(f[2].find(',', at), f[2].size());
      s.members.push_back(count_of(f[2].substr(at, comma - at)));
      at = comma + 1;
    }
    s.members_text = f[3];
    s.controllable = flag_of(f[4]);
    if (f[5] != "-") s.stlc = flag_of(f[5]);
    s.minimal_stlc = flag_of(f[6]);
    s.friction_margin = f[7], s.cof_margin = f[8], s.certificate = f[9], s.certificate_sha256 = f[10];
    const std::string& code = f[11];
    if (code.empty() || code.find_first_not_of("-0123456789") != std::string::npos || code.size() > 6)
      throw std::invalid_argument("a part record: '" + code + "' is not an exit code");
    s.checker_exit = std::stoi(code);
    s.checker_message = f[12];
    r.sets.push_back(std::move(s));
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
    exec(db_, path_, schema_sql(durability == Durability::kJournaled).c_str());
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

void ResultsDatabase::set_meta(const std::string& key, const std::string& value) {
  Statement meta(db_, path_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)");
  meta.text(1, key).text(2, value).run();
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

// The empty text, bound as NULL (a static, so that a kept text may point at it).
const std::string kNoText;

void ResultsDatabase::put(const PartRecord& r) {
  Statements& st = *statements_;
  constexpr Statement::Text kKept = Statement::Text::kKept;
  st.begin.run();
  try {
    for (Statement* gone : {&st.gone_members, &st.gone_sets, &st.gone_contacts, &st.gone}) gone->text(1, r.part).run();
    st.part.text(1, r.part, kKept)
        .text(2, r.file, kKept)
        .text(3, r.fingerprint, kKept)
        .text(4, r.status, kKept)
        .text(5, r.error, kKept)
        .integer(6, static_cast<long long>(r.vertices))
        .integer(7, static_cast<long long>(r.contacts.size()))
        .integer(8, static_cast<long long>(r.line_contacts))
        .integer(9, r.controllable)
        .integer(10, r.stlc)
        .run();
    for (std::size_t i = 0; i < r.contacts.size(); ++i) {
      const ContactRecord& c = r.contacts[i];
      st.contact.text(1, r.part, kKept)
          .integer(2, static_cast<long long>(i))
          .text(3, c.id, kKept)
          .text(4, c.type, kKept)
          .text_or_null(5, c.ax, kKept)
          .text_or_null(6, c.ay, kKept)
          .text_or_null(7, c.bx, kKept)
          .text_or_null(8, c.by, kKept)
          .run();
    }
    for (std::size_t k = 0; k < r.sets.size(); ++k) {
      const SetRecord& s = r.sets[k];
      Statement& set = st.set;
      set.text(1, r.part, kKept)
          .integer(2, static_cast<long long>(k))
          .text(3, s.role, kKept)
          .text(4, s.members_text, kKept)
          .integer(5, static_cast<long long>(s.members.size()))
          .integer(6, s.controllable);
      if (s.stlc) set.integer(7, *s.stlc);
      set.integer(8, s.minimal_stlc)
          .real_or_null(9, s.friction_margin)
          .text_or_null(10, s.friction_margin, kKept)
          .real_or_null(11, s.cof_margin)
          .text_or_null(12, s.cof_margin, kKept)
          .text(13, s.certificate, kKept)
          .text(14, s.certificate_sha256, kKept)
          .integer(15, s.checker_exit)
          .text_or_null(16, s.checker_exit == 0 ? kNoText : s.checker_message, kKept)
          .run();
      for (std::size_t i : s.members)
        st.member.text(1, r.part, kKept).integer(2, static_cast<long long>(k)).integer(3, static_cast<long long>(i)).run();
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
  attach_for_reading(db_, path_, other, "other");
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

void ResultsDatabase::create_keys() { exec(db_, path_, keys_sql().c_str()); }

std::size_t ResultsDatabase::parts() const {
  Statement s(db_, path_, "SELECT count(*) FROM parts");
  s.step();
  return static_cast<std::size_t>(sqlite3_column_int64(s.get(), 0));
}

QueryResult query_results(const std::string& path, const std::string& sql,
                          const std::vector<std::pair<std::string, std::string>>& attach) {
  sqlite3* db = nullptr;
  // No file created (a missing database is an error, not an empty one), and no
  // statement may write (query_only, below). Opened for writing where it may be, so
  // that SQLite first applies the log a killed batch left (a read-only connection
  // cannot), else read-only.
  std::string why;
  for (const char* mode : {"rw", "ro"}) {
    const int flags = (mode[1] == 'w' ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY) | SQLITE_OPEN_URI |
                      SQLITE_OPEN_NOMUTEX;
    if (sqlite3_open_v2(file_uri(path, mode).c_str(), &db, flags, nullptr) == SQLITE_OK) break;
    why = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    db = nullptr;
  }
  if (!db) throw std::runtime_error(path + ": cannot open the results database: " + why);
  struct Closer {
    sqlite3* db;
    ~Closer() { sqlite3_close(db); }
  } closer{db};
  sqlite3_busy_timeout(db, 10000);
  for (const auto& [name, file] : attach) attach_for_reading(db, path, file, name);
  // Every database of the connection read-only for the statements that follow (SQLite
  // answers a write with "attempt to write a readonly database").
  char* message = nullptr;
  if (sqlite3_exec(db, "PRAGMA query_only = 1", nullptr, nullptr, &message) != SQLITE_OK) {
    sqlite3_free(message);
    fail(db, path, "cannot make the connection read-only");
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
