#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>

#include "analysis/controllability/controllability.h"
#include "analysis/controllability/point_contact.h"
#include "analysis/design/certified_design.h"
#include "analysis/design/fixture_design.h"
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
#include "reports/output_lock.h"
#include "reports/library_index.h"
#include "reports/part_report.h"
#include "reports/region_json.h"
#include "reports/results_database.h"
#include "reports/sha256.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

namespace fs = std::filesystem;

const char* kBatchUsage =
    "usage: pushcert batch DIR -o OUT [--jobs N] [--shard K/N] [--directions stable|certified] [--design]\n"
    "                      [--checker PATH] [--check-timeout SECONDS]\n"
    "\n"
    "Certifies every part (case file) in DIR: for each part OUT/<part>/ gets the\n"
    "certificates of each line contact alone, all together and the minimal STLC sets,\n"
    "each re-checked by pushcert-check, and report.html; OUT/index.html links them.\n"
    "OUT/library.sqlite is the results database (pushcert query reads it; a shard writes\n"
    "OUT/shard-K-of-N.sqlite). A bad part is listed with its error and the batch goes on. A part is done when\n"
    "its summary.json is written (atomically, after its other files), so a batch that\n"
    "was stopped resumes where it stopped. A folder takes one run at a time (one per\n"
    "shard with --shard): a run that finds it in use is refused (exit 2).\n"
    "\n"
    "  --jobs N              parts certified in parallel by N worker processes, each\n"
    "                        with one long-lived pushcert-check (default: the cores)\n"
    "  --shard K/N           only the parts whose index in the sorted file list is K\n"
    "                        modulo N (0 <= K < N); writes OUT/shard-K-of-N.json instead\n"
    "                        of the index: pushcert merge builds it from all N shards\n"
    "  --directions certified  every set is decided over each line contact's certified\n"
    "                        region (pushcert enlarge: Stable's cone and at most 12 directions\n"
    "                        proved stable beyond it), the certificates are over those regions\n"
    "                        and the margins over the regions certified for mu - delta and the\n"
    "                        COF-robust certified directions; default stable (Stable's cones)\n"
    "  --design              every minimal STLC set's margins, ranked as pushcert design ranks\n"
    "                        them: the best-ranked set is marked in each report's overview and\n"
    "                        every minimal set's margins are in the database (about twice the\n"
    "                        batch's work); default: the first minimal set's margins only\n"
    "  --checker PATH        the checker (default: pushcert-check beside pushcert)\n"
    "  --check-timeout S     seconds one certificate may take to check (default 300);\n"
    "                        a checker that dies or hangs stops the batch (exit 1)\n";

const char* kMergeUsage =
    "usage: pushcert merge SHARD_OUT... -o OUT\n"
    "\n"
    "Joins the outputs of `pushcert batch DIR -o SHARD_OUT --shard K/N` for K = 0..N-1\n"
    "(in any order, in separate folders or all in one) into OUT: the part folders are\n"
    "copied (unless already in OUT) and OUT/index.html is written, byte for byte what\n"
    "one unsharded batch writes.\n";

// v2: with the smallest STLC set's size and margins as numbers (the index's histograms).
constexpr const char* kSummaryFormat = "pushcert-batch-summary-v2";

std::string joined_ids(const Case& c, const std::vector<std::size_t>& set) {
  std::string out;
  for (std::size_t i : set) out += (out.empty() ? "" : ", ") + c.contacts[i].id;
  return out;
}

