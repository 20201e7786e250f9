#define BOOST_TEST_MODULE batch_parallel
#include <boost/test/unit_test.hpp>

// `pushcert batch` at scale: --jobs N writes the same bytes for any N, --shard K/N
// splits the library by index modulo N, and `pushcert merge` joins the shards into
// exactly what one unsharded run writes (run by hand and by GNU parallel).

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>
#include <algorithm>
#include <thread>

#include "reports/results_database.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;
using pushcert::test::slurp;

fs::path scratch() { return pushcert::test::scratch("pushcert_batch_parallel"); }

Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }

const std::string kLibrary = std::string(PUSHCERT_CASES_DIR) + "/library";

// Every row of every table of a results database, sorted: its content, whatever order
// the parts were written in (its bytes depend on that order).
std::string database_rows(const fs::path& file) {
  std::string dump;
  for (const char* table : {"meta", "parts", "contacts", "contact_sets", "set_members"}) {
    const pushcert::QueryResult r = pushcert::query_results(file.string(), std::string("SELECT * FROM ") + table, {});
    std::vector<std::string> rows;
    for (const auto& row : r.rows) {
      std::string line = table;
      for (const pushcert::QueryValue& v : row)
        line += "|" + (v.type == pushcert::QueryValue::Type::kNull ? std::string("NULL") : v.text);
      rows.push_back(line);
    }
    std::sort(rows.begin(), rows.end());
    for (const std::string& line : rows) dump += line + "\n";
  }
  return dump;
}

// Whether the results database in `out` (if any yet) holds whole parts only: each part
// it records has its summary.json, and as many sets as its folder has certificates.
// Returns how many parts it records.
std::size_t database_is_whole(const fs::path& out) {
  if (!fs::exists(out / "library.sqlite")) return 0;
  const pushcert::QueryResult r = pushcert::query_results(
      (out / "library.sqlite").string(),
      "SELECT p.part, (SELECT count(*) FROM contact_sets s WHERE s.part = p.part) FROM parts p WHERE status <> 'bad_input'",
      {});
  for (const auto& row : r.rows) {
    const fs::path dir = out / row[0].text;
    std::size_t certificates = 0;
    if (fs::exists(dir))
      for (const auto& e : fs::directory_iterator(dir))
        certificates += e.path().filename().string().size() > 10 &&
                        e.path().filename().string().rfind(".cert.json") == e.path().filename().string().size() - 10;
    BOOST_TEST(fs::exists(dir / "summary.json"), row[0].text);
    BOOST_TEST(std::to_string(certificates) == row[1].text, row[0].text);
  }
  return r.rows.size();
}

// Every regular file under `dir`, by relative path, with its bytes; the shard records
// (top-level shard-K-of-N.json and .sqlite) left out if `without_shard_records`. The
// lock files (.pushcert*.lock, which name the last holder if it was killed) are not
// outputs; a results database is compared by its rows.
std::map<std::string, std::string> tree(const fs::path& dir, bool without_shard_records = false) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), dir);
    if (rel.parent_path().empty() && rel.string().rfind(".pushcert", 0) == 0 && rel.extension() == ".lock") continue;
    if (rel.extension() == ".sqlite") {
      if (!(without_shard_records && rel.string().rfind("shard-", 0) == 0))
        files[rel.string() + " (rows)"] = database_rows(e.path());
      continue;
    }
    if (without_shard_records && rel.parent_path().empty() && rel.string().rfind("shard-", 0) == 0) continue;
    files[rel.string()] = slurp(e.path());
  }
  return files;
}

// Asserts that two output trees hold the same files with the same bytes.
void same_tree(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b,
               const std::string& what) {
  BOOST_TEST(a.size() == b.size(), what << ": " << a.size() << " files against " << b.size());
  for (const auto& [name, bytes] : a) {
    const auto it = b.find(name);
    if (it == b.end()) {
      BOOST_TEST(false, what << ": " << name << " is missing");
      continue;
    }
    BOOST_TEST((it->second == bytes), what << ": " << name << " differs");
  }
  for (const auto& [name, bytes] : b)
    if (!a.count(name)) BOOST_TEST(false, what << ": " << name << " is extra");
}

