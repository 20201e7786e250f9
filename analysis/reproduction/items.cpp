#include "analysis/reproduction/items.h"

#include <cstdio>

namespace pushcert::reproduction {

bool in_stable_cone(const ContactStable& s, const Vec3& v) {
  if (!s.region) return false;
  for (const StableConstraint& k : s.region->constraints)
    if (sign(dot(k.normal, v)) < 0) return false;
  return true;
}

bool stlc_witness_holds(const std::vector<ContactStable>& stable, const StlcWitness& w) {
  if (w.kind != StlcWitness::Kind::kOppositePairs || w.pairs.size() != 2) return false;
  for (const SetDirection& d : w.directions)
    if (d.contact >= stable.size() || !in_stable_cone(stable[d.contact], d.v)) return false;
  std::vector<Vec3> p;
  for (const StlcWitness::Pair& pair : w.pairs) {
    if (pair.plus.size() != w.directions.size() || pair.minus.size() != w.directions.size()) return false;
    Vec3 plus, minus;
    for (std::size_t i = 0; i < w.directions.size(); ++i) {
      if (sign(pair.plus[i]) < 0 || sign(pair.minus[i]) < 0) return false;
      plus = plus + pair.plus[i] * w.directions[i].v;
      minus = minus + pair.minus[i] * w.directions[i].v;
    }
    if (is_zero(plus) || !is_zero(plus + minus)) return false;
    p.push_back(plus);
  }
  return !is_zero(cross(p[0], p[1])) && (sign(p[0].z) != 0 || sign(p[1].z) != 0);
}

Case hull_edge_case(const std::string& name, const std::vector<Vec2>& vertices, const std::optional<Vec2>& cof,
                    const Rational& mu) {
  Case c = bare_case(name, Slider(vertices, cof, std::nullopt), mu);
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

Case bare_case(const std::string& name, Slider slider, const Rational& mu) {
  return Case{name, "", std::move(slider), mu, {}, "", ""};
}

Rational ratio(long long n, long long d) { return Rational(static_cast<long>(n)) / Rational(static_cast<long>(d)); }

double uniform(SeededRandom& rng, double lo, double hi) {
  const double u = static_cast<double>(rng.next() >> 11) * 0x1p-53;
  return lo + (hi - lo) * u;
}

Rational grid_rational(SeededRandom& rng, long long lo_num, long long hi_num, long long den) {
  return ratio(rng.between(lo_num, hi_num), den);
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string fixed(double x, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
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
