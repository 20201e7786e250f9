#include "reports/feet_reader.h"

#include <stdexcept>

#include "analysis/physics/feet.h"
#include "reports/output_files.h"

namespace pushcert {

namespace {

using Type = JsonNode::Type;

std::string at(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

JsonNode parse(const std::string& json_text) {
  try {
    return parse_json_document(json_text);
  } catch (const JsonSyntaxError& e) {
    throw CaseError("", std::string("malformed JSON: ") + e.what());
  }
}

void check_count(const JsonNode& n, const std::string& path) {
  if (n.items.empty()) throw CaseError(path, "no feet given");
  if (n.items.size() > kMaxFeet)
    throw CaseError(path, std::to_string(n.items.size()) + " feet, more than the " + std::to_string(kMaxFeet) +
                              " a simulation takes");
}

// validate_feet's message starts with "feet[i]: " or "feet: "; the JSON path of the
// foot is `list`[i].
[[noreturn]] void rethrow_admissibility(const std::invalid_argument& e, const std::string& list) {
  const std::string m = e.what();
  const std::size_t colon = m.find(": ");
  std::string where = colon == std::string::npos ? std::string("feet") : m.substr(0, colon);
  const std::string reason = colon == std::string::npos ? m : m.substr(colon + 2);
  if (where.rfind("feet", 0) == 0) where = list + where.substr(4);
  throw CaseError(where, reason);
}

}  // namespace

std::vector<PointMass> read_feet(const std::string& json_text, const Case& c) {
  const JsonNode doc = parse(json_text);
  expect_json_type(doc, Type::kObject, "");
  const JsonNode* list = nullptr;
  for (const auto& [key, node] : doc.members) {
    if (key == "comment" || key == "name") expect_json_type(node, Type::kString, key);
    else if (key == "feet") list = &node;
    else throw CaseError(key, "unknown field (a feet file has \"feet\" and optionally \"name\", \"comment\")");
  }
  if (list == nullptr) throw CaseError("", "a feet file needs \"feet\": [[x, y, weight], ...]");
  expect_json_type(*list, Type::kArray, "feet");
  check_count(*list, "feet");
  std::vector<PointMass> feet;
  for (std::size_t i = 0; i < list->items.size(); ++i) {
    const JsonNode& f = list->items[i];
    const std::string path = at("feet", i);
    expect_json_type(f, Type::kArray, path);
    if (f.items.size() != 3)
      throw CaseError(path, "expected a foot [x, y, weight], got " + std::to_string(f.items.size()) + " numbers");
    const Vec2 p_case{read_exact_number(f.items[0], at(path, 0)), read_exact_number(f.items[1], at(path, 1))};
    feet.push_back({c.slider.to_slider_frame(p_case), read_exact_number(f.items[2], at(path, 2))});
  }
  try {
    validate_feet(c.slider, feet);
  } catch (const std::invalid_argument& e) {
    rethrow_admissibility(e, "feet");
  }
  return feet;
}

std::vector<PointMass> read_witness_feet(const std::string& json_text, const Case& c) {
  const JsonNode doc = parse(json_text);
  expect_json_type(doc, Type::kObject, "");
  const JsonNode* kind = doc.find("kind");
  if (kind == nullptr || kind->type != Type::kString || kind->text != "refutation")
    throw CaseError("kind", "not a refutation certificate (its \"kind\" must be \"refutation\")");
  const JsonNode* fp = doc.find("case_fingerprint");
  if (fp == nullptr || fp->type != Type::kString) throw CaseError("case_fingerprint", "missing");
  if (fp->text != c.fingerprint)
    throw CaseError("case_fingerprint", "the certificate is about another case (fingerprint " + fp->text + ")");
  const JsonNode* witness = doc.find("witness");
  if (witness == nullptr) throw CaseError("witness", "missing");
  expect_json_type(*witness, Type::kObject, "witness");
  const JsonNode* points = witness->find("points");
  const JsonNode* weights = witness->find("weights");
  if (points == nullptr) throw CaseError("witness.points", "missing");
  if (weights == nullptr) throw CaseError("witness.weights", "missing");
  expect_json_type(*points, Type::kArray, "witness.points");
  expect_json_type(*weights, Type::kArray, "witness.weights");
  check_count(*points, "witness.points");
  if (weights->items.size() != points->items.size())
    throw CaseError("witness.weights", std::to_string(weights->items.size()) + " weights for " +
                                           std::to_string(points->items.size()) + " points");
  std::vector<PointMass> feet;
  for (std::size_t i = 0; i < points->items.size(); ++i)
    feet.push_back({read_exact_point(points->items[i], at("witness.points", i)),
                    read_exact_number(weights->items[i], at("witness.weights", i))});
  try {
    validate_feet(c.slider, feet);
  } catch (const std::invalid_argument& e) {
    rethrow_admissibility(e, "witness.points");
  }
  return feet;
}

std::string read_feet_file(const std::string& file_path) {
  std::string text;
  switch (read_file_whole(file_path, &text, kMaxFeetFileBytes)) {
    case ReadFailure::kNone:
      return text;
    case ReadFailure::kTooLarge:
      throw CaseError("", "the file is larger than " + std::to_string(kMaxFeetFileBytes >> 20) + " MiB");
    default:
      throw CaseError("", "cannot read the file");
  }
}

}  // namespace pushcert