// The reference: the bundled library in one run with one worker, and its log.
struct Reference {
  std::map<std::string, std::string> files;
  std::string log;
};

const Reference& reference() {
  static const Reference ref = [] {
    const fs::path out = scratch() / "single";
    const Run r = run("batch " + kLibrary + " -o " + out.string() + " --jobs 1");
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    return Reference{tree(out), r.err};
  }();
  return ref;
}

const std::map<std::string, std::string>& single_run() { return reference().files; }

}  // namespace

// ---------------------------------------------------------------- one run per folder

namespace {

// Runs each of `commands` (arguments of pushcert) at the same moment, each with its
// own output files in a folder of `where`, and waits for all; their Runs in order.
std::vector<Run> run_together(const std::vector<std::string>& commands, const fs::path& where) {
  std::string script;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const fs::path d = where / ("run" + std::to_string(i));
    fs::create_directories(d);
    script += "(" + std::string(PUSHCERT_BINARY) + " " + commands[i] + " >" + (d / "out").string() + " 2>" +
              (d / "err").string() + " </dev/null; echo $? >" + (d / "rc").string() + ") & ";
  }
  script += "wait";
  const int status = std::system(("sh -c '" + script + "'").c_str());
  BOOST_TEST_REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  std::vector<Run> runs;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const fs::path d = where / ("run" + std::to_string(i));
    runs.push_back(Run{std::stoi(slurp(d / "rc")), slurp(d / "out"), slurp(d / "err")});
  }
  return runs;
}

// Waits until the lock file `file` names `pid` (the run has taken its claim), or the
// run has ended; true in the first case.
bool wait_for_claim(const fs::path& file, pid_t pid) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < give_up && pushcert::test::still_running(pid)) {
    if (slurp(file).rfind(std::to_string(pid) + " ", 0) == 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// Kills a run with SIGKILL and waits until the kernel has let go of its lock on
// `lock_file` (its workers die with it, a moment later).
void kill_and_wait_for_release(pid_t pid, const fs::path& lock_file) {
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < give_up) {
    const int fd = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 && errno == ENOENT) return;  // killed before it made the lock file
    const bool free = fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    if (fd >= 0) ::close(fd);
    if (free) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  BOOST_TEST(false, lock_file << " is still held a minute after its run was killed");
}

// A checker that starts only after `seconds`: a run using it holds its claim while the
// test looks (the real checker then does the work).
fs::path slow_checker(double seconds) {
  const fs::path p = scratch() / "slow_checker.sh";
  const fs::path real = fs::path(PUSHCERT_BINARY).parent_path() / "pushcert-check";
  std::ofstream(p) << "#!/bin/sh\nsleep " << seconds << "\nexec " << real.string() << " \"$@\"\n";
  fs::permissions(p, fs::perms::owner_all);
  return p;
}

// A generated library of 150 parts (a run of it takes a few seconds), and one run of it.
const fs::path& generated_library() {
  static const fs::path lib = [] {
    const fs::path dir = scratch() / "generated";
    const Run g = run("generate " + dir.string() + " --parts 150 --seed 28");
    BOOST_TEST_REQUIRE(g.code == 0, g.err);
    return dir;
  }();
  return lib;
}

const std::map<std::string, std::string>& generated_single_run() {
  static const std::map<std::string, std::string> files = [] {
    const fs::path out = scratch() / "generated_single";
    const Run r = run("batch " + generated_library().string() + " -o " + out.string());
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    return tree(out);
  }();
  return files;
}

}  // namespace



BOOST_AUTO_TEST_CASE(EveryOutputByteIsTheSameForOneAndTwoJobs) {
  const std::map<std::string, std::string>& one = single_run();
  BOOST_TEST(one.count("index.html") == 1u);
  BOOST_TEST(one.size() > 24u * 3);  // 24 parts with a report, a summary and certificates each
  const fs::path out = scratch() / "two_jobs";
  const Run two = run("batch " + kLibrary + " -o " + out.string() + " --jobs 2");
  BOOST_TEST_REQUIRE(two.code == 0, two.err);
  same_tree(one, tree(out), "--jobs 2 against --jobs 1");
  // The log (stderr is no terminal here) lists the parts in order, whatever finished first.
  BOOST_TEST(two.err == reference().log);
  BOOST_TEST(two.err.find("[1/24] bar_10x1\n[2/24] c_shape\n") == 0u, two.err);
}

