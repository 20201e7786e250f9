#include "reports/part_overview_svg.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "reports/markup.h"

namespace pushcert {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Style {
  const char* color;
  const char* words;
};

Style style_of(ContactAlone a) {
  switch (a) {
    case ContactAlone::kStlc: return {"#1a7f37", "STLC alone"};
    case ContactAlone::kControllable: return {"#3b6fb6", "controllable alone"};
    case ContactAlone::kStable: return {"#d08a2e", "stable directions, not controllable alone"};
    case ContactAlone::kNoDirection: return {"#b42318", "no stable direction"};
    case ContactAlone::kNotCertified: break;
  }
  return {"#888888", "not certified alone"};
}

// Figure geometry, in pixels: the part fills a disk of radius kPart about the figure's
// center, the labels start on a ring of radius kRing.
constexpr double kWidth = 880, kPlot = 860, kPart = 290, kRing = 322, kLegendRow = 20;

// Angles (radians, any real) moved as little as possible (least squares) so that
// consecutive ones, in the given cyclic order, are at least `gap` apart: the circle is
// cut at the widest gap between wanted angles, and the line problem solved exactly by
// pooling adjacent violators (z_i = angle_i - i gap must be nondecreasing).
std::vector<double> spread(const std::vector<double>& wanted, double gap) {
  const std::size_t n = wanted.size();
  if (n < 2) return wanted;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return wanted[a] != wanted[b] ? wanted[a] < wanted[b] : a < b;
  });
  std::size_t cut = 0;  // the sorted position after the widest gap
  double widest = -1;
  for (std::size_t k = 0; k < n; ++k) {
    const double next = k + 1 < n ? wanted[order[k + 1]] : wanted[order[0]] + 2 * kPi;
    if (next - wanted[order[k]] > widest) widest = next - wanted[order[k]], cut = (k + 1) % n;
  }
  std::vector<double> line(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[(cut + k) % n];
    line[k] = wanted[i] + (cut + k >= n ? 2 * kPi : 0) - static_cast<double>(k) * gap;
  }
  // Pool adjacent violators: blocks of equal value, each the mean of its members.
  std::vector<double> sum;
  std::vector<std::size_t> count;
  for (double y : line) {
    sum.push_back(y);
    count.push_back(1);
    while (sum.size() > 1 && sum[sum.size() - 2] / count[count.size() - 2] > sum.back() / count.back()) {
      sum[sum.size() - 2] += sum.back();
      count[count.size() - 2] += count.back();
      sum.pop_back();
      count.pop_back();
    }
  }
  std::vector<double> placed(n);
  std::size_t k = 0;
  for (std::size_t b = 0; b < sum.size(); ++b)
    for (std::size_t j = 0; j < count[b]; ++j, ++k)
      placed[order[(cut + k) % n]] = sum[b] / count[b] + static_cast<double>(k) * gap;
  return placed;
}

struct Mapping {
  double cx = 0, cy = 0, scale = 1;
  double x(double v) const { return kWidth / 2 + (v - cx) * scale; }
  double y(double v) const { return kPlot / 2 - (v - cy) * scale; }
  std::string at(const Vec2& p) const { return svg_whole(x(to_double(p.x))) + " " + svg_whole(y(to_double(p.y))); }
};

std::string path_of(const Mapping& m, const std::vector<Vec2>& pts) {
  std::string d;
  for (const Vec2& p : pts) d += (d.empty() ? "M" : "L") + m.at(p);
  return d + "Z";
}

}  // namespace