// A finished part's summary, if present and made from this very case (same fingerprint)
// over the same directions ("stable" when the summary names none) and, with `design`,
// with the minimal sets ranked.
std::optional<IndexRow> load_summary(const fs::path& file, const std::string& fingerprint, const std::string& directions,
                                     bool design) {
  std::string text;
  if (read_file_whole(file.string(), &text) != ReadFailure::kNone) return std::nullopt;
  try {
    const JsonNode doc = parse_json_document(text);
    auto str = [&](const char* k) {
      const JsonNode* n = doc.find(k);
      return n && n->type == JsonNode::Type::kString ? n->text : std::string();
    };
    auto flag = [&](const char* k) {
      const JsonNode* n = doc.find(k);
      return n && n->type == JsonNode::Type::kBool && n->boolean;
    };
    if (str("format") != kSummaryFormat || str("case_fingerprint") != fingerprint) return std::nullopt;
    if ((str("directions").empty() ? std::string("stable") : str("directions")) != directions) return std::nullopt;
    if (flag("design") != design) return std::nullopt;
    IndexRow row;
    row.part = str("part");
    row.report_link = str("report");
    row.minimal_stlc = str("minimal_stlc");
    row.margins = str("margins");
    row.controllable = flag("controllable");
    auto number = [&](const char* k, double none) {
      const JsonNode* n = doc.find(k);
      return n && n->type == JsonNode::Type::kNumber ? std::stod(n->text) : none;
    };
    row.minimal_stlc_size = static_cast<std::size_t>(number("minimal_stlc_size", 0));
    row.delta_fraction = number("delta_fraction", -1);
    row.epsilon = number("epsilon", -1);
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

// An index row as JSON (the worker's answer to its parent, and the shard record).
nlohmann::ordered_json row_json(const IndexRow& r) {
  return {{"part", r.part},
          {"report", r.report_link},
          {"error", r.error},
          {"line_contacts", r.line_contacts},
          {"controllable", r.controllable},
          {"stlc", r.stlc},
          {"minimal_stlc", r.minimal_stlc},
          {"minimal_stlc_size", r.minimal_stlc_size},
          {"margins", r.margins},
          {"delta_fraction", r.delta_fraction},
          {"epsilon", r.epsilon},
          {"all_checked", r.all_checked}};
}

// The inverse of row_json; throws nlohmann::json::exception on a missing or mistyped field.
IndexRow row_from_json(const nlohmann::json& j) {
  IndexRow r;
  r.part = j.at("part").get<std::string>();
  r.report_link = j.at("report").get<std::string>();
  r.error = j.at("error").get<std::string>();
  r.line_contacts = j.at("line_contacts").get<std::size_t>();
  r.controllable = j.at("controllable").get<bool>();
  r.stlc = j.at("stlc").get<bool>();
  r.minimal_stlc = j.at("minimal_stlc").get<std::string>();
  r.minimal_stlc_size = j.at("minimal_stlc_size").get<std::size_t>();
  r.margins = j.at("margins").get<std::string>();
  r.delta_fraction = j.at("delta_fraction").get<double>();
  r.epsilon = j.at("epsilon").get<double>();
  r.all_checked = j.at("all_checked").get<bool>();
  return r;
}

// Certifies one part into `dir`, each certificate checked by `checker`; returns its index
// row. Throws CheckerFailure if the checker fails, std::runtime_error if a file cannot be
// written (summary.json, the "part done" marker, is then not written).
// The database record of a part's contacts (case frame: the frame of its case file).
std::vector<ContactRecord> contact_records(const Case& c) {
  static const char* const kTypes[] = {"line", "point", "point_edge", "boundary"};
  std::vector<ContactRecord> out;
  for (const ContactSpec& spec : c.contacts) {
    ContactRecord r;
    r.id = spec.id;
    r.type = kTypes[static_cast<int>(spec.type)];
    if (spec.type == ContactSpec::Type::kLine) {
      const Vec2 a = spec.line.a + c.slider.cof_case(), b = spec.line.b + c.slider.cof_case();
      r.ax = to_string(a.x), r.ay = to_string(a.y), r.bx = to_string(b.x), r.by = to_string(b.y);
    }
    out.push_back(r);
  }
  return out;
}

std::string members_text(const Case& c, const std::vector<std::size_t>& set) {
  std::string out;
  for (std::size_t i : set) out += (out.empty() ? "" : "+") + c.contacts[i].id;
  return out;
}

// With `certified`, the sets are decided over each line contact's certified region
// (CertifiedDesign): the certificates are over those regions and the margins over the
// directions certified for mu - delta and within eps of the COF.
IndexRow certify_part(const Case& c, const std::string& case_file, const std::string& part, const fs::path& dir,
                      CheckerSession& checker, PartRecord* record, bool certified, bool rank) {
  // A part that fails midway leaves no verdicts behind for the next part.
  struct Drain {
    CheckerSession& session;
    ~Drain() {
      try {
        session.discard_pending();
      } catch (...) {  // the session is broken now; its next use says so
      }
    }
  } drain{checker};
  std::vector<std::size_t> lines;
  for (std::size_t i = 0; i < c.contacts.size(); ++i)
    if (c.contacts[i].type == ContactSpec::Type::kLine) lines.push_back(i);
  std::optional<CertifiedDesign> regioned;  // with `certified`: the certified regions and their margins
  std::vector<const CertifiedRegion*> regions;
  if (certified && !lines.empty()) {
    regioned.emplace(c, EnlargeOptions{});
    regions = regioned->nominal_regions();
  }
  const std::vector<ContactStable> stable = regioned ? regioned->directions().nominal : analyze_stable(c);
  IndexRow row;
  row.part = part;
  row.report_link = part + "/report.html";
  row.line_contacts = lines.size();
  // The whole set's verdicts serve both its certificate and the minimal-set search.
  std::optional<SetVerdicts> whole;
  if (!lines.empty()) whole = certify_set(c, stable, lines);
  const MinimalSets minimal = whole ? minimal_sets(c, stable, *whole) : MinimalSets{};
  std::vector<std::vector<std::size_t>> sets;
  for (std::size_t i : lines) sets.push_back({i});
  if (lines.size() > 1) sets.push_back(lines);
  for (const auto& m : minimal.stlc)
    if (std::find(sets.begin(), sets.end(), m) == sets.end()) sets.push_back(m);
  std::vector<SetVerdicts> verdicts;
  std::vector<CheckerResult> checks;
  row.all_checked = true;
  // The part is this run's alone (the folder's or the shard's lock): what a killed run
  // left half-written here is stale.
  remove_temporary_files(dir.string());
  for (const auto& set : sets) {
    verdicts.push_back(set == lines ? *whole : certify_set(c, stable, set));
    const std::string name = set_label(c, set) + ".cert.json";
    const fs::path cert = dir / name;
    const std::string text =
        (regioned ? format_json(certified_set_certificate(c, stable, verdicts.back(), regions))
                : certificate_text(c, stable, verdicts.back())) +
        "\n";
    write_file_atomically(cert.string(), text);
    checker.submit(cert.string(), case_file);  // checked while the next one is computed
    checks.push_back(CheckerResult{name, -1, ""});
    SetRecord r;
    // sets: each line contact alone, then all of them, then the other minimal STLC sets.
    r.role = verdicts.size() <= lines.size() ? "alone" : set == lines ? "all" : "minimal_stlc";
    r.members = set;
    r.members_text = members_text(c, set);
    r.controllable = verdicts.back().controllable;
    r.stlc = verdicts.back().stlc;
    r.minimal_stlc = std::find(minimal.stlc.begin(), minimal.stlc.end(), set) != minimal.stlc.end();
    r.certificate = part + "/" + name;
    r.certificate_sha256 = sha256_hex(text);
    record->sets.push_back(r);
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
      const std::string text = format_json(point_certificate_json(c, point_verdicts.back())) + "\n";
      write_file_atomically(cert.string(), text);
      checker.submit(cert.string(), case_file);
      point_checks.push_back(CheckerResult{name, -1, ""});
      SetRecord r;
      r.role = point_verdicts.size() <= points.size() ? "point_alone" : "point_all";
      r.members = set;
      r.members_text = members_text(c, set);
      r.controllable = point_verdicts.back().controllable;
      r.stlc = point_verdicts.back().stlc;
      r.certificate = part + "/" + name;
      r.certificate_sha256 = sha256_hex(text);
      record->sets.push_back(r);
    }
  }
  if (whole) {  // the whole set's verdicts are its properties (set_properties)
    row.controllable = whole->controllable;
    row.stlc = whole->stlc;
  }
  PartReportOptions report;
  report.certified_directions = certified;
  if (!minimal.stlc.empty()) {
    // With `rank`, every minimal STLC set with its margins, ranked as pushcert design
    // ranks them (the report marks the best); else the first one's alone. The index
    // lists the first one's (in lexicographic order).
    const std::vector<std::vector<std::size_t>> margined =
        rank ? minimal.stlc : std::vector<std::vector<std::size_t>>{minimal.stlc.front()};
    const std::vector<RankedSet> ranked =
        regioned ? rank_sets(c, regioned->directions(), margined, DesignProperty::kStlc, 10)
               : rank_sets(c, stable, margined, DesignProperty::kStlc, 10);
    for (SetRecord& r : record->sets)
      for (const RankedSet& s : ranked)
        if (r.minimal_stlc && r.members == s.set)
          r.friction_margin = to_string(s.margin.delta), r.cof_margin = to_string(s.cof.radius);
    auto margins_text = [&](const RankedSet& s) {
      char text[160];
      std::snprintf(text, sizeof text, "delta %.4g (mu %.4g), epsilon %.4g", to_double(s.margin.delta),
                    to_double(c.mu), to_double(s.cof.radius));
      return std::string(text);
    };
    if (rank) {
      report.best_stlc = ranked.front().set;
      report.best_stlc_margins = margins_text(ranked.front());
    }
    const std::vector<std::size_t>& first = minimal.stlc.front();
    row.minimal_stlc = joined_ids(c, first);
    row.minimal_stlc_size = first.size();
    const RankedSet& listed = *std::find_if(ranked.begin(), ranked.end(), [&](const RankedSet& s) { return s.set == first; });
    const FrictionMargin& f = listed.margin;
    const CofMargin& e = listed.cof;
    row.margins = margins_text(listed);
    // For the index's histograms (drawing only): the share of mu that may be lost, the
    // COF margin.
    row.delta_fraction = sign(c.mu) > 0 ? to_double(f.delta) / to_double(c.mu) : 0;
    row.epsilon = to_double(e.radius);
  }
  // The verdicts, in submission order: the checker has worked on them meanwhile.
  std::size_t k = 0;
  for (std::vector<CheckerResult>* list : {&checks, &point_checks})
    for (CheckerResult& check : *list) {
      check.exit_code = checker.receive(&check.message);
      row.all_checked = row.all_checked && check.exit_code == 0;
      record->sets[k].checker_exit = check.exit_code;
      record->sets[k++].checker_message = check.message;
    }
  record->part = part;
  record->fingerprint = c.fingerprint;
  record->status = row.all_checked ? "certified" : "rejected";
  record->vertices = c.slider.circle() ? 0 : c.slider.vertices().size();
  record->line_contacts = lines.size();
  record->controllable = row.controllable;
  record->stlc = row.stlc;
  record->contacts = contact_records(c);
  write_file_atomically((dir / "report.html").string(),
                      part_report_html(c, stable, verdicts, checks, minimal, point_verdicts, point_checks, report));
  nlohmann::ordered_json summary{{"format", kSummaryFormat},     {"part", part},
                                 {"case_fingerprint", c.fingerprint}, {"report", row.report_link},
                                 {"line_contacts", row.line_contacts}, {"controllable", row.controllable},
                                 {"stlc", row.stlc},                 {"minimal_stlc", row.minimal_stlc},
                                 {"minimal_stlc_size", row.minimal_stlc_size},
                                 {"margins", row.margins},
                                 {"delta_fraction", row.delta_fraction}, {"epsilon", row.epsilon},
                                 {"all_checked", row.all_checked}};
  if (certified) summary["directions"] = "certified";
  if (rank) summary["design"] = true;
  // Written last: its presence marks the part as done and the files above complete.
  write_file_atomically((dir / "summary.json").string(), format_json(summary) + "\n");
  return row;
}

// One part, as the serial batch did it: resumed from its summary, certified, or a bad part.
struct PartOutcome {
  IndexRow row;
  bool resumed = false;
  std::string record;  ///< the part's database record (part_record_text); empty when resumed
};

// `recorded`: the fingerprint the results database holds for the part ("" if none). A
// part is taken as done only when its summary and the database both hold this very
// case; otherwise it is certified (again), which also records it.
PartOutcome do_part(const fs::path& file, const fs::path& out_dir, const std::string& recorded,
                    CheckerSession& checker, bool certified, bool rank) {
  PartOutcome o;
  const std::string part = file.stem().string();
  try {
    const Case c = read_case_file(file.string());
    const fs::path dir = out_dir / part;
    std::optional<IndexRow> done;
    if (recorded == c.fingerprint)
      done = load_summary(dir / "summary.json", c.fingerprint, certified ? "certified" : "stable", rank);
    if (done) {
      o.row = *done;
      o.resumed = true;
    } else {
      PartRecord record;
      o.row = certify_part(c, file.string(), part, dir, checker, &record, certified, rank);
      o.record = part_record_text(record);
    }
  } catch (const CaseError& e) {
    o.row = IndexRow{};
    o.row.part = part;
    o.row.error = e.what();
    PartRecord record;
    record.part = part;
    record.status = "bad_input";
    record.error = e.what();
    o.record = part_record_text(record);
  }
  return o;
}

// A failure to write the results database (the batch stops, exit 1).
struct ResultsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string in_dir, out_dir, checker;
  unsigned jobs = 1;
  std::size_t shard = 0, shards = 1;
  bool sharded = false;
  bool certified = false;  ///< --directions certified
  bool design = false;     ///< --design: every minimal STLC set ranked by its margins
  double timeout_seconds = kDefaultCheckTimeoutSeconds;
};

