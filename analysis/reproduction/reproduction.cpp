#include "analysis/reproduction/reproduction.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "analysis/reproduction/items.h"
#include "geometry/polygon.h"

namespace pushcert::reproduction {

const char* to_string(Status s) {
  switch (s) {
    case Status::kReproduced: return "reproduced";
    case Status::kFailed: return "failed";
    case Status::kNotRun: return "not_run";
  }
  return "not_run";
}

const Case& Inputs::find_case(const std::string& name) const {
  for (const NamedCase& c : cases)
    if (c.name == name) return c.value;
  throw std::invalid_argument("the bundled case '" + name + "' is missing from the inputs");
}

const Scene& Inputs::find_scene(const std::string& name) const {
  for (const NamedScene& s : scenes)
    if (s.name == name) return s.value;
  throw std::invalid_argument("the bundled scene '" + name + "' is missing from the inputs");
}

const std::vector<Experiment>& experiments() {
  static const std::vector<Experiment> all = [] {
    std::vector<Experiment> v;
    for (auto group : {control_system_experiments, point_contact_experiments, stable_controllability_experiments,
                       planning_experiments})
      for (Experiment& e : group()) v.push_back(std::move(e));
    return v;
  }();
  return all;
}

const Experiment* find_experiment(const std::string& id) {
  for (const Experiment& e : experiments())
    if (e.id == id) return &e;
  return nullptr;
}

ItemResult not_run(const Experiment& e) {
  ItemResult r;
  r.id = e.id;
  r.claim = e.claim;
  r.section = e.section;
  r.status = Status::kNotRun;
  return r;
}

ItemResult run_item(const Experiment& e, const Inputs& in) {
  ItemResult r = not_run(e);
  const auto start = std::chrono::steady_clock::now();
  try {
    e.run(in, r);
  } catch (const std::exception& x) {
    r.status = Status::kFailed;
    r.detail = std::string("the experiment stopped: ") + x.what();
    if (r.result.empty()) r.result = r.detail;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  in.report(1);
  return r;
}

Case hull_edge_case(const std::string& name, const std::vector<Vec2>& vertices, const std::optional<Vec2>& cof,
                    const Rational& mu) {
  Case c;
  c.name = name;
  c.slider = Slider(vertices, cof, std::nullopt);
  c.mu = mu;
  const Slider& s = c.slider;
  const std::size_t h = s.hull_indices().size();
  for (std::size_t k = 0; k < h; ++k) {
    ContactSpec spec;
    spec.id = "e" + std::to_string(k);
    spec.type = ContactSpec::Type::kLine;
    const Vec2& a = s.hull_vertex(k);
    const Vec2& b = s.hull_vertex((k + 1) % h);
    spec.line = make_line_contact(a, b, perp(b - a));
    c.contacts.push_back(spec);
  }
  return c;
}

double uniform(SeededRandom& rng, double lo, double hi) {
  const double u = static_cast<double>(rng.next() >> 11) * 0x1p-53;
  return lo + (hi - lo) * u;
}

Rational grid_rational(SeededRandom& rng, long long lo_num, long long hi_num, long long den) {
  return Rational(rng.between(lo_num, hi_num), den);
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string count(long long n) {
  std::string digits = std::to_string(n < 0 ? -n : n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return n < 0 ? "-" + out : out;
}

}  // namespace pushcert::reproduction
