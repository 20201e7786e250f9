#pragma once
// JsonText: JSON written straight into a string, in the layout of format_json (one
// member or element a line, indented by two spaces; arrays of scalars on one line;
// empty objects and arrays as {} and []), without building a document first. For
// documents written by the thousand (a batch's certificates), where building the
// nlohmann tree costs more than the text.

#include <string>
#include <string_view>
#include <vector>

namespace pushcert {

/// Appends s as a JSON string, quoted and escaped exactly as nlohmann's dump() does.
void append_json_string(std::string_view s, std::string* out);

class JsonText {
 public:
  /// Objects and multi-line arrays: opened, filled by key() or element() before each
  /// value, closed.
  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  /// Before each value of the innermost object.
  void key(std::string_view k);
  /// Before each value of the innermost multi-line array.
  void element();

  void string(std::string_view s);
  void boolean(bool b);
  void null();
  /// An array of strings, on one line.
  void strings(const std::vector<std::string>& items);

  /// The text so far (the whole document once every container is closed).
  const std::string& text() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  struct Frame {
    bool object;
    std::size_t members;
  };
  void open_member(bool object);
  void close(bool object);

  std::string out_;
  std::vector<Frame> frames_;
};

}  // namespace pushcert
