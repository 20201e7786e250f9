#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "analysis/controllability.h"
#include "analysis/stable_analysis.h"
#include "app/checker_process.h"
#include "app/commands.h"
#include "reports/case_reader.h"
#include "reports/certificate_json.h"
#include "reports/output_files.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

namespace fs = std::filesystem;

const char* kCertifyUsage =
    "usage: pushcert certify CASE.json [--set a,b | --sets all] [--json] [-o DIR]\n"
    "\n"
    "Decides controllability (Props. 1-2) and small-time local controllability\n"
    "(Prop. 4) of the slider by the stable pushes of contact sets, with exact\n"
    "certificates (docs/certificates.md). Default sets: each line contact alone and\n"
    "all line contacts together.\n"
    "  --set a,b    only the set of these contact ids\n"
    "  --sets all   every nonempty subset of the line contacts (at most 12 contacts)\n"
    "  --json       print the verdicts and certificates as JSON\n"
    "  -o DIR       write DIR/<set>.cert.json and DIR/certify.json, each certificate\n"
    "               re-checked by pushcert-check before it is reported\n";

constexpr std::size_t kMaxAllSubsets = 12;

struct Options {
  std::string case_file;
  std::optional<std::string> set;
  bool all_sets = false;
  bool json = false;
  std::optional<std::string> out_dir;
};

std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size()) {
        err << "pushcert certify: " << a << " needs a value\n";
        return std::nullopt;
      }
      return args[++i];
    };
    if (a == "--json") {
      o.json = true;
    } else if (a == "--set") {
      if (!(o.set = value())) return std::nullopt;
    } else if (a == "--sets") {
      const std::optional<std::string> v = value();
      if (!v) return std::nullopt;
      if (*v != "all") {
        err << "pushcert certify: --sets takes 'all'\n";
        return std::nullopt;
      }
      o.all_sets = true;
    } else if (a == "-o" || a == "--output") {
      if (!(o.out_dir = value())) return std::nullopt;
    } else if (a.size() > 1 && a[0] == '-') {
      err << "pushcert certify: unknown option '" << a << "'\n";
      return std::nullopt;
    } else if (o.case_file.empty()) {
      o.case_file = a;
    } else {
      err << "pushcert certify: one case file at a time\n";
      return std::nullopt;
    }
  }
  if (o.case_file.empty()) {
    err << "pushcert certify: no case file given\n";
    return std::nullopt;
  }
  if (o.set && o.all_sets) {
    err << "pushcert certify: give --set or --sets all, not both\n";
    return std::nullopt;
  }
  return o;
}

// The contact sets to certify, or nullopt after printing why (bad input).
std::optional<std::vector<std::vector<std::size_t>>> choose_sets(const Case& c, const Options& o,
                                                                 const std::string& file, std::ostream& err) {
  std::vector<std::size_t> lines;
  for (std::size_t i = 0; i < c.contacts.size(); ++i)
    if (c.contacts[i].type == ContactSpec::Type::kLine) lines.push_back(i);
  std::vector<std::vector<std::size_t>> sets;
  if (o.set) {
    std::vector<std::size_t> set;
    std::stringstream ids(*o.set);
    std::string id;
    while (std::getline(ids, id, ',')) {
      auto it = std::find_if(c.contacts.begin(), c.contacts.end(), [&](const ContactSpec& s) { return s.id == id; });
      if (it == c.contacts.end()) {
        err << "pushcert: error: " << file << ": --set: no contact with id \"" << id << "\"\n";
        return std::nullopt;
      }
      if (it->type != ContactSpec::Type::kLine) {
        err << "pushcert: error: " << file << ": --set: contact \"" << id
            << "\" is a point contact; certificates cover line contacts (Stable)\n";
        return std::nullopt;
      }
      const std::size_t index = static_cast<std::size_t>(it - c.contacts.begin());
      if (std::find(set.begin(), set.end(), index) != set.end()) {
        err << "pushcert: error: " << file << ": --set: contact \"" << id << "\" is listed twice\n";
        return std::nullopt;
      }
      set.push_back(index);
    }
    if (set.empty()) {
      err << "pushcert: error: " << file << ": --set: no contact ids given\n";
      return std::nullopt;
    }
    std::sort(set.begin(), set.end());
    sets.push_back(set);
    return sets;
  }
  if (lines.empty()) {
    err << "pushcert: error: " << file << ": contacts: the case has no line contact to certify\n";
    return std::nullopt;
  }
  if (o.all_sets) {
    if (lines.size() > kMaxAllSubsets) {
      err << "pushcert: error: " << file << ": --sets all: " << lines.size()
          << " line contacts give too many subsets (at most " << kMaxAllSubsets << " contacts); use --set\n";
      return std::nullopt;
    }
    for (std::size_t mask = 1; mask < (std::size_t{1} << lines.size()); ++mask) {
      std::vector<std::size_t> set;
      for (std::size_t k = 0; k < lines.size(); ++k)
        if (mask & (std::size_t{1} << k)) set.push_back(lines[k]);
      sets.push_back(set);
    }
    std::stable_sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
    return sets;
  }
  for (std::size_t i : lines) sets.push_back({i});
  if (lines.size() > 1) sets.push_back(lines);
  return sets;
}

