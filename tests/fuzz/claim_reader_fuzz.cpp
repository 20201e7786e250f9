// libFuzzer target: the claim reader of `pushcert audit` on arbitrary bytes either
// returns a claimed region or throws CaseError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "reports/claim_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    pushcert::read_claim(text);
  } catch (const pushcert::CaseError&) {
  }
  return 0;
}