BOOST_AUTO_TEST_CASE(FourShardsMergeIntoTheSingleRun) {
  std::string shards;
  for (int k = 0; k < 4; ++k) {
    const fs::path out = scratch() / ("shard" + std::to_string(k));
    const Run r = run("batch " + kLibrary + " -o " + out.string() + " --shard " + std::to_string(k) + "/4");
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    BOOST_TEST(r.out.find("shard " + std::to_string(k) + "/4: 6 of 24 parts: 6 certified") == 0u, r.out);
    BOOST_TEST(fs::exists(out / ("shard-" + std::to_string(k) + "-of-4.json")));
    BOOST_TEST(!fs::exists(out / "index.html"));  // a shard writes no index of its own
    shards += " " + out.string();
  }
  // Shard 1 holds the files of index 1, 5, 9, ...: c_shape is the second file by name.
  BOOST_TEST(fs::exists(scratch() / "shard1" / "c_shape" / "summary.json"));
  BOOST_TEST(!fs::exists(scratch() / "shard0" / "c_shape"));
  const fs::path merged = scratch() / "merged";
  const Run m = run("merge" + shards + " -o " + merged.string());
  BOOST_TEST_REQUIRE(m.code == 0, m.err);
  BOOST_TEST(m.out.find("4 shards merged: 24 parts: 24 certified, 0 bad input") == 0u, m.out);
  same_tree(single_run(), tree(merged), "4 shards merged");
}

// The Slurm way: every shard writes into the same folder, merged in place.
BOOST_AUTO_TEST_CASE(ShardsInOneFolderMergeInPlace) {
  const fs::path out = scratch() / "one_folder";
  for (int k : {2, 0, 1}) {
    const Run r = run("batch " + kLibrary + " -o " + out.string() + " --shard " + std::to_string(k) + "/3 --jobs 1");
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
  }
  const Run m = run("merge " + out.string() + " -o " + out.string());
  BOOST_TEST_REQUIRE(m.code == 0, m.err);
  same_tree(single_run(), tree(out, true), "3 shards in one folder");
}

BOOST_AUTO_TEST_CASE(FourShardsRunByGnuParallel) {
  BOOST_TEST_REQUIRE(std::system("parallel --version >/dev/null 2>&1") == 0,
                     "GNU parallel is not installed (app/quickstart.sh installs the Debian package parallel)");
  const fs::path out = scratch() / "gnu_parallel";
  const std::string cmd = "parallel --will-cite --halt now,fail=1 " + std::string(PUSHCERT_BINARY) + " batch " +
                          kLibrary + " -o " + out.string() + "/shard{} --shard {}/4 --jobs 1 ::: 0 1 2 3 >" +
                          (scratch() / "parallel.out").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  BOOST_TEST_REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0), slurp(scratch() / "parallel.out"));
  const Run m = run("merge " + out.string() + "/shard3 " + out.string() + "/shard1 " + out.string() + "/shard0 " +
                    out.string() + "/shard2 -o " + out.string() + "/merged");
  BOOST_TEST_REQUIRE(m.code == 0, m.err);
  same_tree(single_run(), tree(out / "merged"), "GNU parallel shards merged");
}

// Each shard resumes on its own: a finished part is not redone, a missing summary is.
BOOST_AUTO_TEST_CASE(AShardResumes) {
  const fs::path out = scratch() / "resume";
  const std::string args = "batch " + kLibrary + " -o " + out.string() + " --shard 1/2";
  const Run first = run(args);
  BOOST_TEST_REQUIRE(first.code == 0, first.err);
  BOOST_TEST(first.out.find("shard 1/2: 12 of 24 parts: 12 certified (0 already done)") == 0u, first.out);
  const auto stamp = fs::last_write_time(out / "c_shape" / "report.html");
  BOOST_TEST(!fs::exists(out / "comb"));  // comb (index 2) is shard 0's
  fs::remove(out / "corners_no_pure_force" / "summary.json");
  const Run again = run(args);
  BOOST_TEST(again.out.find("12 certified (11 already done)") != std::string::npos, again.out);
  BOOST_TEST((fs::last_write_time(out / "c_shape" / "report.html") == stamp));
  BOOST_TEST(fs::exists(out / "corners_no_pure_force" / "summary.json"));
}

