#include "reports/reproduction_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "reports/markup.h"

namespace pushcert {

using reproduction::Figure;
using reproduction::ItemResult;
using reproduction::Series;
using reproduction::Status;

namespace {

const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                          "#8c564b", "#e377c2", "#7f7f7f", "#404040"};

const char* color(int k) {
  const int n = static_cast<int>(sizeof kPalette / sizeof kPalette[0]);
  return kPalette[((k % n) + n) % n];
}

std::string command_for(const ItemResult& item) { return "pushcert reproduce --item " + item.id; }

std::string seconds_text(double s) {
  char buf[32];
  if (s < 1)
    std::snprintf(buf, sizeof buf, "%.0f ms", s * 1000);
  else
    std::snprintf(buf, sizeof buf, s < 10 ? "%.2f s" : "%.1f s", s);
  return buf;
}

/// A tick label: plain for moderate values, 1e-k for decades of a log axis.
std::string tick_label(double v, bool log_axis) {
  if (log_axis) {
    const long e = std::lround(v);
    if (e == 0) return "1";
    if (e == 1) return "10";
    return "1e" + std::to_string(e);
  }
  return display_number(v);
}

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -x0, y1 = -x0;
  void add(double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  bool empty() const { return !(x0 <= x1 && y0 <= y1); }
};

/// The figure's points in drawing coordinates (log10 on logarithmic axes); points
/// that a log axis cannot show (zero or negative) and non-finite ones are left out.
std::vector<std::vector<std::array<double, 2>>> transformed(const Figure& f) {
  std::vector<std::vector<std::array<double, 2>>> out;
  for (const Series& s : f.series) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : s.points) {
      double x = p[0], y = p[1];
      if (f.kind == Figure::Kind::kPlot) {
        if (f.log_x) x = x > 0 ? std::log10(x) : std::numeric_limits<double>::quiet_NaN();
        if (f.log_y) y = y > 0 ? std::log10(y) : std::numeric_limits<double>::quiet_NaN();
      }
      if (std::isfinite(x) && std::isfinite(y)) pts.push_back({x, y});
    }
    out.push_back(pts);
  }
  return out;
}

std::vector<double> linear_ticks(double lo, double hi) {
  const double range = hi - lo;
  if (!(range > 0)) return {lo};
  const double raw = range / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) t.push_back(std::abs(v) < 1e-12 * step ? 0 : v);
  return t;
}

std::vector<double> log_ticks(double lo, double hi) {
  const long a = static_cast<long>(std::ceil(lo - 1e-9)), b = static_cast<long>(std::floor(hi + 1e-9));
  const long every = std::max(1L, (b - a) / 7 + 1);
  std::vector<double> t;
  for (long e = a; e <= b; ++e)
    if ((e - a) % every == 0) t.push_back(static_cast<double>(e));
  return t;
}

void draw_series(std::ostringstream& o, const Series& s, const std::vector<std::array<double, 2>>& pts,
                 const std::function<std::array<double, 2>(const std::array<double, 2>&)>& map) {
  if (pts.empty()) return;
  const char* c = color(s.color);
  if (s.style == Series::Style::kMarkers) {
    for (const auto& p : pts) {
      const auto q = map(p);
      o << "<circle cx=\"" << svg_px(q[0]) << "\" cy=\"" << svg_px(q[1]) << "\" r=\"3.5\" fill=\"" << c << "\"/>";
    }
    o << "\n";
    return;
  }
  std::string points;
  for (const auto& p : pts) {
    const auto q = map(p);
    points += svg_px(q[0]) + "," + svg_px(q[1]) + " ";
  }
  if (!points.empty()) points.pop_back();
  if (s.style == Series::Style::kPolygon) {
    o << "<polygon points=\"" << points << "\" fill=\"" << c << "\" fill-opacity=\"0.15\" stroke=\"" << c
      << "\" stroke-width=\"1.2\"/>\n";
  } else {
    o << "<polyline points=\"" << points << "\" fill=\"none\" stroke=\"" << c << "\" stroke-width=\""
      << (s.style == Series::Style::kBold ? "4" : "1.6") << "\" stroke-linecap=\"round\""
      << (s.style == Series::Style::kDashed ? " stroke-dasharray=\"5,4\"" : "") << "/>\n";
  }
}

/// The legend's entries laid out in rows under the drawing: (x, row) per labelled
/// series, with widths estimated from the label's length.
struct LegendLayout {
  std::vector<std::array<double, 2>> at;  // per series: x and row (-1: not listed)
  int rows = 0;
};

