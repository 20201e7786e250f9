#define BOOST_TEST_MODULE include_graph
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

// The layout of the sources against the libraries CMake builds from them:
//  - every library's sources lie in one folder, and every source file of geometry/,
//    analysis/, reports/ and app/ lies in the folder of some library (or executable);
//  - every #include "..." names a file of the project;
//  - a file includes only headers of its own library or of libraries that its library
//    links, directly or not (the order written in the top-level CMakeLists.txt);
//  - no include loop: with a header and its .cpp taken as one unit, the units and their
//    includes form an acyclic graph.
// The libraries, folders and direct dependencies are read from a file that CMake writes
// from the targets' own properties (tests/CMakeLists.txt), so nothing here restates them.

namespace fs = std::filesystem;

namespace {

struct Library {
  std::string name;
  std::string folder;  // relative to the project root
  std::vector<std::string> deps;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string relative_to_root(const fs::path& p) {
  return fs::relative(fs::weakly_canonical(p), fs::weakly_canonical(PUSHCERT_SOURCE_DIR)).generic_string();
}

// Reads lines "name|source dir|source;source;...|dep;dep;..." (the generated graph).
std::vector<Library> read_libraries(std::vector<std::string>* errors) {
  std::ifstream in(PUSHCERT_LIBRARY_GRAPH);
  BOOST_REQUIRE_MESSAGE(in, "cannot read " << PUSHCERT_LIBRARY_GRAPH);
  std::vector<Library> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line + "|", '|');
    BOOST_REQUIRE_MESSAGE(f.size() >= 3, "malformed line in the library graph: " << line);
    Library lib;
    lib.name = f[0];
    if (f.size() > 3) lib.deps = split(f[3], ';');
    std::set<std::string> folders;
    for (const std::string& src : split(f[2], ';')) {
      fs::path p(src);
      if (p.is_relative()) p = fs::path(f[1]) / p;
      folders.insert(relative_to_root(p.parent_path()));
    }
    if (folders.size() != 1) {
      errors->push_back(lib.name + ": sources in " + std::to_string(folders.size()) + " folders, not one");
      continue;
    }
    lib.folder = *folders.begin();
    out.push_back(lib);
  }
  return out;
}

// The libraries that `name` reaches through its dependencies, itself included.
std::set<std::string> reach(const std::map<std::string, Library>& libs, const std::string& name) {
  std::set<std::string> seen;
  std::vector<std::string> todo{name};
  while (!todo.empty()) {
    const std::string n = todo.back();
    todo.pop_back();
    if (!seen.insert(n).second) continue;
    const auto it = libs.find(n);
    if (it != libs.end())
      for (const std::string& d : it->second.deps) todo.push_back(d);
  }
  return seen;
}

// The name in a line `#include "name"` (spaces allowed around `#`), or empty.
std::string quoted_include(const std::string& line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return "";
  i = line.find_first_not_of(" \t", i + 1);
  const std::string kInclude = "include";
  if (i == std::string::npos || line.compare(i, kInclude.size(), kInclude) != 0) return "";
  i = line.find_first_not_of(" \t", i + kInclude.size());
  if (i == std::string::npos || line[i] != '"') return "";
  const std::size_t end = line.find('"', i + 1);
  return end == std::string::npos ? "" : line.substr(i + 1, end - i - 1);
}

// The quoted include lines of a file, as written.
std::vector<std::string> quoted_includes(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    const std::string name = quoted_include(line);
    if (!name.empty()) out.push_back(name);
  }
  return out;
}

// Include edges of the tree: file (relative path) -> included files (relative paths).
using IncludeGraph = std::map<std::string, std::vector<std::string>>;

// Every .h and .cpp below the given top-level folders, with its includes resolved as the
// compiler does for quoted includes (the including file's folder first, then the project
// root). Unresolved includes are reported in *errors.
IncludeGraph scan(const std::vector<std::string>& tops, std::vector<std::string>* errors) {
  const fs::path root(PUSHCERT_SOURCE_DIR);
  IncludeGraph graph;
  for (const std::string& top : tops)
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      const std::string file = relative_to_root(e.path());
      std::vector<std::string>& edges = graph[file];
      for (const std::string& inc : quoted_includes(e.path())) {
        const fs::path local = e.path().parent_path() / inc;
        if (fs::is_regular_file(local)) {
          edges.push_back(relative_to_root(local));
        } else if (fs::is_regular_file(root / inc)) {
          edges.push_back(relative_to_root(root / inc));
        } else {
          errors->push_back(file + " includes \"" + inc + "\", which is not a file of the project");
        }
      }
    }
  return graph;
}

