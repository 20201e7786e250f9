// pushcert reproduce: every claim of the paper as an experiment, in one report.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "analysis/reproduction/experiments.h"
#include "app/adversary_cli.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "reports/case_reader.h"
#include "reports/output_files.h"
#include "reports/reproduction_report.h"
#include "reports/scene_reader.h"

namespace pushcert::cli {

namespace {

namespace fs = std::filesystem;
using reproduction::Experiment;
using reproduction::ItemResult;
using reproduction::Status;

const char* kReproduceUsage =
    "usage: pushcert reproduce [-o DIR] [--item ID[,ID...]] [--json] [--seed S] [--cases DIR]\n"
    "\n"
    "Runs one experiment per proposition, theorem and corollary of Lynch and Mason (1996),\n"
    "the planning experiments of Section 4 and findings beyond the paper, and writes\n"
    "DIR/report.html (figures inline), DIR/report.md with DIR/figures/*.svg, and\n"
    "DIR/report.json. Exit code 1 when any item failed.\n"
    "  -o DIR        where the report goes (default: reproduction; with --json alone, none)\n"
    "  --item IDS    run only these items (the others are listed as not run)\n"
    "  --json        print {\"items\": [...]} with each item's id, claim, status, instances, detail\n"
    "  --seed S      seed of the generated families (default 1996)\n"
    "  --cases DIR   the bundled cases: DIR/*.json, DIR/library/*.json, DIR/scenes/*.json\n"
    "                (default: the cases/ folder of the source tree this program was built from)\n";

struct Options {
  std::optional<std::string> out_dir;
  std::vector<std::string> items;
  bool json = false;
  std::uint64_t seed = 1996;
  std::string cases_dir = PUSHCERT_DEFAULT_CASES_DIR;
};

std::vector<std::string> split_ids(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string all_ids() {
  std::string s;
  for (const Experiment& e : reproduction::experiments()) s += (s.empty() ? "" : ", ") + e.id;
  return s;
}

std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  ArgCursor a(args, "reproduce", err);
  while (a.next()) {
    if (a.flag() == "-o" || a.flag() == "--output") {
      if (!(o.out_dir = a.value())) return std::nullopt;
    } else if (a.flag() == "--item") {
      const std::optional<std::string> v = a.value();
      if (!v) return std::nullopt;
      for (const std::string& id : split_ids(*v)) {
        if (!reproduction::find_experiment(id)) {
          err << "pushcert reproduce: --item: unknown item '" << id << "' (items: " << all_ids() << ")\n";
          return std::nullopt;
        }
        if (std::find(o.items.begin(), o.items.end(), id) == o.items.end()) o.items.push_back(id);
      }
    } else if (a.flag() == "--json") {
      o.json = true;
    } else if (a.flag() == "--seed") {
      const auto n = a.count(0, 2147483647L);
      if (!n) return std::nullopt;
      o.seed = static_cast<std::uint64_t>(*n);
    } else if (a.flag() == "--cases") {
      const std::optional<std::string> v = a.value();
      if (!v) return std::nullopt;
      o.cases_dir = *v;
    } else {
      err << "pushcert reproduce: unknown argument '" << a.arg() << "'\n" << kReproduceUsage;
      return std::nullopt;
    }
  }
  if (!o.out_dir && !o.json) o.out_dir = "reproduction";
  return o;
}

std::vector<fs::path> json_files(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// Reads the bundled cases and scenes. A file that does not read is bad input, named.
bool read_inputs(const std::string& dir, reproduction::Inputs& in, std::ostream& err) {
  const fs::path root(dir);
  std::error_code ec;
  if (!fs::is_directory(root, ec) || !fs::is_directory(root / "scenes", ec)) {
    err << "pushcert reproduce: --cases: '" << dir
        << "' is not the folder of the bundled cases (it needs *.json, library/ and scenes/)\n";
    return false;
  }
  fs::path current;  // the file being read, for the message
  try {
    for (const fs::path& sub : {root, root / "library"})
      for (const fs::path& f : json_files(sub)) {
        current = f;
        in.cases.push_back({f.stem().string(), read_case_file(f.string())});
      }
    for (const fs::path& f : json_files(root / "scenes")) {
      current = f;
      in.scenes.push_back({f.stem().string(), read_scene_file(f.string())});
    }
  } catch (const std::exception& e) {
    err << "pushcert reproduce: " << (current.empty() ? dir : current.string()) << ": " << e.what() << "\n";
    return false;
  }
  return true;
}

/// Writes the report's files; every file is written whole or not at all.
void write_report(const std::string& dir, const std::vector<ItemResult>& items, const ReproductionRun& run) {
  const fs::path root(dir);
  fs::create_directories(root / "figures");
  for (const ItemResult& i : items)
    for (std::size_t k = 0; k < i.figures.size(); ++k)
      write_file_atomically((root / reproduction_figure_path(i, k)).string(), reproduction_figure_svg(i.figures[k]));
  write_file_atomically((root / "report.json").string(), reproduction_json(items, run));
  write_file_atomically((root / "report.md").string(), reproduction_markdown(items, run));
  write_file_atomically((root / "report.html").string(), reproduction_html(items, run));
}

}  // namespace

int run_reproduce(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (wants_help(args)) {
    out << kReproduceUsage;
    return kExitOk;
  }
  const std::optional<Options> o = parse(args, err);
  if (!o) return kExitBadInput;
  reproduction::Inputs in;
  in.seed = o->seed;
  if (!read_inputs(o->cases_dir, in, err)) return kExitBadInput;

  const std::vector<Experiment>& all = reproduction::experiments();
  std::vector<const Experiment*> selected;
  for (const Experiment& e : all)
    if (o->items.empty() || std::find(o->items.begin(), o->items.end(), e.id) != o->items.end())
      selected.push_back(&e);

  // On a terminal: items done of those selected, and how far the current one is.
  const bool tty = isatty(STDERR_FILENO) != 0;
  std::size_t done = 0;
  std::string current;
  int shown = -1;
  in.progress = [&](double fraction) {
    if (!tty) return;
    const int percent = static_cast<int>(100 * std::clamp(fraction, 0.0, 1.0));
    if (percent == shown) return;
    shown = percent;
    std::string after = current + " " + std::to_string(percent) + "%";
    after.resize(std::max<std::size_t>(after.size(), 28), ' ');
    if (done < selected.size()) draw_progress_bar(err, "", done, selected.size(), after);
  };

  std::vector<ItemResult> items;
  const auto start = std::chrono::steady_clock::now();
  for (const Experiment& e : all) {
    if (std::find(selected.begin(), selected.end(), &e) == selected.end()) {
      items.push_back(reproduction::not_run(e));
      continue;
    }
    current = e.id;
    shown = -1;
    in.report(0);
    items.push_back(reproduction::run_item(e, in));
    ++done;
    if (!tty)
      err << "pushcert reproduce: " << e.id << ": " << reproduction::to_string(items.back().status) << " ("
          << items.back().detail << ")\n";
  }
  if (tty) draw_progress_bar(err, "", selected.size(), selected.size(), std::string(28, ' '));
  ReproductionRun run;
  run.seed = o->seed;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (o->out_dir) {
    try {
      write_report(*o->out_dir, items, run);
    } catch (const std::exception& e) {
      err << "pushcert reproduce: cannot write the report to " << *o->out_dir << ": " << e.what() << "\n";
      return kExitFailure;
    }
  }
  const long failed = std::count_if(items.begin(), items.end(), [](const ItemResult& i) { return i.status == Status::kFailed; });
  const long reproduced =
      std::count_if(items.begin(), items.end(), [](const ItemResult& i) { return i.status == Status::kReproduced; });
  if (o->json) {
    out << reproduction_json(items, run);
  } else {
    for (const ItemResult& i : items)
      if (i.status != Status::kNotRun) out << i.id << ": " << reproduction::to_string(i.status) << " (" << i.detail << ")\n";
    out << reproduced << " reproduced, " << failed << " failed, " << (items.size() - selected.size())
        << " not run; report: " << (fs::path(*o->out_dir) / "report.html").string() << "\n";
  }
  return failed ? kExitFailure : kExitOk;
}

}  // namespace pushcert::cli
