#define BOOST_TEST_MODULE full_disk
#include <boost/test/unit_test.hpp>

// Output that cannot be written, tried as a user meets it: a disk that fills up while a
// command writes (a small tmpfs; mounting one needs root, as the tests run in CI) and an
// output folder that cannot exist (its parent is a regular file). Every command that
// writes files exits with 1 and a message naming the file and the system's reason, and
// leaves no half-written file: every file it left is complete (its JSON parses), and no
// temporary file remains.

#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;

fs::path scratch() { return pushcert::test::scratch("pushcert_full_disk_test"); }
Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }
const std::string kCases = PUSHCERT_CASES_DIR;

// A tmpfs of `kib` KiB at a fresh folder of the scratch folder, unmounted at the end.
class SmallDisk {
 public:
  SmallDisk(const std::string& name, int kib) : dir_(scratch() / name) {
    fs::create_directories(dir_);
    const std::string options = "size=" + std::to_string(kib) + "k";
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) == 0;
    if (!mounted_) why_ = std::strerror(errno);
  }
  ~SmallDisk() {
    if (mounted_) ::umount(dir_.c_str());
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string why_;
};

// Every file under `dir` complete: no temporary file, and every .json file parses.
void expect_nothing_half_written(const fs::path& dir) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    ++files;
    BOOST_TEST(e.path().extension() != ".tmp", e.path());
    if (e.path().extension() == ".json") {
      const std::string text = pushcert::test::slurp(e.path());
      BOOST_TEST(nlohmann::json::accept(text), e.path() << " is not complete JSON");
    }
  }
  BOOST_TEST_MESSAGE(dir << ": " << files << " complete files left");
}

struct Command {
  std::string name;
  std::string args;  // OUT stands for the output path
  int kib;           // a disk too small for the whole output
};

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"batch", "batch " + kCases + "/library -o OUT", 200},
      {"stable", "stable " + kCases + "/square.json " + kCases + "/triangle.json " + kCases + "/l_shape.json " +
                     kCases + "/offset_cof.json -o OUT",
       8},
      {"certify", "certify " + kCases + "/l_shape.json -o OUT", 4},
      {"map", "map " + kCases + "/square.json --contact bottom --grid 30 --translations 30 -o OUT", 4},
      {"generate", "generate OUT --parts 40 --seed 3", 16},
      {"plan", "plan " + kCases + "/scenes/gap.json --json --svg OUT/plan.svg", 4},
  };
  return list;
}

std::string with_output(const std::string& args, const std::string& out) {
  std::string s = args;
  s.replace(s.find("OUT"), 3, out);
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(AFullDiskStopsEachCommandWithNothingHalfWritten) {
  int tried = 0;
  for (const Command& c : commands()) {
    BOOST_TEST_CONTEXT(c.name) {
      SmallDisk disk(c.name, c.kib);
      if (!disk.mounted()) {
        // Visible in the log: without root this part of the test cannot run.
        BOOST_TEST_MESSAGE("cannot mount a tmpfs (" << disk.why() << "): the full-disk check of " << c.name
                                                    << " is not run");
        continue;
      }
      ++tried;
      const fs::path out = disk.dir() / "out";
      if (c.name == "plan") fs::create_directories(out);
      const Run r = run(with_output(c.args, out.string()));
      BOOST_TEST(r.code == 1, r.err);
      BOOST_TEST(r.err.find("No space left on device") != std::string::npos, r.err);
      BOOST_TEST(r.err.find(out.string()) != std::string::npos, r.err);
      expect_nothing_half_written(disk.dir());
    }
  }
  if (::geteuid() == 0) BOOST_TEST(tried == static_cast<int>(commands().size()));
}

BOOST_AUTO_TEST_CASE(AnOutputFolderThatCannotExistIsAnError) {
  // A regular file where the output folder's parent should be: no user can create the
  // folder, not even root.
  const fs::path blocker = scratch() / "a_file";
  { std::ofstream(blocker) << "not a folder\n"; }
  for (const Command& c : commands()) {
    BOOST_TEST_CONTEXT(c.name) {
      const fs::path out = blocker / "out";
      const Run r = run(with_output(c.args, out.string()));
      BOOST_TEST(r.code == 1, r.err);
      BOOST_TEST(r.err.find(blocker.string()) != std::string::npos, r.err);
      BOOST_TEST(r.err.find("Not a directory") != std::string::npos, r.err);
    }
  }
  BOOST_TEST(pushcert::test::slurp(blocker) == "not a folder\n");
}
