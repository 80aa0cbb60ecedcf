#include "bvhlab/io/json_reader.h"

#include <charconv>

namespace bvhlab {

JsonValue JsonValue::make(Kind kind, std::string text) {
  JsonValue v;
  v.kind_ = kind;
  v.text_ = std::move(text);
  return v;
}

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const auto& [name, value] : members_)
    if (name == key) return &value;
  return nullptr;
}

std::optional<uint64_t> JsonValue::as_uint64() const {
  if (kind_ != Kind::number || text_.empty()) return std::nullopt;
  for (char c : text_)
    if (c < '0' || c > '9') return std::nullopt;
  uint64_t x = 0;
  const auto [end, ec] = std::from_chars(text_.data(), text_.data() + text_.size(), x);
  if (ec != std::errc() || end != text_.data() + text_.size()) return std::nullopt;
  return x;
}

std::string JsonValue::describe() const {
  switch (kind_) {
    case Kind::number:
      return text_;
    case Kind::string:
      return "\"" + text_ + "\"";
    case Kind::array:
      return "an array";
    case Kind::object:
      return "an object";
    default:
      return text_;
  }
}

/* Recursive descent over the text, one function per production. */
class JsonParser {
 public:
  explicit JsonParser(std::string_view text) : s_(text) {}

  JsonValue document() {
    JsonValue v = value(0);
    space();
    if (i_ != s_.size()) fail("unexpected text after the value");
    return v;
  }

 private:
  static constexpr int kMaxDepth = 256;  // deeper nesting is refused, not a stack overflow

  [[noreturn]] void fail(const std::string& what) const {
    std::size_t line = 1, column = 1;
    for (std::size_t k = 0; k < i_ && k < s_.size(); ++k) {
      if (s_[k] == '\n') {
        ++line, column = 1;
      } else {
        ++column;
      }
    }
    throw JsonError("line " + std::to_string(line) + " column " + std::to_string(column) + ": " +
                    what);
  }

  bool at_end() const { return i_ >= s_.size(); }
  char peek() const { return at_end() ? '\0' : s_[i_]; }

  void space() {
    while (!at_end() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
  }

  void expect(char c, const char* what) {
    space();
    if (peek() != c) fail(std::string("expected ") + what);
    ++i_;
  }

  JsonValue value(int depth) {
    if (depth > kMaxDepth) fail("nested too deeply");
    space();
    const char c = peek();
    if (c == '{') return object(depth);
    if (c == '[') return array(depth);
    if (c == '"') return JsonValue::make(JsonValue::Kind::string, string());
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    for (const char* word : {"true", "false", "null"}) {
      if (s_.substr(i_).starts_with(word)) {
        i_ += std::string_view(word).size();
        return JsonValue::make(word[0] == 'n' ? JsonValue::Kind::null : JsonValue::Kind::boolean,
                               word);
      }
    }
    fail(at_end() ? "unexpected end of text" : "expected a value");
  }

  JsonValue object(int depth) {
    JsonValue v = JsonValue::make(JsonValue::Kind::object);
    ++i_;
    space();
    if (peek() == '}') return ++i_, v;
    for (;;) {
      space();
      if (peek() != '"') fail("expected a key in quotes");
      const std::size_t key_at = i_;
      std::string key = string();
      if (v.find(key) != nullptr) {
        i_ = key_at;
        fail("key '" + key + "' given twice");
      }
      expect(':', "':' after a key");
      v.members_.emplace_back(std::move(key), value(depth + 1));
      space();
      if (peek() == '}') return ++i_, v;
      expect(',', "',' or '}'");
    }
  }

  JsonValue array(int depth) {
    JsonValue v = JsonValue::make(JsonValue::Kind::array);
    ++i_;
    space();
    if (peek() == ']') return ++i_, v;
    for (;;) {
      v.items_.push_back(value(depth + 1));
      space();
      if (peek() == ']') return ++i_, v;
      expect(',', "',' or ']'");
    }
  }

  std::size_t digits() {
    const std::size_t from = i_;
    while (peek() >= '0' && peek() <= '9') ++i_;
    return i_ - from;
  }

  JsonValue number() {
    const std::size_t from = i_;
    if (peek() == '-') ++i_;
    if (peek() == '0') {
      ++i_;
    } else if (digits() == 0) {
      fail("expected a digit");
    }
    if (peek() == '.') {
      ++i_;
      if (digits() == 0) fail("expected a digit after '.'");
    }
    if (peek() == 'e' || peek() == 'E') {
      ++i_;
      if (peek() == '+' || peek() == '-') ++i_;
      if (digits() == 0) fail("expected a digit in the exponent");
    }
    return JsonValue::make(JsonValue::Kind::number, std::string(s_.substr(from, i_ - from)));
  }

  unsigned hex4() {
    unsigned u = 0;
    for (int k = 0; k < 4; ++k, ++i_) {
      const char c = peek();
      u <<= 4;
      if (c >= '0' && c <= '9') {
        u |= unsigned(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        u |= unsigned(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        u |= unsigned(c - 'A' + 10);
      } else {
        fail("expected four hex digits after \\u");
      }
    }
    return u;
  }

  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6)), out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12)), out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18)), out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F)), out += char(0x80 | (cp & 0x3F));
    }
  }

  std::string string() {
    std::string out;
    ++i_;  // the opening quote
    for (;;) {
      if (at_end()) fail("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) {
        --i_;
        fail("control character in a string");
      }
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = peek();
      ++i_;
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00) {  // a surrogate pair
            if (peek() != '\\' || s_.substr(i_ + 1, 1) != "u") fail("lone surrogate in \\u");
            i_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("lone surrogate in \\u");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xDC00 && cp < 0xE000) {
            fail("lone surrogate in \\u");
          }
          append_utf8(out, cp);
          break;
        }
        default:
          --i_;
          fail("unknown escape in a string");
      }
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

JsonValue parse_json(std::string_view text) {
  return JsonParser(text).document();
}

}  // namespace bvhlab
