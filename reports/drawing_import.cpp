#include "reports/drawing_import.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "reports/case_reader.h"
#include "reports/case_writer.h"
#include "reports/part_case.h"

namespace pushcert {

namespace {

Rational abs_value(const Rational& q) { return sign(q) < 0 ? -q : q; }

// The larger side of a box holding every piece (a conic's center +- |u| + |v| per axis).
Rational drawing_size(const DrawingContents& c) {
  bool any = false;
  Rational xlo, xhi, ylo, yhi;
  auto add = [&](const Vec2& p) {
    if (!any) {
      xlo = xhi = p.x;
      ylo = yhi = p.y;
      any = true;
      return;
    }
    xlo = std::min(xlo, p.x);
    xhi = std::max(xhi, p.x);
    ylo = std::min(ylo, p.y);
    yhi = std::max(yhi, p.y);
  };
  for (const BoundaryPiece& p : c.pieces) {
    add(p.from);
    add(p.to);
    for (const Vec2& q : p.control) add(q);
    if (p.kind == BoundaryPiece::Kind::kConicArc) {
      const Vec2 r{abs_value(p.u.x) + abs_value(p.v.x), abs_value(p.u.y) + abs_value(p.v.y)};
      add(p.center + r);
      add(p.center - r);
    }
  }
  if (!any) return Rational(0);
  return std::max(xhi - xlo, yhi - ylo);
}

// A file name from a name of the drawing: letters, digits, '-', '_', '.' kept, the rest '_'.
std::string file_safe(const std::string& name) {
  std::string s;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
    s += ok ? c : '_';
  }
  while (!s.empty() && s.front() == '.') s.erase(s.begin());
  return s.substr(0, 100);
}

}  // namespace

DrawingImport import_drawing(const std::string& file_name, const std::string& text, const ImportOptions& options) {
  DrawingImport result;
  const std::optional<DrawingFormat> format = drawing_format(file_name, text);
  if (!format)
    throw DrawingReadError(0, "not a drawing pushcert reads (DXF, SVG, or a .csv/.txt/.xy outline point list)");
  result.format = *format;
  ReadDrawing read = read_drawing(*format, text, options.read);
  result.units = read.units;
  result.skipped = read.skipped;
  result.problems = read.problems;
  result.entities_read = read.entities_read;
  if (read.contents.pieces.empty() && read.problems.empty())
    throw DrawingReadError(0, "the drawing has no outline (no line, polyline, arc, circle, ellipse, spline or path)");

  const Rational size = drawing_size(read.contents);
  AssemblyOptions assembly_options;
  assembly_options.tolerance = options.tolerance ? *options.tolerance : size / Rational(1000000);
  assembly_options.chord_tolerance = options.chord_tolerance ? *options.chord_tolerance : size / Rational(1000);
  if (sign(assembly_options.tolerance) < 0) throw std::invalid_argument("--tolerance must not be negative");
  if (sign(assembly_options.chord_tolerance) <= 0) {
    if (options.chord_tolerance) throw std::invalid_argument("--chord-tolerance must be positive");
    assembly_options.chord_tolerance = Rational(1, 1000);
  }
  result.tolerance = assembly_options.tolerance;
  result.chord_tolerance = assembly_options.chord_tolerance;
  DrawingAssembly assembly = assemble_parts(read.contents, assembly_options);
  result.gaps = assembly.gaps;
  for (const ClosedGap& g : assembly.gaps)
    result.gap_sources.push_back(read.contents.pieces[g.first_piece].source + " and " +
                                 read.contents.pieces[g.second_piece].source);
  result.problems.insert(result.problems.end(), assembly.problems.begin(), assembly.problems.end());

  const std::string stem = std::filesystem::path(file_name).stem().string();
  std::set<std::string> taken;
  std::size_t k = 0;
  for (const DrawnPart& part : assembly.parts) {
    ++k;
    const std::string drawn = file_safe(part.name);
    std::string base = drawn.empty() ? stem + "-" + std::to_string(k) : drawn;
    if (taken.count(base)) base += "-" + std::to_string(k);
    if (!part.disk && part.contacts.empty()) {
      // A part bounded by curves alone offers a flat pusher no segment of its own.
      result.problems.push_back({part.source, "the part has no line contact (no straight hull edge and no hull edge "
                                              "bridging two pieces of its boundary)"});
      continue;
    }
    DrawnPart kept = part;
    std::size_t dropped = 0;
    if (kept.contacts.size() > kMaxCaseContacts) {
      // The case format's limit: the longest contacts are kept, in their hull order.
      std::vector<std::size_t> order(kept.contacts.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::vector<Rational> len;
      for (const PartContact& c : kept.contacts) len.push_back(squared_length(c.to - c.from));
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return len[a] > len[b]; });
      order.resize(kMaxCaseContacts);
      std::sort(order.begin(), order.end());
      std::vector<PartContact> chosen;
      for (std::size_t i : order) chosen.push_back(kept.contacts[i]);
      dropped = kept.contacts.size() - chosen.size();
      kept.contacts = std::move(chosen);
    }
    ImportedPart out;
    out.name = base;
    out.file_name = base + ".json";
    out.source = part.source;
    std::string comment = "imported from " + std::filesystem::path(file_name).filename().string() + " (" + part.source +
                          (result.units.empty() ? ", no units" : ", in " + result.units) + ")";
    if (!part.holes.empty())
      comment += "; " + std::to_string(part.holes.size()) + " hole(s)" +
                 (part.cof_mark ? "" : ", the COF the area centroid with the holes removed");
    if (dropped)
      comment += "; the " + std::to_string(kMaxCaseContacts) + " longest of its " +
                 std::to_string(kMaxCaseContacts + dropped) + " line contacts (the case format's limit)";
    if (part.curves && !part.disk) comment += "; curves flattened outward within " + case_number_literal(result.chord_tolerance);
    out.text = case_document_json(part_case_document(kept, base, options.mu, comment));
    try {
      read_case(out.text);
    } catch (const CaseError& e) {
      result.problems.push_back({part.source, "the part's case is refused: " + (e.path().empty() ? "" : e.path() + ": ") + e.reason()});
      continue;
    }
    taken.insert(base);
    out.vertices = part.disk ? 0 : part.outline.size();
    out.holes = part.holes.size();
    out.contacts = part.disk ? 1 : kept.contacts.size();
    out.contacts_dropped = dropped;
    out.curves = part.disk ? 0 : part.curves;
    out.disk = part.disk.has_value();
    out.designer_contacts = part.designer_contacts;
    out.cof_from_drawing = part.cof_mark.has_value();
    result.parts.push_back(std::move(out));
  }
  return result;
}

}  // namespace pushcert
