#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>

#include "app/commands.h"
#include "reports/output_files.h"
#include "reports/random_case.h"

namespace pushcert::cli {

namespace {

namespace fs = std::filesystem;

const char* kGenerateUsage =
    "usage: pushcert generate OUT --parts N --seed S [--min-edges 8] [--max-edges 64]\n"
    "                         [--convex-percent 50]\n"
    "\n"
    "Writes a seeded random part library: N case files OUT/part_00000.json ... that\n"
    "`pushcert batch OUT -o REPORTS` certifies. Convex and non-convex parts (notches cut\n"
    "into hull edges), MIN to MAX hull edges, every hull edge a line contact (from/to\n"
    "across a notch), decimal or fractional coordinates, the COF at the area centroid or\n"
    "elsewhere strictly inside the hull, mu from 1/10 to 1. The same seed gives the same\n"
    "files byte for byte on every platform, and part i does not depend on N. OUT must be\n"
    "new or hold no .json file. Each file is written atomically. Prints the mix.\n";

// A nonnegative decimal integer that fits `max`, or nullopt.
std::optional<unsigned long long> parse_count(const std::string& text, unsigned long long max) {
  if (text.empty() || text.size() > 20 || !std::all_of(text.begin(), text.end(), ::isdigit)) return std::nullopt;
  try {
    const unsigned long long v = std::stoull(text);
    if (v > max) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string percent(std::size_t part, std::size_t whole) {
  return std::to_string(whole ? (200 * part + whole) / (2 * whole) : 0) + "%";
}

}  // namespace

int run_generate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string out_dir;
  std::optional<unsigned long long> parts, seed;
  RandomCaseOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      out << kGenerateUsage;
      return kExitOk;
    }
    const bool has_value = i + 1 < args.size();
    auto value = [&](const char* flag, unsigned long long max) -> std::optional<unsigned long long> {
      const std::optional<unsigned long long> v = has_value ? parse_count(args[++i], max) : std::nullopt;
      if (!v) err << "pushcert generate: " << flag << " takes an integer from 0 to " << max << "\n";
      return v;
    };
    if (a == "--parts") {
      if (!(parts = value("--parts", 1000000))) return kExitBadInput;
    } else if (a == "--seed") {
      if (!(seed = value("--seed", 18446744073709551615ull))) return kExitBadInput;
    } else if (a == "--min-edges" || a == "--max-edges" || a == "--convex-percent") {
      const std::optional<unsigned long long> v = value(a.c_str(), 1000);
      if (!v) return kExitBadInput;
      if (a == "--min-edges") options.min_edges = static_cast<int>(*v);
      if (a == "--max-edges") options.max_edges = static_cast<int>(*v);
      if (a == "--convex-percent") options.convex_percent = static_cast<unsigned>(*v);
    } else if (!a.empty() && a[0] != '-' && out_dir.empty()) {
      out_dir = a;
    } else {
      err << "pushcert generate: unexpected argument '" << a << "'\n\n" << kGenerateUsage;
      return kExitBadInput;
    }
  }
  if (out_dir.empty() || !parts || !seed) {
    err << "pushcert generate: needs OUT, --parts N and --seed S\n\n" << kGenerateUsage;
    return kExitBadInput;
  }
  if (*parts == 0) {
    err << "pushcert generate: --parts: at least one part\n";
    return kExitBadInput;
  }
  try {
    check_random_case_options(options);
  } catch (const std::invalid_argument& e) {
    err << "pushcert generate: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::error_code ec;
  if (fs::exists(out_dir, ec)) {
    if (!fs::is_directory(out_dir, ec)) {
      err << "pushcert: error: " << out_dir << ": exists and is not a folder\n";
      return kExitBadInput;
    }
    // Case files already there would join the library in `pushcert batch` (a larger
    // library of an earlier run would keep its extra parts): only a folder without
    // them is written to.
    for (const auto& entry : fs::directory_iterator(out_dir, ec))
      if (entry.path().extension() == ".json") {
        err << "pushcert: error: " << out_dir << ": already holds case files (" << entry.path().filename().string()
            << "); give a new or empty folder\n";
        return kExitBadInput;
      }
  }

  // Each part is drawn and written in turn (every option was checked above, so drawing
  // cannot fail on input); only the mix is kept.
  std::vector<RandomCase> cases;
  try {
    for (unsigned long long k = 0; k < *parts; ++k) {
      RandomCase c = random_case(*seed, k, options);
      write_file_atomically((fs::path(out_dir) / (c.name + ".json")).string(), c.text);
      c.text.clear();
      cases.push_back(std::move(c));
    }
  } catch (const std::runtime_error& e) {
    err << "pushcert: error: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    err << "pushcert: internal error: " << e.what() << "\n";
    return kExitFailure;
  }

  std::size_t convex = 0, decimal = 0, centroid = 0, clockwise = 0, notches = 0, edges = 0, vertices = 0;
  std::map<Rational, std::size_t> mu;
  std::map<int, std::size_t> by_edges;  // keyed by the first edge count of each eighth
  const int lo = options.min_edges, hi = options.max_edges, width = std::max(1, (hi - lo + 8) / 8);
  for (const RandomCase& c : cases) {
    convex += c.convex;
    decimal += c.decimal;
    centroid += c.cof_at_centroid;
    clockwise += c.clockwise;
    notches += c.notches;
    edges += c.hull_edges;
    vertices += c.vertices;
    ++mu[c.mu];
    ++by_edges[lo + (static_cast<int>(c.hull_edges) - lo) / width * width];
  }
  const std::size_t n = cases.size();
  out << n << " parts written to " << out_dir << " (seed " << *seed << ", " << lo << " to " << hi
      << " hull edges, each a line contact)\n";
  out << "  shape:       " << convex << " convex (" << percent(convex, n) << "), " << n - convex
      << " non-convex with " << notches << " notched hull edges in all\n";
  out << "  hull edges:  mean " << static_cast<double>(edges) / static_cast<double>(n) << ", vertices mean "
      << static_cast<double>(vertices) / static_cast<double>(n) << ";";
  for (const auto& [first, count] : by_edges)
    out << " " << first << "-" << std::min(hi, first + width - 1) << ": " << count;
  out << "\n  coordinates: " << decimal << " decimal (" << percent(decimal, n) << "), " << n - decimal
      << " fractions; " << clockwise << " files in clockwise order\n";
  out << "  COF:         " << centroid << " at the area centroid, " << n - centroid << " elsewhere inside\n";
  out << "  mu:         ";
  for (const auto& [value, count] : mu) out << " " << to_string(value) << ": " << count;
  out << "\n";
  return kExitOk;
}

}  // namespace pushcert::cli