LegendLayout layout_legend(const Figure& f, double left, double width) {
  LegendLayout l;
  double x = left;
  int row = 0;
  bool any = false;
  for (const Series& s : f.series) {
    if (s.label.empty()) {
      l.at.push_back({0, -1});
      continue;
    }
    const double w = 24 + 6.2 * static_cast<double>(s.label.size());
    if (any && x + w > left + width) {
      x = left;
      ++row;
    }
    l.at.push_back({x, static_cast<double>(row)});
    x += w;
    any = true;
  }
  l.rows = any ? row + 1 : 0;
  return l;
}

void draw_legend(std::ostringstream& o, const Figure& f, const LegendLayout& l, double top) {
  for (std::size_t k = 0; k < f.series.size(); ++k) {
    if (l.at[k][1] < 0) continue;
    const Series& s = f.series[k];
    const double x = l.at[k][0], y = top + 16 * l.at[k][1];
    o << "<rect x=\"" << svg_px(x) << "\" y=\"" << svg_px(y - 9) << "\" width=\"12\" height=\"10\" fill=\""
      << color(s.color) << "\"/><text x=\"" << svg_px(x + 16) << "\" y=\"" << svg_px(y) << "\" font-size=\"11\">"
      << markup_escape(s.label) << "</text>\n";
  }
}

}  // namespace

std::string reproduction_figure_svg(const Figure& f) {
  const double W = 560, plot_h = f.kind == Figure::Kind::kPlot ? 340 : 380;
  const double left = f.kind == Figure::Kind::kPlot ? 70 : 20, right = 20, top = 34,
               bottom = f.kind == Figure::Kind::kPlot ? 50 : 20;
  const LegendLayout legend = layout_legend(f, left, W - left - right);
  const double H = plot_h + 16 * legend.rows + (legend.rows ? 6 : 0);
  const auto pts = transformed(f);
  Box box;
  for (const auto& s : pts)
    for (const auto& p : s) box.add(p[0], p[1]);
  if (box.empty()) box = Box{0, 0, 1, 1};
  if (box.x1 - box.x0 <= 0) box.x0 -= 0.5, box.x1 += 0.5;
  if (box.y1 - box.y0 <= 0) box.y0 -= 0.5, box.y1 += 0.5;
  const double pad = f.kind == Figure::Kind::kPlot ? 0.05 : 0.1;
  const double px = pad * (box.x1 - box.x0), py = pad * (box.y1 - box.y0);
  box.x0 -= px, box.x1 += px, box.y0 -= py, box.y1 += py;
  double sx = (W - left - right) / (box.x1 - box.x0), sy = (plot_h - top - bottom) / (box.y1 - box.y0);
  double ox = left, oy = top;
  if (f.kind == Figure::Kind::kPlane) {  // equal scales, centred
    const double s = std::min(sx, sy);
    ox += ((W - left - right) - s * (box.x1 - box.x0)) / 2;
    oy += ((plot_h - top - bottom) - s * (box.y1 - box.y0)) / 2;
    sx = sy = s;
  }
  const auto map = [&](const std::array<double, 2>& p) -> std::array<double, 2> {
    return {ox + sx * (p[0] - box.x0), oy + sy * (box.y1 - p[1])};
  };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << svg_px(W) << "\" height=\"" << svg_px(H)
    << "\" viewBox=\"0 0 " << svg_px(W) << " " << svg_px(H) << "\" font-family=\"sans-serif\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << svg_px(W / 2) << "\" y=\"20\" font-size=\"13\" text-anchor=\"middle\">"
    << markup_escape(f.title) << "</text>\n";
  if (f.kind == Figure::Kind::kPlot) {
    const double x_end = W - right, y_end = plot_h - bottom;
    o << "<rect x=\"" << svg_px(left) << "\" y=\"" << svg_px(top) << "\" width=\"" << svg_px(x_end - left)
      << "\" height=\"" << svg_px(y_end - top) << "\" fill=\"none\" stroke=\"#999\"/>\n";
    for (double t : f.log_x ? log_ticks(box.x0, box.x1) : linear_ticks(box.x0, box.x1)) {
      const double x = map({t, box.y0})[0];
      o << "<line x1=\"" << svg_px(x) << "\" y1=\"" << svg_px(y_end) << "\" x2=\"" << svg_px(x) << "\" y2=\""
        << svg_px(y_end + 5) << "\" stroke=\"#999\"/><text x=\"" << svg_px(x) << "\" y=\"" << svg_px(y_end + 18)
        << "\" font-size=\"10\" text-anchor=\"middle\">" << markup_escape(tick_label(t, f.log_x)) << "</text>\n";
    }
    for (double t : f.log_y ? log_ticks(box.y0, box.y1) : linear_ticks(box.y0, box.y1)) {
      const double y = map({box.x0, t})[1];
      o << "<line x1=\"" << svg_px(left - 5) << "\" y1=\"" << svg_px(y) << "\" x2=\"" << svg_px(left) << "\" y2=\""
        << svg_px(y) << "\" stroke=\"#999\"/><text x=\"" << svg_px(left - 8) << "\" y=\"" << svg_px(y + 3)
        << "\" font-size=\"10\" text-anchor=\"end\">" << markup_escape(tick_label(t, f.log_y)) << "</text>\n";
    }
    o << "<text x=\"" << svg_px((left + x_end) / 2) << "\" y=\"" << svg_px(plot_h - 12)
      << "\" font-size=\"11\" text-anchor=\"middle\">" << markup_escape(f.x_label) << "</text>\n";
    o << "<text transform=\"translate(14," << svg_px((top + y_end) / 2)
      << ") rotate(-90)\" font-size=\"11\" text-anchor=\"middle\">" << markup_escape(f.y_label) << "</text>\n";
  }
  for (std::size_t k = 0; k < f.series.size(); ++k) draw_series(o, f.series[k], pts[k], map);
  draw_legend(o, f, legend, plot_h + 10);
  o << "</svg>\n";
  return o.str();
}