std::string joined(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

std::string folder_of(const std::string& file) { return fs::path(file).parent_path().generic_string(); }

// Files outside every library's folder, and includes that cross the dependency order.
// A folder may hold several targets (app/check/: the checker's library and its program
// built on it): a file there may include what any of them reaches, and a header there
// counts as reached when any of them is.
std::vector<std::string> layering_violations(const IncludeGraph& graph, const std::vector<Library>& libraries) {
  std::map<std::string, Library> by_name;
  std::map<std::string, std::vector<std::string>> owners;  // folder -> its libraries
  for (const Library& lib : libraries) {
    by_name[lib.name] = lib;
    owners[lib.folder].push_back(lib.name);
  }
  std::vector<std::string> out;
  for (const auto& [file, edges] : graph) {
    const auto from = owners.find(folder_of(file));
    if (from == owners.end()) {
      out.push_back(file + " lies in " + folder_of(file) + ", the folder of no library");
      continue;
    }
    std::set<std::string> allowed;
    for (const std::string& name : from->second) {
      const std::set<std::string> r = reach(by_name, name);
      allowed.insert(r.begin(), r.end());
    }
    const std::string from_name = joined(from->second, ", ");
    for (const std::string& inc : edges) {
      const auto to = owners.find(folder_of(inc));
      const bool reached = to != owners.end() && std::any_of(to->second.begin(), to->second.end(),
                                                             [&](const std::string& n) { return allowed.count(n) > 0; });
      if (!reached)
        out.push_back(file + " (" + from_name + ") includes " + inc + " (" +
                      (to == owners.end() ? std::string("no library") : joined(to->second, ", ")) + "), which " +
                      from_name + " does not link");
    }
  }
  return out;
}

// A header and its implementation file are one unit: the path without its extension.
std::string unit_of(const std::string& file) { return (fs::path(file).parent_path() / fs::path(file).stem()).generic_string(); }

// One include loop among the units of the graph, as the list of units around it
// (first unit repeated at the end), or empty if there is none.
std::vector<std::string> find_loop(const IncludeGraph& graph) {
  std::map<std::string, std::set<std::string>> units;
  for (const auto& [file, edges] : graph) {
    std::set<std::string>& out = units[unit_of(file)];
    for (const std::string& inc : edges)
      if (unit_of(inc) != unit_of(file)) out.insert(unit_of(inc));
  }
  enum Colour { kWhite, kGrey, kBlack };
  std::map<std::string, Colour> colour;
  std::vector<std::string> path;
  std::vector<std::string> loop;
  std::function<bool(const std::string&)> visit = [&](const std::string& u) {
    colour[u] = kGrey;
    path.push_back(u);
    for (const std::string& v : units[u]) {
      if (colour[v] == kGrey) {
        loop.assign(std::find(path.begin(), path.end(), v), path.end());
        loop.push_back(v);
        return true;
      }
      if (colour[v] == kWhite && visit(v)) return true;
    }
    path.pop_back();
    colour[u] = kBlack;
    return false;
  };
  for (const auto& entry : units)
    if (colour[entry.first] == kWhite && visit(entry.first)) return loop;
  return {};
}


const std::vector<std::string> kSourceFolders = {"geometry", "analysis", "reports", "app"};

}  // namespace

// The checks themselves, on small inputs whose answers are known.

BOOST_AUTO_TEST_CASE(QuotedIncludesAreReadAsTheCompilerReadsThem) {
  BOOST_TEST(quoted_include("#include \"analysis/case.h\"") == "analysis/case.h");
  BOOST_TEST(quoted_include("  #  include   \"json.h\"  // a comment") == "json.h");
  BOOST_TEST(quoted_include("#include <vector>").empty());
  BOOST_TEST(quoted_include("// #include \"commented/out.h\"").empty());
  BOOST_TEST(quoted_include("#pragma once").empty());
}

BOOST_AUTO_TEST_CASE(ALoopThroughAHeaderAndItsImplementationIsFound) {
  // a.cpp includes b.h, b.h includes a.h: the units a and b include each other, the
  // shape of a .cpp that includes a header which includes the .cpp's own header.
  const IncludeGraph g = {{"x/a.h", {}}, {"x/a.cpp", {"x/a.h", "x/b.h"}}, {"x/b.h", {"x/a.h"}}};
  const std::vector<std::string> loop = find_loop(g);
  BOOST_TEST(loop.size() == 3u);
  BOOST_TEST(loop.front() == loop.back());
  BOOST_TEST((std::set<std::string>(loop.begin(), loop.end()) == std::set<std::string>{"x/a", "x/b"}));
}

