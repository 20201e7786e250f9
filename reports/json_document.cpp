#include "reports/json_document.h"

#include <algorithm>
#include <cstdint>

namespace pushcert {

const JsonNode* JsonNode::find(const std::string& key) const {
  for (const auto& m : members)
    if (m.first == key) return &m.second;
  return nullptr;
}

JsonNode* JsonNode::find(const std::string& key) {
  for (auto& m : members)
    if (m.first == key) return &m.second;
  return nullptr;
}

const char* describe(JsonNode::Type t) {
  switch (t) {
    case JsonNode::Type::kNull:
      return "null";
    case JsonNode::Type::kBool:
      return "a boolean";
    case JsonNode::Type::kNumber:
      return "a number";
    case JsonNode::Type::kString:
      return "a string";
    case JsonNode::Type::kArray:
      return "an array";
    case JsonNode::Type::kObject:
      return "an object";
  }
  return "unknown";
}

namespace {

using Type = JsonNode::Type;

// A recursive-descent reader of RFC 8259 JSON into JsonNode trees. Array elements and
// object members are gathered on two shared stacks and moved once into vectors of
// their exact size, so a list of 10^5 points costs one allocation per point and no
// regrowth. Nesting is bounded (kMaxJsonDepth), which also bounds the recursion here
// and in the tree's destructor.
class Reader {
 public:
  explicit Reader(const std::string& text) : begin_(text.data()), p_(begin_), end_(begin_ + text.size()) {
    // Room for the elements of a document made mostly of one long list of numbers
    // (a slider's vertices: at least 8 bytes each), so that the stack does not regrow
    // and copy them; untouched room costs no memory.
    items_.reserve(std::min<std::size_t>(text.size() / 8, std::size_t{1} << 22));
  }

  JsonNode document() {
    // A UTF-8 byte order mark is skipped, as most JSON readers do.
    if (end_ - p_ >= 3 && static_cast<unsigned char>(p_[0]) == 0xEF &&
        static_cast<unsigned char>(p_[1]) == 0xBB && static_cast<unsigned char>(p_[2]) == 0xBF)
      p_ += 3;
    JsonNode root;
    skip_space();
    value(&root, 0);
    skip_space();
    if (p_ != end_) fail("unexpected content after the JSON value");
    return root;
  }

 private:
  const char* const begin_;
  const char* p_;
  const char* const end_;
  std::vector<JsonNode> items_;
  std::vector<std::pair<std::string, JsonNode>> members_;