std::string reproduction_figure_path(const ItemResult& item, std::size_t k) {
  return "figures/" + item.id + "-" + std::to_string(k) + ".svg";
}

std::string reproduction_json(const std::vector<ItemResult>& items, const ReproductionRun& run) {
  nlohmann::ordered_json doc;
  doc["seed"] = run.seed;
  doc["seconds"] = std::round(run.seconds * 100) / 100;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ItemResult& i : items) {
    nlohmann::ordered_json e;
    e["id"] = i.id;
    e["claim"] = i.claim;
    e["section"] = i.section;
    e["status"] = reproduction::to_string(i.status);
    e["instances"] = i.instances;
    e["detail"] = i.detail;
    e["seconds"] = std::round(i.seconds * 100) / 100;
    e["command"] = command_for(i);
    nlohmann::ordered_json facts = nlohmann::ordered_json::array();
    for (const auto& f : i.facts) facts.push_back({{"name", f.name}, {"value", f.value}});
    e["facts"] = facts;
    list.push_back(e);
  }
  doc["items"] = list;
  return doc.dump(2) + "\n";
}

namespace {

long count_status(const std::vector<ItemResult>& items, Status s) {
  return std::count_if(items.begin(), items.end(), [s](const ItemResult& i) { return i.status == s; });
}

std::string summary_sentence(const std::vector<ItemResult>& items, const ReproductionRun& run) {
  return std::to_string(count_status(items, Status::kReproduced)) + " reproduced, " +
         std::to_string(count_status(items, Status::kFailed)) + " failed, " +
         std::to_string(count_status(items, Status::kNotRun)) + " not run, in " + seconds_text(run.seconds) +
         " (seed " + std::to_string(run.seed) + ").";
}

const char* kIntro =
    "Each item is one claim of Lynch and Mason, \"Stable Pushing: Mechanics, Controllability, and Planning\" "
    "(IJRR 1996), run as an experiment by pushcert on seeded generated families and on the paper's own examples. "
    "Where the claim is exact the check is exact (rational arithmetic); where it is not, the error is measured. "
    "An item is reproduced when the experiment agrees with the claim on every instance, and failed otherwise: a "
    "failure is reported, never hidden.";

}  // namespace

