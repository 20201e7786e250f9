#include "reports/claim_reader.h"

#include "geometry/polygon.h"
#include "reports/output_files.h"

namespace pushcert {

namespace {

using Type = JsonNode::Type;

std::string at(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

[[noreturn]] void too_many(const JsonNode& n, const std::string& path) {
  throw CaseError(path, "more than " + std::to_string(kMaxClaimItems) + " entries (got " +
                            std::to_string(n.items.size()) + "): beyond the claim format's limit");
}

std::vector<Vec2> read_points(const JsonNode& n, const std::string& path) {
  expect_json_type(n, Type::kArray, path);
  std::vector<Vec2> out;
  if (n.items.size() > kMaxClaimItems) too_many(n, path);
  for (std::size_t i = 0; i < n.items.size(); ++i) out.push_back(read_exact_point(n.items[i], at(path, i)));
  return out;
}

std::vector<Vec2> read_center_polygon(const JsonNode& n, const std::string& path) {
  std::vector<Vec2> poly = read_points(n, path);
  if (poly.empty()) return poly;
  const PolygonCheck check = check_simple_polygon(poly);
  if (check.defect != PolygonDefect::kNone) throw CaseError(path, "not a simple polygon: " + check.describe());
  return poly;
}

}  // namespace

ClaimedRegion read_claim(const std::string& json_text) {
  JsonNode doc;
  try {
    doc = parse_json_document(json_text);
  } catch (const JsonSyntaxError& e) {
    throw CaseError("", std::string("malformed JSON: ") + e.what());
  }
  expect_json_type(doc, Type::kObject, "");
  ClaimedRegion claim;
  bool any = false;
  for (const auto& [key, node] : doc.members) {
    if (key == "comment" || key == "name") {
      expect_json_type(node, Type::kString, key);
    } else if (key == "halfspaces") {
      expect_json_type(node, Type::kArray, key);
      if (node.items.empty()) throw CaseError(key, "no half-spaces given");
      if (node.items.size() > kMaxClaimItems) too_many(node, key);
      std::vector<Vec3> hs;
      for (std::size_t i = 0; i < node.items.size(); ++i) {
        const JsonNode& h = node.items[i];
        const std::string path = at(key, i);
        expect_json_type(h, Type::kArray, path);
        if (h.items.size() != 3)
          throw CaseError(path, "expected a half-space [A, B, C], got " + std::to_string(h.items.size()) + " numbers");
        const Vec3 v{read_exact_number(h.items[0], at(path, 0)), read_exact_number(h.items[1], at(path, 1)),
                     read_exact_number(h.items[2], at(path, 2))};
        if (is_zero(v)) throw CaseError(path, "the zero normal is not a half-space");
        hs.push_back(v);
      }
      claim.halfspaces = hs;
      any = true;
    } else if (key == "rotation_centers") {
      expect_json_type(node, Type::kObject, key);
      for (const auto& [sense, poly] : node.members) {
        const std::string path = key + "." + sense;
        if (sense == "ccw") claim.ccw_centers = read_center_polygon(poly, path);
        else if (sense == "cw") claim.cw_centers = read_center_polygon(poly, path);
        else throw CaseError(path, "unknown field (expected ccw or cw)");
      }
      any = true;
    } else if (key == "translations") {
      claim.translations = read_points(node, key);
      for (std::size_t i = 0; i < claim.translations.size(); ++i)
        if (sign(claim.translations[i].x) == 0 && sign(claim.translations[i].y) == 0)
          throw CaseError(at(key, i), "the zero vector is not a translation direction");
      any = true;
    } else {
      throw CaseError(key, "unknown field");
    }
  }
  if (!any) throw CaseError("", "a claim needs \"halfspaces\", or \"rotation_centers\" and/or \"translations\"");
  if (claim.halfspaces && (!claim.ccw_centers.empty() || !claim.cw_centers.empty() || !claim.translations.empty()))
    throw CaseError("halfspaces", "give either half-spaces or rotation centers and translations, not both");
  return claim;
}

ClaimedRegion read_claim_file(const std::string& file_path) {
  std::string text;
  switch (read_file_whole(file_path, &text, kMaxClaimFileBytes)) {
    case ReadFailure::kNone:
      break;
    case ReadFailure::kTooLarge:
      throw CaseError("", "the file is larger than " + std::to_string(kMaxClaimFileBytes >> 20) +
                              " MiB, the claim format's limit");
    default:
      throw CaseError("", "cannot read the file");
  }
  return read_claim(text);
}

}  // namespace pushcert
