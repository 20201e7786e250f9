#pragma once
// Text helpers for tests that read the documents the library writes.

#include <cstddef>
#include <string>

namespace pushcert::test {

/// How many times `what` occurs in `text` (overlapping occurrences counted).
inline std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace pushcert::test
