// pushcert: the command line front end.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/alloc/gmp_pool.h"
#include "app/large_pages.h"

namespace {

const char* kUsage =
    "usage: pushcert <command> [options]\n"
    "\n"
    "commands:\n"
    "  stable CASE.json [--json] [--svg OUT.svg]   Stable's pushing directions for each contact\n"
    "  stable CASE.json... -o DIR                  the same for many cases: DIR/<file>.json, .svg\n"
    "  certify CASE.json [--set a,b | --sets all] [--json] [-o DIR]\n"
    "                                              controllability and STLC with certificates\n"
    "  steer CASE.json --set a,b --from x,y,theta --to x,y,theta [--json]\n"
    "                                              a push sequence between two poses (Prop. 2)\n"
    "  batch DIR -o OUT [--jobs N] [--shard K/N]   certificates and reports for a part library\n"
    "  merge SHARD_OUT... -o OUT                   the index of a batch run in shards\n"
    "  query OUT \"SQL\" [--json | --csv] [--attach NAME=OUT2]\n"
    "                                              rows of a batch's results database\n"
    "  generate OUT --parts N --seed S [--min-edges 8] [--max-edges 64] [--convex-percent 50]\n"
    "                                              a seeded random part library (case files)\n"
    "  import FILE... -o DIR --mu M [--units U] [--keep-going] [--json]\n"
    "                                              case files from drawings (DXF, SVG, outline points)\n"
    "  design CASE.json [--bits K] [--cap N] [--json]\n"
    "                                              minimum contact sets ranked by their margins\n"
    "  plan SCENE.json [--json] [--svg OUT.svg] [--search astar|paper] [--exact-goal]\n"
    "                                              a verified stable pushing path among obstacles\n"
    "  probe CASE.json --contact ID (--direction vx,vy,w | --cor x,y --sense ccw|cw | --translation dx,dy)\n"
    "        [--json]                              the support-distribution adversary for one direction\n"
    "  map CASE.json --contact ID -o DIR           conservatism map of Stable (SVG heat map, numbers)\n"
    "  enlarge CASE.json --contact ID [--json] [-o DIR]\n"
    "                                              certified stable directions beyond Stable\n"
    "  audit CASE.json --contact ID --claim CLAIM.json [--json]\n"
    "                                              search a claimed region for counterexamples\n"
    "  simulate CASE.json --contact ID (--direction ... | --cor ... --sense ... | --translation ...)\n"
    "        [--feet FILE.json | --feet random:N [--seed S] | --witness CERT.json] [--json] [-o DIR]\n"
    "                                              one push in the Box2D physics engine: stuck or slipped\n"
    "  reproduce [-o DIR] [--item ID] [--json]     every claim of the paper as an experiment, one report\n"
    "\n"
    "See docs/cli.md. Exit codes: 0 success, 1 internal or output failure, 2 bad input.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace pushcert::cli;
  pushcert::cli::use_large_pages();
  pushcert::cli::use_gmp_pool();
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) {
      std::cerr << kUsage;
      return kExitBadInput;
    }
    const std::string command = args.front();
    args.erase(args.begin());
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << kUsage;
      return kExitOk;
    }
    if (command == "stable") return run_stable(args, std::cout, std::cerr);
    if (command == "certify") return run_certify(args, std::cout, std::cerr);
    if (command == "steer") return run_steer(args, std::cout, std::cerr);
    if (command == "batch") return run_batch(args, std::cout, std::cerr);
    if (command == "merge") return run_merge(args, std::cout, std::cerr);
    if (command == "query") return run_query(args, std::cout, std::cerr);
    if (command == "generate") return run_generate(args, std::cout, std::cerr);
    if (command == "import") return run_import(args, std::cout, std::cerr);
    if (command == "design") return run_design(args, std::cout, std::cerr);
    if (command == "plan") return run_plan(args, std::cout, std::cerr);
    if (command == "probe") return run_probe(args, std::cout, std::cerr);
    if (command == "map") return run_map(args, std::cout, std::cerr);
    if (command == "enlarge") return run_enlarge(args, std::cout, std::cerr);
    if (command == "audit") return run_audit(args, std::cout, std::cerr);
    if (command == "simulate") return run_simulate(args, std::cout, std::cerr);
    if (command == "reproduce") return run_reproduce(args, std::cout, std::cerr);
    std::cerr << "pushcert: unknown command '" << command << "'\n\n" << kUsage;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pushcert: internal error: " << e.what() << "\n";
    return kExitFailure;
  } catch (...) {
    std::cerr << "pushcert: internal error\n";
    return kExitFailure;
  }
}
