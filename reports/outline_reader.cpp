#include "reports/outline_reader.h"

#include <optional>

#include "reports/rational_literal.h"

namespace pushcert {

namespace {

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::string cur;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r') {
      if (!cur.empty()) fields.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) fields.push_back(cur);
  return fields;
}

std::optional<Rational> decimal(const std::string& t) {
  if (t.find('/') != std::string::npos) return std::nullopt;
  std::string why;
  return parse_rational_literal(t, &why);
}

}  // namespace

ReadDrawing read_outline_points(const std::string& text, const DrawingReadOptions& options) {
  ReadDrawing result;
  if (options.units) result.units = options.units->name;
  std::vector<Vec2> points;
  std::vector<std::size_t> lines;
  bool header_allowed = true;
  std::size_t pos = 0, line = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string row = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    const std::vector<std::string> f = fields_of(row);
    if (f.empty() || f.front()[0] == '#') continue;
    std::optional<Rational> x = f.size() >= 2 && f.size() <= 3 ? decimal(f[0]) : std::nullopt;
    std::optional<Rational> y = x ? decimal(f[1]) : std::nullopt;
    if (f.size() == 3 && y && !decimal(f[2])) y.reset();
    if (!x || !y) {
      if (header_allowed) {
        header_allowed = false;
        result.skipped.push_back("line " + std::to_string(line) + ": a header");
        continue;
      }
      throw DrawingReadError(line, "'" + row.substr(0, 40) + "' is not a point (x y or x,y, an optional third column)");
    }
    header_allowed = false;
    const Vec2 p{*x, *y};
    if (!points.empty() && points.back() == p) {
      result.skipped.push_back("line " + std::to_string(line) + ": the same point as the line before");
      continue;
    }
    points.push_back(p);
    lines.push_back(line);
  }
  if (points.size() >= 2 && points.front() == points.back()) {
    result.skipped.push_back("line " + std::to_string(lines.back()) + ": the first point again (closes the outline)");
    points.pop_back();
    lines.pop_back();
  }
  if (points.size() < 3) throw DrawingReadError(0, "an outline needs at least three distinct points, found " + std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t j = (i + 1) % points.size();
    result.contents.pieces.push_back(segment_piece(points[i], points[j], "point " + std::to_string(i + 1) + " (line " +
                                                                             std::to_string(lines[i]) + ")"));
  }
  result.contents.piece_names.assign(result.contents.pieces.size(), "");
  result.entities_read = points.size();
  return result;
}

}  // namespace pushcert
