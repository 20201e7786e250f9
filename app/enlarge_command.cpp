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
#include "reports/stable_json.h"
#include "reports/output_files.h"
#include "reports/region_json.h"
#include "reports/region_svg.h"

namespace pushcert::cli {

namespace {

const char* kEnlargeUsage =
    "usage: pushcert enlarge CASE.json --contact ID [--json] [-o DIR]\n"
    "         [--grid N] [--samples N] [--translations N] [--window xmin,ymin,side] [--threads N]\n"
    "\n"
    "The certified region of a line contact: the pushing directions proved stable for\n"
    "every support distribution with the case's COF, Stable's included (docs/adversary.md,\n"
    "\"Certified directions\"). The conservatism map classifies a grid of rotation centers\n"
    "(both senses) and a fan of translations; every rotation it does not refute and Stable\n"
    "misses gets an envelope certificate if one is found, and counts as certified when its\n"
    "center lies outside Theorem 4's strip. The region is the conic hull of Stable's cone\n"
    "and the certified directions (Prop. 3); its extreme directions, each with its\n"
    "certificate, are re-checked by pushcert-check before anything is shown.\n"
    "Prints a summary; --json prints the region's extreme directions and counts (docs/cli.md).\n"
    "-o DIR writes DIR/region.json (the certificate), DIR/enlarge.json (the summary with\n"
    "the class rows) and DIR/enlarge.svg (the figure).\n"
    "  --grid N           centers per side (default 200)\n"
    "  --samples N        support samples of the map's LP (default 10000)\n"
    "  --translations N   translation directions (default 360)\n"
    "  --window x,y,s     the square [x, x+s] x [y, y+s] (default: 3 times the slider)\n"
    "  --threads N        worker threads (default 2)\n";

struct Options {
  std::string case_file, contact;
  std::optional<std::string> out_dir;
  bool json = false;
  EnlargeOptions enlarge;
};

std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  o.enlarge.map.samples = 10000;
  std::optional<std::string> contact;
  ArgCursor a(args, "enlarge", err);
  while (a.next()) {
    if (a.flag() == "--contact") {
      if (!(contact = a.value())) return std::nullopt;
    } else if (a.flag() == "-o" || a.flag() == "--output") {
      if (!(o.out_dir = a.value())) return std::nullopt;
    } else if (a.flag() == "--json" && !a.has_inline_value()) {
      o.json = true;
    } else if (const int m = map_flag(a, "enlarge", o.enlarge.map, err); m != 0) {
      if (m < 0) return std::nullopt;
    } else if (!a.case_file(o.case_file)) {
      return std::nullopt;
    }
  }
  if (!a.required(!o.case_file.empty(), "a case file")) return std::nullopt;
  if (!a.required(contact.has_value(), "--contact ID")) return std::nullopt;
  o.contact = *contact;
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
  try {
    r = certified_region(c.slider, region, o->enlarge);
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
    summary.erase("legend");
    out << format_json(summary) << "\n";
    return kExitOk;
  }
  out << c.name << ", contact " << o->contact << ": " << r.directions << " directions (" << r.map.grid << " x "
      << r.map.grid << " centers per sense, " << r.translations.size() << " translations), " << r.map.samples
      << " support samples\n";
  out << "  in Stable " << r.stable << ", certified " << r.certified << " (Stable's included), refuted " << r.refuted
      << ", undecided " << r.undecided << ", f(v) in F but inside Theorem 4's strip " << r.strip << "\n";
  out << "  certified / not refuted: " << r.share_certified() << " (Stable alone: " << r.map.share_found_by_stable()
      << ")\n";
  out << "  extreme directions of the certified region: " << r.extreme.size() << "\n";
  for (const RegionDirection& d : r.extreme) {
    out << "    (" << to_string(d.v.x) << ", " << to_string(d.v.y) << ", " << to_string(d.v.z) << ") "
        << direction_kind(d.v) << (d.envelope ? "  envelope certificate" : "  Stable") << "\n";
  }
  out << "  " << verdict << "\n";
  out << "  thread time: map LPs " << r.map.seconds_lp << " s, exact classification " << r.map.seconds_exact
      << " s, certificates " << r.seconds_certify << " s (" << r.boxes << " boxes bounded)\n";
  if (o->out_dir) {
    const std::filesystem::path dir(*o->out_dir);
    out << "  wrote " << (dir / "region.json").string() << ", " << (dir / "enlarge.json").string() << " and "
        << (dir / "enlarge.svg").string() << "\n";
  }
  return kExitOk;
}

}  // namespace pushcert::cli
