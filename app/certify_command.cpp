#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <unistd.h>

#include "analysis/adversary/certified_region.h"
#include "analysis/controllability/controllability.h"
#include "analysis/controllability/point_contact.h"
#include "analysis/design/minimal_sets.h"
#include "analysis/stable_analysis.h"
#include "app/checker_process.h"
#include "app/commands.h"
#include "app/dxf_output.h"
#include "app/progress_bar.h"
#include "reports/case_reader.h"
#include "reports/certificate_json.h"
#include "reports/certify_document.h"
#include "reports/output_files.h"
#include "reports/region_json.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

namespace fs = std::filesystem;

const char* kCertifyUsage =
    "usage: pushcert certify CASE.json [--set a,b | --sets all] [--json] [-o DIR]\n"
    "         [--directions stable|certified [--grid N] [--samples N]]\n"
    "\n"
    "Decides controllability (Props. 1-2) and small-time local controllability\n"
    "(Prop. 4) of the slider by the stable pushes of contact sets, with exact\n"
    "certificates (docs/certificates.md). Default sets: each line contact alone and\n"
    "all line contacts together.\n"
    "  --set a,b    only the set of these contact ids\n"
    "  --sets all   every nonempty subset of the line contacts (at most 12 contacts)\n"
    "  --json       print the verdicts and certificates as JSON\n"
    "  -o DIR       write DIR/<set>.cert.json and DIR/certify.json, each certificate\n"
    "               re-checked by pushcert-check before it is reported\n"
    "  --directions stable     each contact's directions are Stable's cone (the paper's; default)\n"
    "  --directions certified  each contact's certified region (pushcert enlarge: Stable's cone\n"
    "               and the directions proved stable beyond it, docs/adversary.md); the\n"
    "               certificates carry the regions' certificates\n"
    "  --grid N, --samples N   the regions by the map with this grid and support sample\n"
    "               (default 200, 10000) instead of the boundary method\n"
    "  --dxf OUT.dxf  write the case and its results as a DXF drawing (docs/export.md): the outline,\n"
    "               each line contact on the layer of its verdict alone, the first minimal STLC set,\n"
    "               Stable's (and with --directions certified the certified) rotation-center regions\n";

