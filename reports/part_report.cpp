#include "reports/part_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "reports/certificate_json.h"
#include "reports/markup.h"
#include "reports/stable_json.h"
#include "reports/stable_svg.h"

namespace pushcert {

namespace {

struct U3 {
  double x, y, z;
};

U3 unit(const Vec3& v) {
  const double x = to_double(v.x), y = to_double(v.y), z = to_double(v.z);
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

std::string show(const Vec3& v) { return "(" + to_string(v.x) + ", " + to_string(v.y) + ", " + to_string(v.z) + ")"; }
std::string show(const Vec2& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

const char* kColors[] = {"#3b6fb6", "#c0504d", "#4f9a59", "#8064a2", "#d08a2e", "#3aa6a6", "#8c6d46", "#b0467e"};

// Map coordinates of a direction: longitude atan2(vy, vx) and latitude asin(w/|v|).
struct LonLat {
  double lon, lat;  // radians
};
LonLat lonlat(const U3& u) { return {std::atan2(u.y, u.x), std::asin(std::max(-1.0, std::min(1.0, u.z)))}; }

}  // namespace

std::string direction_sphere_svg(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& v) {
  // Equirectangular map of the velocity sphere: longitude = direction of (vx, vy),
  // latitude = asin(w / |v|). Translations lie on the equator, ccw rotations above,
  // cw below, the pure spins at the poles. Cones are drawn by testing the centers of
  // map cells against their half-spaces (a drawing adapter in doubles).
  const double left = 50, top = 30, width = 720, height = 360;
  const int cols = 240, rows = 120;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 820 470\" width=\"820\" height=\"470\" "
       "font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(width) << "\" height=\"" << num(height)
    << "\" fill=\"#fafafa\" stroke=\"#444\"/>\n";
  auto px = [&](double lon) { return left + (lon + M_PI) / (2 * M_PI) * width; };
  auto py = [&](double lat) { return top + (M_PI / 2 - lat) / M_PI * height; };
  for (std::size_t k = 0; k < v.contacts.size(); ++k) {
    const std::size_t i = v.contacts[k];
    const PolyhedralCone& cone = stable[i].region->cone;
    const char* color = kColors[k % 8];
    std::vector<U3> normals;
    for (const Vec3& n : cone.halfspaces()) normals.push_back(unit(n));
    s << "<g class=\"cone\" fill=\"" << color << "\" fill-opacity=\"0.45\" shape-rendering=\"crispEdges\">";
    if (cone.dimension() == 3) {
      for (int r = 0; r < rows; ++r) {
        const double lat = M_PI / 2 - (r + 0.5) * M_PI / rows;
        int run = -1;
        for (int col = 0; col <= cols; ++col) {
          bool inside = false;
          if (col < cols) {
            const double lon = -M_PI + (col + 0.5) * 2 * M_PI / cols;
            const U3 d{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
            inside = true;
            for (const U3& n : normals) inside = inside && n.x * d.x + n.y * d.y + n.z * d.z >= 0;
          }
          if (inside && run < 0) run = col;
          if (!inside && run >= 0) {
            s << "<rect x=\"" << num(left + run * width / cols) << "\" y=\"" << num(top + r * height / rows)
              << "\" width=\"" << num((col - run) * width / cols) << "\" height=\"" << num(height / rows + 0.2) << "\"/>";
            run = -1;
          }
        }
      }
    }
    s << "</g>\n";
    for (const Vec3& ray : cone.rays()) {
      const LonLat ll = lonlat(unit(ray));
      s << "<circle cx=\"" << num(px(ll.lon)) << "\" cy=\"" << num(py(ll.lat)) << "\" r=\"3.5\" fill=\"" << color << "\"/>\n";
    }
    s << "<rect x=\"" << num(left + 150 * (k % 4)) << "\" y=\"" << num(top + height + 40 + 18 * (k / 4))
      << "\" width=\"12\" height=\"12\" fill=\"" << color << "\" fill-opacity=\"0.6\"/><text x=\""
      << num(left + 16 + 150 * (k % 4)) << "\" y=\"" << num(top + height + 50 + 18 * (k / 4)) << "\">"
      << markup_escape(c.contacts[i].id) << "</text>\n";
  }
  // Grid: the equator (translations) and the meridians of the axis directions.
  s << "<line x1=\"" << num(left) << "\" y1=\"" << num(py(0)) << "\" x2=\"" << num(left + width) << "\" y2=\"" << num(py(0))
    << "\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>\n";
  const char* lon_labels[5] = {"-x", "-y", "+x", "+y", "-x"};
  for (int q = 0; q <= 4; ++q) {
    const double x = left + q * width / 4;
    s << "<line x1=\"" << num(x) << "\" y1=\"" << num(top) << "\" x2=\"" << num(x) << "\" y2=\"" << num(top + height)
      << "\" stroke=\"#ddd\"/><text x=\"" << num(x) << "\" y=\"" << num(top + height + 16)
      << "\" text-anchor=\"middle\" fill=\"#666\">" << lon_labels[q] << "</text>\n";
  }
  s << "<text x=\"" << num(left + width + 6) << "\" y=\"" << num(py(0) + 4) << "\" fill=\"#444\">w = 0</text>\n"
    << "<text x=\"" << num(left + width + 6) << "\" y=\"" << num(top + 10) << "\" fill=\"#444\">ccw</text>\n"
    << "<text x=\"" << num(left + width + 6) << "\" y=\"" << num(top + height) << "\" fill=\"#444\">cw</text>\n"
    << "<text x=\"" << num(left) << "\" y=\"18\" fill=\"#222\">The direction set on the velocity sphere: "
       "longitude = direction of (vx, vy), latitude = asin(w/|v|); x marks the witness directions</text>\n";
  std::vector<std::pair<Vec3, std::string>> marks;
  if (v.controllable) {
    marks.push_back({v.controllability.v1.v, "v1"});
    marks.push_back({v.controllability.v2.v, "v2"});
  }
  if (v.stlc)
    for (std::size_t k = 0; k < v.stlc_witness.directions.size(); ++k)
      marks.push_back({v.stlc_witness.directions[k].v, "d" + std::to_string(k + 1)});
  for (std::size_t k = 0; k < marks.size(); ++k) {
    const LonLat ll = lonlat(unit(marks[k].first));
    const double x = px(ll.lon), y = py(ll.lat);
    s << "<g class=\"witness\"><path d=\"M" << num(x - 5) << "," << num(y - 5) << " L" << num(x + 5) << "," << num(y + 5)
      << " M" << num(x - 5) << "," << num(y + 5) << " L" << num(x + 5) << "," << num(y - 5)
      << "\" stroke=\"#000\" stroke-width=\"2\"/><text x=\"" << num(x + 6) << "\" y=\"" << num(y - 6 - 12 * (k % 2))
      << "\">" << marks[k].second << "</text></g>\n";
  }
  s << "</svg>\n";
  return s.str();
}

namespace {

std::string describe_direction(const Case& c, const SetDirection& d) {
  std::string text = show(d.v) + " from " + markup_escape(c.contacts[d.contact].id);
  if (sign(d.v.z) == 0) return text + " (translation)";
  const Vec2 cor = rotation_center(d.v);
  return text + " (" + (sign(d.v.z) > 0 ? "ccw" : "cw") + " about " + show(cor) + ")";
}

std::string ids(const Case& c, const std::vector<std::size_t>& set) {
  std::string out;
  for (std::size_t i : set) out += (out.empty() ? "" : ", ") + c.contacts[i].id;
  return "{" + out + "}";
}

std::string verdict_text(const Case& c, const SetVerdicts& v) {
  std::ostringstream s;
  const ControllabilityWitness& cw = v.controllability;
  if (v.controllable) {
    s << "<p><b>Controllable</b> (and accessible, small-time accessible): the set contains "
      << describe_direction(c, cw.v1) << " and " << describe_direction(c, cw.v2)
      << ", not both translations and not opposite, so by Prop. 2 the slider can be pushed from any pose to any "
         "other in the obstacle-free plane.</p>\n";
  } else if (cw.kind == ControllabilityWitness::Kind::kTranslationsOnly) {
    s << "<p><b>Not controllable</b> (" << cw.reason << "): every direction of the set is a translation ("
      << "w = 0, shown by bounds with normals (0,0,1) and (0,0,-1) on every contact), so the slider cannot be "
         "rotated (Prop. 1).</p>\n";
  } else {
    s << "<p><b>Not controllable</b> (" << cw.reason << "): every direction lies on the line through "
      << show(cw.line) << " (Prop. 1).</p>\n";
  }
  const StlcWitness& sw = v.stlc_witness;
  if (v.stlc) {
    s << "<p><b>Small-time locally controllable</b>: the directions ";
    for (std::size_t k = 0; k < sw.directions.size(); ++k)
      s << (k ? ", " : "") << "d" << k + 1 << " = " << describe_direction(c, sw.directions[k]);
    s << " have two independent pairs of opposite vectors in their positive span, one of them rotating: they "
         "positively span a great circle outside w = 0 (Prop. 4, Corollary 2).</p>\n";
  } else if (sw.kind == StlcWitness::Kind::kOneSense) {
    s << "<p><b>Not small-time locally controllable</b>: the slider turns " << (sign(sw.normals[0].z) > 0 ? "counterclockwise" : "clockwise")
      << " only (every direction has " << (sign(sw.normals[0].z) > 0 ? "w &gt;= 0" : "w &lt;= 0")
      << "), so no great circle outside w = 0 is positively spanned (Prop. 4).</p>\n";
  } else {
    s << "<p><b>Not small-time locally controllable</b>: every direction v satisfies n . v &gt;= 0 and m . v &gt;= 0 "
         "for n = "
      << show(sw.normals[0]) << ", m = " << show(sw.normals[1])
      << ": the positive span lies in a wedge and contains no great circle (Prop. 4).</p>\n";
  }
  if (!v.theorems.theorem5_contacts.empty())
    s << "<p>Theorem 5 holds for " << markup_escape(ids(c, v.theorems.theorem5_contacts))
      << " (a pure force inside F).</p>\n";
  if (v.theorems.theorem7)
    s << "<p>Theorem 7 holds: the interior pure forces positively span the plane of pure forces.</p>\n";
  return s.str();
}

std::string describe_push(const Case& c, const ForcePush& p) {
  const Vec3 w = p.wrench();
  return "force " + show(p.force) + " at " + show(p.at) + " by " + markup_escape(c.contacts[p.contact].id) +
         " (moment " + to_string(w.z) + ")";
}

std::string point_verdict_text(const Case& c, const PointSetVerdicts& v) {
  std::ostringstream s;
  s << "<p>Point pushing (Section 3.2), for any bounded support distribution. ";
  using CK = PointSetVerdicts::ControlKind;
  if (v.controllable)
    s << "<b>Controllable</b> (Prop. 5): the pusher can apply the " << describe_push(c, v.f1) << " and the "
      << describe_push(c, v.f2) << ", not both through the COF and not opposite.";
  else if (v.control_kind == CK::kPureOnly)
    s << "<b>Not controllable</b>: every force the pusher can apply passes through the COF.";
  else
    s << "<b>Not controllable</b>: every force the pusher can apply has the wrench direction " << show(v.line) << ".";
  s << "</p>\n<p>";
  using SK = PointSetVerdicts::StlcKind;
  switch (v.stlc_kind) {
    case SK::kOppositePairs:
      s << "<b>Small-time locally controllable</b>: opposite force pairs ";
      for (std::size_t k = 0; k < v.pairs.size(); ++k)
        s << (k ? "; " : "") << describe_push(c, v.pairs[k].plus) << " against the " << describe_push(c, v.pairs[k].minus);
      s << (v.spin.empty() ? " map to two pairs of opposite velocities spanning a great circle outside w = 0"
                           : ", with forces of both moment signs, positively span the velocity sphere")
        << " (Theorem 3's argument, Prop. 4).";
      break;
    case SK::kPureOnly:
      s << "<b>Not small-time locally controllable</b>: the slider cannot rotate.";
      break;
    case SK::kOneSense:
      s << "<b>Not small-time locally controllable</b>: every force has a moment of one sign, so the slider turns "
        << (v.ccw_only ? "counterclockwise" : "clockwise") << " only.";
      break;
    case SK::kOneLine:
      s << "<b>Not small-time locally controllable</b>: every force has the wrench direction " << show(v.line)
        << " or its opposite, so the velocities lie on one line.";
      break;
    case SK::kUndetermined:
      s << "STLC <b>undetermined</b>: the forces give no two independent opposite pairs and turn both ways; the "
           "answer depends on the support distribution.";
      break;
  }
  s << "</p>\n";
  return s.str();
}

const char* kStyle =
    "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}"
    "h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}"
    "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.3em .6em;text-align:left}"
    ".yes{color:#1a7f37;font-weight:bold}.no{color:#b42318;font-weight:bold}"
    "pre{background:#f6f8fa;padding:.8em;overflow:auto;font-size:.85em}"
    ".checked{background:#e7f5ea;padding:.4em .8em;border-left:4px solid #1a7f37}"
    ".unchecked{background:#fdecea;padding:.4em .8em;border-left:4px solid #b42318}"
    "svg{max-width:100%;height:auto}";

}  // namespace

std::string part_report_html(const Case& c, const std::vector<ContactStable>& stable,
                             const std::vector<SetVerdicts>& sets, const std::vector<CheckerResult>& checks,
                             const MinimalSets& minimal, const std::vector<PointSetVerdicts>& point_sets,
                             const std::vector<CheckerResult>& point_checks) {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>pushcert: "
    << markup_escape(c.name) << "</title><style>" << kStyle << "</style></head><body>\n";
  s << "<h1>Part " << markup_escape(c.name) << "</h1>\n";
  if (!c.comment.empty()) s << "<p>" << markup_escape(c.comment) << "</p>\n";
  s << "<p>Pusher-slider friction &mu; = " << to_string(c.mu) << "; center of friction "
    << show(c.slider.cof_case()) << " (case frame); "
    << (c.slider.circle() ? "a disk of radius " + to_string(c.slider.circle()->radius)
                          : "r<sup>2</sup> = " + to_string(c.slider.r2()))
    << ". All geometry below is in the slider frame (origin at the COF). Case fingerprint <code>"
    << c.fingerprint << "</code>.</p>\n";
  s << "<h2>Summary</h2>\n<table><tr><th>contact set</th><th>controllable</th><th>STLC</th><th>certificate</th>"
       "<th>pushcert-check</th></tr>\n";
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const SetVerdicts& v = sets[k];
    s << "<tr><td>" << markup_escape(ids(c, v.contacts)) << "</td><td class=\"" << (v.controllable ? "yes" : "no") << "\">"
      << (v.controllable ? "yes" : "no") << "</td><td class=\"" << (v.stlc ? "yes" : "no") << "\">" << (v.stlc ? "yes" : "no")
      << "</td>";
    if (k < checks.size())
      s << "<td><a href=\"" << markup_escape(checks[k].certificate_file) << "\">" << markup_escape(checks[k].certificate_file)
        << "</a></td><td>" << (checks[k].exit_code == 0 ? "accepted" : "REJECTED (exit " + std::to_string(checks[k].exit_code) + ")")
        << "</td>";
    else
      s << "<td>-</td><td>-</td>";
    s << "</tr>\n";
  }
  s << "</table>\n";
  auto list_sets = [&](const std::vector<std::vector<std::size_t>>& found) {
    if (found.empty()) return std::string("none");
    std::string out;
    for (const auto& set : found) out += (out.empty() ? "" : ", ") + markup_escape(ids(c, set));
    return out;
  };
  s << "<p>Minimal controllable sets: " << list_sets(minimal.controllable) << ".<br>Minimal STLC sets: "
    << list_sets(minimal.stlc) << ".</p>\n";
  const nlohmann::ordered_json t6 = theorem6_json(c);
  s << "<p>Theorem 6: " << t6["qualifying_hull_edges"].size() << " of " << t6["hull_edges"].get<std::size_t>()
    << " convex-hull edges qualify (pushing the whole edge is controllable by Stable's pushes).</p>\n";
  s << "<h2>Stable regions</h2>\n<p>Rotation centers of the stable pushing directions of each line contact "
       "(procedure Stable, Section 3.3.1, Fig. 11).</p>\n"
    << stable_svg(c, stable) << "\n";
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const SetVerdicts& v = sets[k];
    s << "<h2>Contact set " << markup_escape(ids(c, v.contacts)) << "</h2>\n";
    s << direction_sphere_svg(c, stable, v) << "\n" << verdict_text(c, v);
    if (k < checks.size())
      s << "<p class=\"" << (checks[k].exit_code == 0 ? "checked" : "unchecked") << "\">pushcert-check "
        << markup_escape(checks[k].certificate_file) << ": " << markup_escape(checks[k].message) << "</p>\n";
    s << "<details><summary>Certificate</summary><pre>" << markup_escape(format_json(certificate_json(c, stable, v)))
      << "</pre></details>\n";
  }
  for (std::size_t k = 0; k < point_sets.size(); ++k) {
    const PointSetVerdicts& v = point_sets[k];
    s << "<h2>Point pushing: " << markup_escape(ids(c, v.contacts)) << "</h2>\n" << point_verdict_text(c, v);
    if (k < point_checks.size())
      s << "<p class=\"" << (point_checks[k].exit_code == 0 ? "checked" : "unchecked") << "\">pushcert-check "
        << markup_escape(point_checks[k].certificate_file) << ": " << markup_escape(point_checks[k].message) << "</p>\n";
    s << "<details><summary>Certificate</summary><pre>" << markup_escape(format_json(point_certificate_json(c, v)))
      << "</pre></details>\n";
  }
  s << "</body></html>\n";
  return s.str();
}

std::string index_html(const std::string& title, const std::vector<IndexRow>& rows) {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << markup_escape(title)
    << "</title><style>" << kStyle << "</style></head><body>\n<h1>" << markup_escape(title) << "</h1>\n";
  std::size_t good = 0, stlc = 0;
  for (const IndexRow& r : rows) {
    good += r.error.empty();
    stlc += r.error.empty() && r.stlc;
  }
  s << "<p>" << rows.size() << " parts: " << good << " analysed, " << rows.size() - good << " rejected as bad input; "
    << stlc << " STLC with all their line contacts. Verdicts with all line contacts together; every certificate "
       "was re-checked by pushcert-check.</p>\n";
  s << "<table><tr><th>part</th><th>line contacts</th><th>controllable</th><th>STLC</th><th>minimal STLC set</th>"
       "<th>margins</th><th>certificates</th></tr>\n";
  for (const IndexRow& r : rows) {
    s << "<tr><td>";
    if (r.report_link.empty())
      s << markup_escape(r.part);
    else
      s << "<a href=\"" << markup_escape(r.report_link) << "\">" << markup_escape(r.part) << "</a>";
    s << "</td>";
    if (!r.error.empty()) {
      s << "<td colspan=\"6\" class=\"no\">bad input: " << markup_escape(r.error) << "</td></tr>\n";
      continue;
    }
    s << "<td>" << r.line_contacts << "</td><td class=\"" << (r.controllable ? "yes" : "no") << "\">"
      << (r.controllable ? "yes" : "no") << "</td><td class=\"" << (r.stlc ? "yes" : "no") << "\">"
      << (r.stlc ? "yes" : "no") << "</td><td>" << (r.minimal_stlc.empty() ? "none" : markup_escape(r.minimal_stlc))
      << "</td><td>" << (r.margins.empty() ? "&mdash;" : markup_escape(r.margins)) << "</td><td>"
      << (r.all_checked ? "all accepted" : "REJECTED") << "</td></tr>\n";
  }
  s << "</table>\n<p>Margins of the minimal STLC set (<code>pushcert design</code>): STLC holds with Stable's "
       "guaranteed pushes for every friction coefficient down to mu - delta, and for every center of friction "
       "within epsilon of the nominal one (a sound lower bound); bisection to mu/1024 and to the hull limit/1024.</p>\n"
       "</body></html>\n";
  return s.str();
}

}  // namespace pushcert
