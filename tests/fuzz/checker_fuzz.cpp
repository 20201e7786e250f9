// libFuzzer target: the certificate checker pushcert-check (app/check/) on arbitrary
// bytes. An input is a case file's bytes, a NUL byte, and a certificate's bytes (no NUL:
// all of it is the certificate, checked against an empty case). Every input gets one of
// the checker's verdicts, 0 established, 2 malformed, 3 refuted or 4 wrong case, with its
// line; a crash, a sanitizer report, a leak or an input taking over two seconds is a bug.
//
// Parse, print, parse: a certificate that the checker parsed (any verdict but malformed)
// is printed again from its JSON tree, compactly, and must get the very same verdict and
// line.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "app/check/checker.h"
#include "app/check/json.h"

namespace {

void print_string(const std::string& s, std::string* out) {
  *out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      *out += '\\';
      *out += ch;
    } else if (c < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      *out += escape;
    } else {
      *out += ch;
    }
  }
  *out += '"';
}

void print(const check::Json& j, std::string* out) {
  switch (j.type) {
    case check::Json::Type::kNull:
      *out += "null";
      return;
    case check::Json::Type::kBool:
      *out += j.boolean ? "true" : "false";
      return;
    case check::Json::Type::kNumber:
      *out += j.text;
      return;
    case check::Json::Type::kString:
      print_string(j.text, out);
      return;
    case check::Json::Type::kArray:
      *out += '[';
      for (std::size_t i = 0; i < j.items.size(); ++i) {
        if (i) *out += ',';
        print(j.items[i], out);
      }
      *out += ']';
      return;
    case check::Json::Type::kObject:
      *out += '{';
      for (std::size_t i = 0; i < j.members.size(); ++i) {
        if (i) *out += ',';
        print_string(j.members[i].first, out);
        *out += ':';
        print(j.members[i].second, out);
      }
      *out += '}';
      return;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string case_text = nul == std::string::npos ? std::string() : input.substr(0, nul);
  const std::string cert_text = nul == std::string::npos ? input : input.substr(nul + 1);
  std::string line;
  const int code = check::verdict_of_texts("cert.json", cert_text, "case.json", case_text, &line);
  if (!(code == 0 || code == 2 || code == 3 || code == 4) || line.empty()) __builtin_trap();
  if (code == 2) return 0;
  // Established, refuted or the wrong case: both files were parsed.
  std::string printed;
  try {
    print(check::parse_json(cert_text), &printed);
  } catch (const check::JsonError&) {
    __builtin_trap();
  }
  std::string again;
  if (check::verdict_of_texts("cert.json", printed, "case.json", case_text, &again) != code || again != line)
    __builtin_trap();
  return 0;
}
