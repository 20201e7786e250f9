// pushcert probe: the support-distribution adversary for one (contact, direction).
#include <iostream>
#include <optional>
#include <sstream>

#include "analysis/adversary/probe.h"
#include "analysis/stable_analysis.h"
#include "app/adversary_cli.h"
#include "app/commands.h"
#include "reports/case_reader.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

const char* kProbeUsage =
    "usage: pushcert probe CASE.json --contact ID\n"
    "         (--direction vx,vy,w | --cor x,y --sense ccw|cw | --translation dx,dy)\n"
    "         [--json] [--samples N] [--evaluations N] [--seed N]\n"
    "\n"
    "Searches the support friction distributions (support inside the support region,\n"
    "center of friction fixed) for one that makes sticking impossible for this pushing\n"
    "direction (docs/adversary.md). Verdict 'refuted' comes with an exactly verified\n"
    "witness; 'not_refuted' means the search found none (it is not a proof).\n"
    "Numbers are exact rationals in the slider frame: '-3', '1/2', '0.25'.\n"
    "  --direction vx,vy,w     a twist (vx, vy, w)\n"
    "  --cor x,y --sense S     rotation about the center (x, y), S = ccw or cw\n"
    "  --translation dx,dy     a translation\n"
    "  --samples N             support sample size of the discrete LP (default 4000)\n"
    "  --evaluations N         NLopt global search budget (default 20000; 0: none)\n"
    "  --seed N                seed of the global search (default 1)\n"
    "  --json                  print JSON (docs/cli.md)\n";

struct Options {
  std::string case_file;
  std::string contact;
  DirectionFlags direction;
  bool json = false;
  ProbeOptions probe;
};

std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  std::optional<std::string> contact;
  ArgCursor a(args, "probe", err);
  while (a.next()) {
    if (a.flag() == "--json" && !a.has_inline_value()) {
      o.json = true;
    } else if (a.flag() == "--contact") {
      if (!(contact = a.value())) return std::nullopt;
    } else if (const int d = o.direction.read(a); d != 0) {
      if (d < 0) return std::nullopt;
    } else if (a.flag() == "--samples") {
      const auto n = a.count(3, 10000000);
      if (!n) return std::nullopt;
      o.probe.samples = static_cast<std::size_t>(*n);
    } else if (a.flag() == "--evaluations") {
      const auto n = a.count(0, 100000000);
      if (!n) return std::nullopt;
      o.probe.global_evaluations = static_cast<int>(*n);
    } else if (a.flag() == "--seed") {
      const auto n = a.count(0, 4294967295L);
      if (!n) return std::nullopt;
      o.probe.seed = static_cast<unsigned>(*n);
    } else if (!a.case_file(o.case_file)) {
      return std::nullopt;
    }
  }
  if (!a.required(!o.case_file.empty(), "a case file")) return std::nullopt;
  if (!a.required(contact.has_value(), "--contact ID")) return std::nullopt;
  o.contact = *contact;
  if (!o.direction.check("probe", err)) return std::nullopt;
  return o;
}

}  // namespace

int run_probe(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (wants_help(args)) {
    out << kProbeUsage;
    return kExitOk;
  }
  std::optional<Options> o = parse(args, err);
  if (!o) {
    err << "\n" << kProbeUsage;
    return kExitBadInput;
  }
  const std::optional<Vec3> v = o->direction.resolve("probe", err);
  if (!v) return kExitBadInput;
  const std::optional<LineContactCase> loaded = load_line_contact(o->case_file, o->contact, "probe", err);
  if (!loaded) return kExitBadInput;
  const Case& c = loaded->c;
  const StableRegion& region = loaded->region();
  const ProbeResult r = probe(c.slider, region.composite, *v, o->probe);
  const bool in_stable = region.cone.contains(*v);

  const nlohmann::ordered_json doc = refutation_document(c, o->contact, *v, r, in_stable, region.composite);
  // Every refutation is re-checked by the independent checker before it is shown.
  std::string checked;
  if (r.refuted) {
    const std::optional<std::string> failure = check_refutation(doc, o->case_file, &checked);
    if (failure) {
      err << "pushcert probe: internal error: the checker does not establish the refutation: " << *failure << "\n";
      return kExitFailure;
    }
  }
  if (o->json) {
    out << format_json(doc) << "\n";
    return kExitOk;
  }
  std::ostringstream s;
  s << c.name << ", contact " << o->contact << ", direction (" << to_string(v->x) << ", " << to_string(v->y) << ", "
    << to_string(v->z) << ")" << (in_stable ? " [in Stable's region]" : " [outside Stable's region]") << "\n";
  s << "verdict: " << (r.refuted ? "refuted" : "not_refuted") << "\n";
  s << "slack: " << r.slack << " (discrete bound over " << r.sample_size << " support samples: " << r.discrete_bound
    << ")\n";
  s << (r.refuted ? "witness (exactly verified, COF at the origin):\n" : "best distribution found:\n");
  for (const PointMass& pm : r.witness)
    s << "  weight " << to_string(pm.weight) << " at (" << to_string(pm.at.x) << ", " << to_string(pm.at.y) << ")\n";
  if (!r.refuted) s << "not_refuted is the outcome of a search, not a proof (docs/adversary.md)\n";
  if (r.refuted) s << checked << "\n";
  out << s.str();
  return kExitOk;
}

}  // namespace pushcert::cli
