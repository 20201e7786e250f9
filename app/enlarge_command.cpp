// pushcert enlarge: the certified region of one line contact, beyond Stable.
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <unistd.h>

#include "analysis/adversary/certified_region.h"
#include "app/adversary_cli.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "reports/markup.h"
#include "reports/stable_json.h"
#include "reports/output_files.h"
#include "reports/region_json.h"
#include "reports/region_svg.h"

namespace pushcert::cli {

namespace {

const char* kEnlargeUsage =
    "usage: pushcert enlarge CASE.json --contact ID [--json] [-o DIR] [--max-directions N]\n"
    "         [--method boundary|map] [--reference-map] [--rays N] [--bisections N] [--seeds N]\n"
    "         [--grid N] [--samples N] [--translations N] [--window xmin,ymin,side] [--threads N]\n"
    "\n"
    "The certified region of a line contact: the pushing directions proved stable for\n"
    "every support distribution with the case's COF, Stable's included (docs/adversary.md,\n"
    "\"Certified directions\"). A rotation is certified by an envelope certificate with its\n"
    "center outside Theorem 4's strip. The region is the conic hull of Stable's cone and\n"
    "certified directions (Prop. 3); at most --max-directions extreme directions are kept\n"
    "(default 12, Stable's rays included; 0 keeps all), each with its certificate, and all\n"
    "are re-checked by pushcert-check before anything is shown.\n"
    "Methods: boundary (default) bisects rays of rotation centers out from Stable's region\n"
    "on the certified set's boundary, after a coarse scan of seeds; map classifies a full\n"
    "grid of centers with the adversary and certifies every one it does not refute (the\n"
    "reference, 10 to 30 times slower). --grid, --samples or --translations alone choose\n"
    "the map. --reference-map computes the boundary region and the map's, and reports how\n"
    "much of the map's not-refuted set each region's cone covers.\n"
    "Prints a summary; --json prints the region's extreme directions and counts (docs/cli.md).\n"
    "-o DIR writes DIR/region.json (the certificate), DIR/enlarge.json (the summary with\n"
    "the tested centers or the map's class rows) and DIR/enlarge.svg (the figure).\n"
    "  --max-directions N extreme directions kept (default 12; 0: all)\n"
    "  --rays N           boundary: rays per sense (default 32)\n"
    "  --bisections N     boundary: halvings per ray (default 8)\n"
    "  --seeds N          boundary: an N x N scan of seeds per sense (default 8)\n"
    "  --grid N           map: centers per side (default 200)\n"
    "  --samples N        map: support samples of the map's LP (default 10000)\n"
    "  --translations N   map: translation directions (default 360)\n"
    "  --window x,y,s     the square [x, x+s] x [y, y+s] (default: 3 times the slider)\n"
    "  --threads N        worker threads (default 2)\n";

struct Options {
  std::string case_file, contact;
  std::optional<std::string> out_dir;
  bool json = false;
  bool reference = false;  // --reference-map
  EnlargeOptions enlarge;
};

std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  o.enlarge.map.samples = 10000;
  std::optional<std::string> contact;
  std::optional<RegionMethod> method;
  bool map_settings = false;
  ArgCursor a(args, "enlarge", err);
  while (a.next()) {
    if (a.flag() == "--method") {
      const std::optional<std::string> m = a.value();
      if (!m) return std::nullopt;
      if (*m == "boundary") {
        method = RegionMethod::kBoundary;
      } else if (*m == "map") {
        method = RegionMethod::kReferenceMap;
      } else {
        err << "pushcert enlarge: --method: expected boundary or map, got '" << *m << "'\n";
        return std::nullopt;
      }
    } else if (a.flag() == "--reference-map" && !a.has_inline_value()) {
      o.reference = true;
    } else if (a.flag() == "--max-directions") {
      const auto n = a.count(0, 100000);
      if (!n) return std::nullopt;
      o.enlarge.max_directions = static_cast<std::size_t>(*n);
    } else if (a.flag() == "--rays" || a.flag() == "--bisections" || a.flag() == "--seeds") {
      const bool bis = a.flag() == "--bisections";
      const auto n = a.count(bis ? 0 : 0, bis ? 30 : 4096);
      if (!n) return std::nullopt;
      (a.flag() == "--rays" ? o.enlarge.boundary.rays
                            : bis ? o.enlarge.boundary.bisections : o.enlarge.boundary.seed_grid) = static_cast<int>(*n);
    } else if (a.flag() == "--contact") {
      if (!(contact = a.value())) return std::nullopt;
    } else if (a.flag() == "-o" || a.flag() == "--output") {
      if (!(o.out_dir = a.value())) return std::nullopt;
    } else if (a.flag() == "--json" && !a.has_inline_value()) {
      o.json = true;
    } else if (const int m = map_flag(a, "enlarge", o.enlarge.map, err); m != 0) {
      if (m < 0) return std::nullopt;
      map_settings = map_settings || a.flag() == "--grid" || a.flag() == "--samples" || a.flag() == "--translations";
    } else if (!a.case_file(o.case_file)) {
      return std::nullopt;
    }
  }
  if (!a.required(!o.case_file.empty(), "a case file")) return std::nullopt;
  if (!a.required(contact.has_value(), "--contact ID")) return std::nullopt;
  o.contact = *contact;
  if (o.reference && method == RegionMethod::kReferenceMap) {
    err << "pushcert enlarge: --reference-map compares the boundary method with the map: it does not go with "
           "--method map\n";
    return std::nullopt;
  }
  o.enlarge.method = method ? *method
                     : map_settings && !o.reference ? RegionMethod::kReferenceMap
                                                    : RegionMethod::kBoundary;
  return o;
}

}  // namespace

