#include "reports/markup.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pushcert {

std::string markup_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    const unsigned char u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (u < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') break;
        out += ch;
    }
  }
  return out;
}

std::string svg_px(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s(buf);
  if (s == "-0.00") s = "0.00";
  return s;
}

std::string display_number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  std::string s(buf);
  if (s == "-0") s = "0";
  return s;
}

std::string svg_whole(double x) {
  // printf's "%.0f" rounds to the nearest integer, ties to even, as nearbyint does in the
  // default rounding mode; below 2^53 in magnitude the integer converts exactly.
  const double r = std::nearbyint(x);
  if (std::abs(r) < 9007199254740992.0) {
    char buf[24];
    const auto end = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(r)).ptr;  // -0 becomes 0
    return std::string(buf, end);
  }
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.0f", x);
  std::string s(buf);
  if (s == "-0") s = "0";
  return s;
}

const char* report_stylesheet() {
  return "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}"
    "p,td,li,figcaption{overflow-wrap:anywhere}"
    "h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}"
    "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.3em .6em;text-align:left}"
    ".yes{color:#1a7f37;font-weight:bold}.no{color:#b42318;font-weight:bold}"
    "pre{background:#f6f8fa;padding:.8em;overflow:auto;font-size:.85em}"
    ".checked{background:#e7f5ea;padding:.4em .8em;border-left:4px solid #1a7f37}"
    ".unchecked{background:#fdecea;padding:.4em .8em;border-left:4px solid #b42318}"
    "svg{max-width:100%;height:auto}figure{margin:1em 0}figcaption{font-size:.9em;color:#444}"
    ".grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(9em,1fr));gap:4px;margin:.5em 0}"
    ".cell{border:1px solid #ddd;border-left:6px solid #888;padding:.2em .4em;font-size:.85em}"
    ".cell.stlc{border-left-color:#1a7f37}.cell.ctl{border-left-color:#3b6fb6}.cell.dirs{border-left-color:#d08a2e}"
    ".cell.none{border-left-color:#b42318}summary{cursor:pointer;margin:.4em 0}";
}

}  // namespace pushcert
