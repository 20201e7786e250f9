// pushcert simulate: one push simulated in the physics engine (docs/simulate.md).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "analysis/adversary/probe.h"
#include "analysis/physics/feet.h"
#include "analysis/physics/push_simulation.h"
#include "app/adversary_cli.h"
#include "app/commands.h"
#include "reports/feet_reader.h"
#include "reports/output_files.h"
#include "reports/rational_literal.h"
#include "reports/simulation_animation.h"
#include "reports/simulation_json.h"
#include "reports/simulation_plot_svg.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

const char* kSimulateUsage =
    "usage: pushcert simulate CASE.json --contact ID\n"
    "         (--direction vx,vy,w | --cor x,y --sense ccw|cw | --translation dx,dy)\n"
    "         [--feet FILE.json | --feet random:N [--seed S] | --witness CERT.json]\n"
    "         [--mu-support M] [--distance D] [--json] [-o DIR]\n"
    "\n"
    "Pushes the slider at the line contact with the given pusher twist in the Box2D\n"
    "physics engine, the slider resting on point feet under Coulomb friction with the\n"
    "table, and reports whether it stayed stuck to the pusher (docs/simulate.md).\n"
    "Numbers are exact rationals; directions in the slider frame, feet in the case frame.\n"
    "  --feet FILE.json     feet {\"feet\": [[x, y, weight], ...]}, weighted mean the COF\n"
    "  --feet random:N      N random feet (seeded by --seed S, default 1)\n"
    "  --witness CERT.json  the worst-case distribution of a refutation certificate\n"
    "                       (default feet: the adversary's worst distribution for the direction)\n"
    "  --mu-support M       support friction coefficient (default 1/2)\n"
    "  --distance D         path length of the faster contact end point, case units\n"
    "                       (default: the slider's larger bounding-box side)\n"
    "  --json               print the document (docs/simulate.md)\n"
    "  -o DIR               write DIR/simulate.json, simulate.html (animation), simulate.svg (plot)\n";

struct Options {
  std::string case_file;
  std::string contact;
  DirectionFlags direction;
  std::optional<std::string> feet, witness, mu_support, distance, out_dir;
  std::optional<long> seed;
  bool json = false;
};

std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& err) {
  Options o;
  std::optional<std::string> contact;
  ArgCursor a(args, "simulate", err);
  while (a.next()) {
    if (a.flag() == "--json" && !a.has_inline_value()) {
      o.json = true;
    } else if (a.flag() == "--contact") {
      if (!(contact = a.value())) return std::nullopt;
    } else if (const int d = o.direction.read(a); d != 0) {
      if (d < 0) return std::nullopt;
    } else if (a.flag() == "--feet") {
      if (!(o.feet = a.value())) return std::nullopt;
    } else if (a.flag() == "--witness") {
      if (!(o.witness = a.value())) return std::nullopt;
    } else if (a.flag() == "--seed") {
      if (!(o.seed = a.count(0, 4294967295L))) return std::nullopt;
    } else if (a.flag() == "--mu-support") {
      if (!(o.mu_support = a.value())) return std::nullopt;
    } else if (a.flag() == "--distance") {
      if (!(o.distance = a.value())) return std::nullopt;
    } else if (a.flag() == "-o" || a.flag() == "--output") {
      if (!(o.out_dir = a.value())) return std::nullopt;
    } else if (!a.case_file(o.case_file)) {
      return std::nullopt;
    }
  }
  if (!a.required(!o.case_file.empty(), "a case file")) return std::nullopt;
  if (!a.required(contact.has_value(), "--contact ID")) return std::nullopt;
  o.contact = *contact;
  if (!o.direction.check("simulate", err)) return std::nullopt;
  if (o.feet && o.witness) {
    err << "pushcert simulate: give --feet or --witness, not both\n";
    return std::nullopt;
  }
  const bool random = o.feet && o.feet->rfind("random:", 0) == 0;
  if (o.seed && !random) {
    err << "pushcert simulate: --seed goes with --feet random:N\n";
    return std::nullopt;
  }
  return o;
}

// A positive exact number from a flag, or nullopt after a message.
std::optional<Rational> positive(const std::string& flag, const std::string& text, std::ostream& err) {
  std::string why;
  const std::optional<Rational> q = parse_rational_literal(text, &why);
  if (!q) {
    err << "pushcert simulate: " << flag << ": " << why << "\n";
    return std::nullopt;
  }
  if (sign(*q) <= 0) {
    err << "pushcert simulate: " << flag << ": " << to_string(*q) << " is not positive\n";
    return std::nullopt;
  }
  return q;
}

}  // namespace