struct Options {
  std::string case_file;
  std::optional<std::string> set;
  bool all_sets = false;
  bool json = false;
  std::optional<std::string> out_dir;
  std::optional<std::string> dxf;
  bool certified = false;
  int grid = 200;
  std::size_t samples = 10000;
  bool map_settings = false;  // --grid or --samples: the regions by the map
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
    } else if (a == "--dxf") {
      if (!(o.dxf = value())) return std::nullopt;
      if (const std::string why = dxf_path_problem(*o.dxf); !why.empty()) {
        err << "pushcert certify: --dxf: " << why << "\n";
        return std::nullopt;
      }
    } else if (a == "--directions") {
      const std::optional<std::string> v = value();
      if (!v) return std::nullopt;
      if (*v != "stable" && *v != "certified") {
        err << "pushcert certify: --directions takes 'stable' or 'certified'\n";
        return std::nullopt;
      }
      o.certified = *v == "certified";
    } else if (a == "--grid" || a == "--samples") {
      const std::optional<std::string> v = value();
      if (!v) return std::nullopt;
      const long lo = a == "--grid" ? 1 : 3, hi = a == "--grid" ? 2000 : 1000000;
      char* end = nullptr;
      const long n = std::strtol(v->c_str(), &end, 10);
      if (v->empty() || *end != '\0' || n < lo || n > hi) {
        err << "pushcert certify: " << a << " takes an integer from " << lo << " to " << hi << " (got '" << *v
            << "')\n";
        return std::nullopt;
      }
      if (a == "--grid")
        o.grid = static_cast<int>(n);
      else
        o.samples = static_cast<std::size_t>(n);
      o.map_settings = true;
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

// The sets to certify, or nullopt after printing why (bad input); notes go to `err`.
std::optional<CertifySets> choose_sets(const Case& c, const Options& o, const std::string& file, std::ostream& err) {
  CertifySetsRequest request;
  request.all = o.all_sets;
  if (o.set) {
    request.ids.emplace();
    std::stringstream ids(*o.set);
    std::string id;
    while (std::getline(ids, id, ',')) request.ids->push_back(id);
  }
  std::vector<std::string> notes;
  auto print_notes = [&] {
    for (const std::string& note : notes) err << "pushcert: note: " << file << ": " << note << "\n";
  };
  try {
    CertifySets sets = choose_certify_sets(c, request, &notes);
    print_notes();
    return sets;
  } catch (const CaseError& e) {
    print_notes();
    err << "pushcert: error: " << file << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

std::string describe(const Case& c, const PointSetVerdicts& v) {
  std::ostringstream s;
  s << "{";
  for (std::size_t k = 0; k < v.contacts.size(); ++k) s << (k ? ", " : "") << c.contacts[v.contacts[k]].id;
  s << "} (point pushing): " << (v.controllable ? "controllable" : "not controllable") << ", ";
  if (!v.stlc)
    s << "STLC undetermined (depends on the support distribution)";
  else if (*v.stlc)
    s << "STLC";
  else
    s << "not STLC ("
      << (v.stlc_kind == PointSetVerdicts::StlcKind::kPureOnly  ? "every force passes through the COF"
          : v.stlc_kind == PointSetVerdicts::StlcKind::kOneLine ? "every force lies on one line of action"
                                                                 : "rotates one way only")
      << ")";
  return s.str();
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

// With --directions certified: the document says so, each line-set entry's certificate
// is the one over the certified regions, and each region's numbers are listed.
void certified_document(const Case& c, const std::vector<ContactStable>& stable, const std::vector<SetVerdicts>& verdicts,
                        const std::vector<const CertifiedRegion*>& regions, nlohmann::ordered_json* doc) {
  (*doc)["directions"] = "certified";
  nlohmann::ordered_json per = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < regions.size(); ++i)
    if (regions[i]) {
      nlohmann::ordered_json e = enlarge_json(c, c.contacts[i].id, *regions[i]);
      per[c.contacts[i].id] = {{"extreme_directions", e["directions"]},
                               {"counts", e["counts"]},
                               {"share_certified", e["share_certified"]},
                               {"grid", e["grid"]},
                               {"samples", e["samples"]}};
    }
  (*doc)["regions"] = per;
  std::size_t k = 0;
  for (auto& entry : (*doc)["sets"])
    if (entry.contains("certificate") && !entry.contains("kind") && k < verdicts.size())
      entry["certificate"] = certified_set_certificate(c, stable, verdicts[k++], regions);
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
  const std::optional<CertifySets> sets = choose_sets(*c, *o, o->case_file, err);
  if (!sets) return kExitBadInput;
  const std::vector<ContactStable> paper = analyze_stable(*c);
  // With --directions certified, each line contact of a set gets its certified region
  // (as pushcert enlarge computes it) and the sets are decided over those cones.
  std::vector<std::optional<CertifiedRegion>> region_of;
  if (o->certified) {
    EnlargeOptions eo;
    eo.map.grid = o->grid;
    eo.map.samples = o->samples;
    if (o->map_settings) eo.method = RegionMethod::kReferenceMap;
    std::vector<std::size_t> used;
    for (const std::vector<std::size_t>& set : sets->line) used.insert(used.end(), set.begin(), set.end());
    RegionProgress progress;
    if (isatty(STDERR_FILENO) != 0)
      progress = [&err, &c](std::size_t k, const char* phase, std::size_t done, std::size_t total) {
        draw_progress_bar(err, c->contacts[k].id + " " + phase, done, total, "");
      };
    try {
      region_of = certified_regions(c->slider, paper, used, eo, progress);
    } catch (const std::runtime_error& e) {
      err << "pushcert: error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  const std::vector<const CertifiedRegion*> regions =
      o->certified ? region_pointers(region_of) : std::vector<const CertifiedRegion*>(c->contacts.size(), nullptr);
  const std::vector<ContactStable> stable = o->certified ? with_certified_cones(paper, regions) : paper;
  std::vector<SetVerdicts> verdicts;
  for (const std::vector<std::size_t>& set : sets->line) verdicts.push_back(certify_set(*c, stable, set));
  std::vector<PointSetVerdicts> point_verdicts;
  for (const std::vector<std::size_t>& set : sets->point) point_verdicts.push_back(certify_point_set(*c, set));
  // The JSON document (printed with --json, written as certify.json with -o), built only
  // when one of them asks for it.
  nlohmann::ordered_json doc;
  if (o->json || o->out_dir) {
    doc = certify_document(*c, stable, verdicts, point_verdicts);
    if (o->certified) certified_document(*c, stable, verdicts, regions, &doc);
  }
  if (o->out_dir) {
    // Every certificate, with its file name, each checked by one long-lived checker
    // (the certificates of one case share its reading) before the next is written.
    std::vector<std::pair<std::string, nlohmann::ordered_json>> certificates;
    for (const SetVerdicts& v : verdicts)
      certificates.push_back({set_label(*c, v.contacts) + ".cert.json",
                              o->certified ? certified_set_certificate(*c, stable, v, regions)
                                           : certificate_json(*c, stable, v)});
    for (const PointSetVerdicts& v : point_verdicts)
      certificates.push_back({set_label(*c, v.contacts) + ".cert.json", point_certificate_json(*c, v)});
    try {
      CheckerSession checker(default_checker_path(), kDefaultCheckTimeoutSeconds);
      for (const auto& [name, json] : certificates) {
        const fs::path cert = fs::path(*o->out_dir) / name;
        write_file_atomically(cert.string(), format_json(json) + "\n");
        std::string message;
        const int code = checker.check(cert.string(), o->case_file, &message);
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
  if (o->dxf) {
    // The drawing: every line contact by its verdict alone, the first minimal STLC set
    // (over the same directions), Stable's regions and the certified ones.
    DxfExportContent content = dxf_content(*c, stable);
    content.stable = paper;
    if (o->certified) content.certified = stable;
    const MinimalSets minimal = minimal_sets(*c, stable, 1);
    if (!minimal.stlc.empty()) {
      content.minimal_stlc_set = minimal.stlc.front();
      content.minimal_stlc_caption = "first minimal STLC set";
    }
    DxfExport written;
    if (const int code = write_dxf(*c, content, *o->dxf, "certify", err, &written); code != kExitOk) return code;
    if (o->json)
      doc["dxf"] = {{"file", *o->dxf},
                    {"coordinates", written.coordinates},
                    {"rounded", written.rounded},
                    {"regions", written.regions}};
  }
  if (o->json) {
    out << format_json(doc) << "\n";
  } else {
    const std::size_t n = verdicts.size() + point_verdicts.size();
    out << "case " << c->name << " (mu " << to_string(c->mu) << "): " << n << " contact set" << (n == 1 ? "" : "s")
        << (o->certified ? ", over certified regions" : "") << "\n";
    for (std::size_t i = 0; i < regions.size(); ++i)
      if (regions[i])
        out << "  region of " << c->contacts[i].id << ": " << regions[i]->extreme.size() << " extreme directions"
            << " (Stable's cone has " << paper[i].region->cone.rays().size() << "), certified / not refuted "
            << regions[i]->share_certified() << "\n";
    for (const SetVerdicts& v : verdicts) out << "  " << describe(*c, v) << "\n";
    for (const PointSetVerdicts& v : point_verdicts) out << "  " << describe(*c, v) << "\n";
    if (o->out_dir) out << "certificates written to " << *o->out_dir << ", each accepted by pushcert-check\n";
    if (o->dxf) out << "drawing written to " << *o->dxf << " (docs/export.md)\n";
  }
  return kExitOk;
}

}  // namespace pushcert::cli
