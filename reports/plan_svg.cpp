#include "reports/plan_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/planning/motion.h"
#include "reports/markup.h"

namespace pushcert {

namespace {

constexpr double kWidth = 900;  // plot width in pixels
constexpr double kMargin = 20;
constexpr double kHeader = 40;
constexpr double kLegend = 28;

std::string px(double v) { return svg_px(v); }

struct View {
  double x0, y1, scale;
  double X(double x) const { return kMargin + (x - x0) * scale; }
  double Y(double y) const { return kHeader + (y1 - y) * scale; }
};

std::string points(const View& v, const std::vector<Vec2>& body, const Pose& q) {
  const double c = std::cos(q.theta), s = std::sin(q.theta);
  std::string out;
  for (const Vec2& p : body) {
    const double x = to_double(p.x), y = to_double(p.y);
    out += px(v.X(q.x + c * x - s * y)) + "," + px(v.Y(q.y + s * x + c * y)) + " ";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

}  // namespace

std::string plan_svg(const Planner& planner, const PlanResult& r) {
  const Scene& sc = planner.scene();
  const double x0 = to_double(sc.workspace_min.x), y0 = to_double(sc.workspace_min.y);
  const double x1 = to_double(sc.workspace_max.x), y1 = to_double(sc.workspace_max.y);
  const View v{x0, y1, kWidth / (x1 - x0)};
  const double height = kHeader + (y1 - y0) * v.scale + kLegend + 2 * kMargin;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(kWidth + 2 * kMargin) << "\" height=\"" << px(height)
    << "\" viewBox=\"0 0 " << px(kWidth + 2 * kMargin) << " " << px(height) << "\" font-family=\"sans-serif\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::ostringstream title;
  title << sc.name << ": " << to_string(sc.pusher.kind) << " pusher, " << to_string(r.status);
  if (r.status == PlanStatus::kFound)
    title << ", cost " << r.plan.cost << " (a=" << sc.cost.a << ", b=" << sc.cost.b
          << ", c=" << (sc.cost.c ? std::to_string(*sc.cost.c) : std::string("inf")) << "), " << r.plan.segments.size()
          << " pushes";
  o << "<text x=\"" << px(kMargin) << "\" y=\"26\" font-size=\"16\">" << markup_escape(title.str()) << "</text>\n";
  o << "<rect x=\"" << px(v.X(x0)) << "\" y=\"" << px(v.Y(y1)) << "\" width=\"" << px((x1 - x0) * v.scale)
    << "\" height=\"" << px((y1 - y0) * v.scale) << "\" fill=\"#fbfbf8\" stroke=\"#222\" stroke-width=\"2\"/>\n";
  for (const auto& ob : sc.obstacles) {
    o << "<polygon points=\"" << points(v, ob, Pose{0, 0, 0}) << "\" fill=\"#8c8c8c\" stroke=\"#333\"/>\n";
  }
  // Goal neighbourhood (position tolerance) and goal pose.
  o << "<circle cx=\"" << px(v.X(sc.goal.x)) << "\" cy=\"" << px(v.Y(sc.goal.y)) << "\" r=\""
    << px(sc.goal_position_tolerance * v.scale) << "\" fill=\"#d8f0d8\" stroke=\"#2a7f2a\"/>\n";
  const std::vector<Vec2>& body = planner.shape().slider;
  o << "<polygon points=\"" << points(v, body, sc.goal) << "\" fill=\"none\" stroke=\"#2a7f2a\" stroke-width=\"2\" stroke-dasharray=\"6 4\"/>\n";
  // The slider along the path, at intervals.
  std::vector<std::pair<Pose, std::size_t>> drawn;
  std::string path = px(v.X(sc.start.x)) + "," + px(v.Y(sc.start.y));
  double total = 0;
  for (const PlanSegment& s : r.plan.segments) total += s.length;
  const double every = std::max(sc.search.step, total / 24);
  double next = 0, done = 0;
  for (const PlanSegment& s : r.plan.segments) {
    const int pieces = std::max(1, static_cast<int>(std::ceil(s.length / (sc.search.step / 2))));
    for (int k = 0; k <= pieces; ++k) {
      const double t = s.length * k / pieces;
      const Pose q = advance(s.start, s.twist, t);
      path += " " + px(v.X(q.x)) + "," + px(v.Y(q.y));
      if (done + t >= next - 1e-9) {
        drawn.push_back({q, s.contact});
        next += every;
      }
    }
    done += s.length;
  }
  for (const auto& [q, contact] : drawn) {
    o << "<polygon points=\"" << points(v, body, q) << "\" fill=\"none\" stroke=\"#3b7dd8\" stroke-opacity=\"0.55\"/>\n";
    const LineContact& lc = sc.slider_case.contacts[contact].line;
    o << "<polyline points=\"" << points(v, {lc.a, lc.b}, q) << "\" stroke=\"#b00020\" stroke-width=\"3\" stroke-opacity=\"0.6\"/>\n";
  }
  o << "<polyline points=\"" << path << "\" fill=\"none\" stroke=\"#173f8a\" stroke-width=\"1.5\"/>\n";
  // Start: slider filled, with the pusher (outline, else a bar on the first contact).
  o << "<polygon points=\"" << points(v, body, sc.start) << "\" fill=\"#e4e4e4\" fill-opacity=\"0.8\" stroke=\"#333\" stroke-width=\"2\"/>\n";
  if (!planner.shape().pusher.empty())
    o << "<polygon points=\"" << points(v, planner.shape().pusher, sc.start) << "\" fill=\"#f2c94c\" stroke=\"#7a5c00\"/>\n";
  if (!r.plan.segments.empty()) {
    const LineContact& lc = sc.slider_case.contacts[r.plan.segments[0].contact].line;
    o << "<polyline points=\"" << points(v, {lc.a, lc.b}, sc.start) << "\" stroke=\"#b00020\" stroke-width=\"5\"/>\n";
  }
  const double ly = height - kMargin - 6;
  o << "<text x=\"" << px(kMargin) << "\" y=\"" << px(ly) << "\" font-size=\"12\">"
    << markup_escape("grey: obstacles; filled: start (pusher in red/yellow); blue: slider along the path; red bars: "
                     "pushed edge; green: goal pose and its position tolerance")
    << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace pushcert
