#include <algorithm>
#include <cctype>
#include <iostream>
#include <optional>

#include <map>
#include <string>

#include "analysis/adversary/certified_region.h"
#include "analysis/controllability/verdict_pipeline.h"
#include "analysis/design/certified_design.h"
#include "analysis/design/fixture_design.h"
#include "app/commands.h"
#include "app/dxf_output.h"
#include "reports/case_reader.h"
#include "reports/design_json.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

const char* kDesignUsage =
    "usage: pushcert design CASE.json [--bits K] [--cap N] [--json] [--dxf OUT.dxf]\n"
    "         [--directions stable|certified [--grid N] [--samples N]]\n"
    "\n"
    "Fixture design over the case's candidate line contacts: the minimum-size contact\n"
    "sets that make the slider controllable and those that make it STLC (all of them,\n"
    "up to N = 20 per property in lexicographic order, with their count), ranked by their\n"
    "friction margin: the largest delta such that the property holds with the pushes\n"
    "Stable guarantees for every mu' in [mu - delta, mu] (Section 4.5), found by exact\n"
    "bisection to mu/2^K (default K = 12); and their COF margin: the largest distance the\n"
    "center of friction may move with the property still guaranteed (a sound lower bound).\n"
    "--directions certified designs over each contact's certified region (pushcert enlarge:\n"
    "Stable's cone and at most 12 directions proved stable beyond it, docs/adversary.md), by\n"
    "the boundary method, or by the map when --grid N (centers per side) or --samples N\n"
    "(support samples) is given: the friction margin is bisected over the regions certified\n"
    "for mu - delta (each facet of F(mu - delta) holds for every mu' above it), with Stable's\n"
    "robust directions; the COF margin over Stable's COF-robust directions and the nominal\n"
    "region's certified directions whose certificates hold for every COF within that\n"
    "distance (alpha_k >= eps |beta_k|, docs/certificates.md).\n"
    "--dxf OUT.dxf writes the case and the design as a DXF drawing (docs/export.md): the outline,\n"
    "each line contact on the layer of its verdict alone, the first minimal STLC set and the\n"
    "best-ranked STLC set on layers of their own, and every contact's rotation-center regions.\n";

}  // namespace

int run_design(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string file;
  bool json = false;
  int bits = 12;
  std::size_t cap = 20;
  bool certified = false;
  int grid = 100;
  std::size_t samples = 4000;
  bool map_settings = false;  // --grid or --samples: the regions by the map
  std::optional<std::string> dxf;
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
    } else if (a == "--directions" && i + 1 < args.size()) {
      const std::string v = args[++i];
      if (v != "stable" && v != "certified") {
        err << "pushcert design: --directions takes 'stable' or 'certified'\n";
        return kExitBadInput;
      }
      certified = v == "certified";
    } else if ((a == "--grid" || a == "--samples") && i + 1 < args.size()) {
      const std::string v = args[++i];
      const unsigned long lo = a == "--grid" ? 1 : 3, hi = a == "--grid" ? 2000 : 1000000;
      if (v.empty() || v.size() > 7 || !std::all_of(v.begin(), v.end(), ::isdigit) || std::stoul(v) < lo ||
          std::stoul(v) > hi) {
        err << "pushcert design: " << a << " takes an integer from " << lo << " to " << hi << "\n";
        return kExitBadInput;
      }
      if (a == "--grid")
        grid = static_cast<int>(std::stoul(v));
      else
        samples = std::stoul(v);
      map_settings = true;
    } else if (a == "--dxf" && i + 1 < args.size()) {
      dxf = args[++i];
      if (const std::string why = dxf_path_problem(*dxf); !why.empty()) {
        err << "pushcert design: --dxf: " << why << "\n";
        return kExitBadInput;
      }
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
  std::vector<ContactStable> directions;  // what the design decided over: Stable's, or certified
  try {
    if (certified) {
      EnlargeOptions eo;
      eo.map.grid = grid;
      eo.map.samples = samples;
      if (map_settings) eo.method = RegionMethod::kReferenceMap;
      CertifiedDesign cd(*c, eo);
      design = design_fixtures(*c, cap, bits, cd.directions());
      directions = cd.directions().nominal;
    } else {
      design = design_fixtures(*c, cap, bits);
    }
  } catch (const std::invalid_argument& e) {
    err << "pushcert: error: " << file << ": contacts: " << e.what() << "\n";
    return kExitBadInput;
  }
  const MinimalSets& minimal = design.minimal;
  const std::vector<RankedSet>& ctrl = design.controllable;
  const std::vector<RankedSet>& stlc = design.stlc;
  if (dxf) {
    // The drawing: the first minimal STLC set and the best-ranked one (the first of the
    // ranking by friction margin, then COF margin), often different sets.
    const std::vector<ContactStable> paper = analyze_stable(*c);
    DxfExportContent content = dxf_content(*c, certified ? directions : paper);
    content.stable = paper;
    if (certified) content.certified = directions;
    if (!minimal.stlc.empty()) {
      content.minimal_stlc_set = minimal.stlc.front();
      content.minimal_stlc_caption = "first minimal STLC set";
    }
    if (!stlc.empty()) {
      content.best_set = stlc.front().set;
      content.best_set_caption = "best-ranked minimal STLC set (friction margin " + to_string(stlc.front().margin.delta) + ")";
    }
    DxfExport written;
    if (const int code = write_dxf(*c, content, *dxf, "design", err, &written); code != kExitOk) return code;
  }
  if (json) {
    nlohmann::ordered_json doc = design_json(*c, design, bits);
    if (certified) doc["directions"] = "certified";
    out << format_json(doc) << "\n";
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
          << ")";
      if (x.has_cof)
        out << ", COF margin " << to_string(x.cof.radius) << " ~ " << to_double(x.cof.radius);
      else
        out << ", COF margin not computed";
      out << "\n";
    }
  };
  out << "case " << c->name << " (mu " << to_string(c->mu) << "), margins to mu/2^" << bits
      << (certified ? ", over certified regions" : "") << "\n";
  show("minimal controllable sets", "controllable", ctrl, minimal.controllable_size, minimal.controllable_count);
  show("minimal STLC sets", "STLC", stlc, minimal.stlc_size, minimal.stlc_count);
  if (certified) {
    out << "directions: each contact's certified region (Stable's cone and the certified directions beyond it);\n"
           "the friction margin over the regions certified for mu - delta\n";
    return kExitOk;
  }
  out << "COF margin: the property holds for every COF within that distance of the nominal one (a sound lower\n"
         "bound: Stable's guaranteed directions over the square of that half-width, bounded polyhedrally)\n";
  return kExitOk;
}

}  // namespace pushcert::cli
