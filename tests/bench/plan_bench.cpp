// Benchmark of the push planner on the paper's five experiments (and the gap scene):
// median planning time over repeated runs, expansions per second, and the paper's
// search beside the A* search (time and expansion ratios). Run by hand:
//   build/tests/plan_bench [runs]
// Prints a Markdown table; every plan is verified once per scene and order.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "analysis/planning/search.h"
#include "analysis/planning/verify.h"
#include "reports/scene_reader.h"

using namespace pushcert;

namespace {

struct Measured {
  PlanResult result;
  double median_ms = 0;
  bool verified = false;
};

Measured measure(const Planner& p, SearchOrder order, int runs) {
  Measured m;
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    m.result = p.plan(order);
    times.push_back(m.result.time_ms);
  }
  std::sort(times.begin(), times.end());
  m.median_ms = times[times.size() / 2];
  m.verified = m.result.status == PlanStatus::kFound && verify_plan(p, m.result.plan).ok;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
  const std::string dir = std::string(PUSHCERT_CASES_DIR) + "/scenes/";
  const bool tty = ::isatty(2);
  std::printf("| scene | paper time (Sparc 20) | search | status | cost | expanded | median ms | expansions/s | verified |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  struct Row {
    std::string name, paper;
  };
  const std::vector<Row> rows = {{"fig13", "7 s"}, {"fig15", "1 s"}, {"fig16", "35 s"},
                                 {"fig17", "2 s"}, {"fig18", "43 s"}, {"gap", "-"}};
  std::vector<std::string> ratios;
  for (const Row& row : rows) {
    if (tty) std::cerr << "planning " << row.name << " (" << runs << " runs per order)...\n";
    Planner p(read_scene_file(dir + row.name + ".json"));
    const Measured paper = measure(p, SearchOrder::kPaper, runs);
    const Measured astar = measure(p, SearchOrder::kAStar, runs);
    for (const auto* m : {&paper, &astar}) {
      const bool is_paper = m == &paper;
      std::printf("| %s | %s | %s | %s | %s | %ld | %.1f | %.0f | %s |\n", row.name.c_str(), row.paper.c_str(),
                  is_paper ? "paper" : "A*", to_string(m->result.status),
                  m->result.status == PlanStatus::kFound ? std::to_string(m->result.plan.cost).c_str() : "-",
                  m->result.expanded, m->median_ms, m->result.expanded / (m->median_ms / 1000),
                  m->verified ? "yes" : "NO");
    }
    char buf[256];
    std::snprintf(buf, sizeof buf, "| %s | %.2f | %.2f |", row.name.c_str(), paper.median_ms / astar.median_ms,
                  static_cast<double>(paper.result.expanded) / static_cast<double>(std::max(1L, astar.result.expanded)));
    ratios.push_back(buf);
  }
  std::printf("\n| scene | time paper / A* | expansions paper / A* |\n|---|---|---|\n");
  for (const std::string& r : ratios) std::printf("%s\n", r.c_str());
  return 0;
}
