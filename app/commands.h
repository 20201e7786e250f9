#pragma once
// Subcommands of the pushcert command line. Each returns the process exit code:
// 0 success, 1 an internal or output failure, 2 bad input or bad usage.

#include <iosfwd>
#include <string>
#include <vector>

namespace pushcert::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// `pushcert stable CASE.json [--json] [--svg OUT.svg]` and
/// `pushcert stable CASE.json... -o DIR`.
int run_stable(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert certify CASE.json [--set a,b | --sets all] [--json] [-o DIR]`.
int run_certify(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert steer CASE.json --set a,b --from x,y,theta --to x,y,theta [--json]`.
int run_steer(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert batch DIR -o OUT [--jobs N] [--shard K/N] [--checker PATH] [--check-timeout S]`.
int run_batch(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert merge SHARD_OUT... -o OUT`: the index of a sharded batch, byte for byte that
/// of one unsharded run.
int run_merge(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
/// `pushcert query OUT "SQL" [--json | --csv] [--attach NAME=OUT2]...`: rows of the results
/// database of a batch, read-only.
int run_query(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert generate OUT --parts N --seed S [--min-edges A] [--max-edges B]
/// [--convex-percent P]`: a seeded random part library.
int run_generate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert import FILE... -o DIR --mu M [--units U] [--tolerance T] [--chord-tolerance T]
/// [--contact-layer NAME] [--cof-layer NAME] [--keep-going] [--json]`: drawings to case files.
int run_import(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert design CASE.json [--bits K] [--json]`.
int run_design(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert plan SCENE.json [--json] [--svg OUT.svg] [--search astar|paper]`.
int run_plan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
/// `pushcert probe CASE.json --contact ID (--direction vx,vy,w | --cor x,y --sense ccw|cw |
/// --translation dx,dy) [--json]`: the support-distribution adversary.
int run_probe(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert map CASE.json --contact ID -o DIR`: the conservatism map of Stable.
int run_map(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert enlarge CASE.json --contact ID [--json] [-o DIR]`: the certified region of a
/// line contact, beyond Stable.
int run_enlarge(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert audit CASE.json --contact ID --claim CLAIM.json [--json]`: a claimed region
/// searched for counterexamples.
int run_audit(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert simulate CASE.json --contact ID (--direction vx,vy,w | --cor x,y --sense
/// ccw|cw | --translation dx,dy) [--feet FILE.json | --feet random:N [--seed S] |
/// --witness CERT.json] [--mu-support M] [--distance D] [--json] [-o DIR]`: one push in
/// the physics engine.
int run_simulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `pushcert reproduce [-o DIR] [--item IDS] [--json] [--seed S] [--cases DIR]`: every
/// claim of the paper as an experiment, in one report.
int run_reproduce(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace pushcert::cli
