// libFuzzer target: the case reader (JSON, exact numbers, polygon validation, contacts)
// on arbitrary bytes either returns a case or throws CaseError. A case it returns is
// read again to the same fingerprint, and printed (case_json_from_canonical) and read
// back to the same canonical text. A crash, a sanitizer report, another exception, a
// round trip that fails or differs, a leak or an input taking over two seconds is a bug.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "reports/case_reader.h"
#include "reports/case_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<pushcert::Case> c;
  try {
    c.emplace(pushcert::read_case(text));
  } catch (const pushcert::CaseError&) {
    return 0;
  }
  // The reader is a function.
  if (pushcert::read_case(text).fingerprint != c->fingerprint) __builtin_trap();
  // Parse, print, parse: outside the try, so that a printed case the reader refuses is
  // a crash, not a refusal.
  const std::string printed = pushcert::case_json_from_canonical(c->canonical);
  const pushcert::Case again = pushcert::read_case(printed);
  if (again.canonical != c->canonical) __builtin_trap();
  if (pushcert::case_json_from_canonical(again.canonical) != printed) __builtin_trap();
  return 0;
}
