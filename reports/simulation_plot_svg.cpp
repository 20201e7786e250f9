#include "reports/simulation_plot_svg.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "reports/markup.h"

namespace pushcert {

namespace {

constexpr double kWidth = 640, kPanel = 200, kLeft = 70, kRight = 20, kTop = 30, kGap = 50;

struct Series {
  const Eigen::VectorXd* y;
  const char* colour;
  const char* label;
};

// One panel: series against x, with dashed horizontal lines at `marks`.
void panel(std::ostringstream& s, double top, const Eigen::VectorXd& x, const std::vector<Series>& ys,
           const std::vector<double>& marks, const std::string& title) {
  double xmax = x.size() > 0 ? x.maxCoeff() : 1, ymin = 0, ymax = 0;
  for (const Series& q : ys)
    if (q.y->size() > 0) {
      ymin = std::min(ymin, q.y->minCoeff());
      ymax = std::max(ymax, q.y->maxCoeff());
    }
  for (double m : marks) {
    ymin = std::min(ymin, m);
    ymax = std::max(ymax, m);
  }
  if (!(xmax > 0)) xmax = 1;
  if (!(ymax > ymin)) ymax = ymin + 1;
  const double pad = 0.05 * (ymax - ymin);
  ymin -= pad;
  ymax += pad;
  const double w = kWidth - kLeft - kRight;
  auto px = [&](double v) { return svg_px(kLeft + w * v / xmax); };
  auto py = [&](double v) { return svg_px(top + kPanel * (ymax - v) / (ymax - ymin)); };
  s << "<text x=\"" << svg_px(kLeft) << "\" y=\"" << svg_px(top - 8) << "\" font-size=\"13\">" << markup_escape(title)
    << "</text>\n";
  s << "<rect x=\"" << svg_px(kLeft) << "\" y=\"" << svg_px(top) << "\" width=\"" << svg_px(w) << "\" height=\""
    << svg_px(kPanel) << "\" fill=\"none\" stroke=\"#888\"/>\n";
  s << "<line x1=\"" << px(0) << "\" y1=\"" << py(0) << "\" x2=\"" << px(xmax) << "\" y2=\"" << py(0)
    << "\" stroke=\"#ccc\"/>\n";
  for (double m : marks)
    s << "<line x1=\"" << px(0) << "\" y1=\"" << py(m) << "\" x2=\"" << px(xmax) << "\" y2=\"" << py(m)
      << "\" stroke=\"#c00\" stroke-dasharray=\"4 3\"/>\n";
  s << "<text x=\"" << svg_px(kLeft - 4) << "\" y=\"" << py(ymax - pad) << "\" font-size=\"11\" text-anchor=\"end\">"
    << display_number(ymax - pad) << "</text>\n";
  s << "<text x=\"" << svg_px(kLeft - 4) << "\" y=\"" << py(ymin + pad)
    << "\" font-size=\"11\" text-anchor=\"end\">" << display_number(ymin + pad) << "</text>\n";
  s << "<text x=\"" << px(xmax) << "\" y=\"" << svg_px(top + kPanel + 14) << "\" font-size=\"11\" text-anchor=\"end\">"
    << display_number(xmax) << "</text>\n";
  s << "<text x=\"" << px(0) << "\" y=\"" << svg_px(top + kPanel + 14) << "\" font-size=\"11\">0</text>\n";
  double ly = top + 14;
  for (const Series& q : ys) {
    s << "<polyline fill=\"none\" stroke=\"" << q.colour << "\" stroke-width=\"1.5\" points=\"";
    for (Eigen::Index i = 0; i < x.size(); ++i) s << (i ? " " : "") << px(x[i]) << "," << py((*q.y)[i]);
    s << "\"/>\n";
    s << "<text x=\"" << svg_px(kLeft + w - 6) << "\" y=\"" << svg_px(ly) << "\" font-size=\"11\" fill=\"" << q.colour
      << "\" text-anchor=\"end\">" << q.label << "</text>\n";
    ly += 14;
  }
}

}  // namespace

std::string simulation_plot_svg(const PushSimulation& r) {
  const PushTrajectory& t = r.trajectory;
  const double height = kTop + 2 * kPanel + kGap + 30;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << svg_px(kWidth) << "\" height=\"" << svg_px(height)
    << "\" viewBox=\"0 0 " << svg_px(kWidth) << " " << svg_px(height) << "\" font-family=\"sans-serif\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  panel(s, kTop, t.distance, {{&t.slip, "#1f5fbf", "slip along the contact"}, {&t.separation, "#2a9d4a", "separation"}},
        {r.tolerance, -r.tolerance},
        std::string("relative to the rigid stuck motion (case units; dashed: the stuck tolerance) - ") +
            (r.stuck ? "stuck" : "slipped"));
  panel(s, kTop + kPanel + kGap, t.distance, {{&t.rotation, "#b5532a", "rotation (rad)"}}, {},
        "relative rotation (rad) against the distance pushed (case units)");
  s << "</svg>\n";
  return s.str();
}

}  // namespace pushcert
