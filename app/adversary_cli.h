#pragma once
// Shared pieces of the adversary commands (probe, audit, map): flag values given as
// "--flag=value" or "--flag value", exact rational lists, the line contact by id, and
// refutations as certificates that pushcert-check re-checks.

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/adversary/conservatism_map.h"
#include "analysis/adversary/probe.h"
#include "analysis/case.h"
#include "analysis/stable_analysis.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/exact.h"
#include "reports/refutation_json.h"

namespace pushcert::cli {

/// Splits "--flag=value" into ("--flag", "value"); other arguments come back unchanged
/// with no inline value.
struct FlagArg {
  std::string flag;
  std::optional<std::string> inline_value;
};
FlagArg split_flag(const std::string& arg);

/// Walks a command's arguments, reading "--flag=value" and "--flag value" alike; a
/// missing value or a bad count is reported as "pushcert <command>: ..." on `err`.
class ArgCursor {
 public:
  ArgCursor(const std::vector<std::string>& args, std::string command, std::ostream& err)
      : args_(args), command_(std::move(command)), err_(err) {}
  /// Moves to the next argument; false after the last.
  bool next();
  /// The argument as given, its flag part ("--cor" of "--cor=-3,1/2"), and whether it
  /// carried its value inline.
  const std::string& arg() const { return args_[i_]; }
  const std::string& flag() const { return current_.flag; }
  bool has_inline_value() const { return current_.inline_value.has_value(); }
  /// The flag's value: inline, or the next argument (consumed).
  std::optional<std::string> value();
  /// The flag's value as an integer in [lo, hi].
  std::optional<long> count(long lo, long hi);
  /// The current argument, which is not one of the command's flags, as its one case
  /// file. False after a message: an unknown option (it starts with '-') or a second
  /// case file.
  bool case_file(std::string& file);
  /// After the arguments: false after "pushcert <command>: <what> is required" when
  /// `given` is false.
  bool required(bool given, const std::string& what);

 private:
  const std::vector<std::string>& args_;
  std::string command_;
  std::ostream& err_;
  std::size_t i_ = 0;
  bool started_ = false;
  FlagArg current_;
};

/// The map's flags, shared by `pushcert map` and `pushcert enlarge`: --grid, --samples,
/// --translations, --threads and --window at the cursor's argument. Returns 1 when it
/// read one into `map`, 0 when the argument is none of them, -1 after a message on
/// `err` (a bad value).
int map_flag(ArgCursor& a, const std::string& command, MapOptions& map, std::ostream& err);

/// The direction flags of probe and simulate: --direction vx,vy,w | --cor x,y --sense
/// ccw|cw | --translation dx,dy, exact rationals in the slider frame.
struct DirectionFlags {
  std::optional<std::string> direction, cor, sense, translation;
  /// Reads one of the four flags at the cursor: 1 when it read one, 0 when the argument
  /// is none of them, -1 after a message (a missing value).
  int read(ArgCursor& a);
  /// Whether exactly one direction is given, with --sense going with --cor; false after
  /// "pushcert <command>: ..." on `err`.
  bool check(const std::string& command, std::ostream& err) const;
  /// The exact direction (after check()), or nullopt after "pushcert <command>: --flag:
  /// ..." on `err`: a bad number, the zero twist or the zero translation.
  std::optional<Vec3> resolve(const std::string& command, std::ostream& err) const;
};

/// Parses "a,b" (count 2) or "a,b,c" (count 3) of exact rational literals ("-3", "1/2",
/// "0.25"). On failure returns nullopt and sets *why.
std::optional<std::vector<Rational>> parse_rational_list(const std::string& text, std::size_t count,
                                                         std::string* why);

/// Whether the arguments ask for help ("--help" or "-h" anywhere).
bool wants_help(const std::vector<std::string>& args);

/// A case read from its file, Stable for its contacts, and the line contact by id:
/// what probe, audit and map start from.
struct LineContactCase {
  Case c;
  std::vector<ContactStable> stable;
  std::size_t index = 0;
  const StableRegion& region() const { return *stable[index].region; }
};

/// Reads the case and finds the line contact; nullopt after printing a message to
/// `err` (a bad case file with its JSON path, an unknown id, not a line contact).
std::optional<LineContactCase> load_line_contact(const std::string& case_file, const std::string& id,
                                                 const std::string& command, std::ostream& err);

/// The index of the line contact with this id in the case, or nullopt after printing
/// a message to `err` (unknown id, or not a line contact).
std::optional<std::size_t> find_line_contact(const Case& c, const std::string& id, const std::string& command,
                                             std::ostream& err);

/// Runs pushcert-check on a refutation document (through a temporary file) against the
/// case file. Returns nothing when the checker establishes it (its verdict line in
/// *verdict), else its complaint.
std::optional<std::string> check_refutation(const nlohmann::ordered_json& doc, const std::string& case_file,
                                            std::string* verdict);

}  // namespace pushcert::cli
