#include <algorithm>
#include <cctype>
#include <iostream>
#include <optional>

#include "analysis/controllability/verdict_pipeline.h"
#include "analysis/design/fixture_design.h"
#include "app/commands.h"
#include "reports/case_reader.h"
#include "reports/design_json.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

const char* kDesignUsage =
    "usage: pushcert design CASE.json [--bits K] [--cap N] [--json]\n"
    "\n"
    "Fixture design over the case's candidate line contacts: the minimum-size contact\n"
    "sets that make the slider controllable and those that make it STLC (all of them,\n"
    "up to N = 20 per property in lexicographic order, with their count), ranked by their\n"
    "friction margin: the largest delta such that the property holds with the pushes\n"
    "Stable guarantees for every mu' in [mu - delta, mu] (Section 4.5), found by exact\n"
    "bisection to mu/2^K (default K = 12); and their COF margin: the largest distance the\n"
    "center of friction may move with the property still guaranteed (a sound lower bound).\n";

}  // namespace

int run_design(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string file;
  bool json = false;
  int bits = 12;
  std::size_t cap = 20;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      out << kDesignUsage;
      return kExitOk;
    }
    if (a == "--json") {
      json = true;
    } else if (a == "--bits" && i + 1 < args.size()) {
      const std::string v = args[++i];
      if (v.empty() || v.size() > 2 || !std::all_of(v.begin(), v.end(), ::isdigit) || std::stoi(v) < 1 || std::stoi(v) > 64) {
        err << "pushcert design: --bits takes an integer from 1 to 64\n";
        return kExitBadInput;
      }
      bits = std::stoi(v);
    } else if (a == "--cap" && i + 1 < args.size()) {
      const std::string v = args[++i];
      if (v.empty() || v.size() > 6 || !std::all_of(v.begin(), v.end(), ::isdigit) || std::stoul(v) < 1) {
        err << "pushcert design: --cap takes an integer from 1 to 999999\n";
        return kExitBadInput;
      }
      cap = std::stoul(v);
    } else if (!a.empty() && a[0] != '-' && file.empty()) {
      file = a;
    } else {
      err << "pushcert design: unexpected argument '" << a << "'\n\n" << kDesignUsage;
      return kExitBadInput;
    }
  }
  if (file.empty()) {
    err << "pushcert design: no case file given\n\n" << kDesignUsage;
    return kExitBadInput;
  }
  std::optional<Case> c;
  try {
    c = read_case_file(file);
  } catch (const CaseError& e) {
    err << "pushcert: error: " << file << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  FixtureDesign design;
  try {
    design = design_fixtures(*c, cap, bits);
  } catch (const std::invalid_argument& e) {
    err << "pushcert: error: " << file << ": contacts: " << e.what() << "\n";
    return kExitBadInput;
  }
  const MinimalSets& minimal = design.minimal;
  const std::vector<RankedSet>& ctrl = design.controllable;
  const std::vector<RankedSet>& stlc = design.stlc;
  if (json) {
    out << format_json(design_json(*c, design, bits)) << "\n";
    return kExitOk;
  }
  const std::size_t lines = line_contact_indices(*c).size();
  auto show = [&](const char* title, const char* property, const std::vector<RankedSet>& r, std::size_t size,
                  std::size_t count) {
    if (r.empty()) {
      out << title << ": none (all " << lines << " line contacts together are not " << property
          << ", so no subset is)\n";
      return;
    }
    out << title << ": " << count << " of " << size << " contact" << (size == 1 ? "" : "s");
    if (count > r.size()) out << ", the first " << r.size() << " shown";
    out << "\n";
    for (const RankedSet& x : r) {
      std::string ids;
      for (std::size_t i : x.set) ids += (ids.empty() ? "" : ", ") + c->contacts[i].id;
      out << "  {" << ids << "}  holds for mu' in [" << to_string(c->mu - x.margin.delta) << ", " << to_string(c->mu)
          << "] (friction margin " << to_string(x.margin.delta) << " ~ " << to_double(x.margin.delta)
          << "), COF margin " << to_string(x.cof.radius) << " ~ " << to_double(x.cof.radius) << "\n";
    }
  };
  out << "case " << c->name << " (mu " << to_string(c->mu) << "), margins to mu/2^" << bits << "\n";
  show("minimal controllable sets", "controllable", ctrl, minimal.controllable_size, minimal.controllable_count);
  show("minimal STLC sets", "STLC", stlc, minimal.stlc_size, minimal.stlc_count);
  out << "COF margin: the property holds for every COF within that distance of the nominal one (a sound lower\n"
         "bound: Stable's guaranteed directions over the square of that half-width, bounded polyhedrally)\n";
  return kExitOk;
}

}  // namespace pushcert::cli