// SIGKILL at seeded moments of a run, five times, each time resuming what the last
// one left: no completed part is lost, no half-written file stays behind, and the
// finished tree is byte for byte the uninterrupted run's.
BOOST_AUTO_TEST_CASE(AKilledBatchResumesToTheSameOutputs) {
  const std::map<std::string, std::string>& whole = single_run();
  const fs::path out = scratch() / "killed";
  const std::string binary = PUSHCERT_BINARY;
  // How long an uninterrupted run takes here, to spread the kills over it.
  const auto t0 = std::chrono::steady_clock::now();
  BOOST_TEST_REQUIRE(run("batch " + kLibrary + " -o " + (scratch() / "timed").string()).code == 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::mt19937 rng(20261217);
  auto parts_done = [&] {
    std::size_t n = 0;
    if (fs::exists(out))
      for (const auto& e : fs::directory_iterator(out)) n += fs::exists(e.path() / "summary.json");
    return n;
  };
  int killed = 0, midway = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const double left = 1.0 - static_cast<double>(parts_done()) / 24.0;
    const pid_t pid = pushcert::test::spawn_quietly({binary, "batch", kLibrary, "-o", out.string()});
    BOOST_TEST_REQUIRE(pid > 0);
    if (trial % 2 == 0) {
      // Right after the run has finished one more part, so that some kills come with
      // parts done and parts left however fast or slow the machine is at the moment.
      const std::size_t before = parts_done();
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(10 * seconds + 10);
      while (parts_done() == before && pushcert::test::still_running(pid) &&
             std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      const double at = std::uniform_real_distribution<double>(0.0, 0.5)(rng) * seconds / 24.0;
      std::this_thread::sleep_for(std::chrono::duration<double>(at));
    } else {
      // Somewhere in the part of a whole run that is left to do.
      const double at = std::uniform_real_distribution<double>(0.1, 0.8)(rng) * left * seconds;
      std::this_thread::sleep_for(std::chrono::duration<double>(at));
    }
    const bool finished = !pushcert::test::still_running(pid);
    kill_and_wait_for_release(pid, out / ".pushcert.lock");
    if (!finished) ++killed;
    // Killed at any moment, the database holds whole parts, as many as are done or fewer.
    BOOST_TEST(database_is_whole(out) <= parts_done());
    const std::size_t done = parts_done();
    if (done > 0 && done < 24) ++midway;
  }
  BOOST_TEST(killed >= 3);
  BOOST_TEST(midway >= 1);  // some kill came with parts done and parts left
  // Parts done before the last kill are kept; the rest are done now.
  const Run last = run("batch " + kLibrary + " -o " + out.string());
  BOOST_TEST_REQUIRE(last.code == 0, last.err);
  BOOST_TEST(last.out.find("24 parts: 24 certified (") == 0u, last.out);
  BOOST_TEST_MESSAGE("killed " << killed << " times, " << midway << " midway; the last run: " << last.out);
  same_tree(whole, tree(out), "killed five times and resumed");
}

BOOST_AUTO_TEST_CASE(BadShardAndJobArgumentsAreRejected) {
  const fs::path out = scratch() / "bad_args";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"--shard 4/4", "--shard '4/4': K must be below N (the 4 shards are 0 to 3)"},
      {"--shard 5/4", "K must be below N"},
      {"--shard 0/0", "--shard '0/0': N, the number of shards, must be at least 1"},
      {"--shard x/4", "--shard 'x/4': expected K/N, two whole numbers"},
      {"--shard 1", "expected K/N"},
      {"--shard 1/2/3", "expected K/N"},
      {"--shard -1/4", "expected K/N"},
      {"--shard 1/", "expected K/N"},
      {"--jobs 0", "--jobs '0': expected a whole number from 1 to 1024"},
      {"--jobs two", "--jobs 'two'"},
      {"--jobs 2.5", "--jobs '2.5'"},
      {"--check-timeout 0", "--check-timeout '0': expected a number of seconds above 0"},
      {"--check-timeout soon", "--check-timeout 'soon'"},
  };
  for (const Case& c : cases) {
    const Run r = run("batch " + kLibrary + " -o " + out.string() + " " + c.args);
    BOOST_TEST(r.code == 2, c.args);
    BOOST_TEST(r.err.find("pushcert batch: ") == 0u, c.args << ": " << r.err);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.args << ": " << r.err);
  }
  BOOST_TEST(!fs::exists(out));  // nothing written
}