std::string reproduction_html(const std::vector<ItemResult>& items, const ReproductionRun& run) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<title>pushcert: reproduction of Lynch and Mason (1996)</title>\n<style>\n"
       "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.45;color:#222}\n"
       "table{border-collapse:collapse;margin:0.6em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;"
       "vertical-align:top}\nth{background:#f3f3f3}code{background:#f5f5f5;padding:1px 4px}\n"
       "td.nowrap,td.nowrap code{white-space:nowrap}\n"
       ".reproduced{color:#1a7f37;font-weight:bold}.failed{color:#c62828;font-weight:bold}"
       ".not_run{color:#777}\nfigure{display:inline-block;margin:0.5em 1em 0.5em 0;max-width:560px;"
       "vertical-align:top}\nfigcaption{font-size:0.88em;color:#444}section{border-top:1px solid #ddd;"
       "margin-top:1.6em}\n</style>\n</head>\n<body>\n";
  o << "<h1>Reproduction of Lynch and Mason (1996)</h1>\n<p>" << markup_escape(kIntro) << "</p>\n";
  o << "<p><strong>" << markup_escape(summary_sentence(items, run)) << "</strong> Rerun everything with <code>"
    << "pushcert reproduce -o DIR</code>, one item with the command in its row.</p>\n";
  o << "<table>\n<tr><th>item</th><th>claim</th><th>status</th><th>instances</th><th>time</th><th>rerun</th></tr>\n";
  for (const ItemResult& i : items) {
    const char* st = reproduction::to_string(i.status);
    o << "<tr><td><a href=\"#" << markup_escape(i.id) << "\">" << markup_escape(i.id) << "</a></td><td>"
      << markup_escape(i.claim) << "</td><td class=\"" << st << "\">" << st << "</td><td>" << i.instances
      << "</td><td class=\"nowrap\">" << (i.status == Status::kNotRun ? "" : seconds_text(i.seconds))
      << "</td><td class=\"nowrap\"><code>" << markup_escape(command_for(i)) << "</code></td></tr>\n";
  }
  o << "</table>\n";
  for (const ItemResult& i : items) {
    const char* st = reproduction::to_string(i.status);
    o << "<section id=\"" << markup_escape(i.id) << "\">\n<h2>" << markup_escape(i.id) << ": "
      << markup_escape(i.section) << " <span class=\"" << st << "\">" << st << "</span></h2>\n";
    o << "<p><strong>Claim.</strong> " << markup_escape(i.claim) << "</p>\n";
    if (i.status == Status::kNotRun) {
      o << "<p>Not run in this report. <code>" << markup_escape(command_for(i)) << "</code></p>\n</section>\n";
      continue;
    }
    o << "<p><strong>Experiment.</strong> " << markup_escape(i.experiment) << "</p>\n";
    o << "<p><strong>Result.</strong> " << markup_escape(i.result) << "</p>\n";
    if (!i.facts.empty()) {
      o << "<table>\n";
      for (const auto& f : i.facts)
        o << "<tr><td>" << markup_escape(f.name) << "</td><td>" << markup_escape(f.value) << "</td></tr>\n";
      o << "</table>\n";
    }
    for (const Figure& f : i.figures)
      o << "<figure>\n" << reproduction_figure_svg(f) << "<figcaption>" << markup_escape(f.caption)
        << "</figcaption>\n</figure>\n";
    o << "<p>" << i.instances << " instances, " << seconds_text(i.seconds) << ". Rerun: <code>"
      << markup_escape(command_for(i)) << "</code></p>\n</section>\n";
  }
  o << "</body>\n</html>\n";
  return o.str();
}

namespace {

/// Table cells may not hold a raw '|' or a line break.
std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

}  // namespace

std::string reproduction_markdown(const std::vector<ItemResult>& items, const ReproductionRun& run) {
  std::ostringstream o;
  o << "# Reproduction of Lynch and Mason (1996)\n\n" << kIntro << "\n\n";
  o << "**" << summary_sentence(items, run) << "** Rerun everything with `pushcert reproduce -o DIR`, one item with "
       "the command in its row. The same report as one HTML page: `report.html`.\n\n";
  o << "| item | claim | status | instances | time | rerun |\n|---|---|---|---|---|---|\n";
  for (const ItemResult& i : items)
    o << "| [" << i.id << "](#" << i.id << ") | " << md_cell(i.claim) << " | " << reproduction::to_string(i.status)
      << " | " << i.instances << " | " << (i.status == Status::kNotRun ? "" : seconds_text(i.seconds)) << " | `"
      << command_for(i) << "` |\n";
  for (const ItemResult& i : items) {
    o << "\n## " << i.id << "\n\n*" << i.section << "*: **" << reproduction::to_string(i.status) << "**\n\n";
    o << "**Claim.** " << i.claim << "\n\n";
    if (i.status == Status::kNotRun) {
      o << "Not run in this report: `" << command_for(i) << "`.\n";
      continue;
    }
    o << "**Experiment.** " << i.experiment << "\n\n**Result.** " << i.result << "\n\n";
    if (!i.facts.empty()) {
      o << "| quantity | value |\n|---|---|\n";
      for (const auto& f : i.facts) o << "| " << md_cell(f.name) << " | " << md_cell(f.value) << " |\n";
      o << "\n";
    }
    for (std::size_t k = 0; k < i.figures.size(); ++k)
      o << "![" << i.figures[k].title << "](" << reproduction_figure_path(i, k) << ")\n\n*" << i.figures[k].caption
        << "*\n\n";
    o << i.instances << " instances, " << seconds_text(i.seconds) << ". Rerun: `" << command_for(i) << "`\n";
  }
  return o.str();
}

}  // namespace pushcert
