#include "reports/cor_plane_svg.h"

#include "reports/markup.h"

namespace pushcert {

std::string cor_polygon(const CorFrame& f, const std::vector<Vec2>& pts, const std::string& style) {
  std::string s = "<polygon points=\"";
  for (std::size_t i = 0; i < pts.size(); ++i)
    s += (i ? " " : "") + svg_px(f.X(to_double(pts[i].x))) + "," + svg_px(f.Y(to_double(pts[i].y)));
  return s + "\" " + style + "/>\n";
}

void cor_overlay(std::ostringstream& o, const CorFrame& f, const Slider& slider, const StableRegion& region,
                 const std::string& title) {
  const auto px = [](double v) { return svg_px(v); };
  o << cor_polygon(f, slider.vertices(), "fill=\"none\" stroke=\"#333333\" stroke-width=\"1.5\"");
  if (slider.support().kind == SupportRegion::Kind::kPolygon && slider.support().vertices != slider.vertices())
    o << cor_polygon(f, slider.support().vertices, "fill=\"none\" stroke=\"#2a7f2a\" stroke-dasharray=\"4 3\"");
  if (slider.support().kind == SupportRegion::Kind::kPoints)
    for (const Vec2& p : slider.support().vertices)
      o << "<circle cx=\"" << px(f.X(to_double(p.x))) << "\" cy=\"" << px(f.Y(to_double(p.y)))
        << "\" r=\"3\" fill=\"#2a7f2a\"/>\n";
  o << "<line x1=\"" << px(f.X(to_double(region.contact.a.x))) << "\" y1=\"" << px(f.Y(to_double(region.contact.a.y)))
    << "\" x2=\"" << px(f.X(to_double(region.contact.b.x))) << "\" y2=\"" << px(f.Y(to_double(region.contact.b.y)))
    << "\" stroke=\"#b00020\" stroke-width=\"3\"/>\n";
  o << "<circle cx=\"" << px(f.X(0)) << "\" cy=\"" << px(f.Y(0)) << "\" r=\"3.5\" fill=\"#000000\"/>\n";
  o << "<text x=\"" << px(f.x0) << "\" y=\"" << px(f.y0 - 8) << "\" font-size=\"14\">" << markup_escape(title)
    << "</text>\n";
}

void cor_text_lines(std::ostringstream& o, double x, double y, const std::vector<std::string>& lines) {
  for (const std::string& l : lines) {
    o << "<text x=\"" << svg_px(x) << "\" y=\"" << svg_px(y) << "\" font-size=\"12\">" << markup_escape(l)
      << "</text>\n";
    y += 20;
  }
}

}  // namespace pushcert