namespace {

// Shard outputs of a small library (three parts) for the merge's error cases.
fs::path small_library() {
  const fs::path lib = scratch() / "small_lib";
  if (!fs::exists(lib)) {
    fs::create_directories(lib);
    for (const char* name : {"square.json", "frictionless.json", "offset_cof.json"})
      fs::copy_file(fs::path(PUSHCERT_CASES_DIR) / name, lib / name);
  }
  return lib;
}

fs::path shard_of_small(const std::string& name, const std::string& shard) {
  const fs::path out = scratch() / "merge_errors" / name;
  const Run r = run("batch " + small_library().string() + " -o " + out.string() + " --shard " + shard);
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  return out;
}

void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = slurp(file);
  const std::size_t at = text.find(from);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, from << " not in " << file);
  text.replace(at, from.size(), to);
  std::ofstream(file, std::ios::binary) << text;
}

}  // namespace

BOOST_AUTO_TEST_CASE(InconsistentShardsAreNotMerged) {
  const fs::path a0 = shard_of_small("a0", "0/2"), a1 = shard_of_small("a1", "1/2");
  const fs::path b0 = shard_of_small("b0", "0/3");
  const fs::path again0 = shard_of_small("again0", "0/2");
  const fs::path out = scratch() / "merge_errors" / "out";
  struct Case {
    std::string what, args, message;
  };
  std::vector<Case> cases = {
      {"a missing shard", a0.string(), "shard 1/2 is missing"},
      {"a shard twice", a0.string() + " " + again0.string() + " " + a1.string(), "shard 0/2 is given twice"},
      {"a folder twice", a0.string() + " " + a0.string() + " " + a1.string(), a0.string() + ": given twice"},
      {"shards of different splits", a0.string() + " " + a1.string() + " " + b0.string(),
       "inconsistent shards: " + (b0 / "shard-0-of-3.json").string() + " is shard 0/3 of 3 parts"},
      {"no shard record", small_library().string() + " " + a1.string(), "holds no shard record"},
      {"not a folder", (scratch() / "nowhere").string(), "not a folder"},
  };
  for (const Case& c : cases) {
    const Run r = run("merge " + c.args + " -o " + out.string());
    BOOST_TEST(r.code == 2, c.what);
    BOOST_TEST(r.err.find("pushcert merge: ") == 0u, c.what << ": " << r.err);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.what << ": " << r.err);
  }
  BOOST_TEST(run("merge -o " + out.string()).code == 2);
  BOOST_TEST(run("merge " + a0.string()).code == 2);
  BOOST_TEST(!fs::exists(out));

  // A library run with another DIR spelling, a part in two shards, a record renamed.
  const fs::path other = shard_of_small("other", "1/2");
  replace_in(other / "shard-1-of-2.json", "small_lib\"", "small_lib/\"");
  Run r = run("merge " + a0.string() + " " + other.string() + " -o " + out.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("is of library") != std::string::npos, r.err);
  // Sorted: frictionless (0), offset_cof (1), square (2); shard 1/2 is offset_cof alone.
  const fs::path dup = shard_of_small("dup", "1/2");
  replace_in(dup / "shard-1-of-2.json", "\"part\": \"offset_cof\"", "\"part\": \"frictionless\"");
  r = run("merge " + a0.string() + " " + dup.string() + " -o " + out.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("duplicate part \"frictionless\"") != std::string::npos, r.err);
  const fs::path renamed = shard_of_small("renamed", "1/2");
  fs::rename(renamed / "shard-1-of-2.json", renamed / "shard-0-of-2.json");
  r = run("merge " + a1.string() + " " + renamed.string() + " -o " + out.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("which its name does not say") != std::string::npos, r.err);
  // A shard whose part folder lost its summary (changed after it ran).
  const fs::path broken = shard_of_small("broken", "1/2");
  fs::remove(broken / "offset_cof" / "summary.json");
  r = run("merge " + a0.string() + " " + broken.string() + " -o " + out.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("has no") != std::string::npos, r.err);
  BOOST_TEST(!fs::exists(out));

  // The consistent pair merges.
  r = run("merge " + a1.string() + " " + a0.string() + " -o " + out.string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(fs::exists(out / "index.html"));
  BOOST_TEST(fs::exists(out / "square" / "report.html"));
}