std::string describe(const Case& c, const SetVerdicts& v) {
  std::ostringstream s;
  s << "{";
  for (std::size_t k = 0; k < v.contacts.size(); ++k) s << (k ? ", " : "") << c.contacts[v.contacts[k]].id;
  s << "}: ";
  if (v.controllable)
    s << "controllable";
  else
    s << "not controllable (" << v.controllability.reason << ")";
  s << ", ";
  if (v.stlc) {
    s << "STLC";
  } else {
    s << "not STLC ("
      << (v.stlc_witness.kind == StlcWitness::Kind::kOneSense ? "rotates one way only"
                                                               : "the directions lie in a wedge")
      << ")";
  }
  if (!v.theorems.theorem5_contacts.empty()) s << "; Theorem 5 holds";
  if (v.theorems.theorem7) s << "; Theorem 7 holds";
  return s.str();
}

}  // namespace

int run_certify(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      out << kCertifyUsage;
      return kExitOk;
    }
  std::optional<Options> o = parse(args, err);
  if (!o) {
    err << "\n" << kCertifyUsage;
    return kExitBadInput;
  }
  std::optional<Case> c;
  try {
    c = read_case_file(o->case_file);
  } catch (const CaseError& e) {
    err << "pushcert: error: " << o->case_file << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::optional<std::vector<std::vector<std::size_t>>> sets = choose_sets(*c, *o, o->case_file, err);
  if (!sets) return kExitBadInput;
  const std::vector<ContactStable> stable = analyze_stable(*c);
  nlohmann::ordered_json doc;
  doc["case"] = c->name;
  doc["case_fingerprint"] = c->fingerprint;
  doc["theorem6"] = theorem6_json(*c);
  doc["sets"] = nlohmann::ordered_json::array();
  std::vector<SetVerdicts> verdicts;
  for (const std::vector<std::size_t>& set : *sets) {
    verdicts.push_back(certify_set(*c, stable, set));
    doc["sets"].push_back(set_verdicts_json(*c, stable, verdicts.back()));
  }
  if (o->out_dir) {
    try {
      for (const SetVerdicts& v : verdicts) {
        const fs::path cert = fs::path(*o->out_dir) / (set_label(*c, v.contacts) + ".cert.json");
        write_file_atomically(cert.string(), format_json(certificate_json(*c, stable, v)) + "\n");
        std::string message;
        const int code = run_checker(cert.string(), o->case_file, &message);
        if (code != 0) {
          err << "pushcert: error: pushcert-check rejected " << cert.string() << " (exit " << code << "): " << message;
          std::error_code ec;
          fs::remove(cert, ec);
          return kExitFailure;
        }
      }
      write_file_atomically((fs::path(*o->out_dir) / "certify.json").string(), format_json(doc) + "\n");
    } catch (const std::runtime_error& e) {
      err << "pushcert: error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  if (o->json) {
    out << format_json(doc) << "\n";
  } else {
    out << "case " << c->name << " (mu " << to_string(c->mu) << "): " << verdicts.size() << " contact set"
        << (verdicts.size() == 1 ? "" : "s") << "\n";
    for (const SetVerdicts& v : verdicts) out << "  " << describe(*c, v) << "\n";
    if (o->out_dir) out << "certificates written to " << *o->out_dir << ", each accepted by pushcert-check\n";
  }
  return kExitOk;
}

}  // namespace pushcert::cli
