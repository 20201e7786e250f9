#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "analysis/controllability/controllability.h"
#include "analysis/controllability/steering.h"
#include "analysis/stable_analysis.h"
#include "app/commands.h"
#include "reports/case_reader.h"
#include "reports/rational_literal.h"
#include "reports/stable_json.h"
#include "reports/steer_json.h"

namespace pushcert::cli {

namespace {

const char* kSteerUsage =
    "usage: pushcert steer CASE.json --set a,b --from x,y,theta --to x,y,theta [--json]\n"
    "\n"
    "A push sequence from one pose of the slider (its COF in the world, theta in\n"
    "degrees) to another in the obstacle-free plane, using the stable pushes of the\n"
    "contact set: the constructive proof of Prop. 2 (rotate, translate, rotate; or the\n"
    "circles of Fig. 5). Values may be negative or rational: --from=-3,1/2,90.\n";

// Parses "x,y,theta" into a pose (theta given in degrees); prints why on failure.
std::optional<Pose> parse_pose(const std::string& flag, const std::string& text, std::ostream& err) {
  std::vector<double> parts;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    std::string why;
    const std::optional<Rational> q = parse_rational_literal(item, &why);
    if (!q) {
      err << "pushcert steer: " << flag << ": " << why << "\n";
      return std::nullopt;
    }
    parts.push_back(to_double(*q));
  }
  if (parts.size() != 3 || text.back() == ',') {
    err << "pushcert steer: " << flag << ": expected x,y,theta (theta in degrees), got '" << text << "'\n";
    return std::nullopt;
  }
  return Pose{parts[0], parts[1], parts[2] * M_PI / 180};
}

}  // namespace

int run_steer(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string case_file, set_text;
  std::optional<Pose> from, to;
  bool json = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i], value;
    if (a == "--help" || a == "-h") {
      out << kSteerUsage;
      return kExitOk;
    }
    const std::size_t eq = a.find('=');
    if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
    } else if (a == "--set" || a == "--from" || a == "--to") {
      if (i + 1 >= args.size()) {
        err << "pushcert steer: " << a << " needs a value\n\n" << kSteerUsage;
        return kExitBadInput;
      }
      value = args[++i];
    }
    if (a == "--json") {
      json = true;
    } else if (a == "--set") {
      set_text = value;
    } else if (a == "--from" || a == "--to") {
      std::optional<Pose> p = parse_pose(a, value, err);
      if (!p) return kExitBadInput;
      (a == "--from" ? from : to) = p;
    } else if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && std::isdigit(static_cast<unsigned char>(a[1])))) {
      err << "pushcert steer: unknown option '" << a << "'\n\n" << kSteerUsage;
      return kExitBadInput;
    } else if (case_file.empty()) {
      case_file = a;
    } else {
      err << "pushcert steer: one case file at a time\n\n" << kSteerUsage;
      return kExitBadInput;
    }
  }
  if (case_file.empty() || set_text.empty() || !from || !to) {
    err << "pushcert steer: needs CASE.json, --set, --from and --to\n\n" << kSteerUsage;
    return kExitBadInput;
  }
  std::optional<Case> c;
  try {
    c = read_case_file(case_file);
  } catch (const CaseError& e) {
    err << "pushcert: error: " << case_file << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<std::size_t> set;
  std::stringstream ids(set_text);
  std::string id;
  while (std::getline(ids, id, ',')) {
    auto it = std::find_if(c->contacts.begin(), c->contacts.end(), [&](const ContactSpec& s) { return s.id == id; });
    if (it == c->contacts.end() || it->type != ContactSpec::Type::kLine) {
      err << "pushcert: error: " << case_file << ": --set: no line contact with id \"" << id << "\"\n";
      return kExitBadInput;
    }
    const std::size_t k = static_cast<std::size_t>(it - c->contacts.begin());
    if (std::find(set.begin(), set.end(), k) == set.end()) set.push_back(k);
  }
  const std::vector<ContactStable> stable = analyze_stable(*c);
  const SetVerdicts v = certify_set(*c, stable, set);
  if (!v.controllable) {
    err << "pushcert steer: the set is not controllable (" << v.controllability.reason
        << "): no push sequence reaches every goal (Prop. 2)\n";
    return kExitBadInput;
  }
  const SetDirection d[2] = {v.controllability.v1, v.controllability.v2};
  const std::vector<PushSegment> plan = steer(d[0].v, d[1].v, *from, *to);
  const Pose end = integrate(*from, plan);
  const double error = pose_error(end, *to);
  if (json) {
    out << format_json(steer_json(*c, d, *from, plan, error)) << "\n";
    return kExitOk;
  }
  out << "case " << c->name << ": " << plan.size() << " push" << (plan.size() == 1 ? "" : "es") << "\n";
  Pose q = *from;
  for (const PushSegment& s : plan) {
    q = integrate(q, s.v, s.t);
    out << "  push " << c->contacts[d[s.control].contact].id << " with v = (" << to_string(s.v.x) << ", "
        << to_string(s.v.y) << ", " << to_string(s.v.z) << ") for t = " << s.t;
    if (sign(s.v.z) != 0)
      out << " (turn " << std::abs(to_double(s.v.z)) * s.t * 180 / M_PI << " deg "
          << (sign(s.v.z) > 0 ? "ccw" : "cw") << ")";
    out << " -> (" << q.x << ", " << q.y << ", " << steer_degrees(q.theta) << " deg)\n";
  }
  out << "lands within " << error << " of the goal\n";
  return kExitOk;
}

}  // namespace pushcert::cli
