// Uses the installed library: reads a case from text, runs Stable, certifies the set.
#include <iostream>

#include "analysis/controllability/controllability.h"
#include "analysis/stable_analysis.h"
#include "reports/case_reader.h"

int main() {
  const pushcert::Case c = pushcert::read_case(R"({"name": "square",
      "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]}, "mu": "1/2",
      "contacts": [{"id": "bottom", "type": "line", "edge": 0}, {"id": "top", "type": "line", "edge": 2}]})");
  const std::vector<pushcert::ContactStable> stable = pushcert::analyze_stable(c);
  const pushcert::SetVerdicts v = pushcert::certify_set(c, stable, {0, 1});
  const bool ok = stable[0].region->cone.rays().size() == 4 && v.controllable && v.stlc;
  std::cout << (ok ? "consumer: square {bottom, top} is STLC, as expected\n" : "consumer: unexpected result\n");
  return ok ? 0 : 1;
}
