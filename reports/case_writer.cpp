#include "reports/case_writer.h"

#include <gmp.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <stdexcept>
#include <vector>

namespace pushcert {

namespace {

std::string mpz_text(const mpz_t z) {
  std::string s(mpz_sizeinbase(z, 10) + 2, '\0');
  mpz_get_str(s.data(), 10, z);
  s.resize(std::char_traits<char>::length(s.c_str()));
  return s;
}

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

std::string point(const Vec2& p) {
  return "[" + quoted(case_number_literal(p.x)) + ", " + quoted(case_number_literal(p.y)) + "]";
}

}  // namespace

std::string case_number_literal(const Rational& q) {
  const mpz_srcptr num = mpq_numref(q.mpq()), den = mpq_denref(q.mpq());
  // den = 2^i 5^j exactly when dividing out the twos and fives leaves 1.
  mpz_t rest;
  mpz_init_set(rest, den);
  const unsigned long twos = mpz_scan1(rest, 0);
  mpz_tdiv_q_2exp(rest, rest, twos);
  unsigned long fives = 0;
  while (mpz_divisible_ui_p(rest, 5)) {
    mpz_divexact_ui(rest, rest, 5);
    ++fives;
  }
  const bool decimal = mpz_cmp_ui(rest, 1) == 0;
  mpz_clear(rest);
  if (!decimal) return to_string(q);
  // q = num * 10^k / den / 10^k with k = max(i, j), the fewest digits that are exact.
  const unsigned long k = twos > fives ? twos : fives;
  mpz_t scaled, factor;
  mpz_init(scaled);
  mpz_init(factor);
  mpz_ui_pow_ui(factor, 10, k);
  mpz_mul(scaled, num, factor);
  mpz_divexact(scaled, scaled, den);
  const bool negative = mpz_sgn(scaled) < 0;
  mpz_abs(scaled, scaled);
  std::string digits = mpz_text(scaled);
  mpz_clear(scaled);
  mpz_clear(factor);
  if (k > 0) {
    if (digits.size() <= k) digits.insert(0, k + 1 - digits.size(), '0');
    digits.insert(digits.size() - k, ".");
  }
  return (negative ? "-" : "") + digits;
}

std::string case_document_json(const CaseDocument& doc) {
  std::string s = "{\n  \"name\": " + quoted(doc.name) + ",\n";
  if (!doc.comment.empty()) s += "  \"comment\": " + quoted(doc.comment) + ",\n";
  s += "  \"slider\": {\n    ";
  if (doc.circle) {
    s += "\"circle\": {\"center\": " + point(doc.circle->center) + ", \"radius\": " +
         quoted(case_number_literal(doc.circle->radius)) + "}";
  } else {
    s += "\"vertices\": [";
    for (std::size_t k = 0; k < doc.vertices.size(); ++k) s += (k ? ", " : "") + point(doc.vertices[k]);
    s += "]";
  }
  if (doc.center_of_friction) s += ",\n    \"center_of_friction\": " + point(*doc.center_of_friction);
  if (!doc.holes.empty()) {
    s += ",\n    \"support\": {\"polygon\": [";
    for (std::size_t k = 0; k < doc.vertices.size(); ++k) s += (k ? ", " : "") + point(doc.vertices[k]);
    s += "],\n      \"holes\": [";
    for (std::size_t h = 0; h < doc.holes.size(); ++h) {
      s += std::string(h ? ",\n        " : "\n        ") + "[";
      for (std::size_t k = 0; k < doc.holes[h].size(); ++k) s += (k ? ", " : "") + point(doc.holes[h][k]);
      s += "]";
    }
    s += "]}";
  }
  s += "\n  },\n  \"mu\": " + quoted(to_string(doc.mu)) + ",\n  \"contacts\": [";
  for (std::size_t k = 0; k < doc.contacts.size(); ++k) {
    const CaseDocumentContact& c = doc.contacts[k];
    s += std::string(k ? "," : "") + "\n    {\"id\": " + quoted(c.id) + ", ";
    if (c.boundary) {
      s += "\"type\": \"boundary\"}";
      continue;
    }
    if (c.point) {
      s += "\"type\": \"point\", ";
      if (c.edge)
        s += "\"edge\": " + std::to_string(*c.edge) + "}";
      else
        s += "\"at\": " + point(c.from) + (c.normal ? ", \"normal\": " + point(*c.normal) : std::string()) + "}";
      continue;
    }
    s += "\"type\": \"line\", ";
    if (c.edge)
      s += "\"edge\": " + std::to_string(*c.edge) + "}";
    else
      s += "\"from\": " + point(c.from) + ", \"to\": " + point(c.to) + "}";
  }
  s += "\n  ]\n}\n";
  return s;
}

namespace {

[[noreturn]] void not_canonical(const std::string& line) {
  throw std::invalid_argument("not a canonical case text: '" + line.substr(0, 80) + "'");
}

std::string unhex(const std::string& h, const std::string& line) {
  if (h.size() % 2 != 0) not_canonical(line);
  std::string out;
  for (std::size_t i = 0; i < h.size(); i += 2) {
    unsigned v = 0;
    for (std::size_t k = i; k < i + 2; ++k) {
      const char c = h[k];
      const int d = c >= '0' && c <= '9' ? c - '0' : (c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1);
      if (d < 0) not_canonical(line);
      v = v * 16 + static_cast<unsigned>(d);
    }
    out += static_cast<char>(v);
  }
  return out;
}

// The tokens of one canonical line.
std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> t;
  std::istringstream in(line);
  for (std::string w; in >> w;) t.push_back(w);
  return t;
}

// Points from tokens [from, from + 2n), as case-format strings.
nlohmann::ordered_json points(const std::vector<std::string>& t, std::size_t from, std::size_t n,
                              const std::string& line) {
  if (t.size() != from + 2 * n) not_canonical(line);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < n; ++k) list.push_back({t[from + 2 * k], t[from + 2 * k + 1]});
  return list;
}

