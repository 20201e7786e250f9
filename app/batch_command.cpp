#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "analysis/controllability/controllability.h"
#include "analysis/controllability/point_contact.h"
#include "analysis/design/minimal_sets.h"
#include "analysis/design/robustness.h"
#include "analysis/stable_analysis.h"
#include "app/checker_process.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "reports/case_reader.h"
#include "reports/certificate_json.h"
#include "reports/json_document.h"
#include "reports/output_files.h"
#include "reports/part_report.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

namespace fs = std::filesystem;

const char* kBatchUsage =
    "usage: pushcert batch DIR -o OUT\n"
    "\n"
    "Certifies every part (case file) in DIR: for each part OUT/<part>/ gets the\n"
    "certificates of each line contact alone, all together and the minimal STLC sets,\n"
    "each re-checked by pushcert-check, and report.html; OUT/index.html links them.\n"
    "A bad part is listed with its error and the batch goes on. Files are written\n"
    "atomically and a part is done when its summary.json is written, so a batch that\n"
    "was stopped resumes where it stopped.\n";

constexpr const char* kSummaryFormat = "pushcert-batch-summary-v1";

std::string joined_ids(const Case& c, const std::vector<std::size_t>& set) {
  std::string out;
  for (std::size_t i : set) out += (out.empty() ? "" : ", ") + c.contacts[i].id;
  return out;
}

// A finished part's summary, if present and made from this very case (same fingerprint).
std::optional<IndexRow> load_summary(const fs::path& file, const std::string& fingerprint) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  try {
    const JsonNode doc = parse_json_document(text.str());
    auto str = [&](const char* k) {
      const JsonNode* n = doc.find(k);
      return n && n->type == JsonNode::Type::kString ? n->text : std::string();
    };
    auto flag = [&](const char* k) {
      const JsonNode* n = doc.find(k);
      return n && n->type == JsonNode::Type::kBool && n->boolean;
    };
    if (str("format") != kSummaryFormat || str("case_fingerprint") != fingerprint) return std::nullopt;
    IndexRow row;
    row.part = str("part");
    row.report_link = str("report");
    row.minimal_stlc = str("minimal_stlc");
    row.margins = str("margins");
    row.controllable = flag("controllable");
    row.stlc = flag("stlc");
    row.all_checked = flag("all_checked");
    const JsonNode* n = doc.find("line_contacts");
    if (!n || n->type != JsonNode::Type::kNumber) return std::nullopt;
    row.line_contacts = static_cast<std::size_t>(std::stoul(n->text));
    return row;
  } catch (const std::exception&) {
    return std::nullopt;  // an unreadable summary is redone
  }
}

// Certifies one part into `dir`; returns its index row.
IndexRow certify_part(const Case& c, const std::string& case_file, const std::string& part, const fs::path& dir) {
  const std::vector<ContactStable> stable = analyze_stable(c);
  std::vector<std::size_t> lines;
  for (std::size_t i = 0; i < c.contacts.size(); ++i)
    if (c.contacts[i].type == ContactSpec::Type::kLine) lines.push_back(i);
  IndexRow row;
  row.part = part;
  row.report_link = part + "/report.html";
  row.line_contacts = lines.size();
  const MinimalSets minimal = minimal_sets(c);
  std::vector<std::vector<std::size_t>> sets;
  for (std::size_t i : lines) sets.push_back({i});
  if (lines.size() > 1) sets.push_back(lines);
  for (const auto& m : minimal.stlc)
    if (std::find(sets.begin(), sets.end(), m) == sets.end()) sets.push_back(m);
  std::vector<SetVerdicts> verdicts;
  std::vector<CheckerResult> checks;
  row.all_checked = true;
  for (const auto& set : sets) {
    verdicts.push_back(certify_set(c, stable, set));
    const std::string name = set_label(c, set) + ".cert.json";
    const fs::path cert = dir / name;
    write_file_atomically(cert.string(), format_json(certificate_json(c, stable, verdicts.back())) + "\n");
    CheckerResult check{name, -1, ""};
    check.exit_code = run_checker(cert.string(), case_file, &check.message);
    row.all_checked = row.all_checked && check.exit_code == 0;
    checks.push_back(check);
  }
  std::vector<std::size_t> points;
  for (std::size_t i = 0; i < c.contacts.size(); ++i)
    if (c.contacts[i].is_point_type()) points.push_back(i);
  std::vector<PointSetVerdicts> point_verdicts;
  std::vector<CheckerResult> point_checks;
  if (c.slider.support().kind != SupportRegion::Kind::kPoints) {  // Prop. 5 needs a bounded distribution
    std::vector<std::vector<std::size_t>> point_sets;
    for (std::size_t i : points) point_sets.push_back({i});
    if (points.size() > 1) point_sets.push_back(points);
    for (const auto& set : point_sets) {
      point_verdicts.push_back(certify_point_set(c, set));
      const std::string name = set_label(c, set) + ".cert.json";
      const fs::path cert = dir / name;
      write_file_atomically(cert.string(), format_json(point_certificate_json(c, point_verdicts.back())) + "\n");
      CheckerResult check{name, -1, ""};
      check.exit_code = run_checker(cert.string(), case_file, &check.message);
      row.all_checked = row.all_checked && check.exit_code == 0;
      point_checks.push_back(check);
    }
  }
  if (!lines.empty()) {
    const SetProperties all = set_properties(stable, lines);
    row.controllable = all.controllable;
    row.stlc = all.stlc;
  }
  if (!minimal.stlc.empty()) {
    const std::vector<std::size_t>& best = minimal.stlc.front();
    row.minimal_stlc = joined_ids(c, best);
    const FrictionMargin f = friction_margin(c, best, DesignProperty::kStlc, 10);
    const CofMargin e = cof_margin(c, best, DesignProperty::kStlc, 10);
    char text[160];
    std::snprintf(text, sizeof text, "delta %.4g (mu %.4g), epsilon %.4g", to_double(f.delta), to_double(c.mu),
                  to_double(e.radius));
    row.margins = text;
  }
  write_file_atomically((dir / "report.html").string(),
                        part_report_html(c, stable, verdicts, checks, minimal, point_verdicts, point_checks));
  nlohmann::ordered_json summary{{"format", kSummaryFormat},     {"part", part},
                                 {"case_fingerprint", c.fingerprint}, {"report", row.report_link},
                                 {"line_contacts", row.line_contacts}, {"controllable", row.controllable},
                                 {"stlc", row.stlc},                 {"minimal_stlc", row.minimal_stlc},
                                 {"margins", row.margins},
                                 {"all_checked", row.all_checked}};
  // Written last: its presence marks the part as done.
  write_file_atomically((dir / "summary.json").string(), format_json(summary) + "\n");
  return row;
}