// ---------------------------------------------------------------- worker processes
//
// The parent forks --jobs workers before doing anything else with the analysis, so no
// state of the analysis libraries (GMP, CGAL, function-local caches) is ever shared:
// each worker is a separate process with its own pushcert-check. The parent sends part
// numbers ("K\n") down one pipe and reads one JSON line per part back from another;
// outputs depend on the part alone, never on which worker made them or when.

bool write_all(int fd, const std::string& s) {
  for (std::size_t sent = 0; sent < s.size();) {
    const ssize_t n = write(fd, s.data() + sent, s.size() - sent);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

// Reads from fd into *buffer until it holds a line; false at end of input.
bool read_line(int fd, std::string* buffer, std::string* line) {
  std::size_t end;
  while ((end = buffer->find('\n')) == std::string::npos) {
    char chunk[4096];
    const ssize_t n = read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer->append(chunk, static_cast<std::size_t>(n));
  }
  *line = buffer->substr(0, end);
  buffer->erase(0, end + 1);
  return true;
}

// The body of a worker process; returns its exit code.
int worker_main(int requests, int answers, const std::vector<fs::path>& files, const Options& o) {
  CheckerSession checker(o.checker, o.timeout_seconds);
  std::string buffer, line;
  while (read_line(requests, &buffer, &line)) {
    // "K<TAB>FINGERPRINT": the part, and what the results database holds for it.
    const std::size_t tab = line.find('\t');
    const std::size_t k = std::stoul(line.substr(0, tab));
    const std::string recorded = tab == std::string::npos ? "" : line.substr(tab + 1);
    nlohmann::ordered_json answer{{"index", k}};
    std::string record;
    bool fatal = false;
    try {
      const PartOutcome p = do_part(files[k], o.out_dir, recorded, checker, o.certified, o.design);
      answer["row"] = row_json(p.row);
      answer["resumed"] = p.resumed;
      // The record's lines follow the answer's.
      answer["record_lines"] = static_cast<std::size_t>(std::count(p.record.begin(), p.record.end(), '\n'));
      record = p.record;
    } catch (const CheckerFailure& e) {
      answer["fatal"] = e.what();
      fatal = true;
    } catch (const std::exception& e) {  // an output failure, or an internal error of the analysis
      answer["fatal"] = files[k].filename().string() + ": " + e.what();
      fatal = true;
    }
    if (!write_all(answers, answer.dump() + "\n" + record) || fatal) return kExitFailure;
  }
  return kExitOk;
}

struct Worker {
  pid_t pid = -1;
  int requests = -1, answers = -1;  // the parent's ends
  std::string buffer;
  std::optional<std::size_t> busy;  // the part being certified
  // An answer whose record lines have not all come yet: the answer, and the lines so far.
  std::optional<nlohmann::json> answer;
  std::string record;
  std::size_t record_left = 0;
};

std::string describe_exit(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  return "stopped";
}

void progress_bar(std::ostream& err, std::size_t done, std::size_t total, const std::string& part) {
  draw_progress_bar(err, "", done, total, part.substr(0, 30) + std::string(part.size() < 30 ? 30 - part.size() : 0, ' '));
}

// Certifies the parts files[selected[i]] with o.jobs workers; the outcomes come back in
// the order of `selected`. Progress: on a terminal one bar, redrawn as parts finish;
// otherwise "[i/total] part" for each part, in order (a part finished early waits for
// those before it), so the log is the same for any number of workers. Returns the first
// fatal failure (a checker or a worker that died or hung, an output failure, or
// `finished` throwing ResultsError), after the other workers finished the part each
// had (a worker may have been given its next part just before: it finishes that one
// too); no more parts are started after it. `finished(file index, outcome)` is called
// in this process as each part comes back, in the order they finish, after its worker
// has been given its next part.
std::optional<std::string> run_workers(const std::vector<fs::path>& files, const std::vector<std::size_t>& selected,
                                       const Options& o, std::ostream& out, std::ostream& err,
                                       std::vector<std::optional<PartOutcome>>* outcomes,
                                       const std::function<std::string(std::size_t)>& recorded,
                                       const std::function<void(std::size_t, const PartOutcome&)>& finished) {
  const bool tty = isatty(STDERR_FILENO) != 0;
  const std::size_t total = selected.size();
  outcomes->assign(total, std::nullopt);
  if (total == 0) {
    if (tty) progress_bar(err, 0, 0, "");
    return std::nullopt;
  }
  signal(SIGPIPE, SIG_IGN);  // a dead worker shows as EPIPE
  out.flush();
  err.flush();
  std::vector<Worker> workers(std::min<std::size_t>(o.jobs, total));
  const pid_t parent = getpid();
  std::map<std::size_t, std::size_t> position;  // file index -> position in `selected`
  for (std::size_t i = 0; i < total; ++i) position[selected[i]] = i;
  for (std::size_t w = 0; w < workers.size(); ++w) {
    int req[2], ans[2];
    if (pipe2(req, O_CLOEXEC) != 0 || pipe2(ans, O_CLOEXEC) != 0)
      return std::string("cannot create a pipe for a worker: ") + strerror(errno);
    const pid_t pid = fork();
    if (pid < 0) return std::string("cannot start a worker: ") + strerror(errno);
    if (pid == 0) {
      // A worker shares the run's claim on its folder (the lock's descriptor): it dies
      // with the run, however the run ends, so that a killed run lets go of the folder
      // at once instead of when its workers finish their parts.
      if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(kExitFailure);
      for (std::size_t v = 0; v < w; ++v) {  // the parent's ends of earlier workers
        close(workers[v].requests);
        close(workers[v].answers);
      }
      close(req[1]);
      close(ans[0]);
      int code = kExitFailure;
      try {
        code = worker_main(req[0], ans[1], files, o);
      } catch (...) {
      }
      _exit(code);  // no atexit handlers, no flush of the parent's stream buffers
    }
    close(req[0]);
    close(ans[1]);
    workers[w].pid = pid;
    workers[w].requests = req[1];
    workers[w].answers = ans[0];
  }
  std::optional<std::string> fatal;
  std::size_t next = 0, done = 0, reported = 0;
  auto dispatch = [&](Worker& w) {
    if (!fatal && next < total &&
        write_all(w.requests, std::to_string(selected[next]) + "\t" + recorded(selected[next]) + "\n")) {
      w.busy = selected[next++];
      return;
    }
    if (w.requests >= 0) close(w.requests);  // no more work: the worker ends
    w.requests = -1;
  };
  for (Worker& w : workers) dispatch(w);
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<Worker*> who;
    for (Worker& w : workers)
      if (w.answers >= 0) {
        fds.push_back({w.answers, POLLIN, 0});
        who.push_back(&w);
      }
    if (fds.empty()) break;
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      fatal = fatal ? fatal : std::string("cannot wait for the workers: ") + strerror(errno);
      break;
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (!fds[i].revents) continue;
      Worker& w = *who[i];
      char chunk[4096];
      const ssize_t n = read(w.answers, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {  // the worker ended
        close(w.answers);
        w.answers = -1;
        if (w.requests >= 0) close(w.requests);
        w.requests = -1;
        int status = 0;
        waitpid(w.pid, &status, 0);
        w.pid = -1;
        if (w.busy && !fatal)
          fatal = "the worker certifying " + files[*w.busy].filename().string() + " " + describe_exit(status);
        continue;
      }
      w.buffer.append(chunk, static_cast<std::size_t>(n));
      // Answers: a JSON line, then as many lines of the part's record as it says.
      for (;;) {
        std::size_t end;
        if (!w.answer) {
          if ((end = w.buffer.find('\n')) == std::string::npos) break;
          const std::string line = w.buffer.substr(0, end);
          w.buffer.erase(0, end + 1);
          try {
            w.answer = nlohmann::json::parse(line);
            w.record_left = w.answer->value("record_lines", std::size_t{0});
          } catch (const std::exception& e) {
            w.answer = nlohmann::json{{"out_of_protocol", e.what()}};
            w.record_left = 0;
          }
        }
        while (w.record_left > 0 && (end = w.buffer.find('\n')) != std::string::npos) {
          w.record.append(w.buffer, 0, end + 1);
          w.buffer.erase(0, end + 1);
          --w.record_left;
        }
        if (w.record_left > 0) break;  // the rest of the record is still on its way
        const nlohmann::json answer = std::move(*w.answer);
        const std::string record = std::move(w.record);
        w.answer.reset();
        w.record.clear();
        const std::size_t k = w.busy.value_or(files.size());
        w.busy.reset();
        bool dispatched = false;
        try {
          if (answer.contains("out_of_protocol")) throw std::runtime_error(answer.at("out_of_protocol").get<std::string>());
          if (answer.at("index").get<std::size_t>() != k) throw std::runtime_error("answer for another part");
          if (answer.contains("fatal")) {
            if (!fatal) fatal = answer.at("fatal").get<std::string>();
          } else {
            PartOutcome& p = *((*outcomes)[position.at(k)] =
                                   PartOutcome{row_from_json(answer.at("row")), answer.at("resumed").get<bool>(), record});
            ++done;
            // The worker's next part first: it certifies while this one is recorded.
            dispatch(w);
            dispatched = true;
            finished(k, p);
          }
        } catch (const ResultsError& e) {
          if (!fatal) fatal = e.what();
        } catch (const std::exception& e) {
          if (!fatal) fatal = std::string("a worker answered out of protocol: ") + e.what();
        }
        if (tty && !fatal) progress_bar(err, done, total, files[k].stem().string());
        while (!tty && reported < total && (*outcomes)[reported]) {
          err << "[" << reported + 1 << "/" << total << "] " << files[selected[reported]].stem().string() << "\n";
          ++reported;
        }
        if (!dispatched) dispatch(w);
      }
    }
  }
  for (Worker& w : workers)  // reaped above as each one ended; here only after a failed poll
    if (w.pid > 0) {
      kill(w.pid, SIGKILL);
      int status = 0;
      waitpid(w.pid, &status, 0);
    }
  return fatal;
}

// ---------------------------------------------------------------- arguments

// v2: rows with the smallest STLC set's size and margins as numbers (the histograms).
constexpr const char* kShardFormat = "pushcert-batch-shard-v2";

std::string shard_file_name(std::size_t k, std::size_t n) {
  return "shard-" + std::to_string(k) + "-of-" + std::to_string(n) + ".json";
}

// The results database of a whole library, and of one shard of it.
constexpr const char* kDatabaseName = "library.sqlite";
std::string shard_database_name(std::size_t k, std::size_t n) {
  return "shard-" + std::to_string(k) + "-of-" + std::to_string(n) + ".sqlite";
}

// A whole number written in decimal digits only (no sign, no spaces), at most 9 digits.
std::optional<std::size_t> whole_number(const std::string& s) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return static_cast<std::size_t>(std::stoul(s));
}