BOOST_AUTO_TEST_CASE(AChainWithoutLoopsHasNone) {
  const IncludeGraph g = {{"x/a.cpp", {"x/a.h", "x/b.h"}}, {"x/a.h", {"x/b.h"}}, {"x/b.h", {"x/c.h"}}, {"x/c.h", {}}};
  BOOST_TEST(find_loop(g).empty());
}

BOOST_AUTO_TEST_CASE(AnIncludeAgainstTheDependencyOrderIsReported) {
  const std::vector<Library> libs = {{"low", "low", {}}, {"mid", "low/mid", {"low"}}, {"high", "high", {"mid"}}};
  // high reaches low through mid; low reaches nothing; a file in no library's folder
  // is reported too.
  const IncludeGraph g = {{"high/h.cpp", {"low/l.h", "low/mid/m.h"}},
                          {"low/l.cpp", {"low/mid/m.h"}},
                          {"stray/s.cpp", {}}};
  const std::vector<std::string> v = layering_violations(g, libs);
  BOOST_TEST_REQUIRE(v.size() == 2u, joined(v, "\n"));
  BOOST_TEST(v[0].find("high/h.cpp") == std::string::npos);
  BOOST_TEST(joined(v, "\n").find("low/l.cpp (low) includes low/mid/m.h (mid)") != std::string::npos);
  BOOST_TEST(joined(v, "\n").find("stray/s.cpp lies in stray") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(AFolderOfALibraryAndItsProgramAllowsWhatEitherLinks) {
  // prog (main.cpp) and lib (lib.cpp) share the folder p; prog links lib and alloc, lib
  // links nothing; front links lib only. main.cpp may include alloc, lib.cpp may include
  // p's headers, and front may include p's headers (they are lib's) but not alloc.
  const std::vector<Library> libs = {
      {"alloc", "alloc", {}}, {"lib", "p", {}}, {"prog", "p", {"lib", "alloc"}}, {"front", "front", {"lib"}}};
  const IncludeGraph g = {{"p/main.cpp", {"p/lib.h", "alloc/a.h"}},
                          {"p/lib.cpp", {"p/lib.h"}},
                          {"front/f.cpp", {"p/lib.h", "alloc/a.h"}}};
  const std::vector<std::string> v = layering_violations(g, libs);
  BOOST_TEST_REQUIRE(v.size() == 1u, joined(v, "\n"));
  BOOST_TEST(v[0].find("front/f.cpp (front) includes alloc/a.h (alloc)") != std::string::npos, v[0]);
}

// The checks on the project's own tree.

BOOST_AUTO_TEST_CASE(EveryLibraryHasOneFolderAndEveryIncludeNamesAProjectFile) {
  std::vector<std::string> errors;
  const std::vector<Library> libs = read_libraries(&errors);
  scan(kSourceFolders, &errors);
  scan({"tests"}, &errors);
  BOOST_TEST(errors.empty(), joined(errors, "\n"));
  // The graph has the libraries the top-level CMakeLists.txt names, each in its folder.
  std::map<std::string, std::string> folder;
  for (const Library& lib : libs) folder[lib.name] = lib.folder;
  BOOST_TEST(folder["pushcert_geometry"] == "geometry");
  BOOST_TEST(folder["pushcert_analysis"] == "analysis");
  BOOST_TEST(folder["pushcert_adversary"] == "analysis/adversary");
  BOOST_TEST(folder["pushcert-check"] == "app/check");
}

BOOST_AUTO_TEST_CASE(EveryIncludeFollowsTheOrderBetweenTheLibraries) {
  std::vector<std::string> errors;
  const std::vector<Library> libs = read_libraries(&errors);
  const IncludeGraph g = scan(kSourceFolders, &errors);
  BOOST_TEST_REQUIRE(errors.empty(), joined(errors, "\n"));
  const std::vector<std::string> v = layering_violations(g, libs);
  BOOST_TEST(v.empty(), joined(v, "\n"));
}

BOOST_AUTO_TEST_CASE(TheSourcesHaveNoIncludeLoop) {
  std::vector<std::string> errors;
  IncludeGraph g = scan(kSourceFolders, &errors);
  const IncludeGraph t = scan({"tests"}, &errors);
  g.insert(t.begin(), t.end());
  BOOST_TEST_REQUIRE(errors.empty(), joined(errors, "\n"));
  const std::vector<std::string> loop = find_loop(g);
  BOOST_TEST(loop.empty(), "include loop: " << joined(loop, " -> "));
}