void progress(std::ostream& err, bool tty, std::size_t done, std::size_t total, const std::string& part) {
  if (!tty) {  // one line per part started, for logs
    if (done < total) err << "[" << done + 1 << "/" << total << "] " << part << "\n";
    return;
  }
  draw_progress_bar(err, "", done, total, part.substr(0, 30) + std::string(part.size() < 30 ? 30 - part.size() : 0, ' '));
}

}  // namespace

int run_batch(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string in_dir, out_dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      out << kBatchUsage;
      return kExitOk;
    }
    if (args[i] == "-o" && i + 1 < args.size()) {
      out_dir = args[++i];
    } else if (!args[i].empty() && args[i][0] != '-' && in_dir.empty()) {
      in_dir = args[i];
    } else {
      err << "pushcert batch: unexpected argument '" << args[i] << "'\n\n" << kBatchUsage;
      return kExitBadInput;
    }
  }
  if (in_dir.empty() || out_dir.empty()) {
    err << "pushcert batch: needs DIR and -o OUT\n\n" << kBatchUsage;
    return kExitBadInput;
  }
  std::error_code ec;
  if (!fs::is_directory(in_dir, ec)) {
    err << "pushcert: error: " << in_dir << ": not a folder\n";
    return kExitBadInput;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(in_dir, ec))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  const bool tty = isatty(STDERR_FILENO) != 0;
  std::vector<IndexRow> rows;
  std::size_t resumed = 0, bad = 0;
  try {
    for (std::size_t k = 0; k < files.size(); ++k) {
      const std::string part = files[k].stem().string();
      progress(err, tty, k, files.size(), part);
      IndexRow row;
      try {
        const Case c = read_case_file(files[k].string());
        const fs::path dir = fs::path(out_dir) / part;
        if (std::optional<IndexRow> done = load_summary(dir / "summary.json", c.fingerprint)) {
          row = *done;
          ++resumed;
        } else {
          row = certify_part(c, files[k].string(), part, dir);
        }
      } catch (const CaseError& e) {
        row.part = part;
        row.error = e.what();
        ++bad;
      }
      rows.push_back(row);
    }
    progress(err, tty, files.size(), files.size(), "");
    write_file_atomically((fs::path(out_dir) / "index.html").string(), index_html("pushcert part library: " + in_dir, rows));
  } catch (const std::runtime_error& e) {
    err << "\npushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }
  std::size_t rejected = 0;
  for (const IndexRow& r : rows) rejected += r.error.empty() && !r.all_checked;
  out << files.size() << " parts: " << files.size() - bad << " certified (" << resumed << " already done), " << bad
      << " bad input; index: " << (fs::path(out_dir) / "index.html").string() << "\n";
  if (rejected) {
    err << "pushcert: error: pushcert-check rejected certificates of " << rejected << " part(s)\n";
    return kExitFailure;
  }
  return bad ? kExitBadInput : kExitOk;
}

}  // namespace pushcert::cli
