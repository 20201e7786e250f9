#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "reports/case_reader.h"
#include "reports/drawing_import.h"
#include "reports/output_files.h"
#include "reports/rational_literal.h"

namespace pushcert::cli {

namespace {

namespace fs = std::filesystem;

const char* kImportUsage =
    "usage: pushcert import FILE... -o DIR --mu M [--units mm|cm|m|in] [--tolerance T]\n"
    "                       [--chord-tolerance T] [--contact-layer NAME] [--cof-layer NAME]\n"
    "                       [--outline-layer NAME] [--point-contact-layer NAME] [--point-normal-layer NAME]\n"
    "                       [--keep-going] [--json]\n"
    "\n"
    "Reads drawings (DXF, SVG, or .csv/.txt/.xy outline point lists) and writes one case\n"
    "file per part to DIR (docs/import.md), ready for `pushcert batch DIR`.\n"
    "  --mu M               the pusher-slider friction coefficient (required)\n"
    "  --units U            output units (a drawing with units is converted exactly; one\n"
    "                       without is taken to be in U)\n"
    "  --tolerance T        largest gap between piece ends that is closed (default: the\n"
    "                       drawing's size / 10^6)\n"
    "  --chord-tolerance T  largest deviation of a flattened curve (default: size / 1000)\n"
    "  --contact-layer NAME segments on this layer are the fixture contacts (default CONTACTS)\n"
    "  --cof-layer NAME     a point on this layer is the part's center of friction (default COF)\n"
    "  --point-contact-layer NAME  DXF: a POINT on this layer is a point contact, a LINE along a\n"
    "                       whole outline edge a point pusher anywhere on it (default POINT_CONTACTS)\n"
    "  --point-normal-layer NAME   DXF: a LINE from a point contact gives its pusher's normal,\n"
    "                       which a point at a vertex needs (default POINT_NORMALS)\n"
    "  --outline-layer NAME only entities on this layer are outlines (and part names); others are\n"
    "                       skipped (default: every layer). A NAME ending in '*' is a prefix:\n"
    "                       --contact-layer 'PUSHCERT_CONTACT_*' reads every verdict layer of a\n"
    "                       DXF that `pushcert certify --dxf` wrote (docs/export.md)\n"
    "  --keep-going         write the good parts of a drawing with bad ones (exit code 1)\n"
    "  --json               print what was read as JSON\n";

struct Options {
  std::vector<std::string> files;
  std::string out_dir;
  std::optional<Rational> mu;
  ImportOptions import;
  bool keep_going = false, json = false;
};

std::optional<Rational> exact(const std::string& text) {
  std::string why;
  return parse_rational_literal(text, &why);
}

// Parses the arguments; returns nullopt after printing the problem.
std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) -> std::optional<std::string> {
      if (i + 1 >= args.size()) {
        err << "pushcert import: " << flag << " needs a value\n";
        return std::nullopt;
      }
      return args[++i];
    };
    auto number = [&](const char* flag, bool positive) -> std::optional<Rational> {
      const std::optional<std::string> v = value(flag);
      if (!v) return std::nullopt;
      const std::optional<Rational> q = exact(*v);
      if (!q || sign(*q) < 0 || (positive && sign(*q) == 0)) {
        err << "pushcert import: " << flag << " takes a " << (positive ? "positive" : "nonnegative")
            << " number, not '" << *v << "'\n";
        return std::nullopt;
      }
      return q;
    };
    if (a == "--json") {
      o.json = true;
    } else if (a == "--keep-going") {
      o.keep_going = true;
    } else if (a == "-o" || a == "--output") {
      const std::optional<std::string> v = value("-o");
      if (!v) return std::nullopt;
      o.out_dir = *v;
    } else if (a == "--mu") {
      if (!(o.mu = number("--mu", false))) return std::nullopt;
    } else if (a == "--tolerance") {
      if (!(o.import.tolerance = number("--tolerance", false))) return std::nullopt;
    } else if (a == "--chord-tolerance") {
      if (!(o.import.chord_tolerance = number("--chord-tolerance", true))) return std::nullopt;
    } else if (a == "--units") {
      const std::optional<std::string> v = value("--units");
      if (!v) return std::nullopt;
      if (*v != "mm" && *v != "cm" && *v != "m" && *v != "in") {
        err << "pushcert import: unknown unit '" << *v << "' (mm, cm, m or in)\n";
        return std::nullopt;
      }
      o.import.read.units = length_unit_named(*v);
    } else if (a == "--contact-layer" || a == "--cof-layer" || a == "--outline-layer" || a == "--point-contact-layer" ||
               a == "--point-normal-layer") {
      const std::optional<std::string> v = value(a.c_str());
      if (!v) return std::nullopt;
      if (v->empty()) {
        err << "pushcert import: " << a << " needs a nonempty name\n";
        return std::nullopt;
      }
      (a == "--contact-layer"         ? o.import.read.contact_layer
       : a == "--cof-layer"           ? o.import.read.cof_layer
       : a == "--point-contact-layer" ? o.import.read.point_contact_layer
       : a == "--point-normal-layer"  ? o.import.read.point_normal_layer
                                      : o.import.read.outline_layer) = *v;
    } else if (a == "--help" || a == "-h") {
      return std::nullopt;
    } else if (a.size() > 1 && a[0] == '-') {
      err << "pushcert import: unknown option '" << a << "'\n";
      return std::nullopt;
    } else {
      o.files.push_back(a);
    }
  }
  if (o.files.empty() || o.out_dir.empty() || !o.mu) {
    err << "pushcert import: needs FILE..., -o DIR and --mu M (the friction coefficient is physics, not a default)\n\n"
        << kImportUsage;
    return std::nullopt;
  }
  o.import.mu = *o.mu;
  return o;
}

