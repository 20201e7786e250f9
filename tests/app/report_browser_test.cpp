#define BOOST_TEST_MODULE report_browser
#include <boost/test/unit_test.hpp>

// The reports as a person sees them: Debian's chromium loads a part report and the
// batch index headless, dumps the DOM it built and takes screenshots. (The README's
// set-up installs chromium.)

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::slurp;

fs::path scratch() { return pushcert::test::scratch("pushcert_browser"); }

int sh(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string chromium(const std::string& flags, const fs::path& page) {
  return "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
         "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
         (scratch() / "profile").string() + " " + flags + " file://" + page.string();
}

struct Library {
  fs::path out = scratch() / "out";
  Library() {
    const fs::path lib = scratch() / "lib";
    fs::create_directories(lib);
    fs::copy_file(fs::path(PUSHCERT_CASES_DIR) / "square.json", lib / "square.json", fs::copy_options::overwrite_existing);
    fs::copy_file(fs::path(PUSHCERT_CASES_DIR) / "library" / "l_long.json", lib / "l_long.json",
                  fs::copy_options::overwrite_existing);
    BOOST_REQUIRE(sh(std::string(PUSHCERT_BINARY) + " batch " + lib.string() + " -o " + out.string() + " >/dev/null 2>&1") == 0);
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(ChromiumIsInstalled) {
  BOOST_TEST(sh("command -v chromium >/dev/null") == 0, "chromium is missing: run the README's first command");
}

BOOST_FIXTURE_TEST_CASE(TheBrowserBuildsTheReportWithItsFigures, Library) {
  const fs::path dom = scratch() / "report.dom";
  BOOST_REQUIRE(sh(chromium("--dump-dom", out / "square" / "report.html") + " >" + dom.string() + " 2>/dev/null") == 0);
  const std::string text = slurp(dom);
  BOOST_TEST(text.find("<svg") != std::string::npos);                   // inline SVG parsed as SVG
  BOOST_TEST(text.find("class=\"ccw-region\"") != std::string::npos);  // the Stable figure
  BOOST_TEST(text.find("class=\"witness\"") != std::string::npos);     // the sphere plot
  BOOST_TEST(text.find("Small-time locally controllable") != std::string::npos);
  BOOST_TEST(text.find("all 4 claims established") != std::string::npos);
}

BOOST_FIXTURE_TEST_CASE(ScreenshotsOfTheReportAndTheIndexShowContent, Library) {
  for (const char* page : {"square/report.html", "index.html"}) {
    BOOST_TEST_CONTEXT("page " << page) {
      const fs::path png = scratch() / (std::string(page).substr(0, 6) + ".png");
      BOOST_REQUIRE(sh(chromium("--window-size=1200,1600 --screenshot=" + png.string(), out / page) + " >/dev/null 2>&1") == 0);
      const std::string bytes = slurp(png);
      BOOST_TEST(bytes.substr(1, 3) == "PNG");
      // A blank page of this size compresses to a few kilobytes; text, tables and
      // figures make it far larger.
      BOOST_TEST(bytes.size() > 40000u, "screenshot of " << bytes.size() << " bytes");
    }
  }
}