// Two batches started together on one folder: one runs, the other is refused at once
// (exit 2, naming the folder and the holder's pid), and the folder holds exactly what
// one run writes. Before the claim, the second run read files that the first was
// writing, and reported a valid certificate as rejected.
BOOST_AUTO_TEST_CASE(TwoBatchesOnOneFolderOneRunsTheOtherIsRefused) {
  const fs::path out = scratch() / "two_at_once";
  const std::string args = "batch " + generated_library().string() + " -o " + out.string();
  const std::vector<Run> runs = run_together({args, args}, scratch() / "two_at_once_logs");
  const int winner = runs[0].code == 0 ? 0 : 1, loser = 1 - winner;
  BOOST_TEST(runs[winner].code == 0, runs[winner].err);
  BOOST_TEST(runs[winner].out.find("150 parts: 150 certified (0 already done)") == 0u, runs[winner].out);
  BOOST_TEST(runs[loser].code == 2, runs[loser].err);
  BOOST_TEST(runs[loser].out.empty());
  BOOST_TEST(runs[loser].err.find("pushcert: error: " + out.string() + " is in use by another pushcert run (pid ") ==
                 0u,
             runs[loser].err);
  BOOST_TEST(runs[loser].err.find(", batch); a folder takes one run at a time") != std::string::npos,
             runs[loser].err);
  same_tree(generated_single_run(), tree(out), "two batches started together");
  BOOST_TEST(slurp(out / ".pushcert.lock").empty());  // a clean end names no holder
}

// A run that holds the folder is named by its pid, and a shard of the folder is
// refused too; killed with SIGKILL, it lets go of the folder (the kernel releases the
// lock, its workers die with it), and the next run resumes what it left.
BOOST_AUTO_TEST_CASE(AKilledHolderReleasesTheFolderAndTheRerunResumes) {
  const fs::path out = scratch() / "held", lock = out / ".pushcert.lock";
  const pid_t pid = pushcert::test::spawn_quietly(
      {PUSHCERT_BINARY, "batch", generated_library().string(), "-o", out.string()});
  BOOST_TEST_REQUIRE(pid > 0);
  BOOST_TEST_REQUIRE(wait_for_claim(lock, pid));
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out / "part_00000" / "summary.json") && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const Run refused = run("batch " + generated_library().string() + " -o " + out.string());
  const Run shard = run("batch " + generated_library().string() + " -o " + out.string() + " --shard 0/2");
  const bool held_throughout = pushcert::test::still_running(pid);
  kill_and_wait_for_release(pid, lock);
  BOOST_TEST_REQUIRE(held_throughout, "the run ended before the test could look; make the library bigger");
  for (const Run& r : {refused, shard}) {
    BOOST_TEST(r.code == 2, r.err);
    BOOST_TEST(r.err.find(out.string() + " is in use by another pushcert run (pid " + std::to_string(pid) +
                          ", batch)") != std::string::npos,
               r.err);
  }
  BOOST_TEST(!fs::exists(out / "shard-0-of-2.json"));
  const Run again = run("batch " + generated_library().string() + " -o " + out.string());
  BOOST_TEST_REQUIRE(again.code == 0, again.err);
  BOOST_TEST(again.out.find("150 parts: 150 certified (") == 0u, again.out);
  BOOST_TEST(again.out.find("(0 already done)") == std::string::npos, again.out);  // it resumed
  BOOST_TEST_MESSAGE("the rerun: " << again.out);
  same_tree(generated_single_run(), tree(out), "killed while holding the folder, then resumed");
  for (const auto& e : fs::recursive_directory_iterator(out)) BOOST_TEST(e.path().extension() != ".tmp", e.path());
}