// Parses the arguments of batch into *o; returns the error message, if any.
std::optional<std::string> parse_batch_args(const std::vector<std::string>& args, Options* o, bool* help) {
  o->checker = default_checker_path();
  cpu_set_t cpus;
  const int cores = sched_getaffinity(0, sizeof cpus, &cpus) == 0 ? CPU_COUNT(&cpus) : 1;
  o->jobs = static_cast<unsigned>(std::max(1, cores));
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--help" || a == "-h") {
      *help = true;
      return std::nullopt;
    }
    if (a == "-o" && has_value) {
      o->out_dir = args[++i];
    } else if (a == "--jobs" && has_value) {
      const std::optional<std::size_t> n = whole_number(args[++i]);
      if (!n || *n < 1 || *n > 1024) return "--jobs '" + args[i] + "': expected a whole number from 1 to 1024";
      o->jobs = static_cast<unsigned>(*n);
    } else if (a == "--shard" && has_value) {
      const std::string v = args[++i];
      const std::size_t slash = v.find('/');
      const std::optional<std::size_t> k = slash == std::string::npos ? std::nullopt : whole_number(v.substr(0, slash));
      const std::optional<std::size_t> n = slash == std::string::npos ? std::nullopt : whole_number(v.substr(slash + 1));
      if (!k || !n) return "--shard '" + v + "': expected K/N, two whole numbers, e.g. 0/4 (shards are 0 to N-1)";
      if (*n < 1) return "--shard '" + v + "': N, the number of shards, must be at least 1";
      if (*k >= *n)
        return "--shard '" + v + "': K must be below N (the " + std::to_string(*n) + " shards are 0 to " +
               std::to_string(*n - 1) + ")";
      o->shard = *k;
      o->shards = *n;
      o->sharded = true;
    } else if (a == "--directions" && has_value) {
      const std::string v = args[++i];
      if (v != "stable" && v != "certified") return "--directions '" + v + "': expected 'stable' or 'certified'";
      o->certified = v == "certified";
    } else if (a == "--design") {
      o->design = true;
    } else if (a == "--checker" && has_value) {
      o->checker = args[++i];
    } else if (a == "--check-timeout" && has_value) {
      const std::string v = args[++i];
      char* end = nullptr;
      errno = 0;
      const double t = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || errno != 0 || !(t > 0) || t > 86400)
        return "--check-timeout '" + v + "': expected a number of seconds above 0 (at most 86400)";
      o->timeout_seconds = t;
    } else if (!a.empty() && a[0] != '-' && o->in_dir.empty()) {
      o->in_dir = a;
    } else {
      return "unexpected argument '" + a + "'";
    }
  }
  if (o->in_dir.empty() || o->out_dir.empty()) return std::string("needs DIR and -o OUT");
  return std::nullopt;
}