  [[noreturn]] void fail(const std::string& why) const {
    std::size_t line = 1, column = 1;
    for (const char* c = begin_; c < p_; ++c) {
      if (*c == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw JsonSyntaxError("line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + why);
  }

  [[noreturn]] void unexpected(const char* expected) const {
    if (p_ == end_) fail(std::string("unexpected end of input; expected ") + expected);
    const unsigned char c = static_cast<unsigned char>(*p_);
    std::string got;
    if (c >= 0x20 && c < 0x7F)
      got = std::string("'") + static_cast<char>(c) + "'";
    else {
      static const char* hex = "0123456789abcdef";
      got = std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
    }
    fail("unexpected " + got + "; expected " + expected);
  }

  void skip_space() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }

  void literal(const char* word, std::size_t len) {
    if (static_cast<std::size_t>(end_ - p_) < len || !std::equal(word, word + len, p_))
      unexpected("a JSON value");
    p_ += len;
  }

  void value(JsonNode* out, int depth) {
    if (p_ == end_) unexpected("a JSON value");
    switch (*p_) {
      case '{':
        object(out, depth + 1);
        return;
      case '[':
        array(out, depth + 1);
        return;
      case '"':
        out->type = Type::kString;
        string(&out->text);
        return;
      case 't':
        literal("true", 4);
        out->type = Type::kBool;
        out->boolean = true;
        return;
      case 'f':
        literal("false", 5);
        out->type = Type::kBool;
        out->boolean = false;
        return;
      case 'n':
        literal("null", 4);
        out->type = Type::kNull;
        return;
      default:
        if (*p_ == '-' || (*p_ >= '0' && *p_ <= '9')) {
          out->type = Type::kNumber;
          number(&out->text);
          return;
        }
        unexpected("a JSON value");
    }
  }

  void check_depth(int depth) const {
    if (depth > kMaxJsonDepth)
      fail("arrays and objects are nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
  }

  void array(JsonNode* out, int depth) {
    check_depth(depth);
    ++p_;  // '['
    out->type = Type::kArray;
    const std::size_t base = items_.size();
    skip_space();
    if (p_ < end_ && *p_ == ']') {
      ++p_;
      return;
    }
    for (;;) {
      // Parsed into a local node: a nested array grows and shrinks the stack.
      JsonNode element;
      skip_space();
      value(&element, depth);
      items_.push_back(std::move(element));
      skip_space();
      if (p_ < end_ && *p_ == ',') {
        ++p_;
        continue;
      }
      if (p_ < end_ && *p_ == ']') {
        ++p_;
        break;
      }
      unexpected("',' or ']' in an array");
    }
    if (base == 0 && items_.size() > 64) {
      // An outermost long list (a slider's vertices) takes the stack itself rather
      // than a copy of it: a fresh stack is reserved, and its untouched room is free.
      const std::size_t room = items_.capacity();
      out->items.swap(items_);
      items_.reserve(room);
      return;
    }
    out->items.reserve(items_.size() - base);
    std::move(items_.begin() + static_cast<std::ptrdiff_t>(base), items_.end(), std::back_inserter(out->items));
    items_.resize(base);
  }

  void object(JsonNode* out, int depth) {
    check_depth(depth);
    ++p_;  // '{'
    out->type = Type::kObject;
    const std::size_t base = members_.size();
    skip_space();
    if (p_ < end_ && *p_ == '}') {
      ++p_;
      return;
    }
    for (;;) {
      skip_space();
      if (p_ == end_ || *p_ != '"') unexpected("a string (an object key)");
      const char* key_at = p_;
      std::string key;
      string(&key);
      for (std::size_t i = base; i < members_.size(); ++i)
        if (members_[i].first == key) {
          p_ = key_at;
          fail("duplicate key \"" + key + "\"");
        }
      skip_space();
      if (p_ == end_ || *p_ != ':') unexpected("':' after an object key");
      ++p_;
      skip_space();
      JsonNode member;
      value(&member, depth);
      members_.emplace_back(std::move(key), std::move(member));
      skip_space();
      if (p_ < end_ && *p_ == ',') {
        ++p_;
        continue;
      }
      if (p_ < end_ && *p_ == '}') {
        ++p_;
        break;
      }
      unexpected("',' or '}' in an object");
    }
    out->members.reserve(members_.size() - base);
    std::move(members_.begin() + static_cast<std::ptrdiff_t>(base), members_.end(),
              std::back_inserter(out->members));
    members_.resize(base);
  }

  static bool is_digit(char c) { return c >= '0' && c <= '9'; }

  // -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?, kept as its text.
  void number(std::string* out) {
    const char* start = p_;
    if (*p_ == '-') ++p_;
    if (p_ < end_ && *p_ == '0') {
      ++p_;
    } else if (p_ < end_ && is_digit(*p_)) {
      while (p_ < end_ && is_digit(*p_)) ++p_;
    } else {
      unexpected("a digit");
    }
    if (p_ < end_ && *p_ == '.') {
      ++p_;
      if (p_ == end_ || !is_digit(*p_)) unexpected("a digit after the decimal point");
      while (p_ < end_ && is_digit(*p_)) ++p_;
    }
    if (p_ < end_ && (*p_ == 'e' || *p_ == 'E')) {
      ++p_;
      if (p_ < end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (p_ == end_ || !is_digit(*p_)) unexpected("a digit in the exponent");
      while (p_ < end_ && is_digit(*p_)) ++p_;
    }
    out->assign(start, p_);
  }

  int hex4() {
    int v = 0;
    for (int k = 0; k < 4; ++k) {
      if (p_ == end_) unexpected("four hexadecimal digits after \\u");
      const char c = *p_;
      int d;
      if (c >= '0' && c <= '9')
        d = c - '0';
      else if (c >= 'a' && c <= 'f')
        d = c - 'a' + 10;
      else if (c >= 'A' && c <= 'F')
        d = c - 'A' + 10;
      else
        unexpected("four hexadecimal digits after \\u");
      v = v * 16 + d;
      ++p_;
    }
    return v;
  }

  static void put_utf8(std::string* out, std::uint32_t cp) {
    if (cp < 0x80) {
      out->push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out->push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out->push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out->push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out->push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out->push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out->push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  // The length of the well-formed UTF-8 sequence at p_ (Unicode's Table 3-7: no
  // overlong forms, no surrogates, nothing beyond U+10FFFF), or 0.
  std::size_t utf8_length() const {
    const auto byte = [&](std::size_t k) -> unsigned {
      return p_ + k < end_ ? static_cast<unsigned char>(p_[k]) : 0x100u;
    };
    const unsigned b0 = byte(0);
    const auto cont = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) {
      const unsigned b = byte(k);
      return b >= lo && b <= hi;
    };
    if (b0 >= 0xC2 && b0 <= 0xDF) return cont(1) ? 2 : 0;
    if (b0 == 0xE0) return cont(1, 0xA0) && cont(2) ? 3 : 0;
    if ((b0 >= 0xE1 && b0 <= 0xEC) || b0 == 0xEE || b0 == 0xEF) return cont(1) && cont(2) ? 3 : 0;
    if (b0 == 0xED) return cont(1, 0x80, 0x9F) && cont(2) ? 3 : 0;
    if (b0 == 0xF0) return cont(1, 0x90) && cont(2) && cont(3) ? 4 : 0;
    if (b0 >= 0xF1 && b0 <= 0xF3) return cont(1) && cont(2) && cont(3) ? 4 : 0;
    if (b0 == 0xF4) return cont(1, 0x80, 0x8F) && cont(2) && cont(3) ? 4 : 0;
    return 0;
  }

  void string(std::string* out) {
    ++p_;  // '"'
    out->clear();
    for (;;) {
      // The run of plain characters up to a quote, a backslash or a non-ASCII byte.
      const char* run = p_;
      while (p_ < end_) {
        const unsigned char c = static_cast<unsigned char>(*p_);
        if (c == '"' || c == '\\' || c < 0x20 || c >= 0x80) break;
        ++p_;
      }
      out->append(run, p_);
      if (p_ == end_) fail("unexpected end of input inside a string");
      const unsigned char c = static_cast<unsigned char>(*p_);
      if (c == '"') {
        ++p_;
        return;
      }
      if (c < 0x20) fail("a control character inside a string must be escaped");
      if (c >= 0x80) {
        const std::size_t len = utf8_length();
        if (len == 0) fail("a string is not valid UTF-8");
        out->append(p_, p_ + len);
        p_ += len;
        continue;
      }
      ++p_;  // '\\'
      if (p_ == end_) fail("unexpected end of input inside a string");
      const char e = *p_++;
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out->push_back(e);
          break;
        case 'b':
          out->push_back('\b');
          break;
        case 'f':
          out->push_back('\f');
          break;
        case 'n':
          out->push_back('\n');
          break;
        case 'r':
          out->push_back('\r');
          break;
        case 't':
          out->push_back('\t');
          break;
        case 'u': {
          std::uint32_t cp = static_cast<std::uint32_t>(hex4());
          if (cp >= 0xDC00 && cp <= 0xDFFF) fail("a \\u escape is a lone low surrogate");
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (end_ - p_ < 2 || p_[0] != '\\' || p_[1] != 'u')
              fail("a high surrogate \\u escape must be followed by a low surrogate");
            p_ += 2;
            const std::uint32_t low = static_cast<std::uint32_t>(hex4());
            if (low < 0xDC00 || low > 0xDFFF)
              fail("a high surrogate \\u escape must be followed by a low surrogate");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          put_utf8(out, cp);
          break;
        }
        default:
          --p_;
          unexpected("an escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\u)");
      }
    }
  }
};

}  // namespace

JsonNode parse_json_document(const std::string& text) { return Reader(text).document(); }

}  // namespace pushcert
