// pushcert audit: search a claimed region of pushing directions for counterexamples.
#include <iostream>
#include <optional>
#include <sstream>

#include "analysis/adversary/audit.h"
#include "analysis/stable_analysis.h"
#include "app/adversary_cli.h"
#include "app/commands.h"
#include "reports/case_reader.h"
#include "reports/claim_reader.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

const char* kAuditUsage =
    "usage: pushcert audit CASE.json --contact ID --claim CLAIM.json [--json]\n"
    "         [--samples N] [--boundary N] [--interior N] [--seed N]\n"
    "\n"
    "Searches a claimed set of pushing directions (half-spaces, or rotation-center polygons\n"
    "per sense plus translations; docs/cli.md) for directions that some support distribution\n"
    "refutes (docs/adversary.md): its extreme rays or vertices, its boundary, its interior.\n"
    "Refuted directions come with exactly verified witnesses. No refutation is not a proof.\n"
    "  --samples N    support sample size of the LP (default 4000)\n"
    "  --boundary N   directions per boundary face (default 8)\n"
    "  --interior N   random interior directions (default 32)\n"
    "  --seed N       seed (default 1)\n"
    "  --json         print JSON\n";

struct Options {
  std::string case_file, contact, claim;
  bool json = false;
  AuditOptions audit;
};

std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  std::optional<std::string> contact, claim;
  ArgCursor a(args, "audit", err);
  while (a.next()) {
    if (a.flag() == "--json" && !a.has_inline_value()) {
      o.json = true;
    } else if (a.flag() == "--contact") {
      if (!(contact = a.value())) return std::nullopt;
    } else if (a.flag() == "--claim") {
      if (!(claim = a.value())) return std::nullopt;
    } else if (a.flag() == "--samples") {
      const auto n = a.count(3, 1000000);
      if (!n) return std::nullopt;
      o.audit.samples = static_cast<std::size_t>(*n);
    } else if (a.flag() == "--boundary") {
      const auto n = a.count(0, 10000);
      if (!n) return std::nullopt;
      o.audit.boundary_per_face = static_cast<int>(*n);
    } else if (a.flag() == "--interior") {
      const auto n = a.count(0, 1000000);
      if (!n) return std::nullopt;
      o.audit.interior = static_cast<int>(*n);
    } else if (a.flag() == "--seed") {
      const auto n = a.count(0, 4294967295L);
      if (!n) return std::nullopt;
      o.audit.seed = static_cast<unsigned>(*n);
    } else if (!a.case_file(o.case_file)) {
      return std::nullopt;
    }
  }
  if (!a.required(!o.case_file.empty(), "a case file")) return std::nullopt;
  if (!a.required(contact.has_value(), "--contact ID")) return std::nullopt;
  if (!a.required(claim.has_value(), "--claim CLAIM.json")) return std::nullopt;
  o.contact = *contact;
  o.claim = *claim;
  return o;
}

}  // namespace

int run_audit(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (wants_help(args)) {
    out << kAuditUsage;
    return kExitOk;
  }
  std::optional<Options> o = parse(args, err);
  if (!o) {
    err << "\n" << kAuditUsage;
    return kExitBadInput;
  }
  const std::optional<LineContactCase> loaded = load_line_contact(o->case_file, o->contact, "audit", err);
  if (!loaded) return kExitBadInput;
  std::optional<ClaimedRegion> claim;
  try {
    claim = read_claim_file(o->claim);
  } catch (const CaseError& e) {
    err << "pushcert: error: " << o->claim << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  const Case& c = loaded->c;
  const StableRegion& region = loaded->region();
  AuditResult r;
  try {
    r = audit_claim(c.slider, region.composite, *claim, o->audit);
  } catch (const std::invalid_argument& e) {
    err << "pushcert: error: " << o->claim << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  // Each finding is a refutation certificate, re-checked by pushcert-check before it
  // is reported (docs/certificates.md, "Refutations").
  nlohmann::ordered_json findings = nlohmann::ordered_json::array();
  for (const AuditFinding& f : r.refuted) {
    const Vec3 direction = primitive(f.v);
    const nlohmann::ordered_json cert =
        refutation_document(c, o->contact, direction, f.result, region.cone.contains(f.v), region.composite);
    std::string verdict;
    if (const std::optional<std::string> failure = check_refutation(cert, o->case_file, &verdict)) {
      err << "pushcert audit: internal error: the checker does not establish the refutation of " << f.where << " ("
          << to_string(direction.x) << ", " << to_string(direction.y) << ", " << to_string(direction.z)
          << "): " << *failure << "\n";
      return kExitFailure;
    }
    nlohmann::ordered_json item;
    item["direction"] = cert["direction"];
    item["where"] = f.where;
    item["in_stable"] = cert["in_stable"];
    item["slack"] = f.result.slack;
    item["witness"] = cert["witness"];
    item["violated_facet"] = cert["violated_facet"];
    findings.push_back(item);
  }
  nlohmann::ordered_json doc;
  doc["refuted"] = r.refuted.size();
  doc["searched"] = r.searched;
  doc["vertices_and_rays"] = r.extreme;
  doc["boundary"] = r.boundary;
  doc["interior"] = r.interior;
  if (r.refuted.size() < r.searched) doc["smallest_slack_not_refuted"] = r.smallest_slack;
  doc["contact"] = o->contact;
  doc["findings"] = findings;
  doc["checked_by_pushcert_check"] = findings.size();
  if (o->json) {
    out << format_json(doc) << "\n";
    return kExitOk;
  }
  std::ostringstream s;
  s << c.name << ", contact " << o->contact << ", claim " << o->claim << "\n";
  s << "searched " << r.searched << " directions (" << r.extreme << " vertices or extreme rays, " << r.boundary
    << " on the boundary, " << r.interior << " interior): " << r.refuted.size() << " refuted\n";
  for (const AuditFinding& f : r.refuted) {
    const Vec3 p = primitive(f.v);
    s << "  refuted " << f.where << " (" << to_string(p.x) << ", " << to_string(p.y) << ", " << to_string(p.z)
      << "), slack " << f.result.slack << ", witness:";
    for (const PointMass& pm : f.result.witness)
      s << " " << to_string(pm.weight) << "@(" << to_string(pm.at.x) << ", " << to_string(pm.at.y) << ")";
    s << "\n";
  }
  if (r.refuted.empty()) s << "no refutation found; this is the outcome of a search, not a proof\n";
  else s << "each refutation was re-checked by pushcert-check\n";
  out << s.str();
  return kExitOk;
}

}  // namespace pushcert::cli