std::string index_title(const std::string& in_dir, bool certified) {
  return "pushcert part library: " + in_dir + (certified ? " (over certified regions)" : "");
}

// The index and its pages, each written atomically, the pages first so that the index
// never links a page that is not there; pages of an earlier, larger library are removed
// (the folder is this run's, its claim).
void write_index(const std::string& out_dir, const std::string& title, const std::vector<IndexRow>& rows) {
  const std::vector<IndexPage> pages = library_index(title, rows);
  std::set<std::string> written;
  for (std::size_t k = pages.size(); k-- > 0;) {
    write_file_atomically((fs::path(out_dir) / pages[k].path).string(), pages[k].html);
    written.insert(pages[k].path);
  }
  std::error_code ec;
  for (fs::directory_iterator it(out_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind("index-page-", 0) == 0 && it->path().extension() == ".html" && !written.count(name)) {
      std::error_code gone;
      fs::remove(it->path(), gone);
    }
  }
}

}  // namespace

int run_batch(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Options o;
  bool help = false;
  if (const std::optional<std::string> bad = parse_batch_args(args, &o, &help)) {
    err << "pushcert batch: " << *bad << "\n\n" << kBatchUsage;
    return kExitBadInput;
  }
  if (help) {
    out << kBatchUsage;
    return kExitOk;
  }
  std::error_code ec;
  if (!fs::is_directory(o.in_dir, ec)) {
    err << "pushcert: error: " << o.in_dir << ": not a folder\n";
    return kExitBadInput;
  }
  if (fs::is_directory(o.checker, ec) || access(o.checker.c_str(), X_OK) != 0) {
    const bool chosen = o.checker != default_checker_path();
    err << "pushcert: error: " << (chosen ? "--checker " : "the checker ") << o.checker
        << ": not an executable file" << (chosen ? "" : " (pushcert-check belongs beside pushcert)") << "\n";
    return chosen ? kExitBadInput : kExitFailure;
  }
  // The run's claim on what it writes: the whole folder, or its shard of it. Held until
  // the run ends; the kernel lets it go if the run is killed.
  FolderClaim claim;
  try {
    claim = o.sharded ? claim_shard(o.out_dir, o.shard, o.shards) : claim_folder(o.out_dir, "batch");
    if (claim.refusal.empty())
      remove_temporary_files(o.out_dir, o.sharded ? shard_file_name(o.shard, o.shards) : "");
  } catch (const std::runtime_error& e) {
    err << "pushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }
  if (!claim.refusal.empty()) {
    err << "pushcert: error: " << claim.refusal << "\n";
    return kExitBadInput;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(o.in_dir, ec))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename().string() < b.filename().string(); });
  // Shard K of N: the files whose index in the sorted list is K modulo N.
  std::vector<std::size_t> selected;
  for (std::size_t i = o.shard; i < files.size(); i += o.shards) selected.push_back(i);

  // The results database, written as the parts come back, one transaction each: a
  // shard writes its own (merge joins them), so that no two processes write one file.
  std::optional<ResultsDatabase> db;
  const std::string db_file =
      (fs::path(o.out_dir) / (o.sharded ? shard_database_name(o.shard, o.shards) : std::string(kDatabaseName))).string();
  try {
    db.emplace(db_file, o.in_dir, o.sharded ? std::to_string(o.shard) + "/" + std::to_string(o.shards) : "");
    db->set_meta("directions", o.certified ? "certified" : "stable");
  } catch (const std::runtime_error& e) {
    err << "pushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }
  const auto recorded = [&](std::size_t k) {
    try {
      return db->recorded(files[k].stem().string()).value_or("");
    } catch (const std::runtime_error&) {
      return std::string();  // read again when the part is written
    }
  };
  const auto record = [&](std::size_t k, const PartOutcome& p) {
    if (p.resumed) return;  // the database holds it already
    try {
      PartRecord r = part_record_from_text(p.record);
      r.file = files[k].string();
      db->put(r);
    } catch (const std::exception& e) {
      throw ResultsError(db_file + ": " + e.what());
    }
  };
  std::vector<std::optional<PartOutcome>> outcomes;
  if (const std::optional<std::string> fatal =
          run_workers(files, selected, o, out, err, &outcomes, recorded, record)) {
    err << "\npushcert: error: " << *fatal << "\n"
        << "pushcert: the batch stopped; finished parts keep their summary.json, the others are redone when it is "
           "run again\n";
    return kExitFailure;
  }
  std::vector<IndexRow> rows;
  std::size_t resumed = 0, bad = 0, rejected = 0;
  for (const std::optional<PartOutcome>& p : outcomes) {
    rows.push_back(p->row);
    resumed += p->resumed;
    bad += !p->row.error.empty();
    rejected += p->row.error.empty() && !p->row.all_checked;
  }
  std::string written;
  try {
    std::vector<std::string> names;  // the parts of this run: the database keeps no others
    for (const IndexRow& r : rows) names.push_back(r.part);
    db->keep_only(names);
    if (o.sharded) {
      nlohmann::ordered_json parts = nlohmann::ordered_json::array();
      for (const IndexRow& r : rows) parts.push_back(row_json(r));
      nlohmann::ordered_json record{{"format", kShardFormat},     {"source", o.in_dir},
                                          {"shard", o.shard},           {"shards", o.shards},
                                          {"library_parts", files.size()}, {"parts", parts}};
      if (o.certified) record["directions"] = "certified";
      written = (fs::path(o.out_dir) / shard_file_name(o.shard, o.shards)).string();
      write_file_atomically(written, format_json(record) + "\n");
    } else {
      written = (fs::path(o.out_dir) / "index.html").string();
      write_index(o.out_dir, index_title(o.in_dir, o.certified), rows);
    }
  } catch (const std::runtime_error& e) {
    err << "\npushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }
  if (o.sharded)
    out << "shard " << o.shard << "/" << o.shards << ": " << rows.size() << " of " << files.size() << " parts: ";
  else
    out << files.size() << " parts: ";
  out << rows.size() - bad << " certified (" << resumed << " already done), " << bad << " bad input; "
      << (o.sharded ? "shard record: " : "index: ") << written << "\n";
  if (rejected) {
    err << "pushcert: error: pushcert-check rejected certificates of " << rejected << " part(s)\n";
    return kExitFailure;
  }
  return bad ? kExitBadInput : kExitOk;
}

namespace {

// One shard's record, read from SHARD_OUT/shard-K-of-N.json.
struct ShardRecord {
  fs::path dir, file;
  std::string source;
  std::string directions = "stable";  ///< "certified" for batch --directions certified
  std::size_t shard = 0, shards = 0, library_parts = 0;
  std::vector<IndexRow> rows;
};

struct MergeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

ShardRecord read_shard_record(const fs::path& dir, const fs::path& file) {
  std::string text;
  if (read_file_whole(file.string(), &text) != ReadFailure::kNone)
    throw MergeError(file.string() + ": cannot read the file");
  ShardRecord r;
  r.dir = dir;
  r.file = file;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("format").get<std::string>() != kShardFormat)
      throw MergeError(file.string() + ": format: expected \"" + kShardFormat + "\"");
    r.source = j.at("source").get<std::string>();
    r.shard = j.at("shard").get<std::size_t>();
    r.shards = j.at("shards").get<std::size_t>();
    r.library_parts = j.at("library_parts").get<std::size_t>();
    r.directions = j.value("directions", std::string("stable"));
    for (const nlohmann::json& row : j.at("parts")) r.rows.push_back(row_from_json(row));
  } catch (const nlohmann::json::exception& e) {
    throw MergeError(file.string() + ": not a shard record of pushcert batch: " + e.what());
  }
  if (r.shards < 1 || r.shard >= r.shards)
    throw MergeError(file.string() + ": shard " + std::to_string(r.shard) + "/" + std::to_string(r.shards) +
                     " is not a shard (K must be below N)");
  if (file.filename() != shard_file_name(r.shard, r.shards))
    throw MergeError(file.string() + ": holds shard " + std::to_string(r.shard) + "/" + std::to_string(r.shards) +
                     ", which its name does not say");
  return r;
}

