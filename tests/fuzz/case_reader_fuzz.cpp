// libFuzzer target: the case reader (JSON, exact numbers, polygon validation, contacts)
// on arbitrary bytes either returns a case or throws CaseError. A crash, a sanitizer
// report, another exception, a leak or an input taking over two seconds is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "reports/case_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pushcert::Case c = pushcert::read_case(text);
    // A case read is read again to the same fingerprint (the reader is a function).
    if (pushcert::read_case(text).fingerprint != c.fingerprint) __builtin_trap();
  } catch (const pushcert::CaseError&) {
  }
  return 0;
}
