#include <cctype>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "reports/results_database.h"

namespace pushcert::cli {

namespace {

namespace fs = std::filesystem;

const char* kQueryUsage =
    "usage: pushcert query OUT \"SQL\" [--json | --csv] [--attach NAME=OUT2]...\n"
    "\n"
    "Runs SQL on the results database of a batch (OUT/library.sqlite, or a .sqlite file),\n"
    "opened read-only, and prints the rows of its last statement: a table with a header\n"
    "(NULL for no value), or --json (an array of objects, numbers as numbers), or --csv\n"
    "(RFC 4180, a header line). --attach NAME=OUT2 attaches another run's database as\n"
    "NAME, to compare two runs. The tables: parts, contacts, contact_sets, set_members,\n"
    "meta (docs/reports.md, \"The results database\", with the queries users ask).\n";

// OUT as given: a folder holding library.sqlite, or the database file itself.
std::string database_of(const std::string& out) {
  std::error_code ec;
  if (fs::is_directory(out, ec)) return (fs::path(out) / "library.sqlite").string();
  return out;
}

bool identifier(const std::string& s) {
  if (s.empty() || s.size() > 64 || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return true;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? "\"\"" : std::string(1, ch);
  return out + "\"";
}

// The width of a text as a terminal shows it: UTF-8 continuation bytes take no column.
std::size_t columns_of(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
  return n;
}

void print_table(const QueryResult& r, std::ostream& out) {
  std::vector<std::size_t> width;
  for (const std::string& c : r.columns) width.push_back(columns_of(c));
  auto shown = [](const QueryValue& v) { return v.type == QueryValue::Type::kNull ? std::string("NULL") : v.text; };
  for (const auto& row : r.rows)
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], columns_of(shown(row[i])));
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      text += cells[i];
      if (i + 1 < cells.size()) text += std::string(width[i] - columns_of(cells[i]) + 2, ' ');
    }
    out << text << "\n";
  };
  line(r.columns);
  std::vector<std::string> rule;
  for (std::size_t w : width) rule.push_back(std::string(w, '-'));
  line(rule);
  for (const auto& row : r.rows) {
    std::vector<std::string> cells;
    for (const QueryValue& v : row) cells.push_back(shown(v));
    line(cells);
  }
  out << "(" << r.rows.size() << (r.rows.size() == 1 ? " row" : " rows") << ")\n";
}

void print_json(const QueryResult& r, std::ostream& out) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : r.rows) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < row.size(); ++i) {
      const QueryValue& v = row[i];
      switch (v.type) {
        case QueryValue::Type::kNull: o[r.columns[i]] = nullptr; break;
        case QueryValue::Type::kInteger: o[r.columns[i]] = std::stoll(v.text); break;
        case QueryValue::Type::kReal: o[r.columns[i]] = std::stod(v.text); break;
        case QueryValue::Type::kText: o[r.columns[i]] = v.text; break;
      }
    }
    rows.push_back(o);
  }
  out << rows.dump(2) << "\n";
}

void print_csv(const QueryResult& r, std::ostream& out) {
  std::string header;
  for (std::size_t i = 0; i < r.columns.size(); ++i) header += (i ? "," : "") + csv_field(r.columns[i]);
  out << header << "\r\n";
  for (const auto& row : r.rows) {
    std::string text;
    for (std::size_t i = 0; i < row.size(); ++i) text += (i ? "," : "") + csv_field(row[i].text);
    out << text << "\r\n";
  }
}

}  // namespace

int run_query(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> attach;
  enum class Format { kTable, kJson, kCsv } format = Format::kTable;
  bool format_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      out << kQueryUsage;
      return kExitOk;
    }
    if (a == "--json" || a == "--csv") {
      if (format_given) {
        err << "pushcert query: give one of --json and --csv\n\n" << kQueryUsage;
        return kExitBadInput;
      }
      format_given = true;
      format = a == "--json" ? Format::kJson : Format::kCsv;
    } else if (a == "--attach" && i + 1 < args.size()) {
      const std::string v = args[++i];
      const std::size_t eq = v.find('=');
      if (eq == std::string::npos || !identifier(v.substr(0, eq)) || eq + 1 == v.size()) {
        err << "pushcert query: --attach '" << v << "': expected NAME=OUT, NAME a letter or _ then letters, digits or _\n";
        return kExitBadInput;
      }
      attach.emplace_back(v.substr(0, eq), database_of(v.substr(eq + 1)));
    } else if (a.empty() || a[0] != '-' || positional.size() == 1) {
      positional.push_back(a);
    } else {
      err << "pushcert query: unexpected argument '" << a << "'\n\n" << kQueryUsage;
      return kExitBadInput;
    }
  }
  if (positional.size() != 2) {
    err << "pushcert query: needs OUT and one SQL text\n\n" << kQueryUsage;
    return kExitBadInput;
  }
  const std::string db = database_of(positional[0]);
  std::error_code ec;
  for (const std::string& file : [&] {
         std::vector<std::string> all{db};
         for (const auto& a : attach) all.push_back(a.second);
         return all;
       }())
    if (!fs::is_regular_file(file, ec)) {
      err << "pushcert query: " << file << ": no results database there (pushcert batch or merge writes "
          << "OUT/library.sqlite)\n";
      return kExitBadInput;
    }
  QueryResult result;
  try {
    result = query_results(db, positional[1], attach);
  } catch (const std::runtime_error& e) {
    err << "pushcert query: " << e.what() << "\n";
    return kExitBadInput;
  }
  switch (format) {
    case Format::kTable: print_table(result, out); break;
    case Format::kJson: print_json(result, out); break;
    case Format::kCsv: print_csv(result, out); break;
  }
  return kExitOk;
}

}  // namespace pushcert::cli
