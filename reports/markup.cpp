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

}  // namespace pushcert