const char* format_name(DrawingFormat f) {
  switch (f) {
    case DrawingFormat::kDxf: return "dxf";
    case DrawingFormat::kSvg: return "svg";
    case DrawingFormat::kOutline: return "outline";
  }
  return "";
}

std::string number_text(const Rational& q) { return to_string(q); }

nlohmann::ordered_json summary_json(const std::string& file, const DrawingImport& d, const fs::path& dir) {
  nlohmann::ordered_json j;
  j["file"] = file;
  j["format"] = format_name(d.format);
  j["units"] = d.units;
  j["tolerance"] = number_text(d.tolerance);
  j["chord_tolerance"] = number_text(d.chord_tolerance);
  j["entities_read"] = d.entities_read;
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  for (const ImportedPart& p : d.parts)
    parts.push_back({{"case", (dir / p.file_name).string()}, {"name", p.name}, {"source", p.source},
                     {"slider", p.disk ? "disk" : "polygon"}, {"vertices", p.vertices}, {"holes", p.holes},
                     {"contacts", p.contacts}, {"contacts_left_out", p.contacts_dropped}, {"contacts_from_layer", p.designer_contacts},
                     {"cof_from_drawing", p.cof_from_drawing}, {"curves_flattened", p.curves}});
  j["parts"] = parts;
  nlohmann::ordered_json gaps = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < d.gaps.size(); ++k)
    gaps.push_back({{"between", d.gap_sources[k]}, {"distance", d.gaps[k].distance}});
  j["gaps_closed"] = gaps;
  j["skipped"] = d.skipped;
  nlohmann::ordered_json problems = nlohmann::ordered_json::array();
  for (const DrawingProblem& p : d.problems) problems.push_back({{"entity", p.source}, {"reason", p.reason}});
  j["problems"] = problems;
  return j;
}

}  // namespace