std::size_t count(const std::string& s, const std::string& line) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) not_canonical(line);
  return static_cast<std::size_t>(std::stoul(s));
}

}  // namespace

std::string case_json_from_canonical(const std::string& canonical) {
  std::istringstream in(canonical);
  std::string line;
  if (!std::getline(in, line) || line != "pushcert-case-v1") not_canonical(line);
  nlohmann::ordered_json doc, slider = nlohmann::ordered_json::object();
  nlohmann::ordered_json contacts = nlohmann::ordered_json::array();
  std::string mu;
  while (std::getline(in, line)) {
    const std::vector<std::string> t = tokens(line);
    if (t.empty()) not_canonical(line);
    const std::string& key = t[0];
    if (key == "name" && t.size() <= 2) {
      doc["name"] = unhex(t.size() == 2 ? t[1] : "", line);
    } else if (key == "mu" && t.size() == 2) {
      mu = t[1];
    } else if (key == "vertices" && t.size() >= 2) {
      slider["vertices"] = points(t, 2, count(t[1], line), line);
    } else if (key == "circle" && t.size() == 4) {
      slider["circle"] = {{"center", {t[1], t[2]}}, {"radius", t[3]}};
    } else if (key == "cof") {
      if (t.size() == 3)
        slider["center_of_friction"] = {t[1], t[2]};
      else if (t.size() != 2 || t[1] != "default")
        not_canonical(line);
    } else if (key == "support" && t.size() >= 3 && t[1] == "hole") {
      if (!slider.contains("support") || !slider["support"].contains("polygon")) not_canonical(line);
      slider["support"]["holes"].push_back(points(t, 3, count(t[2], line), line));
    } else if (key == "support") {
      if (t.size() >= 3 && (t[1] == "polygon" || t[1] == "points"))
        slider["support"] = {{t[1], points(t, 3, count(t[2], line), line)}};
      else if (t.size() != 2 || t[1] != "default")
        not_canonical(line);
    } else if (key == "contact" && t.size() >= 3) {
      nlohmann::ordered_json c;
      c["id"] = unhex(t[1], line);
      if (t[2] == "line" && t.size() == 5 && t[3] == "edge") {
        c["type"] = "line";
        c["edge"] = count(t[4], line);
      } else if (t[2] == "line" && t.size() == 8 && t[3] == "segment") {
        c["type"] = "line";
        c["from"] = {t[4], t[5]};
        c["to"] = {t[6], t[7]};
      } else if (t[2] == "point" && t.size() == 5 && t[3] == "edge") {
        c["type"] = "point";
        c["edge"] = count(t[4], line);
      } else if (t[2] == "point" && (t.size() == 5 || (t.size() == 8 && t[5] == "normal"))) {
        c["type"] = "point";
        c["at"] = {t[3], t[4]};
        if (t.size() == 8) c["normal"] = {t[6], t[7]};
      } else if (t[2] == "boundary" && t.size() == 3) {
        c["type"] = "boundary";
      } else {
        not_canonical(line);
      }
      contacts.push_back(std::move(c));
    } else {
      not_canonical(line);
    }
  }
  if (!doc.contains("name") || mu.empty()) not_canonical("(no name or mu)");
  doc["slider"] = slider;
  doc["mu"] = mu;
  doc["contacts"] = contacts;
  return doc.dump(1) + "\n";
}

}  // namespace pushcert
