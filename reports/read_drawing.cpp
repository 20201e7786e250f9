#include "reports/read_drawing.h"

namespace pushcert {

DrawingReadError::DrawingReadError(std::size_t line, const std::string& reason)
    : std::runtime_error(line ? "line " + std::to_string(line) + ": " + reason : reason), line_(line), reason_(reason) {}

std::string ascii_lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

bool layer_matches(const std::string& layer, const std::string& pattern) {
  const std::string l = ascii_lower(layer), p = ascii_lower(pattern);
  if (!p.empty() && p.back() == '*') {
    const std::size_t n = p.size() - 1;
    return l.size() >= n && l.compare(0, n, p, 0, n) == 0;
  }
  return l == p;
}

}  // namespace pushcert