int run_import(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      out << kImportUsage;
      return kExitOk;
    }
  const std::optional<Options> parsed = parse(args, err);
  if (!parsed) return kExitBadInput;
  const Options& o = *parsed;

  // Every file is read and checked before anything is written.
  std::vector<DrawingImport> imports;
  std::vector<bool> readable;  // per file: read at all (else only its error is printed)
  bool bad = false, unreadable = false;
  for (const std::string& file : o.files) {
    std::string text;
    const ReadFailure failure = read_file_whole(file, &text, kMaxCaseFileBytes);
    if (failure != ReadFailure::kNone) {
      err << "pushcert: error: " << file << ": "
          << (failure == ReadFailure::kTooLarge ? "larger than 256 MiB" : "cannot be read") << "\n";
      unreadable = true;
      imports.emplace_back();
      readable.push_back(false);
      continue;
    }
    try {
      imports.push_back(import_drawing(file, text, o.import));
    } catch (const DrawingReadError& e) {
      err << "pushcert: error: " << file << ": " << e.what() << "\n";
      unreadable = true;
      imports.emplace_back();
      readable.push_back(false);
      continue;
    } catch (const std::invalid_argument& e) {
      err << "pushcert import: " << e.what() << "\n";
      return kExitBadInput;
    }
    readable.push_back(true);
    for (const DrawingProblem& p : imports.back().problems) {
      err << "pushcert: error: " << file << ": " << p.source << ": " << p.reason << "\n";
      bad = true;
    }
  }
  bad = bad || unreadable;
  if (bad && !o.keep_going) {
    err << "pushcert import: nothing written (--keep-going writes the good parts)\n";
    return kExitBadInput;
  }

  // Names must not collide across files, and DIR must hold no other case files (they
  // would join `pushcert batch DIR`).
  std::set<std::string> names;
  for (std::size_t f = 0; f < imports.size(); ++f)
    for (const ImportedPart& p : imports[f].parts)
      if (!names.insert(p.file_name).second) {
        err << "pushcert: error: " << o.files[f] << ": the part file " << p.file_name
            << " is also written for another file; import them into separate folders\n";
        return kExitBadInput;
      }
  std::error_code ec;
  if (fs::exists(o.out_dir, ec)) {
    if (!fs::is_directory(o.out_dir, ec)) {
      err << "pushcert: error: " << o.out_dir << ": exists and is not a folder\n";
      return kExitBadInput;
    }
    for (const auto& entry : fs::directory_iterator(o.out_dir, ec))
      if (entry.path().extension() == ".json" && !names.count(entry.path().filename().string())) {
        err << "pushcert: error: " << o.out_dir << ": holds other case files (" << entry.path().filename().string()
            << "); give a new or empty folder\n";
        return kExitBadInput;
      }
  }
  try {
    for (const DrawingImport& d : imports)
      for (const ImportedPart& p : d.parts) write_file_atomically((fs::path(o.out_dir) / p.file_name).string(), p.text);
  } catch (const std::runtime_error& e) {
    err << "pushcert: error: " << e.what() << "\n";
    return kExitFailure;
  }

  if (o.json) {
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (std::size_t f = 0; f < imports.size(); ++f)
      if (readable[f]) files.push_back(summary_json(o.files[f], imports[f], o.out_dir));
    out << nlohmann::ordered_json{{"drawings", files}}.dump(2) << "\n";
  } else {
    for (std::size_t f = 0; f < imports.size(); ++f) {
      if (!readable[f]) {
        out << o.files[f] << ": not read (above)\n";
        continue;
      }
      const DrawingImport& d = imports[f];
      out << o.files[f] << ": " << format_name(d.format) << (d.units.empty() ? ", no units" : ", units " + d.units) << ", "
          << d.parts.size() << " part(s), " << d.gaps.size() << " gap(s) closed, " << d.skipped.size()
          << " entit" << (d.skipped.size() == 1 ? "y" : "ies") << " skipped\n";
      for (const ImportedPart& p : d.parts) {
        out << "  " << (fs::path(o.out_dir) / p.file_name).string() << ": ";
        if (p.disk)
          out << "disk";
        else
          out << p.vertices << " vertices, " << p.holes << " hole(s), " << p.contacts << " line contact(s)"
              << (p.designer_contacts ? " from the contact layer" : "");
        if (p.contacts_dropped) out << " (the longest; " << p.contacts_dropped << " shorter left out: the case format's limit)";
        if (p.curves) out << ", " << p.curves << " curve(s) flattened";
        out << "\n";
      }
      for (std::size_t k = 0; k < d.gaps.size(); ++k)
        out << "  gap of " << d.gaps[k].distance << " closed between " << d.gap_sources[k] << "\n";
      for (const std::string& s : d.skipped) out << "  skipped " << s << "\n";
      for (const DrawingProblem& p : d.problems) out << "  left out: " << p.source << ": " << p.reason << "\n";
    }
  }
  return bad ? kExitFailure : kExitOk;
}

}  // namespace pushcert::cli