std::string part_overview_svg(const Case& c, const std::vector<ContactStable>& stable,
                              const std::vector<SetVerdicts>& sets, const std::vector<std::size_t>& marked,
                              const std::string& marked_caption, const std::vector<std::size_t>& best,
                              const std::string& best_caption) {
  if (c.slider.circle()) return "";
  const std::vector<Vec2>& vertices = c.slider.vertices();
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Vec2& p : vertices) {
    const double x = to_double(p.x), y = to_double(p.y);
    xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
  Mapping m;
  m.cx = (xmin + xmax) / 2, m.cy = (ymin + ymax) / 2;
  double reach = 0;
  for (const Vec2& p : vertices) reach = std::max(reach, std::hypot(to_double(p.x) - m.cx, to_double(p.y) - m.cy));
  m.scale = reach > 0 ? kPart / reach : 1;

  // The drawn contacts: where each one is, and the angle of its label.
  struct Drawn {
    std::size_t contact;
    double x, y;  // the anchor of its leader line, pixels
    ContactAlone alone;
    bool line;
    double ax = 0, ay = 0, bx = 0, by = 0;  // a line contact's ends, pixels, moved out to its lane
  };
  std::vector<Drawn> drawn;
  std::size_t counts[5] = {0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    const ContactSpec& spec = c.contacts[i];
    if (spec.type == ContactSpec::Type::kLine) {
      const ContactAlone a = contact_alone(stable, sets, i);
      ++counts[static_cast<int>(a)];
      Drawn d{i, 0, 0, a, true};
      d.ax = m.x(to_double(spec.line.a.x)), d.ay = m.y(to_double(spec.line.a.y));
      d.bx = m.x(to_double(spec.line.b.x)), d.by = m.y(to_double(spec.line.b.y));
      drawn.push_back(d);
    } else if (spec.type == ContactSpec::Type::kPoint) {
      drawn.push_back({i, m.x(to_double(spec.point.at.x)), m.y(to_double(spec.point.at.y)),
                       ContactAlone::kNotCertified, false});
    }
  }
  // Contacts that overlap on one hull edge (a whole edge and a part of it) are drawn in
  // lanes side by side, each lane 6 px farther out, so that every one of them shows.
  {
    std::vector<std::size_t> lane(drawn.size(), 0);
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      if (!drawn[k].line) continue;
      const LineContact& lk = c.contacts[drawn[k].contact].line;
      const Vec2 dk = lk.b - lk.a;
      std::vector<bool> taken;
      for (std::size_t j = 0; j < k; ++j) {
        if (!drawn[j].line) continue;
        const LineContact& lj = c.contacts[drawn[j].contact].line;
        if (sign(cross(dk, lj.a - lk.a)) != 0 || sign(cross(dk, lj.b - lk.a)) != 0) continue;  // another line
        // Overlap along the line, exactly: the projections of the two segments meet.
        const Rational ka = dot(lk.a, dk), kb = dot(lk.b, dk), ja = dot(lj.a, dk), jb = dot(lj.b, dk);
        if (std::max(std::min(ka, kb), std::min(ja, jb)) >= std::min(std::max(ka, kb), std::max(ja, jb))) continue;
        if (taken.size() <= lane[j]) taken.resize(lane[j] + 1, false);
        taken[lane[j]] = true;
      }
      while (lane[k] < taken.size() && taken[lane[k]]) ++lane[k];
    }
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      Drawn& d = drawn[k];
      if (!d.line) continue;
      // Outward in the figure: against the inward normal, whose y turns over with the axis.
      const Vec2& n = c.contacts[d.contact].line.normal;
      const double nx = -to_double(n.x), ny = to_double(n.y), len = std::hypot(nx, ny);
      const double shift = 6.0 * static_cast<double>(lane[k]);
      d.ax += shift * nx / len, d.ay += shift * ny / len, d.bx += shift * nx / len, d.by += shift * ny / len;
      d.x = (d.ax + d.bx) / 2, d.y = (d.ay + d.by) / 2;
    }
  }
  const double ox = kWidth / 2, oy = kPlot / 2;
  std::vector<double> wanted;
  for (const Drawn& d : drawn) wanted.push_back(std::atan2(d.y - oy, d.x - ox));
  // Few labels lie level, each kept its width away from the next along the ring; many
  // are turned along their radius, kept a line apart, in as large a font as the ring
  // holds (at most 13 px, at least 7 px).
  std::size_t longest = 1;
  for (const Drawn& d : drawn) longest = std::max(longest, c.contacts[d.contact].id.size());
  const double level_gap = (7.0 * static_cast<double>(longest) + 8) / kRing;
  const bool level = static_cast<double>(drawn.size()) * level_gap <= 1.6 * kPi;
  const double room = 2 * kPi * kRing / static_cast<double>(std::max<std::size_t>(drawn.size(), 1));
  const double font = level ? 12.0 : std::max(7.0, std::min(13.0, std::floor(room - 2)));
  const std::vector<double> angle = spread(wanted, level ? level_gap : (font + 1.5) / kRing);
  const auto is_marked = [&](std::size_t i) { return std::find(marked.begin(), marked.end(), i) != marked.end(); };
  const auto is_best = [&](std::size_t i) { return std::find(best.begin(), best.end(), i) != best.end(); };

  std::ostringstream s;  // the drawing; the svg element around it once the legend's height is known
  s << "<style>.contact text{stroke:none;font-size:" << svg_whole(font)
    << "px;dominant-baseline:middle}.leader{stroke-width:.6;stroke-opacity:.8;fill:none}</style>\n";
  s << "<title>" << markup_escape(c.name) << ": the part and its contacts</title>\n";
  s << "<path class=\"slider\" d=\"" << path_of(m, vertices) << "\" fill=\"#e4e4e4\" stroke=\"#333\"/>\n";
  std::vector<Vec2> hull;
  for (std::size_t k = 0; k < c.slider.hull_indices().size(); ++k) hull.push_back(c.slider.hull_vertex(k));
  s << "<path class=\"hull\" d=\"" << path_of(m, hull) << "\" fill=\"none\" stroke=\"#777\" stroke-dasharray=\"2 3\"/>\n";
  const SupportRegion& support = c.slider.support();
  if (support.kind == SupportRegion::Kind::kPoints) {
    for (const Vec2& p : support.vertices)
      s << "<rect class=\"leg\" x=\"" << svg_whole(m.x(to_double(p.x)) - 3) << "\" y=\"" << svg_whole(m.y(to_double(p.y)) - 3)
        << "\" width=\"6\" height=\"6\" fill=\"#2a7f2a\"/>\n";
  } else if (support.vertices != vertices) {
    s << "<path class=\"support\" d=\"" << path_of(m, support.vertices)
      << "\" fill=\"none\" stroke=\"#2a7f2a\" stroke-dasharray=\"6 3\"/>\n";
  }
  // Holes: the part's material is not there (no support friction either).
  for (const std::vector<Vec2>& hole : support.holes)
    s << "<path class=\"hole\" d=\"" << path_of(m, hole) << "\" fill=\"#fff\" stroke=\"#333\"/>\n";
  const double cof_x = m.x(0), cof_y = m.y(0);
  s << "<path class=\"cof\" d=\"M" << svg_whole(cof_x - 6) << " " << svg_whole(cof_y) << "h12M" << svg_whole(cof_x) << " "
    << svg_whole(cof_y - 6) << "v12\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
  // The best set's halo under the marked set's outline, both under the contacts, then
  // the contacts, leaders and labels.
  for (const Drawn& d : drawn) {
    if (!d.line || !is_best(d.contact)) continue;
    s << "<path class=\"best\" d=\"M" << svg_whole(d.ax) << " " << svg_whole(d.ay) << "L" << svg_whole(d.bx) << " "
      << svg_whole(d.by) << "\" stroke=\"#e0a800\" stroke-width=\"18\" stroke-linecap=\"round\" stroke-opacity=\".75\"/>\n";
  }
  for (const Drawn& d : drawn) {
    if (!d.line || !is_marked(d.contact)) continue;
    s << "<path d=\"M" << svg_whole(d.ax) << " " << svg_whole(d.ay) << "L" << svg_whole(d.bx) << " " << svg_whole(d.by)
      << "\" stroke=\"#000\" stroke-width=\"10\" stroke-linecap=\"round\"/>\n";
  }
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const Drawn& d = drawn[k];
    const ContactSpec& spec = c.contacts[d.contact];
    const Style st = style_of(d.alone);
    const std::string tip = markup_escape(spec.id) + (d.line ? std::string(": ") + st.words : ": point contact");
    // The group carries the colour and the tooltip; its children only their shapes.
    s << "<g class=\"contact\" stroke=\"" << st.color << "\" fill=\"" << st.color << "\"><title>" << tip << "</title>";
    if (d.line)
      s << "<path d=\"M" << svg_whole(d.ax) << " " << svg_whole(d.ay) << "L" << svg_whole(d.bx) << " "
        << svg_whole(d.by) << "\" stroke-width=\"5\"/>";
    else
      s << "<circle cx=\"" << svg_whole(d.x) << "\" cy=\"" << svg_whole(d.y) << "\" r=\"4\"/>";
    const double a = angle[k], ca = std::cos(a), sa = std::sin(a);
    const double rx = ox + (kRing - 4) * ca, ry = oy + (kRing - 4) * sa;
    s << "<path class=\"leader\" d=\"M" << svg_whole(d.x) << " " << svg_whole(d.y) << "L" << svg_whole(rx) << " "
      << svg_whole(ry) << "\"/>";
    const double lx = ox + kRing * ca, ly = oy + kRing * sa;
    const bool right = ca >= 0, upright = level && std::abs(ca) < 0.25;
    s << "<text x=\"" << svg_whole(lx) << "\" y=\"" << svg_whole(ly + (upright ? 6 * sa : 0)) << "\"";
    if (upright) s << " text-anchor=\"middle\"";
    else if (!right) s << " text-anchor=\"end\"";
    if (!level)
      s << " transform=\"rotate(" << svg_whole((right ? a : a + kPi) * 180 / kPi) << " " << svg_whole(lx) << " "
        << svg_whole(ly) << ")\"";
    s << (is_marked(d.contact) || is_best(d.contact) ? " font-weight=\"bold\"" : "") << ">" << markup_escape(spec.id)
      << "</text></g>\n";
  }
  // The legend: the classes with their counts, then the marks.
  double x = 10, y = kPlot + 14;
  auto item = [&](const std::string& swatch, const std::string& words) {
    const double w = 34 + 6.3 * static_cast<double>(words.size());
    if (x + w > kWidth) x = 10, y += kLegendRow;
    s << "<g transform=\"translate(" << svg_whole(x) << " " << svg_whole(y) << ")\">" << swatch << "<text x=\"28\" y=\"4\">"
      << markup_escape(words) << "</text></g>\n";
    x += w;
  };
  for (ContactAlone a : {ContactAlone::kStlc, ContactAlone::kControllable, ContactAlone::kStable,
                         ContactAlone::kNoDirection, ContactAlone::kNotCertified}) {
    const std::size_t n = counts[static_cast<int>(a)];
    if (n == 0) continue;
    const Style st = style_of(a);
    item(std::string("<path d=\"M0 0h22\" stroke=\"") + st.color + "\" stroke-width=\"5\"/>",
         std::string(st.words) + " (" + std::to_string(n) + ")");
  }
  if (!marked.empty())
    item("<path d=\"M2 0h18\" stroke=\"#000\" stroke-width=\"10\" stroke-linecap=\"round\"/><path d=\"M2 0h18\" "
         "stroke=\"#fff\" stroke-width=\"4\"/>",
         marked_caption);
  if (!best.empty())
    item("<path d=\"M4 0h14\" stroke=\"#e0a800\" stroke-width=\"14\" stroke-linecap=\"round\" stroke-opacity=\".75\"/>",
         best_caption);
  item("<path d=\"M0 0h22\" stroke=\"#777\" stroke-dasharray=\"2 3\"/>", "convex hull");
  item("<path d=\"M5 0h12M11 -6v12\" stroke=\"#000\" stroke-width=\"1.5\"/>", "center of friction");
  if (support.kind == SupportRegion::Kind::kPoints)
    item("<rect x=\"8\" y=\"-3\" width=\"6\" height=\"6\" fill=\"#2a7f2a\"/>", "support legs");
  else if (support.vertices != vertices)
    item("<path d=\"M0 0h22\" stroke=\"#2a7f2a\" stroke-dasharray=\"6 3\"/>", "support region");
  if (!support.holes.empty())
    item("<rect x=\"4\" y=\"-5\" width=\"14\" height=\"10\" fill=\"#fff\" stroke=\"#333\"/>",
         std::to_string(support.holes.size()) + (support.holes.size() == 1 ? " hole" : " holes"));
  const double height = y + 16;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"overview\" viewBox=\"0 0 " << kWidth << " "
      << svg_whole(height) << "\" width=\"" << kWidth << "\" height=\"" << svg_whole(height)
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << s.str() << "</svg>\n";
  return svg.str();
}

}  // namespace pushcert
