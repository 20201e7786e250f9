// pushcert map: the conservatism map of Stable for one line contact.
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <unistd.h>

#include "analysis/adversary/conservatism_map.h"
#include "analysis/stable_analysis.h"
#include "app/adversary_cli.h"
#include "app/commands.h"
#include "app/map_checkpoint.h"
#include "app/progress_bar.h"
#include "reports/case_reader.h"
#include "reports/map_json.h"
#include "reports/map_svg.h"
#include "reports/output_files.h"
#include "reports/output_lock.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

const char* kMapUsage =
    "usage: pushcert map CASE.json --contact ID -o DIR\n"
    "         [--grid N] [--samples N] [--translations N] [--window xmin,ymin,side] [--threads N]\n"
    "\n"
    "Classifies a grid of rotation centers (both senses) and a fan of translations with\n"
    "the support-distribution adversary: inside Stable's region, not refuted but missed by\n"
    "Stable, or refuted with an exact witness (docs/adversary.md). Writes DIR/map.svg (heat\n"
    "map) and DIR/map.json (numbers, class rows, and any refuted Stable direction as a\n"
    "refutation certificate, re-checked by pushcert-check). DIR takes one map at a time:\n"
    "a map that finds it in use by another run is refused (exit 2).\n"
    "  --grid N           centers per side (default 200)\n"
    "  --samples N        support samples of the LP (default 4000)\n"
    "  --translations N   translation directions (default 360)\n"
    "  --window x,y,s     the square [x, x+s] x [y, y+s] (default: 3 times the slider)\n"
    "  --threads N        worker threads for the LPs (default 2)\n";

struct Options {
  std::string case_file, contact, out_dir;
  MapOptions map;
};

std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  std::optional<std::string> contact, out_dir;
  ArgCursor a(args, "map", err);
  while (a.next()) {
    if (a.flag() == "--contact") {
      if (!(contact = a.value())) return std::nullopt;
    } else if (a.flag() == "-o" || a.flag() == "--output") {
      if (!(out_dir = a.value())) return std::nullopt;
    } else if (const int m = map_flag(a, "map", o.map, err); m != 0) {
      if (m < 0) return std::nullopt;
    } else if (!a.case_file(o.case_file)) {
      return std::nullopt;
    }
  }
  if (!a.required(!o.case_file.empty(), "a case file")) return std::nullopt;
  if (!a.required(contact.has_value(), "--contact ID")) return std::nullopt;
  if (!a.required(out_dir.has_value(), "-o DIR")) return std::nullopt;
  o.contact = *contact;
  o.out_dir = *out_dir;
  return o;
}

}  // namespace

int run_map(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (wants_help(args)) {
    out << kMapUsage;
    return kExitOk;
  }
  std::optional<Options> o = parse(args, err);
  if (!o) {
    err << "\n" << kMapUsage;
    return kExitBadInput;
  }
  const std::optional<LineContactCase> loaded = load_line_contact(o->case_file, o->contact, "map", err);
  if (!loaded) return kExitBadInput;
  const Case& c = loaded->c;
  const StableRegion& region = loaded->region();
  if (region.composite.cone.halfspaces().empty()) {
    err << "pushcert map: error: contact '" << o->contact << "' has no composite friction cone to map against\n";
    return kExitBadInput;
  }
  if (isatty(STDERR_FILENO) != 0)  // progress on a terminal only, one line redrawn
    o->map.progress = [&err](const char*, std::size_t done, std::size_t total) {
      draw_progress_bar(err, "directions", done, total, "");
    };
  // Finished runs of directions are kept in DIR/map.partial/ until the outputs are
  // written: a map stopped at any moment goes on where it was when run again.
  // The folder is this run's until it ends (a second map into it is refused): the
  // checkpoint and the outputs are written by one process only.
  FolderClaim claim;
  std::optional<MapCheckpoint> checkpoint;
  try {
    claim = claim_folder(o->out_dir, "map");
    if (!claim.refusal.empty()) {
      err << "pushcert: error: " << claim.refusal << "\n";
      return kExitBadInput;
    }
    remove_temporary_files(o->out_dir, "map.");
    checkpoint.emplace(o->out_dir, map_checkpoint_inputs(c.fingerprint, o->contact, o->map));
  } catch (const std::runtime_error& e) {
    err << "pushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }
  o->map.restore = [&checkpoint](std::size_t run, const std::vector<MapCell*>& cells) {
    return checkpoint->restore(run, cells);
  };
  o->map.save = [&checkpoint](std::size_t run, const std::vector<const MapCell*>& cells) {
    checkpoint->save(run, cells);
  };
  ConservatismMap map;
  try {
    map = conservatism_map(c.slider, region, o->map);
  } catch (const std::runtime_error& e) {
    err << "pushcert: error: " << e.what() << "\n";
    err << "pushcert: the map stopped; its finished runs are kept in " << checkpoint->folder()
        << " and are not computed again when it is run again\n";
    return kExitFailure;
  }

  // A refuted Stable direction would be a research finding: each is written as a
  // refutation certificate and re-checked by pushcert-check before anything is
  // written (docs/certificates.md, "Refutations").
  nlohmann::ordered_json findings = nlohmann::ordered_json::array();
  for (const StableRefutation& f : map.stable_refuted) {
    const Vec3 direction = primitive(f.v);
    const nlohmann::ordered_json cert = refutation_document(c, o->contact, direction, f.result, true, region.composite);
    std::string verdict;
    if (const std::optional<std::string> failure = check_refutation(cert, o->case_file, &verdict)) {
      err << "pushcert map: internal error: the checker does not establish the refutation of Stable's direction ("
          << to_string(direction.x) << ", " << to_string(direction.y) << ", " << to_string(direction.z)
          << "): " << *failure << "\n";
      return kExitFailure;
    }
    findings.push_back(cert);
  }
  const std::string json = format_json(map_json(c, o->contact, map, findings)) + "\n";
  const std::string svg = map_svg(c, o->contact, region, map);
  const std::filesystem::path dir(o->out_dir);
  try {
    write_file_atomically((dir / "map.json").string(), json);
    write_file_atomically((dir / "map.svg").string(), svg);
    checkpoint->remove();
  } catch (const std::runtime_error& e) {
    err << "pushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }
  out << c.name << ", contact " << o->contact << ": " << map.directions << " directions (" << map.grid << " x "
      << map.grid << " centers per sense, " << map.translations.size() << " translations), " << map.samples
      << " support samples\n";
  out << "  in Stable " << map.stable << ", refuted " << map.refuted << " (exact witnesses), not refuted "
      << map.guaranteed << "\n";
  out << "  share of the not-refuted set that Stable finds: " << map.share_found_by_stable() << "\n";
  out << "  Stable directions refuted: " << map.stable_refuted.size() << "\n";
  for (const StableRefutation& f : map.stable_refuted)
    out << "    FINDING: (" << to_string(f.v.x) << ", " << to_string(f.v.y) << ", " << to_string(f.v.z)
        << ") slack " << f.result.slack << " (refutation certificate in map.json, checked by pushcert-check)\n";
  if (map.runs_restored > 0)
    out << "  resumed: " << map.runs_restored << " of " << map.runs << " runs of directions from the checkpoint\n";
  out << "  thread time: LPs " << map.seconds_lp << " s, exact classification " << map.seconds_exact << " s\n";
  out << "  wrote " << (dir / "map.svg").string() << " and " << (dir / "map.json").string() << "\n";
  return kExitOk;
}

}  // namespace pushcert::cli
