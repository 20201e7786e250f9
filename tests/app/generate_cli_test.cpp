#define BOOST_TEST_MODULE generate_cli
#include <boost/test/unit_test.hpp>

// `pushcert generate` as a user runs it: a seeded library written byte for byte the
// same twice, its mix printed, bad options refused with nothing written, and the
// library certified by `pushcert batch`.

#include <filesystem>

#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;
using pushcert::test::slurp;

fs::path scratch() { return pushcert::test::scratch("pushcert_generate_cli"); }

Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }

}  // namespace

BOOST_AUTO_TEST_CASE(OneSeedWritesTheSameLibraryTwice) {
  const fs::path a = scratch() / "a", b = scratch() / "b", c = scratch() / "c";
  const Run ra = run("generate " + a.string() + " --parts 40 --seed 9");
  BOOST_TEST(ra.code == 0, ra.err);
  BOOST_TEST(ra.out.find("40 parts written to " + a.string() + " (seed 9, 8 to 64 hull edges") == 0u, ra.out);
  BOOST_TEST(ra.out.find(" convex (") != std::string::npos);
  BOOST_TEST(ra.out.find("COF:") != std::string::npos);
  BOOST_TEST(run("generate " + b.string() + " --parts 40 --seed 9").code == 0);
  BOOST_TEST(run("generate " + c.string() + " --parts 10 --seed 10").code == 0);
  const auto files = pushcert::test::json_files(a);
  BOOST_TEST(files.size() == 40u);
  BOOST_TEST(files.front().filename() == "part_00000.json");
  BOOST_TEST(files.back().filename() == "part_00039.json");
  for (const fs::path& f : files) BOOST_TEST(slurp(f) == slurp(b / f.filename()), f);
  BOOST_TEST(slurp(a / "part_00000.json") != slurp(c / "part_00000.json"));
  // Fewer parts from the same seed are the first parts of the larger library.
  const fs::path d = scratch() / "d";
  BOOST_TEST(run("generate " + d.string() + " --parts 5 --seed 9").code == 0);
  BOOST_TEST(slurp(d / "part_00004.json") == slurp(a / "part_00004.json"));
}

BOOST_AUTO_TEST_CASE(BadOptionsAreRefusedAndNothingIsWritten) {
  const fs::path out = scratch() / "bad";
  for (const char* args : {"--parts 5", "--seed 1", "--parts 0 --seed 1", "--parts x --seed 1",
                           "--parts 5 --seed 1 --min-edges 3", "--parts 5 --seed 1 --max-edges 81",
                           "--parts 5 --seed 1 --min-edges 20 --max-edges 10",
                           "--parts 5 --seed 1 --convex-percent 101", "--parts 5 --seed -1", "--parts 5 --seed 1 --bogus"}) {
    const Run r = run("generate " + out.string() + " " + args);
    BOOST_TEST(r.code == 2, args);
    BOOST_TEST(!r.err.empty(), args);
    BOOST_TEST(!fs::exists(out), args);
  }
  const Run r = run("generate " + out.string() + " --parts 5 --seed 1 --max-edges 81");
  BOOST_TEST(r.err.find("--max-edges: at most 80 hull edges") != std::string::npos, r.err);
  // A folder that already holds case files is not written to (its files would join the
  // library); an empty one is.
  const fs::path used = scratch() / "used";
  BOOST_REQUIRE(run("generate " + used.string() + " --parts 3 --seed 1").code == 0);
  const Run again = run("generate " + used.string() + " --parts 2 --seed 1");
  BOOST_TEST(again.code == 2);
  BOOST_TEST(again.err.find("already holds case files") != std::string::npos, again.err);
  BOOST_TEST(pushcert::test::json_files(used).size() == 3u);
  fs::create_directories(scratch() / "empty");
  BOOST_TEST(run("generate " + (scratch() / "empty").string() + " --parts 2 --seed 1").code == 0);
}

BOOST_AUTO_TEST_CASE(TheBatchCertifiesAGeneratedLibrary) {
  const fs::path lib = scratch() / "small", out = scratch() / "small_out";
  BOOST_REQUIRE(run("generate " + lib.string() + " --parts 3 --seed 4 --min-edges 6 --max-edges 8").code == 0);
  const Run r = run("batch " + lib.string() + " -o " + out.string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out.find("3 parts: 3 certified (0 already done), 0 bad input") != std::string::npos, r.out);
  const std::string index = slurp(out / "index.html");
  BOOST_TEST(index.find("REJECTED") == std::string::npos);
  BOOST_TEST(fs::exists(out / "part_00002" / "report.html"));
}

// Part 28 of the benchmark's library (seed 2026): under valgrind, CGAL's 3-D hull in the
// positive span of one of its sets misbehaves (memcheck reports a freed list node read
// inside the quickhull). Run natively, and under AddressSanitizer in CI, it must be
// certified with every certificate accepted.
BOOST_AUTO_TEST_CASE(TheBenchmarkPartThatValgrindStopsAtIsCertified) {
  const fs::path lib = scratch() / "bench", one = scratch() / "bench_part_28", out = scratch() / "bench_part_28_out";
  BOOST_REQUIRE(run("generate " + lib.string() + " --parts 29 --seed 2026 --min-edges 8 --max-edges 64").code == 0);
  fs::create_directories(one);
  fs::copy_file(lib / "part_00028.json", one / "part_00028.json", fs::copy_options::overwrite_existing);
  const Run r = run("batch " + one.string() + " -o " + out.string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out.find("1 parts: 1 certified (0 already done), 0 bad input") != std::string::npos, r.out);
  BOOST_TEST(slurp(out / "index.html").find("REJECTED") == std::string::npos);
}