// Copies the files of one part's folder into `to`, each atomically (leftover .tmp files
// of a stopped run are not outputs and stay behind).
void copy_part(const fs::path& from, const fs::path& to) {
  std::vector<fs::path> names;
  for (const auto& e : fs::directory_iterator(from))
    if (e.is_regular_file() && e.path().extension() != ".tmp") names.push_back(e.path());
  std::sort(names.begin(), names.end());
  for (const fs::path& f : names) {
    std::string text;
    if (read_file_whole(f.string(), &text) != ReadFailure::kNone) throw std::runtime_error(f.string() + ": cannot read");
    write_file_atomically((to / f.filename()).string(), text);
  }
}

// OUT/library.sqlite from the shards' databases (SHARD_OUT/shard-K-of-N.sqlite): made
// under a temporary name and renamed into place, so that a reader sees the old
// database or the whole new one. Throws std::runtime_error naming a shard whose
// database is missing or does not hold its parts (a shard run before databases were
// written: run it again, it resumes).
void write_merged_database(const std::vector<ShardRecord>& records, const std::string& out_dir) {
  const fs::path final_path = fs::path(out_dir) / kDatabaseName;
  const fs::path tmp = fs::path(out_dir) / (std::string(".") + kDatabaseName + "." + std::to_string(getpid()) + ".tmp");
  std::error_code ec;
  for (const char* extra : {"", "-wal", "-shm", "-journal"}) fs::remove(tmp.string() + extra, ec);
  try {
    {
      ResultsDatabase db(tmp.string(), records.front().source, "", ResultsDatabase::Durability::kScratch);
      db.set_meta("directions", records.front().directions);
      for (const ShardRecord& r : records) {
        const fs::path shard_db = r.dir / shard_database_name(r.shard, r.shards);
        if (!fs::exists(shard_db))
          throw std::runtime_error(shard_db.string() + " is missing: run shard " + std::to_string(r.shard) + "/" +
                                   std::to_string(r.shards) + " again (it resumes and writes it)");
        const std::size_t before = db.parts();
        db.copy_from(shard_db.string());
        if (db.parts() - before != r.rows.size())
          throw std::runtime_error(shard_db.string() + " holds " + std::to_string(db.parts() - before) +
                                   " parts, its shard record " + std::to_string(r.rows.size()) + ": run shard " +
                                   std::to_string(r.shard) + "/" + std::to_string(r.shards) + " again");
      }
      db.create_keys();
    }
    // A log left by a killed writer of the old database must not be replayed onto the
    // new one: it is the old one's (the folder is this run's, its claim).
    for (const char* extra : {"-wal", "-shm", "-journal"}) fs::remove(final_path.string() + extra, ec);
    fs::rename(tmp, final_path);
  } catch (...) {
    for (const char* extra : {"", "-wal", "-shm", "-journal"}) fs::remove(tmp.string() + extra, ec);
    throw;
  }
}

}  // namespace