int run_simulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (wants_help(args)) {
    out << kSimulateUsage;
    return kExitOk;
  }
  std::optional<Options> o = parse(args, err);
  if (!o) {
    err << "\n" << kSimulateUsage;
    return kExitBadInput;
  }
  const std::optional<Vec3> v = o->direction.resolve("simulate", err);
  if (!v) return kExitBadInput;
  std::optional<Rational> mu_support = Rational(1, 2);
  if (o->mu_support && !(mu_support = positive("--mu-support", *o->mu_support, err))) return kExitBadInput;
  const std::optional<LineContactCase> loaded = load_line_contact(o->case_file, o->contact, "simulate", err);
  if (!loaded) return kExitBadInput;
  const Case& c = loaded->c;
  std::optional<Rational> distance;
  if (o->distance) {
    if (!(distance = positive("--distance", *o->distance, err))) return kExitBadInput;
  } else {
    distance = default_push_distance(c.slider);
  }

  SimulationRequest request{o->contact, *v, *mu_support, *distance, ""};
  std::vector<PointMass> feet;
  if (o->feet && o->feet->rfind("random:", 0) == 0) {
    const std::string count = o->feet->substr(7);
    char* end = nullptr;
    const long n = count.empty() ? 0 : std::strtol(count.c_str(), &end, 10);
    if (count.empty() || *end != '\0' || n < 1 || n > static_cast<long>(kMaxFeet)) {
      err << "pushcert simulate: --feet: '" << *o->feet << "': N of random:N must be an integer in 1.." << kMaxFeet
          << "\n";
      return kExitBadInput;
    }
    const long seed = o->seed.value_or(1);
    try {
      feet = random_feet(c.slider, static_cast<std::size_t>(n), static_cast<std::uint64_t>(seed));
    } catch (const std::invalid_argument& e) {
      err << "pushcert simulate: --feet: " << e.what() << "\n";
      return kExitBadInput;
    }
    request.feet_source = "random:" + std::to_string(n) + " seed " + std::to_string(seed);
  } else if (o->feet || o->witness) {
    const std::string& file = o->feet ? *o->feet : *o->witness;
    try {
      const std::string text = read_feet_file(file);
      feet = o->feet ? read_feet(text, c) : read_witness_feet(text, c);
    } catch (const CaseError& e) {
      err << "pushcert: error: " << file << ": " << e.what() << "\n";
      return kExitBadInput;
    }
    request.feet_source = std::string(o->feet ? "file " : "witness ") + file;
  } else {
    // The adversary's worst distribution for this direction: a refuting one when it
    // finds one, else the one closest to refuting.
    feet = probe(c.slider, loaded->region().composite, *v).witness;
    request.feet_source = "adversary";
  }

  const PushSimulationOptions options;
  PushSimulation r;
  try {
    r = simulate_push(c, loaded->index, *v, feet, *mu_support, *distance, options);
  } catch (const std::invalid_argument& e) {
    err << "pushcert simulate: " << e.what() << "\n";
    return kExitBadInput;
  }
  const nlohmann::ordered_json doc = simulation_document(c, request, options, r);
  if (o->out_dir) {
    const std::filesystem::path dir(*o->out_dir);
    try {
      write_file_atomically((dir / "simulate.json").string(), format_json(doc) + "\n");
      write_file_atomically((dir / "simulate.html").string(), simulation_animation_html(c, request, r));
      write_file_atomically((dir / "simulate.svg").string(), simulation_plot_svg(r));
    } catch (const std::runtime_error& e) {
      err << "pushcert: error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  if (o->json) {
    out << format_json(doc) << "\n";
    return kExitOk;
  }
  std::ostringstream s;
  s << c.name << ", contact " << o->contact << ", direction (" << to_string(v->x) << ", " << to_string(v->y) << ", "
    << to_string(v->z) << "), " << r.feet.size() << " feet (" << request.feet_source << ")\n";
  s << "verdict: " << (r.stuck ? "stuck" : "slipped") << " (" << engine_version() << ", " << r.steps << " steps)\n";
  s << "max slip " << r.max_slip << ", max rotation " << r.max_rotation << " rad, max separation " << r.max_separation
    << ", largest drift " << r.max_drift << " against the tolerance " << r.tolerance << " (case units)\n";
  if (o->out_dir) s << "wrote " << (std::filesystem::path(*o->out_dir) / "simulate.json").string() << ", .html, .svg\n";
  out << s.str();
  return kExitOk;
}

}  // namespace pushcert::cli