// Four shards started together into one folder (array tasks writing a shared folder)
// all run, and the merged folder is the single run's. While a shard runs, the same
// shard again, a shard of another split, a whole-folder batch and a merge of the folder
// are refused, naming it; another shard of its split runs beside it.
BOOST_AUTO_TEST_CASE(FourShardsIntoOneFolderAtOnceAndWhatTheyRefuse) {
  const fs::path out = scratch() / "four_at_once";
  std::vector<std::string> shards;
  for (int k = 0; k < 4; ++k)
    shards.push_back("batch " + kLibrary + " -o " + out.string() + " --shard " + std::to_string(k) + "/4 --jobs 1");
  const std::vector<Run> runs = run_together(shards, scratch() / "four_at_once_logs");
  for (int k = 0; k < 4; ++k) BOOST_TEST(runs[k].code == 0, "shard " << k << ": " << runs[k].err);
  const Run m = run("merge " + out.string() + " -o " + out.string());
  BOOST_TEST_REQUIRE(m.code == 0, m.err);
  same_tree(single_run(), tree(out, true), "4 shards at once into one folder");

  const fs::path busy = scratch() / "busy_shard", lock = busy / ".pushcert-shard-1-of-4.lock";
  const pid_t pid = pushcert::test::spawn_quietly({PUSHCERT_BINARY, "batch", kLibrary, "-o", busy.string(), "--shard",
                                                   "1/4", "--jobs", "1", "--checker", slow_checker(60).string()});
  BOOST_TEST_REQUIRE(pid > 0);
  BOOST_TEST_REQUIRE(wait_for_claim(lock, pid));
  const std::string holder = "(pid " + std::to_string(pid) + ", batch --shard 1/4)";
  const Run same = run("batch " + kLibrary + " -o " + busy.string() + " --shard 1/4");
  const Run other_split = run("batch " + kLibrary + " -o " + busy.string() + " --shard 0/3");
  const Run whole = run("batch " + kLibrary + " -o " + busy.string());
  const Run merge = run("merge " + busy.string() + " -o " + (scratch() / "busy_merged").string());
  const Run neighbour = run("batch " + kLibrary + " -o " + busy.string() + " --shard 2/4 --jobs 1");
  BOOST_TEST(pushcert::test::still_running(pid));
  kill_and_wait_for_release(pid, lock);
  BOOST_TEST(same.code == 2, same.err);
  BOOST_TEST(same.err.find("shard 1/4 of " + busy.string() + " is being run by another pushcert run " + holder) !=
                 std::string::npos,
             same.err);
  BOOST_TEST(other_split.code == 2, other_split.err);
  BOOST_TEST(other_split.err.find("holds a shard of another split of the library " + holder) != std::string::npos,
             other_split.err);
  BOOST_TEST(whole.code == 2, whole.err);
  BOOST_TEST(whole.err.find(busy.string() + " is in use by another pushcert run " + holder) != std::string::npos,
             whole.err);
  BOOST_TEST(merge.code == 2, merge.err);
  BOOST_TEST(merge.err.find("pushcert merge: " + busy.string() + " is in use by another pushcert run " + holder) ==
                 0u,
             merge.err);
  BOOST_TEST(!fs::exists(scratch() / "busy_merged" / "index.html"));
  BOOST_TEST(neighbour.code == 0, neighbour.err);  // the same split shares the folder
  const Run resumed = run("batch " + kLibrary + " -o " + busy.string() + " --shard 1/4");
  BOOST_TEST(resumed.code == 0, resumed.err);
  BOOST_TEST(resumed.out.find("shard 1/4: 6 of 24 parts: 6 certified (") == 0u, resumed.out);
}
