#include "reports/simulation_animation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "reports/markup.h"
#include "reports/simulation_plot_svg.h"

namespace pushcert {

namespace {

struct P {
  double x = 0, y = 0;
};

P place(const Eigen::MatrixX3d& pose, Eigen::Index f, P r) {
  const double c = std::cos(pose(f, 2)), s = std::sin(pose(f, 2));
  return {pose(f, 0) + c * r.x - s * r.y, pose(f, 1) + s * r.x + c * r.y};
}

// A body's motion as two nested groups: translate (outer) and rotate (inner), one
// key per frame.
void open_body(std::ostringstream& s, const Eigen::MatrixX3d& pose, const std::string& key_times, double playback) {
  std::ostringstream tr, rot;
  for (Eigen::Index f = 0; f < pose.rows(); ++f) {
    tr << (f ? ";" : "") << svg_px(pose(f, 0)) << "," << svg_px(pose(f, 1));
    rot << (f ? ";" : "") << svg_px(pose(f, 2) * 180 / M_PI);
  }
  s << "<g><animateTransform attributeName=\"transform\" type=\"translate\" calcMode=\"linear\" dur=\""
    << svg_px(playback) << "s\" repeatCount=\"indefinite\" keyTimes=\"" << key_times << "\" values=\"" << tr.str()
    << "\"/>\n";
  s << "<g><animateTransform attributeName=\"transform\" type=\"rotate\" calcMode=\"linear\" dur=\""
    << svg_px(playback) << "s\" repeatCount=\"indefinite\" keyTimes=\"" << key_times << "\" values=\"" << rot.str()
    << "\"/>\n";
}

std::string points_attr(const std::vector<P>& pts) {
  std::ostringstream s;
  for (std::size_t i = 0; i < pts.size(); ++i) s << (i ? " " : "") << svg_px(pts[i].x) << "," << svg_px(pts[i].y);
  return s.str();
}

}  // namespace

std::string simulation_animation_html(const Case& c, const SimulationRequest& request, const PushSimulation& r) {
  const PushTrajectory& t = r.trajectory;
  const Eigen::Index frames = t.time.size();
  // The outline, the feet and the pusher in their bodies' frames (the slider frame at
  // t = 0 for the pusher); the groups move them.
  std::vector<P> outline;
  for (const Vec2& v : c.slider.vertices()) outline.push_back({to_double(v.x), to_double(v.y)});
  LineContact contact;
  for (const ContactSpec& spec : c.contacts)
    if (spec.id == request.contact) contact = spec.line;
  const P a{to_double(contact.a.x), to_double(contact.a.y)}, b{to_double(contact.b.x), to_double(contact.b.y)};
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const P n{-(b.y - a.y) / len, (b.x - a.x) / len};
  const double depth = 0.2 * len;
  const std::vector<P> pusher{a, b, {b.x - depth * n.x, b.y - depth * n.y}, {a.x - depth * n.x, a.y - depth * n.y}};

  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  auto grow = [&](P p) {
    xlo = std::min(xlo, p.x);
    xhi = std::max(xhi, p.x);
    ylo = std::min(ylo, p.y);
    yhi = std::max(yhi, p.y);
  };
  for (Eigen::Index f = 0; f < frames; ++f) {
    for (const P& p : outline) grow(place(t.slider_pose, f, p));
    for (const P& p : pusher) grow(place(t.pusher_pose, f, p));
  }
  const double span = std::max(xhi - xlo, yhi - ylo);
  const double k = 560 / span;  // pixels per case unit
  const double pad = 40;
  const double width = (xhi - xlo) * k + 2 * pad, height = (yhi - ylo) * k + 2 * pad;
  // World to pixels, y up: the drawing's own coordinates stay in case units scaled by k.
  auto scaled = [&](const std::vector<P>& pts) {
    std::vector<P> out;
    for (const P& p : pts) out.push_back({p.x * k, p.y * k});
    return out;
  };
  Eigen::MatrixX3d slider_px = t.slider_pose, pusher_px = t.pusher_pose;
  slider_px.col(0) *= k;
  slider_px.col(1) *= k;
  pusher_px.col(0) *= k;
  pusher_px.col(1) *= k;
  const double total = t.time[frames - 1] > 0 ? t.time[frames - 1] : 1;
  std::ostringstream keys;
  for (Eigen::Index f = 0; f < frames; ++f) {
    const double u = f + 1 == frames ? 1.0 : std::min(1.0, t.time[f] / total);
    keys << (f ? ";" : "") << std::fixed;
    keys.precision(6);
    keys << u;
  }
  const double playback = std::clamp(total / 3, 4.0, 15.0);

  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << markup_escape(c.name + ", contact " + request.contact + ": simulated push") << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:60em}td{padding:0 1em 0 0}</style>\n</head>\n<body>\n";
  s << "<h1>" << markup_escape(c.name) << ", contact " << markup_escape(request.contact) << ": "
    << (r.stuck ? "stuck" : "slipped") << "</h1>\n";
  s << "<p>Pusher twist (" << markup_escape(to_string(request.direction.x)) << ", "
    << markup_escape(to_string(request.direction.y)) << ", " << markup_escape(to_string(request.direction.z))
    << ") in the slider frame, simulated in " << markup_escape(engine_version()) << " (docs/simulate.md). "
    << "The slider (grey) rests on its feet (blue, area proportional to weight) and is pushed by the pusher "
    << "(orange) along the rigid stuck motion; the red line is the path of the center of friction. "
    << "The animation replays the " << frames << " recorded frames in " << display_number(playback)
    << " s.</p>\n";
  s << "<table>\n<tr><td>max slip</td><td>" << display_number(r.max_slip) << "</td></tr>\n<tr><td>max rotation (rad)</td><td>"
    << display_number(r.max_rotation) << "</td></tr>\n<tr><td>max separation</td><td>" << display_number(r.max_separation)
    << "</td></tr>\n<tr><td>stuck tolerance</td><td>" << display_number(r.tolerance)
    << "</td></tr>\n<tr><td>feet</td><td>" << r.feet.size() << " (" << markup_escape(request.feet_source)
    << ")</td></tr>\n<tr><td>steps</td><td>" << r.steps << " of " << display_number(r.duration / r.steps)
    << " s</td></tr>\n</table>\n";
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << svg_px(width) << "\" height=\"" << svg_px(height)
    << "\" viewBox=\"0 0 " << svg_px(width) << " " << svg_px(height) << "\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<g transform=\"matrix(1 0 0 -1 " << svg_px(pad - xlo * k) << " " << svg_px(pad + yhi * k) << ")\">\n";
  std::vector<P> path;
  for (Eigen::Index f = 0; f < frames; ++f) path.push_back({slider_px(f, 0), slider_px(f, 1)});
  open_body(s, slider_px, keys.str(), playback);
  s << "<polygon points=\"" << points_attr(scaled(outline)) << "\" fill=\"#ddd\" stroke=\"#444\" stroke-width=\"1.5\"/>\n";
  double wmax = 0;
  for (const PointMass& f : r.feet) wmax = std::max(wmax, to_double(f.weight));
  for (const PointMass& f : r.feet) {
    const double radius = 3 + 6 * std::sqrt(to_double(f.weight) / wmax);
    s << "<circle cx=\"" << svg_px(to_double(f.at.x) * k) << "\" cy=\"" << svg_px(to_double(f.at.y) * k) << "\" r=\""
      << svg_px(radius) << "\" fill=\"#1f5fbf\" fill-opacity=\"0.7\"/>\n";
  }
  s << "<circle cx=\"0\" cy=\"0\" r=\"4\" fill=\"#c00\"/>\n</g></g>\n";
  open_body(s, pusher_px, keys.str(), playback);
  s << "<polygon points=\"" << points_attr(scaled(pusher)) << "\" fill=\"#f0a040\" stroke=\"#a05000\" stroke-width=\"1.5\"/>\n</g></g>\n";
  s << "<polyline points=\"" << points_attr(path) << "\" fill=\"none\" stroke=\"#c00\" stroke-width=\"1.5\"/>\n";
  s << "</g>\n</svg>\n";
  s << "<h2>Slip and rotation against the distance pushed</h2>\n" << simulation_plot_svg(r);
  s << "</body>\n</html>\n";
  return s.str();
}

}  // namespace pushcert