int run_merge(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::vector<std::string> inputs;
  std::string out_dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      out << kMergeUsage;
      return kExitOk;
    }
    if (args[i] == "-o" && i + 1 < args.size() && out_dir.empty()) {
      out_dir = args[++i];
    } else if (!args[i].empty() && args[i][0] != '-') {
      inputs.push_back(args[i]);
    } else {
      err << "pushcert merge: unexpected argument '" << args[i] << "'\n\n" << kMergeUsage;
      return kExitBadInput;
    }
  }
  if (inputs.empty() || out_dir.empty()) {
    err << "pushcert merge: needs at least one SHARD_OUT and -o OUT\n\n" << kMergeUsage;
    return kExitBadInput;
  }
  // The shards' folders are read, and OUT written, by this run alone: not while a shard
  // still runs in one of them, nor while another merge writes OUT.
  std::vector<FolderClaim> claims;
  std::set<fs::path> claimed;
  auto claim = [&](const std::string& dir) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(dir, ec);
    if (!claimed.insert(ec ? fs::path(dir) : canonical).second) return true;
    claims.push_back(claim_folder(dir, "merge"));
    if (claims.back().refusal.empty()) return true;
    err << "pushcert merge: " << claims.back().refusal << "\n";
    return false;
  };
  std::vector<ShardRecord> records;
  std::vector<IndexRow> rows;
  std::vector<const ShardRecord*> owner;  // per row
  try {
    for (const std::string& input : inputs) {
      std::error_code ec;
      if (fs::is_directory(input, ec) && !claim(input)) return kExitBadInput;
    }

    std::set<fs::path> seen_dirs;
    for (const std::string& input : inputs) {
      std::error_code ec;
      if (!fs::is_directory(input, ec)) throw MergeError(input + ": not a folder");
      const fs::path canonical = fs::canonical(input, ec);
      if (!seen_dirs.insert(ec ? fs::path(input) : canonical).second) throw MergeError(input + ": given twice");
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(input, ec)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && name.rfind("shard-", 0) == 0 && e.path().extension() == ".json")
          found.push_back(e.path());
      }
      if (found.empty())
        throw MergeError(input + ": holds no shard record (shard-K-of-N.json, written by pushcert batch --shard K/N)");
      std::sort(found.begin(), found.end());
      for (const fs::path& f : found) records.push_back(read_shard_record(input, f));
    }
    const ShardRecord& first = records.front();
    std::map<std::size_t, const ShardRecord*> by_shard;
    for (const ShardRecord& r : records) {
      if (r.source != first.source)
        throw MergeError("inconsistent shards: " + r.file.string() + " is of library \"" + r.source + "\", " +
                         first.file.string() + " of \"" + first.source + "\" (run every shard with the same DIR)");
      if (r.directions != first.directions)
        throw MergeError("inconsistent shards: " + r.file.string() + " was certified over " + r.directions +
                         " directions, " + first.file.string() + " over " + first.directions +
                         " (run every shard with the same --directions)");
      if (r.shards != first.shards || r.library_parts != first.library_parts)
        throw MergeError("inconsistent shards: " + r.file.string() + " is shard " + std::to_string(r.shard) + "/" +
                         std::to_string(r.shards) + " of " + std::to_string(r.library_parts) + " parts, " +
                         first.file.string() + " shard " + std::to_string(first.shard) + "/" +
                         std::to_string(first.shards) + " of " + std::to_string(first.library_parts));
      if (!by_shard.emplace(r.shard, &r).second)
        throw MergeError("shard " + std::to_string(r.shard) + "/" + std::to_string(r.shards) + " is given twice: " +
                         by_shard[r.shard]->file.string() + " and " + r.file.string());
    }
    for (std::size_t k = 0; k < first.shards; ++k)
      if (!by_shard.count(k))
        throw MergeError("shard " + std::to_string(k) + "/" + std::to_string(first.shards) +
                         " is missing (run pushcert batch ... --shard " + std::to_string(k) + "/" +
                         std::to_string(first.shards) + " first)");
    // By file name (the part and ".json"), the order batch sorts the library in.
    // file name -> its shard's record and its row there
    std::map<std::string, std::pair<const ShardRecord*, const IndexRow*>> part_owner;
    for (const ShardRecord& r : records)
      for (const IndexRow& row : r.rows) {
        const auto [it, fresh] = part_owner.emplace(row.part + ".json", std::make_pair(&r, &row));
        if (!fresh)
          throw MergeError("duplicate part \"" + row.part + "\": in " + it->second.first->file.string() + " and " +
                           r.file.string());
      }
    if (part_owner.size() != first.library_parts)
      throw MergeError("inconsistent shards: they hold " + std::to_string(part_owner.size()) +
                       " parts, the library has " + std::to_string(first.library_parts));
    // The part with sorted index i belongs to shard i mod N, as batch --shard chose.
    std::size_t i = 0;
    for (const auto& [file, owner_row] : part_owner) {
      const ShardRecord* r = owner_row.first;
      const std::string part = file.substr(0, file.size() - 5);
      if (i % first.shards != r->shard)
        throw MergeError("inconsistent shards: part \"" + part + "\" is in shard " + std::to_string(r->shard) +
                         ", its place in the library puts it in shard " + std::to_string(i % first.shards));
      ++i;
    }
    for (const auto& [file, owner_row] : part_owner) {
      const auto [r, it] = owner_row;
      const std::string part = file.substr(0, file.size() - 5);
      if (it->error.empty() && !fs::exists(r->dir / part / "summary.json"))
        throw MergeError(r->file.string() + ": part \"" + part + "\" has no " + (r->dir / part / "summary.json").string() +
                         " (was the shard's folder changed after it ran?)");
      rows.push_back(*it);
      owner.push_back(r);
    }
  } catch (const MergeError& e) {
    err << "pushcert merge: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::runtime_error& e) {  // a lock file that cannot be made
    err << "pushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }
  std::size_t bad = 0, rejected = 0;
  try {
    if (!claim(out_dir)) return kExitBadInput;
    remove_temporary_files(out_dir, "index.html");
    std::error_code ec;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      bad += !rows[i].error.empty();
      rejected += rows[i].error.empty() && !rows[i].all_checked;
      if (!rows[i].error.empty()) continue;
      const fs::path from = owner[i]->dir / rows[i].part, to = fs::path(out_dir) / rows[i].part;
      if (!fs::equivalent(from, to, ec)) copy_part(from, to);
    }
    write_index(out_dir, index_title(records.front().source, records.front().directions == "certified"), rows);
    write_merged_database(records, out_dir);
  } catch (const std::exception& e) {
    err << "pushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }
  out << records.front().shards << " shards merged: " << rows.size() << " parts: " << rows.size() - bad
      << " certified, " << bad << " bad input; index: " << (fs::path(out_dir) / "index.html").string() << "\n";
  if (rejected) {
    err << "pushcert: error: pushcert-check rejected certificates of " << rejected << " part(s)\n";
    return kExitFailure;
  }
  return bad ? kExitBadInput : kExitOk;
}

}  // namespace pushcert::cli