int run_enlarge(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (wants_help(args)) {
    out << kEnlargeUsage;
    return kExitOk;
  }
  std::optional<Options> o = parse(args, err);
  if (!o) {
    err << "\n" << kEnlargeUsage;
    return kExitBadInput;
  }
  const std::optional<LineContactCase> loaded = load_line_contact(o->case_file, o->contact, "enlarge", err);
  if (!loaded) return kExitBadInput;
  const Case& c = loaded->c;
  const StableRegion& region = loaded->region();
  if (region.composite.cone.empty()) {
    err << "pushcert enlarge: error: contact '" << o->contact
        << "' has no composite friction cone (it can apply no force)\n";
    return kExitBadInput;
  }
  if (isatty(STDERR_FILENO) != 0)  // progress on a terminal only, one line redrawn
    o->enlarge.map.progress = [&err](const char* phase, std::size_t done, std::size_t total) {
      draw_progress_bar(err, phase, done, total, "");
    };
  CertifiedRegion r;
  std::optional<CertifiedRegion> reference;
  try {
    r = certified_region(c.slider, region, o->enlarge);
    if (o->reference) {
      EnlargeOptions ro = o->enlarge;
      ro.method = RegionMethod::kReferenceMap;
      reference = certified_region(c.slider, region, ro);
    }
  } catch (const std::runtime_error& e) {
    err << "pushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }
  // Nothing is shown or written before the independent checker establishes every
  // extreme direction (docs/certificates.md, "Certified regions").
  const nlohmann::ordered_json cert = region_certificate(c, o->contact, r);
  std::string verdict;
  if (const std::optional<std::string> failure = check_refutation(cert, o->case_file, &verdict)) {
    err << "pushcert enlarge: internal error: the checker does not establish the certified region: " << *failure
        << "\n";
    return kExitFailure;
  }
  nlohmann::ordered_json summary = enlarge_json(c, o->contact, r);
  std::optional<RegionCoverage> covered, covered_found, covered_by_reference, covered_by_reference_found;
  if (reference) {
    covered = coverage(*reference, certified_cone(r));
    covered_found = coverage(*reference, found_cone(r));
    covered_by_reference = coverage(*reference, certified_cone(*reference));
    covered_by_reference_found = coverage(*reference, found_cone(*reference));
    summary["reference_map"] =
        reference_json(*reference, *covered, *covered_found, *covered_by_reference, *covered_by_reference_found);
  }
  if (o->out_dir) {
    const std::filesystem::path dir(*o->out_dir);
    try {
      write_file_atomically((dir / "region.json").string(), format_json(cert) + "\n");
      write_file_atomically((dir / "enlarge.json").string(), format_json(summary) + "\n");
      write_file_atomically((dir / "enlarge.svg").string(), region_svg(c, o->contact, region, r));
    } catch (const std::runtime_error& e) {
      err << "pushcert: error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  if (o->json) {
    summary.erase("ccw_rows");
    summary.erase("cw_rows");
    summary.erase("probes");
    summary.erase("legend");
    out << format_json(summary) << "\n";
    return kExitOk;
  }
  if (r.method == RegionMethod::kReferenceMap) {
    out << c.name << ", contact " << o->contact << ": the map, " << r.directions << " directions (" << r.map.grid
        << " x " << r.map.grid << " centers per sense, " << r.translations.size() << " translations), "
        << r.map.samples << " support samples\n";
    out << "  in Stable " << r.stable << ", certified " << r.certified << " (Stable's included), refuted "
        << r.refuted << ", undecided " << r.undecided << ", f(v) in F but inside Theorem 4's strip " << r.strip
        << "\n";
    out << "  certified / not refuted: " << r.share_certified() << " (Stable alone: " << r.map.share_found_by_stable()
        << ")\n";
  } else {
    out << c.name << ", contact " << o->contact << ": the boundary method, " << r.directions
        << " rotation centers tested (" << o->enlarge.boundary.seed_grid << " x " << o->enlarge.boundary.seed_grid
        << " seeds and " << o->enlarge.boundary.rays << " rays of " << o->enlarge.boundary.bisections
        << " bisections per sense)\n";
    out << "  in Stable " << r.stable << ", certified beyond Stable " << r.certified - r.stable
        << ", f(v) in F but inside Theorem 4's strip " << r.strip << ", not certified " << r.undecided << "\n";
  }
  out << "  extreme directions of the certified region: " << r.extreme.size() << " (of " << r.extreme_found
      << " found; their cone keeps " << display_number(r.area_found > 0 ? r.area_kept / r.area_found : 1.0)
      << " of the found region's centers in the window)\n";
  for (const RegionDirection& d : r.extreme) {
    out << "    (" << to_string(d.v.x) << ", " << to_string(d.v.y) << ", " << to_string(d.v.z) << ") "
        << direction_kind(d.v) << (d.envelope ? "  envelope certificate" : "  Stable") << "\n";
  }
  out << "  " << verdict << "\n";
  if (r.method == RegionMethod::kReferenceMap)
    out << "  thread time: map LPs " << r.map.seconds_lp << " s, exact classification " << r.map.seconds_exact
        << " s, certificates " << r.seconds_certify << " s (" << r.boxes << " boxes bounded)\n";
  else
    out << "  thread time: certificates " << r.seconds_certify << " s (" << r.boxes << " boxes bounded)\n";
  if (reference) {
    out << "  reference map (" << reference->map.grid << " x " << reference->map.grid << ", "
        << reference->map.samples << " samples): certified / not refuted " << display_number(reference->share_certified())
        << "; of its " << covered->not_refuted << " not-refuted directions\n";
    auto line = [&](const char* what, const RegionCoverage& v, std::size_t n) {
      out << "    " << what << " (" << n << " extreme directions) covers " << display_number(v.share()) << " ("
          << v.refuted_inside << " refuted inside)\n";
    };
    line("this region's cone", *covered, r.extreme.size());
    line("this region before the compact choice", *covered_found, r.found.size());
    line("the map region's cone", *covered_by_reference, reference->extreme.size());
    line("the map region before the compact choice", *covered_by_reference_found, reference->found.size());
  }
  if (o->out_dir) {
    const std::filesystem::path dir(*o->out_dir);
    out << "  wrote " << (dir / "region.json").string() << ", " << (dir / "enlarge.json").string() << " and "
        << (dir / "enlarge.svg").string() << "\n";
  }
  return kExitOk;
}

}  // namespace pushcert::cli
