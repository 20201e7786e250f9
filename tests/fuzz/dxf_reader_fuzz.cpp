// libFuzzer target: the DXF reader and the assembly of what it reads
// (tests/fuzz/drawing_fuzz.h says what passes).
#include "reports/dxf_reader.h"
#include "tests/fuzz/drawing_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pushcert::fuzz::fuzz_drawing(data, size, pushcert::read_dxf);
}
