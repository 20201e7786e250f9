#include <filesystem>
#include <iostream>
#include <optional>

#include "analysis/stable_analysis.h"
#include "app/commands.h"
#include "reports/case_reader.h"
#include "reports/output_files.h"
#include "reports/stable_json.h"
#include "reports/stable_svg.h"

namespace pushcert::cli {

namespace {

const char* kStableUsage =
    "usage: pushcert stable CASE.json [--json] [--svg OUT.svg]\n"
    "       pushcert stable CASE.json... -o DIR\n"
    "\n"
    "Runs the procedure Stable (Lynch and Mason 1996, Section 3.3.1) on every line\n"
    "contact of the case, exactly. Without --json prints a short summary.\n"
    "  --json         print the results as JSON (docs/cli.md)\n"
    "  --svg OUT.svg  write the rotation-center diagram\n"
    "  -o DIR         write DIR/<case file name>.json and .svg for every case given\n";

struct Options {
  std::vector<std::string> cases;
  bool json = false;
  std::optional<std::string> svg;
  std::optional<std::string> out_dir;
};

// Parses the arguments; returns nullopt after printing the problem.
std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) -> std::optional<std::string> {
      if (i + 1 >= args.size()) {
        err << "pushcert stable: " << flag << " needs a value\n";
        return std::nullopt;
      }
      return args[++i];
    };
    if (a == "--json") {
      o.json = true;
    } else if (a == "--svg") {
      if (!(o.svg = value("--svg"))) return std::nullopt;
    } else if (a == "-o" || a == "--output") {
      if (!(o.out_dir = value("-o"))) return std::nullopt;
    } else if (a.size() > 1 && a[0] == '-') {
      err << "pushcert stable: unknown option '" << a << "'\n";
      return std::nullopt;
    } else {
      o.cases.push_back(a);
    }
  }
  if (o.cases.empty()) {
    err << "pushcert stable: no case file given\n";
    return std::nullopt;
  }
  if (!o.out_dir && o.cases.size() > 1) {
    err << "pushcert stable: several case files need -o DIR\n";
    return std::nullopt;
  }
  if (o.out_dir && (o.svg || o.json)) {
    err << "pushcert stable: -o writes JSON and SVG files itself; leave out --json and --svg\n";
    return std::nullopt;
  }
  return o;
}

struct Computed {
  Case c;
  std::vector<ContactStable> results;
};

// Reads and analyses one case; prints the error and returns nullopt for bad input.
std::optional<Computed> compute(const std::string& file, std::ostream& err) {
  try {
    Case c = read_case_file(file);
    std::vector<ContactStable> results = analyze_stable(c);
    return Computed{std::move(c), std::move(results)};
  } catch (const CaseError& e) {
    err << "pushcert: error: " << file << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace

int run_stable(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      out << kStableUsage;
      return kExitOk;
    }
  std::optional<Options> o = parse(args, err);
  if (!o) {
    err << "\n" << kStableUsage;
    return kExitBadInput;
  }
  if (!o->out_dir) {
    std::optional<Computed> r = compute(o->cases.front(), err);
    if (!r) return kExitBadInput;
    // Render everything before writing anything, so a failure leaves no file.
    const std::string svg = o->svg ? stable_svg(r->c, r->results) : std::string();
    try {
      if (o->svg) write_file_atomically(*o->svg, svg);
    } catch (const std::runtime_error& e) {
      err << "pushcert: error: " << e.what() << "\n";
      return kExitFailure;
    }
    if (o->json)
      out << format_json(stable_json(r->c, r->results)) << "\n";
    else
      out << stable_summary(r->c, r->results);
    return kExitOk;
  }
  int code = kExitOk;
  std::size_t done = 0;
  for (const std::string& file : o->cases) {
    std::optional<Computed> r = compute(file, err);
    if (!r) {
      code = kExitBadInput;
      continue;
    }
    const std::string stem = std::filesystem::path(file).stem().string();
    const std::filesystem::path base = std::filesystem::path(*o->out_dir) / stem;
    try {
      write_file_atomically(base.string() + ".json", format_json(stable_json(r->c, r->results)) + "\n");
      write_file_atomically(base.string() + ".svg", stable_svg(r->c, r->results));
    } catch (const std::runtime_error& e) {
      err << "pushcert: error: " << e.what() << "\n";
      return kExitFailure;
    }
    ++done;
    out << "[" << done << "/" << o->cases.size() << "] " << r->c.name << " -> " << base.string()
        << ".{json,svg}\n";
  }
  out << done << " of " << o->cases.size() << " cases written to " << *o->out_dir << "\n";
  return code;
}

}  // namespace pushcert::cli
