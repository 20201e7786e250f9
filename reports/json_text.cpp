#include "reports/json_text.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace pushcert {

void append_json_string(std::string_view s, std::string* out) {
  // Printable ASCII without quote or backslash is copied between quotes; anything else
  // goes through dump() (escapes, UTF-8 checks), so the two writers never differ.
  for (const char ch : s) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u >= 0x7f || ch == '"' || ch == '\\') {
      *out += nlohmann::ordered_json(std::string(s)).dump();
      return;
    }
  }
  *out += '"';
  *out += s;
  *out += '"';
}

void JsonText::begin_object() { frames_.push_back({true, 0}); }
void JsonText::begin_array() { frames_.push_back({false, 0}); }
void JsonText::end_object() { close(true); }
void JsonText::end_array() { close(false); }

// A container's opening bracket is written with its first member, so that an empty one
// comes out as {} or [], as format_json writes it.
void JsonText::open_member(bool object) {
  if (frames_.empty() || frames_.back().object != object)
    throw std::logic_error(object ? "JsonText: key() outside an object" : "JsonText: element() outside an array");
  Frame& f = frames_.back();
  out_ += f.members++ == 0 ? (object ? "{\n" : "[\n") : ",\n";
  out_.append(2 * frames_.size(), ' ');
}

void JsonText::key(std::string_view k) {
  open_member(true);
  append_json_string(k, &out_);
  out_ += ": ";
}

void JsonText::element() { open_member(false); }

void JsonText::close(bool object) {
  if (frames_.empty() || frames_.back().object != object) throw std::logic_error("JsonText: unbalanced close");
  const std::size_t members = frames_.back().members;
  frames_.pop_back();
  if (members == 0) {
    out_ += object ? "{}" : "[]";
    return;
  }
  out_ += '\n';
  out_.append(2 * frames_.size(), ' ');
  out_ += object ? '}' : ']';
}

void JsonText::string(std::string_view s) { append_json_string(s, &out_); }
void JsonText::boolean(bool b) { out_ += b ? "true" : "false"; }
void JsonText::null() { out_ += "null"; }

void JsonText::strings(const std::vector<std::string>& items) {
  out_ += '[';
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k) out_ += ", ";
    append_json_string(items[k], &out_);
  }
  out_ += ']';
}

}  // namespace pushcert
